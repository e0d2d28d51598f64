//! The curve-fit disc element ("disc", seed 000) between two vertebrae: imposed relative
//! motions of the upper vertebra's geometric centre reproduce each of the seed's nine
//! fitted curves through the element, two-sided motions differ as fitted, symmetric
//! ones are odd, tabulated responses and per-dof damping act as given, rigid motion
//! gives no load, the tangent is the derivative of the loads, and a bilinear axial
//! oscillation through the time loop has its closed-form period.
//!
//! Seed 000 (Suh) gives the form of the fits, Y = a X + b X^2 per motion and side, but no
//! coefficient values. The values here are of the order of a cervical motion segment,
//! except the linear compression term: seed 002's Table 2, 1.472 MN/m (lumbar L2/L3,
//! the one published disc stiffness among the seeds).

mod relative_common;

use hsm::elements::disc::DiscFamily;
use hsm::elements::disc_law::{AXIAL, AXIAL_ROTATION, FLEXION, LATERAL_FLEXION, SHEAR_X, SHEAR_Y};
use hsm::elements::family::{ElementFamily, EndLoads, KinematicsBuffers, numerical_tangent};
use hsm::model::{
    DISC_DOF_NAMES, Disc, DiscDof, DiscResponse, Extrapolation, Mat3, Model, NodeRef, Vec3,
};
use hsm::solver::CentralDifference;
use nalgebra::Vector6;
use relative_common::*;
use std::f64::consts::PI;

fn fit(positive: [f64; 2], negative: [f64; 2], damping: f64) -> DiscDof {
    DiscDof {
        response: DiscResponse::Fit { positive, negative },
        damping,
    }
}

/// The six laws (N, m, rad): positive X is anterior shear, right lateral shear,
/// tension, lateral flexion, flexion, axial rotation.
fn laws() -> [DiscDof; 6] {
    let mut d = [DiscDof::default(); 6];
    d[SHEAR_X] = fit([6.0e4, 2.0e6], [4.0e4, 1.0e6], 50.0);
    d[SHEAR_Y] = fit([5.0e4, 1.5e6], [5.0e4, 1.5e6], 40.0);
    d[AXIAL] = fit([1.0e5, 5.0e6], [1.472e6, 2.0e8], 300.0);
    d[LATERAL_FLEXION] = fit([0.6, 8.0], [0.6, 8.0], 0.01);
    d[FLEXION] = fit([0.5, 6.0], [0.9, 12.0], 0.01);
    d[AXIAL_ROTATION] = fit([0.4, 3.0], [0.4, 3.0], 0.008);
    d
}

/// The seed's nine motions: name, degree of freedom, sign of X.
const NINE_MOTIONS: [(&str, usize, f64); 9] = [
    ("flexion", FLEXION, 1.0),
    ("extension", FLEXION, -1.0),
    ("lateral flexion", LATERAL_FLEXION, 1.0),
    ("axial rotation", AXIAL_ROTATION, 1.0),
    ("lateral shear", SHEAR_Y, 1.0),
    ("anterior shear", SHEAR_X, 1.0),
    ("posterior shear", SHEAR_X, -1.0),
    ("tension", AXIAL, 1.0),
    ("compression", AXIAL, -1.0),
];

/// Lower vertebra (body 0) and upper vertebra (body 1), geometric centres 15 mm apart
/// along the disc axis, centres of gravity off them; the disc frame tilted 20 degrees
/// in the sagittal plane (lordosis).
struct Segment {
    pair: Pair,
    frame: Mat3,
}

impl Segment {
    fn new() -> Self {
        let frame = rot(Vec3::y(), 0.35);
        let lower = Vec3::new(0.002, 0.0, 0.001);
        Segment {
            pair: Pair {
                centre: [
                    Vec3::new(-0.004, 0.001, -0.003),
                    Vec3::new(-0.006, -0.001, 0.017),
                ],
                point: [lower, lower + 0.015 * frame.column(2)],
            },
            frame,
        }
    }

    fn model(&self, dofs: [DiscDof; 6]) -> Model {
        let (mut mb, nodes) = self.pair.builder(0.25, Mat3::identity() * 2e-4);
        mb.elements().discs.push(Disc {
            id: 34,
            nodes,
            frame: self.frame,
            dofs,
        });
        mb.build()
    }

