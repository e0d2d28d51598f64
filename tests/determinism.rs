//! Results with several threads equal those with one, bit for bit (fenris's habit of
//! asserting serial and parallel results equal): the parallel element loop writes one
//! slot per spring and gathers each point's forces in spring order, the same order in
//! which the serial loop scatters them.

use hsm::builder::hexapod_chain;
use hsm::solver::CentralDifference;

fn run(parallel: bool, steps: usize) -> hsm::state::State {
    let model = hexapod_chain(24, 1e-5, 1001);
    let mut s = CentralDifference::new(&model, 1e-5);
    s.set_parallel(parallel);
    for _ in 0..steps {
        s.step();
    }
    let mut state = s.new_state();
    s.fill_state(&mut state);
    state
}

#[test]
fn parallel_element_loops_equal_serial_bit_for_bit() {
    let serial = run(false, 5000);
    for threads in [2, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let parallel = pool.install(|| run(true, 5000));
        // PartialEq on f64 fields: every value identical (and none NaN, or this would fail).
        assert!(serial == parallel, "{threads} threads differ from one");
    }
    // And the run did something: the head has moved.
    assert!(serial.bodies[24].position.x.abs() > 0.0 || serial.bodies[10].position.x.abs() > 1e-6);
}
