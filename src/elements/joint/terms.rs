//! The penalty terms a joint is made of. Each term is a constraint function g(q) of the
//! two ends' motion q = [x1, theta1, x2, theta2] (theta: small rotation of the end's
//! body, the point held) that vanishes when the joint is assembled, with the energy
//! k |g|^2 / 2 and the dissipation c |g'|^2 (dissipation function c |g'|^2 / 2). With
//! G = dg/dq (so g' = G q') and h = k g + c g', the loads are -G^T h, and
//!   stiffness = G^T (k G + c d(g')/dq) + d(G^T h)/dq |h fixed,   damping = c G^T G.
//! The terms (a on the first body, b on the second: body-fixed unit vectors, a = R1 a0;
//! d = x2 - x1, w = v2 - v1, [v] the skew matrix of v):
//! - point:         g = d,            G = [-I, 0, I, 0];
//! - perpendicular: g = (I - a a^T) d (only the offset across the axis a),
//!   G = [-P, M(d), P, 0] with M(y) = (a.y)[a] + a y^T [a];
//! - alignment:     g = b - a  (energy k (1 - a.b) for unit vectors), G = [0, [a], 0, -[b]];
//! - dot:           g = a . b  (keeps a and b perpendicular), G = [0, (a x b)^T, 0, (b x a)^T].
//!
//! Every term's loads derive from its energy, balance as a whole and vanish under a
//! rigid motion of the pair; tests/joints.rs checks the tangents against finite
//! differences.

use crate::elements::family::{End, Matrix12};
use crate::model::{Mat3, Vec3};
use nalgebra::SMatrix;

type Jacobian = SMatrix<f64, 3, 12>;

fn skew(v: &Vec3) -> Mat3 {
    v.cross_matrix()
}

/// One term's constraint value, its rate, its energy and dissipated power, and its
/// loads [f1, m1, f2, m2] (global axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TermOut {
    pub g: Vec3,
    pub rate: Vec3,
    pub energy: f64,
    pub power: f64,
    pub loads: [Vec3; 4],
}

/// The tangent being accumulated: stiffness and damping over [x1, theta1, x2, theta2].
pub type TangentPair = (Matrix12, Matrix12);

fn put(m: &mut Jacobian, col: usize, block: &Mat3) {
    m.fixed_view_mut::<3, 3>(0, col).copy_from(block);
}

fn put_row(m: &mut Jacobian, col: usize, row: &Vec3) {
    m.fixed_view_mut::<1, 3>(0, col).copy_from(&row.transpose());
}

fn add(k: &mut Matrix12, r: usize, c: usize, block: &Mat3) {
    let mut v = k.fixed_view_mut::<3, 3>(r, c);
    v += block;
}

/// Loads, energy and power of g, g', G; with `tangent`, adds G^T (k G + c dg'/dq) and
/// c G^T G (the geometric part is the caller's).
fn finish(
    g: Vec3,
    rate: Vec3,
    jac: &Jacobian,
    rate_jac: &Jacobian,
    (k, c): (f64, f64),
    tangent: Option<&mut TangentPair>,
) -> (TermOut, Vec3) {
    let h = k * g + c * rate;
    let l = -(jac.transpose() * h);
    let part = |i: usize| Vec3::new(l[3 * i], l[3 * i + 1], l[3 * i + 2]);
    if let Some((stiffness, damping)) = tangent {
        *stiffness += jac.transpose() * (k * jac + c * rate_jac);
        *damping += c * jac.transpose() * jac;
    }
    let out = TermOut {
        g,
        rate,
        energy: 0.5 * k * g.norm_squared(),
        power: c * rate.norm_squared(),
        loads: [part(0), part(1), part(2), part(3)],
    };
    (out, h)
}

/// g = x2 - x1.
pub fn point(e: &[End; 2], kc: (f64, f64), tangent: Option<&mut TangentPair>) -> TermOut {
    let mut jac = Jacobian::zeros();
    put(&mut jac, 0, &-Mat3::identity());
    put(&mut jac, 6, &Mat3::identity());
    let g = e[1].x - e[0].x;
    let rate = e[1].v - e[0].v;
    finish(g, rate, &jac, &Jacobian::zeros(), kc, tangent).0
}

/// M(y) = (a.y)[a] + a y^T [a]: d((I - a a^T) y)/d(theta1) for a turning with body 1.
fn m_of(a: &Vec3, y: &Vec3) -> Mat3 {
    let sa = skew(a);
    a.dot(y) * sa + a * (y.transpose() * sa)
}

