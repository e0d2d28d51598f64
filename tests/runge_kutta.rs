//! Error-controlled Runge-Kutta integration (MODE RK, Dormand-Prince 5(4); issue 6) against
//! closed forms and the explicit solver:
//! - the undamped oscillator x = x0 cos(omega t) at RTOL 1E-4, 1E-6, 1E-8 (the error
//!   follows the tolerance);
//! - the damped oscillator x = x0 e^(-zeta omega t) (cos omega_d t + zeta omega / omega_d
//!   sin omega_d t) and its energy balance (damping work integrated with the pair);
//! - the torque-free asymmetric body spun about its intermediate axis (Dzhanibekov): it
//!   flips, keeping its kinetic energy and angular momentum to the tolerance;
//! - the DRI step example deck decks/dri_step_rk.hsm (DRI 14.857, shared/data/README.md)
//!   in far fewer steps than central difference at 1E-5 s;
//! - the peer hexapod chain N = 8 (shared/peers/chain_problem.md) against the explicit run;
//! - the ligament creep deck (three-parameter solid) against the mass-solid closed form;
//! - a first step far too large is rejected and retried; DTMIN stops the run with the
//!   results kept;
//! - the solution card reads, and a bad card is located (E272, E113).
//!
//! No rayon: each stage's force evaluation is the explicit solver's (parallel above NPAR).

use hsm::builder::ModelBuilder;
use hsm::model::{Analysis, Mat3, Model, NodeRef, RungeKuttaRequest, Vec3};
use hsm::output::{Discard, ResultSink};
use hsm::solver::runge_kutta::{RkStats, run_runge_kutta};
use hsm::state::{Due, State, Summary, Termination};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every state a run hands its writers, and how it ended.
#[derive(Default)]
struct Keep {
    states: Vec<State>,
    ended: Option<Termination>,
}

impl ResultSink for Keep {
    fn begin(&mut self, _: &Model, _: &Summary) -> std::io::Result<()> {
        Ok(())
    }
    fn record(&mut self, s: &State, due: Due) -> std::io::Result<()> {
        if due.csv {
            self.states.push(s.clone());
        }
        Ok(())
    }
    fn finish(&mut self, _: &State, t: &Termination) -> std::io::Result<()> {
        self.ended = Some(t.clone());
        Ok(())
    }
}

fn rk(rtol: f64) -> RungeKuttaRequest {
    RungeKuttaRequest {
        rtol,
        ..RungeKuttaRequest::default()
    }
}

fn run(model: &Model, request: &RungeKuttaRequest) -> (RkStats, Keep) {
    let mut keep = Keep::default();
    let (stats, _) = run_runge_kutta(model, request, &mut keep, &mut |_, _| {}).unwrap();
    (stats, keep)
}

/// One mass on a spring (and damper) to a fixed body, along x only, released from x0.
fn oscillator(k: f64, c: f64, x0: f64, end: f64) -> Model {
    let mut mb = ModelBuilder::new("oscillator", end, None);
    let base = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[base].fixed = [true; 6];
    let b = mb.body(Vec3::new(1.0 + x0, 0.0, 0.0), 1.0, Mat3::identity());
    mb.model.bodies[b].fixed = [false, true, true, true, true, true];
    let s = mb.spring(NodeRef::Primary(base), NodeRef::Primary(b), k, c);
    mb.model.springs[s].free_length = 1.0;
    mb.model.solution.output_interval = 0.01;
    mb.model.solution.print_interval = 0.1;
    mb.model.solution.plot_interval = 0.1;
    mb.build()
}

/// Largest |x - exact(t)| / x0 over the CSV states.
fn worst(keep: &Keep, x0: f64, exact: impl Fn(f64) -> f64) -> f64 {
    keep.states
        .iter()
        .map(|s| (s.bodies[1].position.x - 1.0 - exact(s.time)).abs() / x0)
        .fold(0.0, f64::max)
}

