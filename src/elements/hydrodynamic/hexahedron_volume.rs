//! The exact volume of a hexahedron with bilinear (doubly ruled) faces, its gradient
//! with respect to the eight corner positions and its Hessian.
//!
//! Nodes in the LS-DYNA / Abaqus C3D8 order: 1-2-3-4 the bottom face counter-clockwise
//! seen from the top, 5-6-7-8 the top face above them. The trilinear map
//! x(xi) = sum_a N_a(xi) x_a, N_a = (1 + xi xi_a)(1 + eta eta_a)(1 + zeta zeta_a) / 8 on
//! the cube [-1, 1]^3, has faces that are exactly the bilinear patches through each
//! face's four corners, so the enclosed volume is the integral of det J over the cube.
//! det J = J1 . (J2 x J3) (J_k = sum_a x_a dN_a/dxi_k) is of degree 2 in each of xi,
//! eta, zeta, which 2 x 2 x 2 Gauss points (weight 1) integrate exactly; the volume is
//! then a cubic polynomial of the corners and the same sum differentiated gives its
//! exact gradient and Hessian.
//!
//! Repeated nodes collapse the hexahedron to a wedge (nodes 1 2 3 3 4 5 6 6) or a
//! tetrahedron (1 2 3 3 4 4 4 4); the integral is still the volume of the image.

use crate::model::{Mat3, Vec3};

/// Corner a's reference coordinates (signs of xi, eta, zeta).
const CORNERS: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// dN_a/dxi_k at Gauss point g (the Gauss points are at the corners scaled by 1/sqrt 3).
#[inline]
fn shape_derivatives(g: usize) -> [[f64; 3]; 8] {
    let s = 1.0 / 3f64.sqrt();
    let xi = CORNERS[g].map(|c| c * s);
    let mut d = [[0.0; 3]; 8];
    for (a, c) in CORNERS.iter().enumerate() {
        let f = [1.0 + xi[0] * c[0], 1.0 + xi[1] * c[1], 1.0 + xi[2] * c[2]];
        d[a] = [
            0.125 * c[0] * f[1] * f[2],
            0.125 * f[0] * c[1] * f[2],
            0.125 * f[0] * f[1] * c[2],
        ];
    }
    d
}

#[inline]
fn jacobian_columns(x: &[Vec3; 8], d: &[[f64; 3]; 8]) -> [Vec3; 3] {
    let mut j = [Vec3::zeros(); 3];
    for (xa, da) in x.iter().zip(d) {
        for k in 0..3 {
            j[k] += da[k] * xa;
        }
    }
    j
}

/// The volume and its gradient dV/dx_a (outward for a positive volume).
pub fn volume_and_gradient(x: &[Vec3; 8]) -> (f64, [Vec3; 8]) {
    let mut volume = 0.0;
    let mut grad = [Vec3::zeros(); 8];
    for g in 0..8 {
        let d = shape_derivatives(g);
        let [j1, j2, j3] = jacobian_columns(x, &d);
        let (c23, c31, c12) = (j2.cross(&j3), j3.cross(&j1), j1.cross(&j2));
        volume += j1.dot(&c23);
        for (ga, da) in grad.iter_mut().zip(&d) {
            *ga += da[0] * c23 + da[1] * c31 + da[2] * c12;
        }
    }
    (volume, grad)
}

