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
    Channel, ElementFamily, Kinematics, Quantity, Tangent, axial, axial_loads, axial_tangent,
    channel, element_list, for_each_element,
};
use crate::model::{Curve, Model, NodeRef, TimeFunction, Vec3};

#[derive(Debug, Clone, Copy)]
struct Element {
    id: u32,
    points: [usize; 2],
    stiffness: f64,
    damping: f64,
    stroke: Option<TimeFunction>,
    free_length: f64,
}

impl Element {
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
struct Committed {
    prescribed: f64,
    force: f64,
    work: f64,
}

/// The last evaluation of one leg.
#[derive(Debug, Clone, Copy, Default)]
struct LegOut {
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

pub struct ActuatorFamily {
    elements: Vec<Element>,
    committed: Vec<Committed>,
    out: Vec<LegOut>,
    energy: f64,
}

impl ActuatorFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let elements: Vec<Element> = model
            .elements
            .actuators
            .iter()
            .map(|a| Element {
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
        let n = elements.len();
        ActuatorFamily {
            elements,
            committed,
            out: vec![LegOut::default(); n],
            energy: 0.0,
        }
    }
}

/// One leg's evaluation; returns its dissipated power.
fn evaluate_leg(k: &Kinematics, a: &Element, committed: &Committed, out: &mut LegOut) -> f64 {
    let (length, u, rate) = axial(k, a.points);
    let (prescribed, prescribed_rate) = a.prescribed(k.curves, k.time);
    let (error, slip) = (length - prescribed, rate - prescribed_rate);
    let force = a.stiffness * error + a.damping * slip;
    let work =
        committed.work - 0.5 * (committed.force + force) * (prescribed - committed.prescribed);
    *out = LegOut {
        length,
        u,
        rate,
        prescribed,
        prescribed_rate,
        force,
        energy: 0.5 * a.stiffness * error * error,
        trial: Committed {
            prescribed,
            force,
            work,
        },
    };
    a.damping * slip * slip
}

impl ElementFamily for ActuatorFamily {
    element_list!("actuator", "AC", elements);

    fn evaluate(&mut self, k: &Kinematics) -> f64 {
        let committed = &self.committed;
        let power = for_each_element(k.parallel, &self.elements, &mut self.out, |i, a, out| {
            evaluate_leg(k, a, &committed[i], out)
        });
        self.energy = self.out.iter().map(|o| o.energy).sum();
        power
    }

    fn point_loads(&self, i: usize, p: usize) -> (Vec3, Vec3) {
        let o = &self.out[i];
        axial_loads(o.force, &o.u).at(p)
    }

    fn commit(&mut self) {
        for (c, o) in self.committed.iter_mut().zip(&self.out) {
            *c = o.trial;
        }
    }

    fn energy(&self) -> f64 {
        self.energy
    }

    fn actuator_work(&self) -> f64 {
        self.out.iter().map(|o| o.trial.work).sum()
    }

    fn channels(&self) -> &'static [Channel] {
        &CHANNELS
    }

    fn output(&self, i: usize, out: &mut [f64]) {
        let o = &self.out[i];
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

    fn tangent_into(&self, i: usize, k: &Kinematics, t: &mut Tangent) {
        let a = &self.elements[i];
        let mut o = LegOut::default();
        evaluate_leg(k, a, &self.committed[i], &mut o);
        let dv = k.vel[a.points[1]] - k.vel[a.points[0]];
        axial_tangent(o.force, a.stiffness, a.damping, o.length, &o.u, &dv).write_into(t);
    }
}
