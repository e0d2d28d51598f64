//! Implicit Newmark integration (average acceleration by default, any beta, gamma) with
//! Newton iterations on the element tangents, for the bodies' translations and their
//! rotations as spatial rotation increments R_{n+1} = exp(theta) R_n
//! (docs/theory.md, section 21).
//!
//! Per step and degree of freedom, with h the step and x the increment over it:
//!   a_{n+1} = (x - h v_n - h^2 (1/2 - beta) a_n) / (beta h^2),
//!   v_{n+1} = v_n + h ((1 - gamma) a_n + gamma a_{n+1}),
//! the same with theta, omega, alpha (global axes) for the rotations. The residual
//! r = [F - m a; M - J alpha - omega x J omega] on the free degrees of freedom is driven
//! to zero by Newton's method with S = K + gamma / (beta h) (C + G) + M / (beta h^2)
//! (G the gyroscopic term's derivative). Prescribed degrees of freedom follow their
//! functions through the same relations; fixed ones stay at rest.

use super::body_dynamics::{angular_acceleration, load_power};
use super::dof::{DofMode, dof_modes};
use super::driver::{Failure, Integrator};
use super::evaluator::Evaluator;
use super::linearised::{Linearised, free_dofs};
use super::report::{Reported, Reporter};
use super::statics::model_length;
use super::step_policy::StepControl;
use crate::model::{ImplicitRequest, Mat3, Model, MotionKind, Vec3};
use crate::state::State;
use nalgebra::{DMatrix, DVector, UnitQuaternion};

/// Iterations of each step, for the report.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ImplicitStats {
    pub steps: u64,
    /// Times a step was halved because Newton's method found no solution.
    pub cuts: u64,
    pub iterations: u64,
    pub most_iterations: usize,
    /// Largest converged relative residual of any step.
    pub worst_residual: f64,
}

/// The motion of every body at one instant (global axes; rotation from t = 0).
#[derive(Debug, Clone, PartialEq)]
struct Motion {
    u: Vec<Vec3>,
    v: Vec<Vec3>,
    a: Vec<Vec3>,
    r: Vec<UnitQuaternion<f64>>,
    w: Vec<Vec3>,
    alpha: Vec<Vec3>,
}

/// Newmark's relations for one degree of freedom: acceleration and velocity at n+1
/// from the increment x over the step.
#[derive(Debug, Clone, Copy)]
pub struct Newmark {
    pub beta: f64,
    pub gamma: f64,
    pub h: f64,
}

impl Newmark {
    pub fn acceleration(&self, x: f64, v: f64, a: f64) -> f64 {
        let h = self.h;
        (x - h * v - h * h * (0.5 - self.beta) * a) / (self.beta * h * h)
    }

    pub fn velocity(&self, v: f64, a: f64, a1: f64) -> f64 {
        v + self.h * ((1.0 - self.gamma) * a + self.gamma * a1)
    }

    /// The increment that gives acceleration a1.
    pub fn increment(&self, v: f64, a: f64, a1: f64) -> f64 {
        let h = self.h;
        h * v + h * h * ((0.5 - self.beta) * a + self.beta * a1)
    }
}

/// The implicit integration of a model from 0 to its end time with its DT, as an
/// `Integrator` for the driver.
pub struct Implicit<'m> {
    model: &'m Model,
    request: ImplicitRequest,
    ev: Evaluator<'m>,
    reporter: Reporter,
    dofs: Vec<super::linearised::BodyDof>,
    modes: Vec<[DofMode; 6]>,
    mass: Vec<f64>,
    inertia: Vec<Mat3>,
    length: f64,
    h: f64,
    /// Steps done and the time of the current state.
    step: u64,
    t: f64,
    now: Motion,
    next: Motion,
    work: [f64; 3],
    power: [f64; 3],
    stats: ImplicitStats,
    /// The (step, time) of a step that failed: its trial motion is what is reported.
    failed: Option<(u64, f64)>,
}

