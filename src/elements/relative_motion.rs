//! The relative motion of a second body's attachment point with respect to a frame
//! fixed to a first body, for the elements that act on it (the coupled spring-dashpot,
//! the curve-fit disc).
//!
//! The element frame is E0 at t = 0 and E = R1 E0 after body 1 has turned by R1. With
//! x1, x2 the attachment points (x1 on body 1, x2 on body 2), d = x2 - x1 and d0 its
//! value at t = 0, the six generalised displacements in element axes are
//!   t   = E^T d - E0^T d0                  (relative translation, zero at t = 0),
//!   psi = log(E^T R2 E0) = log(E0^T R1^T R2 E0)   (rotation vector of the relative orientation).
//! Their rates, from dE/dt = [w1]x E and dR2/dt = [w2]x R2:
//!   dt/dt   = E^T (v2 - v1 - w1 x d)        (point 2 against the point of body 1 at it),
//!   dpsi/dt = J^-1(psi) E^T (w2 - w1),
//! J^-1 the inverse left Jacobian of the rotation group,
//!   J^-1(psi) = I - [psi]x / 2 + beta(|psi|) [psi]x^2,  beta = 1/th^2 - (1 + cos th)/(2 th sin th).
//!
//! An element gives the generalised force g conjugate to q = [t; psi] (for an elastic
//! law with energy W(q), g = dW/dq plus its damping). The end loads are the ones whose
//! virtual work is -g . dq for every virtual motion, dq = B [dx1, dth1, dx2, dth2]:
//!   f = E g_t,  m = E J^-T(psi) g_r,
//!   on body 2: -f, -m;  on body 1 (at x1): +f, d x f + m.
//! So the elastic loads derive from W (a free oscillation conserves energy), the loads
//! balance as a whole (their resultant and their moment about any point vanish), they
//! vanish under any rigid motion of the pair, and the dampers dissipate exactly
//! g_visc . dq/dt. J^-T(psi) g_r = g_r whenever g_r is parallel to psi (rotation about
//! one axis of a law without coupling) and to first order in psi.
//! The rotation vector is defined for |psi| < pi.
//!
//! In the time loop nothing here forms a matrix beyond the frames: J^-1 a is
//! a - psi x a / 2 + beta psi x (psi x a) (and J^-T a the same with + psi x a / 2),
//! beta comes from th^2 by its series below th = 0.25, and below 60 degrees the rotation
//! vector of C is (th / sin th) w from its skew part w = sin th n and
//! cos th = (tr C - 1) / 2, th / sin th = f(tan^2 th) / cos th with
//! f(x) = atan(sqrt x) / sqrt x (the beam's series, no trig at small angles); beyond, from
//! C's unit quaternion. The tangent forms J^-1 as a matrix.

use super::beam::atan_ratio;
use super::family::{End, EndLoads, EndTangent, Kinematics, Matrix12};
use crate::model::{Mat3, Vec3};
use crate::numeric::kernels::{cross, mul, mul_transpose};
use nalgebra::{Matrix6, Rotation3, UnitQuaternion, Vector6};

/// The element's placement at t = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Element axes at t = 0 (columns; element -> global).
    pub frame: Mat3,
    /// Point 2 relative to point 1 at t = 0, in element axes (E0^T d0).
    pub separation: Vec3,
    /// E0 is the identity (the default frame): the products with it are skipped (they
    /// would change no bit).
    global_axes: bool,
}

impl Reference {
    /// From the frame and the two attachment points at t = 0 (global axes).
    pub fn new(frame: Mat3, x1: Vec3, x2: Vec3) -> Self {
        Reference {
            frame,
            separation: frame.transpose() * (x2 - x1),
            global_axes: frame == Mat3::identity(),
        }
    }
}

