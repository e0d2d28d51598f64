//! The curve-fit intervertebral disc (seed 000) as an element: the law of `disc_law`
//! (one response and one damper per degree of freedom, independent, summed) on the
//! relative motion q = [t; psi] of the upper vertebra's geometric centre (node 2) in the
//! disc's frame, fixed to the lower vertebra (node 1) (`relative_motion`). Degree of
//! freedom d carries g_d = Y_d(q_d) + c_d dq_d/dt; the loads are those of
//! `RelativeMotion::loads`, so the elastic part derives from W = sum_d int_0^q_d Y_d and
//! the dampers dissipate sum_d c_d (dq_d/dt)^2.
//!
//! Output channels (disc axes, in the order of `DISC_DOF_NAMES`): the six relative
//! displacements shear_x, shear_y, axial (m) and rotations lateral_flexion, flexion,
//! axial_rotation (rad); the generalised loads Y + c dq/dt of each (shear_x_force,
//! shear_y_force, axial_force: tension positive; lateral_flexion_moment,
//! flexion_moment, axial_rotation_moment: resisting positive rotation); the elastic
//! energy.

pub mod law;

use super::family::{Channel, EndLoads, Kinematics, Quantity, Tangent, channel};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use super::relative_motion::{Reference, RelativeMotion};
use crate::model::{Model, NodeRef, Vec3};
use law::DiscLaw;
use nalgebra::{Matrix6, Vector6};

/// One disc as the loop reads it.
#[derive(Debug, Clone, PartialEq)]
pub struct DiscElement {
    id: u32,
    points: [usize; 2],
    reference: Reference,
    law: DiscLaw,
}

/// One element's results of the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DiscOut {
    loads: EndLoads,
    q: Vector6<f64>,
    g: Vector6<f64>,
    energy: f64,
    /// dY/dX of each degree of freedom at the last evaluation (the measures of
    /// `stiffening`, whose reference at t = 0 is the slopes at zero displacement).
    slopes: [f64; 6],
}

/// The discs of a model.
pub type DiscFamily = KernelFamily<DiscElement>;

const CHANNELS: [Channel; 13] = [
    channel("shear_x", Quantity::Length),
    channel("shear_y", Quantity::Length),
    channel("axial", Quantity::Length),
    channel("lateral_flexion", Quantity::Angle),
    channel("flexion", Quantity::Angle),
    channel("axial_rotation", Quantity::Angle),
    channel("shear_x_force", Quantity::Force),
    channel("shear_y_force", Quantity::Force),
    channel("axial_force", Quantity::Force),
    channel("lateral_flexion_moment", Quantity::Moment),
    channel("flexion_moment", Quantity::Moment),
    channel("axial_rotation_moment", Quantity::Moment),
    channel("energy", Quantity::Energy),
];

impl DiscFamily {
    /// The model's discs; `point_of` gives a node's point index.
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let elements: Vec<DiscElement> = model
            .elements
            .discs
            .iter()
            .map(|d| DiscElement {
                id: d.id,
                points: d.nodes.map(point_of),
                reference: Reference::new(
                    d.frame,
                    model.initial_position(d.nodes[0]),
                    model.initial_position(d.nodes[1]),
                ),
                law: DiscLaw::of(&d.dofs),
            })
            .collect();
        let reference_slopes = elements
            .iter()
            .map(|e| {
                let mut s = [0.0; 6];
                for (d, law) in e.law.dofs.iter().enumerate() {
                    s[d] = law.elastic.eval(&model.curves, 0.0).1;
                }
                s
            })
            .collect();
        KernelFamily::of(elements, ()).with_reference(reference_slopes)
    }
}

impl DiscElement {
    fn motion(&self, k: &Kinematics) -> RelativeMotion {
        RelativeMotion::of_points(&self.reference, k, self.points)
    }
}

impl Kernel for DiscElement {
    const KIND: FamilyKind = FamilyKind::Disc;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    type Shared = ();
    type State = ();
    type Out = DiscOut;
    type Measures = [f64; 6];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points
    }

    fn evaluate(&self, _: &(), k: &Kinematics, _: &(), o: &mut DiscOut) -> f64 {
        let rm = self.motion(k);
        let mut g = Vector6::zeros();
        let (mut energy, mut power) = (0.0, 0.0);
        let mut slopes = [0.0; 6];
        for (d, law) in self.law.dofs.iter().enumerate() {
            let (y, slope, w) = law.elastic.eval(k.curves, rm.q[d]);
            slopes[d] = slope;
            let viscous = law.damping * rm.rate[d];
            g[d] = y + viscous;
            energy += w;
            power += viscous * rm.rate[d];
        }
        *o = DiscOut {
            loads: rm.loads(&g),
            q: rm.q,
            g,
            energy,
            slopes,
        };
        power
    }

    fn point_loads(o: &DiscOut, p: usize) -> (Vec3, Vec3) {
        o.loads.at(p)
    }

    fn trial(_: &DiscOut) {}

    fn energy(o: &DiscOut) -> f64 {
        o.energy
    }

    fn measures(&self, o: &DiscOut) -> [f64; 6] {
        o.slopes
    }

    fn output(&self, o: &DiscOut, out: &mut [f64]) {
        out[..6].copy_from_slice(o.q.as_slice());
        out[6..12].copy_from_slice(o.g.as_slice());
        out[12] = o.energy;
    }

    fn tangent_into(&self, _: &(), k: &Kinematics, _: &(), t: &mut Tangent) {
        let rm = self.motion(k);
        let q: [f64; 6] = rm.q.into();
        let rate: [f64; 6] = rm.rate.into();
        let g = Vector6::from(self.law.forces(k.curves, &q, &rate));
        let (stiffness, damping) = self.law.tangent(k.curves, &q);
        rm.tangent(
            &Matrix6::from_diagonal(&Vector6::from(stiffness)),
            &Matrix6::from_diagonal(&Vector6::from(damping)),
            &g,
        )
        .write_into(t);
    }
}