impl<'m> Implicit<'m> {
    pub fn new(
        model: &'m Model,
        request: &ImplicitRequest,
        summary: &crate::state::Summary,
    ) -> Self {
        let h = model.solution.dt.unwrap_or(summary.time_step.used);
        let nb = model.bodies.len();
        let modes = dof_modes(model);
        let (ev, start) = Evaluator::start(model, h);
        let reporter = Reporter::new(model, start.energy0);
        let inertia: Vec<Mat3> = model.bodies.iter().map(|b| b.inertia).collect();
        let mass: Vec<f64> = model.bodies.iter().map(|b| b.mass).collect();
        // t = 0: the explicit solver's start gives the initial accelerations.
        let mut now = Motion {
            u: vec![Vec3::zeros(); nb],
            v: start.v.clone(),
            a: start.a.clone(),
            r: vec![UnitQuaternion::identity(); nb],
            w: start.omega.clone(),
            alpha: vec![Vec3::zeros(); nb],
        };
        for b in 0..nb {
            // alpha = J^-1 (M - w x J w) on free rotations; prescribed from their functions.
            let free: [bool; 3] = std::array::from_fn(|d| modes[b][3 + d].is_free());
            let known = Vec3::from_fn(|d, _| match modes[b][3 + d] {
                DofMode::Prescribed {
                    kind: MotionKind::Acceleration,
                    function,
                } => function.eval(&model.curves, 0.0),
                _ => 0.0,
            });
            now.alpha[b] =
                angular_acceleration(&inertia[b], &now.w[b], &ev.asm.moment[b], known, free);
        }
        let mut s = Implicit {
            model,
            request: *request,
            reporter,
            dofs: free_dofs(model),
            length: model_length(model),
            h,
            step: 0,
            t: 0.0,
            next: now.clone(),
            now,
            work: [0.0; 3],
            power: [0.0; 3],
            stats: ImplicitStats::default(),
            failed: None,
            ev,
            modes,
            mass,
            inertia,
        };
        s.power = powers(&s.context(), &s.ev, &s.now, 0.0);
        s
    }

    fn context(&self) -> Context<'_> {
        Context {
            model: self.model,
            request: &self.request,
            dofs: &self.dofs,
            modes: &self.modes,
            mass: &self.mass,
            inertia: &self.inertia,
            length: self.length,
        }
    }
}

