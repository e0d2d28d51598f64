//! The surface family's loads and tangents at single states (issue 4, part 2):
//! - the exact (dual-number) tangent against central finite differences, on a rotated
//!   and spinning patch: normal law with damping, friction slipping, friction in the
//!   regularised stick zone, and a tabulated law;
//! - forces and moments balance exactly (the couple of the arm on the anchor);
//! - no force in front of the patch, nor behind it outside a triangle's or a
//!   quadrilateral's edges; k d n inside;
//! - contact found for every orientation of the patch: rotating the whole model at
//!   t = 0, or turning the patch body in the kinematics, rotates the force with it;
//! - serial and parallel evaluation give the same bits; evaluation, commit, stiffening
//!   and tangents allocate nothing.

use hsm::builder::ModelBuilder;
use hsm::elements::family::{
    ElementFamily, KinematicsBuffers, Tangent, numerical_tangent, rotation_of,
};
use hsm::elements::surface::SurfaceFamily;
use hsm::model::{Extrapolation, Mat3, Model, NodeRef, PatchShape, PenetrationLaw, Vec3};
use hsm::solver::points::PointSet;
use hsm::solver::timestep::initial_kinematics;

mod alloc_counter;

const K: f64 = 2.0e4;

/// Deterministic numbers in [-1, 1) (MMIX linear congruential generator).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn vec(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next())
    }
}

/// Patch body 0 (centre `c`) with the patch `vertices` (unit triangle or square in
/// z = 0 when `q` is the identity, rotated by q about the origin) and body 1 carrying
/// one contact node per entry of `contacts` (reference coordinates, rotated by q).
fn model(shape: PatchShape, q: &Mat3, contacts: &[Vec3], law: PenetrationLaw) -> Model {
    let mut mb = ModelBuilder::new("surface", 0.01, Some(1e-5));
    mb.body(q * Vec3::new(0.2, 0.2, -0.3), 2.0, Mat3::identity());
    mb.body(q * Vec3::new(0.3, 0.3, 0.2), 1.0, Mat3::identity());
    let square = [
        Vec3::zeros(),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
    ];
    let corners: &[Vec3] = match shape {
        PatchShape::Quadrilateral => &square,
        _ => &[square[0], square[1], square[3]],
    };
    let patch: Vec<NodeRef> = corners.iter().map(|v| mb.node(0, q * v)).collect();
    let s = mb.surface(shape, &patch, law, 30.0);
    for c in contacts {
        let n = mb.node(1, q * c);
        mb.contact(s, n);
    }
    mb.build()
}

fn family_and_state(model: &Model) -> (SurfaceFamily, KinematicsBuffers) {
    let points = PointSet::new(model, &vec![Mat3::identity(); model.bodies.len()]);
    let family = SurfaceFamily::new(model, &|n| points.index(n));
    (family, initial_kinematics(model, &points))
}

/// Moves every point of body `b` by the rigid motion x -> centre + r (x - centre) + t
/// with velocity v + w x (x - centre), and sets the body's turn and spin.
fn move_body(k: &mut KinematicsBuffers, b: u32, centre: Vec3, r: &Mat3, t: Vec3, v: Vec3, w: Vec3) {
    for p in 0..k.pos.len() {
        if k.point_body[p] == b {
            let x = centre + t + r * (k.pos[p] - centre);
            k.pos[p] = x;
            k.vel[p] = v + w.cross(&(x - centre - t));
        }
    }
    k.turn[b as usize] = r * k.turn[b as usize];
    k.omega[b as usize] = w;
}

fn relative_error(analytic: &Tangent, numeric: &Tangent) -> (f64, f64) {
    let ek = (&analytic.stiffness - &numeric.stiffness).norm() / analytic.stiffness.norm();
    let ec = (&analytic.damping - &numeric.damping).norm() / analytic.damping.norm().max(1e-300);
    (ek, ec)
}

/// A penetrating node on a rotated, spinning, translating patch, moving relative to it
/// with tangential speed of about `slip`.
fn tangent_case(
    law: PenetrationLaw,
    friction: f64,
    stick: f64,
    slip: f64,
    curves: &[hsm::model::Curve],
) -> (f64, f64, Tangent) {
    let contact = Vec3::new(0.3, 0.25, -0.01);
    let mut m = model(PatchShape::Triangle, &Mat3::identity(), &[contact], law);
    m.curves = curves.to_vec();
    m.elements.surfaces[0].friction = friction;
    m.elements.surfaces[0].stick_velocity = stick;
    let (mut f, mut k) = family_and_state(&m);
    let q = rotation_of(&Vec3::new(0.4, -0.7, 0.3));
    let c0 = m.bodies[0].position;
    move_body(
        &mut k,
        0,
        c0,
        &q,
        Vec3::new(0.01, 0.02, -0.03),
        Vec3::new(0.1, -0.2, 0.05),
        Vec3::new(0.3, 0.5, -0.2),
    );
    // The node: over the patch, 1 cm deep, slipping along the patch and approaching.
    let n = q * Vec3::z();
    let [node, a] = [f.points(0)[0], f.points(0)[1]];
    let anchor = k.pos[a];
    k.pos[node] = anchor + q * contact;
    let patch_velocity = k.vel[a] + k.omega[0].cross(&(k.pos[node] - anchor));
    k.vel[node] = patch_velocity + q * Vec3::new(0.8 * slip, -0.6 * slip, 0.0) - 0.05 * n;
    f.evaluate(&k.view());
    let normal = f.load_of(0);
    assert!(normal > 0.0);
    let analytic = f.tangent(0, &k.view());
    let numeric = numerical_tangent(&mut f, 0, &k, 1e-7);
    let (ek, ec) = relative_error(&analytic, &numeric);
    (ek, ec, analytic)
}

