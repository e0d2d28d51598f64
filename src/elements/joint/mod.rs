//! Penalty joints between two bodies (seed 000 models joints as stiff spring-dampers):
//! deck name "joint", channels "JT<id>.<name>". Node 1 is on the first body, node 2 on
//! the second, at one place at t = 0; the joint axes (x, y, z) are given at t = 0 and
//! turn with each body (`Kinematics::turn`). The joint is a sum of the penalty terms of
//! `joint_terms` (k: KT for a translation term, KR for a rotation term; c likewise):
//! - spherical:   point;
//! - revolute:    point + alignment of the two bodies' z axes;
//! - cylindrical: perpendicular (offset across body 1's z axis) + alignment of z;
//! - universal:   point + dot of body 1's x axis with body 2's y axis;
//! - welded:      point + alignment of x, y and z, each with KR / 2 (then the energy is
//!   KR (1 - cos phi) for a relative rotation phi about any axis).
//!
//! The reaction is the load on the second body (force at node 2 and couple), in global
//! axes and in the joint axes of the first body; the violations are the blocked offset
//! and the misalignment angle.

pub mod terms;

use super::family::{Channel, End, EndTangent, Kinematics, Matrix12, Quantity, Tangent, channel};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use crate::model::{JointKind, Mat3, Model, NodeRef, Vec3};
use terms::{TangentPair, TermOut, alignment, dot, perpendicular, point};

/// One joint as the loop reads it.
#[derive(Debug, Clone, Copy)]
pub struct JointElement {
    id: u32,
    points: [usize; 2],
    kind: JointKind,
    /// Joint axes at t = 0 (columns).
    frame: Mat3,
    translation: (f64, f64),
    rotation: (f64, f64),
}

/// The last evaluation of one joint.
#[derive(Debug, Clone, Copy, Default)]
pub struct JointOut {
    loads: [Vec3; 4],
    /// The blocked offset (global axes), the misalignment angle and the offset along
    /// the axis (cylindrical joint).
    gap: Vec3,
    misalignment: f64,
    slide: f64,
    /// Current joint axes of the first body.
    axes: Mat3,
    energy: f64,
}

const CHANNELS: [Channel; 19] = [
    channel("gap_x", Quantity::Length),
    channel("gap_y", Quantity::Length),
    channel("gap_z", Quantity::Length),
    channel("gap", Quantity::Length),
    channel("misalignment", Quantity::Angle),
    channel("slide", Quantity::Length),
    channel("force_x", Quantity::Force),
    channel("force_y", Quantity::Force),
    channel("force_z", Quantity::Force),
    channel("moment_x", Quantity::Moment),
    channel("moment_y", Quantity::Moment),
    channel("moment_z", Quantity::Moment),
    channel("local_force_x", Quantity::Force),
    channel("local_force_y", Quantity::Force),
    channel("local_force_z", Quantity::Force),
    channel("local_moment_x", Quantity::Moment),
    channel("local_moment_y", Quantity::Moment),
    channel("local_moment_z", Quantity::Moment),
    channel("energy", Quantity::Energy),
];

/// The joints of a model.
pub type JointFamily = KernelFamily<JointElement>;

impl JointFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let elements = model
            .elements
            .joints
            .iter()
            .map(|j| JointElement {
                id: j.id,
                points: [point_of(j.nodes[0]), point_of(j.nodes[1])],
                kind: j.kind,
                frame: j.frame,
                translation: (j.translational_stiffness, j.translational_damping),
                rotation: (j.rotational_stiffness, j.rotational_damping),
            })
            .collect();
        KernelFamily::of(elements, ())
    }
}

/// Angle between two unit vectors from their difference (accurate at small angles).
fn angle_of_difference(g: &Vec3) -> f64 {
    2.0 * (0.5 * g.norm()).min(1.0).asin()
}