impl Integrator for Implicit<'_> {
    fn new_state(&self) -> State {
        self.ev.asm.new_state()
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn finished(&self) -> bool {
        self.t >= self.model.solution.end_time - 1e-9 * self.h
    }

    fn due_tolerance(&self) -> f64 {
        1e-9 * self.h
    }

    /// One step of DT (shortened to land on the next output instant `until`, in equal
    /// steps: the outputs fall on k DTOUT), or, when Newton's method finds no solution,
    /// halves of it (down to 1/2^MAX_CUTS of DT): a large rotation increment may have
    /// no nearby solution.
    fn advance(&mut self, until: f64) -> Result<(), Failure> {
        let step = self.step + 1;
        let t0 = self.t;
        let target = until.min(self.model.solution.end_time);
        let n = ((target - t0) / self.h - 1e-6).ceil().max(1.0);
        let t1 = if n == 1.0 {
            target
        } else {
            t0 + (target - t0) / n
        };
        let ctx = Context {
            model: self.model,
            request: &self.request,
            dofs: &self.dofs,
            modes: &self.modes,
            mass: &self.mass,
            inertia: &self.inertia,
            length: self.length,
        };
        let request = &self.request;
        let mut pieces = 1u64;
        let mut done = 0u64;
        while done < pieces {
            let hs = (t1 - t0) / pieces as f64;
            let ts = t0 + (done + 1) as f64 * hs;
            let nm = Newmark {
                beta: request.beta,
                gamma: request.gamma,
                h: hs,
            };
            match solve_step(&ctx, &mut self.ev, &self.now, &mut self.next, &nm, ts) {
                Ok((iterations, relative)) => {
                    self.ev.asm.commit();
                    self.stats.iterations += iterations as u64;
                    self.stats.most_iterations = self.stats.most_iterations.max(iterations);
                    self.stats.worst_residual = self.stats.worst_residual.max(relative);
                    // Energy terms by the trapezoidal rule over the (sub)step.
                    let p1 = powers(&ctx, &self.ev, &self.next, ts);
                    for ((w, p0), p1) in self.work.iter_mut().zip(&self.power).zip(&p1) {
                        *w += 0.5 * hs * (p0 + p1);
                    }
                    self.power = p1;
                    std::mem::swap(&mut self.now, &mut self.next);
                    done += 1;
                }
                Err(why) if pieces < 1 << MAX_CUTS && why.is_none() => {
                    // Redo what is left of the step in twice as many pieces.
                    pieces *= 2;
                    done *= 2;
                    self.stats.cuts += 1;
                }
                Err(why) => {
                    let message = why.unwrap_or_else(|| {
                        format!(
                            "implicit step at t = {ts:.6e} did not converge in {} Newton iterations (tolerance {:.1e}), even cut to 1/{} of DT: reduce DT or allow more iterations (MAXIT)",
                            request.max_iterations,
                            request.tolerance,
                            1u64 << MAX_CUTS
                        )
                    });
                    self.failed = Some((step, ts));
                    return Err(Failure::NoSolution(message));
                }
            }
        }
        self.step = step;
        self.stats.steps = step;
        self.t = t1;
        Ok(())
    }

    fn fill_state(&mut self, state: &mut State) {
        let (step, time, m) = match self.failed {
            Some((step, ts)) => (step, ts, &self.next),
            None => (self.step, self.t, &self.now),
        };
        let reported = Reported {
            step,
            time,
            acceleration: &m.a,
            alpha: &m.alpha,
            work: self.work,
        };
        self.reporter
            .fill(&self.ev.asm, &self.ev.pose, &reported, state);
    }

    fn progress(&self) -> (u64, u64) {
        super::driver::time_progress(self.t, self.model.solution.end_time)
    }

    fn report(&self) -> (StepControl, String) {
        (
            StepControl::fixed(self.h),
            summary_line(&self.stats, &self.request, self.h),
        )
    }
}

/// Runs the mode through the driver into `sink`: its statistics and the last state.
pub fn run_implicit(
    model: &Model,
    request: &ImplicitRequest,
    sink: &mut dyn crate::output::ResultSink,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<(ImplicitStats, State), super::RunError> {
    let summary = super::summary(model);
    let mut integrator = Implicit::new(model, request, &summary);
    let report = super::driver::drive(model, summary, &mut integrator, sink, progress)?;
    Ok((integrator.stats, report.state))
}

/// What an implicit run did, in a line (the listing's termination section, stderr).
pub fn summary_line(stats: &ImplicitStats, request: &ImplicitRequest, dt: f64) -> String {
    use crate::output::counted;
    format!(
        "implicit Newmark (beta {}, gamma {}): {} of {dt:.4e}, {} (at most {} in a step), {}, largest converged relative residual {:.2e} (TOL {:.1e})",
        request.beta,
        request.gamma,
        counted(stats.steps, "step", "steps"),
        counted(stats.iterations, "Newton iteration", "Newton iterations"),
        stats.most_iterations,
        counted(stats.cuts, "step halving", "step halvings"),
        stats.worst_residual,
        request.tolerance
    )
}

/// Times a step may be halved when Newton's method finds no solution.
pub const MAX_CUTS: u32 = 6;

/// What every step of one run shares.
struct Context<'a> {
    model: &'a Model,
    request: &'a ImplicitRequest,
    dofs: &'a [super::linearised::BodyDof],
    modes: &'a [[DofMode; 6]],
    mass: &'a [f64],
    inertia: &'a [Mat3],
    length: f64,
}

