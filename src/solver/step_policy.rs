//! How the explicit integration chooses and re-checks its time step, and when it looks
//! for instability: every constant of that policy, in one place.
//!
//! With DT blank the step is the least of two bounds: stability, `dt_fraction` of the
//! critical estimate, re-estimated every `recheck_every` steps on the deformed model
//! (and at once when an element has stiffened by `stiffening_recheck` since the last
//! estimate); and accuracy, the step at which the response's period error is the
//! deck's DTTOL (`accuracy`). A step from the deck is kept as given, and the run stops
//! when it exceeds the estimate. Either way each step is shortened, when needed, to
//! land on the next output instant, breakpoint of a pulse or load curve, or the end.

use super::central_difference::CentralDifference;
use super::timestep::Linearisation;
use crate::model::Model;
use crate::state::Summary;

/// The policy's parameters, every default stated (in the manner of rapier's
/// `IntegrationParameters`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepPolicy {
    /// Steps between re-estimates of the critical step. Default 100.
    pub recheck_every: u64,
    /// Power iterations of each re-estimate (warm-started from the last mode shapes).
    /// Default 30.
    pub recheck_iterations: usize,
    /// Relative tolerance of those iterations. Default 1e-4.
    pub recheck_tolerance: f64,
    /// Stiffening of an element since the last re-estimate beyond which the run
    /// re-estimates at once (`ElementFamily::stiffening`): at 0.9 of the limit a
    /// frequency may grow by 1 / 0.9 before the step is unstable, a stiffness by 1.23;
    /// 1.1 (frequencies up 5 %) keeps a margin. Default 1.1.
    pub stiffening_recheck: f64,
    /// Steps between looks at the families' stiffening. Default 5.
    pub stiffening_every: u64,
    /// A followed step is raised only when the estimate allows this factor more (so it
    /// does not dither); it is lowered at once. Default 1.25.
    pub raise_beyond: f64,
    /// Steps between checks for instability when no output is due. Default 256.
    pub check_every: u64,
    /// Energy created by the integration, as a multiple of the energy supplied to the
    /// model (initial energy plus the magnitudes of external and reaction work), beyond
    /// which the run is declared unstable. It is large on purpose: near its stability
    /// limit a stable central-difference run measures the energy of its highest mode off
    /// by up to 1 / (1 - (omega dt / 2)^2) (about 5 at the default 0.9 of the limit),
    /// while an unstable one grows geometrically past any bound within a few checks.
    /// Default 100.
    pub energy_growth_limit: f64,
    /// The accuracy step grows by at most this factor from one step to the next, so
    /// that a response that changes after a quiet spell is caught within a few steps.
    /// Default 1.25.
    pub accuracy_growth: f64,
    /// The first step's accuracy bound, as a fraction of the critical step: the
    /// accuracy step of the model's highest frequency (2 / dt_critical) at the default
    /// DTTOL is about 0.03 of it. Default 0.03.
    pub accuracy_start: f64,
    /// Energy balance error, as a fraction of the largest kinetic energy of the run,
    /// beyond which the run warns. Default 0.01.
    pub energy_warning: f64,
}

impl Default for StepPolicy {
    fn default() -> Self {
        StepPolicy {
            recheck_every: 100,
            recheck_iterations: 30,
            recheck_tolerance: 1e-4,
            stiffening_recheck: 1.1,
            stiffening_every: 5,
            raise_beyond: 1.25,
            check_every: 256,
            energy_growth_limit: 100.0,
            accuracy_growth: 1.25,
            accuracy_start: 0.03,
            energy_warning: 0.01,
        }
    }
}

/// What set a step of the explicit integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepBound {
    /// The step from the deck.
    Deck,
    /// DTFRAC times the critical estimate.
    Stability,
    /// The accuracy bound of DTTOL.
    Accuracy,
    /// Shortened by more than half to land on an output instant, a curve's
    /// breakpoint or the end time.
    Landing,
}

impl StepBound {
    pub const ALL: [StepBound; 4] = [
        StepBound::Deck,
        StepBound::Stability,
        StepBound::Accuracy,
        StepBound::Landing,
    ];

    /// A word for the run summary.
    pub fn short_name(self) -> &'static str {
        match self {
            StepBound::Deck => "DT",
            StepBound::Stability => "stability",
            StepBound::Accuracy => "accuracy",
            StepBound::Landing => "landing",
        }
    }

    /// As the listing names it.
    pub fn describe(self) -> &'static str {
        match self {
            StepBound::Deck => "the deck's DT",
            StepBound::Stability => "stability (DTFRAC x critical step)",
            StepBound::Accuracy => "accuracy (DTTOL)",
            StepBound::Landing => "landing on an output instant, curve point or the end",
        }
    }
}

/// The steps one bound set: how many, when, and how long.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BoundUse {
    pub steps: u64,
    /// Start times of the first and the last of them.
    pub first: f64,
    pub last: f64,
    pub smallest: f64,
    pub largest: f64,
}

