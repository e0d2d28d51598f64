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
use hsm::elements::family::rotation_of;
use hsm::model::{
    Actuator, AppliedLoad, Extrapolation, Joint, JointKind, Mat3, Model, NodeRef, Vec3,
};
use hsm::solver::CentralDifference;
use nalgebra::{Matrix6, Vector6};

const H: f64 = 0.01;
const PAYLOAD: f64 = 300.0;
const K_LEG: f64 = 1e7;
const K_JOINT: f64 = 2e7;

struct Segment {
    model: Model,
    /// Fixed (L2) and moving (L1) ends of each spring, then of each leg.
    springs: Vec<(Vec3, Vec3, f64)>,
    legs: Vec<(Vec3, Vec3, f64, f64)>,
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
    let mut springs = Vec::new();
    let rs = 0.141 / (2.0 * std::f64::consts::PI);
    for j in 0..3 {
        let lo = polar(rs, 120.0 * j as f64, 0.0);
        for up_deg in [60.0 + 120.0 * j as f64, 60.0 + 120.0 * ((j + 2) % 3) as f64] {
            let up = polar(rs, up_deg, H);
            let (a, b) = (mb.node(l2, lo), mb.node(l1, up));
            mb.spring(a, b, 2e5, 10.0);
            springs.push((lo, up, 2e5));
        }
    }
    mb.spring(NodeRef::Primary(l2), NodeRef::Primary(l1), 3e5, 10.0);
    springs.push((Vec3::zeros(), Vec3::new(0.0, 0.0, H), 3e5));
    // Legs A1-A4 counterclockwise; A1 and A4 driven, A2 and A3 free.
    let ramp = mb.curve(&[0.0, 0.01], &[0.0, stroke], Extrapolation::Hold);
    let ra = 0.016;
    let mut legs = Vec::new();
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
        legs.push((lo, up, k, if driven { stroke } else { 0.0 }));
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
    Segment {
        model: mb.build(),
        springs,
        legs,
    }
}

/// L1's loads (force, moment about its centre) at displacement u and rotation vector
/// theta of L1, and the element tensions there: every element's exact axial law
/// T = k (L - L0 - e) at the displaced geometry, the two joint penalties in series
/// (KT / 2 on X and Y of the centre: C's centre carries no other load), the payload.
fn loads_on_l1(s: &Segment, q: &Vector6<f64>) -> (Vector6<f64>, Vec<f64>, Vec<f64>, Vec3) {
    let u = Vec3::new(q[0], q[1], q[2]);
    let r = rotation_of(&Vec3::new(q[3], q[4], q[5]));
    let centre = Vec3::new(0.0, 0.0, H) + u;
    let mut total = Vector6::new(0.0, 0.0, -PAYLOAD, 0.0, 0.0, 0.0);
    let mut axial = |lo: &Vec3, up: &Vec3, k: f64, e: f64| {
        let arm = r * (up - Vec3::new(0.0, 0.0, H));
        let d = centre + arm - lo;
        let t = k * (d.norm() - (up - lo).norm() - e);
        let f = -t * d.normalize();
        let m = arm.cross(&f);
        total += Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z);
        t
    };
    let springs = s
        .springs
        .iter()
        .map(|(lo, up, k)| axial(lo, up, *k, 0.0))
        .collect();
    let legs = s
        .legs
        .iter()
        .map(|(lo, up, k, e)| axial(lo, up, *k, *e))
        .collect();
    let joint = -0.5 * K_JOINT * Vec3::new(u.x, u.y, 0.0);
    total += Vector6::new(joint.x, joint.y, 0.0, 0.0, 0.0, 0.0);
    (total, springs, legs, joint)
}

/// The static equilibrium of L1 from the geometry (Newton on its six degrees of
/// freedom, the Jacobian by central differences): the spring and leg tensions and the
/// joint force on L1.
fn equilibrium(s: &Segment) -> (Vec<f64>, Vec<f64>, Vec3) {
    let mut q = Vector6::zeros();
    for _ in 0..50 {
        let (res, ..) = loads_on_l1(s, &q);
        if res.norm() < 1e-9 * PAYLOAD {
            break;
        }
        let h = 1e-9;
        let mut jac = Matrix6::zeros();
        for c in 0..6 {
            let mut dq = Vector6::zeros();
            dq[c] = h;
            let col = (loads_on_l1(s, &(q + dq)).0 - loads_on_l1(s, &(q - dq)).0) / (2.0 * h);
            jac.set_column(c, &col);
        }
        q -= jac.lu().solve(&res).expect("the segment is stable");
    }
    let (res, springs, legs, joint) = loads_on_l1(s, &q);
    assert!(
        res.norm() < 1e-9 * PAYLOAD,
        "Newton did not converge: {res:?}"
    );
    (springs, legs, joint)
}

/// Settles the segment; returns the largest difference of the spring, leg and joint
/// forces from the static analysis (over the payload), and the residual of L1's force
/// balance.
fn run(stroke: f64) -> (f64, f64) {
    let s = segment(stroke);
    let mut cd = CentralDifference::new(&s.model, 1e-5);
    while cd.time() < 0.3 {
        cd.step();
    }
    let (tensions, legs, joint) = equilibrium(&s);
    let mut on_l1 = Vec3::new(0.0, 0.0, -PAYLOAD);
    let mut worst = 0.0f64;
    for (i, t) in tensions.iter().enumerate() {
        let out = cd.spring_out(i);
        // Springs run from L2 to L1: the force on L1 is minus that on the first point.
        on_l1 -= out.force_vector;
        worst = worst.max((out.force - t).abs() / PAYLOAD);
    }
    let families = cd.families();
    let (joints, actuators) = (&families[0], &families[1]);
    assert_eq!((joints.name(), actuators.name()), ("joint", "actuator"));
    let mut out = vec![0.0; actuators.channels().len()];
    for (i, t) in legs.iter().enumerate() {
        on_l1 += actuators.point_loads(i, 1).0;
        actuators.output(i, &mut out);
        worst = worst.max((out[5] - t).abs() / PAYLOAD);
    }
    let reaction = joints.point_loads(1, 1).0;
    on_l1 += reaction;
    worst = worst.max((reaction - joint).norm() / PAYLOAD);
    println!(
        "stroke {stroke:e} m: joint reaction on L1 {:.6?} N (static analysis {:.6?}); legs {legs:.4?} N; springs {tensions:.4?} N",
        reaction.as_slice(),
        joint.as_slice(),
    );
    println!(
        "  largest force error against the static analysis {worst:.1e} of the payload; force balance residual {:.1e} N",
        on_l1.norm()
    );
    (worst, on_l1.norm())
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
