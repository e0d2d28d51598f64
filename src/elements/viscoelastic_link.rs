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

use super::family::{
    Channel, ElementFamily, Kinematics, Quantity, Tangent, axial, axial_loads, axial_tangent,
    channel, element_list, for_each_element,
};
use super::three_parameter::{ThreeParameterSolid, ThreeParameterState};
use crate::model::{Model, NodeRef, Vec3};

/// One link: its points and law.
#[derive(Debug, Clone, Copy)]
struct Link {
    id: u32,
    points: [usize; 2],
    solid: ThreeParameterSolid,
    free_length: f64,
}

/// The last evaluation of one link.
#[derive(Debug, Clone, Copy, Default)]
struct LinkOut {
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

pub struct ViscoelasticLinkFamily {
    links: Vec<Link>,
    committed: Vec<ThreeParameterState>,
    out: Vec<LinkOut>,
    energy: f64,
}

impl ViscoelasticLinkFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let links: Vec<Link> = model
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
        let n = links.len();
        ViscoelasticLinkFamily {
            links,
            // The junction starts at rest at r1 = 0: an elongation at t = 0 is a step
            // applied at t = 0, carried by k2 alone.
            committed: vec![ThreeParameterState::default(); n],
            out: vec![LinkOut::default(); n],
            energy: 0.0,
        }
    }
}

/// One link's evaluation from its committed state; returns its dissipated power.
fn evaluate_link(
    k: &Kinematics,
    link: &Link,
    committed: &ThreeParameterState,
    out: &mut LinkOut,
) -> f64 {
    let (length, u, rate) = axial(k, link.points);
    let elongation = length - link.free_length;
    let mut state = *committed;
    let force = link.solid.advance(&mut state, elongation, k.dt);
    *out = LinkOut {
        length,
        u,
        rate,
        elongation,
        force,
        state,
        kelvin_rate: link.solid.kelvin_rate(&state, force),
        energy: link.solid.energy(&state, force),
    };
    link.solid.dissipation(&state, force)
}

impl ElementFamily for ViscoelasticLinkFamily {
    element_list!("solid3", "VL", links);

    fn evaluate(&mut self, k: &Kinematics) -> f64 {
        let committed = &self.committed;
        let power = for_each_element(k.parallel, &self.links, &mut self.out, |i, link, out| {
            evaluate_link(k, link, &committed[i], out)
        });
        // Energy in element order on this thread (the same bits serial or parallel).
        self.energy = self.out.iter().map(|o| o.energy).sum();
        power
    }

    fn point_loads(&self, i: usize, p: usize) -> (Vec3, Vec3) {
        let o = &self.out[i];
        axial_loads(o.force, &o.u).at(p)
    }

    fn commit(&mut self) {
        for (c, o) in self.committed.iter_mut().zip(&self.out) {
            *c = o.state;
        }
    }

    fn energy(&self) -> f64 {
        self.energy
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
            o.force,
            o.state.kelvin,
            o.kelvin_rate,
            o.energy,
        ]);
    }

    fn tangent_into(&self, i: usize, k: &Kinematics, t: &mut Tangent) {
        let link = &self.links[i];
        let mut o = LinkOut::default();
        evaluate_link(k, link, &self.committed[i], &mut o);
        // The force depends on the elongation only (the junction update takes r2
        // linear over the step), so there is no damping term.
        let stiffness = link.solid.stiffness(&self.committed[i], o.elongation, k.dt);
        let dv = k.vel[link.points[1]] - k.vel[link.points[0]];
        axial_tangent(o.force, stiffness, 0.0, o.length, &o.u, &dv).write_into(t);
    }
}
