//! Two-node elastic beam in convected (corotational) coordinates, after Belytschko &
//! Hsieh (1973) and Belytschko, Schwer & Klein (1977): the element frame follows the
//! chord and the ends' rotations (`deformation`), the deformations measured in it
//! (elongation, twist, the end rotations relative to the chord in two planes) give
//! generalised forces by a linear law with shear flexibility (`section`), and the end
//! loads are their work-conjugates in global axes:
//!   f = K_l (q + beta q'),  q' = B g',  loads = -B^T f,
//! with g' = [v1, omega1, v2, omega2] the ends' velocities and beta the
//! stiffness-proportional damping coefficient. The strain energy is q^T K_l q / 2 and
//! the damper power beta q'^T K_l q'. The time loop forms q' and B^T f in closed form
//! from the element frame's spin (`loads`), without B; the tangent forms B
//! (`deformation`), which also checks `loads`.
//!
//! The tangent (convention of `family::Tangent`) is
//!   K = B^T K_l B + (dB/dg)^T f + beta B^T K_l (dB/dg) g',   C = beta B^T K_l B:
//! material, geometric (the frame and the rotation measures turning under the
//! generalised forces) and the dampers' rates turning with the frame. dB/dg along each
//! of the twelve directions is the same code as B evaluated on dual numbers, so the
//! tangent is exact (Crisfield 1990 derives such terms in closed form; see
//! docs/theory.md section 13).

mod deformation;
pub mod dual;
mod loads;
mod section;

pub use deformation::{
    Deformation, ELONGATION, ROTATION_Y1, ROTATION_Y2, ROTATION_Z1, ROTATION_Z2, TWIST, atan_ratio,
    deformation,
};
pub use section::{SparseStiffness, local_stiffness, shear_ratio};

use super::family::{Channel, End, EndLoads, EndTangent, Kinematics, Quantity, Tangent, channel};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use crate::model::{Beam, Mat3, Model, NodeRef, SectionOrientation, Vec3};
use dual::Dual;
use loads::Measure;
use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, Vector6};

/// One beam as the loop reads it.
#[derive(Debug, Clone)]
pub struct BeamElement {
    id: u32,
    points: [usize; 2],
    /// The element frame at t = 0 (columns: chord, section y, section z).
    frame0: Mat3,
    free_length: f64,
    stiffness: Matrix6<f64>,
    /// Its non-zero entries, for the time loop.
    sparse: SparseStiffness,
    beta: f64,
}

/// Result of one beam's last evaluation.
#[derive(Debug, Clone, Copy, Default)]
pub struct BeamOut {
    loads: EndLoads,
    q: Vector6<f64>,
    /// Generalised forces, elastic plus damping.
    f: Vector6<f64>,
    length: f64,
    energy: f64,
}

/// The beams of a model.
pub type BeamFamily = KernelFamily<BeamElement>;

/// The element frame at t = 0 of a beam from `a` to `b` with its section's y axis in
/// the plane of the chord and `towards`.
pub fn initial_frame(a: &Vec3, b: &Vec3, towards: &Vec3) -> Mat3 {
    let e1 = (b - a).normalize();
    let e2 = (towards - e1 * e1.dot(towards)).normalize();
    Mat3::from_columns(&[e1, e2, e1.cross(&e2)])
}

impl BeamFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let elements = model
            .elements
            .beams
            .iter()
            .map(|beam| element(model, beam, point_of))
            .collect();
        KernelFamily::of(elements, ())
    }
}

fn element(model: &Model, beam: &Beam, point_of: &dyn Fn(NodeRef) -> usize) -> BeamElement {
    let a = model.initial_position(beam.nodes[0]);
    let b = model.initial_position(beam.nodes[1]);
    let towards = match beam.orientation {
        SectionOrientation::Node(n) => model.initial_position(n) - a,
        SectionOrientation::Vector(v) => v,
    };
    let free_length = (b - a).norm();
    let stiffness = local_stiffness(&beam.section, free_length);
    BeamElement {
        id: beam.id,
        points: beam.nodes.map(point_of),
        frame0: initial_frame(&a, &b, &towards),
        free_length,
        stiffness,
        sparse: SparseStiffness::of(&stiffness),
        beta: beam.damping,
    }
}

/// [v1, omega1, v2, omega2].
fn rates(ends: &[End; 2]) -> SVector<f64, 12> {
    let mut g = SVector::<f64, 12>::zeros();
    for (e, end) in ends.iter().enumerate() {
        g.fixed_rows_mut::<3>(6 * e).copy_from(&end.v);
        g.fixed_rows_mut::<3>(6 * e + 3).copy_from(&end.omega);
    }
    g
}

impl BeamElement {
    fn ends(&self, k: &Kinematics) -> [End; 2] {
        self.points.map(|p| k.end(p))
    }

    fn deformation(&self, ends: &[End; 2]) -> Deformation<f64> {
        let [a, b] = ends;
        deformation(
            &a.x,
            &b.x,
            &(a.turn * self.frame0),
            &(b.turn * self.frame0),
            self.free_length,
        )
    }

