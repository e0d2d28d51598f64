//! The lumbar segment of seed 002 (Ceccarelli et al., the lumbar spine as a multi-module
//! parallel manipulator): platform L1 over platform L2 (fixed), seven spring-dampers
//! (0.2 MN/m, the central one 0.3 MN/m, all 10 N s/m), four actuated legs A1-A4 with
//! spherical ends (axial legs), and the passive central leg: a bar C on a cylindrical
//! joint along z on L2 and a spherical joint at L1's centre, so L1's centre cannot move
//! along X or Y. A 300 N step payload at L1's centre; then A1 and A4 lengthen 1 mm (the
//! seed's actuation; A2 and A3 move freely: zero leg stiffness).
//!
//! The seed gives the topology and the stiffnesses, not the geometry; assumed here (SI):
//! platforms 10 mm apart; the six outer springs as a hexapod (lower ends on L2 at
//! 0, 120, 240 degrees, upper ends on L1 at 60, 180, 300 degrees, radius 22.4 mm: the
//! L4 endplate's 141 mm circumference); the legs at 45, 135, 225, 315 degrees, radius
//! 16 mm on L2, leaning 5 degrees inwards; L1 0.1 kg, C 0.01 kg; leg penalty 1e7 N/m,
//! joint penalty 2e7 N/m.
//!
//! Checks, after the dampers settle (0.3 s): the spring, leg and joint forces on L1
//! balance the payload (measured residual 2e-7 N); each force equals a static analysis
//! of L1's six degrees of freedom computed here from the geometry (Newton on the exact
//! axial laws at the displaced geometry, the two joint penalties in series: KT / 2 on X
//! and Y of the centre), to 1e-5 of the payload (measured 7e-10 and 2e-9). A
//! first-order analysis K q = F (K = sum k b b^T) is not enough here: the legs' preload
//! over their 10 mm length adds a geometric stiffness T / L of a few per cent of the
//! springs' lateral stiffness (it was tried: 2.3e-2 and 5.3e-2 of the payload).

use hsm::builder::ModelBuilder;
use hsm::model::{
    Actuator, AppliedLoad, Extrapolation, Joint, JointKind, Mat3, Model, NodeRef, Vec3,
};

mod lumbar_common;

const H: f64 = 0.01;
const PAYLOAD: f64 = 300.0;
const K_LEG: f64 = 1e7;
const K_JOINT: f64 = 2e7;

struct Segment {
    model: Model,
}

fn polar(r: f64, deg: f64, z: f64) -> Vec3 {
    let a = deg.to_radians();
    Vec3::new(r * a.cos(), r * a.sin(), z)
}

fn segment(stroke: f64) -> Segment {
    let dt = 1e-5;
    let mut mb = ModelBuilder::new("lumbar parallel segment", 0.08, Some(dt));
    let l2 = mb.body(Vec3::zeros(), 0.1, Mat3::identity() * 2e-5);
    mb.model.bodies[l2].fixed = [true; 6];
    let l1 = mb.body(
        Vec3::new(0.0, 0.0, H),
        0.1,
        Mat3::from_diagonal(&Vec3::new(2e-5, 2e-5, 4e-5)),
    );
    let c = mb.body(Vec3::new(0.0, 0.0, H), 0.01, Mat3::identity() * 1e-6);
    let rs = 0.141 / (2.0 * std::f64::consts::PI);
    for j in 0..3 {
        let lo = polar(rs, 120.0 * j as f64, 0.0);
        for up_deg in [60.0 + 120.0 * j as f64, 60.0 + 120.0 * ((j + 2) % 3) as f64] {
            let up = polar(rs, up_deg, H);
            let (a, b) = (mb.node(l2, lo), mb.node(l1, up));
            mb.spring(a, b, 2e5, 10.0);
        }
    }
    mb.spring(NodeRef::Primary(l2), NodeRef::Primary(l1), 3e5, 10.0);
    // Legs A1-A4 counterclockwise; A1 and A4 driven, A2 and A3 free.
    let ramp = mb.curve(&[0.0, 0.01], &[0.0, stroke], Extrapolation::Hold);
    let ra = 0.016;
    for (i, deg) in [45.0, 135.0, 225.0, 315.0].into_iter().enumerate() {
        let lo = polar(ra, deg, 0.0);
        let up = polar(ra - H * 5f64.to_radians().tan(), deg, H);
        let driven = i == 0 || i == 3;
        let (a, b) = (mb.node(l2, lo), mb.node(l1, up));
        let k = if driven { K_LEG } else { 0.0 };
        mb.elements().actuators.push(Actuator {
            id: i as u32 + 1,
            nodes: [a, b],
            stiffness: k,
            damping: if driven { 20.0 } else { 0.0 },
            stroke: driven.then(|| ModelBuilder::function(ramp)),
            free_length: (up - lo).norm(),
        });
    }
    // The passive central leg: C slides on L2 along z (cylindrical), L1 turns on C
    // (spherical), both at L1's centre.
    let centre = Vec3::new(0.0, 0.0, H);
    let joint = |id, kind, nodes| Joint {
        id,
        nodes,
        kind,
        frame: Mat3::identity(),
        translational_stiffness: K_JOINT,
        rotational_stiffness: 1.0,
        translational_damping: 20.0,
        rotational_damping: 1e-3,
    };
    let (a, b) = (mb.node(l2, centre), mb.node(c, centre));
    mb.elements()
        .joints
        .push(joint(1, JointKind::Cylindrical, [a, b]));
    let (a, b) = (mb.node(c, centre), mb.node(l1, centre));
    mb.elements()
        .joints
        .push(joint(2, JointKind::Spherical, [a, b]));
    let step = mb.curve(&[0.0, 1.0], &[1.0, 1.0], Extrapolation::Hold);
    mb.model.loads.push(AppliedLoad {
        node: NodeRef::Primary(l1),
        dof: 2,
        function: hsm::model::TimeFunction {
            value_scale: -PAYLOAD,
            ..ModelBuilder::function(step)
        },
    });
    Segment { model: mb.build() }
}

/// Settles the segment (0.3 s) and compares it with the static analysis.
fn run(stroke: f64) -> (f64, f64) {
    println!("stroke {stroke:e} m");
    lumbar_common::settle_and_compare(&segment(stroke).model, 1e-5, 0.3)
}

#[test]
fn payload_step_on_the_parallel_segment_balances_and_matches_the_linear_analysis() {
    let (worst, residual) = run(0.0);
    assert!(residual < 1e-6 * PAYLOAD, "{residual:e}");
    assert!(worst < 1e-5, "{worst:e}");
}

#[test]
fn actuating_a1_and_a4_by_one_millimetre_balances_the_payload() {
    let (worst, residual) = run(1e-3);
    assert!(residual < 1e-6 * PAYLOAD, "{residual:e}");
    assert!(worst < 1e-5, "{worst:e}");
}
