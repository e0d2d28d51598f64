//! The time loop allocates nothing: a counting global allocator sees no allocation
//! during steps of the explicit solver, serial or with the parallel element loops.

use hsm::builder::hexapod_chain;
use hsm::solver::CentralDifference;
use std::sync::atomic::Ordering;

mod alloc_counter;
use alloc_counter::*;

#[test]
fn time_loop_allocates_nothing_serial_or_parallel() {
    let mut model = hexapod_chain(8, 1e-5, 101);
    // A cross section around the top body: its loads are summed in `fill_state`.
    let top = model.bodies.len() - 1;
    model.sections.push(hsm::model::CrossSection {
        id: 1,
        title: String::new(),
        side_a: vec![top],
        side_b: (0..top).collect(),
        point: hsm::model::NodeRef::Primary(top),
        frame: hsm::model::Mat3::identity(),
        body_axes: true,
    });
    let mut s = CentralDifference::new(&model, 1e-5);
    let mut state = s.new_state();
    s.step();
    // This thread's allocations only: the test harness's main thread allocates at
    // times of its own, which a global count would race against.
    let before = mine();
    for _ in 0..2000 {
        s.step();
    }
    s.fill_state(&mut state);
    let _ = s.energies();
    let serial = mine() - before;
    assert_eq!(serial, 0, "serial steps allocated {serial} times");

    // The parallel element loops, once the pool runs. (One test function: the counter
    // is global, and tests run side by side would count each other.)
    let model = hexapod_chain(24, 1e-5, 101);
    let mut s = CentralDifference::new(&model, 1e-5);
    s.set_parallel(true);
    let pool = two_thread_pool();
    let n = parallel_allocations(&pool, 500, 2000, || s.step());
    assert_eq!(n, 0, "parallel steps allocated {n} times");

    // The whole run loop (output scheduling, instability checks, snapshots) between the
    // first record and the finish, with a sink that itself allocates nothing.
    struct Probe {
        at_first_record: Option<usize>,
        at_finish: usize,
        records: usize,
    }
    impl hsm::output::ResultSink for Probe {
        fn begin(&mut self, _: &hsm::model::Model, _: &hsm::state::Summary) -> std::io::Result<()> {
            Ok(())
        }
        fn record(&mut self, _: &hsm::state::State, _: hsm::state::Due) -> std::io::Result<()> {
            self.records += 1;
            if self.at_first_record.is_none() {
                self.at_first_record = Some(ALLOCATIONS.load(Ordering::SeqCst));
            }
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
    let model = hexapod_chain(8, 1e-5, 101);
    let mut probe = Probe {
        at_first_record: None,
        at_finish: 0,
        records: 0,
    };
    // The loop ends at the last progress report; the end-of-run report after it (the
    // step notes, formatted once) may allocate.
    let end_of_loop = std::cell::Cell::new(0);
    let mut progress = |_, _| end_of_loop.set(ALLOCATIONS.load(Ordering::SeqCst));
    hsm::solver::run(&model, &mut probe, &mut progress).unwrap();
    probe.at_finish = end_of_loop.get();
    assert!(probe.records > 500);
    let n = probe.at_finish - probe.at_first_record.unwrap();
    assert_eq!(n, 0, "the run loop allocated {n} times");
    // The same with every element family (their evaluation, commit, outputs, and the
    // tangents the step re-estimate takes every StepPolicy::recheck_every steps).
    let model = hsm::builder::element_chain(4, hsm::builder::ElementKind::All);
    let mut probe = Probe {
        at_first_record: None,
        at_finish: 0,
        records: 0,
    };
    hsm::solver::run(&model, &mut probe, &mut progress).unwrap();
    probe.at_finish = end_of_loop.get();
    // dt (about 4e-4) exceeds the output interval: a record every step.
    assert!(probe.records > 200, "{} records", probe.records);
    let n = probe.at_finish - probe.at_first_record.unwrap();
    assert_eq!(
        n, 0,
        "the run loop with element families allocated {n} times"
    );
}
