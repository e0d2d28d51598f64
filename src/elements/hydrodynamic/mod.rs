//! Hydrodynamic elements: a closed fluid-filled volume bounded by nodes of the bodies
//! around it (the nucleus between two end plates, the abdominal viscera), deck name
//! "hydrodynamic", channels "HY<id>.<name>".
//!
//! The current volume V(q) is exact for the shape (`hexahedron_volume`: eight nodes,
//! bilinear faces, or a wedge or tetrahedron by repeated nodes; `cylinder_volume`: two
//! plate centres with normals fixed to their bodies); the pressure p(V, V') follows
//! `bulk_law`. The stored energy E(V) has dE/dV = -p_e, so the loads on the points'
//! generalised coordinates q are Q = -dE/dq + viscous = p G, G = dV/dq: a force p dV/dx_a
//! on each node of a hexahedron (outward in compression), a force and a couple on each
//! plate of a cylinder. The rate is V' = G . q' (q' the points' velocities and their
//! bodies' angular velocities). No internal state.
//!
//! Tangent (K = -dQ/dq, C = -dQ/dq'):
//!   K = -(dp/dV) G G^T - p dG/dq - (dp/dV') G (dG/dq^T q')^T,  C = -(dp/dV') G G^T,
//! with dp/dV = -p_e'(c) / V0 and dp/dV' = -C / V0 (both zero while a compression-only
//! fluid is clipped at p = 0).

pub mod bulk_law;
pub mod cylinder_volume;
pub mod hexahedron_volume;

use super::family::{Channel, Kinematics, Quantity, Tangent, channel};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use crate::model::{FluidShape, Mat3, Model, NodeRef, Vec3};
use bulk_law::{BulkLaw, Pressure};
use cylinder_volume::{Cylinder, Matrix12, Vector12};

#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    Hexahedron,
    /// Plate normals at t = 0 and the cross-section area.
    Cylinder {
        normals: [Vec3; 2],
        area: f64,
    },
}

/// One fluid volume as the loop reads it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FluidElement {
    id: u32,
    /// The first `n` are used (8 for a hexahedron, 2 for a cylinder).
    points: [usize; 8],
    n: usize,
    shape: Shape,
    law: BulkLaw,
}

/// One element's results of the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FluidOut {
    force: [Vec3; 8],
    /// Couples on the plates of a cylinder (zero for a hexahedron).
    couple: [Vec3; 2],
    volume: f64,
    rate: f64,
    pressure: Pressure,
}

const CHANNELS: [Channel; 5] = [
    channel("volume", Quantity::Volume),
    channel("volume_strain", Quantity::Dimensionless),
    channel("rate", Quantity::VolumeRate),
    channel("pressure", Quantity::Pressure),
    channel("energy", Quantity::Energy),
];

/// The volume of a shape with its nodes at their t = 0 positions (the default V0).
pub fn initial_volume(model: &Model, shape: &FluidShape) -> f64 {
    match shape {
        FluidShape::Hexahedron { nodes } => {
            hexahedron_volume::volume_and_gradient(&nodes.map(|n| model.initial_position(n))).0
        }
        FluidShape::Cylinder {
            nodes,
            normals,
            area,
        } => {
            let c = nodes.map(|n| model.initial_position(n));
            Cylinder {
                c,
                n: normals.map(|n| n.normalize()),
                area: *area,
            }
            .volume_and_gradient()
            .0
        }
    }
}

/// The hydrodynamic elements of a model.
pub type HydrodynamicFamily = KernelFamily<FluidElement>;

impl HydrodynamicFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        // The elastic slopes at t = 0, the reference of `stiffening`.
        let mut reference_slopes = Vec::new();
        let elements = model
            .elements
            .hydrodynamics
            .iter()
            .map(|h| {
                let mut points = [0; 8];
                for (p, &node) in points.iter_mut().zip(h.nodes()) {
                    *p = point_of(node);
                }
                let shape = match h.shape {
                    FluidShape::Hexahedron { .. } => Shape::Hexahedron,
                    FluidShape::Cylinder { normals, area, .. } => Shape::Cylinder {
                        normals: normals.map(|n| n.normalize()),
                        area,
                    },
                };
                let law = BulkLaw {
                    response: h.response,
                    viscosity: h.viscosity,
                    compression_only: h.compression_only,
                    reference_volume: h.reference_volume,
                };
                let v = initial_volume(model, &h.shape);
                reference_slopes.push([law.pressure(&model.curves, v, 0.0).slope]);
                FluidElement {
                    id: h.id,
                    points,
                    n: h.nodes().len(),
                    shape,
                    law,
                }
            })
            .collect();
        KernelFamily::of(elements, ()).with_reference(reference_slopes)
    }
}

impl FluidElement {
    fn cylinder(&self, k: &Kinematics, normals: &[Vec3; 2], area: f64) -> (Cylinder, Vector12) {
        let [a, b] = [self.points[0], self.points[1]];
        let (ba, bb) = (k.point_body[a] as usize, k.point_body[b] as usize);
        let c = Cylinder {
            c: [k.pos[a], k.pos[b]],
            n: [k.turn[ba] * normals[0], k.turn[bb] * normals[1]],
            area,
        };
        let mut qdot = Vector12::zeros();
        for (slot, v) in [k.vel[a], k.omega[ba], k.vel[b], k.omega[bb]]
            .iter()
            .enumerate()
        {
            qdot.fixed_rows_mut::<3>(3 * slot).copy_from(v);
        }
        (c, qdot)
    }