trait NormalForce {
    fn load_of(&self, i: usize) -> f64;
}
impl NormalForce for SurfaceFamily {
    fn load_of(&self, i: usize) -> f64 {
        let mut out = [0.0; 8];
        self.output(i, &mut out);
        out[3]
    }
}

#[test]
fn tangent_matches_finite_differences_normal_slip_stick_and_tabulated() {
    let linear = PenetrationLaw::Linear { stiffness: K };
    let (ek, ec, _) = tangent_case(linear, 0.0, 1e-3, 0.3, &[]);
    eprintln!("normal: stiffness {ek:.2e}, damping {ec:.2e}");
    assert!(ek < 1e-6 && ec < 1e-6);
    let (ek, ec, t) = tangent_case(linear, 0.5, 1e-3, 0.3, &[]);
    eprintln!("slipping: stiffness {ek:.2e}, damping {ec:.2e}");
    assert!(ek < 1e-6 && ec < 1e-6);
    // Slipping friction is not symmetric: the tangent is not a spring's.
    assert!((&t.stiffness - t.stiffness.transpose()).norm() > 1e-3 * t.stiffness.norm());
    let (ek, ec, _) = tangent_case(linear, 0.5, 1.0, 0.3, &[]);
    eprintln!("stick zone: stiffness {ek:.2e}, damping {ec:.2e}");
    assert!(ek < 1e-6 && ec < 1e-6);
    // A stiffening curve, evaluated inside a segment.
    let curve = hsm::model::Curve {
        id: 1,
        x: vec![0.0, 0.005, 0.02],
        y: vec![0.0, 50.0, 600.0],
        extrapolation: Extrapolation::Linear,
        shape: None,
    };
    let law = PenetrationLaw::Tabulated {
        curve: 0,
        scale: 2.0,
    };
    let (ek, ec, _) = tangent_case(law, 0.3, 1e-3, 0.3, &[curve]);
    eprintln!("tabulated: stiffness {ek:.2e}, damping {ec:.2e}");
    assert!(ek < 1e-6 && ec < 1e-6);
}

#[test]
fn loads_balance_and_vanish_in_front_of_and_beside_the_patch() {
    let law = PenetrationLaw::Linear { stiffness: K };
    for shape in [
        PatchShape::Triangle,
        PatchShape::Quadrilateral,
        PatchShape::Plane,
    ] {
        let d = 0.004;
        // Over the patch, in front of it, beyond the hypotenuse (inside the square),
        // beyond an edge of both, and far away.
        let contacts = [
            Vec3::new(0.3, 0.3, -d),
            Vec3::new(0.3, 0.3, 0.001),
            Vec3::new(0.7, 0.7, -d),
            Vec3::new(1.01, 0.5, -d),
            Vec3::new(-3.0, 8.0, -d),
        ];
        let m = model(shape, &Mat3::identity(), &contacts, law);
        let (mut f, mut k) = family_and_state(&m);
        // The node moves sideways and approaches: no damping or friction force in front.
        for i in 0..f.len() {
            k.vel[f.points(i)[0]] = Vec3::new(0.2, 0.0, -0.3);
        }
        f.evaluate(&k.view());
        let expect_inside = |i: usize| match shape {
            PatchShape::Plane => i != 1,
            PatchShape::Quadrilateral => i == 0 || i == 2,
            PatchShape::Triangle => i == 0,
        };
        for i in 0..contacts.len() {
            let loads = f.end_loads(i);
            if expect_inside(i) {
                // Damping 30 on the approach 0.3 adds to k d.
                let n = K * d + 30.0 * 0.3;
                assert!(
                    (loads.force[0] - n * Vec3::z()).norm() < 1e-12 * n,
                    "{shape:?} {i}: {loads:?}"
                );
            } else {
                assert_eq!(loads.force[0], Vec3::zeros(), "{shape:?} {i}");
            }
            // Sum of forces and of moments about the origin.
            let [p, a] = [k.pos[f.points(i)[0]], k.pos[f.points(i)[1]]];
            let moment = p.cross(&loads.force[0]) + a.cross(&loads.force[1]) + loads.moment[1];
            assert_eq!(loads.force[0] + loads.force[1], Vec3::zeros());
            assert!(moment.norm() <= 1e-14 * (1.0 + loads.force[0].norm()));
        }
        let inside = (0..contacts.len()).filter(|&i| expect_inside(i)).count() as f64;
        assert!((f.energy() - inside * 0.5 * K * d * d).abs() < 1e-15);
    }
}