/// x'' = -omega^2 x, omega = 20 rad/s, x0 = 0.5 (a third of the model's size), over 6.4
/// periods: x = x0 cos(omega t). The error at RTOL 1E-4, 1E-6, 1E-8 stays within a small
/// multiple of the tolerance and falls with it.
#[test]
fn undamped_oscillator_error_follows_the_tolerance() {
    let (k, x0, end): (f64, f64, f64) = (400.0, 0.5, 2.0);
    let omega = k.sqrt();
    // Outputs 0.1 s apart, so that the steps (which land on them) follow the tolerance.
    let mut model = oscillator(k, 0.0, x0, end);
    model.solution.output_interval = 0.1;
    let mut errors = Vec::new();
    for rtol in [1e-4, 1e-6, 1e-8] {
        let (stats, keep) = run(&model, &rk(rtol));
        let e = worst(&keep, x0, |t| x0 * (omega * t).cos());
        println!(
            "RTOL {rtol:.0e}: {} steps ({} rejected, {} evaluations), worst error {e:.2e} of x0",
            stats.accepted, stats.rejected, stats.evaluations
        );
        assert!((keep.states.last().unwrap().time - end).abs() < 1e-12);
        assert!(e < 30.0 * rtol, "RTOL {rtol}: {e:e}");
        errors.push(e);
    }
    assert!(errors[0] / errors[1] > 20.0 && errors[1] / errors[2] > 20.0);
}

/// zeta = 0.1: x = x0 e^(-zeta omega t) (cos omega_d t + zeta omega / omega_d sin omega_d t),
/// and the energy balance (kinetic + strain + damping work = initial energy).
#[test]
fn damped_oscillator_matches_the_closed_form() {
    let (k, zeta, x0, end): (f64, f64, f64, f64) = (400.0, 0.1, 0.5, 2.0);
    let omega = k.sqrt();
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let model = oscillator(k, 2.0 * zeta * omega, x0, end);
    let (stats, keep) = run(&model, &rk(1e-6));
    let e = worst(&keep, x0, |t| {
        x0 * (-zeta * omega * t).exp() * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin())
    });
    let e0 = 0.5 * k * x0 * x0;
    let balance = keep
        .states
        .iter()
        .map(|s| s.energies.balance_error.abs() / e0)
        .fold(0.0, f64::max);
    let last = &keep.states.last().unwrap().energies;
    println!(
        "{} steps: worst error {e:.2e} of x0; damping work {:.6} of {e0}; balance error {balance:.2e}",
        stats.accepted, last.damping
    );
    assert!(e < 3e-5, "{e:e}");
    assert!(balance < 1e-5, "{balance:e}");
    assert!(last.damping > 0.99 * e0);
}

/// A torque-free body with principal moments 1, 2, 3 spun at 5 rad/s about its
/// intermediate axis, slightly perturbed: it flips (the body-axis spin reverses) while
/// its kinetic energy and its angular momentum in global axes stay constant.
#[test]
fn intermediate_axis_body_flips_and_keeps_energy_and_momentum() {
    let mut mb = ModelBuilder::new("dzhanibekov", 6.0, None);
    let j0 = Mat3::from_diagonal(&Vec3::new(1.0, 2.0, 3.0));
    let b = mb.body(Vec3::zeros(), 1.0, j0);
    mb.model.bodies[b].angular_velocity = Vec3::new(0.01, 5.0, 0.01);
    mb.model.solution.output_interval = 0.01;
    mb.model.solution.print_interval = 0.5;
    mb.model.solution.plot_interval = 0.5;
    let model = mb.build();
    let rtol = 1e-6;
    let (stats, keep) = run(&model, &rk(rtol));
    let measure = |s: &State| {
        let r = s.bodies[0].rotation.to_rotation_matrix().into_inner();
        let w = s.bodies[0].angular_velocity;
        let j = r * j0 * r.transpose();
        (0.5 * w.dot(&(j * w)), j * w, r.transpose() * w)
    };
    let (t0, l0, _) = measure(&keep.states[0]);
    let (mut de, mut dl, mut lowest) = (0.0f64, 0.0f64, f64::INFINITY);
    for s in &keep.states {
        let (t, l, body) = measure(s);
        de = de.max((t - t0).abs() / t0);
        dl = dl.max((l - l0).norm() / l0.norm());
        lowest = lowest.min(body.y);
    }
    println!(
        "{} steps ({} rejected): energy drift {de:.2e}, momentum drift {dl:.2e}, lowest body spin {lowest:.3} rad/s",
        stats.accepted, stats.rejected
    );
    assert!(lowest < -4.9, "no flip: {lowest}");
    assert!(de < 10.0 * rtol && dl < 10.0 * rtol, "{de:e} {dl:e}");
}

