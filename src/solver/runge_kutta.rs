//! Error-controlled explicit integration of the bodies' motion by the Dormand-Prince
//! 5(4) pair (`dormand_prince`), as an alternative to central difference where its
//! critical step is needlessly small (docs/theory.md, section 22).
//!
//! The state of body b is y_b = (u, phi, v, omega): displacement from t = 0, the
//! rotation since the start of the step on a local chart R = exp(phi) R_n (so the
//! rotation stays exactly orthonormal with no renormalisation), velocity and angular
//! velocity, all in global axes, with
//!   u' = v,  phi' = J_l(phi)^-1 omega,  m v' = F,  J omega' = M - omega x J omega,
//! J = R J_0 R^T. Each accepted step moves R_n to exp(phi) R_n and phi back to zero.
//! Three more components integrate the powers of the external loads, the reactions and
//! the dampers for the energy balance. Prescribed degrees of freedom follow their
//! functions at each stage time (an acceleration-prescribed one is integrated like a
//! free one); fixed ones stay at rest. Steps land on the output instants (no dense
//! output). Element families advance their internal state from the last commit by the
//! stage's offset from the step start and commit once per accepted step.

use super::body_dynamics::{angular_acceleration, load_power};
use super::dof::{DofMode, dof_modes};
use super::dormand_prince::{DormandPrince, step_factor};
use super::driver::{Failure, Integrator};
use super::evaluator::Evaluator;
use super::report::{Reported, Reporter};
use super::statics::model_length;
use super::step_policy::StepControl;
use crate::model::{Mat3, Model, MotionKind, RungeKuttaRequest, TimeFunction, Vec3};
use crate::state::State;
use nalgebra::UnitQuaternion;

/// Components of y per body.
const PER_BODY: usize = 12;
/// Trailing components of y: external, reaction and damping work.
const WORK: usize = 3;

/// What the integration did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RkStats {
    pub accepted: u64,
    pub rejected: u64,
    /// Force evaluations (six per attempt, one at the start).
    pub evaluations: u64,
    pub smallest: f64,
    pub largest: f64,
}

/// Left Jacobian inverse of the rotation group: phi' = J_l(phi)^-1 omega for
/// R = exp(phi) R_n turning at the spatial angular velocity omega.
fn left_jacobian_inverse(phi: &Vec3) -> Mat3 {
    let a = phi.norm();
    let k = phi.cross_matrix();
    let c = if a < 1e-4 {
        1.0 / 12.0 + a * a / 720.0
    } else {
        1.0 / (a * a) - (1.0 + a.cos()) / (2.0 * a * a.sin())
    };
    Mat3::identity() - 0.5 * k + c * k * k
}

/// The bodies' equations of motion on a force-evaluating `Evaluator`, with
/// every buffer allocated once.
struct Bodies<'a> {
    model: &'a Model,
    modes: Vec<[DofMode; 6]>,
    mass: Vec<f64>,
    inertia: Vec<Mat3>,
    /// Rotation from t = 0 at the start of the step (the chart's base).
    base: Vec<UnitQuaternion<f64>>,
    /// Start time of the step (prescribed rotation angles are taken from it).
    t_step: f64,
    u: Vec<Vec3>,
    r: Vec<UnitQuaternion<f64>>,
    v: Vec<Vec3>,
    w: Vec<Vec3>,
    /// Accelerations of the last evaluation.
    a: Vec<Vec3>,
    alpha: Vec<Vec3>,
    /// Steps of the numerical derivatives of prescribed functions.
    delta1: f64,
    delta2: f64,
}

