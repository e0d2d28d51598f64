//! The Runge-Kutta loop (MODE RK) allocates nothing between its first and its last
//! output: a counting global allocator watches the run of the peer hexapod chain N = 8
//! (hundreds of accepted steps, each six force evaluations, with rejections) and of the
//! chain of every element family.

use hsm::model::{Analysis, Model, RungeKuttaRequest};

mod alloc_counter;
use alloc_counter::*;

/// Counts this thread's allocations at the first and at the last record.
struct Probe {
    first: Option<usize>,
    last: usize,
    records: usize,
}

impl hsm::output::ResultSink for Probe {
    fn begin(&mut self, _: &Model, _: &hsm::state::Summary) -> std::io::Result<()> {
        Ok(())
    }
    fn record(&mut self, _: &hsm::state::State, _: hsm::state::Due) -> std::io::Result<()> {
        self.records += 1;
        let now = mine();
        self.first.get_or_insert(now);
        self.last = now;
        Ok(())
    }
    fn finish(
        &mut self,
        _: &hsm::state::State,
        _: &hsm::state::Termination,
    ) -> std::io::Result<()> {
        Ok(())
    }
}

fn allocations(mut model: Model) -> (usize, usize) {
    model.solution.analysis = Analysis::RungeKutta(RungeKuttaRequest::default());
    let mut probe = Probe {
        first: None,
        last: 0,
        records: 0,
    };
    hsm::solver::run(&model, &mut probe, &mut |_, _| {}).unwrap();
    (probe.last - probe.first.unwrap(), probe.records)
}

#[test]
fn runge_kutta_loop_allocates_nothing() {
    let (n, records) = allocations(hsm::builder::hexapod_chain(8, 1e-5, 101));
    println!("chain: {records} records, {n} allocations between the first and the last");
    assert!(records > 100, "{records}");
    assert_eq!(n, 0, "the RK loop allocated {n} times");
    let (n, records) = allocations(hsm::builder::element_chain(
        4,
        hsm::builder::ElementKind::All,
    ));
    println!("every family: {records} records, {n} allocations");
    assert!(records > 10, "{records}");
    assert_eq!(
        n, 0,
        "the RK loop with element families allocated {n} times"
    );
}