/// What the step control did over a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepControl {
    /// Times the stability step was changed by a re-estimate (DT blank only).
    pub changes: u32,
    /// The smallest and largest step taken.
    pub smallest: f64,
    pub largest: f64,
    /// The steps each bound set, in the order of `StepBound::ALL` (all zero for a
    /// mode without step control).
    pub bounds: [BoundUse; 4],
}

impl StepControl {
    pub fn fixed(dt: f64) -> Self {
        StepControl {
            changes: 0,
            smallest: dt,
            largest: dt,
            bounds: [BoundUse::default(); 4],
        }
    }

    /// A step of `dt` from time `t`, set by `bound`.
    pub fn record(&mut self, bound: StepBound, t: f64, dt: f64) {
        let u = &mut self.bounds[bound as usize];
        if u.steps == 0 {
            *u = BoundUse {
                steps: 0,
                first: t,
                last: t,
                smallest: dt,
                largest: dt,
            };
        }
        u.steps += 1;
        u.last = t;
        u.smallest = u.smallest.min(dt);
        u.largest = u.largest.max(dt);
        self.smallest = self.smallest.min(dt);
        self.largest = self.largest.max(dt);
    }

    /// Whether a step control recorded its steps (the explicit integration).
    pub fn recorded(&self) -> bool {
        self.bounds.iter().any(|b| b.steps > 0)
    }
}

impl StepPolicy {
    /// Whether the step is re-estimated before step `step`: every `recheck_every`
    /// steps (at step 0 too: a step from the deck above the estimate never starts), and
    /// when the families have stiffened past `stiffening_recheck`.
    pub fn recheck_due(&self, cd: &CentralDifference) -> bool {
        cd.step.is_multiple_of(self.recheck_every)
            || (cd.step.is_multiple_of(self.stiffening_every)
                && cd.stiffening() > self.stiffening_recheck)
    }

    /// Re-estimates the critical step on the current geometry. With DT blank the step
    /// follows `dt_fraction` of the estimate (lowered at once, raised only past
    /// `raise_beyond`); a step from the deck that exceeds the estimate stops the run
    /// (the message says so).
    pub fn recheck(
        &self,
        cd: &mut CentralDifference,
        lin: &mut Linearisation,
        model: &Model,
        summary: &Summary,
        control: &mut StepControl,
        stable: &mut f64,
    ) -> Option<String> {
        lin.update(&cd.rot, &cd.x, &cd.asm.points.pos);
        lin.update_families(cd.families(), &cd.kinematics(cd.time(), 0.0));
        cd.mark_stiffness();
        let limit = lin
            .estimate(self.recheck_iterations, self.recheck_tolerance)
            .dt;
        if summary.time_step.from_deck {
            if *stable > limit {
                return Some(format!(
                    "run stopped at t = {:.6e}: the time step {:.4e} from the deck exceeds the critical step \
                     {limit:.4e} of the model in its current configuration ({:.4e} at t = 0); reduce DT, or \
                     leave it blank so that hsm follows the estimate",
                    cd.time(),
                    *stable,
                    summary.time_step.system
                ));
            }
            return None;
        }
        if !limit.is_finite() {
            // Nothing limits the step (no element is deformable): keep it.
            return None;
        }
        let wanted = model.solution.dt_fraction * limit;
        if wanted < *stable || wanted > self.raise_beyond * *stable {
            *stable = wanted;
            control.changes += 1;
        }
        None
    }

    /// A message when the run has gone unstable: non-finite values, or energy created
    /// beyond `energy_growth_limit` times the largest energy supplied so far. Nothing is
    /// formatted (or allocated) unless the run has failed.
    pub fn instability(
        &self,
        cd: &CentralDifference,
        summary: &Summary,
        largest: &mut f64,
    ) -> Option<String> {
        let t = cd.time();
        let model = cd.model();
        let describe = |what: String| {
            let est = &summary.time_step;
            let spring = cd
                .most_strained_spring()
                .map(|i| format!("; most strained spring {}", model.springs[i].id))
                .unwrap_or_default();
            format!(
                "run unstable at t = {t:.6e}: {what}{spring}; time step {:.4e} (critical estimate at t = 0 {:.4e}, \
                 smallest element estimate {:.4e}). Reduce the time step or check the element stiffnesses.",
                cd.dt, est.system, est.element
            )
        };
        if let Some(b) = cd.first_non_finite_body() {
            return Some(describe(format!(
                "body (primary node) {} has a non-finite position or velocity",
                model.bodies[b].id
            )));
        }
        let e = cd.energies();
        let initial = e.kinetic + e.internal + e.damping
            - e.external_work
            - e.reaction_work
            - e.balance_error;
        *largest = largest.max(initial.abs() + e.external_work.abs() + e.reaction_work.abs());
        if !e.balance_error.is_finite()
            || (*largest > 0.0 && e.balance_error > self.energy_growth_limit * *largest)
        {
            let b = (0..cd.v.len())
                .max_by(|&i, &j| cd.v[i].norm().total_cmp(&cd.v[j].norm()))
                .unwrap_or(0);
            return Some(describe(format!(
                "the integration created energy {:.4e}, more than {} x the energy supplied {:.4e}; \
                 fastest body {}",
                e.balance_error, self.energy_growth_limit, *largest, model.bodies[b].id
            )));
        }
        None
    }
}
