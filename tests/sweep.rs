//! `hsm sweep` end to end on the DRI step deck with OMEGA and ZETA as parameters
//! (decks/studies/dri_step_param.hsm): the peaks against the closed-form step response,
//! one summary whether made by a local run, by shards and a gather, or after a resume,
//! a case bit-identical to `hsm run DECK --set ...`, failing cases as rows.

use std::path::{Path, PathBuf};
use std::process::Command;

const HSM: &str = env!("CARGO_BIN_EXE_hsm");

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hsm-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A study of the DRI step deck in `dir`: OMEGA x ZETA, the peak compression.
fn study(dir: &Path, omegas: &str, zetas: &str) -> PathBuf {
    let deck = root().join("decks/studies/dri_step_param.hsm");
    let text = format!(
        "deck = {deck:?}\n[[parameter]]\nname = \"OMEGA\"\nvalues = {omegas}\n[[parameter]]\nname = \"ZETA\"\nvalues = {zetas}\n[[parameter]]\nname = \"TEND\"\nvalues = [0.1]\n[[output]]\nchannel = \"S1.elongation\"\nstat = \"min\"\n[[output]]\nchannel = \"S1.elongation\"\nstat = \"t_min\"\n",
        deck = deck.display().to_string()
    );
    let p = dir.join("dri.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn sweep(dir: &Path, args: &[&str]) -> (i32, String) {
    let o = Command::new(HSM)
        .current_dir(dir)
        .arg("sweep")
        .args(args)
        .env("CI", "true")
        .output()
        .unwrap();
    // Summaries come on stdout, diagnostics on stderr: both are looked at.
    (
        o.status.code().unwrap_or(-1),
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        ),
    )
}

fn rows(summary: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(summary)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(|s| s.to_string()).collect())
        .collect()
}