/// One joint's evaluation (and its tangent, with `tangent`); returns its dissipated power.
fn evaluate_joint(
    k: &Kinematics,
    j: &JointElement,
    out: &mut JointOut,
    mut tangent: Option<&mut TangentPair>,
) -> f64 {
    let e: [End; 2] = [k.end(j.points[0]), k.end(j.points[1])];
    let axis = |c: usize| j.frame.column(c).into_owned();
    let mut terms = [TermOut::default(); 4];
    let mut n = 1;
    let (mut misalignment, mut slide) = (0.0, 0.0);
    terms[0] = if j.kind == JointKind::Cylindrical {
        slide = (e[0].turn * axis(2)).dot(&(e[1].x - e[0].x));
        perpendicular(&e, &axis(2), j.translation, tangent.as_deref_mut())
    } else {
        point(&e, j.translation, tangent.as_deref_mut())
    };
    match j.kind {
        JointKind::Spherical => {}
        JointKind::Revolute | JointKind::Cylindrical => {
            let z = axis(2);
            terms[1] = alignment(&e, &z, &z, j.rotation, tangent.as_deref_mut());
            misalignment = angle_of_difference(&terms[1].g);
            n = 2;
        }
        JointKind::Universal => {
            terms[1] = dot(&e, &axis(0), &axis(1), j.rotation, tangent.as_deref_mut());
            misalignment = terms[1].g[0].clamp(-1.0, 1.0).asin();
            n = 2;
        }
        JointKind::Welded => {
            let half = (0.5 * j.rotation.0, 0.5 * j.rotation.1);
            let mut sum = 0.0;
            for c in 0..3 {
                let u = axis(c);
                terms[1 + c] = alignment(&e, &u, &u, half, tangent.as_deref_mut());
                sum += terms[1 + c].g.norm_squared();
            }
            // sum |b_i - a_i|^2 = 8 sin^2(phi / 2).
            misalignment = 2.0 * (sum / 8.0).sqrt().min(1.0).asin();
            n = 4;
        }
    }
    let mut loads = [Vec3::zeros(); 4];
    let (mut energy, mut power) = (0.0, 0.0);
    for t in &terms[..n] {
        for (l, tl) in loads.iter_mut().zip(&t.loads) {
            *l += tl;
        }
        energy += t.energy;
        power += t.power;
    }
    *out = JointOut {
        loads,
        gap: terms[0].g,
        misalignment,
        slide,
        axes: e[0].turn * j.frame,
        energy,
    };
    power
}

impl Kernel for JointElement {
    const KIND: FamilyKind = FamilyKind::Joint;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    type Shared = ();
    type State = ();
    type Out = JointOut;
    type Measures = [f64; 0];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points
    }

    fn evaluate(&self, _: &(), k: &Kinematics, _: &(), out: &mut JointOut) -> f64 {
        evaluate_joint(k, self, out, None)
    }

    fn point_loads(o: &JointOut, p: usize) -> (Vec3, Vec3) {
        (o.loads[2 * p], o.loads[2 * p + 1])
    }

    fn trial(_: &JointOut) {}

    fn energy(o: &JointOut) -> f64 {
        o.energy
    }

    fn output(&self, o: &JointOut, out: &mut [f64]) {
        let (f, m) = (o.loads[2], o.loads[3]);
        let (lf, lm) = (o.axes.transpose() * f, o.axes.transpose() * m);
        out.copy_from_slice(&[
            o.gap.x,
            o.gap.y,
            o.gap.z,
            o.gap.norm(),
            o.misalignment,
            o.slide,
            f.x,
            f.y,
            f.z,
            m.x,
            m.y,
            m.z,
            lf.x,
            lf.y,
            lf.z,
            lm.x,
            lm.y,
            lm.z,
            o.energy,
        ]);
    }

    fn tangent_into(&self, _: &(), k: &Kinematics, _: &(), t: &mut Tangent) {
        let mut pair = (Matrix12::zeros(), Matrix12::zeros());
        let mut o = JointOut::default();
        evaluate_joint(k, self, &mut o, Some(&mut pair));
        EndTangent {
            stiffness: pair.0,
            damping: pair.1,
        }
        .write_into(t);
    }
}
