//! Uniaxial three-parameter solid (seed 004, appendix, eq. (31)) against its closed-form
//! creep and relaxation responses (Fluegge, Viscoelasticity, 1967):
//!   creep under a force step F:        r2(t) = F / k2 + (F / k1) (1 - exp(-k1 t / c)),
//!   relaxation under a stretch step R: f(t) = k2 R [k1 + k2 exp(-t / tau)] / (k1 + k2),
//! tau = c / (k1 + k2); the update is stable for any step, and a ligament never pushes.

use hsm::elements::three_parameter::{ThreeParameterSolid, ThreeParameterState};

const SOLID: ThreeParameterSolid = ThreeParameterSolid {
    k1: 2.0e4,
    k2: 5.0e4,
    c: 300.0,
    tension_only: false,
};

#[test]
fn relaxation_under_a_stretch_step_matches_the_closed_form_at_any_step() {
    let r = 2e-3;
    let (k1, k2, c) = (SOLID.k1, SOLID.k2, SOLID.c);
    let tau = c / (k1 + k2);
    // Steps from a tiny fraction of tau to many times tau: the update stays exact.
    for h in [1e-3 * tau, 0.3 * tau, 10.0 * tau, 100.0 * tau] {
        let mut s = ThreeParameterState::default();
        // The step itself, over a ramp of 1e-12 s (the junction cannot move in it).
        SOLID.advance(&mut s, r, 1e-12);
        let mut t = 1e-12;
        for _ in 0..50 {
            let f = SOLID.advance(&mut s, r, h);
            t += h;
            let exact = k2 * r * (k1 + k2 * (-t / tau).exp()) / (k1 + k2);
            assert!(
                (f - exact).abs() < 1e-9 * k2 * r,
                "h/tau {}: t {t}: {f} vs {exact}",
                h / tau
            );
        }
    }
}

/// Largest relative creep error over 0.2 s (13 creep times c / k1) at step h, and the
/// elongation reached.
fn creep(h: f64) -> (f64, f64) {
    let force = 40.0;
    let (k1, k2, c) = (SOLID.k1, SOLID.k2, SOLID.c);
    let mut s = ThreeParameterState::default();
    let mut t = 0.0;
    // The force is held by choosing each step's end elongation so that the end force is
    // F: the update is affine in r2, so two trial updates give it exactly.
    let mut r2 = force / k2;
    SOLID.advance(&mut s, r2, 1e-12);
    let mut worst: f64 = 0.0;
    for _ in 0..(0.2 / h).round() as usize {
        let (mut s0, mut s1) = (s, s);
        let (f0, f1) = (
            SOLID.advance(&mut s0, r2, h),
            SOLID.advance(&mut s1, r2 + 1e-3, h),
        );
        r2 += 1e-3 * (force - f0) / (f1 - f0);
        SOLID.advance(&mut s, r2, h);
        t += h;
        let exact = force / k2 + force / k1 * (1.0 - (-k1 * t / c).exp());
        worst = worst.max((r2 - exact).abs() / exact);
    }
    (worst, r2)
}

#[test]
fn creep_under_a_force_step_matches_the_closed_form_to_second_order() {
    // The model's elongation is piecewise linear over the steps, the closed form's an
    // exponential: the difference is second order in h.
    let (e1, r2) = creep(1e-4);
    let (e2, _) = creep(5e-5);
    assert!(e1 < 5e-6, "relative error {e1:e}");
    assert!(
        (3.5..4.5).contains(&(e1 / e2)),
        "error ratio {} for a halved step",
        e1 / e2
    );
    // Nearly fully crept after 13 creep times (exp(-13.3) of the Kelvin part remains):
    // the compliance tends to 1/k1 + 1/k2.
    let force = 40.0;
    assert!((r2 - force * (1.0 / SOLID.k1 + 1.0 / SOLID.k2)).abs() < 1e-5 * r2);
}

#[test]
fn tension_only_ligament_never_pushes_and_recovers_when_slack() {
    let ligament = ThreeParameterSolid {
        tension_only: true,
        ..SOLID
    };
    let mut s = ThreeParameterState::default();
    // Load, hold to creep the Kelvin part, then release quickly to compression.
    for _ in 0..100 {
        ligament.advance(&mut s, 3e-3, 1e-3);
    }
    let crept = s.kelvin;
    assert!(crept > 0.0);
    let f = ligament.advance(&mut s, -1e-3, 1e-3);
    assert_eq!(f, 0.0);
    // Slack, the Kelvin part recovers as exp(-k1 t / c).
    assert!((s.kelvin - crept * (-SOLID.k1 * 1e-3 / SOLID.c).exp()).abs() < 1e-15);
}
