//! The deformable elements beyond axial springs (issue 3), as the validated model holds
//! them. Each family is one card group of the deck and one module of `crate::elements`.
//! Every index is valid and every number in range: the deck checker guarantees it.

use super::{NodeRef, TimeFunction, Vec3};
use crate::elements::FamilyKind;
use nalgebra::{Matrix3, Matrix6};

/// Every element family other than the axial springs (`elements::FamilyKind`), in deck
/// order within each family.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Elements {
    pub beams: Vec<Beam>,
    pub coupled_springs: Vec<CoupledSpring>,
    pub discs: Vec<Disc>,
    pub viscoelastic_links: Vec<ViscoelasticLink>,
    pub muscles: Vec<Muscle>,
    pub hydrodynamics: Vec<Hydrodynamic>,
    /// Elastic surfaces (patches) and the contact pairs that may touch them; each
    /// contact pair is one element.
    pub surfaces: Vec<Surface>,
    pub contacts: Vec<Contact>,
    pub joints: Vec<Joint>,
    pub actuators: Vec<Actuator>,
}

impl Elements {
    /// The number of elements of family `kind` (a surface's elements are its contact
    /// pairs); 0 for the springs, which the model keeps in `Model::springs`.
    pub fn count(&self, kind: FamilyKind) -> usize {
        match kind {
            FamilyKind::Spring => 0,
            FamilyKind::Beam => self.beams.len(),
            FamilyKind::CoupledSpring => self.coupled_springs.len(),
            FamilyKind::Disc => self.discs.len(),
            FamilyKind::ViscoelasticLink => self.viscoelastic_links.len(),
            FamilyKind::Muscle => self.muscles.len(),
            FamilyKind::Hydrodynamic => self.hydrodynamics.len(),
            FamilyKind::Surface => self.contacts.len(),
            FamilyKind::Joint => self.joints.len(),
            FamilyKind::Actuator => self.actuators.len(),
        }
    }

    /// Each element's id and points (its nodes) in family `kind`, in deck order; a
    /// contact pair's points are the contact node and its patch's anchor. Empty for the
    /// springs (`Model::springs`).
    pub fn nodes(&self, kind: FamilyKind) -> Vec<(u32, Vec<NodeRef>)> {
        fn listed<T>(
            elements: &[T],
            f: impl Fn(&T) -> (u32, &[NodeRef]),
        ) -> Vec<(u32, Vec<NodeRef>)> {
            elements
                .iter()
                .map(|x| {
                    let (id, nodes) = f(x);
                    (id, nodes.to_vec())
                })
                .collect()
        }
        match kind {
            FamilyKind::Spring => vec![],
            FamilyKind::Beam => listed(&self.beams, |x| (x.id, &x.nodes)),
            FamilyKind::CoupledSpring => listed(&self.coupled_springs, |x| (x.id, &x.nodes)),
            FamilyKind::Disc => listed(&self.discs, |x| (x.id, &x.nodes)),
            FamilyKind::ViscoelasticLink => listed(&self.viscoelastic_links, |x| (x.id, &x.nodes)),
            FamilyKind::Muscle => listed(&self.muscles, |x| (x.id, &x.nodes)),
            FamilyKind::Hydrodynamic => listed(&self.hydrodynamics, |x| (x.id, x.nodes())),
            FamilyKind::Surface => self
                .contacts
                .iter()
                .map(|c| (c.id, vec![c.node, self.surfaces[c.surface].patch[0]]))
                .collect(),
            FamilyKind::Joint => listed(&self.joints, |x| (x.id, &x.nodes)),
            FamilyKind::Actuator => listed(&self.actuators, |x| (x.id, &x.nodes)),
        }
    }

    /// Every element's id and points, family by family in the registry's order
    /// (`FamilyKind::ALL` without the springs).
    pub fn node_lists(&self) -> Vec<Vec<(u32, Vec<NodeRef>)>> {
        FamilyKind::element_families()
            .map(|k| self.nodes(k))
            .collect()
    }

