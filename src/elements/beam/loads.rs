//! The beam's deformations q, their rates dq/dt = B g' and its end loads -B^T f in
//! closed form, for the time loop: the same quantities as `deformation` (which forms
//! the 6 x 12 gradient B, and is kept for the tangent and as this module's check),
//! without forming B.
//!
//! Any motion of the ends turns the element frame as dE = E [s]x (E stays orthonormal)
//! and end a's triad as dT_a = [dtheta_a]x T_a, so the local rotation C_a = E^T T_a
//! changes by dC_a = [W_a]x C_a with W_a = E^T dtheta_a - s, the end's spin relative to
//! the frame (element axes). The frame's spin follows from its construction
//! (e1 = d / L, e2 along m - (e1 . m) e1 = r e2, m = y_1 + y_2):
//!   s1 = (e3 . dm + (e1 . m) s2) / r,  s2 = -e3 . dd / L,  s3 = e2 . dd / L,
//! with dd = dx2 - dx1 and dm = dtheta_1 x y_1 + dtheta_2 x y_2. The measure
//! theta = h w of C (w the axial vector of its skew part, cos psi = (tr C - 1) / 2,
//! h = psi / sin psi a function of sin^2 psi = |w|^2 and cos psi) then changes by
//!   dw = M W,  M = (tr C I - C) / 2,   d cos psi = -w . W,
//!   dtheta = h dw + w dh,  dh = a d(sin^2 psi) + c d(cos psi),
//! which gives the rates along the ends' velocities (forward), and, read backwards, the
//! virtual work f . dq as a function of (dd, dtheta_a): with F_a the generalised forces
//! on theta_a and lambda_a = M_a^T (h F_a + 2 a (F_a . w_a) w_a) - c (F_a . w_a) w_a,
//!   f . dq = N e1 . dd + sum_a lambda_a . (E^T dtheta_a - s),
//! so the loads (the negative gradient) are, with Lambda = lambda_1 + lambda_2,
//!   force on end 1 = N e1 + (Lambda_1 (e1 . m) / (r L) + Lambda_2 / L) e3 - Lambda_3 / L e2,
//!   force on end 2 = -(force on end 1),
//!   moment on end a = -(E lambda_a - Lambda_1 / r  y_a x e3).

use super::deformation::{ELONGATION, ROTATION_Y1, ROTATION_Y2, ROTATION_Z1, ROTATION_Z2, TWIST};
use crate::elements::family::EndLoads;
use crate::model::{Mat3, Vec3};
use crate::numeric::kernels::{cross, mul, mul_transpose};

#[inline(always)]
fn dot(a: &Vec3, b: &Vec3) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// a b, written out.
#[inline(always)]
fn mul_mat(a: &Mat3, b: &Mat3) -> Mat3 {
    let c = |j: usize| mul(a, &Vec3::new(b[(0, j)], b[(1, j)], b[(2, j)]));
    Mat3::from_columns(&[c(0), c(1), c(2)])
}

/// One end's local rotation C = E^T T and its measure theta = h w.
#[derive(Debug, Clone, Copy)]
struct EndRotation {
    c: Mat3,
    trace: f64,
    w: Vec3,
    /// psi / sin psi and its partial derivatives by sin^2 psi and cos psi.
    h: f64,
    dh_dsin2: f64,
    dh_dcos: f64,
}

impl EndRotation {
    #[inline(always)]
    fn new(frame: &Mat3, triad: &Mat3) -> Self {
        let c = mul_mat(&frame.transpose(), triad);
        let w = 0.5
            * Vec3::new(
                c[(2, 1)] - c[(1, 2)],
                c[(0, 2)] - c[(2, 0)],
                c[(1, 0)] - c[(0, 1)],
            );
        let trace = c[(0, 0)] + c[(1, 1)] + c[(2, 2)];
        let (h, dh_dsin2, dh_dcos) = angle_over_sine(dot(&w, &w), 0.5 * (trace - 1.0));
        EndRotation {
            c,
            trace,
            w,
            h,
            dh_dsin2,
            dh_dcos,
        }
    }

    fn theta(&self) -> Vec3 {
        self.w * self.h
    }

    /// d(theta) for the relative spin `spin` (element axes).
    #[inline(always)]
    fn rate(&self, spin: &Vec3) -> Vec3 {
        let dw = 0.5 * (self.trace * spin - mul(&self.c, spin));
        let dh = self.dh_dsin2 * 2.0 * dot(&self.w, &dw) - self.dh_dcos * dot(&self.w, spin);
        self.h * dw + dh * self.w
    }

    /// lambda with lambda . W = F . d(theta) for every relative spin W.
    #[inline(always)]
    fn conjugate(&self, f: &Vec3) -> Vec3 {
        let fw = dot(f, &self.w);
        let g = self.h * f + (2.0 * self.dh_dsin2 * fw) * self.w;
        0.5 * (self.trace * g - mul_transpose(&self.c, &g)) - (self.dh_dcos * fw) * self.w
    }
}

