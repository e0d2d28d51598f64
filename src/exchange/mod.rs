//! Results in the formats other tools read: OpenSim storage files of body kinematics
//! (`opensim`). docs/exchange.md describes them.

pub mod opensim;
