//! The geometry of an elastic surface's patch: a plane, triangle or quadrilateral of
//! nodes on one rigid body, stored at t = 0 relative to its first node (the anchor) so
//! that it moves with the body: at time t a patch point is a + R r0 and the normal is
//! R n0, with a the anchor's position and R the body's rotation since t = 0.

use crate::model::{Mat3, PatchShape, Vec3};
use nalgebra::Matrix2;

/// One triangle of a patch, relative to the anchor (its first vertex): the edges to
/// its other two vertices and the inverse of their Gram matrix, for barycentric
/// coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Triangle {
    e: [Vec3; 2],
    gram_inverse: Matrix2<f64>,
}

impl Triangle {
    fn new(e1: Vec3, e2: Vec3) -> Self {
        let g = Matrix2::new(e1.dot(&e1), e1.dot(&e2), e1.dot(&e2), e2.dot(&e2));
        Triangle {
            e: [e1, e2],
            gram_inverse: g.try_inverse().unwrap_or_else(Matrix2::zeros),
        }
    }

    /// Barycentric coordinates (l1, l2, l3) of the projection of `rho` (relative to
    /// the first vertex) on the triangle's plane.
    fn barycentric(&self, rho: &Vec3) -> [f64; 3] {
        let l = self.gram_inverse * nalgebra::Vector2::new(self.e[0].dot(rho), self.e[1].dot(rho));
        [1.0 - l[0] - l[1], l[0], l[1]]
    }

    fn contains(&self, rho: &Vec3) -> bool {
        self.barycentric(rho).iter().all(|&l| l >= 0.0)
    }
}

/// A rigid patch in its body's frame at t = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Patch {
    pub shape: PatchShape,
    /// Unit normal at t = 0 (global axes), towards the front side.
    pub normal: Vec3,
    /// The one triangle (plane, triangle) or two (quadrilateral).
    triangles: [Triangle; 2],
}

impl Patch {
    /// The patch of `vertices` (their positions at t = 0, 3 or 4 by `shape`), normal by
    /// the right-hand rule (1 -> 2 -> 3), reversed when `reversed`.
    pub fn new(shape: PatchShape, vertices: &[Vec3], reversed: bool) -> Self {
        let r = |j: usize| vertices[j] - vertices[0];
        let n = match shape {
            PatchShape::Quadrilateral => {
                (vertices[2] - vertices[0]).cross(&(vertices[3] - vertices[1]))
            }
            _ => r(1).cross(&r(2)),
        };
        let n = n.try_normalize(0.0).unwrap_or_else(Vec3::z);
        let first = Triangle::new(r(1), r(2));
        let second = match shape {
            PatchShape::Quadrilateral => Triangle::new(r(2), r(3)),
            _ => first,
        };
        Patch {
            shape,
            normal: if reversed { -n } else { n },
            triangles: [first, second],
        }
    }

    /// Whether a point at `rho` from the anchor in the body's t = 0 frame (R^T (p - a))
    /// lies over the patch (its projection along the normal inside the patch's edges).
    pub fn covers(&self, rho: &Vec3) -> bool {
        match self.shape {
            PatchShape::Plane => true,
            PatchShape::Triangle => self.triangles[0].contains(rho),
            PatchShape::Quadrilateral => {
                self.triangles[0].contains(rho) || self.triangles[1].contains(rho)
            }
        }
    }

    /// The current normal for the body's rotation `turn` since t = 0.
    pub fn current_normal(&self, turn: &Mat3) -> Vec3 {
        turn * self.normal
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn barycentric_coordinates_reproduce_the_point_and_sum_to_one() {
        let v = [
            Vec3::new(0.1, 0.2, 0.3),
            Vec3::new(1.1, 0.4, 0.2),
            Vec3::new(0.3, 1.5, 0.6),
        ];
        let p = Patch::new(PatchShape::Triangle, &v, false);
        let target = [0.2, 0.5, 0.3];
        let rho = target[1] * (v[1] - v[0]) + target[2] * (v[2] - v[0]) + 0.7 * p.normal;
        let l = p.triangles[0].barycentric(&rho);
        for (a, b) in l.iter().zip(target) {
            assert!((a - b).abs() < 1e-14, "{l:?}");
        }
        assert!(p.covers(&rho));
        assert!(!p.covers(&(1.5 * (v[1] - v[0]))));
    }

    #[test]
    fn a_square_covers_its_inside_and_not_beyond_its_edges() {
        let v = [
            Vec3::zeros(),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ];
        let p = Patch::new(PatchShape::Quadrilateral, &v, false);
        assert_eq!(p.normal, Vec3::z());
        assert!(p.covers(&Vec3::new(0.9, 0.1, -0.2)));
        assert!(p.covers(&Vec3::new(0.1, 0.9, 0.3)));
        assert!(!p.covers(&Vec3::new(1.01, 0.5, 0.0)));
        assert!(!p.covers(&Vec3::new(0.5, -0.01, 0.0)));
        let back = Patch::new(PatchShape::Plane, &v[..3], true);
        assert_eq!(back.normal, -Vec3::z());
        assert!(back.covers(&Vec3::new(50.0, -30.0, 1.0)));
    }
}
