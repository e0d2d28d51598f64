//! Enderle's linear muscle (seed 001, eqs. (3)-(4)) against closed forms:
//! isometric (x1 = v1 = 0) response to a step of active-state tension F:
//!   x2(t) = F / (K_SE + K_LT) (1 - exp(-t / tau)),  tau = (B1 + B2) / (K_SE + K_LT),
//!   T(t) = B2 dx2/dt + K_SE x2 = F / (K_SE + K_LT) [K_SE + (B2 / tau - K_SE) exp(-t / tau)];
//! and with F = 0 the passive law of a ligament: a slow stretch e gives
//! T = K_SE K_LT / (K_SE + K_LT) e, and a shortening gives no tension.

use hsm::elements::muscle::{LinearMuscle, MuscleState};

// Parameters of the order of Enderle's rectus eye muscle, scaled (N/m, N s/m).
const MUSCLE: LinearMuscle = LinearMuscle {
    k_se: 125.0,
    k_lt: 32.0,
    b1: 2.0,
    b2: 0.5,
};

#[test]
fn isometric_step_of_active_tension_matches_the_closed_form_at_any_step() {
    let f = 5.0;
    let (kse, klt, b1, b2) = (MUSCLE.k_se, MUSCLE.k_lt, MUSCLE.b1, MUSCLE.b2);
    let tau = (b1 + b2) / (kse + klt);
    for h in [1e-4 * tau, 0.1 * tau, 5.0 * tau] {
        let mut s = MuscleState::default();
        // The step of F over a ramp of 1e-12 s.
        MUSCLE.advance(&mut s, 0.0, 0.0, f, 1e-12);
        let mut t = 1e-12;
        for _ in 0..40 {
            let tension = MUSCLE.advance(&mut s, 0.0, 0.0, f, h);
            t += h;
            let x2 = f / (kse + klt) * (1.0 - (-t / tau).exp());
            let exact = f / (kse + klt) * (kse + (b2 / tau - kse) * (-t / tau).exp());
            assert!(
                (s.node - x2).abs() < 1e-9 * f / (kse + klt),
                "h/tau {}: node {} vs {x2}",
                h / tau,
                s.node
            );
            assert!(
                (tension - exact).abs() < 1e-9 * f,
                "h/tau {}: t {t}: {tension} vs {exact}",
                h / tau
            );
        }
    }
}

#[test]
fn passive_muscle_follows_the_ligament_law_and_never_pushes() {
    let (kse, klt) = (MUSCLE.k_se, MUSCLE.k_lt);
    let keff = kse * klt / (kse + klt);
    let tau = (MUSCLE.b1 + MUSCLE.b2) / (kse + klt);
    // A stretch slow against tau: rate 1e-4 m/s, tau = 0.016 s.
    let (rate, h) = (1e-4, 1e-3);
    let mut s = MuscleState::default();
    let mut e = 0.0;
    for _ in 0..5000 {
        e += rate * h;
        let tension = MUSCLE.advance(&mut s, e, rate, 0.0, h);
        // Quasi-static up to the viscous lag, which is rate times a time of order tau.
        if e > 100.0 * rate * tau {
            assert!(
                (tension - keff * e).abs() < 0.05 * keff * e,
                "e {e}: {tension} vs {}",
                keff * e
            );
        }
    }
    // Held: the lag relaxes and the static law holds to round-off.
    let mut tension = 0.0;
    for _ in 0..2000 {
        tension = MUSCLE.advance(&mut s, e, 0.0, 0.0, h);
    }
    assert!((tension - keff * e).abs() < 1e-9 * keff * e);
    // Shortened below its rest length, the passive muscle carries nothing.
    for _ in 0..200 {
        tension = MUSCLE.advance(&mut s, -1e-3, 0.0, 0.0, h);
    }
    assert_eq!(tension, 0.0);
}
