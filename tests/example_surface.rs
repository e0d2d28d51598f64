//! decks/head_on_headrest.hsm run end to end (deck -> model -> run): a 4.5 kg head at
//! 2 m/s onto a foam head restraint (k = 2e4 N/m, zeta = 0.15), against the closed form
//! of the linear contact oscillator with its force clipped at zero (the deck's header,
//! docs/theory.md, section 17): rebound speed e v0 with
//! e = exp(-zeta / sqrt(1 - zeta^2) atan2(2 zeta sqrt(1 - zeta^2), 2 zeta^2 - 1)),
//! peak normal force max over t of k d + c d' with d = v0 / omega_d exp(-zeta omega t)
//! sin(omega_d t); and the node that passes over the restraint's edge never touches it.

mod capture;

use capture::Capture;
use hsm::state::Termination;
use std::path::Path;

const K: f64 = 2.0e4;
const M: f64 = 4.5;
const C: f64 = 90.0;
const V0: f64 = 2.0;

/// Peak of k d + c d' over the contact, the closed-form d(t) sampled every 10 ns.
fn peak_force() -> f64 {
    let omega = (K / M).sqrt();
    let zeta = C / (2.0 * (K * M).sqrt());
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    (0..5_000_000)
        .map(|i| {
            let t = i as f64 * 1e-8;
            let decay = (-zeta * omega * t).exp();
            let d = V0 / wd * decay * (wd * t).sin();
            let rate = V0 * decay * ((wd * t).cos() - zeta * omega / wd * (wd * t).sin());
            K * d + C * rate
        })
        .fold(0.0, f64::max)
}

#[test]
fn head_on_headrest_deck_rebounds_and_peaks_as_the_clipped_contact_oscillator() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/head_on_headrest.hsm");
    let model = hsm::deck::read_file(&path).unwrap().model;
    let mut capture = Capture::default();
    hsm::solver::run(&model, &mut capture, &mut |_, _| {}).unwrap();
    assert_eq!(capture.ended, Some(Termination::Normal));
    let states = &capture.states;
    let fam = states[0]
        .elements
        .iter()
        .position(|f| f.name == "surface")
        .expect("surface family");
    let normal = states[0].elements[fam]
        .channels
        .iter()
        .position(|c| c.name == "normal_force")
        .unwrap();
    let peak = states
        .iter()
        .map(|s| s.elements[fam].element(0)[normal])
        .fold(0.0, f64::max);
    let beside = states
        .iter()
        .map(|s| s.elements[fam].element(1)[normal].abs())
        .fold(0.0, f64::max);
    let last = states.last().unwrap();
    let rebound = last.bodies[1].velocity.x;
    let zeta = C / (2.0 * (K * M).sqrt());
    let w = (1.0 - zeta * zeta).sqrt();
    let e = (-zeta / w * (2.0 * zeta * w).atan2(2.0 * zeta * zeta - 1.0)).exp();
    let exact_peak = peak_force();
    let (rebound_error, peak_error) = (
        (rebound - e * V0).abs() / (e * V0),
        (peak - exact_peak).abs() / exact_peak,
    );
    eprintln!(
        "headrest: rebound {rebound:.6} vs {:.6} ({rebound_error:.2e}), peak {peak:.4} N vs \
         {exact_peak:.4} N ({peak_error:.2e})",
        e * V0
    );
    assert!(rebound_error < 5e-4, "{rebound_error:e}");
    // The CSV samples every 0.1 ms: the peak falls between samples by up to
    // (omega 0.05 ms)^2 / 2 of its value.
    assert!(peak_error < 5e-4, "{peak_error:e}");
    assert_eq!(beside, 0.0);
    // Pushed along the line through its centre: the head does not turn.
    assert!(last.bodies[1].angular_velocity.norm() < 1e-9);
}
