//! The `hsm` binary as a user meets it: exit codes, where results go, what a failing
//! run keeps, and that input errors write nothing.

use std::path::{Path, PathBuf};
use std::process::Command;

fn hsm() -> Command {
    Command::new(env!("CARGO_BIN_EXE_hsm"))
}

fn deck(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("decks")
        .join(name)
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hsm-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Runs `hsm run -q` on a copy of a shipped deck with its control card edited (the
/// text `from` replaced by `to`, which must be present), named `name`.hsm, into
/// `<scratch>/out`. Returns the process output and the output folder.
fn run_edited(
    deck_name: &str,
    from: &str,
    to: &str,
    name: &str,
) -> (std::process::Output, PathBuf) {
    let text = std::fs::read_to_string(deck(deck_name)).unwrap();
    assert!(text.contains(from), "{deck_name} has no `{from}`");
    let dir = scratch(name);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.hsm"));
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    let out = dir.join("out");
    let o = hsm()
        .args(["run", "-q"])
        .arg(&path)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    (o, out)
}

#[test]
fn run_writes_listing_csv_and_plot_file_with_the_last_row_at_the_end_time() {
    let out = scratch("run");
    let st = hsm()
        .args(["run", "-q"])
        .arg(deck("dri_step.hsm"))
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    for f in [
        "dri_step.lst",
        "dri_step.hsp",
        "bodies.csv",
        "nodes.csv",
        "springs.csv",
        "energies.csv",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let csv = std::fs::read_to_string(out.join("springs.csv")).unwrap();
    let last = csv.lines().last().unwrap();
    let t: f64 = last.split(',').next().unwrap().parse().unwrap();
    assert!((t - 0.3).abs() < 1e-9, "last row at t = {t}");
    let listing = std::fs::read_to_string(out.join("dri_step.lst")).unwrap();
    assert!(listing.contains("NORMAL TERMINATION"));
}

#[test]
fn input_errors_exit_2_and_write_nothing() {
    let out = scratch("bad");
    let bad = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/decks/malformed");
    let first = std::fs::read_dir(&bad)
        .unwrap()
        .map(|e| e.unwrap().path())
        .min()
        .unwrap();
    let o = hsm()
        .arg("run")
        .arg(&first)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("error[E"), "stderr: {err}");
    assert!(
        err.contains(&format!("{}:", first.display())),
        "no file:line:column in {err}"
    );
    assert!(!out.exists(), "an input error created the output folder");
    let o = hsm().arg("check").arg(&first).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn run_past_the_critical_step_exits_1_names_time_and_estimate_and_keeps_results() {
    // The peer chain with DT = 5.83e-4, 0.95 of its critical step at t = 0 (6.13e-4):
    // as the head turns, the limit falls below that and the run must stop.
    let (o, out) = run_edited(
        "chain_n8.hsm",
        "      0.25      1E-5 ",
        "      0.25   5.83E-4 ",
        "chain_dt",
    );
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("run stopped at t = "), "{err}");
    assert!(err.contains("exceeds the critical step"), "{err}");
    // The message quotes the estimate at t = 0, whatever the solver computes it to be.
    let model = hsm::deck::read_file(&deck("chain_n8.hsm")).unwrap().model;
    let at_start = hsm::solver::summary(&model).time_step.system;
    assert!(err.contains(&format!("({at_start:.4e} at t = 0)")), "{err}");
    let csv = std::fs::read_to_string(out.join("bodies.csv")).unwrap();
    assert!(csv.lines().count() > 10, "rows before the stop were lost");
    let listing = std::fs::read_to_string(out.join("chain_dt.lst")).unwrap();
    assert!(listing.contains("exceeds the critical step"));
}

#[test]
fn a_deck_step_above_the_initial_estimate_never_starts() {
    let (o, _) = run_edited(
        "dri_step.hsm",
        "       0.3      1E-5",
        "       0.3     0.032",
        "dri_dt",
    );
    // An input error now (E298, exit 2, nothing written), as from hsm check, with both
    // steps named: the DRI critical step of hsm's scheme is
    // (2/omega)(sqrt(1 + 4 zeta^2) - 2 zeta).
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    let (omega, zeta) = (52.9f64, 0.224f64);
    let limit = 2.0 / omega * ((1.0 + 4.0 * zeta * zeta).sqrt() - 2.0 * zeta);
    assert!(
        err.contains("error[E298]: DT = 3.2000e-2 exceeds the critical step estimate")
            && err.contains(&format!("{limit:.4e}")),
        "{err}"
    );
}

#[test]
fn info_names_the_limiting_spring_and_check_accepts_a_good_deck() {
    let o = hsm()
        .arg("info")
        .arg(deck("chain_n8.hsm"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("smallest element estimate"));
    assert!(text.contains("at spring "));
    let o = hsm()
        .arg("check")
        .arg(deck("chain_n8.hsm"))
        .output()
        .unwrap();
    assert!(o.status.success());
}

#[test]
fn every_command_has_help() {
    for cmd in [
        vec!["--help"],
        vec!["run", "--help"],
        vec!["check", "--help"],
        vec!["info", "--help"],
    ] {
        let o = hsm().args(&cmd).output().unwrap();
        assert!(o.status.success(), "{cmd:?}");
        assert!(String::from_utf8_lossy(&o.stdout).contains("Usage"));
    }
}

#[test]
fn with_dt_blank_the_listing_reports_what_set_the_step() {
    // The peer chain with DT blank: its critical step falls as the head turns (see
    // tests/time_step_limit.rs), so the stability step is lowered; the accuracy bound
    // of DTTOL sets most steps (tests/accurate_by_default.rs).
    let (o, out) = run_edited(
        "chain_n8.hsm",
        "      0.25      1E-5 ",
        "      0.25           ",
        "chain_auto",
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let listing = std::fs::read_to_string(out.join("chain_auto.lst")).unwrap();
    assert!(
        listing.contains("the stability step followed the critical estimate"),
        "{listing}"
    );
    let notes = listing
        .split("what set the time step")
        .nth(1)
        .unwrap_or_else(|| panic!("{listing}"));
    let accuracy = notes
        .lines()
        .find(|l| l.contains("by accuracy (DTTOL = 5.0e-6)"))
        .unwrap_or_else(|| panic!("{notes}"));
    let steps: u64 = accuracy.split_whitespace().next().unwrap().parse().unwrap();
    assert!(steps > 1000, "{accuracy}");
    // The deck as interpreted names both bounds.
    assert!(
        listing.contains("the least of 9.00000E-01 x critical step estimate and the accuracy step of DTTOL =  5.00000E-06"),
        "{listing}"
    );
    let last = std::fs::read_to_string(out.join("bodies.csv")).unwrap();
    let t: f64 = last
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(t, 0.25, "the last step lands on the end time");
}
