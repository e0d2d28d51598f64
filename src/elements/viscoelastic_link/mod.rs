//! The three-parameter viscoelastic solid (seed 004, eq. (31); kernel
//! `three_parameter`) as an element family on the line of two nodes: deck name
//! "solid3", channels "VL<id>.<name>". A ligament when tension-only.
//!
//! The elongation is r2 = L - L0 (L0 the free length). The junction (Kelvin elongation
//! r1) is the internal state: `evaluate` advances a trial copy of the committed state
//! over `Kinematics::dt`, with r2 taken linear from the committed value to the current
//! one (dt = 0: no advance, the committed junction), and `commit` accepts it. Forces
//! along u from end 1 to end 2, +f u on end 1 and -f u on end 2 (tension pulls the ends
//! together); no moments. Stored energy k1 r1^2 / 2 + f^2 / (2 k2), dissipated power
//! c r1'^2 with c r1' = f - k1 r1.

pub mod three_parameter;

use super::family::{
    Channel, Kinematics, Quantity, Tangent, axial, axial_loads, axial_tangent, channel,
};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use crate::model::{Model, NodeRef, Vec3};
use three_parameter::{ThreeParameterSolid, ThreeParameterState};

/// One link: its points and law.
#[derive(Debug, Clone, Copy)]
pub struct Link {
    id: u32,
    points: [usize; 2],
    solid: ThreeParameterSolid,
    free_length: f64,
}

/// The last evaluation of one link.
#[derive(Debug, Clone, Copy, Default)]
pub struct LinkOut {
    length: f64,
    u: Vec3,
    rate: f64,
    elongation: f64,
    force: f64,
    /// Trial junction state (accepted by `commit`).
    state: ThreeParameterState,
    kelvin_rate: f64,
    energy: f64,
}

const CHANNELS: [Channel; 7] = [
    channel("length", Quantity::Length),
    channel("elongation", Quantity::Length),
    channel("rate", Quantity::Velocity),
    channel("force", Quantity::Force),
    channel("kelvin_elongation", Quantity::Length),
    channel("kelvin_rate", Quantity::Velocity),
    channel("energy", Quantity::Energy),
];

/// The three-parameter solids of a model.
pub type ViscoelasticLinkFamily = KernelFamily<Link>;

impl ViscoelasticLinkFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let links = model
            .elements
            .viscoelastic_links
            .iter()
            .map(|l| Link {
                id: l.id,
                points: [point_of(l.nodes[0]), point_of(l.nodes[1])],
                solid: ThreeParameterSolid {
                    k1: l.k1,
                    k2: l.k2,
                    c: l.c,
                    tension_only: l.tension_only,
                },
                free_length: l.free_length,
            })
            .collect();
        // The junction starts at rest at r1 = 0 (the default state): an elongation at
        // t = 0 is a step applied at t = 0, carried by k2 alone.
        KernelFamily::of(links, ())
    }
}

impl Kernel for Link {
    const KIND: FamilyKind = FamilyKind::ViscoelasticLink;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    type Shared = ();
    type State = ThreeParameterState;
    type Out = LinkOut;
    type Measures = [f64; 0];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points
    }

    /// From the committed junction state; returns the dissipated power.
    fn evaluate(
        &self,
        _: &(),
        k: &Kinematics,
        committed: &ThreeParameterState,
        out: &mut LinkOut,
    ) -> f64 {
        let (length, u, rate) = axial(k, self.points);
        let elongation = length - self.free_length;
        let mut state = *committed;
        let force = self.solid.advance(&mut state, elongation, k.dt);
        *out = LinkOut {
            length,
            u,
            rate,
            elongation,
            force,
            state,
            kelvin_rate: self.solid.kelvin_rate(&state, force),
            energy: self.solid.energy(&state, force),
        };
        self.solid.dissipation(&state, force)
    }

    fn point_loads(o: &LinkOut, p: usize) -> (Vec3, Vec3) {
        axial_loads(o.force, &o.u).at(p)
    }

    fn trial(o: &LinkOut) -> ThreeParameterState {
        o.state
    }

    fn energy(o: &LinkOut) -> f64 {
        o.energy
    }

    fn output(&self, o: &LinkOut, out: &mut [f64]) {
        out.copy_from_slice(&[
            o.length,
            o.elongation,
            o.rate,
            o.force,
            o.state.kelvin,
            o.kelvin_rate,
            o.energy,
        ]);
    }

    fn tangent_into(
        &self,
        shared: &(),
        k: &Kinematics,
        committed: &ThreeParameterState,
        t: &mut Tangent,
    ) {
        let mut o = LinkOut::default();
        self.evaluate(shared, k, committed, &mut o);
        // The force depends on the elongation only (the junction update takes r2
        // linear over the step), so there is no damping term.
        let stiffness = self.solid.stiffness(committed, o.elongation, k.dt);
        let dv = k.vel[self.points[1]] - k.vel[self.points[0]];
        axial_tangent(o.force, stiffness, 0.0, o.length, &o.u, &dv).write_into(t);
    }
}
