//! Deformable elements. One module per family; each family stores its elements
//! together and computes their forces in one loop over the group.

pub mod disc_law;
pub mod muscle;
pub mod relaxation;
pub mod spring;
pub mod three_parameter;