/// g = (I - a a^T)(x2 - x1), a = R1 a0 (unit): the offset across body 1's axis a.
pub fn perpendicular(
    e: &[End; 2],
    a0: &Vec3,
    kc: (f64, f64),
    mut tangent: Option<&mut TangentPair>,
) -> TermOut {
    let a = e[0].turn * a0;
    let p = Mat3::identity() - a * a.transpose();
    let (d, w, om) = (e[1].x - e[0].x, e[1].v - e[0].v, e[0].omega);
    let md = m_of(&a, &d);
    let mut jac = Jacobian::zeros();
    put(&mut jac, 0, &-p);
    put(&mut jac, 3, &md);
    put(&mut jac, 6, &p);
    let g = p * d;
    let rate = p * w + md * om;
    let mut rate_jac = Jacobian::zeros();
    if tangent.is_some() {
        // g' = P w + M(d) w1 with M(d) w1 = (a.d) s + a (d.s), s = a x w1.
        let sa = skew(&a);
        let s = a.cross(&om);
        let n = s * a.transpose() + a * s.transpose();
        put(&mut rate_jac, 0, &-n);
        put(&mut rate_jac, 6, &n);
        let so = skew(&om) * sa;
        let by_theta = m_of(&a, &w) - s * (d.transpose() * sa) + a.dot(&d) * so - d.dot(&s) * sa
            + a * (d.transpose() * so);
        put(&mut rate_jac, 3, &by_theta);
    }
    let (out, h) = finish(g, rate, &jac, &rate_jac, kc, tangent.as_deref_mut());
    if let Some((stiffness, _)) = tangent {
        // G^T h = [-P h; mu; P h; 0], mu = M(d)^T h = -(a.d)(a x h) - (a.h)(a x d).
        let sa = skew(&a);
        let mh = m_of(&a, &h);
        add(stiffness, 0, 3, &-mh);
        add(stiffness, 6, 3, &mh);
        let (axh, axd) = (a.cross(&h), a.cross(&d));
        let mu_d = -(axh * a.transpose()) - a.dot(&h) * sa;
        add(stiffness, 3, 0, &-mu_d);
        add(stiffness, 3, 6, &mu_d);
        let mu_theta = axh * (d.transpose() * sa) - a.dot(&d) * skew(&h) * sa
            + axd * (h.transpose() * sa)
            - a.dot(&h) * skew(&d) * sa;
        add(stiffness, 3, 3, &mu_theta);
    }
    out
}

/// g = b - a, a = R1 a0 and b = R2 b0 (unit): energy k (1 - a.b), so a rotation about
/// the common axis is free at any angle.
pub fn alignment(
    e: &[End; 2],
    a0: &Vec3,
    b0: &Vec3,
    kc: (f64, f64),
    mut tangent: Option<&mut TangentPair>,
) -> TermOut {
    let a = e[0].turn * a0;
    let b = e[1].turn * b0;
    let (sa, sb) = (skew(&a), skew(&b));
    let mut jac = Jacobian::zeros();
    put(&mut jac, 3, &sa);
    put(&mut jac, 9, &-sb);
    let g = b - a;
    let rate = e[1].omega.cross(&b) - e[0].omega.cross(&a);
    let mut rate_jac = Jacobian::zeros();
    if tangent.is_some() {
        put(&mut rate_jac, 3, &(skew(&e[0].omega) * sa));
        put(&mut rate_jac, 9, &(-skew(&e[1].omega) * sb));
    }
    let (out, h) = finish(g, rate, &jac, &rate_jac, kc, tangent.as_deref_mut());
    if let Some((stiffness, _)) = tangent {
        // G^T h = [0; -a x h; 0; b x h].
        let sh = skew(&h);
        add(stiffness, 3, 3, &(-sh * sa));
        add(stiffness, 9, 9, &(sh * sb));
    }
    out
}

/// g = a . b (first component), a = R1 a0 and b = R2 b0 (unit, perpendicular at t = 0).
pub fn dot(
    e: &[End; 2],
    a0: &Vec3,
    b0: &Vec3,
    kc: (f64, f64),
    mut tangent: Option<&mut TangentPair>,
) -> TermOut {
    let a = e[0].turn * a0;
    let b = e[1].turn * b0;
    let n = a.cross(&b);
    let mut jac = Jacobian::zeros();
    put_row(&mut jac, 3, &n);
    put_row(&mut jac, 9, &-n);
    let spin = e[0].omega - e[1].omega;
    let g = Vec3::new(a.dot(&b), 0.0, 0.0);
    let rate = Vec3::new(spin.dot(&n), 0.0, 0.0);
    let (sa, sb) = (skew(&a), skew(&b));
    // dn/dtheta1 = [b][a], dn/dtheta2 = -[a][b].
    let (n1, n2) = (sb * sa, -(sa * sb));
    let mut rate_jac = Jacobian::zeros();
    if tangent.is_some() {
        put_row(&mut rate_jac, 3, &(n1.transpose() * spin));
        put_row(&mut rate_jac, 9, &(n2.transpose() * spin));
    }
    let (out, h) = finish(g, rate, &jac, &rate_jac, kc, tangent.as_deref_mut());
    if let Some((stiffness, _)) = tangent {
        // G^T h = [0; h n; 0; -h n].
        let h = h[0];
        add(stiffness, 3, 3, &(h * n1));
        add(stiffness, 3, 9, &(h * n2));
        add(stiffness, 9, 3, &(-h * n1));
        add(stiffness, 9, 9, &(-h * n2));
    }
    out
}
