//! The example decks of the solution modes of *CONTROL card 3 (issue 6) run end to end
//! against the DRI model's closed form (shared/data/README.md, 'Closed-form
//! references': DRI = A (1 + exp(-pi zeta / sqrt(1 - zeta^2))) = 14.857 for a 10 g
//! step, omega = 52.9 rad/s, zeta = 0.224): decks/dri_step_implicit.hsm (MODE
//! IMPLICIT, DT 1E-3 s) and decks/dri_seated_1g.hsm (EQUIL = 1 under gravity: the
//! mass starts sagged by m g / k and at rest). The modal, static and Runge-Kutta decks
//! have their own tests (modal_deck.rs, static_solution.rs, runge_kutta.rs).

mod capture;

use capture::Capture;
use hsm::model::Analysis;
use hsm::state::Termination;
use std::path::Path;

const DRI: f64 = 14.857;
const OMEGA: f64 = 52.9;
const G: f64 = 9.80665;

fn run(deck: &str) -> (hsm::model::Model, Capture) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("decks")
        .join(deck);
    let model = hsm::deck::read_file(&path).unwrap().model;
    let mut capture = Capture::default();
    hsm::solver::run(&model, &mut capture, &mut |_, _| {}).unwrap();
    assert_eq!(capture.ended, Some(Termination::Normal));
    (model, capture)
}

#[test]
fn implicit_dri_deck_gives_the_closed_form_dri() {
    let (model, c) = run("dri_step_implicit.hsm");
    assert!(matches!(model.solution.analysis, Analysis::Implicit(_)));
    assert_eq!(c.states.len(), 301, "one state per 1E-3 s step and t = 0");
    let compression = c
        .states
        .iter()
        .map(|s| -s.springs[0].elongation)
        .fold(0.0, f64::max);
    let dri = OMEGA * OMEGA * compression / G;
    println!("implicit DRI {dri:.5} vs {DRI}");
    assert!((dri - DRI).abs() / DRI < 1e-3);
}

#[test]
fn seated_dri_deck_starts_at_rest_on_its_sag_and_gives_the_closed_form_dri() {
    let (model, c) = run("dri_seated_1g.hsm");
    assert!(matches!(
        model.solution.analysis,
        Analysis::Explicit {
            equilibrium: Some(_)
        }
    ));
    let sag = G / (OMEGA * OMEGA);
    let first = &c.states[0];
    let start = -first.springs[0].elongation;
    println!(
        "sag at t = 0: {start:.8e} m vs m g / k = {sag:.8e}; mass velocity {:.1e} m/s",
        first.bodies[1].velocity.z
    );
    assert!((start - sag).abs() / sag < 1e-8);
    assert!(first.bodies[1].velocity.norm() < 1e-12);
    let compression = c
        .states
        .iter()
        .map(|s| -s.springs[0].elongation)
        .fold(0.0, f64::max);
    let dri = OMEGA * OMEGA * (compression - sag) / G;
    println!("seated DRI {dri:.5} vs {DRI}");
    assert!((dri - DRI).abs() / DRI < 1e-3);
}
