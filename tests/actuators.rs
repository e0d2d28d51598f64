//! Actuated legs (issue 4): an axial penalty spring-damper whose rest length follows
//! L(t) = L0 + s(t), against closed forms:
//! - a mass on a vertical leg under gravity, the stroke ramped 1 mm over 20 ms and held:
//!   once the damper has settled the leg's length is L(t) - m g / k (the penalty's
//!   closed-form error F / k) and its force -m g;
//! - the energy balance of that run closes with the leg's work W = -integral T dL(t)
//!   counted as external work;
//! - the tangent against central finite differences while the stroke moves.

use hsm::builder::ModelBuilder;
use hsm::elements::actuator::ActuatorFamily;
use hsm::elements::family::{ElementFamily, KinematicsBuffers, numerical_tangent};
use hsm::model::{Actuator, Extrapolation, Mat3, NodeRef, Vec3};
use hsm::solver::CentralDifference;

/// Channel indices of the actuator family.
const LENGTH: usize = 0;
const PRESCRIBED: usize = 1;
const ERROR: usize = 2;
const FORCE: usize = 5;
const WORK: usize = 6;

#[test]
fn leg_follows_its_stroke_within_the_penalty_error_and_balances_energy() {
    let (m, g, l0, k, c) = (2.0, 9.81, 0.05, 1e6, 2000.0);
    let (stroke, ramp) = (1e-3, 0.02);
    let dt = 2e-5;
    let mut mb = ModelBuilder::new("actuated leg", 0.2, Some(dt));
    let anchor = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[anchor].fixed = [true; 6];
    let mass = mb.body(Vec3::new(0.0, 0.0, l0), m, 1e-3 * Mat3::identity());
    // Only the leg's line moves: the mass slides along z.
    mb.model.bodies[mass].fixed = [true, true, false, true, true, true];
    mb.model.solution.gravity = Vec3::new(0.0, 0.0, -g);
    let curve = mb.curve(&[0.0, ramp], &[0.0, stroke], Extrapolation::Hold);
    mb.elements().actuators.push(Actuator {
        id: 7,
        nodes: [NodeRef::Primary(0), NodeRef::Primary(1)],
        stiffness: k,
        damping: c,
        stroke: Some(ModelBuilder::function(curve)),
        free_length: l0,
    });
    let model = mb.build();
    let mut cd = CentralDifference::new(&model, dt);
    let mut worst_balance = 0.0f64;
    while cd.time() < 0.2 - 0.5 * dt {
        cd.step();
        worst_balance = worst_balance.max(cd.energies().balance_error.abs());
    }
    let f = &cd.families()[0];
    let mut out = vec![0.0; f.channels().len()];
    f.output(0, &mut out);
    let expected_error = -m * g / k;
    let e = (out[ERROR] - expected_error).abs() / expected_error.abs();
    let ef = (out[FORCE] + m * g).abs() / (m * g);
    println!(
        "length {:.9} m, prescribed {:.9} m, error {:.4e} m vs -mg/k {expected_error:.4e} ({e:.1e}); force {:.6} N ({ef:.1e})",
        out[LENGTH], out[PRESCRIBED], out[ERROR], out[FORCE]
    );
    assert!((out[PRESCRIBED] - (l0 + stroke)).abs() < 1e-15);
    assert!(e < 1e-6 && ef < 1e-6, "{e:e} {ef:e}");
    // The leg lifted the weight by the stroke (plus its settling): work m g stroke
    // plus what the damper took, all counted.
    let work = out[WORK];
    println!(
        "leg work {work:.6e} J (m g stroke = {:.6e} J), largest energy balance error {worst_balance:.1e} J",
        m * g * stroke
    );
    assert!(work > m * g * stroke);
    assert!(worst_balance < 1e-4 * work, "{worst_balance:e}");
}

#[test]
fn actuator_tangent_matches_finite_differences_while_the_stroke_moves() {
    let mut mb = ModelBuilder::new("leg tangent", 1.0, Some(1e-3));
    mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.body(Vec3::new(0.03, 0.01, 0.04), 1.0, Mat3::identity());
    let curve = mb.curve(&[0.0, 1.0], &[0.0, 0.01], Extrapolation::Hold);
    mb.elements().actuators.push(Actuator {
        id: 1,
        nodes: [NodeRef::Primary(0), NodeRef::Primary(1)],
        stiffness: 3e5,
        damping: 40.0,
        stroke: Some(ModelBuilder::function(curve)),
        free_length: 0.05,
    });
    let model = mb.build();
    let mut f = ActuatorFamily::new(&model, &|n| match n {
        NodeRef::Primary(i) => i,
        NodeRef::Secondary(_) => unreachable!(),
    });
    let mut k = KinematicsBuffers::at_rest(&[Vec3::zeros(), Vec3::new(0.03, 0.01, 0.04)]);
    k.curves = model.curves.clone();
    k.time = 0.5;
    k.vel[1] = Vec3::new(0.2, -0.1, 0.3);
    let t = f.tangent(0, &k.view());
    let n = numerical_tangent(&mut f, 0, &k, 1e-7);
    let es = (&t.stiffness - &n.stiffness).amax() / n.stiffness.amax();
    let ed = (&t.damping - &n.damping).amax() / n.damping.amax();
    println!("stiffness relative error {es:.1e}, damping {ed:.1e}");
    assert!(es < 1e-6 && ed < 1e-6, "{es:e} {ed:e}");
}
