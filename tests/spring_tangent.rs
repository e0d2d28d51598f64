//! The spring's tangent stiffness K = -dF/dx and damping C = -dF/dv (for the implicit,
//! static and modal solutions of later issues) against central finite differences of
//! the forces it applies, for every law and action, at a general 3-D configuration
//! with relative velocity (so that the geometric and the damper terms both count).

use hsm::builder::ModelBuilder;
use hsm::elements::spring::SpringGroup;
use hsm::model::{Extrapolation, Mat3, Model, NodeRef, SpringAction, SpringLaw, Vec3};
use nalgebra::Matrix6;

/// A model with one spring between two free points, built only for its spring group.
fn one_spring(action: SpringAction, tabulated: bool) -> Model {
    let mut mb = ModelBuilder::new("tangent", 1.0, Some(1e-4));
    let a = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    let b = mb.body(Vec3::new(0.3, 0.1, -0.2), 1.0, Mat3::identity());
    let s = mb.spring(NodeRef::Primary(a), NodeRef::Primary(b), 3.0e3, 25.0);
    mb.model.springs[s].action = action;
    mb.model.springs[s].free_length = 0.3;
    mb.model.springs[s].slack = 0.01;
    if tabulated {
        // A stiffening law; the test configurations sit inside one of its segments.
        let c = mb.curve(
            &[-0.2, -0.05, 0.0, 0.05, 0.2],
            &[-900.0, -120.0, 0.0, 150.0, 1200.0],
            Extrapolation::Linear,
        );
        mb.model.springs[s].law = SpringLaw::Tabulated {
            curve: c,
            scale: 2.0,
        };
    }
    mb.build()
}

/// Forces on the two points, stacked (point 1, point 2).
fn forces(g: &SpringGroup, pos: &[Vec3], vel: &[Vec3], curves: &[hsm::model::Curve]) -> [f64; 6] {
    let f = g.evaluate(0, pos, vel, curves).force_vector;
    [f.x, f.y, f.z, -f.x, -f.y, -f.z]
}

fn check(action: SpringAction, tabulated: bool, stretch: f64) {
    let model = one_spring(action, tabulated);
    let g = SpringGroup::new(&model, |n| match n {
        NodeRef::Primary(b) => b,
        NodeRef::Secondary(_) => unreachable!(),
    });
    let dir = Vec3::new(0.3, 0.1, -0.2).normalize();
    let pos = [
        Vec3::new(0.01, -0.02, 0.03),
        Vec3::new(0.01, -0.02, 0.03) + (0.3 + stretch) * dir + Vec3::new(0.004, -0.003, 0.002),
    ];
    let vel = [Vec3::new(0.2, -0.1, 0.05), Vec3::new(-0.3, 0.4, 0.1)];
    let (k, c) = g.tangent(0, &pos, &vel, &model.curves);
    let h = 1e-7;
    let mut k_fd = Matrix6::zeros();
    let mut c_fd = Matrix6::zeros();
    for j in 0..6 {
        for (fd, perturb_velocity) in [(&mut k_fd, false), (&mut c_fd, true)] {
            let (mut plus, mut minus) = ((pos, vel), (pos, vel));
            let (pv, mv) = if perturb_velocity {
                (&mut plus.1, &mut minus.1)
            } else {
                (&mut plus.0, &mut minus.0)
            };
            pv[j / 3][j % 3] += h;
            mv[j / 3][j % 3] -= h;
            let fp = forces(&g, &plus.0, &plus.1, &model.curves);
            let fm = forces(&g, &minus.0, &minus.1, &model.curves);
            for i in 0..6 {
                fd[(i, j)] = -(fp[i] - fm[i]) / (2.0 * h);
            }
        }
    }
    let scale = k.abs().max().max(1.0);
    assert!(
        (k - k_fd).abs().max() < 1e-6 * scale,
        "{action:?} tabulated {tabulated}: K\n{k}\nfinite differences\n{k_fd}"
    );
    assert!(
        (c - c_fd).abs().max() < 1e-6 * c.abs().max().max(1.0),
        "{action:?}: C\n{c}\n{c_fd}"
    );
}

#[test]
fn linear_spring_tangent_equals_finite_differences() {
    check(SpringAction::Both, false, 0.02);
    check(SpringAction::Both, false, -0.03);
}

#[test]
fn tabulated_spring_tangent_equals_finite_differences() {
    check(SpringAction::Both, true, 0.08);
    check(SpringAction::Both, true, -0.1);
}

#[test]
fn one_sided_springs_tangent_equals_finite_differences_engaged_and_not() {
    check(SpringAction::TensionOnly, false, 0.05); // past the slack: engaged
    check(SpringAction::TensionOnly, false, 0.005); // inside the slack: K = C = 0
    check(SpringAction::CompressionOnly, true, -0.1);
    check(SpringAction::CompressionOnly, false, 0.02); // stretched facet: K = C = 0
}
