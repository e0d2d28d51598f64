//! The six-degree-of-freedom coupled spring and dashpot (seed 004, Panjabi 1973): between
//! two bodies, a symmetric 6x6 stiffness K (21 coefficients, six main and fifteen
//! coupling) on the relative translation and rotation q = [t; psi] of the second body's
//! attachment point in an element frame fixed to the first body (`relative_motion`),
//! and a symmetric 6x6 damping C on their rates:
//!   g = K q + C dq/dt,   W = q^T K q / 2,   dissipated power dq/dt^T C dq/dt.
//! The end loads are those of `RelativeMotion::loads`: the force -E g_t and the moment
//! -E J^-T(psi) g_r on the second body, their reaction on the first at its attachment
//! point. For small motions this is Panjabi's element (seed 004, eqs. (7)-(8), (30)).
//!
//! Output channels (element axes): the relative translation dx, dy, dz and rotation
//! vector rx, ry, rz; the generalised forces fx, fy, fz, mx, my, mz of g (the element's
//! resistance, positive against positive q: the load on the second body is -g); the
//! elastic energy.

use super::family::{Channel, EndLoads, Kinematics, Quantity, Tangent, channel};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use super::relative_motion::{Reference, RelativeMotion};
use crate::model::{Model, NodeRef, Vec3};
use nalgebra::{Matrix6, Vector6};

/// One coupled spring as the loop reads it.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledSpringElement {
    id: u32,
    points: [usize; 2],
    reference: Reference,
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
}

/// One element's results of the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CoupledSpringOut {
    loads: EndLoads,
    q: Vector6<f64>,
    g: Vector6<f64>,
    energy: f64,
}

/// The coupled springs of a model.
pub type CoupledSpringFamily = KernelFamily<CoupledSpringElement>;

const CHANNELS: [Channel; 13] = [
    channel("dx", Quantity::Length),
    channel("dy", Quantity::Length),
    channel("dz", Quantity::Length),
    channel("rx", Quantity::Angle),
    channel("ry", Quantity::Angle),
    channel("rz", Quantity::Angle),
    channel("fx", Quantity::Force),
    channel("fy", Quantity::Force),
    channel("fz", Quantity::Force),
    channel("mx", Quantity::Moment),
    channel("my", Quantity::Moment),
    channel("mz", Quantity::Moment),
    channel("energy", Quantity::Energy),
];

impl CoupledSpringFamily {
    /// The model's coupled springs; `point_of` gives a node's point index.
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let elements = model
            .elements
            .coupled_springs
            .iter()
            .map(|s| CoupledSpringElement {
                id: s.id,
                points: s.nodes.map(point_of),
                reference: Reference::new(
                    s.frame,
                    model.initial_position(s.nodes[0]),
                    model.initial_position(s.nodes[1]),
                ),
                stiffness: s.stiffness,
                damping: s.damping,
            })
            .collect();
        KernelFamily::of(elements, ())
    }
}

impl CoupledSpringElement {
    fn motion(&self, k: &Kinematics) -> RelativeMotion {
        RelativeMotion::of_points(&self.reference, k, self.points)
    }
}

/// a q, written out (nalgebra's generic product is not unrolled, and its `from_fn` is
/// not always inlined).
#[inline(always)]
fn times(a: &Matrix6<f64>, q: &Vector6<f64>) -> Vector6<f64> {
    let mut out = [0.0; 6];
    for (r, x) in out.iter_mut().enumerate() {
        *x = (0..6).fold(0.0, |sum, c| sum + a[(r, c)] * q[c]);
    }
    Vector6::from(out)
}

#[inline(always)]
fn dot(a: &Vector6<f64>, b: &Vector6<f64>) -> f64 {
    (0..6).fold(0.0, |sum, i| sum + a[i] * b[i])
}

impl Kernel for CoupledSpringElement {
    const KIND: FamilyKind = FamilyKind::CoupledSpring;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    type Shared = ();
    type State = ();
    type Out = CoupledSpringOut;
    type Measures = [f64; 0];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points
    }

    #[inline]
    fn evaluate(&self, _: &(), k: &Kinematics, _: &(), o: &mut CoupledSpringOut) -> f64 {
        let rm = self.motion(k);
        let elastic = times(&self.stiffness, &rm.q);
        let viscous = times(&self.damping, &rm.rate);
        let g = elastic + viscous;
        *o = CoupledSpringOut {
            loads: rm.loads(&g),
            q: rm.q,
            g,
            energy: 0.5 * dot(&rm.q, &elastic),
        };
        dot(&viscous, &rm.rate)
    }

    fn point_loads(o: &CoupledSpringOut, p: usize) -> (Vec3, Vec3) {
        o.loads.at(p)
    }

    fn trial(_: &CoupledSpringOut) {}

    fn energy(o: &CoupledSpringOut) -> f64 {
        o.energy
    }

    fn output(&self, o: &CoupledSpringOut, out: &mut [f64]) {
        out[..6].copy_from_slice(o.q.as_slice());
        out[6..12].copy_from_slice(o.g.as_slice());
        out[12] = o.energy;
    }

    fn tangent_into(&self, _: &(), k: &Kinematics, _: &(), t: &mut Tangent) {
        let rm = self.motion(k);
        let g = self.stiffness * rm.q + self.damping * rm.rate;
        rm.tangent(&self.stiffness, &self.damping, &g).write_into(t);
    }
}
