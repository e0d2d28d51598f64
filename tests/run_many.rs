//! `hsm run D1 D2 ...`: the decks run in parallel, each into its own folder, the same
//! results as one at a time, one summary line each (on stdout; diagnostics on
//! stderr), exit status the worst.

use std::path::{Path, PathBuf};
use std::process::Command;

const HSM: &str = env!("CARGO_BIN_EXE_hsm");

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hsm-runmany-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Exit status, stdout (summaries) and stderr (diagnostics).
fn run(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let o = Command::new(HSM)
        .current_dir(dir)
        .arg("run")
        .args(args)
        .env("CI", "true")
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn several_decks_run_into_their_own_folders_with_the_results_of_single_runs() {
    let d = scratch("ok");
    let a = root().join("decks/dri_step.hsm");
    let b = root().join("decks/dri_halfsine_10g_100ms.hsm");
    let (code, out, err) = run(
        &d,
        &[a.to_str().unwrap(), b.to_str().unwrap(), "-o", "many"],
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.matches("30000 steps of 1.0000e-5").count(), 2, "{out}");
    assert!(
        out.ends_with("2 decks: 2 ran, 0 failed, 0 with input errors; exit status 0\n"),
        "{out}"
    );
    assert!(err.is_empty(), "{err}");
    assert_eq!(run(&d, &[a.to_str().unwrap(), "-o", "alone"]).0, 0);
    for f in ["bodies.csv", "springs.csv", "energies.csv"] {
        assert!(
            std::fs::read(d.join("many/dri_step.out").join(f)).unwrap()
                == std::fs::read(d.join("alone").join(f)).unwrap(),
            "{f}"
        );
    }
    assert!(
        d.join("many/dri_halfsine_10g_100ms.out/bodies.csv")
            .is_file()
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn the_exit_status_is_the_worst_and_every_deck_is_reported() {
    let d = scratch("worst");
    std::fs::write(
        d.join("broken.hsm"),
        "*TITLE\nbroken\n*CONTROL\n     -1.0\n*END\n",
    )
    .unwrap();
    let a = root().join("decks/dri_step.hsm");
    let (code, out, err) = run(&d, &[a.to_str().unwrap(), "broken.hsm"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("broken.hsm:"), "{err}");
    assert!(out.contains("dri_step.hsm: 30000 steps"), "{out}");
    assert!(
        out.contains("2 decks: 1 ran, 0 failed, 1 with input errors; exit status 2"),
        "{out}"
    );
    assert!(d.join("dri_step.out/bodies.csv").is_file());
    // --set applies to every deck: a name one deck lacks is its input error (E138).
    let p = root().join("decks/studies/dri_step_param.hsm");
    let (code, _, err) = run(
        &d,
        &[
            p.to_str().unwrap(),
            a.to_str().unwrap(),
            "--set",
            "ZETA=0.3",
            "-o",
            "set",
        ],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("E138"), "{err}");
    assert!(
        d.join("set/dri_step_param.out/bodies.csv").is_file(),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn two_decks_of_one_stem_are_refused_before_anything_runs() {
    let d = scratch("stems");
    std::fs::create_dir_all(d.join("x")).unwrap();
    std::fs::copy(root().join("decks/dri_step.hsm"), d.join("x/dri_step.hsm")).unwrap();
    let a = root().join("decks/dri_step.hsm");
    let (code, _, err) = run(&d, &[a.to_str().unwrap(), "x/dri_step.hsm"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("would all write dri_step.out"), "{err}");
    assert!(!d.join("dri_step.out").exists());
    let _ = std::fs::remove_dir_all(&d);
}
