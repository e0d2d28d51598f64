//! Implicit Newmark integration (issue 6) against closed forms and the explicit solver:
//! the average-acceleration rule's exact discrete solution of an undamped oscillator
//! (x_n = cos(n phi), tan(phi / 2) = omega h / 2), its energy conservation on a stiff
//! system at a thousand times the explicit limit (where the explicit solver fails), the
//! DRI deck, the peer hexapod chain at ten times the explicit critical step (the head
//! spins 7.4 rad), numerical damping with gamma > 1/2 against the amplification matrix,
//! and the solution card.

use hsm::builder::ModelBuilder;
use hsm::model::{Analysis, ImplicitRequest, Mat3, Model, NodeRef, Vec3};
use hsm::output::{Discard, ResultSink};
use hsm::solver::newmark::run_implicit;
use hsm::state::{Due, State, Summary, Termination};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every state a run hands its writers.
#[derive(Default)]
struct Keep(Vec<State>);

impl ResultSink for Keep {
    fn begin(&mut self, _: &Model, _: &Summary) -> std::io::Result<()> {
        Ok(())
    }
    fn record(&mut self, s: &State, _: Due) -> std::io::Result<()> {
        self.0.push(s.clone());
        Ok(())
    }
    fn finish(&mut self, _: &State, _: &Termination) -> std::io::Result<()> {
        Ok(())
    }
}

/// One mass on a spring to a fixed body, along x only, released from x0.
fn oscillator(k: f64, m: f64, x0: f64, h: f64, end: f64) -> Model {
    let mut mb = ModelBuilder::new("oscillator", end, Some(h));
    let base = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[base].fixed = [true; 6];
    let b = mb.body(Vec3::new(1.0 + x0, 0.0, 0.0), m, Mat3::identity());
    mb.model.bodies[b].fixed = [false, true, true, true, true, true];
    let s = mb.spring(NodeRef::Primary(base), NodeRef::Primary(b), k, 0.0);
    mb.model.springs[s].free_length = 1.0;
    mb.model.solution.output_interval = h;
    mb.model.solution.print_interval = h;
    mb.model.solution.plot_interval = h;
    mb.build()
}

/// Average acceleration on an undamped oscillator released from x0 at rest (e.g.
/// Hughes, The Finite Element Method, section 9.3): the discrete solution is exactly
/// x_n = x0 cos(n phi) with tan(phi / 2) = omega h / 2, at any step (here omega h = 1.5).
#[test]
fn average_acceleration_oscillator_follows_its_discrete_closed_form() {
    let (k, m, x0): (f64, f64, f64) = (400.0, 1.0, 0.01);
    let omega: f64 = (k / m).sqrt();
    let h = 1.5 / omega;
    let model = oscillator(k, m, x0, h, 40.0 * h);
    let mut keep = Keep::default();
    run_implicit(
        &model,
        &ImplicitRequest::default(),
        &mut keep,
        &mut |_, _| {},
    )
    .unwrap();
    let phi = 2.0 * (0.5 * omega * h).atan();
    let mut worst = 0.0f64;
    for (n, s) in keep.0.iter().enumerate() {
        let x = s.bodies[1].position.x - 1.0;
        worst = worst.max((x - x0 * (n as f64 * phi).cos()).abs() / x0);
    }
    println!(
        "{} states: worst |x_n - x0 cos(n phi)| / x0 = {worst:.2e}",
        keep.0.len()
    );
    assert_eq!(keep.0.len(), 41);
    assert!(worst < 1e-12, "{worst:e}");
}

