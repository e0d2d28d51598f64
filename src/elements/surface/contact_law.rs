//! The force of one contact pair: a node against a rigid patch (docs/theory.md, section 17).
//!
//! With the anchor a (the patch's first node), the patch body's angular velocity w and
//! the current normal n, the node p has the signed gap s = n . (p - a) and the velocity
//! v_rel = v_p - v_a - w x (p - a) relative to the patch material under it. Behind the
//! front plane (d = -s > 0) and over the patch, the normal force is
//!   N = max(0, law(d) + c d'),  d' = -n . v_rel
//! (clipped: the surface never pulls), and friction opposes the slip velocity
//! v_t = v_rel - (n . v_rel) n with a regularised Coulomb law
//!   f_t = -mu N v_t / max(|v_t|, v_s),
//! viscous below the slip speed v_s. The force on the node is N n + f_t.
//!
//! Written once for a generic `Real`: on f64 for the forces, on duals for the exact
//! tangent.

use crate::elements::beam::dual::Real;
use crate::model::{Curve, PenetrationLaw};
use nalgebra::Vector3;

/// A surface's law, as each of its contact pairs uses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLaw {
    pub law: PenetrationLaw,
    pub damping: f64,
    pub friction: f64,
    pub stick_velocity: f64,
}

/// Where a pair is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Regime {
    /// In front of the patch's plane, or not over the patch: no force.
    #[default]
    Open,
    /// Penetrating, but the damper's pull exceeds the elastic push: N clipped to 0.
    Clipped,
    /// Carrying N > 0, friction below the slip speed (viscous).
    Stick,
    /// Carrying N > 0, friction at mu N (or no friction).
    Slip,
}

/// The penetration law's force and slope at d.
pub fn law_force(law: &PenetrationLaw, curves: &[Curve], d: f64) -> (f64, f64) {
    match *law {
        PenetrationLaw::Linear { stiffness } => (stiffness * d, stiffness),
        PenetrationLaw::Tabulated { curve, scale } => {
            let c = &curves[curve];
            (scale * c.eval(d), scale * c.slope(d))
        }
    }
}

/// Energy stored by the penetration law at d (its integral from 0).
pub fn law_energy(law: &PenetrationLaw, curves: &[Curve], d: f64) -> f64 {
    match *law {
        PenetrationLaw::Linear { stiffness } => 0.5 * stiffness * d * d,
        PenetrationLaw::Tabulated { curve, scale } => scale * curves[curve].integral_from_zero(d),
    }
}

/// What one pair's evaluation gives.
#[derive(Debug, Clone, Copy)]
pub struct ContactForce<R: Real> {
    pub regime: Regime,
    /// Signed gap s (negative behind the front plane).
    pub gap: R,
    /// Penetration rate d' = -n . v_rel.
    pub rate: R,
    /// Elastic part law(d) (zero when open) and its slope.
    pub elastic: R,
    pub slope: f64,
    /// Normal force N >= 0.
    pub normal: R,
    /// Slip velocity v_t (also when open) and friction force f_t.
    pub slip: Vector3<R>,
    pub friction: Vector3<R>,
    /// Force on the node, N n + f_t.
    pub force: Vector3<R>,
}

/// The relative kinematics of a pair: the node's offset from the anchor p - a, its
/// velocity relative to the patch material under it, and the current normal.
#[derive(Debug, Clone, Copy)]
pub struct PairMotion<R: Real> {
    pub r: Vector3<R>,
    pub v_rel: Vector3<R>,
    pub n: Vector3<R>,
}

impl<R: Real> PairMotion<R> {
    pub fn new(
        p: Vector3<R>,
        v_p: Vector3<R>,
        a: Vector3<R>,
        v_a: Vector3<R>,
        omega: Vector3<R>,
        n: Vector3<R>,
    ) -> Self {
        let r = p - a;
        let v_rel = v_p - v_a - omega.cross(&r);
        PairMotion { r, v_rel, n }
    }
}

/// The pair's force; `covered`: the node lies over the patch (decided on values; it is
/// not differentiated).
pub fn contact_force<R: Real>(
    law: &ContactLaw,
    curves: &[Curve],
    m: &PairMotion<R>,
    covered: bool,
) -> ContactForce<R> {
    let zero = R::zero();
    let zeros = Vector3::from_element(zero);
    let gap = m.n.dot(&m.r);
    let normal_velocity = m.n.dot(&m.v_rel);
    let rate = -normal_velocity;
    let mut out = ContactForce {
        regime: Regime::Open,
        gap,
        rate,
        elastic: zero,
        slope: 0.0,
        normal: zero,
        slip: m.v_rel - m.n * normal_velocity,
        friction: zeros,
        force: zeros,
    };
    if !covered || gap.value() >= 0.0 {
        return out;
    }
    let d = -gap;
    let (value, slope) = law_force(&law.law, curves, d.value());
    // On f64 the correction term is exactly zero: the force is `value`.
    out.elastic = R::constant(value) + (d - R::constant(d.value())) * R::constant(slope);
    out.slope = slope;
    let normal = out.elastic + R::constant(law.damping) * rate;
    if normal.value() <= 0.0 {
        out.regime = Regime::Clipped;
        return out;
    }
    out.normal = normal;
    out.regime = Regime::Slip;
    if law.friction > 0.0 {
        let speed2 = out.slip.dot(&out.slip);
        let vs = law.stick_velocity;
        let scale = if speed2.value() > vs * vs {
            speed2.sqrt()
        } else {
            out.regime = Regime::Stick;
            R::constant(vs)
        };
        out.friction = out.slip * (-(R::constant(law.friction) * normal / scale));
    }
    out.force = m.n * normal + out.friction;
    out
}