    fn hexahedron_points(&self, k: &Kinematics) -> ([Vec3; 8], [Vec3; 8]) {
        (self.points.map(|p| k.pos[p]), self.points.map(|p| k.vel[p]))
    }

    /// Loads, volume, rate and pressure at `k`; returns the dissipated power.
    fn evaluate_into(&self, k: &Kinematics, o: &mut FluidOut) -> f64 {
        match self.shape {
            Shape::Hexahedron => {
                let (x, v) = self.hexahedron_points(k);
                let (volume, g) = hexahedron_volume::volume_and_gradient(&x);
                let rate = g.iter().zip(&v).map(|(g, v)| g.dot(v)).sum();
                let pressure = self.law.pressure(k.curves, volume, rate);
                *o = FluidOut {
                    force: g.map(|g| pressure.total * g),
                    couple: [Vec3::zeros(); 2],
                    volume,
                    rate,
                    pressure,
                };
            }
            Shape::Cylinder { normals, area } => {
                let (c, qdot) = self.cylinder(k, &normals, area);
                let (volume, g) = c.volume_and_gradient();
                let rate = g.dot(&qdot);
                let pressure = self.law.pressure(k.curves, volume, rate);
                let part = |i: usize| pressure.total * Vec3::new(g[i], g[i + 1], g[i + 2]);
                let mut force = [Vec3::zeros(); 8];
                force[0] = part(0);
                force[1] = part(6);
                *o = FluidOut {
                    force,
                    couple: [part(3), part(9)],
                    volume,
                    rate,
                    pressure,
                };
            }
        }
        o.pressure.dissipation
    }
}

impl Kernel for FluidElement {
    const KIND: FamilyKind = FamilyKind::Hydrodynamic;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    type Shared = ();
    type State = ();
    type Out = FluidOut;
    /// The elastic slope dp/dc: a fluid that had no stiffness (expanded, compression
    /// only) and has some now calls for a new estimate.
    type Measures = [f64; 1];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points[..self.n]
    }

    fn evaluate(&self, _: &(), k: &Kinematics, _: &(), o: &mut FluidOut) -> f64 {
        self.evaluate_into(k, o)
    }

    fn point_loads(o: &FluidOut, p: usize) -> (Vec3, Vec3) {
        (o.force[p], if p < 2 { o.couple[p] } else { Vec3::zeros() })
    }

    fn trial(_: &FluidOut) {}

    fn energy(o: &FluidOut) -> f64 {
        o.pressure.energy
    }

    fn measures(&self, o: &FluidOut) -> [f64; 1] {
        [o.pressure.slope]
    }

    fn output(&self, o: &FluidOut, out: &mut [f64]) {
        let v0 = self.law.reference_volume;
        out.copy_from_slice(&[
            o.volume,
            // (V - V0) / V0 (not -c, which would print -0 at rest).
            (o.volume - v0) / v0,
            o.rate,
            o.pressure.total,
            o.pressure.energy,
        ]);
    }

    fn tangent_into(&self, _: &(), k: &Kinematics, _: &(), t: &mut Tangent) {
        let e = self;
        let mut o = FluidOut::default();
        e.evaluate_into(k, &mut o);
        let p = &o.pressure;
        t.stiffness.fill(0.0);
        t.damping.fill(0.0);
        match e.shape {
            Shape::Hexahedron => {
                let (x, v) = e.hexahedron_points(k);
                let g = hexahedron_volume::volume_and_gradient(&x).1;
                let mut h = [[Mat3::zeros(); 8]; 8];
                hexahedron_volume::hessian(&x, &mut h);
                // d(V')/dx_b = sum_c H_bc v_c.
                let mut dr = [Vec3::zeros(); 8];
                for (b, r) in dr.iter_mut().enumerate() {
                    for (c, vc) in v.iter().enumerate() {
                        *r += h[b][c] * vc;
                    }
                }
                for a in 0..8 {
                    for b in 0..8 {
                        let kab = -p.d_volume * g[a] * g[b].transpose()
                            - p.total * h[a][b]
                            - p.d_rate * g[a] * dr[b].transpose();
                        let cab = -p.d_rate * g[a] * g[b].transpose();
                        t.stiffness
                            .fixed_view_mut::<3, 3>(6 * a, 6 * b)
                            .copy_from(&kab);
                        t.damping
                            .fixed_view_mut::<3, 3>(6 * a, 6 * b)
                            .copy_from(&cab);
                    }
                }
            }
            Shape::Cylinder { normals, area } => {
                let (c, qdot) = e.cylinder(k, &normals, area);
                let g = c.volume_and_gradient().1;
                let m: Matrix12 = c.gradient_derivative();
                let dr = m.transpose() * qdot;
                let ks =
                    -p.d_volume * g * g.transpose() - p.total * m - p.d_rate * g * dr.transpose();
                let cs = -p.d_rate * g * g.transpose();
                t.stiffness.copy_from(&ks);
                t.damping.copy_from(&cs);
            }
        }
    }
}