/// A stiff two-mass chain (omega_max h = 1000, a thousand times past the explicit limit
/// omega h = 2): the explicit solver blows up, the average-acceleration rule keeps the
/// total energy of the undamped linear system to round-off (unconditional stability).
#[test]
fn stiff_chain_is_stable_at_a_thousand_times_the_explicit_limit() {
    let mut mb = ModelBuilder::new("stiff", 1.0, Some(1e-3));
    let base = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[base].fixed = [true; 6];
    let a = mb.body(Vec3::new(1.0, 0.0, 0.0), 1.0, Mat3::identity());
    let b = mb.body(Vec3::new(2.0, 0.0, 0.0), 1e-6, Mat3::identity());
    for body in [a, b] {
        mb.model.bodies[body].fixed = [false, true, true, true, true, true];
    }
    mb.spring(NodeRef::Primary(base), NodeRef::Primary(a), 100.0, 0.0);
    // omega of the light mass on the stiff spring: sqrt(1e6 / 1e-6) = 1e6 rad/s.
    mb.spring(NodeRef::Primary(a), NodeRef::Primary(b), 1e6, 0.0);
    mb.model.bodies[a].velocity = Vec3::new(0.5, 0.0, 0.0);
    mb.model.solution.output_interval = 1e-3;
    let model = mb.build();
    let mut keep = Keep::default();
    let (stats, _) = run_implicit(
        &model,
        &ImplicitRequest::default(),
        &mut keep,
        &mut |_, _| {},
    )
    .unwrap();
    let e0 = keep.0[0].energies.kinetic + keep.0[0].energies.internal;
    let drift = keep
        .0
        .iter()
        .map(|s| ((s.energies.kinetic + s.energies.internal) - e0).abs() / e0)
        .fold(0.0, f64::max);
    println!(
        "implicit: {} steps, {} iterations, energy drift {drift:.2e}",
        stats.steps, stats.iterations
    );
    assert!(drift < 1e-9, "{drift:e}");
    let explicit = hsm::solver::run(&model, &mut Discard, &mut |_, _| {});
    assert!(
        explicit.is_err(),
        "the explicit solver cannot take this step"
    );
}

/// The shipped DRI deck (10 g step; DRI = 14.857 in closed form, shared/data/README.md)
/// with MODE IMPLICIT at DT = 1E-3 s, a hundred times the deck's explicit step: the
/// DRI from the spring's largest compression, omega^2 |delta| / g.
#[test]
fn dri_deck_implicit_matches_the_closed_form_dri() {
    let mut model = hsm::deck::read_file(&root().join("decks/dri_step.hsm"))
        .unwrap()
        .model;
    let dri = |model: &Model| {
        let mut keep = Keep::default();
        hsm::solver::run(model, &mut keep, &mut |_, _| {}).unwrap();
        let compression = keep
            .0
            .iter()
            .map(|s| -s.springs[0].elongation)
            .fold(0.0, f64::max);
        52.9f64.powi(2) * compression / 9.80665
    };
    let explicit = dri(&model);
    model.solution.dt = Some(1e-3);
    model.solution.output_interval = 1e-3;
    model.solution.analysis = Analysis::Implicit(ImplicitRequest::default());
    let implicit = dri(&model);
    println!("DRI: explicit {explicit:.5}, implicit at 1e-3 s {implicit:.5}, closed form 14.857");
    assert!((implicit - explicit).abs() / explicit < 1e-3);
    assert!((implicit - 14.857).abs() / 14.857 < 1e-3);
}

/// The peer hexapod chain N = 8 (shared/peers/chain_problem.md) at ten times its
/// explicit critical step: the head's x position and its planar rotation about y (7.4
/// rad) at the end against the explicit solver's, within 1 %.
#[test]
fn peer_chain_at_ten_times_the_critical_step_matches_the_explicit_run() {
    let model = hsm::builder::hexapod_chain(8, 1e-5, 1001);
    let mut free = model.clone();
    free.solution.dt = None;
    let critical = {
        let t = hsm::solver::summary(&free).time_step;
        t.system.min(t.element)
    };
    let head = model.bodies.len() - 1;
    let explicit = hsm::solver::run(&model, &mut Discard, &mut |_, _| {})
        .unwrap()
        .state;
    let mut implicit_model = model.clone();
    implicit_model.solution.dt = Some(10.0 * critical);
    let (stats, implicit) = run_implicit(
        &implicit_model,
        &ImplicitRequest::default(),
        &mut Discard,
        &mut |_, _| {},
    )
    .unwrap();
    let (xe, xi) = (
        explicit.bodies[head].position.x,
        implicit.bodies[head].position.x,
    );
    let (re, ri) = (
        explicit.bodies[head].planar_angles[1],
        implicit.bodies[head].planar_angles[1],
    );
    println!(
        "DT {:.3e} s = 10 x critical: {} steps, {} iterations (most {}), {} step cuts; head x {xi:.5} vs {xe:.5} ({:.2e}), rotation {ri:.4} vs {re:.4} rad ({:.2e})",
        10.0 * critical,
        stats.steps,
        stats.iterations,
        stats.most_iterations,
        stats.cuts,
        (xi - xe).abs() / xe.abs(),
        (ri - re).abs() / re.abs()
    );
    assert!((xi - xe).abs() / xe.abs() < 0.01);
    assert!((ri - re).abs() / re.abs() < 0.01);
}

