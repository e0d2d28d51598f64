//! A result sink for tests that run a deck end to end: it keeps every state with CSV
//! output due, and how the run ended.
#![allow(dead_code)]

use hsm::model::Model;
use hsm::output::ResultSink;
use hsm::state::{Due, State, Summary, Termination};

#[derive(Default)]
pub struct Capture {
    pub states: Vec<State>,
    pub ended: Option<Termination>,
}

impl ResultSink for Capture {
    fn begin(&mut self, _: &Model, _: &Summary) -> std::io::Result<()> {
        Ok(())
    }
    fn record(&mut self, state: &State, due: Due) -> std::io::Result<()> {
        if due.csv {
            self.states.push(state.clone());
        }
        Ok(())
    }
    fn finish(&mut self, _: &State, t: &Termination) -> std::io::Result<()> {
        self.ended = Some(t.clone());
        Ok(())
    }
}