/// Newton's method for the motion `next` at `t1` from `now`: the iterations and the
/// final relative residual, or Err(None) when it does not converge and Err(Some(why))
/// when it cannot go on (a singular iteration matrix).
fn solve_step(
    c: &Context,
    cd: &mut Evaluator,
    now: &Motion,
    next: &mut Motion,
    nm: &Newmark,
    t1: f64,
) -> Result<(usize, f64), Option<String>> {
    let (dofs, h) = (c.dofs, nm.h);
    // Predictor: the accelerations of the last step.
    let mut x = DVector::<f64>::zeros(dofs.len());
    for (i, d) in dofs.iter().enumerate() {
        let (v, a) = component(now, d.body, d.direction);
        x[i] = nm.increment(v, a, a);
    }
    let eval = |x: &DVector<f64>, next: &mut Motion, cd: &mut Evaluator| {
        advance(next, now, x, dofs, c.modes, c.model, nm, t1);
        cd.impose_motion(t1, h, &next.u, &next.r, &next.v, &next.w);
        residual(cd, next, dofs, c.mass, c.inertia, c.length)
    };
    let mut r = eval(&x, next, cd);
    let reference = r
        .norm()
        .max(external_scale(cd, next, dofs, c.mass, c.inertia, c.length));
    for iteration in 0..=c.request.max_iterations {
        let relative = if reference > 0.0 {
            r.norm() / reference
        } else {
            0.0
        };
        if relative <= c.request.tolerance {
            return Ok((iteration, relative));
        }
        if !relative.is_finite() || iteration == c.request.max_iterations {
            break;
        }
        let s = iteration_matrix(cd, now, next, dofs, c.inertia, nm, c.length);
        let Some(dx) = s.lu().solve(&r) else {
            return Err(Some(format!(
                "implicit step at t = {t1:.6e}: the iteration matrix is singular (a free degree of freedom without mass or stiffness)"
            )));
        };
        // Backtracking: halve the correction until the residual falls (at most five
        // times), so that a large rotation increment cannot run away.
        let base = r.norm();
        let mut scale = 1.0;
        loop {
            let trial = &x + &dx * scale;
            let rt = eval(&trial, next, cd);
            if rt.norm() < base || scale < 1.0 / 32.0 {
                x = trial;
                r = rt;
                break;
            }
            scale *= 0.5;
        }
    }
    Err(None)
}

/// Velocity and acceleration of one body degree of freedom.
fn component(m: &Motion, b: usize, d: usize) -> (f64, f64) {
    if d < 3 {
        (m.v[b][d], m.a[b][d])
    } else {
        (m.w[b][d - 3], m.alpha[b][d - 3])
    }
}

/// The motion at n+1 from the free increments `x` and the prescribed functions at t1.
#[allow(clippy::too_many_arguments)]
fn advance(
    next: &mut Motion,
    now: &Motion,
    x: &DVector<f64>,
    dofs: &[super::linearised::BodyDof],
    modes: &[[DofMode; 6]],
    model: &Model,
    nm: &Newmark,
    t1: f64,
) {
    let nb = now.u.len();
    let mut increment = vec![[0.0f64; 6]; nb];
    let mut accel = vec![[0.0f64; 6]; nb];
    for (i, d) in dofs.iter().enumerate() {
        let (v, a) = component(now, d.body, d.direction);
        increment[d.body][d.direction] = x[i];
        accel[d.body][d.direction] = nm.acceleration(x[i], v, a);
    }
    for b in 0..nb {
        for d in 0..6 {
            let (v, a) = component(now, b, d);
            match modes[b][d] {
                DofMode::Free => {}
                DofMode::Fixed => {
                    increment[b][d] = 0.0;
                    accel[b][d] = 0.0;
                }
                DofMode::Prescribed { kind, function } => {
                    let f = function.eval(&model.curves, t1);
                    let a1 = match kind {
                        MotionKind::Acceleration => f,
                        MotionKind::Velocity => {
                            (f - v - nm.h * (1.0 - nm.gamma) * a) / (nm.gamma * nm.h)
                        }
                        MotionKind::Displacement => {
                            let u = if d < 3 { now.u[b][d] } else { 0.0 };
                            let dx = if d < 3 {
                                f - u
                            } else {
                                // A prescribed rotation about a global axis: the
                                // increment of its angle.
                                f - function.eval(&model.curves, t1 - nm.h)
                            };
                            nm.acceleration(dx, v, a)
                        }
                    };
                    accel[b][d] = a1;
                    increment[b][d] = nm.increment(v, a, a1);
                }
            }
        }
        for d in 0..3 {
            let (v, a) = component(now, b, d);
            next.a[b][d] = accel[b][d];
            next.v[b][d] = nm.velocity(v, a, accel[b][d]);
            next.u[b][d] = now.u[b][d] + increment[b][d];
            let (w, al) = component(now, b, d + 3);
            next.alpha[b][d] = accel[b][d + 3];
            next.w[b][d] = nm.velocity(w, al, accel[b][d + 3]);
        }
        let theta = Vec3::new(increment[b][3], increment[b][4], increment[b][5]);
        next.r[b] = UnitQuaternion::from_scaled_axis(theta) * now.r[b];
    }
}