/// Numerical damping: with gamma = 0.6, beta = (gamma + 1/2)^2 / 4 the amplitude of a
/// free oscillation at omega h = 1 decays per step by the spectral radius of Newmark's
/// amplification matrix, computed here from its 2 x 2 form in (x, h v) with a = -omega^2 x.
#[test]
fn gamma_above_one_half_damps_by_the_amplification_matrix() {
    let (k, m, x0): (f64, f64, f64) = (100.0, 1.0, 0.02);
    let omega: f64 = (k / m).sqrt();
    let h = 1.0 / omega;
    let gamma: f64 = 0.6;
    let beta = (gamma + 0.5).powi(2) / 4.0;
    let model = oscillator(k, m, x0, h, 200.0 * h);
    let request = ImplicitRequest {
        beta,
        gamma,
        ..ImplicitRequest::default()
    };
    let mut keep = Keep::default();
    run_implicit(&model, &request, &mut keep, &mut |_, _| {}).unwrap();
    // Amplification: D x_{n+1} = E x_n over (x, v, a) with m a = -k x, eliminated.
    let w2 = (omega * h).powi(2);
    let d = nalgebra::Matrix3::new(
        1.0,
        0.0,
        -beta * h * h,
        0.0,
        1.0,
        -gamma * h,
        w2 / (h * h),
        0.0,
        1.0,
    );
    let e = nalgebra::Matrix3::new(
        1.0,
        h,
        (0.5 - beta) * h * h,
        0.0,
        1.0,
        (1.0 - gamma) * h,
        0.0,
        0.0,
        0.0,
    );
    let amp = d.try_inverse().unwrap() * e;
    let rho = amp
        .complex_eigenvalues()
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    // Energy ~ amplitude^2: compare the energy ratio over 200 steps with rho^400.
    let energy = |s: &State| s.energies.kinetic + s.energies.internal;
    let ratio = energy(keep.0.last().unwrap()) / energy(&keep.0[0]);
    let expected = rho.powi(400);
    println!(
        "spectral radius {rho:.8}: energy ratio over 200 steps {ratio:.6e} vs rho^400 = {expected:.6e}"
    );
    assert!(
        (ratio / expected - 1.0).abs() < 0.05,
        "{ratio} vs {expected}"
    );
    assert!(ratio < 0.5);
}

/// MODE IMPLICIT on *CONTROL card 3 reads its parameters; without DT it is E271.
#[test]
fn implicit_solution_card_reads_and_needs_dt() {
    let deck = std::fs::read_to_string(root().join("decks/dri_step.hsm")).unwrap();
    let text = deck.replace(
        "        0.        0.        0.   9.80665\n",
        "        0.        0.        0.   9.80665\nIMPLICIT      0.3025       0.6    1.0E-9        12\n",
    );
    let model = hsm::deck::read_str(&text, "implicit.hsm").unwrap().model;
    assert_eq!(
        model.solution.analysis,
        Analysis::Implicit(ImplicitRequest {
            beta: 0.3025,
            gamma: 0.6,
            tolerance: 1e-9,
            max_iterations: 12,
        })
    );
    let no_dt = text.replace("       0.3      1E-5", "       0.3          ");
    let e = hsm::deck::read_str(&no_dt, "implicit.hsm").unwrap_err();
    assert_eq!(e.errors.len(), 1, "{e}");
    let d = &e.errors[0];
    assert_eq!(
        (d.id, d.field.as_str(), d.column),
        ("E271", "DT", 11),
        "{e}"
    );
}
