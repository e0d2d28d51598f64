//! Penalty joints (seed 000: joints as stiff spring-dampers; issue 4) and their kernels
//! against closed forms:
//! - every joint type's free motions are free (large rotation about a revolute axis,
//!   slide along a cylindrical axis, the two bendings of a universal joint: zero load,
//!   zero damping) and its blocked ones resisted with the closed-form penalty
//!   (k d, k sin(phi) for the energy k (1 - cos phi), k sin(t) cos(t) for a twist t of a
//!   cross joint);
//! - the tangent against central finite differences at general deformed moving states;
//! - serial and parallel evaluation give the same bits;
//! - a pendulum on a spherical joint swings with the exact large-amplitude period
//!   T = 4 sqrt(l/g) K(sin^2(theta0/2)) (compound pendulum: l = I_pivot / (m l_cg));
//! - a revolute joint keeps its axis under a transverse load: the reaction equals the
//!   load and the tilt is asin(M / KR);
//! - the critical step of a mass on a spherical joint is 2 / sqrt(k / m).

use hsm::analytic::pendulum_period;
use hsm::builder::ModelBuilder;
use hsm::elements::family::{ElementFamily, KinematicsBuffers, numerical_tangent, rotation_of};
use hsm::elements::joint::JointFamily;
use hsm::model::{Joint, JointKind, Mat3, Model, NodeRef, Vec3};
use hsm::solver::CentralDifference;

const KINDS: [JointKind; 5] = [
    JointKind::Spherical,
    JointKind::Revolute,
    JointKind::Cylindrical,
    JointKind::Universal,
    JointKind::Welded,
];

/// Channel indices of the joint family.
const GAP: usize = 3;
const MISALIGNMENT: usize = 4;
const FORCE: usize = 6;
const MOMENT: usize = 9;

fn joint(kind: JointKind, frame: Mat3, k: (f64, f64), c: (f64, f64)) -> Joint {
    Joint {
        id: 1,
        nodes: [NodeRef::Primary(0), NodeRef::Primary(1)],
        kind,
        frame,
        translational_stiffness: k.0,
        rotational_stiffness: k.1,
        translational_damping: c.0,
        rotational_damping: c.1,
    }
}

/// A family of the given joints between points 0 and 1 (each its own body).
fn family(joints: Vec<Joint>) -> JointFamily {
    let mut mb = ModelBuilder::new("joint kernel", 1.0, Some(1e-3));
    mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.elements().joints = joints;
    let model = mb.build();
    JointFamily::new(&model, &|n| match n {
        NodeRef::Primary(i) => i,
        NodeRef::Secondary(_) => unreachable!(),
    })
}

/// Loads [f1, m1, f2, m2] of joint 0 at `k`.
fn loads(f: &mut JointFamily, k: &KinematicsBuffers) -> [Vec3; 4] {
    f.evaluate(&k.view());
    let l = f.end_loads(0);
    [l.force[0], l.moment[0], l.force[1], l.moment[1]]
}

fn largest(l: &[Vec3; 4]) -> f64 {
    l.iter().map(|v| v.amax()).fold(0.0, f64::max)
}

/// A frame that is not the global axes.
fn tilted_frame() -> Mat3 {
    rotation_of(&Vec3::new(0.4, -0.7, 0.2))
}