/// decks/dri_step_rk.hsm (the DRI step deck with MODE RK, RTOL 1E-5): DRI = omega^2
/// x_max / g = 14.857 (closed form), and central difference (the deck's 1E-5 s) needs
/// 30000 steps.
#[test]
fn dri_example_deck_under_rk_matches_the_closed_form_in_few_steps() {
    let model = hsm::deck::read_file(&root().join("decks/dri_step_rk.hsm"))
        .unwrap()
        .model;
    let Analysis::RungeKutta(request) = model.solution.analysis else {
        panic!("the deck asks for MODE RK");
    };
    assert_eq!(request.rtol, 1e-5);
    let (stats, keep) = run(&model, &request);
    let compression = keep
        .states
        .iter()
        .map(|s| -s.springs[0].elongation)
        .fold(0.0, f64::max);
    let dri = 52.9f64.powi(2) * compression / 9.80665;
    let exact = hsm::analytic::dri_step(10.0, 0.224);
    println!(
        "DRI {dri:.5} vs {exact:.5} ({:.2e}); {} steps ({} rejected, {} evaluations) against 30000 of central difference",
        (dri - exact).abs() / exact,
        stats.accepted,
        stats.rejected,
        stats.evaluations
    );
    assert!((dri - exact).abs() / exact < 1e-3);
    assert!(stats.evaluations < 30000 / 5);
    // And through `solver::run` (the mode's dispatch).
    let report = hsm::solver::run(&model, &mut Discard, &mut |_, _| {}).unwrap();
    assert_eq!(report.state.time, 0.3);
}

/// The peer hexapod chain N = 8: the head's x position and its rotation about y at the
/// end against the explicit solver's (its default step, 0.9 of the critical one).
#[test]
fn peer_chain_under_rk_matches_the_explicit_run() {
    let model = hsm::builder::hexapod_chain(8, 1e-5, 1001);
    let head = model.bodies.len() - 1;
    let explicit = hsm::solver::run(&model, &mut Discard, &mut |_, _| {})
        .unwrap()
        .state;
    let (stats, keep) = run(&model, &rk(1e-4));
    let last = keep.states.last().unwrap();
    let (xe, xr) = (
        explicit.bodies[head].position.x,
        last.bodies[head].position.x,
    );
    let (re, rr) = (
        explicit.bodies[head].planar_angles[1],
        last.bodies[head].planar_angles[1],
    );
    println!(
        "{} steps ({} rejected, smallest {:.2e}, largest {:.2e}) vs 25000 explicit: head x {xr:.6} vs {xe:.6} ({:.2e}), rotation {rr:.5} vs {re:.5} ({:.2e})",
        stats.accepted,
        stats.rejected,
        stats.smallest,
        stats.largest,
        (xr - xe).abs() / xe.abs(),
        (rr - re).abs() / re.abs()
    );
    assert!((xr - xe).abs() / xe.abs() < 1e-3);
    assert!((rr - re).abs() / re.abs() < 1e-3);
}

/// decks/ligament_creep.hsm under RK: the three-parameter solid's elongation against the
/// exact solution of the mass-solid equations (`analytic::three_parameter_hanging_mass`).
#[test]
fn ligament_creep_under_rk_follows_the_mass_solid_solution() {
    let mut model = hsm::deck::read_file(&root().join("decks/ligament_creep.hsm"))
        .unwrap()
        .model;
    model.solution.analysis = Analysis::RungeKutta(rk(1e-6));
    let (stats, keep) = run(&model, &rk(1e-6));
    let (k1, k2, c, m, f) = (2e4, 5e4, 300.0, 0.01, 50.0);
    let s0 = &keep.states[0];
    let fam = s0.elements.iter().position(|e| e.name == "solid3").unwrap();
    let ch = s0.elements[fam]
        .channels
        .iter()
        .position(|c| c.name == "elongation")
        .unwrap();
    let mut worst: f64 = 0.0;
    for s in &keep.states {
        let (exact, _) = hsm::analytic::three_parameter_hanging_mass(m, k1, k2, c, f, s.time);
        worst = worst.max((s.elements[fam].element(0)[ch] - exact).abs());
    }
    let creep = f / k2 + f / k1;
    println!(
        "{} steps ({} rejected): creep error {:.2e} of the creep limit",
        stats.accepted,
        stats.rejected,
        worst / creep
    );
    assert!(worst < 1e-3 * creep);
}

