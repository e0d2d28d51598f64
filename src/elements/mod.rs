//! Deformable elements. `registry` is the table of every family (the axial springs
//! included); each family lives in its own folder (its family type, kernel and law
//! files). The axial springs have their own tuned loop in the solver
//! (`spring::SpringGroup`); every other family is a `kernel::KernelFamily` over its
//! element kernel and reaches the solver as a `family::ElementFamily`.
//!
//! Shared by several families: `family` (the trait, kinematics, loads, tangents, the
//! axial helpers), `kernel` (the loop they share), `relative_motion` (the spring6 and
//! disc kinematics) and `relaxation` (the viscoelastic and muscle updates).

pub mod actuator;
pub mod beam;
pub mod coupled_spring;
pub mod disc;
pub mod family;
pub mod hydrodynamic;
pub mod joint;
pub mod kernel;
pub mod muscle;
pub mod registry;
pub mod relative_motion;
pub mod relaxation;
pub mod spring;
pub mod surface;
#[cfg(test)]
mod test_rng;
pub mod viscoelastic_link;

// The paths the law and geometry modules had before the families got their folders.
pub use disc::law as disc_law;
pub use hydrodynamic::{bulk_law, cylinder_volume, hexahedron_volume};
pub use joint::terms as joint_terms;
pub use muscle as muscle_element;
pub use surface::{contact_law, patch as surface_patch};
pub use viscoelastic_link::three_parameter;

pub use registry::{FamilyKind, families};