    /// Loads and outputs into `o`; returns the damper power. In closed form (`loads`):
    /// the same q, B g' and B^T f as `deformation` gives, without forming B.
    fn evaluate_into(&self, k: &Kinematics, o: &mut BeamOut) -> f64 {
        let [p1, p2] = self.points;
        let (b1, b2) = (k.point_body[p1] as usize, k.point_body[p2] as usize);
        let m = Measure::new(
            [&k.pos[p1], &k.pos[p2]],
            [&k.turn[b1], &k.turn[b2]],
            &self.frame0,
            self.free_length,
        );
        let elastic = self.sparse.times(&m.q);
        let (mut f, mut power) = (elastic, 0.0);
        if self.beta != 0.0 {
            let q_rate = m.rate([&k.vel[p1], &k.vel[p2]], [&k.omega[b1], &k.omega[b2]]);
            let kr = self.sparse.times(&q_rate);
            for i in 0..6 {
                let damping = kr[i] * self.beta;
                f[i] += damping;
                power += q_rate[i] * damping;
            }
        }
        m.loads(&f, &mut o.loads);
        o.q = Vector6::from(m.q);
        o.f = Vector6::from(f);
        o.length = m.length;
        o.energy = 0.5 * (0..6).map(|i| m.q[i] * elastic[i]).sum::<f64>();
        power
    }

    fn tangent(&self, k: &Kinematics) -> EndTangent {
        let ends = self.ends(k);
        let def = self.deformation(&ends);
        let g_rate = rates(&ends);
        let f = self.stiffness * (def.q + def.b * g_rate * self.beta);
        let kb = self.stiffness * def.b;
        let material = def.b.transpose() * kb;
        let mut stiffness = material;
        // The ends' positions and triads as duals, seeded along direction `col`.
        let [a, b] = ends;
        let (t1, t2) = (a.turn * self.frame0, b.turn * self.frame0);
        let constant = |v: &Vec3| v.map(|x| Dual::new(x, 0.0));
        let triad = |t: &Mat3| t.map(|x| Dual::new(x, 0.0));
        for col in 0..12 {
            let (mut x1, mut x2) = (constant(&a.x), constant(&b.x));
            let (mut d1, mut d2) = (triad(&t1), triad(&t2));
            let (block, c) = (col / 3, col % 3);
            match block {
                0 => x1[c].eps = 1.0,
                2 => x2[c].eps = 1.0,
                _ => {
                    let (t, d) = if block == 1 {
                        (&t1, &mut d1)
                    } else {
                        (&t2, &mut d2)
                    };
                    seed_rotation(t, c, d);
                }
            }
            let dd = deformation(&x1, &x2, &d1, &d2, self.free_length);
            let db: SMatrix<f64, 6, 12> = dd.b.map(|z| z.eps);
            let geometric = db.transpose() * f + kb.transpose() * (db * g_rate) * self.beta;
            let mut column = stiffness.column_mut(col);
            column += geometric;
        }
        EndTangent {
            stiffness,
            damping: material * self.beta,
        }
    }
}

/// Seeds triad `d` (the duals of `t`) with the derivative of a rotation about global
/// axis `c`: dt = e_c x t for each column.
fn seed_rotation(t: &Mat3, c: usize, d: &mut Matrix3<Dual>) {
    let axis = Vec3::ith(c, 1.0);
    for s in 0..3 {
        let dt = axis.cross(&t.column(s));
        for r in 0..3 {
            d[(r, s)].eps = dt[r];
        }
    }
}

/// Output channels of every beam, in `output` order. Forces and moments are the
/// generalised forces f (elastic plus damping) of the local law; see docs/theory.md section 13.
const CHANNELS: [Channel; 15] = [
    channel("axial_force", Quantity::Force),
    channel("shear_y", Quantity::Force),
    channel("shear_z", Quantity::Force),
    channel("torque", Quantity::Moment),
    channel("moment_y1", Quantity::Moment),
    channel("moment_z1", Quantity::Moment),
    channel("moment_y2", Quantity::Moment),
    channel("moment_z2", Quantity::Moment),
    channel("elongation", Quantity::Length),
    channel("twist", Quantity::Angle),
    channel("rotation_y1", Quantity::Angle),
    channel("rotation_z1", Quantity::Angle),
    channel("rotation_y2", Quantity::Angle),
    channel("rotation_z2", Quantity::Angle),
    channel("strain_energy", Quantity::Energy),
];

impl Kernel for BeamElement {
    const KIND: FamilyKind = FamilyKind::Beam;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    type Shared = ();
    type State = ();
    type Out = BeamOut;
    type Measures = [f64; 0];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points
    }

    fn evaluate(&self, _: &(), k: &Kinematics, _: &(), o: &mut BeamOut) -> f64 {
        self.evaluate_into(k, o)
    }

    fn point_loads(o: &BeamOut, p: usize) -> (Vec3, Vec3) {
        o.loads.at(p)
    }

    fn trial(_: &BeamOut) {}

    fn energy(o: &BeamOut) -> f64 {
        o.energy
    }

    fn output(&self, o: &BeamOut, out: &mut [f64]) {
        let (f, q) = (&o.f, &o.q);
        let shear_y = (f[ROTATION_Z1] + f[ROTATION_Z2]) / o.length;
        let shear_z = -(f[ROTATION_Y1] + f[ROTATION_Y2]) / o.length;
        let values = [
            f[ELONGATION],
            shear_y,
            shear_z,
            f[TWIST],
            f[ROTATION_Y1],
            f[ROTATION_Z1],
            f[ROTATION_Y2],
            f[ROTATION_Z2],
            q[ELONGATION],
            q[TWIST],
            q[ROTATION_Y1],
            q[ROTATION_Z1],
            q[ROTATION_Y2],
            q[ROTATION_Z2],
            o.energy,
        ];
        out[..values.len()].copy_from_slice(&values);
    }

    fn tangent_into(&self, _: &(), k: &Kinematics, _: &(), t: &mut Tangent) {
        self.tangent(k).write_into(t);
    }
}
