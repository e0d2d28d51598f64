//! The beam's tangent stiffness and damping (family::Tangent convention) against
//! central finite differences of its loads (`numerical_tangent`) at a generally
//! deformed, rotated and moving state, with shear flexibility, unequal bending
//! stiffnesses and stiffness-proportional damping; and, at the undeformed state, against
//! the closed-form 12 x 12 stiffness of a Timoshenko space-frame element (Przemieniecki,
//! Theory of Matrix Structural Analysis, 1968, ch. 5), rotated to the beam's axes.

mod beam_common;

use beam_common::*;
use hsm::elements::beam::{BeamFamily, deformation, initial_frame, local_stiffness, shear_ratio};
use hsm::elements::family::{
    ElementFamily, KinematicsBuffers, Matrix12, numerical_tangent, rotation_of,
};
use hsm::model::Vec3;
use nalgebra::DMatrix;

const TOWARDS: Vec3 = Vec3::new(0.3, -0.1, 1.0);

/// Largest entry of |a - b| over the largest entry of |b|.
fn relative(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

/// A beam from (0.1, -0.2, 0.3) to (1.1, 1.8, -0.2) turned rigidly by a large rotation,
/// then stretched, bent, sheared and twisted (end rotations of about `amplitude` times
/// 0.15 rad relative to the chord), with every end moving.
fn deformed_state(
    family: &mut BeamFamily,
    x1: Vec3,
    x2: Vec3,
    amplitude: f64,
) -> KinematicsBuffers {
    let mut k = KinematicsBuffers::at_rest(&[x1, x2]);
    let q = rotation_of(&Vec3::new(0.9, -1.7, 0.6));
    let c = Vec3::new(0.4, 0.3, -0.8);
    k.pos[0] = q * x1 + c;
    k.pos[1] = q * x2 + c + amplitude * Vec3::new(0.011, -0.017, 0.023);
    k.turn[0] = rotation_of(&(amplitude * Vec3::new(0.08, -0.05, 0.11))) * q;
    k.turn[1] = rotation_of(&(amplitude * Vec3::new(-0.13, 0.07, 0.04))) * q;
    k.vel = vec![Vec3::new(0.3, -0.2, 0.5), Vec3::new(-0.4, 0.6, 0.1)];
    k.omega = vec![Vec3::new(1.1, -0.7, 0.4), Vec3::new(-0.5, 0.9, 1.3)];
    family.evaluate(&k.view());
    k
}

fn check_against_finite_differences(shear: bool, beta: f64, amplitude: f64) -> (f64, f64) {
    let (x1, x2) = (Vec3::new(0.1, -0.2, 0.3), Vec3::new(1.1, 1.8, -0.2));
    let model = two_body_beam(x1, x2, TOWARDS, section(shear), beta);
    let mut family = family_of_primaries(&model);
    let k = deformed_state(&mut family, x1, x2, amplitude);
    let t = family.tangent(0, &k.view());
    let fd = numerical_tangent(&mut family, 0, &k, 1e-6);
    let ek = relative(&t.stiffness, &fd.stiffness);
    let ec = if beta > 0.0 {
        relative(&t.damping, &fd.damping)
    } else {
        assert_eq!(t.damping, Matrix12::zeros());
        0.0
    };
    let mut out = [0.0; 15];
    family.output(0, &mut out);
    let largest = out[10..14].iter().fold(0.0f64, |a, r| a.max(r.abs()));
    println!(
        "shear {shear} beta {beta}, largest end rotation {largest:.3} rad: stiffness {ek:.2e}, damping {ec:.2e}"
    );
    // The state is far from equilibrium, so the geometric part is a visible share of K.
    let e0 = initial_frame(&x1, &x2, &TOWARDS);
    let d = deformation(
        &k.pos[0],
        &k.pos[1],
        &(k.turn[0] * e0),
        &(k.turn[1] * e0),
        (x2 - x1).norm(),
    );
    let material = d.b.transpose() * local_stiffness(&section(shear), (x2 - x1).norm()) * d.b;
    let geometric = (&t.stiffness - material).amax() / t.stiffness.amax();
    println!("  geometric share of the stiffness {geometric:.1e}");
    assert!(
        geometric > 1e-3,
        "the test state exercises the geometric terms"
    );
    assert!(ek < 3e-6, "stiffness off finite differences by {ek:e}");
    assert!(ec < 3e-6, "damping off finite differences by {ec:e}");
    (ek, ec)
}

#[test]
fn tangent_matches_finite_differences_at_a_deformed_rotated_moving_state() {
    check_against_finite_differences(false, 0.0, 1.0);
    check_against_finite_differences(true, 0.0, 1.0);
    check_against_finite_differences(true, 2.5e-3, 1.0);
}

/// The rotation measure psi / sin psi has three forms (a series below tan^2 psi = 0.01,
/// a closed form to 60 degrees, an arc tangent beyond): each is checked.
#[test]
fn tangent_matches_finite_differences_for_small_moderate_and_large_end_rotations() {
    for amplitude in [0.2, 1.0, 9.0] {
        check_against_finite_differences(true, 2.5e-3, amplitude);
    }
}

/// The textbook Timoshenko space-frame stiffness in local axes, dofs
/// [u1 v1 w1 rx1 ry1 rz1 u2 v2 w2 rx2 ry2 rz2].
fn przemieniecki(s: &hsm::model::BeamSection, l: f64) -> Matrix12 {
    let mut k = Matrix12::zeros();
    let ea = s.e * s.area / l;
    let gj = s.g * s.j / l;
    for (i, j, v) in [
        (0, 0, ea),
        (0, 6, -ea),
        (6, 6, ea),
        (3, 3, gj),
        (3, 9, -gj),
        (9, 9, gj),
    ] {
        k[(i, j)] = v;
        k[(j, i)] = v;
    }
    // Bending in x-y (v, rz; Iz, shear area y) and x-z (w, ry; Iy, shear area z, with
    // the signs of the coupling terms reversed).
    for (v, r, inertia, area, sign) in [
        (1, 5, s.iz, s.shear_area_y, 1.0),
        (2, 4, s.iy, s.shear_area_z, -1.0),
    ] {
        let phi = shear_ratio(s.e, s.g, inertia, area, l);
        let c = s.e * inertia / (1.0 + phi);
        let entries = [
            (v, v, 12.0 / l.powi(3)),
            (v, r, sign * 6.0 / l.powi(2)),
            (v, v + 6, -12.0 / l.powi(3)),
            (v, r + 6, sign * 6.0 / l.powi(2)),
            (r, r, (4.0 + phi) / l),
            (r, v + 6, -sign * 6.0 / l.powi(2)),
            (r, r + 6, (2.0 - phi) / l),
            (v + 6, v + 6, 12.0 / l.powi(3)),
            (v + 6, r + 6, -sign * 6.0 / l.powi(2)),
            (r + 6, r + 6, (4.0 + phi) / l),
        ];
        for (i, j, x) in entries {
            k[(i, j)] = c * x;
            k[(j, i)] = c * x;
        }
    }
    k
}

#[test]
fn undeformed_tangent_is_the_timoshenko_space_frame_stiffness_rotated_to_the_beam() {
    let (x1, x2) = (Vec3::new(0.1, -0.2, 0.3), Vec3::new(1.1, 1.8, -0.2));
    let towards = Vec3::new(0.3, -0.1, 1.0);
    for shear in [false, true] {
        let s = section(shear);
        let model = two_body_beam(x1, x2, towards, s, 0.0);
        let mut family = family_of_primaries(&model);
        let k = KinematicsBuffers::at_rest(&[x1, x2]);
        family.evaluate(&k.view());
        let t = family.tangent(0, &k.view());
        let e = hsm::elements::beam::initial_frame(&x1, &x2, &towards);
        let mut rotate = Matrix12::zeros();
        for b in 0..4 {
            rotate
                .fixed_view_mut::<3, 3>(3 * b, 3 * b)
                .copy_from(&e.transpose());
        }
        let expected = rotate.transpose() * przemieniecki(&s, (x2 - x1).norm()) * rotate;
        let err = relative(
            &t.stiffness,
            &DMatrix::from_column_slice(12, 12, expected.as_slice()),
        );
        println!("shear {shear}: undeformed tangent vs Przemieniecki {err:.2e}");
        assert!(err < 1e-12, "{err:e}");
    }
}
