//! The resource limits of a run (`crate::limits`) checked on the built model: the step
//! count (E145: TEND / DT, or with DT blank TEND over DTFRAC x the element estimate, a
//! bound the run's step can only go under) and the output count of each schedule
//! (E146). So `hsm check` and `hsm info` refuse what `hsm run` could not finish.

use super::super::diagnostic::{Loc, Sink};
use crate::limits::{MAX_OUTPUTS, MAX_STEPS, steps_needed};
use crate::model::{Analysis, Model};

/// The steps `model` needs at least, with the step they are counted with, when its
/// mode steps in time (None for static and modal solutions, and for Runge-Kutta,
/// whose steps follow its error estimate). Cheap: no eigenvalue iteration.
pub fn least_steps(model: &Model) -> Option<(f64, f64)> {
    let sol = &model.solution;
    let dt = match (&sol.analysis, sol.dt) {
        (Analysis::Explicit { .. } | Analysis::Implicit(_), Some(dt)) => dt,
        (Analysis::Explicit { .. }, None) => crate::solver::timestep::element_bound(model),
        _ => return None,
    };
    Some((steps_needed(sol.end_time, dt), dt))
}

/// E145 and E146 on `model`; `locs` are the fields of *CONTROL card 1.
pub(super) fn check(model: &Model, locs: &[Loc], sink: &mut Sink) {
    let sol = &model.solution;
    let at = |k: usize| locs.get(k).or(locs.first());
    if let (Some((steps, dt)), Some(loc)) = (least_steps(model), at(1))
        && steps > MAX_STEPS as f64
    {
        let floor = sol.end_time / MAX_STEPS as f64;
        let (loc, how) = if sol.dt.is_some() {
            (loc, "DT from the deck")
        } else {
            (
                at(0).unwrap_or(loc),
                "DT blank: DTFRAC x the smallest element estimate",
            )
        };
        sink.error(
                "E145",
                loc,
                format!(
                    "time step {dt:.4e} ({how}) needs {steps:.4e} steps to TEND = {:.4e}, more than the limit of {MAX_STEPS}: the step floor is TEND / {MAX_STEPS} = {floor:.4e}",
                    sol.end_time
                ),
                format!("a time step of at least {floor:.4e}, or a shorter TEND"),
            );
    }
    if matches!(sol.analysis, Analysis::Static(_) | Analysis::Modal(_)) {
        return;
    }
    let intervals = [
        ("DTPRINT", sol.print_interval, 3),
        ("DTOUT", sol.output_interval, 4),
        ("DTPLOT", sol.plot_interval, 5),
    ];
    for (name, interval, k) in intervals {
        let n = steps_needed(sol.end_time, interval);
        if n > MAX_OUTPUTS as f64
            && let Some(loc) = at(k)
        {
            let least = sol.end_time / MAX_OUTPUTS as f64;
            sink.error(
                "E146",
                loc,
                format!(
                    "{name} = {interval:.4e} asks for {n:.4e} output instants to TEND = {:.4e}, more than the limit of {MAX_OUTPUTS} (and every step lands on one)",
                    sol.end_time
                ),
                format!("{name} of at least {least:.4e}, or a shorter TEND"),
            );
        }
    }
}
