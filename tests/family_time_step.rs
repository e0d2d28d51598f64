//! The element families' part in the critical time step (docs/theory.md 12.5):
//! single elements against the closed-form limit 2 / omega of a two-body oscillator,
//! and a chain run on both sides of the system estimate.

use hsm::builder::ModelBuilder;
use hsm::model::*;
use hsm::solver::{CentralDifference, timestep};
use nalgebra::{Matrix3, Matrix6, Vector6};

/// A fixed anchor at the origin and a free body (mass m, inertia i) at z = 0.1.
fn anchor_and_body(m: f64, i: f64) -> ModelBuilder {
    let mut mb = ModelBuilder::new("family step", 0.01, None);
    mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.body(Vec3::new(0.0, 0.0, 0.1), m, Mat3::identity() * i);
    mb.model.bodies[0].fixed = [true; 6];
    mb
}

#[test]
fn coupled_spring_element_step_is_that_of_its_stiffest_mode() {
    // Diagonal K on a body of mass m and inertia i: the modes are uncoupled, the
    // fastest has omega^2 = max(k_t / m, k_r / i), and the limit is 2 / omega.
    let (m, i) = (2.0, 1e-3);
    let mut mb = anchor_and_body(m, i);
    let k = Vector6::new(1e5, 2e5, 3e5, 40.0, 500.0, 60.0);
    mb.elements().coupled_springs.push(CoupledSpring {
        id: 1,
        nodes: [NodeRef::Primary(0), NodeRef::Primary(1)],
        frame: Matrix3::identity(),
        stiffness: Matrix6::from_diagonal(&k),
        damping: Matrix6::zeros(),
    });
    let model = mb.build();
    let est = timestep::estimate(&model);
    let omega = (3e5f64 / m).max(500.0 / i).sqrt();
    assert!(
        (est.element - 2.0 / omega).abs() < 1e-9 * est.element,
        "{} vs {}",
        est.element,
        2.0 / omega
    );
    assert_eq!(est.limiting_family, Some(("spring6", 1)));
    assert!((est.system - 2.0 / omega).abs() < 1e-6 * est.system);
}

#[test]
fn viscoelastic_link_step_uses_its_instantaneous_stiffness() {
    // At high frequency the dashpot locks and the link is the spring k2 alone:
    // 2 / sqrt(k2 (1/m1 + 1/m2)) between two free bodies.
    let mut mb = ModelBuilder::new("link step", 0.01, None);
    mb.body(Vec3::zeros(), 3.0, Mat3::identity());
    mb.body(Vec3::new(0.0, 0.0, 0.1), 2.0, Mat3::identity());
    let k2 = 4e5;
    mb.elements().viscoelastic_links.push(ViscoelasticLink {
        id: 7,
        nodes: [NodeRef::Primary(0), NodeRef::Primary(1)],
        k1: 1e5,
        k2,
        c: 300.0,
        tension_only: false,
        free_length: 0.1,
    });
    let model = mb.build();
    let est = timestep::estimate(&model);
    let exact = 2.0 / (k2 * (1.0 / 3.0 + 1.0 / 2.0)).sqrt();
    assert!(
        (est.element - exact).abs() < 1e-9 * exact,
        "{} vs {exact}",
        est.element
    );
    assert_eq!(est.limiting_family, Some(("solid3", 7)));
}

/// Largest distance of the chain's bodies from the origin after `steps` steps at
/// `dt` (infinite once a value is not finite).
fn excursion(model: &Model, dt: f64, steps: usize) -> f64 {
    let mut s = CentralDifference::new(model, dt);
    for _ in 0..steps {
        s.step();
    }
    s.x.iter()
        .map(|x| x.norm())
        .map(|d| if d.is_finite() { d } else { f64::INFINITY })
        .fold(0.0, f64::max)
}