impl Bodies<'_> {
    fn f(&self, function: &TimeFunction, t: f64) -> f64 {
        function.eval(&self.model.curves, t)
    }

    /// First derivative of a prescribed function (central, forward near t = 0).
    fn rate(&self, function: &TimeFunction, t: f64) -> f64 {
        let d = self.delta1;
        if t < d {
            (self.f(function, t + d) - self.f(function, t)) / d
        } else {
            (self.f(function, t + d) - self.f(function, t - d)) / (2.0 * d)
        }
    }

    fn second_rate(&self, function: &TimeFunction, t: f64) -> f64 {
        let d = self.delta2;
        let t = t.max(d);
        (self.f(function, t + d) - 2.0 * self.f(function, t) + self.f(function, t - d)) / (d * d)
    }

    /// Puts the prescribed and fixed components of y at time t; returns nothing else.
    fn constrain(&self, t: f64, y: &mut [f64]) {
        for (b, modes) in self.modes.iter().enumerate() {
            let s = &mut y[PER_BODY * b..PER_BODY * (b + 1)];
            for (d, mode) in modes.iter().enumerate() {
                // Position-like component (u or phi) and velocity-like one (v or omega).
                let (p, q) = (d, 6 + d);
                match *mode {
                    DofMode::Free => {}
                    DofMode::Fixed => {
                        s[p] = 0.0;
                        s[q] = 0.0;
                    }
                    DofMode::Prescribed { kind, function } => match kind {
                        MotionKind::Acceleration => {}
                        MotionKind::Velocity => s[q] = self.f(&function, t),
                        MotionKind::Displacement => {
                            s[p] = if d < 3 {
                                self.f(&function, t)
                            } else {
                                self.f(&function, t) - self.f(&function, self.t_step)
                            };
                            s[q] = self.rate(&function, t);
                        }
                    },
                }
            }
        }
    }

    /// Which components the error norm weighs, and their absolute floors (negative:
    /// not weighed): free components, and the displacement of a velocity-prescribed
    /// degree of freedom, which is integrated.
    fn floors(&self, atol: f64, scale: [f64; 4]) -> Vec<f64> {
        let mut out = vec![-1.0; PER_BODY * self.modes.len() + WORK];
        for (b, modes) in self.modes.iter().enumerate() {
            for (d, mode) in modes.iter().enumerate() {
                let (position, velocity) = match mode {
                    DofMode::Free
                    | DofMode::Prescribed {
                        kind: MotionKind::Acceleration,
                        ..
                    } => (true, true),
                    DofMode::Prescribed {
                        kind: MotionKind::Velocity,
                        ..
                    } => (true, false),
                    _ => (false, false),
                };
                let rot = usize::from(d >= 3);
                if position {
                    out[PER_BODY * b + d] = atol * scale[rot];
                }
                if velocity {
                    out[PER_BODY * b + 6 + d] = atol * scale[2 + rot];
                }
            }
        }
        out
    }

    /// y' at time t (`dt` after the last commit of the families' states).
    fn derivative(&mut self, cd: &mut Evaluator, t: f64, dt: f64, y: &mut [f64], k: &mut [f64]) {
        self.constrain(t, y);
        let nb = self.modes.len();
        for b in 0..nb {
            let s = &y[PER_BODY * b..PER_BODY * (b + 1)];
            self.u[b] = Vec3::new(s[0], s[1], s[2]);
            let phi = Vec3::new(s[3], s[4], s[5]);
            self.r[b] = UnitQuaternion::from_scaled_axis(phi) * self.base[b];
            self.v[b] = Vec3::new(s[6], s[7], s[8]);
            self.w[b] = Vec3::new(s[9], s[10], s[11]);
        }
        cd.impose_motion(t, dt, &self.u, &self.r, &self.v, &self.w);
        let g = self.model.solution.gravity;
        let (mut external, mut reaction) = (0.0, 0.0);
        for b in 0..nb {
            let modes = self.modes[b];
            // Translations: F / m where free, the prescribed function's acceleration otherwise.
            let mut a = Vec3::zeros();
            let mut known = [0.0f64; 6];
            for d in 0..6 {
                known[d] = match modes[d] {
                    DofMode::Free | DofMode::Fixed => 0.0,
                    DofMode::Prescribed { kind, function } => match kind {
                        MotionKind::Acceleration => self.f(&function, t),
                        MotionKind::Velocity => self.rate(&function, t),
                        MotionKind::Displacement => self.second_rate(&function, t),
                    },
                };
            }
            for d in 0..3 {
                a[d] = if modes[d].is_free() {
                    if self.mass[b] > 0.0 {
                        cd.asm.force[b][d] / self.mass[b]
                    } else {
                        0.0
                    }
                } else {
                    known[d]
                };
            }
            // Rotations: J alpha = M - w x J w on the free components, the constrained
            // ones known (they enter the free rows through the products of inertia).
            let j = {
                let m = self.r[b].to_rotation_matrix().into_inner();
                m * self.inertia[b] * m.transpose()
            };
            let w = self.w[b];
            let free: [bool; 3] = std::array::from_fn(|d| modes[3 + d].is_free());
            let known = Vec3::new(known[3], known[4], known[5]);
            let alpha = angular_acceleration(&j, &w, &cd.asm.moment[b], known, free);
            self.a[b] = a;
            self.alpha[b] = alpha;
            let phi = Vec3::new(
                y[PER_BODY * b + 3],
                y[PER_BODY * b + 4],
                y[PER_BODY * b + 5],
            );
            let dphi = left_jacobian_inverse(&phi) * w;
            let out = &mut k[PER_BODY * b..PER_BODY * (b + 1)];
            for d in 0..3 {
                out[d] = self.v[b][d];
                out[3 + d] = dphi[d];
                out[6 + d] = a[d];
                out[9 + d] = alpha[d];
            }
            // Powers of gravity and of the reactions on the constrained components.
            external += self.mass[b] * g.dot(&self.v[b]);
            let need = [
                self.mass[b] * a - cd.asm.force[b],
                j * alpha + w.cross(&(j * w)) - cd.asm.moment[b],
            ];
            for d in 0..6 {
                if !modes[d].is_free() {
                    reaction += if d < 3 {
                        need[0][d] * self.v[b][d]
                    } else {
                        need[1][d - 3] * w[d - 3]
                    };
                }
            }
        }
        external += load_power(cd, self.model, t);
        let n = PER_BODY * nb;
        k[n] = external;
        k[n + 1] = reaction;
        k[n + 2] = cd.asm.damping_power();
    }
}

