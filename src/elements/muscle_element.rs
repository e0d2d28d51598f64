//! Enderle's linear muscle (seed 001, eqs. (3)-(4); kernel `muscle`) as an element
//! family on the line of two nodes: deck name "muscle", channels "MU<id>.<name>".
//!
//! The elongation is e = L - L0 (L0 the rest length), its rate e' = u . (v2 - v1). The
//! internal state (node x2, series elongation s) is advanced like the three-parameter
//! solid's: `evaluate` advances a trial copy of the committed state over
//! `Kinematics::dt` with e, e' and the active tension F(t) taken linear from their
//! committed values (dt = 0: the committed node), and `commit` accepts it. Tension T
//! acts as +T u on end 1 and -T u on end 2; the muscle never pushes. F = 0 (no active
//! function): a passive viscoelastic ligament.
//!
//! Energy: stored K_SE s^2 / 2 + K_LT x2^2 / 2; dissipated B1 x2'^2 + B2 s'^2 (what
//! `evaluate` returns). The generator's work on the system, W_F = integral F x2' dt
//! (trapezoid of F over each step's change of x2), is the `active_work` channel and the
//! family's `actuator_work`, which the solver's balance counts as external work.

use super::family::{
    Channel, ElementFamily, Kinematics, Quantity, Tangent, axial, axial_loads, axial_tangent,
    channel, element_list, for_each_element,
};
use super::muscle::{LinearMuscle, MuscleState, MuscleUpdate};
use crate::model::{Curve, Model, NodeRef, TimeFunction, Vec3};

#[derive(Debug, Clone, Copy)]
struct Element {
    id: u32,
    points: [usize; 2],
    law: LinearMuscle,
    active: Option<TimeFunction>,
    free_length: f64,
}

impl Element {
    fn active(&self, curves: &[Curve], t: f64) -> f64 {
        self.active.map_or(0.0, |f| f.eval(curves, t))
    }
}

/// What is committed per muscle: the kernel's state and the generator's work so far.
#[derive(Debug, Clone, Copy, Default)]
struct Committed {
    state: MuscleState,
    active_work: f64,
}

/// The last evaluation of one muscle.
#[derive(Debug, Clone, Copy, Default)]
struct MuscleOut {
    length: f64,
    u: Vec3,
    rate: f64,
    elongation: f64,
    update: MuscleUpdate,
    /// Trial state and work (accepted by `commit`).
    trial: Committed,
    energy: f64,
}

const CHANNELS: [Channel; 10] = [
    channel("length", Quantity::Length),
    channel("elongation", Quantity::Length),
    channel("rate", Quantity::Velocity),
    channel("force", Quantity::Force),
    channel("active_tension", Quantity::Force),
    channel("node", Quantity::Length),
    channel("node_rate", Quantity::Velocity),
    channel("series_elongation", Quantity::Length),
    channel("energy", Quantity::Energy),
    channel("active_work", Quantity::Energy),
];

pub struct MuscleFamily {
    elements: Vec<Element>,
    committed: Vec<Committed>,
    out: Vec<MuscleOut>,
    energy: f64,
}

impl MuscleFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let elements: Vec<Element> = model
            .elements
            .muscles
            .iter()
            .map(|m| Element {
                id: m.id,
                points: [point_of(m.nodes[0]), point_of(m.nodes[1])],
                law: LinearMuscle {
                    k_se: m.k_se,
                    k_lt: m.k_lt,
                    b1: m.b1,
                    b2: m.b2,
                },
                active: m.active,
                free_length: m.free_length,
            })
            .collect();
        let n = elements.len();
        MuscleFamily {
            elements,
            // At rest at t = 0: node, series element and generator work zero.
            committed: vec![Committed::default(); n],
            out: vec![MuscleOut::default(); n],
            energy: 0.0,
        }
    }
}

/// One muscle's evaluation from its committed state; returns its dissipated power.
fn evaluate_muscle(k: &Kinematics, m: &Element, committed: &Committed, out: &mut MuscleOut) -> f64 {
    let (length, u, rate) = axial(k, m.points);
    let elongation = length - m.free_length;
    let active = m.active(k.curves, k.time);
    let s0 = &committed.state;
    let (state, update) = m.law.update(s0, elongation, rate, active, k.dt);
    // Trapezoid of F over the step's change of x2 (zero when dt = 0: x2 is unchanged).
    let active_work = committed.active_work + 0.5 * (s0.active + active) * (state.node - s0.node);
    *out = MuscleOut {
        length,
        u,
        rate,
        elongation,
        update,
        trial: Committed { state, active_work },
        energy: m.law.energy(&state),
    };
    m.law.dissipation(&update)
}

impl ElementFamily for MuscleFamily {
    element_list!("muscle", "MU", elements);

    fn evaluate(&mut self, k: &Kinematics) -> f64 {
        let committed = &self.committed;
        let power = for_each_element(k.parallel, &self.elements, &mut self.out, |i, m, out| {
            evaluate_muscle(k, m, &committed[i], out)
        });
        self.energy = self.out.iter().map(|o| o.energy).sum();
        power
    }

    fn point_loads(&self, i: usize, p: usize) -> (Vec3, Vec3) {
        let o = &self.out[i];
        axial_loads(o.update.tension, &o.u).at(p)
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
        self.out.iter().map(|o| o.trial.active_work).sum()
    }

    fn channels(&self) -> &'static [Channel] {
        &CHANNELS
    }

    fn output(&self, i: usize, out: &mut [f64]) {
        let o = &self.out[i];
        out.copy_from_slice(&[
            o.length,
            o.elongation,
            o.rate,
            o.update.tension,
            o.trial.state.active,
            o.trial.state.node,
            o.update.node_rate,
            o.trial.state.series,
            o.energy,
            o.trial.active_work,
        ]);
    }

    fn tangent_into(&self, i: usize, k: &Kinematics, t: &mut Tangent) {
        let m = &self.elements[i];
        let mut o = MuscleOut::default();
        evaluate_muscle(k, m, &self.committed[i], &mut o);
        let (stiffness, damping) = if o.update.slack {
            (0.0, 0.0)
        } else {
            m.law.tangent(k.dt)
        };
        let dv = k.vel[m.points[1]] - k.vel[m.points[0]];
        axial_tangent(o.update.tension, stiffness, damping, o.length, &o.u, &dv).write_into(t);
    }
}
