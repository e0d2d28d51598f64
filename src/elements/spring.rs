//! Axial spring-damper between two points (primary or secondary nodes).
//!
//! With P1, P2 the current points, L = |P2 - P1|, u = (P2 - P1) / L, the elongation
//! e = L - L0 and its rate r = u . (V2 - V1), the axial force (tension positive) is
//!   f = f_s(e) + c r,
//! f_s(e) = k e (linear) or scale * curve(e) (tabulated). A tension-only spring
//! (ligament) uses e - slack and acts only while that is positive; a
//! compression-only spring (facet) acts only while e < 0; while a one-sided spring
//! acts, its total force is clipped at zero so a damper never makes a ligament push
//! or a facet pull. The force +f u acts on P1 and -f u on P2.

use crate::model::{Curve, Model, Spring, SpringAction, SpringLaw, Vec3};
use crate::state::SpringState;

/// Elastic law of one spring, resolved for the loop.
#[derive(Debug, Clone, Copy)]
pub enum Law {
    Linear(f64),
    Tabulated { curve: usize, scale: f64 },
}

/// Per-spring result of the last force evaluation.
#[derive(Debug, Clone, Copy, Default)]
pub struct SpringOut {
    pub length: f64,
    pub rate: f64,
    pub force: f64,
    pub damping_force: f64,
    /// Force on the first point, f u (the second point gets its negative).
    pub force_vector: Vec3,
}

/// One spring as the loop reads it: everything in one record, so a spring costs one
/// stream of memory, not six.
#[derive(Debug, Clone, Copy)]
pub struct SpringParams {
    /// Point indices (see `solver::points`) of the two ends.
    pub ends: [u32; 2],
    pub law: Law,
    pub action: SpringAction,
    pub damping: f64,
    pub free_length: f64,
    pub slack: f64,
}

/// All springs of a model, stored together.
#[derive(Debug, Clone)]
pub struct SpringGroup {
    pub params: Vec<SpringParams>,
    /// Every spring linear and two-way: the loop can skip the law and action dispatch.
    pub all_linear_two_way: bool,
}

impl SpringGroup {
    pub fn new(model: &Model, point_of: impl Fn(crate::model::NodeRef) -> usize) -> Self {
        let params: Vec<SpringParams> = model
            .springs
            .iter()
            .map(|s| SpringParams {
                ends: [point_of(s.nodes[0]) as u32, point_of(s.nodes[1]) as u32],
                law: law_of(s),
                action: s.action,
                damping: s.damping,
                free_length: s.free_length,
                slack: s.slack,
            })
            .collect();
        let all_linear_two_way = params.iter().all(|p: &SpringParams| {
            p.action == SpringAction::Both && matches!(p.law, Law::Linear(_))
        });
        SpringGroup {
            params,
            all_linear_two_way,
        }
    }

    /// `evaluate_into` for a linear two-way spring (the same arithmetic, no dispatch);
    /// only valid when `all_linear_two_way`.
    #[inline(always)]
    pub fn evaluate_linear_into(
        &self,
        i: usize,
        pos: &[Vec3],
        vel: &[Vec3],
        o: &mut SpringOut,
    ) -> [usize; 2] {
        let p = &self.params[i];
        let k = match p.law {
            Law::Linear(k) => k,
            Law::Tabulated { .. } => 0.0,
        };
        let Some((length, u, rate)) = kinematics(p, pos, vel) else {
            *o = SpringOut::default();
            return ends(p);
        };
        let fd = p.damping * rate;
        let force = k * (length - p.free_length) + fd;
        *o = SpringOut {
            length,
            rate,
            force,
            damping_force: fd,
            force_vector: u * force,
        };
        ends(p)
    }

    pub fn len(&self) -> usize {
        self.params.len()
    }

    pub fn is_empty(&self) -> bool {
        self.params.is_empty()
    }

    /// Force of spring `i` from the current point positions and velocities.
    pub fn evaluate(&self, i: usize, pos: &[Vec3], vel: &[Vec3], curves: &[Curve]) -> SpringOut {
        let mut o = SpringOut::default();
        self.evaluate_into(i, pos, vel, curves, &mut o);
        o
    }

