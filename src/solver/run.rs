//! Driving a run: step the integrator to the end time, hand the states that are due
//! to the result sink, and stop with a located message when the run goes unstable.
//! Outputs are due at the first step on or after each multiple of their interval
//! (times are step * dt, never accumulated, so they do not drift).

use super::central_difference::CentralDifference;
use super::timestep;
use crate::model::Model;
use crate::output::ResultSink;
use crate::state::{Due, State, Summary, Termination};
use std::fmt;

/// How often (in steps) the run checks itself for instability between outputs.
pub const CHECK_EVERY: u64 = 256;
/// Energy balance error, relative to the largest sum of energy magnitudes seen (kinetic,
/// internal, damping, external and reaction work), above which
/// the run is declared unstable (a stable run keeps it orders of magnitude smaller).
pub const ENERGY_TOLERANCE: f64 = 0.1;

#[derive(Debug)]
pub enum RunError {
    Io(std::io::Error),
    Unstable(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Io(e) => write!(f, "writing results failed: {e}"),
            RunError::Unstable(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for RunError {}

impl From<std::io::Error> for RunError {
    fn from(e: std::io::Error) -> Self {
        RunError::Io(e)
    }
}

/// Model summary: total mass, centre of gravity, time step estimate and step count.
pub fn summary(model: &Model) -> Summary {
    let total_mass: f64 = model.bodies.iter().map(|b| b.mass).sum();
    let moment = model
        .bodies
        .iter()
        .fold(crate::model::Vec3::zeros(), |acc, b| {
            acc + b.mass * b.position
        });
    let centre_of_gravity = if total_mass > 0.0 {
        moment / total_mass
    } else {
        moment
    };
    let constrained = (0..model.bodies.len())
        .filter(|&b| model.is_constrained(b))
        .count();
    let time_step = timestep::estimate(model);
    let steps = steps_for(model.solution.end_time, time_step.used);
    Summary {
        total_mass,
        centre_of_gravity,
        free_bodies: model.bodies.len() - constrained,
        constrained_bodies: constrained,
        time_step,
        steps,
    }
}

/// Steps to reach `end` (the last step ends on or after it).
pub fn steps_for(end: f64, dt: f64) -> u64 {
    if dt.is_nan() || dt <= 0.0 || !dt.is_finite() {
        return 0;
    }
    (end / dt - 1e-9).ceil().max(0.0) as u64
}

/// Output schedule of one kind.
struct Schedule {
    interval: f64,
    next: u64,
}

impl Schedule {
    fn due(&mut self, t: f64, dt: f64) -> bool {
        if self.interval.is_nan() || self.interval <= 0.0 {
            return false;
        }
        // Due on the first step whose time reaches the next multiple (within a step's round-off).
        if t + 1e-9 * dt >= self.next as f64 * self.interval {
            while self.next as f64 * self.interval <= t + 1e-9 * dt {
                self.next += 1;
            }
            true
        } else {
            false
        }
    }
}

/// Result of a finished run.
pub struct RunReport {
    pub summary: Summary,
    pub state: State,
}

/// Run `model` to its end time, writing into `sink`. `progress(step, steps)` is called
/// now and then. On instability the sink still gets `finish` with the message, so
/// everything written so far is kept.
pub fn run(
    model: &Model,
    sink: &mut dyn ResultSink,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<RunReport, RunError> {
    let summary = summary(model);
    let dt = summary.time_step.used;
    let steps = summary.steps;
    let mut cd = CentralDifference::new(model, dt);
    let mut state = cd.new_state();
    sink.begin(model, &summary)?;
    let sol = &model.solution;
    let mut csv = Schedule {
        interval: sol.output_interval,
        next: 0,
    };
    let mut print = Schedule {
        interval: sol.print_interval,
        next: 0,
    };
    let mut plot = Schedule {
        interval: sol.plot_interval,
        next: 0,
    };
    let mut largest_energy: f64 = 0.0;
    let mut termination = Termination::Normal;
    let progress_every = (steps / 200).max(1);
    loop {
        let t = cd.time();
        let last = cd.step >= steps;
        let mut due = Due {
            csv: csv.due(t, dt),
            print: print.due(t, dt),
            plot: plot.due(t, dt),
        };
        if last {
            due = Due {
                csv: true,
                print: true,
                plot: true,
            };
        }
        let check = due.csv || due.print || due.plot || cd.step.is_multiple_of(CHECK_EVERY);
        if let Some(message) = check
            .then(|| instability(&cd, &summary, &mut largest_energy))
            .flatten()
        {
            termination = Termination::Failed(message);
            cd.fill_state(&mut state);
            break;
        }
        if due.csv || due.print || due.plot {
            cd.fill_state(&mut state);
            sink.record(&state, due)?;
        }
        if last {
            break;
        }
        if cd.step.is_multiple_of(progress_every) {
            progress(cd.step, steps);
        }
        cd.step();
    }
    progress(steps, steps);
    sink.finish(&state, &termination)?;
    match termination {
        Termination::Normal => Ok(RunReport { summary, state }),
        Termination::Failed(m) => Err(RunError::Unstable(m)),
    }
}

/// A message when the run has gone unstable: non-finite values, or an energy balance
/// error beyond `ENERGY_TOLERANCE` of the largest sum of energy magnitudes seen. Nothing is formatted
/// (or allocated) unless the run has failed.
fn instability(cd: &CentralDifference, summary: &Summary, largest: &mut f64) -> Option<String> {
    let t = cd.time();
    let describe = |what: String| {
        let est = &summary.time_step;
        let spring = cd
            .most_strained_spring()
            .map(|i| format!("; most strained spring {}", cd_spring_id(cd, i)))
            .unwrap_or_default();
        format!(
            "run unstable at t = {t:.6e}: {what}{spring}; time step {:.4e} (critical estimate {:.4e}, \
             smallest element estimate {:.4e}). Reduce the time step or check the element stiffnesses.",
            est.used, est.system, est.element
        )
    };
    if let Some(b) = cd.first_non_finite_body() {
        return Some(describe(format!(
            "body (primary node) {} has a non-finite position or velocity",
            cd_body_id(cd, b)
        )));
    }
    let e = cd.energies();
    let magnitude = e.kinetic.abs()
        + e.internal.abs()
        + e.damping.abs()
        + e.external_work.abs()
        + e.reaction_work.abs();
    *largest = largest.max(magnitude);
    if !e.balance_error.is_finite()
        || (*largest > 0.0 && e.balance_error.abs() > ENERGY_TOLERANCE * *largest)
    {
        let b = (0..cd.v.len())
            .max_by(|&i, &j| cd.v[i].norm().total_cmp(&cd.v[j].norm()))
            .unwrap_or(0);
        return Some(describe(format!(
            "energy balance error {:.4e} exceeds {} of the sum of energy magnitudes {:.4e}{}; fastest body {}",
            e.balance_error,
            ENERGY_TOLERANCE,
            *largest,
            if e.balance_error > 0.0 {
                " (energy grows without external work)"
            } else {
                ""
            },
            cd_body_id(cd, b)
        )));
    }
    None
}

fn cd_body_id(cd: &CentralDifference, b: usize) -> u32 {
    cd.model().bodies[b].id
}

fn cd_spring_id(cd: &CentralDifference, i: usize) -> u32 {
    cd.model().springs[i].id
}
