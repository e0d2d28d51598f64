//! Rotation updates of rigid bodies.
//!
//! A body whose three rotations are free keeps its angular momentum in principal
//! body axes and its orientation as a unit quaternion, and rotates by the splitting
//! of Dullweber, Leimkuhler and McLachlan (J. Chem. Phys. 107, 5840, 1997): the free
//! rigid-body flow is the composition of exact rotations about the principal axes,
//! R1(h/2) R2(h/2) R3(h) R2(h/2) R1(h/2). Each sub-rotation turns the body and, in
//! body axes, the angular momentum by the same angle, so the world angular momentum
//! of a torque-free body is conserved to round-off and the orientation stays a
//! rotation. The angle of each sub-rotation is taken from the Cayley map,
//! psi = 4 atan(phi / 4) for the exact phi = h L_k / I_k: a rotation still (so the
//! invariants above hold exactly), second-order accurate, and free of trigonometric
//! calls, which matters in the time loop.

use crate::model::{Mat3, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};

/// cos and sin of psi/2, with psi = 4 atan(phi/4) (rational in phi, exactly on the unit circle).
#[inline]
fn cayley_half_angle(phi: f64) -> (f64, f64) {
    let t = 0.25 * phi;
    let d = 1.0 / (1.0 + t * t);
    ((1.0 - t * t) * d, 2.0 * t * d)
}

/// One exact-axis sub-rotation about principal axis `K` over time `h`. (The axis is
/// a const parameter so every index is known at compile time and the components stay
/// in registers.)
#[inline(always)]
fn rotate_about_principal_axis<const K: usize>(
    q: &mut Quaternion<f64>,
    l: &mut Vec3,
    inv_inertia: &Vec3,
    h: f64,
) {
    let k = K;
    let phi = h * l[k] * inv_inertia[k];
    let (c, s) = cayley_half_angle(phi);
    // The momentum, in body axes, turns by -psi about axis k.
    let (cp, sp) = (c * c - s * s, 2.0 * c * s);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let (li, lj) = (l[i], l[j]);
    l[i] = cp * li + sp * lj;
    l[j] = -sp * li + cp * lj;
    // The body turns by +psi about its own axis k: q <- q (c, s e_k), written out
    // for a factor with one vector component (8 products instead of 16).
    let (w, v) = (q.w, Vec3::new(q.i, q.j, q.k));
    let mut nv = c * v;
    nv[k] += s * w;
    // v x (s e_k): components i and j only.
    nv[i] += s * v[j];
    nv[j] -= s * v[i];
    *q = Quaternion::new(c * w - s * v[k], nv[0], nv[1], nv[2]);
}

/// Free rotation over `dt` of a body with principal inverse inertias `inv_inertia`,
/// momentum `l` in principal axes and orientation `q` (principal axes to world).
/// Renormalises `q` (round-off only: every factor is a unit quaternion).
pub fn free_rotation(q: &mut Quaternion<f64>, l: &mut Vec3, inv_inertia: &Vec3, dt: f64) {
    free_rotations(
        &[0],
        std::slice::from_mut(q),
        std::slice::from_mut(l),
        std::slice::from_ref(inv_inertia),
        dt,
    );
}

/// `free_rotation` of many bodies at once (`bodies` indexes the slices). Each
/// sub-rotation is a pass over all bodies: the passes have no dependency from one
/// body to the next, so the divisions of different bodies overlap in the pipeline
/// instead of waiting on each other.
pub fn free_rotations(
    bodies: &[u32],
    q: &mut [Quaternion<f64>],
    l: &mut [Vec3],
    inv_inertia: &[Vec3],
    dt: f64,
) {
    // The symmetric splitting R1(h/2) R2(h/2) R3(h) R2(h/2) R1(h/2).
    let h = 0.5 * dt;
    pass::<0>(bodies, q, l, inv_inertia, h);
    pass::<1>(bodies, q, l, inv_inertia, h);
    pass::<2>(bodies, q, l, inv_inertia, dt);
    pass::<1>(bodies, q, l, inv_inertia, h);
    pass::<0>(bodies, q, l, inv_inertia, h);
    for &b in bodies {
        let b = b as usize;
        let inv = 1.0 / q[b].norm();
        q[b] *= inv;
    }
}