    fn axis(&self, d: usize) -> Vec3 {
        self.frame.column(d % 3).into_owned()
    }

    /// The upper vertebra moved by X along (d < 3) or about (d >= 3) disc axis d, the
    /// rotation about its geometric centre; `rate` the same motion's velocity.
    fn imposed(&self, d: usize, x: f64, rate: f64) -> KinematicsBuffers {
        let mut m = [BodyMotion::rest(); 2];
        let e = self.axis(d);
        if d < 3 {
            m[1].shift = x * e;
            m[1].v = rate * e;
        } else {
            let centre_arm = self.pair.centre[1] - self.pair.point[1];
            m[1].turn = rot(e, x);
            m[1].shift = m[1].turn * centre_arm - centre_arm;
            m[1].w = rate * e;
            m[1].v = (rate * e).cross(&(m[1].turn * centre_arm));
        }
        self.pair.kinematics(&m)
    }

    /// The load the upper vertebra feels, as the disc's resistance in disc axes
    /// (forces and moments reversed: positive against positive X).
    fn resistance(&self, l: &EndLoads) -> Vector6<f64> {
        let f = -self.frame.transpose() * l.force[1];
        let m = -self.frame.transpose() * l.moment[1];
        Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }
}

fn fit_value(dof: &DiscDof, x: f64) -> (f64, f64) {
    let DiscResponse::Fit { positive, negative } = dof.response else {
        unreachable!()
    };
    let [a, b] = if x >= 0.0 { positive } else { negative };
    let s = x.signum();
    (
        s * (a * x.abs() + b * x * x),
        0.5 * a * x * x + b * x.abs().powi(3) / 3.0,
    )
}

/// Seed 000: each of the nine motions (flexion, extension, lateral flexion, axial
/// rotation, lateral shear, anterior and posterior shear, tension, compression),
/// imposed alone on the upper vertebra, gives the load Y = a X + b X^2 of its own fit
/// (the side's a and b, sign of X) on the upper vertebra, nothing in the other five
/// degrees of freedom, the reaction on the lower vertebra (force and moment balance),
/// and the energy a X^2 / 2 + b |X|^3 / 3.
#[test]
fn each_of_the_nine_motions_reproduces_its_curve_through_the_element() {
    let seg = Segment::new();
    let dofs = laws();
    let model = seg.model(dofs);
    let mut family = DiscFamily::new(&model, &point_of);
    let mut worst: f64 = 0.0;
    for (name, d, sign) in NINE_MOTIONS {
        // Translations to 1 mm, rotations to 0.15 rad.
        let scales: [f64; 3] = if d < 3 {
            [1e-5, 2e-4, 1e-3]
        } else {
            [1e-3, 0.05, 0.15]
        };
        for x in scales.map(|s| sign * s) {
            let k = seg.imposed(d, x, 0.0);
            family.evaluate(&k.view());
            let l = family.end_loads(0);
            let got = seg.resistance(&l);
            let (y, w) = fit_value(&dofs[d], x);
            let err = (got[d] - y).abs() / y.abs();
            worst = worst.max(err);
            assert!(err < 1e-12, "{name} X = {x}: {} vs {y}", got[d]);
            // The other five stay at rest (to the rounding of the imposed motion, 1e-15 m
            // or rad) and carry only the load of that rounding.
            let mut out = [0.0; 13];
            family.output(0, &mut out);
            for other in (0..6).filter(|&o| o != d) {
                let stiffest =
                    (fit_value(&dofs[other], 1.0).0).max(-fit_value(&dofs[other], -1.0).0);
                assert!(
                    out[other].abs() < 1e-15,
                    "{name}: dof {other} moved {}",
                    out[other]
                );
                assert!(
                    got[other].abs() < 1e-15 * stiffest,
                    "{name}: dof {other} {}",
                    got[other]
                );
            }
            // Balance: the lower vertebra gets the opposite resultant and moment.
            let resultant = l.force[0] + l.force[1];
            let moment = k.pos[0].cross(&l.force[0])
                + k.pos[1].cross(&l.force[1])
                + l.moment[0]
                + l.moment[1];
            assert!(resultant.norm() <= 1e-12 * l.force[1].norm().max(1e-300));
            assert!(moment.norm() <= 1e-12 * (l.force[1].norm() * 0.02 + l.moment[1].norm()));
            assert!(
                (out[d] - x).abs() <= 1e-12 * x.abs(),
                "{name}: channel {}",
                DISC_DOF_NAMES[d]
            );
            assert!((out[6 + d] - y).abs() <= 1e-12 * y.abs());
            assert!(
                (out[12] - w).abs() <= 1e-12 * w,
                "{name}: energy {} vs {w}",
                out[12]
            );
            assert!((family.energy() - w).abs() <= 1e-12 * w);
        }
    }
    println!("largest relative error over the nine motions: {worst:.2e}");
}