/// One beam at one state: its frame, end rotations and deformations.
#[derive(Debug, Clone, Copy)]
pub struct Measure {
    /// Element frame E (columns e1, e2, e3).
    frame: Mat3,
    /// The ends' section y axes y_a.
    y: [Vec3; 2],
    /// Chord length L, r = |m - (e1 . m) e1| and e1 . m.
    pub length: f64,
    r: f64,
    e1m: f64,
    ends: [EndRotation; 2],
    /// The local deformations (`deformation::Deformation::q`).
    pub q: [f64; 6],
}

impl Measure {
    /// Ends at `x`, their bodies turned by `turn` since t = 0; element frame `frame0` at
    /// t = 0 and free length `l0`.
    #[inline(always)]
    pub fn new(x: [&Vec3; 2], turn: [&Mat3; 2], frame0: &Mat3, l0: f64) -> Self {
        let triads = [mul_mat(turn[0], frame0), mul_mat(turn[1], frame0)];
        let d = x[1] - x[0];
        let length = dot(&d, &d).sqrt();
        let e1 = d / length;
        let column = |t: &Mat3| Vec3::new(t[(0, 1)], t[(1, 1)], t[(2, 1)]);
        let y = [column(&triads[0]), column(&triads[1])];
        let m = y[0] + y[1];
        let e1m = dot(&e1, &m);
        let p = m - e1 * e1m;
        let r = dot(&p, &p).sqrt();
        let e2 = p / r;
        let frame = Mat3::from_columns(&[e1, e2, cross(&e1, &e2)]);
        let ends = [
            EndRotation::new(&frame, &triads[0]),
            EndRotation::new(&frame, &triads[1]),
        ];
        let (t1, t2) = (ends[0].theta(), ends[1].theta());
        let mut q = [0.0; 6];
        q[ELONGATION] = length - l0;
        q[TWIST] = t2.x - t1.x;
        q[ROTATION_Y1] = t1.y;
        q[ROTATION_Z1] = t1.z;
        q[ROTATION_Y2] = t2.y;
        q[ROTATION_Z2] = t2.z;
        Measure {
            frame,
            y,
            length,
            r,
            e1m,
            ends,
            q,
        }
    }

    fn e(&self, i: usize) -> Vec3 {
        Vec3::new(self.frame[(0, i)], self.frame[(1, i)], self.frame[(2, i)])
    }

    /// dq/dt for the ends' velocities `v` and angular velocities `omega` (B g').
    #[inline(always)]
    pub fn rate(&self, v: [&Vec3; 2], omega: [&Vec3; 2]) -> [f64; 6] {
        let dd = v[1] - v[0];
        let (e1, e2, e3) = (self.e(0), self.e(1), self.e(2));
        let dm = cross(omega[0], &self.y[0]) + cross(omega[1], &self.y[1]);
        let s2 = -dot(&e3, &dd) / self.length;
        let s3 = dot(&e2, &dd) / self.length;
        let s1 = (dot(&e3, &dm) + self.e1m * s2) / self.r;
        let s = Vec3::new(s1, s2, s3);
        let spin = |a: usize| mul_transpose(&self.frame, omega[a]) - s;
        let t1 = self.ends[0].rate(&spin(0));
        let t2 = self.ends[1].rate(&spin(1));
        let mut rate = [0.0; 6];
        rate[ELONGATION] = dot(&e1, &dd);
        rate[TWIST] = t2.x - t1.x;
        rate[ROTATION_Y1] = t1.y;
        rate[ROTATION_Z1] = t1.z;
        rate[ROTATION_Y2] = t2.y;
        rate[ROTATION_Z2] = t2.z;
        rate
    }

    /// The end loads -B^T f of the generalised forces `f`.
    #[inline(always)]
    pub fn loads(&self, f: &[f64; 6], out: &mut EndLoads) {
        let f1 = Vec3::new(-f[TWIST], f[ROTATION_Y1], f[ROTATION_Z1]);
        let f2 = Vec3::new(f[TWIST], f[ROTATION_Y2], f[ROTATION_Z2]);
        let l1 = self.ends[0].conjugate(&f1);
        let l2 = self.ends[1].conjugate(&f2);
        let total = l1 + l2;
        let (e1, e2, e3) = (self.e(0), self.e(1), self.e(2));
        let force = f[ELONGATION] * e1
            + ((total.x * self.e1m / self.r + total.y) / self.length) * e3
            - (total.z / self.length) * e2;
        let twist = total.x / self.r;
        out.force = [force, -force];
        out.moment = [
            twist * cross(&self.y[0], &e3) - mul(&self.frame, &l1),
            twist * cross(&self.y[1], &e3) - mul(&self.frame, &l2),
        ];
    }
}

