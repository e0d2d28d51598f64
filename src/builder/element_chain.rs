//! Chains of bodies joined by one element family each: the benchmark and the
//! determinism and allocation tests of every family beyond springs run on them.

use super::ModelBuilder;
use crate::elements::registry::{ELEMENT_FAMILIES, ELEMENT_FAMILY_COUNT, FamilyKind};
use crate::model::*;
use nalgebra::{Matrix3, Matrix6};

/// Which families join the bodies of an `element_chain`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// One family (`FamilyKind::Spring`: axial spring-dampers between the centres).
    Family(FamilyKind),
    /// Every family beyond springs at once, one element of each between each pair of
    /// bodies.
    All,
}

impl ElementKind {
    /// Each family beyond springs alone, in the registry's order.
    pub const FAMILIES: [ElementKind; ELEMENT_FAMILY_COUNT] = {
        let mut out = [ElementKind::All; ELEMENT_FAMILY_COUNT];
        let mut i = 0;
        while i < ELEMENT_FAMILY_COUNT {
            out[i] = ElementKind::Family(ELEMENT_FAMILIES[i]);
            i += 1;
        }
        out
    };

    pub fn name(self) -> &'static str {
        match self {
            ElementKind::Family(kind) => kind.name(),
            ElementKind::All => "all",
        }
    }

    /// Whether the chain has elements of `kind`.
    pub fn has(self, kind: FamilyKind) -> bool {
        match self {
            ElementKind::Family(k) => k == kind,
            ElementKind::All => kind.is_element_family(),
        }
    }
}

/// The peer problem's stack and pulse (`ModelBuilder::vertebra_stack`, `base_half_sine`:
/// 0.2 kg bodies 20 mm apart, a 4.5 kg head, 15 g for 100 ms at the base); each
/// pair joined at its centres (beam, links, muscles) or at secondary nodes 5 mm from
/// the centres (coupled spring, disc) by elements of `kind`; a hydrodynamic nucleus
/// (hexahedron 10 mm square, 10 mm high, four corners on each body) between them; a
/// universal joint at the middle of each pair and a passive leg 5 mm off the axis
/// (joint, actuator). Stiffnesses are of the
/// order of a cervical segment's; the time step is left to the estimate.
pub fn element_chain(n: usize, kind: ElementKind) -> Model {
    let mut mb = ModelBuilder::new(&format!("{} chain N = {n}", kind.name()), 0.1, None);
    mb.vertebra_stack(n);
    // The joints' and legs' nodes come after every other family's (the order the
    // chains were first built in, which the shipped results keep).
    for late in [false, true] {
        for i in 0..n {
            // The spring6 and the disc share their two nodes.
            let pair = (!late
                && (kind.has(FamilyKind::CoupledSpring) || kind.has(FamilyKind::Disc)))
            .then(|| {
                let z = super::STACK_SPACING * i as f64;
                (
                    mb.node(i, Vec3::new(0.0, 0.0, z + 0.005)),
                    mb.node(i + 1, Vec3::new(0.0, 0.0, z + super::STACK_SPACING - 0.005)),
                )
            });
            for family in FamilyKind::ALL {
                if kind.has(family) && nodes_late(family) == late {
                    add(&mut mb, family, i, pair);
                }
            }
        }
    }
    mb.base_half_sine(201);
    mb.build()
}

/// Whether a family's elements are added in the second pass over the bodies.
fn nodes_late(family: FamilyKind) -> bool {
    match family {
        FamilyKind::Joint | FamilyKind::Actuator => true,
        FamilyKind::Spring
        | FamilyKind::Beam
        | FamilyKind::CoupledSpring
        | FamilyKind::Disc
        | FamilyKind::ViscoelasticLink
        | FamilyKind::Muscle
        | FamilyKind::Hydrodynamic
        | FamilyKind::Surface => false,
    }
}