#[test]
fn contact_is_found_for_every_orientation_of_the_patch() {
    let law = PenetrationLaw::Linear { stiffness: K };
    let contacts = [Vec3::new(0.6, 0.2, -0.003), Vec3::new(0.6, 0.6, -0.003)];
    let reference = model(PatchShape::Triangle, &Mat3::identity(), &contacts, law);
    let (mut f0, k0) = family_and_state(&reference);
    f0.evaluate(&k0.view());
    let f_ref = f0.end_loads(0).force[0];
    assert!((f_ref - K * 0.003 * Vec3::z()).norm() < 1e-12 * K * 0.003);
    let mut rng = Rng(17);
    let mut worst = 0.0f64;
    for _ in 0..200 {
        let axis = rng.vec();
        let q = rotation_of(&(axis.normalize() * (std::f64::consts::PI * rng.next())));
        // (a) the whole model built rotated.
        let (mut fa, ka) = family_and_state(&model(PatchShape::Triangle, &q, &contacts, law));
        fa.evaluate(&ka.view());
        // (b) built in the reference orientation, both bodies turned by q in the state.
        let (mut fb, mut kb) = family_and_state(&reference);
        for b in 0..2 {
            move_body(
                &mut kb,
                b,
                Vec3::zeros(),
                &q,
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
            );
        }
        fb.evaluate(&kb.view());
        for f in [&fa, &fb] {
            worst = worst.max((f.end_loads(0).force[0] - q * f_ref).norm() / f_ref.norm());
            assert_eq!(f.end_loads(1).force[0], Vec3::zeros());
        }
    }
    eprintln!("orientations: worst force error {worst:.2e} of k d");
    assert!(worst < 1e-10);
}

#[test]
fn serial_and_parallel_evaluation_give_the_same_bits_and_allocate_nothing() {
    let mut rng = Rng(5);
    // 700 pairs (three parallel tasks), in front, behind, over and beside the patch.
    let contacts: Vec<Vec3> = (0..700)
        .map(|_| {
            Vec3::new(
                0.6 + 0.8 * rng.next(),
                0.6 + 0.8 * rng.next(),
                0.01 * rng.next(),
            )
        })
        .collect();
    let law = PenetrationLaw::Linear { stiffness: K };
    let mut m = model(PatchShape::Quadrilateral, &Mat3::identity(), &contacts, law);
    m.elements.surfaces[0].friction = 0.4;
    let (mut f, mut k) = family_and_state(&m);
    for i in 0..f.len() {
        k.vel[f.points(i)[0]] = 0.3 * rng.vec();
    }
    let q = rotation_of(&Vec3::new(0.01, -0.02, 0.015));
    move_body(
        &mut k,
        0,
        m.bodies[0].position,
        &q,
        Vec3::zeros(),
        Vec3::new(0.0, 0.1, 0.0),
        Vec3::new(0.2, 0.1, 0.0),
    );
    k.dt = 1e-5;
    let serial_power = f.evaluate(&k.view());
    let serial: Vec<_> = (0..f.len()).map(|i| f.end_loads(i)).collect();
    let serial_energy = f.energy();
    let mut view = k.view();
    view.parallel = true;
    let pool = alloc_counter::two_thread_pool();
    let parallel_power = pool.install(|| f.evaluate(&view));
    assert_eq!(serial_power.to_bits(), parallel_power.to_bits());
    assert_eq!(serial_energy.to_bits(), f.energy().to_bits());
    for (i, s) in serial.iter().enumerate() {
        assert_eq!(*s, f.end_loads(i));
    }
    let touching = serial
        .iter()
        .filter(|l| l.force[0] != Vec3::zeros())
        .count();
    assert!(touching > 100 && touching < 600, "{touching}");
    // Friction appeared since construction: an infinite ratio asks for a re-estimate;
    // once marked, nothing has stiffened.
    assert!(f.stiffening() > 1.1);
    f.mark_stiffness();
    assert_eq!(f.stiffening(), 1.0);
    // Serial evaluation, commit, stiffening and the tangents allocate nothing.
    let mut t = Tangent::zeros(2);
    let before = alloc_counter::mine();
    let mut sum = 0.0;
    for _ in 0..3 {
        sum += f.evaluate(&k.view());
        f.commit();
        sum += f.stiffening();
        f.mark_stiffness();
        for i in 0..f.len() {
            f.tangent_into(i, &k.view(), &mut t);
            sum += t.stiffness[(0, 0)];
        }
    }
    let n = alloc_counter::mine() - before;
    assert!(sum.is_finite());
    assert_eq!(n, 0, "allocated {n} times");
}