/// psi / sin psi from sin^2 psi and cos psi, with its partial derivatives by each: the
/// forms of `deformation::angle_over_sine` (series, closed form, beyond 60 degrees).
#[inline(always)]
fn angle_over_sine(sin2: f64, cos: f64) -> (f64, f64, f64) {
    if cos > 0.5 {
        // h = f(x) / cos psi, x = sin^2 psi / cos^2 psi.
        let cc = cos * cos;
        let x = sin2 / cc;
        let (f, slope) = super::deformation::atan_ratio(x);
        let h = f / cos;
        (h, slope / (cc * cos), -(2.0 * x * slope / cos + h) / cos)
    } else {
        // h = (pi/2 - atan(cos psi / sin psi)) / sin psi.
        let s = sin2.sqrt();
        let den = sin2 + cos * cos;
        let h = (std::f64::consts::FRAC_PI_2 - (cos / s).atan()) / s;
        (h, (cos / den - h) / (2.0 * sin2), -1.0 / den)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elements::beam::deformation::deformation;
    use crate::elements::family::rotation_of;
    use nalgebra::SVector;

    use crate::elements::test_rng::Rng;

    /// Largest entry of |a - b| over the largest entry of |b|.
    fn relative(a: &[f64], b: &[f64]) -> f64 {
        let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let error = a
            .iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        error / scale
    }

    /// At random states (a rigid turn of the whole beam, then end rotations of up to
    /// `spread` rad relative to it, stretch, velocities), q, dq/dt and the end loads of
    /// `Measure` equal `deformation`'s q, B g' and -B^T f (formed by the generic code
    /// that the tangent differentiates) to 1e-12 relative: in each form of psi / sin psi
    /// (series below tan^2 psi = 0.01, closed form, beyond 60 degrees).
    #[test]
    fn closed_form_loads_equal_the_gradient_formulation_at_random_states() {
        let mut rng = Rng(2024);
        let mut worst = [0.0f64; 3];
        // Ends measured in each form: series, closed form, beyond 60 degrees.
        let mut forms = [0usize; 3];
        for spread in [1e-4, 0.05, 0.6, 1.6] {
            for _ in 0..200 {
                let frame0 = rotation_of(&(3.0 * rng.vec()));
                let l0 = 0.5 + rng.next().abs();
                let x1 = rng.vec();
                let rigid = rotation_of(&(3.0 * rng.vec()));
                let chord = rigid * frame0.column(0) * l0 * (1.0 + 0.1 * rng.next());
                let x2 = x1 + chord + spread * 0.2 * l0 * rng.vec();
                let turn = [
                    rotation_of(&(spread * rng.vec())) * rigid,
                    rotation_of(&(spread * rng.vec())) * rigid,
                ];
                let (v, omega) = ([rng.vec(), rng.vec()], [rng.vec(), rng.vec()]);
                let f: [f64; 6] = std::array::from_fn(|_| rng.next());

                let m = Measure::new([&x1, &x2], [&turn[0], &turn[1]], &frame0, l0);
                let d = deformation(&x1, &x2, &(turn[0] * frame0), &(turn[1] * frame0), l0);
                let mut g = SVector::<f64, 12>::zeros();
                for e in 0..2 {
                    g.fixed_rows_mut::<3>(6 * e).copy_from(&v[e]);
                    g.fixed_rows_mut::<3>(6 * e + 3).copy_from(&omega[e]);
                }
                let rate = d.b * g;
                let loads = -(d.b.transpose() * SVector::<f64, 6>::from(f));
                let mut got = EndLoads::default();
                m.loads(&f, &mut got);

                let errors = [
                    relative(&m.q, d.q.as_slice()),
                    relative(
                        &m.rate([&v[0], &v[1]], [&omega[0], &omega[1]]),
                        rate.as_slice(),
                    ),
                    relative(got.to_vector().as_slice(), loads.as_slice()),
                ];
                for (w, e) in worst.iter_mut().zip(errors) {
                    *w = w.max(e);
                }
                assert_eq!(m.length, d.length);
                for end in &m.ends {
                    let cos = 0.5 * (end.trace - 1.0);
                    let tan2 = end.w.norm_squared() / (cos * cos);
                    forms[if cos <= 0.5 {
                        2
                    } else {
                        usize::from(tan2 >= 0.01)
                    }] += 1;
                }
            }
        }
        println!(
            "ends in each form {forms:?}; largest relative error: q {:.1e}, rate {:.1e}, loads {:.1e}",
            worst[0], worst[1], worst[2]
        );
        assert!(forms.iter().all(|&n| n > 50), "{forms:?}");
        assert!(worst.iter().all(|&e| e < 1e-12), "{worst:?}");
    }
}