/// World inertia of body b turned by `r` from t = 0.
fn world(inertia: &Mat3, r: &UnitQuaternion<f64>) -> Mat3 {
    let m = r.to_rotation_matrix().into_inner();
    m * inertia * m.transpose()
}

/// r = [F - m a; (M - J alpha - w x J w) / L] on the free degrees of freedom.
fn residual(
    cd: &Evaluator,
    m: &Motion,
    dofs: &[super::linearised::BodyDof],
    mass: &[f64],
    inertia: &[Mat3],
    length: f64,
) -> DVector<f64> {
    DVector::from_iterator(
        dofs.len(),
        dofs.iter().map(|d| {
            let b = d.body;
            if d.direction < 3 {
                cd.asm.force[b][d.direction] - mass[b] * m.a[b][d.direction]
            } else {
                let j = world(&inertia[b], &m.r[b]);
                let rot = cd.asm.moment[b] - j * m.alpha[b] - m.w[b].cross(&(j * m.w[b]));
                rot[d.direction - 3] / length
            }
        }),
    )
}

/// Size of the terms the residual balances (inertia and forces), for its relative test.
fn external_scale(
    cd: &Evaluator,
    m: &Motion,
    dofs: &[super::linearised::BodyDof],
    mass: &[f64],
    inertia: &[Mat3],
    length: f64,
) -> f64 {
    let mut s = 0.0;
    for d in dofs {
        let b = d.body;
        let (f, i) = if d.direction < 3 {
            (cd.asm.force[b][d.direction], mass[b] * m.a[b][d.direction])
        } else {
            let j = world(&inertia[b], &m.r[b]);
            (
                cd.asm.moment[b][d.direction - 3] / length,
                (j * m.alpha[b])[d.direction - 3] / length,
            )
        };
        s += f * f + i * i;
    }
    s.sqrt()
}

/// Left Jacobian of the rotation group at theta: exp(theta + d) = exp(J_l d) exp(theta)
/// to first order, so a change d of the increment turns the body by J_l d.
fn left_jacobian(theta: &Vec3) -> Mat3 {
    let a = theta.norm();
    let k = theta.cross_matrix();
    if a < 1e-6 {
        return Mat3::identity() + 0.5 * k + k * k / 6.0;
    }
    Mat3::identity() + (1.0 - a.cos()) / (a * a) * k + (a - a.sin()) / (a * a * a) * k * k
}

