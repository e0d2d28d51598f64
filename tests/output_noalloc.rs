//! The solver's time loop must allocate nothing: `record` on every writer, in the
//! steady state, must not touch the heap. Checked with a counting allocator.

mod output_common;
use hsm::output::{OutputFolder, ResultSink};
use hsm::state::Termination;
use output_common::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn record_allocates_nothing_in_the_steady_state() {
    let dir = temp_dir("noalloc");
    let mut f = OutputFolder::create(&dir, "two_body").unwrap();
    f.begin(&model(), &summary()).unwrap();
    let states: Vec<_> = (0..500).map(state).collect();
    f.record(&states[0], ALL).unwrap(); // warm-up
    let before = ALLOCS.load(Ordering::Relaxed);
    // Enough rows to fill and flush every BufWriter several times.
    for s in &states[1..] {
        f.record(s, ALL).unwrap();
    }
    let after = ALLOCS.load(Ordering::Relaxed);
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