/// Seed 000: flexion and extension follow their own fits (at 0.1 rad: 0.5 * 0.1 + 6 *
/// 0.01 = 0.11 N m against 0.9 * 0.1 + 12 * 0.01 = 0.21 N m), as do anterior and
/// posterior shear and tension and compression; lateral flexion, lateral shear and
/// axial rotation are the same both ways (the vertebrae's lateral symmetry): odd in X.
#[test]
fn flexion_and_extension_differ_and_symmetric_motions_are_odd() {
    let seg = Segment::new();
    let model = seg.model(laws());
    let mut family = DiscFamily::new(&model, &point_of);
    let mut load = |d: usize, x: f64| {
        family.evaluate(&seg.imposed(d, x, 0.0).view());
        seg.resistance(&family.end_loads(0))[d]
    };
    let (flexion, extension) = (load(FLEXION, 0.1), load(FLEXION, -0.1));
    assert!((flexion - 0.11).abs() < 1e-13 && (extension + 0.21).abs() < 1e-13);
    assert!(
        (load(SHEAR_X, 1e-3) - 62.0).abs() < 1e-10 && (load(SHEAR_X, -1e-3) + 41.0).abs() < 1e-10
    );
    assert!((load(AXIAL, 1e-3) - 105.0).abs() < 1e-9 && (load(AXIAL, -1e-3) + 1672.0).abs() < 1e-9);
    for d in [LATERAL_FLEXION, SHEAR_Y, AXIAL_ROTATION] {
        for x in if d < 3 { [3e-4, 1.2e-3] } else { [0.03, 0.12] } {
            let (p, n) = (load(d, x), load(d, -x));
            assert!((p + n).abs() <= 1e-12 * p.abs(), "dof {d}: {p} vs {n}");
        }
    }
}

/// A tabulated response Y = scale * curve(X) (Extrapolation::Linear outside), here on
/// the axial degree of freedom with a stiffer compression side: at each X the load is
/// the interpolated ordinate times the scale, the energy the exact trapezoid integral.
#[test]
fn tabulated_response_follows_its_curve_and_its_integral() {
    let seg = Segment::new();
    let (mut mb, nodes) = seg.pair.builder(0.25, Mat3::identity() * 2e-4);
    let curve = mb.curve(
        &[-2e-3, -1e-3, 0.0, 1e-3, 3e-3],
        &[-3000.0, -1000.0, 0.0, 150.0, 900.0],
        Extrapolation::Linear,
    );
    let mut dofs = laws();
    dofs[AXIAL] = DiscDof {
        response: DiscResponse::Tabulated { curve, scale: 1.2 },
        damping: 0.0,
    };
    mb.elements().discs.push(Disc {
        id: 1,
        nodes,
        frame: seg.frame,
        dofs,
    });
    let model = mb.build();
    let mut family = DiscFamily::new(&model, &point_of);
    // (X, curve(X), integral of the curve from 0 to X), by hand.
    let cases = [
        (5e-4, 75.0, 0.5 * 5e-4 * 75.0),
        (
            2e-3,
            525.0,
            0.5 * 1e-3 * 150.0 + 0.5 * 1e-3 * (150.0 + 525.0),
        ),
        (
            4e-3,
            1275.0,
            0.5 * 1e-3 * 150.0 + 0.5 * 2e-3 * 1050.0 + 0.5 * 1e-3 * (900.0 + 1275.0),
        ),
        (-1.5e-3, -2000.0, 0.5 * 1e-3 * 1000.0 + 0.5 * 5e-4 * 3000.0),
        (
            -2.5e-3,
            -4000.0,
            0.5 * 1e-3 * 1000.0 + 0.5 * 1e-3 * 4000.0 + 0.5 * 5e-4 * 7000.0,
        ),
    ];
    for (x, y, w) in cases {
        let mut k = seg.imposed(AXIAL, x, 0.0);
        k.curves = model.curves.clone();
        family.evaluate(&k.view());
        let got = seg.resistance(&family.end_loads(0))[AXIAL];
        assert!(
            (got - 1.2 * y).abs() <= 1e-11 * y.abs(),
            "X = {x}: {got} vs {}",
            1.2 * y
        );
        assert!(
            (family.energy() - 1.2 * w).abs() <= 1e-11 * w,
            "X = {x}: energy {}",
            family.energy()
        );
    }
}