#[test]
fn free_motions_of_every_joint_type_carry_no_load() {
    let e0 = tilted_frame();
    let (x, y, z) = (
        e0.column(0).into_owned(),
        e0.column(1).into_owned(),
        e0.column(2),
    );
    let z = z.into_owned();
    let ra = rotation_of(&Vec3::new(-1.1, 0.5, 2.0));
    let mut worst = 0.0f64;
    for kind in KINDS {
        let mut f = family(vec![joint(kind, e0, (1e6, 3e3), (50.0, 2.0))]);
        let mut k = KinematicsBuffers::at_rest(&[Vec3::new(0.1, 0.2, 0.3); 2]);
        k.turn[0] = ra;
        k.omega[0] = Vec3::new(3.0, -2.0, 1.0);
        k.turn[1] = ra;
        k.omega[1] = k.omega[0];
        // A rigid rotation of the pair about the joint point: always free.
        let mut states = vec![k.clone()];
        let free_axis = |k: &mut KinematicsBuffers, axis: &Vec3, angle: f64, rate: f64| {
            // Relative rotation about a body-1 axis (given at t = 0), body 2 spinning
            // about it relative to body 1.
            let a = ra * axis;
            k.turn[1] = rotation_of(&(angle * a)) * ra;
            k.omega[1] = k.omega[0] + rate * a;
        };
        match kind {
            JointKind::Spherical => {
                let mut s = k.clone();
                s.turn[1] = rotation_of(&Vec3::new(2.0, 1.0, -0.5)) * ra;
                s.omega[1] = Vec3::new(-7.0, 4.0, 9.0);
                states.push(s);
            }
            JointKind::Revolute => {
                let mut s = k.clone();
                free_axis(&mut s, &z, 2.5, 11.0);
                states.push(s);
            }
            JointKind::Cylindrical => {
                let mut s = k.clone();
                free_axis(&mut s, &z, -2.9, 6.0);
                // Slid 0.3 along the axis, sliding at 2 along it (relative to the
                // point of body 1 there, which the spin of body 1 carries).
                let a = ra * z;
                s.pos[1] += 0.3 * a;
                s.vel[1] = s.vel[0] + s.omega[0].cross(&(0.3 * a)) + 2.0 * a;
                states.push(s);
            }
            JointKind::Universal => {
                // Bend about body 1's x axis, then about body 2's y axis.
                let mut s = k.clone();
                let (ax, by) = (ra * x, ra * y);
                let r1 = rotation_of(&(0.8 * ax));
                let b2 = r1 * by;
                s.turn[1] = rotation_of(&(-1.2 * b2)) * r1 * ra;
                s.omega[1] = s.omega[0] + 3.0 * ax - 5.0 * b2;
                states.push(s);
            }
            JointKind::Welded => {}
        }
        for s in &states {
            let l = loads(&mut f, s);
            let e = largest(&l);
            println!("{kind:?}: largest load of a free motion {e:.1e}");
            worst = worst.max(e);
        }
    }
    // Against loads of order 1e3 per unit of motion.
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn blocked_motions_are_resisted_with_the_closed_form_penalty() {
    let (kt, kr) = (2.0e6, 4.0e3);
    let e0 = tilted_frame();
    let (x, z) = (e0.column(0).into_owned(), e0.column(2).into_owned());
    let at = Vec3::new(0.3, -0.1, 0.2);
    let close = |a: Vec3, b: Vec3| (a - b).norm() <= 1e-12 * b.norm().max(1.0);
    for kind in KINDS {
        let mut f = family(vec![joint(kind, e0, (kt, kr), (0.0, 0.0))]);
        // Translation of node 2 across the axis by 1e-3 along x: force -kt d on body 2.
        let mut k = KinematicsBuffers::at_rest(&[at, at + 1e-3 * x]);
        let l = loads(&mut f, &k);
        assert!(close(l[2], -kt * 1e-3 * x), "{kind:?}: {:?}", l[2]);
        assert!(close(l[0], kt * 1e-3 * x));
        k.pos[1] = at;
        // A rotation of body 2 by phi about the joint x axis (blocked except by the
        // spherical and the universal joint).
        let phi = 0.3;
        k.turn[1] = rotation_of(&(phi * x));
        let l = loads(&mut f, &k);
        let expected = match kind {
            JointKind::Spherical | JointKind::Universal => Vec3::zeros(),
            // Energy kr (1 - cos phi), also for the welded joint's triad.
            _ => -kr * phi.sin() * x,
        };
        assert!(
            close(l[3], expected),
            "{kind:?}: {:?} vs {expected:?}",
            l[3]
        );
        assert!(close(l[2], Vec3::zeros()));
        // A twist t about z: blocked by the universal (kr sin t cos t) and the welded
        // joint (kr sin t); free for the others.
        let t = 0.4;
        k.turn[1] = rotation_of(&(t * z));
        let l = loads(&mut f, &k);
        let expected = match kind {
            JointKind::Universal => -kr * t.sin() * t.cos() * z,
            JointKind::Welded => -kr * t.sin() * z,
            _ => Vec3::zeros(),
        };
        assert!(
            close(l[3], expected),
            "{kind:?}: {:?} vs {expected:?}",
            l[3]
        );
        println!("{kind:?}: blocked loads as the closed forms to 1e-12");
    }
}

#[test]
fn tangent_matches_finite_differences_for_every_joint_type() {
    let e0 = tilted_frame();
    let mut worst = 0.0f64;
    for kind in KINDS {
        for big in [false, true] {
            let mut f = family(vec![joint(kind, e0, (1e5, 2e3), (30.0, 4.0))]);
            let mut k = KinematicsBuffers::at_rest(&[
                Vec3::new(0.1, 0.2, 0.3),
                Vec3::new(0.1 + 2e-3, 0.2 - 1e-3, 0.3 + 3e-3),
            ]);
            k.turn[0] = rotation_of(&Vec3::new(-1.1, 0.5, 2.0));
            let relative = if big {
                Vec3::new(0.9, -1.3, 0.6)
            } else {
                Vec3::new(0.02, -0.03, 0.01)
            };
            k.turn[1] = rotation_of(&relative) * k.turn[0];
            k.vel = vec![Vec3::new(0.3, -0.2, 0.5), Vec3::new(-0.4, 0.7, 0.1)];
            k.omega = vec![Vec3::new(3.0, -2.0, 1.0), Vec3::new(-1.0, 4.0, 2.5)];
            let t = f.tangent(0, &k.view());
            // h = 1e-5: the loads are linear in the velocities, so the damping's
            // difference is rounding alone (it fell tenfold from h = 1e-6), while the
            // stiffness' truncation stays below 1e-9.
            let n = numerical_tangent(&mut f, 0, &k, 1e-5);
            for (a, b, what) in [
                (&t.stiffness, &n.stiffness, "stiffness"),
                (&t.damping, &n.damping, "damping"),
            ] {
                // Each 3x3 block against its own size (the rotation blocks are 50 times
                // smaller than the translation blocks), blocks of rounding noise
                // against the whole.
                let mut e = 0.0f64;
                for r in 0..4 {
                    for c in 0..4 {
                        let (x, y) = (
                            a.view((3 * r, 3 * c), (3, 3)),
                            b.view((3 * r, 3 * c), (3, 3)),
                        );
                        let size = y.amax().max(1e-6 * b.amax());
                        e = e.max((x - y).amax() / size);
                    }
                }
                println!("{kind:?} (large rotation {big}): {what} relative error {e:.1e}");
                worst = worst.max(e);
            }
        }
    }
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn serial_and_parallel_evaluation_give_the_same_bits() {
    let n = 700;
    let joints: Vec<Joint> = (0..n)
        .map(|i| Joint {
            id: i as u32 + 1,
            ..joint(KINDS[i % 5], tilted_frame(), (1e5, 2e3), (30.0, 4.0))
        })
        .collect();
    let mut f = family(joints);
    let mut k = KinematicsBuffers::at_rest(&[Vec3::zeros(), Vec3::new(1e-3, 2e-3, -1e-3)]);
    k.turn[1] = rotation_of(&Vec3::new(0.2, 0.1, -0.3));
    k.omega[1] = Vec3::new(1.0, 2.0, 3.0);
    k.vel[1] = Vec3::new(0.1, 0.0, -0.2);
    let view = k.view();
    let serial_power = f.evaluate(&view);
    let serial: Vec<_> = (0..n).map(|i| f.end_loads(i)).collect();
    let energy = f.energy();
    let parallel_power = f.evaluate(&hsm::elements::family::Kinematics {
        parallel: true,
        ..view
    });
    assert_eq!(serial_power.to_bits(), parallel_power.to_bits());
    assert_eq!(energy.to_bits(), f.energy().to_bits());
    for (i, s) in serial.iter().enumerate() {
        assert_eq!(*s, f.end_loads(i));
    }
}

/// A fixed anchor (body 0) and a body at `centre` joined to it at `pivot` by `j`
/// (node 1 the anchor's node at the pivot, node 2 the body's).
fn anchored(title: &str, dt: f64, end: f64, centre: Vec3, mass: f64, inertia: f64) -> ModelBuilder {
    let mut mb = ModelBuilder::new(title, end, Some(dt));
    let anchor = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[anchor].fixed = [true; 6];
    mb.body(centre, mass, inertia * Mat3::identity());
    mb
}

fn add_joint(mb: &mut ModelBuilder, pivot: Vec3, j: Joint) {
    let a = mb.node(0, pivot);
    let b = mb.node(1, pivot);
    mb.elements().joints.push(Joint { nodes: [a, b], ..j });
}

fn output(cd: &CentralDifference, family: usize, i: usize) -> Vec<f64> {
    let f = &cd.families()[family];
    let mut out = vec![0.0; f.channels().len()];
    f.output(i, &mut out);
    out
}

#[test]
fn pendulum_on_a_spherical_joint_swings_with_the_exact_large_amplitude_period() {
    // A compound pendulum: mass 1 at l = 1 below the pivot, radius of gyration 0.1
    // about its centre, released from rest at 90 degrees; equivalent simple length
    // I_pivot / (m l) = 1.01.
    let (m, l, g, r) = (1.0, 1.0, 9.81, 0.1);
    let theta0 = std::f64::consts::FRAC_PI_2;
    let dt = 1e-4;
    let mut mb = anchored(
        "pendulum",
        dt,
        10.0,
        Vec3::new(l * theta0.sin(), 0.0, -l * theta0.cos()),
        m,
        m * r * r,
    );
    mb.model.solution.gravity = Vec3::new(0.0, 0.0, -g);
    // The penalty's rotational mode about the body's centre, sqrt(kt (1/m + l^2/I)),
    // is 1.4e4 rad/s: dt = 1e-4 is inside the stability limit 2 / omega.
    let kt = 2e6;
    add_joint(
        &mut mb,
        Vec3::zeros(),
        joint(
            JointKind::Spherical,
            Mat3::identity(),
            (kt, 0.0),
            (0.0, 0.0),
        ),
    );
    let model = mb.build();
    let mut cd = CentralDifference::new(&model, dt);
    // Upward crossings of x = 0 after the first swing, interpolated in time.
    let (mut crossings, mut prev) = (Vec::new(), cd.x[1].x);
    let mut largest_gap = 0.0f64;
    while crossings.len() < 3 && cd.time() < 10.0 {
        cd.step();
        let x = cd.x[1].x;
        if prev < 0.0 && x >= 0.0 {
            let t = cd.time() - dt * x / (x - prev);
            crossings.push(t);
        }
        prev = x;
        largest_gap = largest_gap.max(output(&cd, 0, 0)[GAP]);
    }
    let measured = 0.5 * (crossings[2] - crossings[0]);
    let exact = pendulum_period(l + r * r / l, g, theta0);
    let e = (measured - exact).abs() / exact;
    println!(
        "period {measured:.6} s, exact {exact:.6} s, relative error {e:.1e}; largest gap {largest_gap:.2e} m"
    );
    // The gap is at most m (g + v^2 / l) / kt = 3 mg / kt.
    assert!(largest_gap < 3.0 * m * g / kt * 1.01, "{largest_gap:e}");
    // The penalty lengthens the pendulum by up to 3 m g / kt (at the bottom): the
    // period grows by about half the mean stretch over l; bounded here by the whole
    // largest stretch over l (measured 8.2e-6 against this 1.5e-5).
    let bound = 3.0 * m * g / (kt * l);
    println!("bound from the penalty's stretch {bound:.1e}");
    assert!(crossings.len() == 3 && e < bound, "{e:e}");
}

#[test]
fn revolute_joint_keeps_its_axis_under_a_transverse_load() {
    // Hinge about z at the origin; a 1 kg arm with its centre 0.1 m out along x under
    // gravity along -z (across the arm, along the hinge axis: it bends the axis). After
    // the dampers settle the joint carries the load: force (0, 0, m g) and couple
    // (0, -m g l, 0) on the arm, the axis tilted by asin(m g l / KR), the pivot offset
    // m g / KT. The arm also spins freely about the hinge axis.
    let (m, l, g, i_cg): (f64, f64, f64, f64) = (1.0, 0.1, 9.81, 1e-3);
    let (kt, kr): (f64, f64) = (1e6, 1e3);
    let i_pivot = i_cg + m * l * l;
    // Dampers well inside the explicit limit: the pivot's damper acts on the arm's
    // rotation about its centre with c l^2 / I_cg, times dt = 0.1.
    let (ct, cr) = (100.0, 2.0 * (kr * i_pivot).sqrt());
    let dt = 1e-4;
    let mut mb = anchored("hinge", dt, 1.0, Vec3::new(l, 0.0, 0.0), m, i_cg);
    mb.model.solution.gravity = Vec3::new(0.0, 0.0, -g);
    add_joint(
        &mut mb,
        Vec3::zeros(),
        joint(JointKind::Revolute, Mat3::identity(), (kt, kr), (ct, cr)),
    );
    let spin = 2.0;
    mb.model.bodies[1].angular_velocity = Vec3::new(0.0, 0.0, spin);
    mb.model.bodies[1].velocity = Vec3::new(0.0, spin * l, 0.0);
    let model = mb.build();
    let mut cd = CentralDifference::new(&model, dt);
    for _ in 0..5000 {
        cd.step();
    }
    let out = output(&cd, 0, 0);
    let force = Vec3::new(out[FORCE], out[FORCE + 1], out[FORCE + 2]);
    let moment = Vec3::new(out[MOMENT], out[MOMENT + 1], out[MOMENT + 2]);
    // The arm has turned about z by spin * t (plus the tilt); the couple resists the
    // bending moment of gravity about the pivot, r x F with r the arm's current radius,
    // plus the centripetal force m spin^2 l towards the axis.
    let r = cd.x[1];
    let weight = Vec3::new(0.0, 0.0, -m * g);
    let centripetal = -m * spin * spin * Vec3::new(r.x, r.y, 0.0);
    let expected_force = centripetal - weight;
    let expected_moment = -(r.cross(&-expected_force));
    let ef = (force - expected_force).norm() / (m * g);
    let em = (moment - expected_moment).norm() / (m * g * l);
    let tilt = (m * g * l / kr).asin();
    let et = (out[MISALIGNMENT] - tilt).abs() / tilt;
    let omega_z = cd.omega[1].z;
    println!(
        "reaction force error {ef:.1e} of mg, couple error {em:.1e} of mgl, tilt {:.4e} rad vs {tilt:.4e} ({et:.1e}), spin {omega_z:.6} rad/s",
        out[MISALIGNMENT]
    );
    assert!(ef < 2e-3 && em < 2e-3, "{ef:e} {em:e}");
    assert!(et < 1e-2, "{et:e}");
    // The free rotation keeps its speed (no damping on it).
    assert!((omega_z - spin).abs() < 1e-3 * spin, "{omega_z}");
}

#[test]
fn critical_step_of_a_mass_on_a_spherical_joint_is_two_over_omega() {
    // The joint at the centre of the body: a mass on three springs kt, omega = sqrt(kt / m).
    let (m, kt) = (2.0, 8e6);
    let mut mb = anchored("joint step", 1e-5, 0.01, Vec3::zeros(), m, 0.01);
    add_joint(
        &mut mb,
        Vec3::zeros(),
        joint(
            JointKind::Spherical,
            Mat3::identity(),
            (kt, 0.0),
            (0.0, 0.0),
        ),
    );
    let model: Model = mb.build();
    let est = hsm::solver::timestep::estimate(&model);
    let exact = 2.0 / (kt / m).sqrt();
    let (es, ee) = (
        (est.system - exact).abs() / exact,
        (est.element - exact).abs() / exact,
    );
    println!(
        "system {:.6e} s, element {:.6e} s, exact {exact:.6e} s: errors {es:.1e}, {ee:.1e}",
        est.system, est.element
    );
    assert!(es < 1e-6 && ee < 1e-6, "{es:e} {ee:e}");
    assert_eq!(est.limiting_family, Some(("joint", 1)));
}