/// A first step of the whole run (DTMAX = TEND = 2 s, one output at the end, 6.4
/// periods) is rejected and retried smaller; the result still meets the tolerance.
/// DTMIN above what the tolerance needs stops the run, the states kept.
#[test]
fn too_large_a_step_is_rejected_and_retried() {
    let (k, x0, end): (f64, f64, f64) = (400.0, 0.5, 2.0);
    let mut model = oscillator(k, 0.0, x0, end);
    model.solution.output_interval = end;
    let request = RungeKuttaRequest {
        rtol: 1e-6,
        dt_max: Some(end),
        ..RungeKuttaRequest::default()
    };
    let (stats, keep) = run(&model, &request);
    let e = worst(&keep, x0, |t| x0 * (k.sqrt() * t).cos());
    println!(
        "{} steps, {} rejected, largest {:.3e}: error {e:.2e} of x0",
        stats.accepted, stats.rejected, stats.largest
    );
    assert!(stats.rejected >= 2);
    assert!(e < 30.0 * 1e-6, "{e:e}");
    let strict = RungeKuttaRequest {
        rtol: 1e-8,
        dt_min: Some(0.01),
        ..request
    };
    let mut keep = Keep::default();
    let failed = run_runge_kutta(&model, &strict, &mut keep, &mut |_, _| {});
    let Err(failure) = failed else {
        panic!("DTMIN stops the run")
    };
    let message = failure.to_string();
    println!("{message}");
    assert!(message.contains("below DTMIN"), "{message}");
    assert!(matches!(keep.ended, Some(Termination::Failed(_))));
    assert_eq!(keep.states.len(), 1);
}

/// *CONTROL card 3 MODE RK reads RTOL, ATOL, DTMIN, DTMAX; DTMIN above DTMAX is E272 at
/// DTMIN, RTOL = 2 is E113 at RTOL.
#[test]
fn rk_solution_card_reads_and_reports_bad_values() {
    let deck = std::fs::read_to_string(root().join("decks/dri_step.hsm")).unwrap();
    let with = |card: &str| {
        deck.replace(
            "        0.        0.        0.   9.80665\n",
            &format!("        0.        0.        0.   9.80665\n{card}\n"),
        )
    };
    let model = hsm::deck::read_str(
        &with("RK45          1.0E-7    1.0E-9    1.0E-9    1.0E-3"),
        "rk.hsm",
    )
    .unwrap()
    .model;
    assert_eq!(
        model.solution.analysis,
        Analysis::RungeKutta(RungeKuttaRequest {
            rtol: 1e-7,
            atol: Some(1e-9),
            dt_min: Some(1e-9),
            dt_max: Some(1e-3),
        })
    );
    let blank = hsm::deck::read_str(&with("rk"), "rk.hsm").unwrap().model;
    assert_eq!(
        blank.solution.analysis,
        Analysis::RungeKutta(RungeKuttaRequest::default())
    );
    for (card, id, field, column) in [
        (
            "RK            1.0E-6              1.0E-3    1.0E-4",
            "E272",
            "DTMIN",
            35,
        ),
        ("RK                2.", "E113", "RTOL", 19),
    ] {
        let e = hsm::deck::read_str(&with(card), "rk.hsm").unwrap_err();
        assert_eq!(e.errors.len(), 1, "{e}");
        let d = &e.errors[0];
        println!(
            "{card}: {} {} col {}: {}",
            d.id, d.field, d.column, d.message
        );
        assert_eq!(
            (d.id, d.field.as_str(), d.column),
            (id, field, column),
            "{e}"
        );
    }
}
