//! Deformable elements. One module per family; each family stores its elements
//! together and computes their forces in one loop over the group. The axial springs
//! have their own tuned loop in the solver; every other family goes through
//! `family::ElementFamily`.

pub mod actuator;
pub mod beam;
pub mod bulk_law;
pub mod contact_law;
pub mod coupled_spring;
pub mod cylinder_volume;
pub mod disc;
pub mod disc_law;
pub mod family;
pub mod hexahedron_volume;
pub mod hydrodynamic;
pub mod joint;
pub mod joint_terms;
pub mod muscle;
pub mod muscle_element;
pub mod relative_motion;
pub mod relaxation;
pub mod spring;
pub mod surface;
pub mod surface_patch;
#[cfg(test)]
mod test_rng;
pub mod three_parameter;
pub mod viscoelastic_link;

use crate::model::{Model, NodeRef};
use family::ElementFamily;

/// The model's element families beyond the axial springs, in a fixed order, each
/// present only if the model has elements of it. `point_of` gives a node's point index.
pub fn families(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Vec<Box<dyn ElementFamily>> {
    let families: Vec<Box<dyn ElementFamily>> = vec![
        // The order of `Elements`, `State::elements`, elements.csv and the listing.
        Box::new(beam::BeamFamily::new(model, point_of)),
        Box::new(coupled_spring::CoupledSpringFamily::new(model, point_of)),
        Box::new(disc::DiscFamily::new(model, point_of)),
        Box::new(viscoelastic_link::ViscoelasticLinkFamily::new(
            model, point_of,
        )),
        Box::new(muscle_element::MuscleFamily::new(model, point_of)),
        Box::new(hydrodynamic::HydrodynamicFamily::new(model, point_of)),
        Box::new(surface::SurfaceFamily::new(model, point_of)),
        Box::new(joint::JointFamily::new(model, point_of)),
        Box::new(actuator::ActuatorFamily::new(model, point_of)),
    ];
    families.into_iter().filter(|f| !f.is_empty()).collect()
}