/// Damping per degree of freedom: at zero relative displacement, a relative velocity
/// (or angular velocity about the geometric centre) along one disc axis gives the load
/// c_d dX/dt in that degree of freedom only, and the family reports the power c_d
/// (dX/dt)^2 it dissipates.
#[test]
fn damping_acts_per_degree_of_freedom() {
    let seg = Segment::new();
    let dofs = laws();
    let model = seg.model(dofs);
    let mut family = DiscFamily::new(&model, &point_of);
    for d in 0..6 {
        let rate = if d < 3 { 0.7 } else { -3.0 };
        let power = family.evaluate(&seg.imposed(d, 0.0, rate).view());
        let got = seg.resistance(&family.end_loads(0));
        let expected = dofs[d].damping * rate;
        assert!(
            (got[d] - expected).abs() <= 1e-12 * expected.abs(),
            "dof {d}: {} vs {expected}",
            got[d]
        );
        for o in (0..6).filter(|&o| o != d) {
            assert!(got[o].abs() <= 1e-12 * expected.abs());
        }
        assert!((power - expected * rate).abs() <= 1e-12 * power);
        assert_eq!(family.energy(), 0.0);
    }
}

/// Rigid motion of the two vertebrae together (large rotations about arbitrary axes,
/// translation, rigid velocity field) gives no load and no damper power.
#[test]
fn rigid_motion_of_the_segment_gives_no_load() {
    let seg = Segment::new();
    let model = seg.model(laws());
    let mut family = DiscFamily::new(&model, &point_of);
    for (axis, angle) in [
        (Vec3::new(0.3, -1.0, 0.4), 1.1),
        (Vec3::new(1.0, 1.0, 0.0), 2.9),
    ] {
        let r = rot(axis, angle);
        let (o, c) = (Vec3::new(0.1, 0.0, -0.05), Vec3::new(0.2, 0.3, -0.1));
        let (v, w) = (Vec3::new(1.0, 2.0, -0.5), Vec3::new(-5.0, 8.0, 2.0));
        let motion = [0, 1].map(|b| BodyMotion::rigid(seg.pair.centre[b], r, o, c, v, w));
        let power = family.evaluate(&seg.pair.kinematics(&motion).view());
        let l = family.end_loads(0);
        let worst = (0..2)
            .map(|e| l.force[e].norm().max(l.moment[e].norm() / 0.015))
            .fold(0.0, f64::max);
        // Against the compression stiffness times the centre distance: 2.2e4 N.
        assert!(worst < 1e-12 * 1.472e6 * 0.015, "loads {worst:e}");
        assert!(power.abs() < 1e-20 && family.energy().abs() < 1e-20);
    }
}

