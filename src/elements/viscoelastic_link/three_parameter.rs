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
//! Energy: the springs store k1 r1^2 / 2 + f^2 / (2 k2) (the series spring's share is
//! zero when slack) and the dashpot dissipates c r1'^2, with c r1' = f - k1 r1 taut or
//! slack. `viscoelastic_link` puts the kernel on the line of two nodes.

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

use crate::elements::relaxation::{gain, relax};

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

    /// Rate of the Kelvin elongation at state `s` under force f (from c r1' = f - k1 r1;
    /// 0 without a dashpot, where r1 follows the force at once).
    pub fn kelvin_rate(&self, s: &ThreeParameterState, f: f64) -> f64 {
        if self.c > 0.0 {
            (f - self.k1 * s.kelvin) / self.c
        } else {
            0.0
        }
    }

    /// Energy stored in the two springs at state `s` under force f.
    pub fn energy(&self, s: &ThreeParameterState, f: f64) -> f64 {
        0.5 * self.k1 * s.kelvin * s.kelvin + 0.5 * f * f / self.k2
    }

    /// Power dissipated by the dashpot at state `s` under force f: c r1'^2.
    pub fn dissipation(&self, s: &ThreeParameterState, f: f64) -> f64 {
        let rate = self.kelvin_rate(s, f);
        self.c * rate * rate
    }

    /// d(force)/d(r2) of `advance` from the state `s` over a step h: k2 (1 - dr1/dr2),
    /// the junction following a share gain * k2 / (k1 + k2) of a change of r2 (k2 at
    /// h = 0, the static k1 k2 / (k1 + k2) without a dashpot); 0 when slack.
    pub fn stiffness(&self, s: &ThreeParameterState, r2: f64, h: f64) -> f64 {
        let mut trial = *s;
        if self.tension_only && self.advance(&mut trial, r2, h) == 0.0 {
            // Slack, or exactly at the boundary, where the law has a kink.
            return 0.0;
        }
        let k = self.k1 + self.k2;
        self.k2 * (1.0 - gain(self.c / k, h) * self.k2 / k)
    }
}