/// The relative motion of one element in one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeMotion {
    /// Current element axes E = R1 E0.
    pub axes: Mat3,
    /// d = x2 - x1, global axes.
    pub arm: Vec3,
    /// q = [t; psi] and dq/dt, element axes.
    pub q: Vector6<f64>,
    pub rate: Vector6<f64>,
    /// beta(|psi|) of J^-1(psi).
    beta: f64,
    /// v2 - v1 - w1 x d and w2 - w1 (global), w1: for the tangent.
    slip: Vec3,
    spin: Vec3,
    omega1: Vec3,
}

/// One end's motion, borrowed (from an `End` or from the kinematics' slices).
#[derive(Debug, Clone, Copy)]
struct EndView<'a> {
    x: &'a Vec3,
    v: &'a Vec3,
    turn: &'a Mat3,
    omega: &'a Vec3,
}

impl<'a> EndView<'a> {
    fn of(end: &'a End) -> Self {
        EndView {
            x: &end.x,
            v: &end.v,
            turn: &end.turn,
            omega: &end.omega,
        }
    }
}

/// The skew matrix [a]x with [a]x b = a x b.
pub fn skew(a: &Vec3) -> Mat3 {
    a.cross_matrix()
}

/// beta(th) of J^-1 and beta'(th) / th, by their series below th = 0.25 (where the
/// closed forms cancel) and closed forms above (1 - cos th written 2 sin^2(th/2)).
fn beta(th: f64) -> (f64, f64) {
    if th < 0.25 {
        // Through x^5 (x = th^2): the next terms are below 1e-17 of the sums here.
        let x = th * th;
        let b = 1.0 / 12.0
            + x * (1.0 / 720.0
                + x * (1.0 / 30240.0
                    + x * (1.0 / 1209600.0
                        + x * (1.0 / 47900160.0 + x * 691.0 / 1307674368000.0))));
        let db = 1.0 / 360.0
            + x * (1.0 / 7560.0
                + x * (1.0 / 201600.0
                    + x * (1.0 / 5987520.0 + x * (691.0 / 130767436800.0 + x / 6227020800.0))));
        (b, db)
    } else {
        let (s, c) = th.sin_cos();
        let one_minus_c = 2.0 * (0.5 * th).sin().powi(2);
        let b = 1.0 / (th * th) - (1.0 + c) / (2.0 * th * s);
        // beta' = -2 / th^3 + (th + sin th) / (2 th^2 (1 - cos th)).
        let db = -2.0 / th.powi(3) + (th + s) / (2.0 * th * th * one_minus_c);
        (b, db / th)
    }
}

/// beta of J^-1 from th^2: the series of `beta` below th = 0.25, so no root or trig
/// there.
fn beta_of_square(x: f64) -> f64 {
    if x < 0.0625 {
        1.0 / 12.0
            + x * (1.0 / 720.0
                + x * (1.0 / 30240.0
                    + x * (1.0 / 1209600.0 + x * (1.0 / 47900160.0 + x * 691.0 / 1307674368000.0))))
    } else {
        beta(x.sqrt()).0
    }
}

/// J^-1(psi) a = a - psi x a / 2 + beta psi x (psi x a) for `beta` = beta(|psi|).
#[inline(always)]
fn jl_inv_times(psi: &Vec3, beta: f64, a: &Vec3) -> Vec3 {
    let pa = cross(psi, a);
    a - 0.5 * pa + beta * cross(psi, &pa)
}

/// J^-T(psi) a = J^-1(-psi) a = a + psi x a / 2 + beta psi x (psi x a).
#[inline(always)]
fn jl_inv_transpose_times(psi: &Vec3, beta: f64, a: &Vec3) -> Vec3 {
    let pa = cross(psi, a);
    a + 0.5 * pa + beta * cross(psi, &pa)
}

/// a b, written out.
#[inline(always)]
fn mul_mat(a: &Mat3, b: &Mat3) -> Mat3 {
    let c = |j: usize| mul(a, &Vec3::new(b[(0, j)], b[(1, j)], b[(2, j)]));
    Mat3::from_columns(&[c(0), c(1), c(2)])
}

