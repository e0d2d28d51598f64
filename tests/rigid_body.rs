//! Torque-free asymmetric rigid body (Landau & Lifshitz, Mechanics, sec. 37; the
//! tennis-racket or intermediate-axis theorem): the angular momentum vector is
//! constant in world axes, the kinetic energy is constant, and a spin close to the
//! intermediate principal axis flips over periodically.

use hsm::builder::ModelBuilder;
use hsm::model::{Mat3, Vec3};
use hsm::solver::CentralDifference;

fn free_body(omega: Vec3, dt: f64, inertia: Mat3) -> hsm::model::Model {
    let mut mb = ModelBuilder::new("torque-free body", 1.0, Some(dt));
    let b = mb.body(Vec3::zeros(), 1.0, inertia);
    mb.model.bodies[b].angular_velocity = omega;
    mb.build()
}

/// A non-diagonal tensor in global axes: principal moments 1, 2, 3 on rotated axes.
fn rotated_inertia() -> Mat3 {
    let r = nalgebra::Rotation3::from_euler_angles(0.4, -0.7, 1.1).into_inner();
    r * Mat3::from_diagonal(&Vec3::new(1.0, 2.0, 3.0)) * r.transpose()
}

#[test]
fn torque_free_body_conserves_angular_momentum_and_orthonormality_over_1e5_steps() {
    let inertia = rotated_inertia();
    let model = free_body(Vec3::new(1.0, 2.0, -0.5), 1e-3, inertia);
    let mut s = CentralDifference::new(&model, 1e-3);
    let l0 = inertia * s.omega[0];
    let e0 = s.kinetic_energy();
    let mut worst_ortho: f64 = 0.0;
    for _ in 0..100_000 {
        s.step();
        let r = s.rot[0];
        worst_ortho = worst_ortho.max((r.transpose() * r - Mat3::identity()).abs().max());
    }
    // World angular momentum from the current world inertia tensor and angular velocity.
    let rel = s.rotation_from_initial(0).to_rotation_matrix().into_inner();
    let l = rel * inertia * rel.transpose() * s.omega[0];
    assert!(
        (l - l0).norm() / l0.norm() < 1e-10,
        "|dL|/|L| = {:e}",
        (l - l0).norm() / l0.norm()
    );
    assert!(worst_ortho < 1e-12, "orthonormality error {worst_ortho:e}");
    // Energy is not an exact invariant of the splitting, but stays bounded and close.
    assert!((s.kinetic_energy() - e0).abs() / e0 < 1e-4);
}

#[test]
fn spin_near_intermediate_axis_flips_and_spin_near_major_axis_does_not() {
    // Principal axes = global axes; I = (1, 2, 3). Spin mostly about axis 2 (intermediate).
    let inertia = Mat3::from_diagonal(&Vec3::new(1.0, 2.0, 3.0));
    let model = free_body(Vec3::new(1e-3, 5.0, 1e-3), 1e-4, inertia);
    let mut s = CentralDifference::new(&model, 1e-4);
    let mut min_wy = f64::INFINITY;
    for _ in 0..50_000 {
        s.step();
        // Angular velocity in body axes: its y component reverses in a flip.
        let rel = s.rotation_from_initial(0).to_rotation_matrix().into_inner();
        let wb = rel.transpose() * s.omega[0];
        min_wy = min_wy.min(wb.y);
    }
    assert!(
        min_wy < -4.9,
        "intermediate-axis spin did not flip: min body wy = {min_wy}"
    );

    // Same perturbation about the major axis (3): stable, stays within a few percent.
    let model = free_body(Vec3::new(1e-3, 1e-3, 5.0), 1e-4, inertia);
    let mut s = CentralDifference::new(&model, 1e-4);
    let mut min_wz = f64::INFINITY;
    for _ in 0..50_000 {
        s.step();
        let rel = s.rotation_from_initial(0).to_rotation_matrix().into_inner();
        min_wz = min_wz.min((rel.transpose() * s.omega[0]).z);
    }
    assert!(min_wz > 4.99, "major-axis spin drifted: {min_wz}");
}