    /// Number of elements of every family (contact pairs for surfaces).
    pub fn len(&self) -> usize {
        FamilyKind::ALL.into_iter().map(|k| self.count(k)).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl super::Model {
    /// The number of elements of family `kind`, the springs included.
    pub fn family_len(&self, kind: FamilyKind) -> usize {
        match kind {
            FamilyKind::Spring => self.springs.len(),
            _ => self.elements.count(kind),
        }
    }
}

/// How the cross-section of a beam is turned about its axis at t = 0: the section's
/// local y axis lies in the plane of the chord and this direction (it must not be
/// parallel to the chord).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SectionOrientation {
    /// Towards a node (its position at t = 0).
    Node(NodeRef),
    /// Along a vector in global axes.
    Vector(Vec3),
}

/// Elastic section of a beam (local axes: x along the chord, y and z the section axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSection {
    /// Young's modulus.
    pub e: f64,
    /// Shear modulus.
    pub g: f64,
    pub area: f64,
    /// Second moments of area about the local y and z axes.
    pub iy: f64,
    pub iz: f64,
    /// Torsion constant.
    pub j: f64,
    /// Shear areas for bending in the local x-z plane (with iy) and x-y plane (with iz).
    /// Zero: no shear flexibility (Euler-Bernoulli).
    pub shear_area_z: f64,
    pub shear_area_y: f64,
}

/// Two-node elastic beam in convected (corotational) coordinates: the original's
/// intervertebral disc.
#[derive(Debug, Clone, PartialEq)]
pub struct Beam {
    pub id: u32,
    pub nodes: [NodeRef; 2],
    pub orientation: SectionOrientation,
    pub section: BeamSection,
    /// Stiffness-proportional damping coefficient beta (a time): the element's damping
    /// forces are beta times its stiffness times the deformation rates. Default 0.
    pub damping: f64,
}

/// Six-degree-of-freedom coupled spring and dashpot (seed 004) between the bodies of
/// its two nodes. Node 1 is the attachment point on the first body, node 2 on the
/// second; the element frame is fixed to the first body.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledSpring {
    pub id: u32,
    pub nodes: [NodeRef; 2],
    /// Element axes at t = 0 as the columns of a rotation matrix (element -> global).
    /// Default: the global axes.
    pub frame: Matrix3<f64>,
    /// Symmetric stiffness on (relative translation, relative rotation vector) in the
    /// element frame: forces and moments on the second body are -K q - C q' (the moment
    /// through J^-T(psi), conjugate to the rotation vector: `elements::relative_motion`).
    pub stiffness: Matrix6<f64>,
    pub damping: Matrix6<f64>,
}

/// The six degrees of freedom of a disc in its frame, in this order: shear along x
/// (anterior +), shear along y (lateral), axial along z (tension +), rotation about x
/// (lateral flexion), about y (flexion +), about z (axial rotation).
pub const DISC_DOF_NAMES: [&str; 6] = [
    "shear_x",
    "shear_y",
    "axial",
    "lateral_flexion",
    "flexion",
    "axial_rotation",
];

/// Response of one disc degree of freedom to its displacement X (force or moment Y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DiscResponse {
    /// Y = a X + b X^2 for X >= 0 (`positive` = [a, b]) and Y = -(a |X| + b X^2) for
    /// X < 0 (`negative`): the seed's experimental curve fits, each side separately.
    Fit {
        positive: [f64; 2],
        negative: [f64; 2],
    },
    /// Y = scale * curve(X), the curve over both signs of X.
    Tabulated { curve: usize, scale: f64 },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscDof {
    pub response: DiscResponse,
    /// Linear viscous coefficient on the rate of this degree of freedom.
    pub damping: f64,
}

impl Default for DiscDof {
    /// A free degree of freedom: no stiffness, no damping.
    fn default() -> Self {
        DiscDof {
            response: DiscResponse::Fit {
                positive: [0.0; 2],
                negative: [0.0; 2],
            },
            damping: 0.0,
        }
    }
}

/// Intervertebral disc from experimental curve fits (seed 000), acting on the relative
/// displacement and rotation of two geometric centres in the disc's frame, which is
/// fixed to the first (lower) body.
#[derive(Debug, Clone, PartialEq)]
pub struct Disc {
    pub id: u32,
    pub nodes: [NodeRef; 2],
    /// Disc axes at t = 0 (columns, disc -> global). Default: the global axes.
    pub frame: Matrix3<f64>,
    /// Laws in the order of `DISC_DOF_NAMES`.
    pub dofs: [DiscDof; 6],
}

