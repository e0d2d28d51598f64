//! The solver's time loop must allocate nothing: `record` on every writer, in the
//! steady state, must not touch the heap. Checked with a counting allocator.

mod output_common;
use hsm::output::{OutputFolder, ResultSink};
use hsm::state::Termination;
use output_common::*;

mod alloc_counter;
use alloc_counter::*;

#[test]
fn record_allocates_nothing_in_the_steady_state() {
    let dir = temp_dir("noalloc");
    let mut f = OutputFolder::create(&dir, "two_body").unwrap();
    f.begin(&model(), &summary()).unwrap();
    let states: Vec<_> = (0..500).map(state).collect();
    f.record(&states[0], ALL).unwrap(); // warm-up
    // This thread's count: the harness's main thread allocates at times of its own.
    let before = mine();
    // Enough rows to fill and flush every BufWriter several times.
    for s in &states[1..] {
        f.record(s, ALL).unwrap();
    }
    let after = mine();
    f.finish(&states[499], &Termination::Normal).unwrap();
    assert_eq!(
        after - before,
        0,
        "record allocated {} times",
        after - before
    );
    let csv = std::fs::read_to_string(dir.join("bodies.csv")).unwrap();
    assert_eq!(csv.lines().count(), 501);
    assert!(
        csv.len() > 8192 * 4,
        "the test must flush the BufWriter more than once"
    );
}
