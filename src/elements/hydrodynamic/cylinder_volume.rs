//! The volume of a fluid cylinder between two end plates, as a function of the plates'
//! centres c1, c2 and unit normals n1, n2 (each normal fixed to its plate's body), and
//! its derivatives with respect to the two plates' motion.
//!
//! The cylinder has its axis along n1 through c1 and cross-section area A (normal to
//! the axis); plate 1 closes it in its own plane, plate 2 in the plane through c2
//! normal to n2. The axis meets plate 2 at c1 + h n1 with (c1 + h n1 - c2) . n2 = 0, so
//!   h = d . n2 / s,  d = c2 - c1,  s = n1 . n2,  V = A h,
//! exactly (a cylinder cut obliquely has the volume of its mean height), while the cut
//! stays inside the cylinder's length (tilts below atan(h / r)).
//!
//! Generalised coordinates q = [c1, theta1, c2, theta2] (theta: small rotation of the
//! plate's body, dn = theta x n, the centre held; the order of `Tangent`). The gradient
//! G = dV/dq is
//!   G_c1 = -A n2 / s,  G_c2 = A n2 / s,
//!   G_theta1 = n1 x dV/dn1 = -(V / s) n1 x n2,
//!   G_theta2 = n2 x dV/dn2 = (A / s) n2 x d + (V / s) n1 x n2,
//! which sums to no force and no moment about the origin under a rigid motion.

use super::hexahedron_volume::skew;
use crate::model::{Mat3, Vec3};
use nalgebra::{SMatrix, SVector};

pub type Vector12 = SVector<f64, 12>;
pub type Matrix12 = SMatrix<f64, 12, 12>;
type Rows3 = SMatrix<f64, 3, 12>;
type Row = SMatrix<f64, 1, 12>;

/// One cylinder's geometry at one state.
#[derive(Debug, Clone, Copy)]
pub struct Cylinder {
    pub c: [Vec3; 2],
    pub n: [Vec3; 2],
    pub area: f64,
}

impl Cylinder {
    /// The volume and its gradient G = dV/dq.
    pub fn volume_and_gradient(&self) -> (f64, Vector12) {
        let [n1, n2] = self.n;
        let d = self.c[1] - self.c[0];
        let s = n1.dot(&n2);
        let a = self.area;
        let v = a * d.dot(&n2) / s;
        let w = n1.cross(&n2);
        let mut g = Vector12::zeros();
        g.fixed_rows_mut::<3>(0).copy_from(&(-a / s * n2));
        g.fixed_rows_mut::<3>(3).copy_from(&(-v / s * w));
        g.fixed_rows_mut::<3>(6).copy_from(&(a / s * n2));
        g.fixed_rows_mut::<3>(9)
            .copy_from(&(a / s * n2.cross(&d) + v / s * w));
        (v, g)
    }