/// The absolute scales of the error weights: displacement L (the model's size),
/// rotation 1 rad, velocity max(L / TEND, |v_0|), angular velocity max(1 / TEND, |w_0|).
pub fn error_scales(model: &Model) -> [f64; 4] {
    let length = model_length(model);
    let end = model.solution.end_time;
    let v0 = model
        .bodies
        .iter()
        .map(|b| b.velocity.norm())
        .fold(0.0, f64::max);
    let w0 = model
        .bodies
        .iter()
        .map(|b| b.angular_velocity.norm())
        .fold(0.0, f64::max);
    [length, 1.0, (length / end).max(v0), (1.0 / end).max(w0)]
}

/// Runs the Runge-Kutta integration of `model` from 0 to its end time, writing states to
/// The Dormand-Prince 5(4) integration of a model from 0 to its end time, as an
/// `Integrator` for the driver: its steps land on the output instants the driver gives.
pub struct RungeKutta<'m> {
    request: RungeKuttaRequest,
    ev: Evaluator<'m>,
    reporter: Reporter,
    sys: Bodies<'m>,
    dp: DormandPrince,
    y: Vec<f64>,
    floors: Vec<f64>,
    dt_max: f64,
    dt_min: f64,
    end: f64,
    t: f64,
    h: f64,
    /// The last accepted step (the round-off allowed at its landing).
    last_step: f64,
    rejected_last: bool,
    previous_err: f64,
    stats: RkStats,
}

impl<'m> RungeKutta<'m> {
    pub fn new(
        model: &'m Model,
        request: &RungeKuttaRequest,
        summary: &crate::state::Summary,
    ) -> Self {
        let sol = &model.solution;
        let end = sol.end_time;
        let nb = model.bodies.len();
        let (mut ev, start) = Evaluator::start(model, summary.time_step.used);
        let reporter = Reporter::new(model, start.energy0);
        let mut sys = Bodies {
            model,
            modes: dof_modes(model),
            mass: model.bodies.iter().map(|b| b.mass).collect(),
            inertia: model.bodies.iter().map(|b| b.inertia).collect(),
            base: vec![UnitQuaternion::identity(); nb],
            t_step: 0.0,
            u: vec![Vec3::zeros(); nb],
            r: vec![UnitQuaternion::identity(); nb],
            v: start.v.clone(),
            w: start.omega.clone(),
            a: vec![Vec3::zeros(); nb],
            alpha: vec![Vec3::zeros(); nb],
            delta1: 1e-7 * end,
            delta2: 1e-4 * end,
        };
        let n = PER_BODY * nb + WORK;
        let mut y = vec![0.0; n];
        for b in 0..nb {
            for d in 0..3 {
                y[PER_BODY * b + 6 + d] = start.v[b][d];
                y[PER_BODY * b + 9 + d] = start.omega[b][d];
            }
        }
        let rtol = request.rtol;
        let floors = sys.floors(request.atol.unwrap_or(rtol), error_scales(model));
        let dt_max = request.dt_max.unwrap_or(sol.output_interval).min(end);
        let dt_min = request.dt_min.unwrap_or(1e-10 * end);
        let mut dp = DormandPrince::new(n);
        sys.derivative(&mut ev, 0.0, 0.0, &mut y, &mut dp.k[0]);
        RungeKutta {
            request: *request,
            ev,
            reporter,
            sys,
            dp,
            y,
            floors,
            dt_max,
            dt_min,
            end,
            t: 0.0,
            h: dt_max,
            last_step: dt_max,
            rejected_last: false,
            previous_err: 1e-4,
            stats: RkStats {
                evaluations: 1,
                smallest: f64::INFINITY,
                largest: 0.0,
                ..RkStats::default()
            },
        }
    }
}

