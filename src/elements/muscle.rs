//! Enderle's linear muscle (seed 001, eqs. (3)-(4); Enderle, Engelken & Stiles, IEEE
//! Trans. Biomed. Eng. 38(12), 1991): a series elastic element K_SE parallel to a
//! viscosity B2, in series with the parallel combination of the active-state tension
//! generator F(t), a viscosity B1 and the length-tension element K_LT. With x1 the
//! shortening of the muscle (minus its elongation), v1 its rate and x2 the internal node:
//!   (B1 + B2) dx2/dt = F + K_SE x1 + B2 v1 - (K_SE + K_LT) x2,
//!   T = B2 (dx2/dt - v1) + K_SE (x2 - x1)                      (tension positive).
//! The internal node is a first-order relaxation (tau = (B1 + B2) / (K_SE + K_LT)),
//! updated exactly for driving linear over the step (`relaxation::relax`), so the update
//! is stable for any step. The muscle only pulls: T is clipped at zero. With F = 0 it is
//! passive, a viscoelastic ligament whose static law is T = K_SE K_LT / (K_SE + K_LT) e.
//!
//! This is the element's kernel; its card group, the active-state curve, its place in
//! the time loop and its output channels come with the element families of issue 3.

use super::relaxation::relax;

/// Parameters of one muscle (all >= 0, K_SE + K_LT > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearMuscle {
    pub k_se: f64,
    pub k_lt: f64,
    pub b1: f64,
    pub b2: f64,
}

/// Internal state: the node x2, and the shortening, its rate and the active tension
/// of the last update (the start of the next step's linear driving).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MuscleState {
    pub node: f64,
    pub shortening: f64,
    pub rate: f64,
    pub active: f64,
}

impl LinearMuscle {
    fn driving(&self, active: f64, x1: f64, v1: f64) -> f64 {
        (active + self.k_se * x1 + self.b2 * v1) / (self.k_se + self.k_lt)
    }

    /// Tension for the node state at shortening x1, rate v1 and active tension F
    /// (before the clip at zero).
    fn tension(&self, x2: f64, x1: f64, v1: f64, active: f64) -> f64 {
        let b = self.b1 + self.b2;
        let x2_rate = if b > 0.0 {
            (active + self.k_se * x1 + self.b2 * v1 - (self.k_se + self.k_lt) * x2) / b
        } else {
            0.0
        };
        self.b2 * (x2_rate - v1) + self.k_se * (x2 - x1)
    }

    /// Advances over a step `h` to elongation `e`, elongation rate `e_rate` and active
    /// tension `active`, each taken linear over the step; returns the tension (>= 0).
    pub fn advance(&self, s: &mut MuscleState, e: f64, e_rate: f64, active: f64, h: f64) -> f64 {
        let (x1, v1) = (-e, -e_rate);
        let tau = (self.b1 + self.b2) / (self.k_se + self.k_lt);
        let g0 = self.driving(s.active, s.shortening, s.rate);
        let g1 = self.driving(active, x1, v1);
        s.node = relax(s.node, tau, g0, g1, h);
        (s.shortening, s.rate, s.active) = (x1, v1, active);
        self.tension(s.node, x1, v1, active).max(0.0)
    }
}
