//! Helpers shared by the beam tests: sections, beams between bodies, and a Newton
//! solve of a cantilever's static equilibrium with the element's tangent.
#![allow(dead_code)]

use hsm::builder::ModelBuilder;
use hsm::elements::beam::BeamFamily;
use hsm::elements::family::{ElementFamily, KinematicsBuffers, rotation_of};
use hsm::model::{Beam, BeamSection, Mat3, Model, NodeRef, SectionOrientation, Vec3};
use nalgebra::{Matrix6, Vector6};

/// A section with unequal bending stiffnesses and (optionally) shear areas.
pub fn section(shear: bool) -> BeamSection {
    BeamSection {
        e: 2.0e5,
        g: 7.5e4,
        area: 12.0,
        iy: 3.0,
        iz: 0.8,
        j: 2.2,
        shear_area_z: if shear { 9.0 } else { 0.0 },
        shear_area_y: if shear { 5.0 } else { 0.0 },
    }
}

pub fn beam(
    id: u32,
    a: NodeRef,
    b: NodeRef,
    towards: Vec3,
    section: BeamSection,
    beta: f64,
) -> Beam {
    Beam {
        id,
        nodes: [a, b],
        orientation: SectionOrientation::Vector(towards),
        section,
        damping: beta,
    }
}

/// Two unit bodies at `x1`, `x2` joined by one beam between their centres (points 0
/// and 1 of the family).
pub fn two_body_beam(x1: Vec3, x2: Vec3, towards: Vec3, section: BeamSection, beta: f64) -> Model {
    let mut mb = ModelBuilder::new("one beam", 1.0, Some(1e-4));
    let a = mb.body(x1, 1.0, Mat3::identity());
    let b = mb.body(x2, 1.0, Mat3::identity());
    mb.elements().beams.push(beam(
        1,
        NodeRef::Primary(a),
        NodeRef::Primary(b),
        towards,
        section,
        beta,
    ));
    mb.build()
}

/// The family of a model whose beams join primary nodes only (point p = body p).
pub fn family_of_primaries(model: &Model) -> BeamFamily {
    BeamFamily::new(model, &|n| match n {
        NodeRef::Primary(b) => b,
        NodeRef::Secondary(_) => panic!("primary nodes only"),
    })
}

/// The static equilibrium of beam 0 with end 1 (point 0) held and the load `load`
/// (force, moment in global axes) on end 2 (point 1), by Newton's method with the
/// tangent, from the state in `k`. Returns the number of iterations.
pub fn solve_cantilever(
    family: &mut BeamFamily,
    k: &mut KinematicsBuffers,
    load: &Vector6<f64>,
) -> usize {
    for iteration in 1..=50 {
        family.evaluate(&k.view());
        let loads = family.end_loads(0);
        let mut residual = Vector6::zeros();
        residual.fixed_rows_mut::<3>(0).copy_from(&(loads.force[1]));
        residual
            .fixed_rows_mut::<3>(3)
            .copy_from(&(loads.moment[1]));
        residual += load;
        let t = family.tangent(0, &k.view());
        let k22: Matrix6<f64> = t.stiffness.fixed_view::<6, 6>(6, 6).into_owned();
        let step = k22.lu().solve(&residual).expect("regular tangent");
        k.pos[1] += step.fixed_rows::<3>(0);
        k.turn[1] = rotation_of(&step.fixed_rows::<3>(3).into_owned()) * k.turn[1];
        let size = step.fixed_rows::<3>(0).norm() + step.fixed_rows::<3>(3).norm();
        if size < 1e-15 {
            family.evaluate(&k.view());
            return iteration;
        }
    }
    panic!("Newton did not converge");
}

/// Rotation vector of a rotation matrix (angle below pi), from the skew part and the
/// trace by atan2: accurate for small angles too, where an arc cosine of the trace
/// loses half the digits.
pub fn rotation_vector(r: &Mat3) -> Vec3 {
    let w = 0.5
        * Vec3::new(
            r[(2, 1)] - r[(1, 2)],
            r[(0, 2)] - r[(2, 0)],
            r[(1, 0)] - r[(0, 1)],
        );
    let s = w.norm();
    if s == 0.0 {
        return Vec3::zeros();
    }
    w * (s.atan2(0.5 * (r.trace() - 1.0)) / s)
}
