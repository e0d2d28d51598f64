//! The critical time step estimate is the real stability limit. One damped spring (DRI,
//! zeta = 0.224, the closed form of the predicted-velocity scheme) and the NBDL neck
//! (stiff modes overdamped) run stably at a fixed 0.95 of their system estimate and go
//! unstable at 1.05. The estimate at t = 0 does not hold through large motion: the
//! hexapod chain, whose head turns through 7 rad, goes unstable late at a fixed 0.9 of
//! it; `hsm run` re-estimates on the deformed geometry and, with DT blank, follows the
//! estimate, which brings the chain to the peer's reference answer in under 500 steps.

use hsm::deck::read_file;
use hsm::solver::{CentralDifference, summary};
use std::path::Path;

/// Largest |elongation| of any spring over `duration`, stepping at `factor` times the
/// system estimate (non-finite counts as infinite).
fn largest_deformation(deck: &str, factor: f64, duration: f64) -> f64 {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("decks")
        .join(deck);
    let model = read_file(&path).unwrap_or_else(|e| panic!("{e}")).model;
    let dt = factor * summary(&model).time_step.system;
    let mut s = CentralDifference::new(&model, dt);
    let mut largest: f64 = 0.0;
    for _ in 0..(duration / dt) as usize {
        s.step();
        for (o, sp) in s.spring_outs().zip(&model.springs) {
            let e = (o.length - sp.free_length).abs();
            largest = largest.max(if e.is_finite() { e } else { f64::INFINITY });
        }
        if largest.is_infinite() {
            break;
        }
    }
    largest
}

/// Stable at `below` of the estimate (deformations within 50 % of a run at half the
/// estimate) and unstable at 1.05 (deformations beyond `growth` times it).
fn limit_is_sharp(deck: &str, below: f64, duration: f64, growth: f64) {
    let reference = largest_deformation(deck, 0.5, duration);
    let stable = largest_deformation(deck, below, duration);
    let above = largest_deformation(deck, 1.05, duration);
    eprintln!(
        "{deck}: largest deformation {reference:.4e} at 0.5, {stable:.4e} at {below}, {above:.4e} at 1.05"
    );
    assert!(
        (stable - reference).abs() < 0.5 * reference,
        "{deck}: {below} of the estimate is not stable"
    );
    assert!(
        above > growth * reference,
        "{deck}: 1.05 of the estimate is still stable"
    );
}

#[test]
fn dri_model_is_stable_below_its_estimate_and_unstable_above() {
    // Unstable, the mass swings through the seat: the axial spring then passes through
    // zero length, which bounds the motion near its free length (0.1 m).
    limit_is_sharp("dri_halfsine_10g_100ms.hsm", 0.95, 30.0, 2.0);
}

#[test]
fn hexapod_chain_needs_the_re_estimate_and_reaches_the_reference_with_it() {
    // A fixed 0.85 of the t = 0 estimate is fine, a fixed 0.9 is not once deformed.
    let reference = largest_deformation("chain_n8.hsm", 0.5, 0.25);
    let at_085 = largest_deformation("chain_n8.hsm", 0.85, 0.25);
    let at_090 = largest_deformation("chain_n8.hsm", 0.9, 0.25);
    eprintln!(
        "chain_n8.hsm: largest deformation {reference:.4e} at 0.5, {at_085:.4e} at 0.85, {at_090:.4e} at 0.9"
    );
    assert!((at_085 - reference).abs() < 0.05 * reference);
    assert!(at_090 > 2.0 * reference);
    // With DT blank and the stability bound alone (DTTOL = 0), the run follows the
    // estimate on the deformed geometry: the peer reference at t = 0.25 s (MuJoCo RK4,
    // tests/reference) is head x = -1.7720991 m, head rotation 7.4310527 rad. The
    // followed step, 0.9 of an estimate of 5.6e-4 or more, stays above DTOUT = 5e-4, on whose 500
    // instants the steps land: at most one step per output interval.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/chain_n8.hsm");
    let mut model = read_file(&path).unwrap().model;
    model.solution.dt = None;
    model.solution.dt_tolerance = 0.0;
    let report = hsm::solver::run(&model, &mut hsm::output::Discard, &mut |_, _| {}).unwrap();
    let head = &report.state.bodies[8];
    eprintln!(
        "chain_n8.hsm, DT blank: {} steps, {} step changes; head x {:.6}, rotation {:.6}",
        report.state.step, report.step_control.changes, head.position.x, head.planar_angles[1]
    );
    assert!(report.step_control.changes >= 1 && report.state.step <= 500);
    assert!((head.position.x + 1.7720991).abs() < 1e-3);
    assert!((head.planar_angles[1] - 7.4310527).abs() < 1e-2);
}

#[test]
fn overdamped_neck_is_stable_below_its_estimate_and_unstable_above() {
    limit_is_sharp("nbdl_neck_1635.hsm", 0.95, 0.03, 100.0);
}