/// S = -dr/dx over the free degrees of freedom: the tangent stiffness, with the columns
/// of rotations taken through the left Jacobian of each body's increment, plus
/// gamma / (beta h) (C + G) and M / (beta h^2), where the rotational inertia terms
/// J alpha + w x J w also change as J = R J0 R^T turns; rows of moments divided by L
/// as in the residual.
#[allow(clippy::too_many_arguments)]
fn iteration_matrix(
    cd: &Evaluator,
    now: &Motion,
    m: &Motion,
    dofs: &[super::linearised::BodyDof],
    inertia: &[Mat3],
    nm: &Newmark,
    length: f64,
) -> DMatrix<f64> {
    let lin = Linearised::of(cd);
    let (bh, bh2) = (nm.gamma / (nm.beta * nm.h), 1.0 / (nm.beta * nm.h * nm.h));
    let n = dofs.len();
    // Per body: the rotation increment's left Jacobian and the inertia terms' derivative
    // with respect to a turn of the body (alpha and w held).
    let nb = m.r.len();
    let mut jl = vec![Mat3::identity(); nb];
    let mut turn = vec![Mat3::zeros(); nb];
    let mut gyro = vec![Mat3::zeros(); nb];
    for b in 0..nb {
        let theta = (m.r[b] * now.r[b].inverse()).scaled_axis();
        jl[b] = left_jacobian(&theta);
        let j = world(&inertia[b], &m.r[b]);
        let (w, al) = (m.w[b], m.alpha[b]);
        turn[b] = j * al.cross_matrix() - (j * al).cross_matrix()
            + w.cross_matrix() * (j * w.cross_matrix() - (j * w).cross_matrix());
        gyro[b] = w.cross_matrix() * j - (j * w).cross_matrix();
    }
    // K with the rotation columns through J_l, plus the turning inertia (also through J_l).
    let mut k = lin.stiffness.clone();
    for (r, dr) in dofs.iter().enumerate() {
        if dr.direction >= 3 {
            for (c, dc) in dofs.iter().enumerate() {
                if dc.body == dr.body && dc.direction >= 3 {
                    k[(r, c)] += turn[dr.body][(dr.direction - 3, dc.direction - 3)];
                }
            }
        }
    }
    let mut s = k.clone();
    for (c, dc) in dofs.iter().enumerate() {
        if dc.direction < 3 {
            continue;
        }
        for r in 0..n {
            let mut v = 0.0;
            for (e, de) in dofs.iter().enumerate() {
                if de.body == dc.body && de.direction >= 3 {
                    v += k[(r, e)] * jl[dc.body][(de.direction - 3, dc.direction - 3)];
                }
            }
            s[(r, c)] = v;
        }
    }
    s += &lin.damping * bh + &lin.mass * bh2;
    // The gyroscopic moment w x J w through w: d/dw = [w]x J - [J w]x.
    for (r, dr) in dofs.iter().enumerate() {
        if dr.direction < 3 {
            continue;
        }
        for (c, dc) in dofs.iter().enumerate() {
            if dc.body == dr.body && dc.direction >= 3 {
                s[(r, c)] += bh * gyro[dr.body][(dr.direction - 3, dc.direction - 3)];
            }
        }
    }
    for (r, d) in dofs.iter().enumerate() {
        if d.direction >= 3 {
            s.row_mut(r).scale_mut(1.0 / length);
        }
    }
    s
}

