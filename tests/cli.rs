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
fn unstable_run_exits_1_names_time_element_and_estimate_and_keeps_results() {
    // The DRI deck with a step just above its critical step (3.03e-2 s, from `hsm info`).
    let text = std::fs::read_to_string(deck("dri_step.hsm")).unwrap();
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("0.3") && l.contains("1E-5"))
        .expect("control card");
    let text = text.replacen(line, &line.replacen("      1E-5", "     0.032", 1), 1);
    let dir = scratch("unstable");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("unstable.hsm");
    std::fs::write(&path, text).unwrap();
    let out = dir.join("out");
    let o = hsm()
        .args(["run", "-q"])
        .arg(&path)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("run unstable at t = "), "{err}");
    assert!(err.contains("spring 1"), "{err}");
    assert!(err.contains("critical estimate 3.0275e-2"), "{err}");
    let csv = std::fs::read_to_string(out.join("bodies.csv")).unwrap();
    // Rows at t = 0 and 0.032 were written before the failure at 0.064 was found.
    assert_eq!(csv.lines().count(), 3, "rows before the failure were lost");
    assert!(err.contains("run unstable at t = 6.400000e-2"), "{err}");
    let listing = std::fs::read_to_string(out.join("unstable.lst")).unwrap();
    assert!(listing.contains("run unstable at t = "));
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
