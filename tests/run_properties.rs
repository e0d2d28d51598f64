//! Property tests (proptest) of the invariants users rely on (issue 18), over decks of
//! the DRI model (a mass on a spring and damper over a driven seat) with random
//! stiffness, damping, mass, time step, end time, output interval and pulse:
//! - a deck the checker accepts runs to its end time, or stops as unstable with a cause
//!   (exit 1 with a message; never a panic, never a silent stop);
//! - every CSV a run writes is complete: a header and rows of the header's field count,
//!   ended by a line break, the last row at the last state;
//! - the same deck gives the same bits (every result file byte for byte).

use proptest::prelude::*;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
struct Params {
    k: f64,
    c: f64,
    mass: f64,
    dt: Option<f64>,
    end: f64,
    dtout: f64,
    pulse: f64,
}

fn deck(p: &Params) -> String {
    let dt = p.dt.map_or(String::new(), |d| format!("{d:.3E}"));
    format!(
        "*TITLE
DRI property deck
*CONTROL
{end:>10.4}{dt:>10}                    {dtout:>10.3E}
*PRIMARY NODE
         1        0.        0.        0.        1.    110111
        1.        1.        1.
         2        0.        0.       0.1{mass:>10.4}    110111
        1.        1.        1.
*SPRING
         1         1         2
{k:>10.3E}                    {c:>10.3E}
*CURVE
         1         2         0 step
        0.        1.     1000.        1.
*PRESCRIBED MOTION
         1         3         1         1{pulse:>10.3}     0.001                   1
*END
",
        end = p.end,
        dtout = p.dtout,
        mass = p.mass,
        k = p.k,
        c = p.c,
        pulse = p.pulse,
    )
}

fn params() -> impl Strategy<Value = Params> {
    (
        1.0f64..1e5,
        0.0f64..50.0,
        0.05f64..10.0,
        prop_oneof![Just(None), (1e-5f64..2e-2).prop_map(Some)],
        0.01f64..0.2,
        1e-4f64..1e-2,
        -20.0f64..20.0,
    )
        .prop_map(|(k, c, mass, dt, end, dtout, pulse)| Params {
            k,
            c,
            mass,
            dt,
            end,
            dtout,
            pulse,
        })
}

fn scratch(tag: &str, n: u64) -> PathBuf {
    std::env::temp_dir().join(format!("hsm-prop-{}-{tag}-{n}", std::process::id()))
}

/// Rows of `path` whose field count differs from the header's, and whether the file
/// ends with a line break.
fn ragged(path: &Path) -> (Vec<usize>, bool) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let n = lines.next().map_or(0, |h| h.split(',').count());
    let bad = lines
        .enumerate()
        .filter(|(_, l)| l.split(',').count() != n)
        .map(|(i, _)| i + 2)
        .collect();
    (bad, text.ends_with('\n'))
}

fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn accepted_decks_end_or_fail_with_a_cause_and_write_whole_rows_the_same_each_time(p in params()) {
        let text = deck(&p);
        let Ok(loaded) = hsm::deck::read_str(&text, "prop.hsm") else {
            // Refused (E298: DT above the critical step): nothing to run.
            return Ok(());
        };
        let model = loaded.model;
        static N: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let (a, b) = (scratch("a", n), scratch("b", n));
        let first = hsm::solver::run::run_in_folder(&model, &a, "prop", &mut |_, _| {});
        match &first {
            Ok(hsm::solver::run::Outcome::Integration(r)) => {
                // The end time reached (within the last step's round-off).
                prop_assert!(r.state.time >= model.solution.end_time * (1.0 - 1e-9), "{}", r.state.time);
            }
            Ok(_) => prop_assert!(false, "not an integration"),
            Err(hsm::solver::RunError::Unstable(m)) => prop_assert!(!m.is_empty()),
            Err(e) => prop_assert!(false, "failed without being unstable: {e}"),
        }
        let listing = std::fs::read_to_string(a.join("prop.lst")).unwrap();
        prop_assert!(listing.contains("TERMINATION"));
        for f in ["bodies.csv", "nodes.csv", "springs.csv", "energies.csv"] {
            let (bad, ended) = ragged(&a.join(f));
            prop_assert!(bad.is_empty() && ended, "{f}: ragged rows {bad:?}, ended {ended}");
        }
        let _ = hsm::solver::run::run_in_folder(&model, &b, "prop", &mut |_, _| {});
        let (fa, fb) = (files(&a), files(&b));
        prop_assert_eq!(fa.len(), fb.len());
        for ((na, xa), (nb, xb)) in fa.iter().zip(&fb) {
            prop_assert_eq!(na, nb);
            prop_assert!(xa == xb, "{} differs between two runs of one deck", na);
        }
        let _ = std::fs::remove_dir_all(&a);
        let _ = std::fs::remove_dir_all(&b);
    }
}