/// Power of the external loads, of the reactions at constrained degrees of freedom, and
/// of the dampers, at the last evaluation.
fn powers(c: &Context, cd: &Evaluator, m: &Motion, t: f64) -> [f64; 3] {
    let (model, modes, mass, inertia) = (c.model, c.modes, c.mass, c.inertia);
    let g = model.solution.gravity;
    let mut external = 0.0;
    let mut reaction = 0.0;
    for b in 0..model.bodies.len() {
        external += mass[b] * g.dot(&m.v[b]);
        let j = world(&inertia[b], &m.r[b]);
        let need = [
            mass[b] * m.a[b] - cd.asm.force[b],
            j * m.alpha[b] + m.w[b].cross(&(j * m.w[b])) - cd.asm.moment[b],
        ];
        for d in 0..6 {
            if !modes[b][d].is_free() {
                let (vel, f) = if d < 3 {
                    (m.v[b][d], need[0][d])
                } else {
                    (m.w[b][d - 3], need[1][d - 3])
                };
                reaction += f * vel;
            }
        }
    }
    [
        external + load_power(cd, model, t),
        reaction,
        cd.asm.damping_power(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builder::ModelBuilder;
    use crate::model::NodeRef;

    /// The iteration matrix against central differences of the residual, for a spinning
    /// body with unequal principal moments on three springs to a moving body, one step of
    /// a large increment: S = -dr/dx.
    #[test]
    fn iteration_matrix_is_the_derivative_of_the_residual() {
        let mut mb = ModelBuilder::new("fd", 1.0, Some(1e-3));
        let a = mb.body(
            Vec3::zeros(),
            2.0,
            Mat3::from_diagonal(&Vec3::new(0.02, 0.03, 0.05)),
        );
        let b = mb.body(
            Vec3::new(0.1, 0.02, 0.3),
            1.5,
            Mat3::from_diagonal(&Vec3::new(0.01, 0.04, 0.02)),
        );
        for (p, q) in [
            (Vec3::new(0.05, 0.0, 0.02), Vec3::new(0.12, 0.03, 0.25)),
            (Vec3::new(-0.03, 0.04, 0.0), Vec3::new(0.08, -0.01, 0.28)),
            (Vec3::new(0.0, -0.05, 0.03), Vec3::new(0.1, 0.06, 0.31)),
        ] {
            let na = mb.node(a, p);
            let nb = mb.node(b, q);
            mb.spring(na, nb, 3e3, 20.0);
        }
        mb.spring(NodeRef::Primary(a), NodeRef::Primary(b), 1e3, 5.0);
        let model = mb.build();
        let h = 1e-2;
        let nm = Newmark {
            beta: 0.25,
            gamma: 0.5,
            h,
        };
        let modes = dof_modes(&model);
        let dofs = free_dofs(&model);
        let length = model_length(&model);
        let (mut cd, _) = Evaluator::start(&model, h);
        let inertia: Vec<Mat3> = model.bodies.iter().map(|b| b.inertia).collect();
        let mass: Vec<f64> = model.bodies.iter().map(|b| b.mass).collect();
        let now = Motion {
            u: vec![Vec3::new(0.01, -0.02, 0.0), Vec3::new(0.0, 0.01, 0.02)],
            v: vec![Vec3::new(0.3, 0.1, -0.2), Vec3::new(-0.1, 0.2, 0.1)],
            a: vec![Vec3::new(1.0, -2.0, 0.5), Vec3::new(0.3, 0.2, -1.0)],
            r: vec![
                UnitQuaternion::from_scaled_axis(Vec3::new(0.3, -0.2, 0.5)),
                UnitQuaternion::from_scaled_axis(Vec3::new(-0.4, 0.1, 0.2)),
            ],
            w: vec![Vec3::new(8.0, -5.0, 12.0), Vec3::new(-3.0, 6.0, 2.0)],
            alpha: vec![Vec3::new(20.0, 10.0, -30.0), Vec3::new(5.0, -8.0, 12.0)],
        };
        let x = DVector::from_fn(dofs.len(), |i, _| {
            if dofs[i].direction < 3 {
                0.004 * (i as f64 - 2.0)
            } else {
                0.15 * (1.0 + (i as f64).sin())
            }
        });
        let mut next = now.clone();
        let eval = |x: &DVector<f64>, next: &mut Motion, cd: &mut Evaluator| {
            advance(next, &now, x, &dofs, &modes, &model, &nm, 0.5);
            cd.impose_motion(0.5, h, &next.u, &next.r, &next.v, &next.w);
            residual(cd, next, &dofs, &mass, &inertia, length)
        };
        eval(&x, &mut next, &mut cd);
        let s = iteration_matrix(&cd, &now, &next, &dofs, &inertia, &nm, length);
        let eps = 1e-6;
        let mut fd = DMatrix::<f64>::zeros(dofs.len(), dofs.len());
        for c in 0..dofs.len() {
            let mut xp = x.clone();
            xp[c] += eps;
            let rp = eval(&xp, &mut next, &mut cd);
            let mut xm = x.clone();
            xm[c] -= eps;
            let rm = eval(&xm, &mut next, &mut cd);
            fd.set_column(c, &(-(rp - rm) / (2.0 * eps)));
        }
        let err = (&s - &fd).amax() / fd.amax();
        println!("iteration matrix vs finite differences: {err:.2e}");
        for r in 0..dofs.len() {
            for c in 0..dofs.len() {
                let e = (s[(r, c)] - fd[(r, c)]).abs() / fd.amax();
                if e > 1e-6 {
                    println!(
                        "({r},{c}) {:?}/{:?}: S {:.6e} fd {:.6e}",
                        dofs[r],
                        dofs[c],
                        s[(r, c)],
                        fd[(r, c)]
                    );
                }
            }
        }
        assert!(err < 1e-6, "{err:e}");
    }
}
