//! Uniaxial three-parameter viscoelastic solid (seed 004, appendix, eq. (31), after
//! Fluegge 1967): a Kelvin solid (spring k1 parallel to dashpot c) in series with a
//! spring k2. With r2 the elongation of the whole element and r1 that of the Kelvin
//! part (the junction, seed 004's fictitious body of zero size, eqs. (33)-(34)):
//!   f = k2 (r2 - r1),        c dr1/dt = k2 r2 - (k1 + k2) r1,
//! which eliminates to c df/dt + (k1 + k2) f = k2 c dr2/dt + k1 k2 r2.
//!
//! The junction is internal state, not a massless node of the explicit loop. Over a
//! step h in which r2 varies linearly, the junction equation is integrated exactly
//! (tau = c / (k1 + k2), E = exp(-h / tau), g = k2 r2 / (k1 + k2) = a + b s):
//!   r1(h) = r1 E + a (1 - E) + b (h - tau (1 - E)),
//! so the update is stable for any step and exact for piecewise-linear elongation.
//! A tension-only element (a ligament) goes slack when the series spring would push:
//! it then carries no force and its Kelvin part recovers freely, r1 <- r1 exp(-k1 h / c).
//!
//! This is the element's kernel; its card group, its place in the time loop and its
//! output channels come with the element families of issue 3.

/// Parameters of one element (all >= 0; k2 > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeParameterSolid {
    pub k1: f64,
    pub k2: f64,
    pub c: f64,
    pub tension_only: bool,
}

/// Internal state: the Kelvin elongation r1 and the total elongation r2 of the last update.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ThreeParameterState {
    pub kelvin: f64,
    pub total: f64,
}

use super::relaxation::relax;

impl ThreeParameterSolid {
    /// Force at total elongation r2 for the junction state `s` (tension positive).
    pub fn force(&self, s: &ThreeParameterState, r2: f64) -> f64 {
        self.k2 * (r2 - s.kelvin)
    }

    /// Advances the state over a step `h` in which the total elongation goes linearly from
    /// `s.total` to `r2`; returns the force at the end of the step.
    pub fn advance(&self, s: &mut ThreeParameterState, r2: f64, h: f64) -> f64 {
        // The junction relaxes with tau = c / (k1 + k2) towards k2 r2 / (k1 + k2).
        let k = self.k1 + self.k2;
        let r1 = relax(
            s.kelvin,
            self.c / k,
            self.k2 * s.total / k,
            self.k2 * r2 / k,
            h,
        );
        let mut next = ThreeParameterState {
            kelvin: r1,
            total: r2,
        };
        if self.tension_only && self.force(&next, r2) < 0.0 {
            // Slack: the series spring carries nothing and the Kelvin part recovers.
            next.kelvin = if self.c == 0.0 {
                0.0
            } else {
                s.kelvin * (-self.k1 * h / self.c).exp()
            };
            *s = next;
            return 0.0;
        }
        *s = next;
        self.force(s, r2)
    }
}
