//! The time loop allocates nothing with joints and actuated legs: a counting global
//! allocator sees no allocation during steps of a column of bodies joined by every
//! joint type and by legs whose strokes move, serial or on rayon's pool.

use hsm::builder::ModelBuilder;
use hsm::model::{Actuator, Extrapolation, Joint, JointKind, Mat3, Model, Vec3};
use hsm::solver::CentralDifference;

mod alloc_counter;
use alloc_counter::*;

const KINDS: [JointKind; 5] = [
    JointKind::Spherical,
    JointKind::Revolute,
    JointKind::Cylindrical,
    JointKind::Universal,
    JointKind::Welded,
];

/// n + 1 bodies 15 mm apart; between each pair a joint (the types in turn) at the
/// middle and a leg off the axis whose stroke ramps.
fn column(n: usize) -> Model {
    let mut mb = ModelBuilder::new("joint column", 1.0, Some(1e-5));
    for i in 0..=n {
        mb.body(
            Vec3::new(0.0, 0.0, 0.015 * i as f64),
            0.25,
            Mat3::identity() * 2e-4,
        );
    }
    mb.model.bodies[0].fixed = [true; 6];
    mb.model.bodies[n].velocity = Vec3::new(0.1, 0.0, 0.05);
    mb.model.bodies[n].angular_velocity = Vec3::new(0.0, 3.0, 1.0);
    let curve = mb.curve(&[0.0, 0.01], &[0.0, 1e-4], Extrapolation::Hold);
    for i in 0..n {
        let z = 0.015 * i as f64 + 0.0075;
        let a = mb.node(i, Vec3::new(0.0, 0.0, z));
        let b = mb.node(i + 1, Vec3::new(0.0, 0.0, z));
        mb.elements().joints.push(Joint {
            id: i as u32 + 1,
            nodes: [a, b],
            kind: KINDS[i % 5],
            frame: Mat3::identity(),
            translational_stiffness: 1e6,
            rotational_stiffness: 50.0,
            translational_damping: 10.0,
            rotational_damping: 0.01,
        });
        let lo = mb.node(i, Vec3::new(0.01, 0.0, 0.015 * i as f64 + 0.002));
        let up = mb.node(i + 1, Vec3::new(0.01, 0.0, 0.015 * (i + 1) as f64 - 0.002));
        mb.elements().actuators.push(Actuator {
            id: i as u32 + 1,
            nodes: [lo, up],
            stiffness: 1e5,
            damping: 5.0,
            stroke: Some(ModelBuilder::function(curve)),
            free_length: 0.011,
        });
    }
    mb.build()
}

#[test]
fn stepping_joints_and_actuators_allocates_nothing() {
    let model = column(10);
    let mut s = CentralDifference::new(&model, 1e-5);
    assert_eq!(s.families().len(), 2);
    let mut state = s.new_state();
    s.step();
    let before = mine();
    for _ in 0..2000 {
        s.step();
    }
    s.fill_state(&mut state);
    let _ = s.energies();
    let serial = mine() - before;
    assert_eq!(serial, 0, "serial steps allocated {serial} times");
    // The tangents, as the re-estimates of the critical step ask for them.
    let k = s.kinematics(s.time(), 0.0);
    let mut t = hsm::elements::family::Tangent::zeros(2);
    let before = mine();
    for f in s.families() {
        for i in 0..f.len() {
            f.tangent_into(i, &k, &mut t);
        }
    }
    let tangents = mine() - before;
    assert_eq!(tangents, 0, "tangents allocated {tangents} times");
    assert!(s.first_non_finite_body().is_none());

    // Parallel element loops, more than one task (256 elements) per family.
    let model = column(300);
    let mut s = CentralDifference::new(&model, 1e-5);
    s.set_parallel(true);
    let pool = two_thread_pool();
    let n = parallel_allocations(&pool, 200, 1000, || s.step());
    assert_eq!(n, 0, "parallel steps allocated {n} times");
    assert!(s.first_non_finite_body().is_none());
}