/// Three-parameter viscoelastic solid (seed 004): spring k1 parallel to dashpot c (the
/// Kelvin part) in series with spring k2, along the line of its two nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct ViscoelasticLink {
    pub id: u32,
    pub nodes: [NodeRef; 2],
    pub k1: f64,
    pub k2: f64,
    pub c: f64,
    /// Ligament: never pushes.
    pub tension_only: bool,
    /// Free length (resolved from the geometry when the card leaves it blank).
    pub free_length: f64,
}

/// Enderle's linear muscle (seed 001) along the line of its two nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct Muscle {
    pub id: u32,
    pub nodes: [NodeRef; 2],
    /// Series elastic stiffness K_SE.
    pub k_se: f64,
    /// Length-tension stiffness K_LT.
    pub k_lt: f64,
    /// Viscosities B1 (parallel) and B2 (series).
    pub b1: f64,
    pub b2: f64,
    /// Active-state tension F(t); `None`: passive (F = 0).
    pub active: Option<TimeFunction>,
    /// Rest length (resolved from the geometry when the card leaves it blank).
    pub free_length: f64,
}

/// The boundary of a hydrodynamic element's fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FluidShape {
    /// Hexahedron with bilinear faces through eight nodes in the LS-DYNA order (1-2-3-4
    /// the bottom face counter-clockwise seen from the top, 5-6-7-8 above them).
    /// Repeated nodes give a wedge (1 2 3 3 4 5 6 6) or a tetrahedron (1 2 3 3 4 4 4 4).
    /// Any of the nodes may share a body.
    Hexahedron { nodes: [NodeRef; 8] },
    /// Cylinder between two end plates: node 1 the centre of plate 1 (the cylinder's
    /// axis through it along normal 1), node 2 the centre of plate 2; each plate's
    /// normal is fixed to its node's body (the two nodes on different bodies).
    Cylinder {
        nodes: [NodeRef; 2],
        /// Unit plate normals at t = 0 (global axes), normal 1 pointing into the fluid,
        /// normal 2 roughly along normal 1.
        normals: [Vec3; 2],
        /// Cross-section area of the cylinder (normal to its axis), length^2.
        area: f64,
    },
}

impl Hydrodynamic {
    /// The element's nodes in order (8 for a hexahedron, 2 for a cylinder).
    pub fn nodes(&self) -> &[NodeRef] {
        match &self.shape {
            FluidShape::Hexahedron { nodes } => nodes,
            FluidShape::Cylinder { nodes, .. } => nodes,
        }
    }
}

/// The shape of an elastic surface's patch, given by nodes on one body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PatchShape {
    /// Infinite plane through three nodes.
    Plane,
    /// The triangle of three nodes.
    Triangle,
    /// The planar, convex quadrilateral of four nodes (in order around it), taken as
    /// the triangles (1, 2, 3) and (1, 3, 4).
    Quadrilateral,
}

impl PatchShape {
    /// Number of nodes that define the patch.
    pub fn nodes(self) -> usize {
        match self {
            PatchShape::Plane | PatchShape::Triangle => 3,
            PatchShape::Quadrilateral => 4,
        }
    }
}

/// Pressure of the fluid on its compressive volume strain c = (V0 - V) / V0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BulkResponse {
    /// p = K c, K the bulk modulus (pressure units).
    Linear { bulk_modulus: f64 },
    /// p = scale * curve(c).
    Tabulated { curve: usize, scale: f64 },
}

/// A closed fluid-filled volume (the nucleus of a disc, the abdominal viscera) whose
/// pressure pushes on the bodies around it (`elements::hydrodynamic`).
#[derive(Debug, Clone, PartialEq)]
pub struct Hydrodynamic {
    pub id: u32,
    pub shape: FluidShape,
    pub response: BulkResponse,
    /// Bulk viscosity C: viscous pressure -C (dV/dt) / V0 (pressure times time).
    /// Default 0.
    pub viscosity: f64,
    /// The fluid cannot pull: no pressure at volumes above V0, total pressure >= 0.
    /// Default false.
    pub compression_only: bool,
    /// Reference (zero-pressure) volume V0, length^3: resolved from the geometry at
    /// t = 0 when the card leaves it blank; a smaller value pre-pressurises the fluid.
    pub reference_volume: f64,
}