fn pass<const K: usize>(
    bodies: &[u32],
    q: &mut [Quaternion<f64>],
    l: &mut [Vec3],
    inv_inertia: &[Vec3],
    h: f64,
) {
    for &b in bodies {
        let b = b as usize;
        rotate_about_principal_axis::<K>(&mut q[b], &mut l[b], &inv_inertia[b], h);
    }
}

/// Rotation matrix of a unit quaternion (no normalisation: the caller keeps q unit).
#[inline]
pub fn rotation_matrix(q: &Quaternion<f64>) -> Mat3 {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let (xx, yy, zz) = (x * x, y * y, z * z);
    let (xy, xz, yz) = (x * y, x * z, y * z);
    let (wx, wy, wz) = (w * x, w * y, w * z);
    Mat3::new(
        1.0 - 2.0 * (yy + zz),
        2.0 * (xy - wz),
        2.0 * (xz + wy),
        2.0 * (xy + wz),
        1.0 - 2.0 * (xx + zz),
        2.0 * (yz - wx),
        2.0 * (xz - wy),
        2.0 * (yz + wx),
        1.0 - 2.0 * (xx + yy),
    )
}

/// Exact rotation of `q` by the world-frame rotation vector `theta`: q <- exp(theta) q.
/// Used for bodies with constrained rotations, whose angular velocity is kept in world axes.
pub fn rotate_world(q: &mut Quaternion<f64>, theta: &Vec3) {
    let r = UnitQuaternion::from_scaled_axis(*theta);
    *q = r.into_inner() * *q;
    let n = q.norm();
    *q /= n;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cayley_angle_is_unit_and_close_to_exact() {
        for phi in [1e-3, 0.1, 0.5] {
            let (c, s) = cayley_half_angle(phi);
            assert!((c * c + s * s - 1.0).abs() < 1e-15);
            let psi = 2.0 * s.atan2(c);
            // psi = 4 atan(phi/4) = phi - phi^3/48 + ...
            assert!(
                (psi - phi).abs() < phi.powi(3) / 40.0,
                "phi {phi}: psi {psi}"
            );
        }
    }

    #[test]
    fn rotation_about_one_principal_axis_is_uniform_spin() {
        // Spin about axis 3 only: L stays on axis 3, the body turns by about omega t.
        let mut q = Quaternion::identity();
        let inv_i = Vec3::new(1.0, 2.0, 4.0);
        let mut l = Vec3::new(0.0, 0.0, 0.25); // omega_z = 1
        let dt = 1e-3;
        for _ in 0..1000 {
            free_rotation(&mut q, &mut l, &inv_i, dt);
        }
        assert_eq!(l, Vec3::new(0.0, 0.0, 0.25));
        let angle = 2.0 * q.k.atan2(q.w);
        assert!((angle - 1.0).abs() < 1e-7, "{angle}");
    }

    #[test]
    fn batched_rotations_equal_single_ones_bit_for_bit() {
        let mut q = vec![Quaternion::identity(); 3];
        let mut l = vec![
            Vec3::new(0.3, -1.0, 2.0),
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::new(-2.0, 0.1, 0.5),
        ];
        let inv = vec![
            Vec3::new(1.0, 0.5, 0.25),
            Vec3::new(2.0, 3.0, 1.0),
            Vec3::new(1.0, 1.0, 1.5),
        ];
        let (mut q1, mut l1) = (q.clone(), l.clone());
        free_rotations(&[0, 2], &mut q, &mut l, &inv, 0.01);
        for b in [0, 2] {
            free_rotation(&mut q1[b], &mut l1[b], &inv[b], 0.01);
            assert_eq!(q[b], q1[b]);
            assert_eq!(l[b], l1[b]);
        }
        assert_eq!(l[1], l1[1]);
    }

    #[test]
    fn rotation_matrix_matches_nalgebra() {
        let u = UnitQuaternion::from_euler_angles(0.3, -1.2, 2.0);
        let r = rotation_matrix(u.quaternion());
        assert!((r - u.to_rotation_matrix().into_inner()).norm() < 1e-15);
    }
}