    /// `evaluate` written into `o` in place (the time loop's form); returns the two
    /// point indices, which the caller needs for the scatter.
    #[inline(always)]
    pub fn evaluate_into(
        &self,
        i: usize,
        pos: &[Vec3],
        vel: &[Vec3],
        curves: &[Curve],
        o: &mut SpringOut,
    ) -> [usize; 2] {
        let p = &self.params[i];
        let Some((length, u, rate)) = kinematics(p, pos, vel) else {
            *o = SpringOut::default();
            return ends(p);
        };
        let e = length - p.free_length;
        let c = p.damping;
        let (force, damping_force) = match (p.action, p.law) {
            // The common case first, without a branch on the law.
            (SpringAction::Both, Law::Linear(k)) => {
                let fd = c * rate;
                (k * e + fd, fd)
            }
            (SpringAction::Both, law) => {
                let fd = c * rate;
                (elastic(law, e, curves) + fd, fd)
            }
            (SpringAction::TensionOnly, law) => {
                let ee = e - p.slack;
                if ee > 0.0 {
                    let fs = elastic(law, ee, curves);
                    let f = (fs + c * rate).max(0.0);
                    (f, f - fs)
                } else {
                    (0.0, 0.0)
                }
            }
            (SpringAction::CompressionOnly, law) => {
                if e < 0.0 {
                    let fs = elastic(law, e, curves);
                    let f = (fs + c * rate).min(0.0);
                    (f, f - fs)
                } else {
                    (0.0, 0.0)
                }
            }
        };
        *o = SpringOut {
            length,
            rate,
            force,
            damping_force,
            force_vector: u * force,
        };
        ends(p)
    }

    /// Strain energy of spring `i` at the length of its evaluation `o`.
    pub fn energy(&self, i: usize, o: &SpringOut, curves: &[Curve]) -> f64 {
        let p = &self.params[i];
        let e = o.length - p.free_length;
        let e = match p.action {
            SpringAction::Both => e,
            SpringAction::TensionOnly => (e - p.slack).max(0.0),
            SpringAction::CompressionOnly => e.min(0.0),
        };
        match p.law {
            Law::Linear(k) => 0.5 * k * e * e,
            Law::Tabulated { curve, scale } => scale * curves[curve].integral_from_zero(e),
        }
    }

    /// Output state of spring `i`.
    pub fn state(&self, i: usize, o: &SpringOut, curves: &[Curve]) -> SpringState {
        SpringState {
            length: o.length,
            elongation: o.length - self.params[i].free_length,
            rate: o.rate,
            force: o.force,
            damping_force: o.damping_force,
            energy: self.energy(i, o, curves),
        }
    }

    /// Largest stiffness the law can show (for the time-step estimate).
    pub fn max_stiffness(&self, i: usize, curves: &[Curve]) -> f64 {
        match self.params[i].law {
            Law::Linear(k) => k,
            Law::Tabulated { curve, scale } => scale.abs() * curves[curve].max_abs_slope(),
        }
    }
}

/// The two point indices of a spring.
#[inline(always)]
fn ends(p: &SpringParams) -> [usize; 2] {
    [p.ends[0] as usize, p.ends[1] as usize]
}

/// Length, unit direction and elongation rate of a spring; None at zero length, where
/// the direction is undefined and no force acts (the reader refuses zero initial
/// lengths, so this only arises mid-run).
#[inline(always)]
fn kinematics(p: &SpringParams, pos: &[Vec3], vel: &[Vec3]) -> Option<(f64, Vec3, f64)> {
    let [a, b] = ends(p);
    let d = pos[b] - pos[a];
    let length = d.norm();
    if length == 0.0 {
        return None;
    }
    let u = d * (1.0 / length);
    Some((length, u, u.dot(&(vel[b] - vel[a]))))
}

fn law_of(s: &Spring) -> Law {
    match s.law {
        SpringLaw::Linear { stiffness } => Law::Linear(stiffness),
        SpringLaw::Tabulated { curve, scale } => Law::Tabulated { curve, scale },
    }
}

#[inline]
fn elastic(law: Law, e: f64, curves: &[Curve]) -> f64 {
    match law {
        Law::Linear(k) => k * e,
        Law::Tabulated { curve, scale } => scale * curves[curve].eval(e),
    }
}
