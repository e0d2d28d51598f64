//! The one driver of every time-stepping solution mode: it owns the output schedule,
//! the sink calls, the progress report, the instability checks, the failures and the run
//! summary; the integrators (explicit central difference, implicit Newmark, Runge-Kutta
//! 5(4), the static solution's load steps) own only their update rule and state, behind
//! `Integrator`.
//!
//! Outputs are due at the first state on or after each multiple of their interval (an
//! integrator that can land on the instants, Runge-Kutta, does; the static solution
//! writes every load step), and every output at the first and the last state. A failure
//! writes the state it happened in and `finish`es with the message, so everything
//! written before is kept.

use super::schedule::Schedule;
use super::step_policy::StepControl;
use crate::model::Model;
use crate::output::ResultSink;
use crate::state::{Due, State, Summary, Termination};
use std::fmt;

#[derive(Debug)]
pub enum RunError {
    Io(std::io::Error),
    Unstable(String),
    /// A static solution or an initial equilibrium found no equilibrium.
    Static(String),
    /// A signal asked the run to stop (its number): it ended at a step boundary with
    /// every file complete and the listing closed with the reason.
    Interrupted(i32, String),
    /// The model needs more steps than `limits::MAX_STEPS` (nothing was written).
    Limit(String),
    /// Another run holds the output folder (nothing was written).
    Locked(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Io(e) => write!(f, "writing results failed: {e}"),
            RunError::Unstable(m)
            | RunError::Static(m)
            | RunError::Interrupted(_, m)
            | RunError::Limit(m)
            | RunError::Locked(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for RunError {}

impl From<std::io::Error> for RunError {
    fn from(e: std::io::Error) -> Self {
        RunError::Io(e)
    }
}

/// Result of a finished run.
pub struct RunReport {
    pub summary: Summary,
    pub state: State,
    pub step_control: StepControl,
    /// What the solution mode did, in a line for the user (its iterations and steps);
    /// empty for the explicit integration, whose step control says it.
    pub detail: String,
    /// What set the steps, a line per bound (the explicit integration).
    pub step_notes: Vec<String>,
    /// Warnings about the results (an energy balance error beyond its limit).
    pub warnings: Vec<String>,
}

/// Why an integrator stopped: the message, and which kind of failure it is.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// The integration went unstable or its step fell too low.
    Unstable(String),
    /// A static solution or an initial equilibrium found no equilibrium, or an implicit
    /// step did not converge.
    NoSolution(String),
}

impl Failure {
    fn into_parts(self) -> (String, fn(String) -> RunError) {
        match self {
            Failure::Unstable(m) => (m, RunError::Unstable),
            Failure::NoSolution(m) => (m, RunError::Static),
        }
    }
}

/// One solution mode's update rule and state.
pub trait Integrator {
    /// A state sized for the model (its families, nodes, sections).
    fn new_state(&self) -> State;
    /// Prepares the initial state (an initial equilibrium, say) once the sink has begun.
    fn start(&mut self) -> Result<(), Failure> {
        Ok(())
    }
    /// Time of the current state.
    fn time(&self) -> f64;
    /// Whether the current state is the last (the end time or the last load step).
    fn finished(&self) -> bool;
    /// Advances by one step of the method. `until` is the next instant an output is due
    /// (or the end): a method that can land on it does; none goes past the end.
    fn advance(&mut self, until: f64) -> Result<(), Failure>;
    /// The current state (or, after a failure, the state the failure happened in).
    fn fill_state(&mut self, state: &mut State);
    /// A message when the run has gone unstable at the current state; `due` says
    /// whether an output is due there (a check between outputs may be skipped).
    fn check(&mut self, due: bool) -> Option<String> {
        let _ = due;
        None
    }
    /// Round-off allowed when deciding whether an output instant is reached.
    fn due_tolerance(&self) -> f64;
    /// Every output is due at every state (the static solution's load steps).
    fn every_state_due(&self) -> bool {
        false
    }
    /// A change of the time step since the last call: (time, new step).
    fn step_change(&mut self) -> Option<(f64, f64)> {
        None
    }
    /// Progress as (done, of), for the progress bar: a time integration reports the
    /// model time reached against the end time (`time_progress`); a static solution
    /// its load steps.
    fn progress(&self) -> (u64, u64);
    /// What the method did, for the report: its step control and a line of its
    /// iterations (empty for the explicit integration).
    fn report(&self) -> (StepControl, String);
    /// What set the steps, a line per bound, for the listing and the summary.
    fn step_notes(&self) -> Vec<String> {
        Vec::new()
    }
    /// Warnings about the results at the end of the run.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }
}

/// A result file could not be written (a full disk, a file-size limit): the sink is
/// still `finish`ed with the reason, so the listing and every other file are closed
/// with what they hold and the listing says why the run stopped, when the disk lets it.
fn close_after_write_error(
    sink: &mut dyn ResultSink,
    state: &State,
    e: std::io::Error,
) -> RunError {
    let why = Termination::Failed(format!(
        "writing results failed at t = {:.6e}: {e}",
        state.time
    ));
    let _ = sink.finish(state, &why);
    RunError::Io(e)
}

/// Runs `integrator` from its initial state to its last, writing into `sink`.
pub fn drive(
    model: &Model,
    summary: Summary,
    integrator: &mut dyn Integrator,
    sink: &mut dyn ResultSink,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<RunReport, RunError> {
    let mut state = integrator.new_state();
    // The stop flag is made on first use: here, so that the loop allocates nothing.
    let _ = super::interrupt::requested();
    let sol = &model.solution;
    sink.begin(model, &summary)?;
    if let Err(f) = integrator.start() {
        let (message, kind) = f.into_parts();
        integrator.fill_state(&mut state);
        sink.finish(&state, &Termination::Failed(message.clone()))?;
        return Err(kind(message));
    }
    let mut schedules = [sol.output_interval, sol.print_interval, sol.plot_interval]
        .map(|interval| Schedule::new(interval, 0));
    let mut termination = Termination::Normal;
    let mut failure: Option<fn(String) -> RunError> = None;
    let mut interrupted = None;
    let mut steps: u64 = 0;
    loop {
        let t = integrator.time();
        let tolerance = integrator.due_tolerance();
        let mut due = Due {
            csv: schedules[0].due(t, tolerance),
            print: schedules[1].due(t, tolerance),
            plot: schedules[2].due(t, tolerance),
        };
        if integrator.finished() || integrator.every_state_due() {
            due = Due {
                csv: true,
                print: true,
                plot: true,
            };
        }
        let any = due.csv || due.print || due.plot;
        if let Some(message) = integrator.check(any) {
            integrator.fill_state(&mut state);
            termination = Termination::Failed(message);
            failure = Some(RunError::Unstable);
            break;
        }
        if any {
            integrator.fill_state(&mut state);
            if let Err(e) = sink.record(&state, due) {
                return Err(close_after_write_error(sink, &state, e));
            }
        }
        if integrator.finished() {
            break;
        }
        if let Some(signal) = super::interrupt::requested() {
            integrator.fill_state(&mut state);
            termination = Termination::Failed(format!(
                "INTERRUPTED by {} at t = {:.6e}, after step {steps}: the results up to this state are complete",
                super::interrupt::signal_name(signal),
                state.time
            ));
            interrupted = Some(signal);
            break;
        }
        steps += 1;
        if steps > crate::limits::MAX_STEPS {
            integrator.fill_state(&mut state);
            termination = Termination::Failed(format!(
                "the step limit of {} steps was reached at t = {:.6e} before the end time {:.6e}: the step fell below the floor TEND / {} = {:.4e} (lengthen DT or DTOUT, or look for the element that stiffened)",
                crate::limits::MAX_STEPS,
                state.time,
                sol.end_time,
                crate::limits::MAX_STEPS,
                sol.end_time / crate::limits::MAX_STEPS as f64
            ));
            failure = Some(RunError::Unstable);
            break;
        }
        let until = schedules
            .iter()
            .map(Schedule::next_time)
            .fold(sol.end_time, f64::min);
        if let Err(f) = integrator.advance(until) {
            let (message, kind) = f.into_parts();
            integrator.fill_state(&mut state);
            termination = Termination::Failed(message);
            failure = Some(kind);
            break;
        }
        if let Some((t, dt)) = integrator.step_change()
            && let Err(e) = sink.time_step(t, dt)
        {
            return Err(close_after_write_error(sink, &state, e));
        }
        let (done, of) = integrator.progress();
        progress(done, of);
    }
    let (done, _) = integrator.progress();
    progress(done, done);
    let (step_control, detail) = integrator.report();
    if !detail.is_empty() && failure.is_none() {
        sink.solution_report(&detail)?;
    }
    let (step_notes, warnings) = (integrator.step_notes(), integrator.warnings());
    sink.notes(&step_notes, &warnings)?;
    sink.finish(&state, &termination)?;
    if let (Some(signal), Termination::Failed(m)) = (interrupted, &termination) {
        return Err(RunError::Interrupted(signal, m.clone()));
    }
    match (termination, failure) {
        (Termination::Normal, _) => Ok(RunReport {
            summary,
            state,
            step_control,
            detail,
            step_notes,
            warnings,
        }),
        (Termination::Failed(m), Some(kind)) => Err(kind(m)),
        (Termination::Failed(m), None) => Err(RunError::Unstable(m)),
    }
}

/// Progress of a time integration at model time `t` of `end`: millionths of the end
/// time, which stay right when the time step changes (a count of steps estimated
/// from the first step does not: a run ended at 139463 of 136533 steps, issue 17).
pub fn time_progress(t: f64, end: f64) -> (u64, u64) {
    const OF: u64 = 1_000_000;
    let f = if end > 0.0 {
        (t / end).clamp(0.0, 1.0)
    } else {
        1.0
    };
    ((f * OF as f64).round() as u64, OF)
}
