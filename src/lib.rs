//! hsm: head-spine crash model. Rigid bodies (bones) joined by deformable elements
//! (soft tissue), driven by crash pulses, integrated by explicit central difference.
//!
//! Data flow: `deck` (text -> `Model`) -> `solver` (Model -> stream of `State`)
//! -> `output` (listing, CSV, plot file).

pub mod analytic;
pub mod builder;
pub mod curve;
pub mod deck;
pub mod elements;
pub mod exchange;
pub mod fit;
pub mod limits;
pub mod model;
pub mod numeric;
pub mod output;
pub mod plot;
pub mod solver;
pub mod state;
pub mod study;
pub mod yardsticks;
