//! The three-parameter viscoelastic solid (seed 004, appendix, eq. (31), after Fluegge
//! 1967) as an element family in the time loop, against closed forms:
//! - creep: a mass hanging on a link under gravity, against the exact solution of the
//!   mass-solid ODE (`analytic::three_parameter_hanging_mass`), second order in dt;
//! - relaxation: the reaction of a fixed body when the other end is stretched by a
//!   prescribed ramp, against `analytic::three_parameter_ramp_force` (exact, since the
//!   junction update is exact for piecewise-linear elongation);
//! - a tension-only ligament never pushes, and while slack its Kelvin part recovers as
//!   r1 exp(-k1 t / c);
//! - the energy balance of a free oscillation (kinetic + stored + dissipated = E0);
//! - the tangent against central finite differences, at dt = 0 and dt > 0.

use hsm::analytic::{three_parameter_hanging_mass, three_parameter_ramp_force};
use hsm::builder::ModelBuilder;
use hsm::elements::family::{ElementFamily, KinematicsBuffers, numerical_tangent};
use hsm::elements::viscoelastic_link::ViscoelasticLinkFamily;
use hsm::model::{Extrapolation, Mat3, Model, MotionKind, NodeRef, Vec3, ViscoelasticLink};
use hsm::solver::CentralDifference;

// Of the order of a spinal ligament's (N/m, N s/m): tau = c / (k1 + k2) = 4.3 ms,
// creep time c / k1 = 15 ms.
const K1: f64 = 2.0e4;
const K2: f64 = 5.0e4;
const C: f64 = 300.0;

fn link(id: u32, a: NodeRef, b: NodeRef, model: &Model, tension_only: bool) -> ViscoelasticLink {
    ViscoelasticLink {
        id,
        nodes: [a, b],
        k1: K1,
        k2: K2,
        c: C,
        tension_only,
        free_length: (model.initial_position(b) - model.initial_position(a)).norm(),
    }
}

/// A fixed anchor at the origin and a free body at `position`; returns the builder.
fn anchor_and_body(title: &str, end: f64, dt: f64, position: Vec3, mass: f64) -> ModelBuilder {
    let mut mb = ModelBuilder::new(title, end, Some(dt));
    let anchor = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[anchor].fixed = [true; 6];
    mb.body(position, mass, Mat3::identity() * 1e-3);
    mb
}

/// Largest error of the hanging mass's elongation against the exact solution over
/// 0.1 s (6.7 creep times), relative to the final elongation.
fn creep_error(dt: f64) -> f64 {
    let (m, g) = (1.0, 9.81);
    let mut mb = anchor_and_body("creep", 0.1, dt, Vec3::new(0.0, 0.0, -0.1), m);
    mb.model.solution.gravity = Vec3::new(0.0, 0.0, -g);
    let l = link(
        1,
        NodeRef::Primary(0),
        NodeRef::Primary(1),
        mb.model(),
        false,
    );
    mb.elements().viscoelastic_links.push(l);
    let model = mb.build();
    let mut s = CentralDifference::new(&model, dt);
    let final_elongation = m * g * (1.0 / K1 + 1.0 / K2);
    let mut worst: f64 = 0.0;
    for _ in 0..(0.1 / dt).round() as usize {
        s.step();
        let x = -0.1 - s.x[1].z;
        let (exact, _) = three_parameter_hanging_mass(m, K1, K2, C, m * g, s.time());
        worst = worst.max((x - exact).abs() / final_elongation);
    }
    // Crept: the compliance of eq. (31) at rest, 1/k1 + 1/k2, to exp(-6.7) of the creep.
    let x = -0.1 - s.x[1].z;
    assert!((x - final_elongation).abs() < 2e-3 * final_elongation);
    worst
}

#[test]
fn hanging_mass_creeps_as_the_exact_mass_solid_solution_to_second_order() {
    let (e1, e2) = (creep_error(2e-5), creep_error(1e-5));
    eprintln!("creep: relative error {e1:e} at dt 2e-5, {e2:e} at 1e-5");
    assert!(e1 < 1e-6, "relative error {e1:e}");
    assert!(
        (3.5..4.5).contains(&(e1 / e2)),
        "ratio {} for a halved step",
        e1 / e2
    );
}

