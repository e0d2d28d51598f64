//! Actuated legs: deck name "actuator", channels "AC<id>.<name>". A leg joins two nodes
//! along their line; its rest length follows the prescribed L(t) = L0 + s(t) (s the
//! stroke, a `TimeFunction`), enforced by an axial penalty spring-damper:
//!   T = k (L - L(t)) + c (L' - L'(t))   (tension positive, +T u on end 1, -T u on end 2).
//! So the leg's length follows L(t) within T / k. Energy stored k (L - L(t))^2 / 2,
//! dissipated c (L' - L'(t))^2. The stroke's drive does the work W = -integral T L'(t) dt
//! on the model (a leg that lengthens against compression does positive work); it is
//! the `work` channel and the family's `actuator_work`, accumulated per step by the
//! trapezoid of T over the change of L(t) (exact in the balance of a linear leg driven
//! at constant speed). A passive leg (no stroke) keeps L0.

use super::family::{
    Channel, Kinematics, Quantity, Tangent, axial, axial_loads, axial_tangent, channel,
};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use crate::model::{Curve, Model, NodeRef, TimeFunction, Vec3};

/// One leg as the loop reads it.
#[derive(Debug, Clone, Copy)]
pub struct Leg {
    id: u32,
    points: [usize; 2],
    stiffness: f64,
    damping: f64,
    stroke: Option<TimeFunction>,
    free_length: f64,
}

impl Leg {
    /// The prescribed length L(t) and its rate.
    fn prescribed(&self, curves: &[Curve], t: f64) -> (f64, f64) {
        match self.stroke {
            None => (self.free_length, 0.0),
            Some(f) => {
                let x = f.time_start + t / f.time_scale;
                (
                    self.free_length + f.eval(curves, t),
                    f.value_scale * curves[f.curve].slope(x) / f.time_scale,
                )
            }
        }
    }
}

/// What is committed per leg: the prescribed length, the force and the work so far.
#[derive(Debug, Clone, Copy, Default)]
pub struct Committed {
    prescribed: f64,
    force: f64,
    work: f64,
}

/// The last evaluation of one leg.
#[derive(Debug, Clone, Copy, Default)]
pub struct LegOut {
    length: f64,
    u: Vec3,
    rate: f64,
    prescribed: f64,
    prescribed_rate: f64,
    force: f64,
    energy: f64,
    /// Trial commit (accepted by `commit`).
    trial: Committed,
}

const CHANNELS: [Channel; 8] = [
    channel("length", Quantity::Length),
    channel("prescribed_length", Quantity::Length),
    channel("length_error", Quantity::Length),
    channel("rate", Quantity::Velocity),
    channel("prescribed_rate", Quantity::Velocity),
    channel("force", Quantity::Force),
    channel("work", Quantity::Energy),
    channel("energy", Quantity::Energy),
];

/// The actuated legs of a model.
pub type ActuatorFamily = KernelFamily<Leg>;

impl ActuatorFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let elements: Vec<Leg> = model
            .elements
            .actuators
            .iter()
            .map(|a| Leg {
                id: a.id,
                points: [point_of(a.nodes[0]), point_of(a.nodes[1])],
                stiffness: a.stiffness,
                damping: a.damping,
                stroke: a.stroke,
                free_length: a.free_length,
            })
            .collect();
        // Committed at t = 0: the prescribed length there, no force, no work yet.
        let committed = elements
            .iter()
            .map(|e| Committed {
                prescribed: e.prescribed(&model.curves, 0.0).0,
                ..Committed::default()
            })
            .collect();
        KernelFamily::of(elements, ()).with_states(committed)
    }
}

impl Kernel for Leg {
    const KIND: FamilyKind = FamilyKind::Actuator;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    const ACTUATED: bool = true;
    type Shared = ();
    type State = Committed;
    type Out = LegOut;
    type Measures = [f64; 0];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points
    }

    /// From the committed state; returns the dissipated power.
    fn evaluate(&self, _: &(), k: &Kinematics, committed: &Committed, out: &mut LegOut) -> f64 {
        let (length, u, rate) = axial(k, self.points);
        let (prescribed, prescribed_rate) = self.prescribed(k.curves, k.time);
        let (error, slip) = (length - prescribed, rate - prescribed_rate);
        let force = self.stiffness * error + self.damping * slip;
        let work =
            committed.work - 0.5 * (committed.force + force) * (prescribed - committed.prescribed);
        *out = LegOut {
            length,
            u,
            rate,
            prescribed,
            prescribed_rate,
            force,
            energy: 0.5 * self.stiffness * error * error,
            trial: Committed {
                prescribed,
                force,
                work,
            },
        };
        self.damping * slip * slip
    }

    fn point_loads(o: &LegOut, p: usize) -> (Vec3, Vec3) {
        axial_loads(o.force, &o.u).at(p)
    }

    fn trial(o: &LegOut) -> Committed {
        o.trial
    }

    fn energy(o: &LegOut) -> f64 {
        o.energy
    }

    fn actuator_work(o: &LegOut) -> f64 {
        o.trial.work
    }

    fn output(&self, o: &LegOut, out: &mut [f64]) {
        out.copy_from_slice(&[
            o.length,
            o.prescribed,
            o.length - o.prescribed,
            o.rate,
            o.prescribed_rate,
            o.force,
            o.trial.work,
            o.energy,
        ]);
    }

    fn tangent_into(&self, shared: &(), k: &Kinematics, committed: &Committed, t: &mut Tangent) {
        let mut o = LegOut::default();
        self.evaluate(shared, k, committed, &mut o);
        let dv = k.vel[self.points[1]] - k.vel[self.points[0]];
        axial_tangent(o.force, self.stiffness, self.damping, o.length, &o.u, &dv).write_into(t);
    }
}
