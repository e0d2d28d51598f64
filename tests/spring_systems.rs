//! Spring-mass systems against closed forms: energy conservation of an undamped
//! system, natural frequencies of two- and three-body chains, the finite-amplitude
//! pendulum, invariance under rigid motion, and the reaction of a prescribed
//! acceleration equal to total mass times acceleration.

use hsm::analytic::{
    fixed_free_chain_frequencies, fixed_free_chain_mode, pendulum_period, two_mass_frequency,
};
use hsm::builder::ModelBuilder;
use hsm::model::{Extrapolation, Mat3, MotionKind, NodeRef, Vec3};
use hsm::solver::CentralDifference;
use nalgebra::UnitQuaternion;

fn inertia(a: f64, b: f64, c: f64) -> Mat3 {
    Mat3::from_diagonal(&Vec3::new(a, b, c))
}

/// Period from the upward zero crossings of a sampled signal (linear interpolation).
fn mean_period(samples: &[(f64, f64)]) -> f64 {
    let mut crossings = vec![];
    for w in samples.windows(2) {
        let ((t0, y0), (t1, y1)) = (w[0], w[1]);
        if y0 < 0.0 && y1 >= 0.0 {
            crossings.push(t0 + (t1 - t0) * (-y0) / (y1 - y0));
        }
    }
    assert!(crossings.len() >= 3, "too few crossings");
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// Conservation of energy (Hamiltonian systems; the central difference scheme is
/// symplectic, so the energy error stays bounded): three free bodies joined by three
/// undamped springs at off-centre secondary nodes, set spinning and vibrating in 3-D.
#[test]
fn undamped_spring_system_energy_within_1e_4_over_1e6_steps() {
    let mut mb = ModelBuilder::new("energy", 1.0, Some(2e-4));
    let a = mb.body(Vec3::new(0.0, 0.0, 0.0), 1.0, inertia(0.01, 0.02, 0.015));
    let b = mb.body(Vec3::new(0.3, 0.05, 0.0), 2.0, inertia(0.03, 0.02, 0.04));
    let c = mb.body(Vec3::new(0.1, 0.3, 0.1), 1.5, inertia(0.02, 0.02, 0.01));
    let pa = mb.node(a, Vec3::new(0.05, 0.02, -0.01));
    let pb = mb.node(b, Vec3::new(0.25, 0.08, 0.03));
    let pc = mb.node(c, Vec3::new(0.12, 0.25, 0.05));
    let qb = mb.node(b, Vec3::new(0.28, 0.1, -0.04));
    mb.spring(pa, pb, 500.0, 0.0);
    mb.spring(pb, pc, 800.0, 0.0);
    mb.spring(pc, NodeRef::Primary(a), 300.0, 0.0);
    mb.spring(qb, pc, 200.0, 0.0);
    mb.model.bodies[a].velocity = Vec3::new(0.2, -0.1, 0.3);
    mb.model.bodies[b].angular_velocity = Vec3::new(1.0, -2.0, 0.5);
    mb.model.bodies[c].velocity = Vec3::new(-0.3, 0.1, 0.0);
    mb.model.bodies[c].angular_velocity = Vec3::new(0.0, 1.5, -1.0);
    let model = mb.build();
    let mut s = CentralDifference::new(&model, 2e-4);
    let e0 = s.energies();
    let total0 = e0.kinetic + e0.internal;
    let mut worst: f64 = 0.0;
    for k in 0..1_000_000u32 {
        s.step();
        if k % 1000 == 0 {
            let e = s.energies();
            worst = worst.max((e.kinetic + e.internal - total0).abs() / total0);
        }
    }
    eprintln!("largest relative energy change over 1e6 steps: {worst:.3e}");
    assert!(worst < 1e-4, "energy drift {worst:e}");
    // Nothing external acts: the balance error is the same number.
    assert!(s.energies().balance_error.abs() / total0 < 1e-4);
}

/// Two free masses on one spring: omega = sqrt(k (1/m1 + 1/m2)).
#[test]
fn two_body_chain_frequency() {
    let (k, m1, m2) = (400.0, 1.0, 3.0);
    let mut mb = ModelBuilder::new("two bodies", 1.0, Some(1e-4));
    let a = mb.body(Vec3::zeros(), m1, inertia(1.0, 1.0, 1.0));
    let b = mb.body(Vec3::new(1.0, 0.0, 0.0), m2, inertia(1.0, 1.0, 1.0));
    mb.spring(NodeRef::Primary(a), NodeRef::Primary(b), k, 0.0);
    // Opposite momenta: the centre of gravity stays, the spring vibrates.
    mb.model.bodies[a].velocity = Vec3::new(-0.03, 0.0, 0.0);
    mb.model.bodies[b].velocity = Vec3::new(0.01, 0.0, 0.0);
    let model = mb.build();
    let mut s = CentralDifference::new(&model, 1e-4);
    let mut samples = vec![];
    for _ in 0..20_000 {
        s.step();
        samples.push((s.time(), s.spring_out(0).length - 1.0));
    }
    let omega = 2.0 * std::f64::consts::PI / mean_period(&samples);
    let exact = two_mass_frequency(k, m1, m2);
    eprintln!(
        "two bodies: omega {omega:.8} against {exact:.8} ({:.2e})",
        (omega - exact).abs() / exact
    );
    assert!(
        (omega - exact).abs() / exact < 1e-5,
        "omega {omega} against {exact}"
    );
}

/// Fixed-free chain of three equal masses: each of the three modes, excited alone by
/// initial velocities along its shape, vibrates at its own frequency.
#[test]
fn three_body_chain_frequencies() {
    let (k, m, n) = (900.0, 0.5, 3);
    let exact = fixed_free_chain_frequencies(n, k, m);
    for (j, &w_exact) in exact.iter().enumerate() {
        let shape = fixed_free_chain_mode(n, j + 1);
        let mut mb = ModelBuilder::new("three bodies", 1.0, Some(2e-5));
        let wall = mb.body(Vec3::zeros(), 1.0, inertia(1.0, 1.0, 1.0));
        mb.model.bodies[wall].fixed = [true; 6];
        let mut prev = NodeRef::Primary(wall);
        for (i, phi) in shape.iter().enumerate() {
            let b = mb.body(
                Vec3::new(0.0, 0.0, 0.1 * (i + 1) as f64),
                m,
                inertia(1.0, 1.0, 1.0),
            );
            mb.model.bodies[b].velocity = Vec3::new(0.0, 0.0, 1e-3 * phi);
            mb.spring(prev, NodeRef::Primary(b), k, 0.0);
            prev = NodeRef::Primary(b);
        }
        let model = mb.build();
        let mut s = CentralDifference::new(&model, 2e-5);
        let mut samples = vec![];
        for _ in 0..(40.0 / w_exact / 2e-5) as usize {
            s.step();
            samples.push((s.time(), s.x[1].z - 0.1));
        }
        let w = 2.0 * std::f64::consts::PI / mean_period(&samples);
        eprintln!(
            "three bodies, mode {}: omega {w:.8} against {w_exact:.8} ({:.2e})",
            j + 1,
            (w - w_exact).abs() / w_exact
        );
        assert!(
            (w - w_exact).abs() / w_exact < 1e-4,
            "mode {}: omega {w} against {w_exact}",
            j + 1
        );
    }
}

/// Simple pendulum at 30 degrees amplitude: a bob on a stiff spring to a secondary node
/// of a fixed body, under gravity, against T = 4 sqrt(l/g) K(sin^2(theta0/2)).
#[test]
fn pendulum_at_30_degrees_has_the_exact_period() {
    let (l, g, theta0) = (1.0, 9.81, std::f64::consts::PI / 6.0);
    let mut mb = ModelBuilder::new("pendulum", 1.0, Some(2e-5));
    mb.model.solution.gravity = Vec3::new(0.0, 0.0, -g);
    let support = mb.body(Vec3::new(-0.2, 0.0, 0.5), 10.0, inertia(1.0, 1.0, 1.0));
    mb.model.bodies[support].fixed = [true; 6];
    let pivot = mb.node(support, Vec3::zeros());
    let bob = mb.body(
        Vec3::new(l * theta0.sin(), 0.0, -l * theta0.cos()),
        1.0,
        inertia(1e-3, 1e-3, 1e-3),
    );
    // Stiff enough that the stretch under the largest tension (~1.5 m g) is ~1e-6 of l.
    mb.spring(pivot, NodeRef::Primary(bob), 1.5e7, 0.0);
    let model = mb.build();
    let mut s = CentralDifference::new(&model, 2e-5);
    let mut samples = vec![];
    for _ in 0..(6.2 / 2e-5) as usize {
        s.step();
        samples.push((s.time(), s.x[bob].x));
    }
    let period = mean_period(&samples);
    let exact = pendulum_period(l, g, theta0);
    eprintln!(
        "pendulum: period {period:.8} against {exact:.8} ({:.2e})",
        (period - exact).abs() / exact
    );
    assert!(
        (period - exact).abs() / exact < 1e-4,
        "period {period} against {exact}"
    );
}

/// Objectivity of the spring: any rigid motion of the whole assembly (rotations through
/// 90 and 180 degrees about skew axes, with a rigid velocity field) gives no force.
#[test]
fn rigid_motion_of_an_assembly_gives_zero_spring_force() {
    let model = hsm::builder::hexapod_chain(3, 1e-5, 11);
    let mut s = CentralDifference::new(&model, 1e-5);
    for (axis, angle) in [
        (Vec3::new(1.0, 2.0, 3.0), 0.5),
        (Vec3::new(-1.0, 0.3, 0.2), 1.0),
        (Vec3::z(), 1.0),
    ] {
        let r = UnitQuaternion::from_scaled_axis(axis.normalize() * angle * std::f64::consts::PI);
        s.impose_rigid_motion(
            &r,
            &Vec3::new(0.3, -2.0, 1.0),
            &Vec3::new(1.0, 2.0, -3.0),
            &(5.0 * axis.normalize()),
        );
        for (i, o) in s.spring_outs().enumerate() {
            // k L0 is 3.6e3 N: forces must vanish to round-off of it.
            assert!(
                o.force.abs() < 1e-8,
                "spring {i}: force {} after a rigid motion",
                o.force
            );
        }
    }
}

/// d'Alembert: a chain of bodies on damped axial springs, its base driven at a constant
/// acceleration A along the chain, settles into rigid motion; the base reaction is then
/// (total mass) A.
#[test]
fn prescribed_acceleration_reaction_is_total_mass_times_acceleration() {
    let a = 20.0;
    let mut mb = ModelBuilder::new("rigid chain", 1.0, Some(1e-5));
    let masses = [2.0, 0.7, 1.1, 0.4];
    let mut prev = None;
    for (i, &m) in masses.iter().enumerate() {
        let b = mb.body(
            Vec3::new(0.0, 0.0, 0.1 * i as f64),
            m,
            inertia(0.01, 0.01, 0.01),
        );
        mb.model.bodies[b].fixed = [true, true, false, true, true, true];
        if let Some(p) = prev {
            // Heavily damped stiff springs: the chain becomes rigid within a few ms.
            mb.spring(NodeRef::Primary(p), NodeRef::Primary(b), 1e6, 2e3);
        }
        prev = Some(b);
    }
    let c = mb.curve(&[0.0, 1.0], &[a, a], Extrapolation::Hold);
    mb.prescribe(0, 2, MotionKind::Acceleration, ModelBuilder::function(c));
    let model = mb.build();
    let mut s = CentralDifference::new(&model, 1e-5);
    for _ in 0..20_000 {
        s.step();
    }
    let total: f64 = masses.iter().sum();
    let reaction = s.reaction_force[0].z;
    assert!(
        (reaction - total * a).abs() / (total * a) < 1e-6,
        "reaction {reaction} against {}",
        total * a
    );
    // The base itself follows the prescription exactly: v = A t.
    assert!((s.v[0].z - a * s.time()).abs() < 1e-9);
}
