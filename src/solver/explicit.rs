//! The explicit time integration as an `Integrator`: central difference
//! (`CentralDifference`) with the step policy (`StepPolicy`: the critical step
//! re-estimated on the deformed model, followed with DT blank, a step from the deck
//! checked), optionally from the static equilibrium under gravity at t = 0.

use super::central_difference::CentralDifference;
use super::driver::{Failure, Integrator};
use super::evaluator::Evaluator;
use super::report::{Reported, Reporter};
use super::statics::{Configuration, equilibrium_by_steps};
use super::step_policy::{StepControl, StepPolicy};
use super::timestep::Linearisation;
use crate::model::{Model, StaticRequest, Vec3};
use crate::state::{State, Summary};

pub struct Explicit<'m> {
    model: &'m Model,
    summary: Summary,
    cd: CentralDifference<'m>,
    policy: StepPolicy,
    /// The linearisation for re-estimates, warmed on the initial configuration so that
    /// the few iterations of each re-estimate start from converged mode shapes.
    lin: Linearisation,
    control: StepControl,
    reported_changes: u32,
    change: Option<(f64, f64)>,
    largest_energy: f64,
    equilibrium: Option<StaticRequest>,
    /// The state of an initial equilibrium that failed (reported instead of the run's).
    unsettled: Option<(Evaluator<'m>, Reporter)>,
}

impl<'m> Explicit<'m> {
    pub fn new(model: &'m Model, summary: Summary, equilibrium: Option<StaticRequest>) -> Self {
        let cd = CentralDifference::new(model, summary.time_step.used);
        let mut lin = Linearisation::new(model);
        lin.estimate(500, 1e-10);
        Explicit {
            model,
            control: StepControl::fixed(cd.dt),
            cd,
            summary,
            policy: StepPolicy::default(),
            lin,
            reported_changes: 0,
            change: None,
            largest_energy: 0.0,
            equilibrium,
            unsettled: None,
        }
    }
}

impl Integrator for Explicit<'_> {
    fn new_state(&self) -> State {
        self.cd.new_state()
    }

    /// Settles the model under gravity and the loads at t = 0, the prescribed degrees
    /// of freedom held, and starts the integration from there.
    fn start(&mut self) -> Result<(), Failure> {
        let Some(request) = self.equilibrium else {
            return Ok(());
        };
        let mut config = Configuration::initial(self.model);
        let (mut ev, start) = Evaluator::start(self.model, self.summary.time_step.used);
        if let Err(e) = equilibrium_by_steps(&mut ev, &mut config, &request) {
            self.unsettled = Some((ev, Reporter::new(self.model, start.energy0)));
            return Err(Failure::NoSolution(format!("initial equilibrium: {e}")));
        }
        self.cd
            .start_from_configuration(&config.displacement, &config.rotation);
        Ok(())
    }

    fn time(&self) -> f64 {
        self.cd.time()
    }

    fn finished(&self) -> bool {
        self.cd.time() >= self.model.solution.end_time - 1e-9 * self.cd.dt
    }

    fn due_tolerance(&self) -> f64 {
        1e-9 * self.cd.dt
    }

    fn check(&mut self, due: bool) -> Option<String> {
        if !(due || self.cd.step.is_multiple_of(self.policy.check_every)) {
            return None;
        }
        self.policy
            .instability(&self.cd, &self.summary, &mut self.largest_energy)
    }

    fn advance(&mut self, _until: f64) -> Result<(), Failure> {
        if self.policy.recheck_due(&self.cd) {
            let stop = self.policy.recheck(
                &mut self.cd,
                &mut self.lin,
                self.model,
                &self.summary,
                &mut self.control,
            );
            if let Some(message) = stop {
                return Err(Failure::Unstable(message));
            }
            if self.control.changes > self.reported_changes {
                self.reported_changes = self.control.changes;
                self.change = Some((self.cd.time(), self.cd.dt));
            }
        }
        // Land on the end time exactly.
        let (t, end) = (self.cd.time(), self.model.solution.end_time);
        if t + self.cd.dt > end {
            self.cd.set_dt(end - t);
        }
        self.cd.step();
        Ok(())
    }

    fn fill_state(&mut self, state: &mut State) {
        match &mut self.unsettled {
            // The configuration the equilibrium stopped at, at rest.
            Some((ev, reporter)) => {
                let rest = vec![Vec3::zeros(); self.model.bodies.len()];
                let reported = Reported {
                    step: 0,
                    time: 0.0,
                    acceleration: &rest,
                    alpha: &rest,
                    work: [0.0; 3],
                };
                reporter.fill(&ev.asm, &ev.pose, &reported, state);
            }
            None => self.cd.fill_state(state),
        }
    }

    fn step_change(&mut self) -> Option<(f64, f64)> {
        self.change.take()
    }

    fn progress(&self) -> (u64, u64) {
        (self.cd.step, self.summary.steps.max(self.cd.step))
    }

    fn report(&self) -> (StepControl, String) {
        (self.control, String::new())
    }
}
