//! `hsm-plot`, the graphics package: pictures of a run from its plot file and CSV
//! results, with no rerun of the analysis. Configurations (bodies, nodes, every
//! element as a line, bone outlines) in side, front, top and oblique views, sheets of
//! frames at several times, GIF animations, time-history plots over measured data and
//! corridors, and ParaView export. docs/plotting.md describes the program.

pub mod animation;
pub mod canvas;
pub mod configuration;
pub mod corridor;
pub mod error;
pub mod font;
pub mod history;
pub mod key;
pub mod outline;
pub mod overlay;
pub mod paraview;
pub mod rated;
pub mod scene;
pub mod series;
pub mod sheet;
pub mod text;
pub mod view;

pub use canvas::{Canvas, Picture};
pub use error::PlotError;