#[test]
fn sweep_peaks_match_the_closed_form_step_response_of_every_case() {
    let d = scratch("closed-form");
    let s = study(&d, "[52.9, 70.0]", "[0.1, 0.224, 0.5]");
    let (code, err) = sweep(&d, &[s.to_str().unwrap(), "-o", "out"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("6 cases run"), "{err}");
    let r = rows(&d.join("out/summary.csv"));
    assert_eq!(
        r[0],
        [
            "case",
            "OMEGA",
            "ZETA",
            "TEND",
            "status",
            "S1.elongation.min",
            "S1.elongation.t_min",
            "message"
        ]
    );
    assert_eq!(r.len(), 7);
    for row in &r[1..] {
        let (w, z): (f64, f64) = (row[1].parse().unwrap(), row[2].parse().unwrap());
        assert_eq!(row[4], "ok");
        // Step of A = 10 g: x_max = A g / w^2 (1 + exp(-pi z / sqrt(1 - z^2))) at t = pi / w_d.
        let wd = w * (1.0 - z * z).sqrt();
        let x = 10.0 * 9.80665 / (w * w)
            * (1.0 + (-std::f64::consts::PI * z / (1.0 - z * z).sqrt()).exp());
        let got: f64 = row[5].parse().unwrap();
        assert!(
            (-got - x).abs() < 2e-4 * x,
            "case {}: {got} against -{x}",
            row[0]
        );
        let t: f64 = row[6].parse().unwrap();
        // Output every 1e-4 s: the sampled peak is within one interval of pi / w_d.
        assert!(
            (t - std::f64::consts::PI / wd).abs() <= 1.0e-4 + 1e-12,
            "case {}: t {t}",
            row[0]
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_local_run_shards_with_gather_and_a_resume_give_the_same_summary_bytes() {
    let d = scratch("same-summary");
    let s = study(&d, "[52.9, 70.0]", "[0.1, 0.224, 0.5]");
    let s = s.to_str().unwrap();
    assert_eq!(sweep(&d, &[s, "-o", "local"]).0, 0);
    let local = std::fs::read(d.join("local/summary.csv")).unwrap();

    for i in 0..3 {
        let shard = format!("{i}/3");
        let (code, err) = sweep(&d, &[s, "-o", "sharded", "--shard", &shard]);
        assert_eq!(code, 0, "{err}");
        assert!(
            err.contains(&format!("shard {i}/3: 2 of 6 cases, 2 to run")),
            "{err}"
        );
        assert!(
            !d.join("sharded/summary.csv").exists(),
            "a shard writes no summary"
        );
    }
    // Shard 1/3 ran cases 2 and 5 (0-based shards, case k in shard (k - 1) mod 3).
    let (code, err) = sweep(&d, &[s, "-o", "sharded", "--gather"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(d.join("sharded/summary.csv")).unwrap(), local);

    // Interrupted: cases 2 and 5 lost their status files (as a case stopped midway has
    // none), the summary is gone. The rerun runs those two only.
    assert_eq!(sweep(&d, &[s, "-o", "resumed"]).0, 0);
    let kept = std::fs::read(d.join("resumed/case-00001/case.toml")).unwrap();
    for c in [2, 5] {
        std::fs::remove_file(d.join(format!("resumed/case-{c:05}/case.toml"))).unwrap();
    }
    std::fs::remove_file(d.join("resumed/summary.csv")).unwrap();
    let (code, err) = sweep(&d, &[s, "-o", "resumed"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("6 cases, 2 to run (4 already done)"), "{err}");
    assert!(err.contains("2 cases run"), "{err}");
    // Case 1 was not run again: its status file (with its own timings) is untouched.
    assert_eq!(
        std::fs::read(d.join("resumed/case-00001/case.toml")).unwrap(),
        kept
    );
    assert_eq!(std::fs::read(d.join("resumed/summary.csv")).unwrap(), local);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_case_gives_the_same_bits_as_hsm_run_with_set() {
    let d = scratch("bits");
    let s = study(&d, "[52.9, 70.0]", "[0.1, 0.224, 0.5]");
    assert_eq!(
        sweep(&d, &[s.to_str().unwrap(), "-o", "out", "--threads", "2"]).0,
        0
    );
    // Case 2 is OMEGA = 52.9, ZETA = 0.224 (grid, last parameter fastest).
    let deck = root().join("decks/studies/dri_step_param.hsm");
    let o = Command::new(HSM)
        .current_dir(&d)
        .args(["run", deck.to_str().unwrap(), "-o", "alone", "-q"])
        .args([
            "--set",
            "OMEGA=52.9",
            "--set",
            "ZETA=0.224",
            "--set",
            "TEND=0.1",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "bodies.csv",
        "nodes.csv",
        "springs.csv",
        "energies.csv",
        "dri_step_param.hsp",
    ] {
        let a = std::fs::read(d.join("out/case-00002").join(f)).unwrap();
        let b = std::fs::read(d.join("alone").join(f)).unwrap();
        assert!(a == b, "{f} differs between the case and hsm run --set");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_case_with_an_input_error_is_a_row_and_the_study_goes_on() {
    let d = scratch("failing");
    // OMEGA = 1e6 makes the deck's DT 1e-5 above the critical step: E298 for that case.
    let s = study(&d, "[1.0e6, 52.9]", "[0.224]");
    let (code, err) = sweep(&d, &[s.to_str().unwrap(), "-o", "out"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("case 1: input-error"), "{err}");
    let text = std::fs::read_to_string(d.join("out/summary.csv")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    assert!(
        lines[1].starts_with("1,1000000,0.224,0.1,input-error,,,"),
        "{}",
        lines[1]
    );
    assert!(lines[1].contains("E298"), "{}", lines[1]);
    assert!(
        lines[1].ends_with("(all of it in case-00001/case.toml)"),
        "{}",
        lines[1]
    );
    let status = std::fs::read_to_string(d.join("out/case-00001/case.toml")).unwrap();
    assert!(
        status.contains("help:"),
        "the status file keeps the whole diagnostic: {status}"
    );
    assert!(
        lines[2].starts_with("2,52.9,0.224,0.1,ok,-0.0"),
        "{}",
        lines[2]
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn gather_names_the_cases_that_have_not_run_and_exits_1() {
    let d = scratch("missing");
    let s = study(&d, "[40.0, 52.9]", "[0.224]");
    let s = s.to_str().unwrap();
    assert_eq!(sweep(&d, &[s, "-o", "out", "--shard", "0/2"]).0, 0);
    let (code, err) = sweep(&d, &[s, "-o", "out", "--gather"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("1 case without a status file (cases 2)"),
        "{err}"
    );
    let text = std::fs::read_to_string(d.join("out/summary.csv")).unwrap();
    assert!(
        text.lines()
            .nth(2)
            .unwrap()
            .starts_with("2,52.9,0.224,0.1,missing,,,")
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_study_file_with_errors_runs_nothing_and_exits_2() {
    let d = scratch("bad-study");
    std::fs::write(
        d.join("bad.toml"),
        "deck = \"none.hsm\"\n[[parameter]]\nname = \"K\"\nvalues = []\n[sampling]\nmethod = \"grid\"\nsamples = 3\n",
    )
    .unwrap();
    let (code, err) = sweep(&d, &["bad.toml"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("bad.toml:2:1: error in parameter[1] (K): values must be a non-empty list"),
        "{err}"
    );
    assert!(
        err.contains("bad.toml:5:1: error in sampling.samples"),
        "{err}"
    );
    assert!(
        err.contains("2 errors in the study file; nothing was run"),
        "{err}"
    );
    assert!(!d.join("bad.out").exists());
    let _ = std::fs::remove_dir_all(&d);
}