#[test]
fn coupled_spring_chain_is_stable_below_the_system_estimate_and_not_above() {
    // Ten bodies on undamped coupled springs (translation coupled with rotation),
    // the base fixed, the top body given an initial velocity: the system estimate
    // must be the stability limit of the whole chain: measured, the chain is stable at
    // 1.00 times the estimate and not at 1.01 (where the rotations saturate near pi
    // and the bodies fly metres away; at 1.1 the values overflow).
    let mut mb = ModelBuilder::new("coupled chain", 0.01, None);
    for k in 0..=10 {
        mb.body(
            Vec3::new(0.0, 0.0, 0.02 * k as f64),
            0.2,
            Mat3::identity() * 2e-4,
        );
    }
    mb.model.bodies[0].fixed = [true; 6];
    mb.model.bodies[10].velocity = Vec3::new(0.1, 0.05, 0.02);
    let mut k = Matrix6::from_diagonal(&Vector6::new(2e5, 2e5, 1e6, 50.0, 50.0, 30.0));
    k[(0, 4)] = 500.0;
    k[(4, 0)] = 500.0;
    for j in 0..10 {
        mb.elements().coupled_springs.push(CoupledSpring {
            id: j + 1,
            nodes: [
                NodeRef::Primary(j as usize),
                NodeRef::Primary(j as usize + 1),
            ],
            frame: Matrix3::identity(),
            stiffness: k,
            damping: Matrix6::zeros(),
        });
    }
    let model = mb.build();
    let est = timestep::estimate(&model);
    assert!(est.system <= est.element * (1.0 + 1e-12));
    // The chain starts within 0.2 of the origin and moves by about 1e-5.
    let stable = excursion(&model, 0.99 * est.system, 20_000);
    let unstable = excursion(&model, 1.02 * est.system, 2_000);
    assert!(
        stable < 0.201,
        "below the estimate the chain stays put: {stable}"
    );
    assert!(
        unstable > 1.0,
        "above the estimate it must blow up: {unstable}"
    );
}

/// Regression (disc chain outgrew its step): the discs' quadratic fits stiffen with
/// their deflection, and the step taken at 0.9 of the estimate at rest went unstable
/// between two regular re-estimates (element_chain(8, Disc) created 2e18 J at
/// t = 0.1 s). The run now re-estimates as soon as an element has stiffened by
/// `StepPolicy::stiffening_recheck` since the last estimate.
#[test]
fn disc_chain_that_stiffens_keeps_a_stable_step() {
    let mut model = hsm::builder::element_chain(
        8,
        hsm::builder::ElementKind::Family(hsm::elements::FamilyKind::Disc),
    );
    model.solution.end_time = 0.3;
    model.solution.output_interval = 0.01;
    let report = hsm::solver::run(&model, &mut hsm::output::Discard, &mut |_, _| {}).unwrap();
    assert!((report.state.time - 0.3).abs() < 1e-9);
    assert!(
        report.step_control.changes > 10,
        "{:?}",
        report.step_control
    );
    let e = report.state.energies;
    let scale = e
        .kinetic
        .abs()
        .max(e.internal)
        .max(e.damping)
        .max(e.reaction_work.abs());
    assert!(e.balance_error.abs() < 1e-2 * scale, "{e:?}");
}

/// A disc's stiffening is the largest ratio of a degree of freedom's slope to its slope
/// when last marked: for Y = a X + b X^2 displaced to X, (a + 2 b X) / a.
#[test]
fn disc_stiffening_is_the_ratio_of_slopes() {
    use hsm::elements::family::{ElementFamily, KinematicsBuffers};
    let mut mb = anchor_and_body(1.0, 1.0);
    let fit = |a: f64, b: f64| DiscDof {
        response: DiscResponse::Fit {
            positive: [a, b],
            negative: [a, b],
        },
        damping: 0.0,
    };
    let mut dofs = [DiscDof::default(); 6];
    dofs[0] = fit(2e5, 1e7);
    dofs[4] = fit(40.0, 400.0);
    mb.elements().discs.push(Disc {
        id: 1,
        nodes: [NodeRef::Primary(0), NodeRef::Primary(1)],
        frame: Matrix3::identity(),
        dofs,
    });
    let model = mb.build();
    let mut family = hsm::elements::disc::DiscFamily::new(&model, &|n| match n {
        NodeRef::Primary(b) => b,
        NodeRef::Secondary(_) => unreachable!(),
    });
    let mut k = KinematicsBuffers::at_rest(&[Vec3::zeros(), Vec3::new(0.0, 0.0, 0.1)]);
    k.pos[1].x += 0.004;
    family.evaluate(&k.view());
    let expected = (2e5 + 2.0 * 1e7 * 0.004) / 2e5;
    assert!((family.stiffening() - expected).abs() < 1e-12 * expected);
    family.mark_stiffness();
    assert_eq!(family.stiffening(), 1.0);
}
