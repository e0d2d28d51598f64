//! Result writers: listing, CSV time histories, plot file. They see only the
//! `Model`, the `Summary` and `State` snapshots the solver hands them.

use crate::model::Model;
use crate::state::{Due, State, Summary, Termination};
use std::io;

/// Receives the run as it goes. The solver calls `begin` once, `record` at every
/// instant some output is due (and at t = 0 with every output due), and `finish`
/// once with the last state, also when the run fails, so nothing written is lost.
pub trait ResultSink {
    fn begin(&mut self, model: &Model, summary: &Summary) -> io::Result<()>;
    fn record(&mut self, state: &State, due: Due) -> io::Result<()>;
    fn finish(&mut self, state: &State, termination: &Termination) -> io::Result<()>;
}