/// J^-1(psi) = I - [psi]x / 2 + beta [psi]x^2 (its transpose is J^-1(-psi)).
pub fn jl_inv(psi: &Vec3) -> Mat3 {
    let s = skew(psi);
    Mat3::identity() - 0.5 * s + beta(psi.norm()).0 * s * s
}

/// d(J^-1(psi) a)/d(psi) at fixed a.
pub fn jl_inv_derivative(psi: &Vec3, a: &Vec3) -> Mat3 {
    let (b, db) = beta(psi.norm());
    let pa = psi.dot(a);
    let ppa = psi.cross(&psi.cross(a));
    0.5 * skew(a)
        + b * (pa * Mat3::identity() + psi * a.transpose() - 2.0 * a * psi.transpose())
        + db * ppa * psi.transpose()
}

/// Rotation vector of a rotation matrix (angle th in [0, pi]). Below 60 degrees from its
/// skew part w = sin th n and cos th = (tr r - 1) / 2 as (th / sin th) w, with
/// th / sin th = f(tan^2 th) / cos th, f(x) = atan(sqrt x) / sqrt x (a series at small
/// angles, no trig); beyond, from the unit quaternion (where the skew part loses the
/// axis).
#[inline]
pub fn rotation_vector(r: &Mat3) -> Vec3 {
    let cos = 0.5 * (r[(0, 0)] + r[(1, 1)] + r[(2, 2)] - 1.0);
    if cos > 0.5 {
        let w = 0.5
            * Vec3::new(
                r[(2, 1)] - r[(1, 2)],
                r[(0, 2)] - r[(2, 0)],
                r[(1, 0)] - r[(0, 1)],
            );
        let x = w.dot(&w) / (cos * cos);
        (atan_ratio(x).0 / cos) * w
    } else {
        rotation_vector_by_quaternion(r)
    }
}

/// Rotation vector of a rotation matrix (angle in [0, pi]) from its unit quaternion:
/// accurate at every angle (at small ones too, where acos of the trace is not).
pub fn rotation_vector_by_quaternion(r: &Mat3) -> Vec3 {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let (mut w, mut v) = (q.w, q.imag());
    if w < 0.0 {
        (w, v) = (-w, -v);
    }
    let s = v.norm();
    // th = 2 atan2(s, w); th / s -> 2 / w as s -> 0.
    let scale = if s > 1e-8 {
        2.0 * s.atan2(w) / s
    } else {
        2.0 / w
    };
    scale * v
}

impl RelativeMotion {
    /// End `a` carries the element frame (point 1), `b` is point 2.
    pub fn new(reference: &Reference, a: &End, b: &End) -> Self {
        Self::of(reference, EndView::of(a), EndView::of(b))
    }

    /// The motion of `points` (the element's points 1 and 2) in `k`.
    #[inline]
    pub fn of_points(reference: &Reference, k: &Kinematics, points: [usize; 2]) -> Self {
        let end = |p: usize| {
            let b = k.point_body[p] as usize;
            EndView {
                x: &k.pos[p],
                v: &k.vel[p],
                turn: &k.turn[b],
                omega: &k.omega[b],
            }
        };
        Self::of(reference, end(points[0]), end(points[1]))
    }

    #[inline(always)]
    fn of(reference: &Reference, a: EndView, b: EndView) -> Self {
        // E = R1 E0 and E0^T R1^T R2 E0 = E^T (R2 E0).
        let (axes, relative) = if reference.global_axes {
            (*a.turn, mul_mat(&a.turn.transpose(), b.turn))
        } else {
            let axes = mul_mat(a.turn, &reference.frame);
            let r2e0 = mul_mat(b.turn, &reference.frame);
            (axes, mul_mat(&axes.transpose(), &r2e0))
        };
        let arm = b.x - a.x;
        let t = mul_transpose(&axes, &arm) - reference.separation;
        let psi = rotation_vector(&relative);
        let slip = b.v - a.v - cross(a.omega, &arm);
        let spin = b.omega - a.omega;
        let beta = beta_of_square(psi.dot(&psi));
        let t_rate = mul_transpose(&axes, &slip);
        let psi_rate = jl_inv_times(&psi, beta, &mul_transpose(&axes, &spin));
        RelativeMotion {
            axes,
            arm,
            q: Vector6::new(t.x, t.y, t.z, psi.x, psi.y, psi.z),
            rate: Vector6::new(
                t_rate.x, t_rate.y, t_rate.z, psi_rate.x, psi_rate.y, psi_rate.z,
            ),
            beta,
            slip,
            spin,
            omega1: *a.omega,
        }
    }