#[test]
fn reaction_to_a_stretch_ramp_relaxes_as_the_closed_form() {
    let tau = C / (K1 + K2);
    let dt = tau / 40.0;
    let (stretch, ramp) = (1e-3, 4.0 * dt);
    let mut mb = anchor_and_body("relaxation", 10.0 * tau, dt, Vec3::new(0.05, 0.0, 0.0), 0.5);
    let curve = mb.curve(
        &[0.0, ramp, 1.0],
        &[0.0, stretch, stretch],
        Extrapolation::Hold,
    );
    mb.model.bodies[1].fixed = [true; 6];
    mb.prescribe(
        1,
        0,
        MotionKind::Displacement,
        ModelBuilder::function(curve),
    );
    let l = link(
        7,
        NodeRef::Primary(0),
        NodeRef::Primary(1),
        mb.model(),
        false,
    );
    mb.elements().viscoelastic_links.push(l);
    let model = mb.build();
    let mut s = CentralDifference::new(&model, dt);
    let mut state = s.new_state();
    let mut worst: f64 = 0.0;
    for _ in 0..400 {
        s.step();
        // The link pulls the anchor towards +x; the anchor's support holds it back.
        let reaction = -s.reaction_force[0].x;
        let exact = three_parameter_ramp_force(K1, K2, C, stretch, ramp, s.time());
        worst = worst.max((reaction - exact).abs() / (K2 * stretch));
        s.fill_state(&mut state);
        let force = state.elements[0].values[3];
        assert!((force - reaction).abs() <= 1e-12 * K2 * stretch);
    }
    eprintln!("relaxation: relative error {worst:e}");
    assert!(worst < 1e-12, "relative error {worst:e}");
    // Relaxed to the static k1 k2 / (k1 + k2) R after 10 tau, to exp(-10).
    let f = -s.reaction_force[0].x;
    assert!((f - K1 * K2 / (K1 + K2) * stretch).abs() < 5e-5 * K2 * stretch);
}

#[test]
fn slack_ligament_never_pushes_and_its_kelvin_part_recovers_in_a_run() {
    // A body oscillating on a spring (both ways) with a ligament in parallel: the
    // ligament is taut on the way out and goes slack on the way back.
    let dt = 1e-5;
    let mut mb = anchor_and_body("ligament", 0.1, dt, Vec3::new(0.05, 0.0, 0.0), 1.0);
    mb.spring(NodeRef::Primary(0), NodeRef::Primary(1), 4.0e4, 0.0);
    mb.model.bodies[1].velocity = Vec3::new(0.5, 0.0, 0.0);
    let l = link(
        3,
        NodeRef::Primary(0),
        NodeRef::Primary(1),
        mb.model(),
        true,
    );
    mb.elements().viscoelastic_links.push(l);
    let model = mb.build();
    let mut s = CentralDifference::new(&model, dt);
    let mut state = s.new_state();
    let (mut slack_steps, mut taut_steps, mut worst_decay) = (0, 0, 0.0f64);
    // Kelvin elongation and time when the ligament last went slack.
    let mut slack_since: Option<(f64, f64)> = None;
    for _ in 0..10_000 {
        s.step();
        s.fill_state(&mut state);
        let v = &state.elements[0].values;
        let (force, kelvin) = (v[3], v[4]);
        // The load on the anchor is along +x (a pull) or nothing.
        let loads = s.families()[0].end_loads(0);
        assert!(force >= 0.0 && loads.force[0].x >= 0.0, "pushes: {force}");
        if force == 0.0 {
            slack_steps += 1;
            let (r1, t0) = *slack_since.get_or_insert((kelvin, s.time()));
            let exact = r1 * (-K1 * (s.time() - t0) / C).exp();
            worst_decay = worst_decay.max((kelvin - exact).abs() / r1.abs());
        } else {
            taut_steps += 1;
            slack_since = None;
        }
    }
    assert!(
        slack_steps > 1000 && taut_steps > 1000,
        "{slack_steps} slack, {taut_steps} taut"
    );
    eprintln!("ligament: {slack_steps} slack, {taut_steps} taut, recovery error {worst_decay:e}");
    assert!(worst_decay < 1e-12, "Kelvin recovery error {worst_decay:e}");
}

