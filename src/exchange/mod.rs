//! Results in the formats other tools read: OpenSim storage files of body kinematics
//! (`opensim`) and ISO-MME test folders (`iso_mme`). docs/exchange.md describes them.

pub mod iso_mme;
pub mod opensim;