/// One element of `family` between bodies i and i + 1 (`pair`: the spring6's and
/// disc's nodes).
fn add(mb: &mut ModelBuilder, family: FamilyKind, i: usize, pair: Option<(NodeRef, NodeRef)>) {
    let spacing = super::STACK_SPACING;
    let (lo, up) = (NodeRef::Primary(i), NodeRef::Primary(i + 1));
    let z = spacing * i as f64;
    let id = i as u32 + 1;
    let length = spacing;
    let shared = || pair.expect("the spring6 and disc nodes of this pair");
    match family {
        FamilyKind::Spring => {
            mb.spring(lo, up, 2e5, 20.0);
        }
        FamilyKind::Beam => {
            let (area, e) = (4e-4, 5e7);
            let i2 = area * area / (4.0 * std::f64::consts::PI);
            mb.elements().beams.push(Beam {
                id,
                nodes: [lo, up],
                orientation: SectionOrientation::Vector(Vec3::x()),
                section: BeamSection {
                    e,
                    g: e / 2.6,
                    area,
                    iy: i2,
                    iz: i2,
                    j: 2.0 * i2,
                    shear_area_z: 0.9 * area,
                    shear_area_y: 0.9 * area,
                },
                damping: 1e-5,
            });
        }
        FamilyKind::CoupledSpring => {
            let (a, b) = shared();
            let mut k =
                Matrix6::from_diagonal(&nalgebra::Vector6::new(2e5, 2e5, 1e6, 50.0, 50.0, 30.0));
            // Shear along x coupled with rotation about y, as in a disc.
            k[(0, 4)] = 500.0;
            k[(4, 0)] = 500.0;
            let c =
                Matrix6::from_diagonal(&nalgebra::Vector6::new(10.0, 10.0, 20.0, 0.01, 0.01, 0.01));
            mb.elements().coupled_springs.push(CoupledSpring {
                id,
                nodes: [a, b],
                frame: Matrix3::identity(),
                stiffness: k,
                damping: c,
            });
        }
        FamilyKind::Disc => {
            let (a, b) = shared();
            let fit = |pa: f64, pb: f64, na: f64, nb: f64, damping: f64| DiscDof {
                response: DiscResponse::Fit {
                    positive: [pa, pb],
                    negative: [na, nb],
                },
                damping,
            };
            mb.elements().discs.push(Disc {
                id,
                nodes: [a, b],
                frame: Matrix3::identity(),
                dofs: [
                    fit(2e5, 1e7, 1.5e5, 1e7, 10.0),
                    fit(2e5, 1e7, 2e5, 1e7, 10.0),
                    fit(5e5, 0.0, 1e6, 5e7, 20.0),
                    fit(50.0, 500.0, 50.0, 500.0, 0.01),
                    fit(40.0, 400.0, 60.0, 800.0, 0.01),
                    fit(30.0, 300.0, 30.0, 300.0, 0.01),
                ],
            });
        }
        FamilyKind::ViscoelasticLink => {
            mb.elements().viscoelastic_links.push(ViscoelasticLink {
                id,
                nodes: [lo, up],
                k1: 1e5,
                k2: 4e5,
                c: 200.0,
                tension_only: false,
                free_length: length,
            });
        }
        FamilyKind::Muscle => {
            mb.elements().muscles.push(Muscle {
                id,
                nodes: [lo, up],
                k_se: 2e5,
                k_lt: 5e4,
                b1: 100.0,
                b2: 50.0,
                active: None,
                free_length: length,
            });
        }
        FamilyKind::Hydrodynamic => {
            // K A / h = 1e5 N/m axially, C A / h = 1 N s/m.
            let corner = |c: usize, dz: f64| {
                let (x, y) = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)][c];
                Vec3::new(0.005 * x, 0.005 * y, z + dz)
            };
            let lower: Vec<NodeRef> = (0..4).map(|c| mb.node(i, corner(c, 0.005))).collect();
            let upper: Vec<NodeRef> = (0..4).map(|c| mb.node(i + 1, corner(c, 0.015))).collect();
            let shape = FluidShape::Hexahedron {
                nodes: std::array::from_fn(|c| if c < 4 { lower[c] } else { upper[c - 4] }),
            };
            mb.elements().hydrodynamics.push(Hydrodynamic {
                id,
                shape,
                response: BulkResponse::Linear { bulk_modulus: 1e7 },
                viscosity: 100.0,
                compression_only: false,
                reference_volume: 1e-6,
            });
        }
        FamilyKind::Surface => {
            // A patch 10 mm above body i facing up, and a node of body i + 1 pressed
            // 0.1 mm into it (so the contact carries force from the start), with friction.
            let h = z + 0.01;
            let patch: Vec<NodeRef> = [(-0.01, -0.01), (0.01, -0.01), (0.0, 0.01)]
                .iter()
                .map(|&(x, y)| mb.node(i, Vec3::new(x, y, h)))
                .collect();
            let law = PenetrationLaw::Linear { stiffness: 1e5 };
            let s = mb.surface(PatchShape::Triangle, &patch, law, 20.0);
            mb.elements().surfaces[s].friction = 0.3;
            mb.elements().surfaces[s].stick_velocity = 0.01;
            let node = mb.node(i + 1, Vec3::new(0.001, 0.0, h - 1e-4));
            let c = mb.contact(s, node);
            mb.elements().contacts[c].id = id;
        }
        FamilyKind::Joint => {
            let middle = Vec3::new(0.0, 0.0, z + 0.5 * spacing);
            let (a, b) = (mb.node(i, middle), mb.node(i + 1, middle));
            mb.elements().joints.push(Joint {
                id,
                nodes: [a, b],
                kind: JointKind::Universal,
                frame: Matrix3::identity(),
                translational_stiffness: 1e5,
                rotational_stiffness: 5.0,
                translational_damping: 10.0,
                rotational_damping: 1e-3,
            });
        }
        FamilyKind::Actuator => {
            let (a, b) = (
                mb.node(i, Vec3::new(0.005, 0.0, z + 0.002)),
                mb.node(i + 1, Vec3::new(0.005, 0.0, z + spacing - 0.002)),
            );
            mb.elements().actuators.push(Actuator {
                id,
                nodes: [a, b],
                stiffness: 5e4,
                damping: 20.0,
                stroke: None,
                free_length: spacing - 0.004,
            });
        }
    }
}