/// Relative energy balance error of a body oscillating freely on a link.
fn balance_error(dt: f64) -> f64 {
    let mut mb = anchor_and_body("energy", 0.06, dt, Vec3::new(0.03, 0.04, 0.0), 1.0);
    // Mostly along the link, a little across it and spinning.
    mb.model.bodies[1].velocity = Vec3::new(0.3, 0.4, 0.05);
    mb.model.bodies[1].angular_velocity = Vec3::new(0.0, 0.0, 2.0);
    // On a secondary node, so the body also turns.
    let p = mb.node(1, Vec3::new(0.03, 0.03, 0.01));
    let l = link(1, NodeRef::Primary(0), p, mb.model(), false);
    mb.elements().viscoelastic_links.push(l);
    let model = mb.build();
    let mut s = CentralDifference::new(&model, dt);
    let e0 = s.energies().kinetic + s.energies().internal;
    let mut worst: f64 = 0.0;
    for _ in 0..(0.06 / dt).round() as usize {
        s.step();
        worst = worst.max(s.energies().balance_error.abs() / e0);
    }
    // Most of the energy has gone to the dashpot (the spin keeps its share).
    let e = s.energies();
    eprintln!("dt {dt}: dissipated {} of {e0}, worst {worst:e}", e.damping);
    assert!(e.damping > 0.3 * e0, "dissipated {} of {e0}", e.damping);
    worst
}

#[test]
fn free_oscillation_on_a_link_balances_kinetic_stored_and_dissipated_energy() {
    let (e1, e2) = (balance_error(2e-5), balance_error(1e-5));
    assert!(e1 < 1e-5, "relative balance error {e1:e}");
    assert!(
        (3.0..5.0).contains(&(e1 / e2)),
        "ratio {} for a halved step",
        e1 / e2
    );
}

#[test]
fn tangent_matches_finite_differences_at_rest_and_over_a_step() {
    for tension_only in [false, true] {
        let mut mb = ModelBuilder::new("tangent", 1.0, Some(1e-4));
        mb.body(Vec3::new(0.01, -0.02, 0.03), 1.0, Mat3::identity());
        mb.body(Vec3::new(0.05, 0.01, 0.07), 1.0, Mat3::identity());
        let l = link(
            1,
            NodeRef::Primary(0),
            NodeRef::Primary(1),
            mb.model(),
            tension_only,
        );
        mb.elements().viscoelastic_links.push(l);
        let model = mb.build();
        let point_of = |n: NodeRef| match n {
            NodeRef::Primary(b) => b,
            NodeRef::Secondary(_) => unreachable!(),
        };
        let mut family = ViscoelasticLinkFamily::new(&model, &point_of);
        // A committed junction away from zero: stretched and held over a step.
        let mut k =
            KinematicsBuffers::at_rest(&[model.bodies[0].position, model.bodies[1].position]);
        k.pos[1] += Vec3::new(0.001, 0.0005, 0.002);
        k.dt = 2e-3;
        family.evaluate(&k.view());
        family.commit();
        // Stretched further, moving sideways and apart.
        k.pos[1] += Vec3::new(0.0004, -0.0002, 0.0003);
        k.vel[0] = Vec3::new(0.1, -0.2, 0.05);
        k.vel[1] = Vec3::new(-0.3, 0.4, 0.2);
        for dt in [0.0, 1e-4, 2e-3] {
            k.dt = dt;
            let analytic = family.tangent(0, &k.view());
            let numeric = numerical_tangent(&mut family, 0, &k, 1e-8);
            let scale = analytic.stiffness.abs().max();
            assert!(scale > 0.1 * K1, "stiffness {scale}");
            let err = (analytic.stiffness - numeric.stiffness).abs().max() / scale;
            eprintln!("tangent (tension only {tension_only}) dt {dt}: stiffness error {err:e}");
            assert!(err < 1e-8, "dt {dt}: stiffness error {err:e}");
            // No damping: the force depends on the elongation only.
            assert_eq!(analytic.damping.abs().max(), 0.0);
            assert!(numeric.damping.abs().max() < 1e-6 * scale);
        }
        // At dt = 0 the junction is frozen: the axial stiffness is k2.
        k.dt = 0.0;
        let t = family.tangent(0, &k.view());
        let d = k.pos[1] - k.pos[0];
        let u = d / d.norm();
        let axial = u.dot(&(t.stiffness.fixed_view::<3, 3>(6, 6) * u));
        assert!((axial - K2).abs() < 1e-9 * K2, "{axial}");
    }
}
