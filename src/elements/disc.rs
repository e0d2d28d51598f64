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

use super::disc_law::DiscLaw;
use super::family::{
    Channel, ElementFamily, EndLoads, Kinematics, Quantity, Tangent, channel, element_list,
    for_each_element, stiffening_ratio,
};
use super::relative_motion::{Reference, RelativeMotion};
use crate::model::{Model, NodeRef, Vec3};
use nalgebra::{Matrix6, Vector6};

#[derive(Debug, Clone, PartialEq)]
struct Element {
    id: u32,
    points: [usize; 2],
    reference: Reference,
    law: DiscLaw,
}

/// One element's results of the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Out {
    loads: EndLoads,
    q: Vector6<f64>,
    g: Vector6<f64>,
    energy: f64,
    /// dY/dX of each degree of freedom at the last evaluation.
    slopes: [f64; 6],
}

#[derive(Debug, Clone, PartialEq)]
pub struct DiscFamily {
    elements: Vec<Element>,
    outs: Vec<Out>,
    /// Slopes of each element's degrees of freedom when the critical step was last
    /// estimated (`mark_stiffness`; at t = 0 those at zero displacement).
    reference_slopes: Vec<[f64; 6]>,
}

static CHANNELS: [Channel; 13] = [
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
        let elements: Vec<Element> = model
            .elements
            .discs
            .iter()
            .map(|d| Element {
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
        DiscFamily {
            outs: vec![Out::default(); elements.len()],
            elements,
            reference_slopes,
        }
    }

    fn motion(e: &Element, k: &Kinematics) -> RelativeMotion {
        RelativeMotion::of_points(&e.reference, k, e.points)
    }
}

impl ElementFamily for DiscFamily {
    element_list!("disc", "DS", elements);

    fn evaluate(&mut self, k: &Kinematics) -> f64 {
        let curves = k.curves;
        for_each_element(k.parallel, &self.elements, &mut self.outs, |_, e, o| {
            let rm = Self::motion(e, k);
            let mut g = Vector6::zeros();
            let (mut energy, mut power) = (0.0, 0.0);
            let mut slopes = [0.0; 6];
            for (d, law) in e.law.dofs.iter().enumerate() {
                let (y, slope, w) = law.elastic.eval(curves, rm.q[d]);
                slopes[d] = slope;
                let viscous = law.damping * rm.rate[d];
                g[d] = y + viscous;
                energy += w;
                power += viscous * rm.rate[d];
            }
            *o = Out {
                loads: rm.loads(&g),
                q: rm.q,
                g,
                energy,
                slopes,
            };
            power
        })
    }

    fn point_loads(&self, i: usize, p: usize) -> (Vec3, Vec3) {
        self.outs[i].loads.at(p)
    }

    fn energy(&self) -> f64 {
        self.outs.iter().map(|o| o.energy).sum()
    }

    fn stiffening(&self) -> f64 {
        let mut ratio: f64 = 1.0;
        for (o, reference) in self.outs.iter().zip(&self.reference_slopes) {
            for (&now, &then) in o.slopes.iter().zip(reference) {
                ratio = ratio.max(stiffening_ratio(now, then));
            }
        }
        ratio
    }

    fn mark_stiffness(&mut self) {
        for (o, reference) in self.outs.iter().zip(&mut self.reference_slopes) {
            *reference = o.slopes;
        }
    }

    fn channels(&self) -> &'static [Channel] {
        &CHANNELS
    }

    fn output(&self, i: usize, out: &mut [f64]) {
        let o = &self.outs[i];
        out[..6].copy_from_slice(o.q.as_slice());
        out[6..12].copy_from_slice(o.g.as_slice());
        out[12] = o.energy;
    }

    fn tangent_into(&self, i: usize, k: &Kinematics, t: &mut Tangent) {
        let e = &self.elements[i];
        let rm = Self::motion(e, k);
        let q: [f64; 6] = rm.q.into();
        let rate: [f64; 6] = rm.rate.into();
        let g = Vector6::from(e.law.forces(k.curves, &q, &rate));
        let (stiffness, damping) = e.law.tangent(k.curves, &q);
        rm.tangent(
            &Matrix6::from_diagonal(&Vector6::from(stiffness)),
            &Matrix6::from_diagonal(&Vector6::from(damping)),
            &g,
        )
        .write_into(t);
    }
}
