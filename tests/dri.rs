//! Dynamic Response Index (Stech & Payne, AMRL-TR-66-157, 1969): a single-degree-of-
//! freedom spinal model x'' + 2 zeta omega x' + omega^2 x = a_seat(t), omega = 52.9 rad/s,
//! zeta = 0.224, DRI = omega^2 x_max / g. Reference values from shared/data/README.md:
//! a step of A g gives 1.4857 A (closed form); half-sines (RK4, dt = 1 us) 10 g 100 ms:
//! 13.372, 20 g 50 ms: 20.885, 15 g 200 ms: 17.656. Each shipped deck must reproduce
//! its value to 0.1 %.

use hsm::analytic::dri_step;
use hsm::deck::read_file;
use hsm::solver::CentralDifference;
use std::path::Path;

/// DRI of a shipped deck, and the largest relative energy balance error along the run.
fn dri_of(deck: &str) -> (f64, f64) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("decks")
        .join(deck);
    let model = read_file(&path).unwrap_or_else(|e| panic!("{e}")).model;
    let omega2 = match model.springs[0].law {
        hsm::model::SpringLaw::Linear { stiffness } => stiffness / model.bodies[1].mass,
        _ => unreachable!("the DRI decks use a linear spring"),
    };
    let dt = model.solution.dt.expect("the DRI decks give the step");
    let steps = (model.solution.end_time / dt).round() as u64;
    let mut s = CentralDifference::new(&model, dt);
    let mut max_compression: f64 = 0.0;
    let mut worst_balance: f64 = 0.0;
    for _ in 0..steps {
        s.step();
        let o = &s.spring_out(0);
        max_compression = max_compression.max(model.springs[0].free_length - o.length);
        if s.step.is_multiple_of(100) {
            let e = s.energies();
            let scale = e.kinetic.abs() + e.internal + e.damping + e.reaction_work.abs();
            worst_balance = worst_balance.max(e.balance_error.abs() / scale);
        }
    }
    (
        omega2 * max_compression / model.solution.g_unit,
        worst_balance,
    )
}

fn assert_dri(deck: &str, expected: f64) {
    let (dri, balance) = dri_of(deck);
    let rel = (dri - expected).abs() / expected;
    eprintln!(
        "{deck}: DRI {dri:.5} against {expected:.5} ({rel:.2e} relative); energy balance {balance:.2e}"
    );
    assert!(rel < 1e-3, "{deck}: DRI {dri} against {expected}");
    assert!(balance < 1e-4, "{deck}: energy balance error {balance:e}");
}

#[test]
fn dri_step_10g_equals_closed_form_1_4857_a() {
    assert_dri("dri_step.hsm", dri_step(10.0, 0.224));
}

#[test]
fn dri_half_sine_10g_100ms_is_13_372() {
    assert_dri("dri_halfsine_10g_100ms.hsm", 13.372);
}

#[test]
fn dri_half_sine_20g_50ms_is_20_885() {
    assert_dri("dri_halfsine_20g_50ms.hsm", 20.885);
}

#[test]
fn dri_half_sine_15g_200ms_is_17_656() {
    assert_dri("dri_halfsine_15g_200ms.hsm", 17.656);
}