    /// The rotation vector psi (element axes).
    pub fn psi(&self) -> Vec3 {
        self.q.fixed_rows::<3>(3).into_owned()
    }

    /// Force f = E g_t and moment m = E J^-T g_r (global) of the generalised force g.
    #[inline(always)]
    fn force_moment(&self, g: &Vector6<f64>) -> (Vec3, Vec3) {
        let gt = Vec3::new(g[0], g[1], g[2]);
        let gr = Vec3::new(g[3], g[4], g[5]);
        let jt_gr = jl_inv_transpose_times(&self.psi(), self.beta, &gr);
        (mul(&self.axes, &gt), mul(&self.axes, &jt_gr))
    }

    /// End loads of the generalised force g (see the module text).
    #[inline]
    pub fn loads(&self, g: &Vector6<f64>) -> EndLoads {
        let (f, m) = self.force_moment(g);
        EndLoads {
            force: [f, -f],
            moment: [cross(&self.arm, &f) + m, -m],
        }
    }

    /// Tangent of `loads(g(q, dq/dt))` with `dg_dq` and `dg_drate` the law's
    /// derivatives and `g` its value here. Loads = -B^T g, so
    ///   stiffness = B^T (dg/dq B + dg/drate V) + d(B^T)/dx g,  damping = B^T dg/drate B,
    /// V the derivative of dq/dt with respect to positions and rotations at fixed
    /// velocities; the last term is the loads turning with the element frame and the
    /// arm, and J^-T changing with psi.
    pub fn tangent(
        &self,
        dg_dq: &Matrix6<f64>,
        dg_drate: &Matrix6<f64>,
        g: &Vector6<f64>,
    ) -> EndTangent {
        let et = self.axes.transpose();
        let psi = self.psi();
        let p = jl_inv(&psi);
        let pe = p * et;
        let w = et * self.spin;
        // B: rows [t; psi], columns [x1, th1, x2, th2].
        let mut b = nalgebra::SMatrix::<f64, 6, 12>::zeros();
        b.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-et));
        b.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(et * skew(&self.arm)));
        b.fixed_view_mut::<3, 3>(0, 6).copy_from(&et);
        b.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-pe));
        b.fixed_view_mut::<3, 3>(3, 9).copy_from(&pe);
        // V: d(dq/dt)/d(x, th) at fixed velocities.
        let mut v = nalgebra::SMatrix::<f64, 6, 12>::zeros();
        let w1 = et * skew(&self.omega1);
        v.fixed_view_mut::<3, 3>(0, 0).copy_from(&w1);
        v.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(et * skew(&self.slip)));
        v.fixed_view_mut::<3, 3>(0, 6).copy_from(&(-w1));
        let gw = jl_inv_derivative(&psi, &w) * pe;
        v.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(-gw + pe * skew(&self.spin)));
        v.fixed_view_mut::<3, 3>(3, 9).copy_from(&gw);
        let bt = b.transpose();
        let mut stiffness: Matrix12 = bt * (dg_dq * b + dg_drate * v);
        let damping: Matrix12 = bt * dg_drate * b;
        // Geometric part at fixed g.
        let (f, m) = self.force_moment(g);
        let gr = g.fixed_rows::<3>(3).into_owned();
        // J^-T(psi) = J^-1(-psi), so d(J^-T(psi) g_r)/d(psi) = -G(-psi, g_r), with
        // G(psi, a) = d(J^-1(psi) a)/d(psi).
        let mr = -jl_inv_derivative(&(-psi), &gr);
        let em = self.axes * mr * pe;
        let (sf, sm, sd) = (skew(&f), skew(&m), skew(&self.arm));
        let mut add = |r: usize, c: usize, block: Mat3| {
            let mut view = stiffness.fixed_view_mut::<3, 3>(r, c);
            view += block;
        };
        add(0, 3, sf);
        add(3, 0, -sf);
        add(3, 3, sd * sf + sm + em);
        add(3, 6, sf);
        add(3, 9, -em);
        add(6, 3, -sf);
        add(9, 3, -sm - em);
        add(9, 9, em);
        EndTangent { stiffness, damping }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// beta and beta'/th against 40-digit values (mpmath, rounded to doubles), on both sides of the switch
    /// from series to closed form at 0.25. They enter J^-1 and its derivative as
    /// beta th^2 and (beta'/th) th^4, so those products are what must be exact (the
    /// closed forms cancel to ~1e-14 relative in beta itself just above the switch).
    #[test]
    fn beta_matches_high_precision_values_across_the_series_switch() {
        let reference = [
            (1e-3, 0.08333333472222225, 0.002777777910052915),
            (0.1, 0.08334722552992746, 0.002779101025299342),
            (0.2499999, 0.08342026819632604, 0.002786064383995897),
            (0.2500001, 0.08342026833562927, 0.0027860643972856106),
            (1.0, 0.08475613914377404, 0.002915185691236665),
            (2.5, 0.09354531654909429, 0.003848974304704996),
        ];
        for (th, b, db) in reference {
            let (got_b, got_db) = beta(th);
            let (eb, edb) = (
                (got_b - b).abs() * th * th,
                (got_db - db).abs() * th.powi(4),
            );
            assert!(eb < 1e-15 * (b * th * th).max(1.0), "beta({th}) = {got_b}");
            assert!(
                edb < 1e-15 * (db * th.powi(4)).max(1.0),
                "beta'/th({th}) = {got_db}"
            );
            if th < 0.25 {
                // The series itself is exact to rounding.
                assert!((got_b - b).abs() < 2e-16 * b && (got_db - db).abs() < 2e-16 * db);
            }
        }
    }

    use crate::elements::test_rng::Rng;

    fn rotation(v: &Vec3) -> Mat3 {
        nalgebra::Rotation3::new(*v).into_inner()
    }

    /// Below 60 degrees the rotation vector comes from the skew part and the trace; it
    /// equals the quaternion's to rounding at random rotations of every size, on both
    /// sides of the switch (and of the series' switch at tan^2 th = 0.01).
    #[test]
    fn rotation_vector_from_the_skew_part_equals_the_quaternions() {
        let mut rng = Rng(7);
        let mut worst = 0.0f64;
        for angle in [1e-9, 1e-3, 0.05, 0.0998, 0.1002, 0.5, 1.04, 1.05, 2.0, 3.0] {
            for _ in 0..50 {
                let v = angle * rng.vec().normalize();
                let r = rotation(&v);
                let e = (rotation_vector(&r) - rotation_vector_by_quaternion(&r)).norm() / angle;
                worst = worst.max(e);
            }
        }
        println!("largest relative difference {worst:.1e}");
        assert!(worst < 1e-15, "{worst:e}");
    }

    /// q, dq/dt and the end loads of `RelativeMotion` (written-out products, J^-1 applied
    /// by cross products, the rotation vector from the skew part) equal the matrix
    /// formulation (E0^T R1^T R2 E0 by the quaternion, the matrix J^-1(psi)) at random
    /// states with relative rotations up to 2.5 rad, to 1e-12 relative.
    #[test]
    fn relative_motion_equals_the_matrix_formulation_at_random_states() {
        let mut rng = Rng(11);
        let mut worst = [0.0f64; 3];
        for spread in [1e-3, 0.1, 0.5, 1.4] {
            for _ in 0..200 {
                let frame = rotation(&(3.0 * rng.vec()));
                let (x1, x2) = (rng.vec(), rng.vec());
                let reference = Reference::new(frame, x1, x2);
                let r1 = rotation(&(3.0 * rng.vec()));
                let end = |turn: Mat3, rng: &mut Rng| End {
                    x: rng.vec(),
                    v: rng.vec(),
                    turn,
                    omega: rng.vec(),
                };
                let a = end(r1, &mut rng);
                let b = end(rotation(&(spread * rng.vec())) * r1, &mut rng);
                let g = Vector6::from_fn(|_, _| rng.next());
                let rm = RelativeMotion::new(&reference, &a, &b);
                let loads = rm.loads(&g);

                let axes = a.turn * frame;
                let arm = b.x - a.x;
                let t = axes.transpose() * arm - reference.separation;
                let psi = rotation_vector_by_quaternion(
                    &(frame.transpose() * a.turn.transpose() * b.turn * frame),
                );
                let p = jl_inv(&psi);
                let t_rate = axes.transpose() * (b.v - a.v - a.omega.cross(&arm));
                let psi_rate = p * axes.transpose() * (b.omega - a.omega);
                let f = axes * g.fixed_rows::<3>(0);
                let m = axes * p.transpose() * g.fixed_rows::<3>(3);
                let expected = EndLoads {
                    force: [f, -f],
                    moment: [arm.cross(&f) + m, -m],
                };
                let q = Vector6::new(t.x, t.y, t.z, psi.x, psi.y, psi.z);
                let rate = Vector6::new(
                    t_rate.x, t_rate.y, t_rate.z, psi_rate.x, psi_rate.y, psi_rate.z,
                );
                let relative = |x: &[f64], y: &[f64]| {
                    let scale = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
                    x.iter()
                        .zip(y)
                        .fold(0.0f64, |e, (u, v)| e.max((u - v).abs()))
                        / scale
                };
                let errors = [
                    relative(rm.q.as_slice(), q.as_slice()),
                    relative(rm.rate.as_slice(), rate.as_slice()),
                    relative(
                        loads.to_vector().as_slice(),
                        expected.to_vector().as_slice(),
                    ),
                ];
                for (w, e) in worst.iter_mut().zip(errors) {
                    *w = w.max(e);
                }
            }
        }
        println!(
            "largest relative error: q {:.1e}, rate {:.1e}, loads {:.1e}",
            worst[0], worst[1], worst[2]
        );
        assert!(worst.iter().all(|&e| e < 1e-12), "{worst:?}");
    }

    /// With the global axes as element frame the products with E0 are skipped: q, dq/dt
    /// and the loads are bit for bit those of the general path.
    #[test]
    fn global_axes_skip_only_products_with_the_identity() {
        let mut rng = Rng(5);
        for _ in 0..100 {
            let fast = Reference::new(Mat3::identity(), rng.vec(), rng.vec());
            assert!(fast.global_axes);
            let general = Reference {
                global_axes: false,
                ..fast
            };
            let end = |rng: &mut Rng| End {
                x: rng.vec(),
                v: rng.vec(),
                turn: rotation(&(2.0 * rng.vec())),
                omega: rng.vec(),
            };
            let (a, b) = (end(&mut rng), end(&mut rng));
            let g = Vector6::from_fn(|_, _| rng.next());
            let (x, y) = (
                RelativeMotion::new(&fast, &a, &b),
                RelativeMotion::new(&general, &a, &b),
            );
            assert_eq!(x, y);
            assert_eq!(x.loads(&g), y.loads(&g));
        }
    }

    /// The rotation vector of exp(v) is v, accurate at small angles too.
    #[test]
    fn rotation_vector_inverts_the_exponential() {
        let axis = Vec3::new(0.3, -0.8, 0.5).normalize();
        for angle in [1e-12, 1e-8, 1e-4, 0.3, 2.0, 3.1] {
            let v = angle * axis;
            let r = nalgebra::Rotation3::new(v).into_inner();
            let back = rotation_vector(&r);
            assert!((back - v).norm() <= 1e-15 * angle, "{angle}: {back:?}");
        }
    }
}
