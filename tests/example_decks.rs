//! The element example decks of decks/ run end to end (deck -> model -> run), each
//! against the closed form its header quotes. The states are captured at every CSV
//! output time by a sink of this test.

mod capture;

use capture::Capture;
use hsm::model::Model;
use hsm::state::{State, Termination};
use std::path::Path;

fn run(deck: &str) -> (Model, Vec<State>) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("decks")
        .join(deck);
    let model = hsm::deck::read_file(&path)
        .unwrap_or_else(|e| panic!("{deck}: {e:?}"))
        .model;
    let mut capture = Capture::default();
    hsm::solver::run(&model, &mut capture, &mut |_, _| {}).unwrap();
    assert_eq!(capture.ended, Some(Termination::Normal), "{deck}");
    (model, capture.states)
}

/// Index of a family's channel in its `FamilyOutput`.
fn channel(state: &State, family: &str, name: &str) -> (usize, usize) {
    let f = state
        .elements
        .iter()
        .position(|f| f.name == family)
        .unwrap_or_else(|| panic!("no {family} family"));
    let c = state.elements[f]
        .channels
        .iter()
        .position(|c| c.name == name)
        .unwrap_or_else(|| panic!("no {family} channel {name}"));
    (f, c)
}

/// decks/beam_cantilever.hsm: the tip of a five-beam cantilever under a 10 N load,
/// ramped then held, oscillates about the static Timoshenko deflection
/// P L^3 / (3 E I) + P L / (G A_s) = 7.1452e-3 m (the deck header's values).
#[test]
fn beam_cantilever_deck_sags_by_the_static_deflection() {
    let (model, states) = run("beam_cantilever.hsm");
    let (p, l, e, b, g) = (10.0, 0.5, 70e9, 0.01, 26e9);
    let i = b * b * b * b / 12.0;
    let exact = p * l * l * l / (3.0 * e * i) + p * l / (g * 5.0 / 6.0 * b * b);
    let tip = model.bodies.len() - 1;
    let held: Vec<f64> = states
        .iter()
        .filter(|s| s.time >= 0.2)
        .map(|s| s.bodies[tip].position.z - model.bodies[tip].position.z)
        .collect();
    let mean = held.iter().sum::<f64>() / held.len() as f64;
    eprintln!("tip mean {mean:e} vs -{exact:e}");
    assert!(
        (mean + exact).abs() < 0.01 * exact,
        "mean sag {mean} vs {exact}"
    );
}

/// decks/spring6_bushing.hsm: the coupled spring is massless, so at every instant the
/// base's reaction plus the applied force equals the head's mass times its acceleration
/// (Newton's second law for the pair).
#[test]
fn spring6_bushing_deck_transmits_the_load_to_the_base() {
    let (model, states) = run("spring6_bushing.hsm");
    let load = &model.loads[0];
    let m = model.bodies[1].mass;
    let mut worst: f64 = 0.0;
    let mut peak: f64 = 0.0;
    for s in &states {
        let applied = load.function.eval(&model.curves, s.time);
        let mut sum = s.bodies[0].reaction_force;
        sum[load.dof] += applied;
        let residual = sum - m * s.bodies[1].acceleration;
        worst = worst.max(residual.norm());
        peak = peak.max(applied.abs());
    }
    eprintln!("momentum residual {worst:e} N, peak load {peak}");
    assert!(peak > 499.0);
    assert!(worst < 1e-9 * peak, "residual {worst}");
}

/// decks/disc_motion_segment.hsm: 1.5 N m of flexion held on a disc whose flexion fit is
/// M = 0.5 X + 6 X^2: X = (-0.5 + sqrt(0.25 + 36)) / 12 = 0.46007 rad at rest.
#[test]
fn disc_deck_flexes_to_the_root_of_its_fit() {
    let (_, states) = run("disc_motion_segment.hsm");
    let last = states.last().unwrap();
    let (f, x) = channel(last, "disc", "flexion");
    let (_, m) = channel(last, "disc", "flexion_moment");
    let exact = (-0.5 + (0.25f64 + 4.0 * 6.0 * 1.5).sqrt()) / 12.0;
    let v = last.elements[f].element(0);
    eprintln!("flexion {} vs {exact}, moment {}", v[x], v[m]);
    assert!((v[x] - exact).abs() < 2e-3 * exact);
    assert!((v[m] - 1.5).abs() < 2e-3 * 1.5);
}

/// decks/ligament_creep.hsm: a 0.01 kg body pulled by 50 N through a three-parameter
/// solid: its elongation against the exact solution of the mass-solid equations
/// (`analytic::three_parameter_hanging_mass`), whose long-time limit is the header's
/// creep curve.
#[test]
fn ligament_deck_creeps_as_the_mass_solid_solution() {
    let (_, states) = run("ligament_creep.hsm");
    let (k1, k2, c, m, f) = (2e4, 5e4, 300.0, 0.01, 50.0);
    let (fam, e) = channel(&states[0], "solid3", "elongation");
    let mut worst: f64 = 0.0;
    for s in &states {
        let (exact, _) = hsm::analytic::three_parameter_hanging_mass(m, k1, k2, c, f, s.time);
        worst = worst.max((s.elements[fam].element(0)[e] - exact).abs());
    }
    let creep = f / k2 + f / k1;
    eprintln!("creep error {:e} of the creep limit", worst / creep);
    assert!(worst < 1e-3 * creep);
}

/// decks/muscle_isometric.hsm: tension of a muscle held isometric after a 5 N step of
/// active tension, T = F / K [K_SE + (B2 / tau - K_SE) exp(-t / tau)] (seed 001).
#[test]
fn muscle_deck_follows_the_isometric_closed_form() {
    let (_, states) = run("muscle_isometric.hsm");
    let (fam, force) = channel(&states[0], "muscle", "force");
    let mut worst: f64 = 0.0;
    for s in states.iter().filter(|s| s.time > 0.0) {
        let exact = hsm::analytic::enderle_isometric_tension(125.0, 32.0, 2.0, 0.5, 5.0, s.time);
        worst = worst.max((s.elements[fam].element(0)[force] - exact).abs() / 5.0);
    }
    eprintln!("isometric error {worst:e} of F");
    assert!(worst < 1e-9);
}