/// The skew matrix [a]x with [a]x b = a x b.
#[inline]
pub fn skew(a: &Vec3) -> Mat3 {
    Mat3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// The Hessian blocks d^2 V / dx_a dx_b (symmetric overall: block (b, a) is the
/// transpose of block (a, b)), written into `h[a][b]`.
pub fn hessian(x: &[Vec3; 8], h: &mut [[Mat3; 8]; 8]) {
    for row in h.iter_mut() {
        row.fill(Mat3::zeros());
    }
    for g in 0..8 {
        let d = shape_derivatives(g);
        let [j1, j2, j3] = jacobian_columns(x, &d);
        let (s1, s2, s3) = (skew(&j1), skew(&j2), skew(&j3));
        for (a, da) in d.iter().enumerate() {
            for (b, db) in d.iter().enumerate() {
                // d/dx_b of da1 (J2 x J3) + da2 (J3 x J1) + da3 (J1 x J2).
                h[a][b] += da[0] * (db[2] * s2 - db[1] * s3)
                    + da[1] * (db[0] * s3 - db[2] * s1)
                    + da[2] * (db[1] * s1 - db[0] * s2);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elements::test_rng::Rng;
    use approx::assert_relative_eq;

    fn unit_cube() -> [Vec3; 8] {
        CORNERS.map(|c| Vec3::new(0.5 * (c[0] + 1.0), 0.5 * (c[1] + 1.0), 0.5 * (c[2] + 1.0)))
    }

    /// A box a x b x c has volume abc; the gradient at a corner of a box is the outward
    /// diagonal of the three face areas meeting there, divided by four (each face's area
    /// shared by its four corners): (bc, ca, ab) / 4 with the corner's signs.
    #[test]
    fn box_volume_and_gradient_are_the_face_areas_over_four() {
        let (a, b, c) = (2.0, 3.0, 0.5);
        let x = unit_cube().map(|p| Vec3::new(a * p.x, b * p.y, c * p.z));
        let (v, g) = volume_and_gradient(&x);
        assert_relative_eq!(v, a * b * c, max_relative = 1e-14);
        for (ga, s) in g.iter().zip(CORNERS) {
            let want = Vec3::new(s[0] * b * c, s[1] * c * a, s[2] * a * b) / 4.0;
            assert_relative_eq!(*ga, want, epsilon = 1e-14);
        }
    }

    /// The Hessian is the derivative of the gradient: central differences at a random
    /// distorted hexahedron (the gradient is quadratic, so they are exact to rounding).
    #[test]
    fn hessian_equals_finite_differences_of_the_gradient() {
        let mut rng = Rng(7);
        let x = unit_cube().map(|p| p + 0.2 * rng.vec());
        let mut h = [[Mat3::zeros(); 8]; 8];
        hessian(&x, &mut h);
        let eps = 1e-4;
        for b in 0..8 {
            for k in 0..3 {
                let (mut xp, mut xm) = (x, x);
                xp[b][k] += eps;
                xm[b][k] -= eps;
                let (gp, gm) = (volume_and_gradient(&xp).1, volume_and_gradient(&xm).1);
                for a in 0..8 {
                    let fd = (gp[a] - gm[a]) / (2.0 * eps);
                    assert_relative_eq!(h[a][b].column(k).into_owned(), fd, epsilon = 1e-10);
                }
            }
        }
        for (a, row) in h.iter().enumerate() {
            for (b, block) in row.iter().enumerate() {
                assert_relative_eq!(*block, h[b][a].transpose(), epsilon = 1e-14);
            }
        }
    }

    /// The gradient equals central differences of the volume (cubic: exact up to the
    /// eps^2 term of the third derivative, below 1e-9 here).
    #[test]
    fn gradient_equals_finite_differences_of_the_volume() {
        let mut rng = Rng(11);
        let x = unit_cube().map(|p| p + 0.2 * rng.vec());
        let g = volume_and_gradient(&x).1;
        let eps = 1e-5;
        for a in 0..8 {
            for k in 0..3 {
                let (mut xp, mut xm) = (x, x);
                xp[a][k] += eps;
                xm[a][k] -= eps;
                let fd = (volume_and_gradient(&xp).0 - volume_and_gradient(&xm).0) / (2.0 * eps);
                assert_relative_eq!(g[a][k], fd, epsilon = 1e-9);
            }
        }
    }

    /// Degenerate corners: the tetrahedron (1 2 3 3 4 4 4 4) has volume |det| / 6 and
    /// the wedge (1 2 3 3 4 5 6 6) of a right-triangle prism is half the box.
    #[test]
    fn collapsed_corners_give_the_tetrahedron_and_the_wedge() {
        let mut rng = Rng(3);
        let p = [
            rng.vec(),
            Vec3::x() + 0.1 * rng.vec(),
            Vec3::y() + 0.1 * rng.vec(),
            Vec3::z() + 0.1 * rng.vec(),
        ];
        let tet = [p[0], p[1], p[2], p[2], p[3], p[3], p[3], p[3]];
        let exact = (p[1] - p[0]).dot(&(p[2] - p[0]).cross(&(p[3] - p[0]))) / 6.0;
        assert_relative_eq!(volume_and_gradient(&tet).0, exact, max_relative = 1e-13);
        let (a, b, c) = (0.3, 0.7, 1.1);
        let bottom = [
            Vec3::zeros(),
            Vec3::new(a, 0.0, 0.0),
            Vec3::new(0.0, b, 0.0),
        ];
        let top = bottom.map(|q| q + Vec3::new(0.0, 0.0, c));
        let wedge = [
            bottom[0], bottom[1], bottom[2], bottom[2], top[0], top[1], top[2], top[2],
        ];
        assert_relative_eq!(
            volume_and_gradient(&wedge).0,
            0.5 * a * b * c,
            max_relative = 1e-13
        );
    }
}