impl Integrator for RungeKutta<'_> {
    fn new_state(&self) -> State {
        self.ev.asm.new_state()
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn finished(&self) -> bool {
        self.t >= self.end * (1.0 - 1e-12)
    }

    fn due_tolerance(&self) -> f64 {
        1e-9 * self.last_step
    }

    /// Attempts steps until one is accepted (a rejected one is retried smaller).
    fn advance(&mut self, target: f64) -> Result<(), Failure> {
        let rtol = self.request.rtol;
        let nb = self.sys.modes.len();
        loop {
            let t = self.t;
            // Land on the next instant; stretch up to 10 % rather than leave a sliver.
            let (step, landing) = if target - t <= 1.1 * self.h {
                (target - t, true)
            } else {
                (self.h, false)
            };
            self.sys.t_step = t;
            let (sys, ev) = (&mut self.sys, &mut self.ev);
            let err = self
                .dp
                .attempt(t, step, &self.y, rtol, &self.floors, |ts, dt, ys, k| {
                    sys.derivative(ev, ts, dt, ys, k)
                });
            self.stats.evaluations += 6;
            let factor = step_factor(err, self.previous_err, self.rejected_last);
            // A NaN error (a non-finite state) is a rejection too.
            if err.is_nan() || err > 1.0 {
                self.stats.rejected += 1;
                self.rejected_last = true;
                self.h = step * factor;
                if self.h < self.dt_min || !err.is_finite() {
                    return Err(Failure::Unstable(format!(
                        "Runge-Kutta step at t = {t:.6e} fell to {:.3e}, below DTMIN = {:.3e} (error norm {err:.3e} at RTOL {rtol:.1e}): the motion is too fast or stiff for the tolerance; raise RTOL, lower DTMIN, or use MODE EXPLICIT",
                        self.h, self.dt_min
                    )));
                }
                continue;
            }
            // Accepted: the families' states of the last stage, the chart moved to R_{n+1}.
            self.ev.asm.commit();
            self.y.copy_from_slice(&self.dp.y_new);
            self.dp.accept();
            for b in 0..nb {
                let s = PER_BODY * b;
                self.sys.base[b] = self.sys.r[b];
                for d in 0..3 {
                    self.y[s + 3 + d] = 0.0;
                    self.dp.k[0][s + 3 + d] = self.y[s + 9 + d];
                }
            }
            self.t = if landing { target } else { t + step };
            self.stats.accepted += 1;
            self.stats.smallest = self.stats.smallest.min(step);
            self.stats.largest = self.stats.largest.max(step);
            // A landing step was cut to the instant: do not let it shrink the next one.
            let proposed = (step * factor).min(self.dt_max);
            self.h = if landing {
                proposed.max(self.h.min(self.dt_max))
            } else {
                proposed
            };
            self.rejected_last = false;
            self.previous_err = err;
            self.last_step = step;
            return Ok(());
        }
    }

    fn fill_state(&mut self, state: &mut State) {
        let n = self.y.len();
        let mut work = [0.0; 3];
        work.copy_from_slice(&self.y[n - WORK..]);
        let reported = Reported {
            step: self.stats.accepted,
            time: self.t,
            acceleration: &self.sys.a,
            alpha: &self.sys.alpha,
            work,
        };
        self.reporter
            .fill(&self.ev.asm, &self.ev.pose, &reported, state);
    }

    fn progress(&self) -> (u64, u64) {
        super::driver::time_progress(self.t, self.end)
    }

    fn report(&self) -> (StepControl, String) {
        (
            StepControl {
                changes: self.stats.accepted as u32,
                smallest: self.stats.smallest,
                largest: self.stats.largest,
                bounds: Default::default(),
            },
            summary_line(&self.stats, &self.request),
        )
    }
}

/// Runs the mode through the driver into `sink`: its statistics and the last state.
pub fn run_runge_kutta(
    model: &Model,
    request: &RungeKuttaRequest,
    sink: &mut dyn crate::output::ResultSink,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<(RkStats, State), super::RunError> {
    let summary = super::summary(model);
    let mut integrator = RungeKutta::new(model, request, &summary);
    let report = super::driver::drive(model, summary, &mut integrator, sink, progress)?;
    Ok((integrator.stats, report.state))
}

/// What a Runge-Kutta run did, in a line (the listing's termination section, stderr).
pub fn summary_line(stats: &RkStats, request: &RungeKuttaRequest) -> String {
    use crate::output::counted;
    format!(
        "Runge-Kutta 5(4) to RTOL {:.1e}: {} accepted, {} rejected, {}, steps from {:.4e} to {:.4e}",
        request.rtol,
        counted(stats.accepted, "step", "steps"),
        stats.rejected,
        counted(stats.evaluations, "force evaluation", "force evaluations"),
        stats.smallest,
        stats.largest
    )
}