/// The tangent against central differences of the loads (`numerical_tangent`) at a
/// general deformed moving state, every degree of freedom away from its kink at 0 and
/// one tabulated degree of freedom away from its breakpoints.
#[test]
fn tangent_matches_finite_differences_at_a_deformed_moving_state() {
    let seg = Segment::new();
    let (mut mb, nodes) = seg.pair.builder(0.25, Mat3::identity() * 2e-4);
    let curve = mb.curve(
        &[-0.2, 0.0, 0.1, 0.3],
        &[-1.0, 0.0, 0.06, 0.4],
        Extrapolation::Linear,
    );
    let mut dofs = laws();
    dofs[AXIAL_ROTATION] = DiscDof {
        response: DiscResponse::Tabulated { curve, scale: 1.5 },
        damping: 0.008,
    };
    mb.elements().discs.push(Disc {
        id: 1,
        nodes,
        frame: seg.frame,
        dofs,
    });
    let model = mb.build();
    let mut family = DiscFamily::new(&model, &point_of);
    let r0 = rot(Vec3::new(0.2, 1.0, -0.4), 0.7);
    let motion = [
        BodyMotion {
            shift: Vec3::new(0.003, -0.001, 0.002),
            turn: r0,
            v: Vec3::new(0.1, 0.2, -0.3),
            w: Vec3::new(1.0, -2.0, 0.5),
        },
        BodyMotion {
            shift: Vec3::new(0.0035, -0.0004, 0.0016),
            turn: rot(Vec3::new(0.5, -1.0, 0.3), 0.2) * r0,
            v: Vec3::new(-0.1, 0.3, 0.2),
            w: Vec3::new(2.0, 1.0, -1.5),
        },
    ];
    let mut k = seg.pair.kinematics(&motion);
    k.curves = model.curves.clone();
    family.evaluate(&k.view());
    let mut q = [0.0; 13];
    family.output(0, &mut q);
    assert!(
        q[..6].iter().all(|x| x.abs() > 1e-4),
        "every dof off its kink: {q:?}"
    );
    assert!(q[AXIAL_ROTATION].abs() > 0.01 && (q[AXIAL_ROTATION] - 0.1).abs() > 0.01);
    let analytic = family.tangent(0, &k.view());
    let numeric = numerical_tangent(&mut family, 0, &k, 1e-6);
    let es = normalised_error(&analytic.stiffness, &numeric.stiffness);
    let ec = normalised_error(&analytic.damping, &numeric.damping);
    println!("disc tangent vs finite differences: stiffness {es:.2e}, damping {ec:.2e}");
    assert!(es < 1e-6 && ec < 1e-6, "stiffness {es:e}, damping {ec:e}");
}

/// Bilinear oscillator through the time loop: the upper vertebra moves along the disc
/// axis only, on linear tension (a_t) and compression (a_c) fits, started from rest
/// length with velocity v0. Each half cycle is a half period of its own spring, so the
/// period is T = pi (sqrt(m / a_t) + sqrt(m / a_c)) and the peaks are v0 sqrt(m / a_t)
/// in tension and v0 sqrt(m / a_c) in compression.
#[test]
fn bilinear_axial_oscillation_has_the_closed_form_period() {
    let (m, at, ac, v0) = (0.25, 1.0e5, 1.472e6, 0.2);
    let mut dofs = [DiscDof::default(); 6];
    dofs[AXIAL] = fit([at, 0.0], [ac, 0.0], 0.0);
    let seg = Segment {
        frame: Mat3::identity(),
        ..Segment::new()
    };
    let seg = Segment {
        pair: Pair {
            point: [
                seg.pair.point[0],
                seg.pair.point[0] + Vec3::new(0.0, 0.0, 0.015),
            ],
            ..seg.pair
        },
        ..seg
    };
    let mut model = seg.model(dofs);
    model.bodies[0].fixed = [true; 6];
    model.bodies[1].fixed = [true, true, false, true, true, true];
    model.bodies[1].velocity = Vec3::new(0.0, 0.0, v0);
    let period = PI * ((m / at).sqrt() + (m / ac).sqrt());
    let dt = period / 4000.0;
    let mut s = CentralDifference::new(&model, dt);
    let z0 = seg.pair.centre[1].z;
    let (mut peak, mut trough) = (0.0f64, 0.0f64);
    let mut crossings = vec![];
    let mut prev = 0.0;
    while s.time() < 3.2 * period {
        s.step();
        let z = s.x[1].z - z0;
        (peak, trough) = (peak.max(z), trough.min(z));
        if prev < 0.0 && z >= 0.0 {
            // Upward crossing, interpolated.
            crossings.push(s.time() - dt * z / (z - prev));
        }
        prev = z;
    }
    let measured = (crossings[2] - crossings[0]) / 2.0;
    let (e_period, e_peak, e_trough) = (
        (measured - period).abs() / period,
        (peak - v0 * (m / at).sqrt()).abs() / peak,
        (trough + v0 * (m / ac).sqrt()).abs() / trough.abs(),
    );
    println!(
        "bilinear period {e_period:.2e}, tension peak {e_peak:.2e}, compression peak {e_trough:.2e}"
    );
    assert!(
        e_period < 1e-6 && e_peak < 1e-6 && e_trough < 1e-6,
        "{e_period:e} {e_peak:e} {e_trough:e}"
    );
}

