//! decks/lumbar_parallel_segment.hsm (seed 002's lumbar segment as a parallel
//! manipulator: *JOINT and *ACTUATOR) read and run: after the 300 N step payload and the
//! 1 mm actuation of A1 and A4 settle (0.3 s), the spring, leg and joint forces on L1
//! balance the payload, and each equals the static analysis of L1 computed from the
//! deck's geometry (tests/lumbar_common).

mod lumbar_common;

use std::path::Path;

#[test]
fn lumbar_parallel_segment_deck_balances_the_payload_and_matches_the_static_analysis() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/lumbar_parallel_segment.hsm");
    let model = hsm::deck::read_file(&path)
        .unwrap_or_else(|e| panic!("{e:?}"))
        .model;
    assert_eq!(model.elements.joints.len(), 2);
    assert_eq!(model.elements.actuators.len(), 4);
    let dt = model.solution.dt.expect("the deck gives DT");
    let (worst, residual) = lumbar_common::settle_and_compare(&model, dt, model.solution.end_time);
    assert!(residual < 1e-6 * 300.0, "{residual:e}");
    assert!(worst < 1e-5, "{worst:e}");
}
