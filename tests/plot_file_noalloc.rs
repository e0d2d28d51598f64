//! The plot file writer with element families (version 2) allocates nothing per
//! `record` in the steady state, as the solver's time loop requires (the pattern of
//! tests/output_noalloc.rs: a counting allocator, one test in this binary).

mod output_common;
use hsm::output::ResultSink;
use hsm::output::plotfile::PlotWriter;
use hsm::state::{FamilyOutput, Termination};
use output_common::*;
use std::io::{BufWriter, Write};

mod alloc_counter;
use alloc_counter::*;

/// Counts the bytes written, so the test knows the buffer was flushed many times.
struct Counter(usize);
impl Write for Counter {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0 += b.len();
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

#[test]
fn record_with_element_families_allocates_nothing() {
    let (m, layout) = model_with_muscle();
    let states: Vec<_> = (0..500)
        .map(|k| {
            let mut s = state(k);
            s.elements.push(FamilyOutput {
                name: "muscle",
                prefix: "MU",
                ids: vec![701],
                channels: &MUSCLE_CHANNELS,
                values: vec![k as f64, 0.4],
            });
            s
        })
        .collect();
    let mut w = PlotWriter::new(BufWriter::new(Counter(0)));
    w.begin_with_layouts(&m, &layout).unwrap();
    w.record(&states[0], ALL).unwrap();
    // This thread's count: the harness's main thread allocates at times of its own.
    let before = mine();
    for s in &states[1..] {
        w.record(s, ALL).unwrap();
    }
    let after = mine();
    w.finish(&states[499], &Termination::Normal).unwrap();
    assert_eq!(
        after - before,
        0,
        "record allocated {} times",
        after - before
    );
    let written = w.into_inner().into_inner().map_err(|_| ()).unwrap().0;
    assert!(
        written > 8192 * 10,
        "the BufWriter was flushed many times: {written} bytes"
    );
}