/// Free motion of the upper vertebra in all six degrees of freedom on the quadratic
/// fits, undamped: the disc's loads derive from its energy, so kinetic + disc energy is
/// conserved to the integrator's O(dt^2) (halving dt divides the error by about 4).
#[test]
fn free_motion_on_the_disc_conserves_energy() {
    let seg = Segment::new();
    let mut dofs = laws();
    for d in &mut dofs {
        d.damping = 0.0;
    }
    let run = |dt: f64| {
        let mut model = seg.model(dofs);
        model.bodies[0].fixed = [true; 6];
        model.bodies[1].velocity = Vec3::new(0.05, -0.04, 0.03);
        model.bodies[1].angular_velocity = Vec3::new(6.0, -8.0, 5.0);
        let mut s = CentralDifference::new(&model, dt);
        let e0 = s.kinetic_energy();
        let mut worst: f64 = 0.0;
        while s.time() < 0.1 {
            s.step();
            worst = worst.max(s.energies().balance_error.abs() / e0);
        }
        worst
    };
    let (e1, e2) = (run(2e-6), run(1e-6));
    println!(
        "disc energy error {e1:.2e} (dt 2e-6), {e2:.2e} (dt 1e-6), ratio {:.2}",
        e1 / e2
    );
    assert!(
        e1 < 1e-3 && (3.0..5.0).contains(&(e1 / e2)),
        "{e1:e} {e2:e}"
    );
}

/// Serial and parallel loops give identical bits: 600 discs between 1200 bodies in
/// arbitrary states.
#[test]
fn parallel_evaluation_gives_the_serial_bits() {
    let mut rng = Rng(77);
    let n = 600;
    let mut mb = hsm::builder::ModelBuilder::new("column", 1.0, Some(1e-5));
    for b in 0..2 * n {
        mb.body(
            Vec3::new(0.0, 0.0, 0.015 * b as f64),
            0.1,
            Mat3::identity() * 1e-4,
        );
    }
    for i in 0..n {
        mb.elements().discs.push(Disc {
            id: i as u32 + 1,
            nodes: [NodeRef::Primary(2 * i), NodeRef::Primary(2 * i + 1)],
            frame: rot(rng.vec(), rng.next()),
            dofs: laws(),
        });
    }
    let model = mb.build();
    let primary = |r: NodeRef| match r {
        NodeRef::Primary(b) => b,
        NodeRef::Secondary(_) => unreachable!(),
    };
    let mut family = DiscFamily::new(&model, &primary);
    let pos: Vec<Vec3> = model
        .bodies
        .iter()
        .map(|b| b.position + 1e-3 * rng.vec())
        .collect();
    let mut k = KinematicsBuffers::at_rest(&pos);
    for b in 0..2 * n {
        k.turn[b] = rot(rng.vec(), 0.1 * rng.next());
        k.vel[b] = 0.1 * rng.vec();
        k.omega[b] = rng.vec();
    }
    let serial_power = family.evaluate(&k.view());
    let serial: Vec<EndLoads> = (0..n).map(|i| family.end_loads(i)).collect();
    let serial_energy = family.energy();
    let mut view = k.view();
    view.parallel = true;
    let parallel_power = family.evaluate(&view);
    assert_eq!(serial_power.to_bits(), parallel_power.to_bits());
    assert_eq!(serial_energy.to_bits(), family.energy().to_bits());
    for (i, s) in serial.iter().enumerate() {
        assert_eq!(*s, family.end_loads(i), "element {i}");
    }
}