    /// dG/dq (row: component of G, column: coordinate). It is not symmetric in its
    /// rotation blocks: rotations do not commute (its symmetric part is the Hessian on
    /// the manifold).
    pub fn gradient_derivative(&self) -> Matrix12 {
        let [n1, n2] = self.n;
        let d = self.c[1] - self.c[0];
        let s = n1.dot(&n2);
        let a = self.area;
        let (v, g) = self.volume_and_gradient();
        let w = n1.cross(&n2);
        // Variations of d, n1, n2, s, V and w as rows over dq.
        let block = |m: &Mat3, col: usize| {
            let mut r = Rows3::zeros();
            r.fixed_view_mut::<3, 3>(0, col).copy_from(m);
            r
        };
        let dd = block(&-Mat3::identity(), 0) + block(&Mat3::identity(), 6);
        let dn1 = block(&-skew(&n1), 3);
        let dn2 = block(&-skew(&n2), 9);
        let ds: Row = n2.transpose() * dn1 + n1.transpose() * dn2;
        let dv: Row = g.transpose();
        let dw = -skew(&n2) * dn1 + skew(&n1) * dn2;
        // d(V / s) and d(A / s).
        let dv_s: Row = dv / s - v / (s * s) * ds;
        let da_s: Row = -a / (s * s) * ds;
        let g_c2 = a / s * dn2 + n2 * da_s;
        let g_t1 = -(w * dv_s + v / s * dw);
        let n2d = n2.cross(&d);
        let g_t2 = a / s * (-skew(&d) * dn2 + skew(&n2) * dd) + n2d * da_s + w * dv_s + v / s * dw;
        let mut m = Matrix12::zeros();
        m.fixed_view_mut::<3, 12>(0, 0).copy_from(&-g_c2);
        m.fixed_view_mut::<3, 12>(3, 0).copy_from(&g_t1);
        m.fixed_view_mut::<3, 12>(6, 0).copy_from(&g_c2);
        m.fixed_view_mut::<3, 12>(9, 0).copy_from(&g_t2);
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elements::family::rotation_of;
    use crate::elements::test_rng::Rng;
    use approx::assert_relative_eq;

    fn tilted(rng: &mut Rng) -> Cylinder {
        Cylinder {
            c: [
                0.01 * rng.vec(),
                Vec3::new(0.0, 0.0, 0.01) + 0.002 * rng.vec(),
            ],
            n: [
                (Vec3::z() + 0.2 * rng.vec()).normalize(),
                (Vec3::z() + 0.2 * rng.vec()).normalize(),
            ],
            area: 1.5e-3,
        }
    }

    /// Moves the cylinder by dq (the centres translated, the normals turned).
    fn moved(c: &Cylinder, dq: &Vector12) -> Cylinder {
        let part = |i: usize| Vec3::new(dq[i], dq[i + 1], dq[i + 2]);
        Cylinder {
            c: [c.c[0] + part(0), c.c[1] + part(6)],
            n: [
                rotation_of(&part(3)) * c.n[0],
                rotation_of(&part(9)) * c.n[1],
            ],
            area: c.area,
        }
    }

    /// Parallel plates at height h: V = A h, and the plates' forces +-A along the axis.
    #[test]
    fn parallel_plates_hold_area_times_height() {
        let c = Cylinder {
            c: [Vec3::zeros(), Vec3::new(0.003, 0.0, 0.02)],
            n: [Vec3::z(); 2],
            area: 2e-3,
        };
        let (v, g) = c.volume_and_gradient();
        assert_relative_eq!(v, 2e-3 * 0.02, max_relative = 1e-15);
        assert_relative_eq!(g[8], 2e-3);
        assert_relative_eq!(g[2], -2e-3);
    }

    /// G and dG/dq against central differences of V and G over random motions.
    #[test]
    fn gradient_and_its_derivative_equal_finite_differences() {
        let mut rng = Rng(5);
        for _ in 0..5 {
            let c = tilted(&mut rng);
            let (_, g) = c.volume_and_gradient();
            let m = c.gradient_derivative();
            let eps = 1e-6;
            for j in 0..12 {
                let mut dq = Vector12::zeros();
                dq[j] = eps;
                let (vp, gp) = moved(&c, &dq).volume_and_gradient();
                let (vm, gm) = moved(&c, &(-dq)).volume_and_gradient();
                assert_relative_eq!(g[j], (vp - vm) / (2.0 * eps), epsilon = 1e-12);
                let fd = (gp - gm) / (2.0 * eps);
                for i in 0..12 {
                    assert_relative_eq!(m[(i, j)], fd[i], epsilon = 1e-8, max_relative = 1e-6);
                }
            }
        }
    }

    /// A rigid motion leaves the volume: the gradient has no net force and no net
    /// moment about the origin.
    #[test]
    fn gradient_is_balanced_under_rigid_motion() {
        let mut rng = Rng(9);
        let c = tilted(&mut rng);
        let (_, g) = c.volume_and_gradient();
        let part = |i: usize| Vec3::new(g[i], g[i + 1], g[i + 2]);
        assert_relative_eq!(part(0) + part(6), Vec3::zeros(), epsilon = 1e-15);
        let moment = c.c[0].cross(&part(0)) + part(3) + c.c[1].cross(&part(6)) + part(9);
        assert_relative_eq!(moment, Vec3::zeros(), epsilon = 1e-15);
    }
}