/// Normal force of a contact as a function of the penetration d > 0 (before damping).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PenetrationLaw {
    /// N = k d (force per length).
    Linear { stiffness: f64 },
    /// N = scale * curve(d) (the curve's values at d <= 0 are not used).
    Tabulated { curve: usize, scale: f64 },
}

/// An elastic surface: a rigid patch on the body of its nodes, front side where the
/// normal n = (x2 - x1) x (x3 - x1) points (reversed with `reversed`; for a
/// quadrilateral n = (x3 - x1) x (x4 - x2), the same side for a planar one). A
/// contact node behind the front plane and over the patch is pushed out along n by
/// N = law(d) + c d' (clipped at zero: the surface never pulls), with Coulomb friction
/// mu N against its slip velocity, regularised below `stick_velocity`
/// (docs/theory.md, section 17).
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    pub id: u32,
    pub shape: PatchShape,
    /// `shape.nodes()` nodes, all on one body.
    pub patch: Vec<NodeRef>,
    pub reversed: bool,
    pub law: PenetrationLaw,
    /// Damping c on the penetration rate (force per velocity). Default 0.
    pub damping: f64,
    /// Coulomb friction coefficient mu (dimensionless). Default 0.
    pub friction: f64,
    /// Slip speed v_s below which friction is viscous, mu N v_t / v_s (velocity, > 0).
    /// Default 1e-3 in the user's units (1 mm/s in m and s or in mm and ms).
    pub stick_velocity: f64,
}

/// Default slip speed of the friction's regularised stick zone.
pub const DEFAULT_STICK_VELOCITY: f64 = 1e-3;

/// One contact pair: a node (on another body than the patch) that may touch a surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    pub id: u32,
    /// Index into `Elements::surfaces`.
    pub surface: usize,
    pub node: NodeRef,
}

/// What a joint leaves free between its two bodies (`Joint::frame` gives its axes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Ball and socket: the points stay together, every rotation is free.
    Spherical,
    /// Hinge: the points stay together and the bodies turn only about the joint z axis.
    Revolute,
    /// Slides along and turns about the joint z axis (of the first body).
    Cylindrical,
    /// Cross joint (Hooke): the points stay together; the first body's joint x axis and
    /// the second body's joint y axis stay perpendicular (the relative twist about z is
    /// blocked, the two bendings are free).
    Universal,
    /// Rigid connection: all six relative motions blocked.
    Welded,
}

/// Penalty joint (seed 000: joints as stiff spring-dampers) between two bodies: node 1
/// on the first body, node 2 on the second, at one place at t = 0. Units: the user's
/// consistent units (force / length, moment / radian, and their rates).
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub id: u32,
    pub nodes: [NodeRef; 2],
    pub kind: JointKind,
    /// Joint axes at t = 0 (columns x, y, z; joint -> global); they turn with each body.
    /// Default: the global axes.
    pub frame: Matrix3<f64>,
    /// Penalty stiffness of the blocked translations (force per length).
    pub translational_stiffness: f64,
    /// Penalty stiffness of the blocked rotations (moment per radian, at small angles).
    /// Unused by a spherical joint.
    pub rotational_stiffness: f64,
    /// Dampers on the rates of the same constraints (force per velocity, moment per
    /// angular velocity). Default 0.
    pub translational_damping: f64,
    pub rotational_damping: f64,
}

/// Actuated leg between two nodes: an axial penalty spring-damper whose rest length
/// follows L0 + stroke(t), so the leg's length follows a prescribed elongation.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    pub id: u32,
    pub nodes: [NodeRef; 2],
    /// Axial penalty stiffness (force per length) and damping (force per velocity) on
    /// L - L(t) and L' - dL/dt.
    pub stiffness: f64,
    pub damping: f64,
    /// Prescribed elongation (length) vs time; `None`: a passive leg held at L0.
    pub stroke: Option<TimeFunction>,
    /// Length at zero stroke (resolved from the geometry when the card leaves it blank).
    pub free_length: f64,
}
