//! Hydrodynamic (fluid-filled volume) elements against closed forms
//! (docs/theory.md, section 16):
//! - uniform compression of a cube: each face carries p = K dV / V0 times its area;
//! - a sheared, stretched and rotated box has volume det(F) a b c, a rotated square
//!   frustum h (A1 + sqrt(A1 A2) + A2) / 3;
//! - no force under a rigid motion (hexahedron and cylinder, moving);
//! - the viscous term -C V' / V0 and the compression-only clip;
//! - an undamped fluid column between two masses oscillates at omega^2 = k (1/m1 + 1/m2),
//!   k = K A^2 / V0, conserving energy; the element's critical step is 2 / omega;
//! - a mass bouncing on a compression-only column leaves at its impact speed after half
//!   a period;
//! - tangents against central finite differences (hexahedron and cylinder, deformed
//!   and moving), and serial == parallel bits over many elements.

use hsm::builder::ModelBuilder;
use hsm::elements::family::{ElementFamily, KinematicsBuffers, numerical_tangent, rotation_of};
use hsm::elements::hydrodynamic::{HydrodynamicFamily, initial_volume};
use hsm::model::*;
use hsm::solver::{CentralDifference, timestep};

/// The unit cube's corners in the LS-DYNA order.
const CORNERS: [[f64; 3]; 8] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
    [0.0, 1.0, 1.0],
];

const WATER: f64 = 2.2e9;

fn corners(a: f64) -> [Vec3; 8] {
    CORNERS.map(|c| a * Vec3::new(c[0], c[1], c[2]))
}

fn primary(n: NodeRef) -> usize {
    match n {
        NodeRef::Primary(b) => b,
        NodeRef::Secondary(_) => unreachable!(),
    }
}

fn hydro(model: &Model, shape: FluidShape, viscosity: f64, compression_only: bool) -> Hydrodynamic {
    Hydrodynamic {
        id: 1,
        shape,
        response: BulkResponse::Linear {
            bulk_modulus: WATER,
        },
        viscosity,
        compression_only,
        reference_volume: initial_volume(model, &shape),
    }
}

/// `n` hexahedra, each on its own eight bodies at the corners of a cube of side `a`
/// (element e shifted by e along x); returns the model.
fn cubes(n: usize, a: f64, viscosity: f64, compression_only: bool) -> Model {
    let mut mb = ModelBuilder::new("cubes", 1.0, Some(1e-6));
    for e in 0..n {
        let shift = Vec3::new(e as f64, 0.0, 0.0);
        let nodes: [NodeRef; 8] = std::array::from_fn(|c| {
            NodeRef::Primary(mb.body(shift + corners(a)[c], 0.1, Mat3::identity() * 1e-5))
        });
        let mut h = hydro(
            mb.model(),
            FluidShape::Hexahedron { nodes },
            viscosity,
            compression_only,
        );
        h.id = e as u32 + 1;
        mb.elements().hydrodynamics.push(h);
    }
    mb.build()
}

fn points(model: &Model) -> KinematicsBuffers {
    let p: Vec<Vec3> = model.bodies.iter().map(|b| b.position).collect();
    KinematicsBuffers::at_rest(&p)
}

/// Sum of the x forces on the +x face (corners 2, 3, 6, 7).
fn plus_x_face_force(f: &HydrodynamicFamily, i: usize) -> f64 {
    [1, 2, 5, 6].iter().map(|&p| f.point_loads(i, p).0.x).sum()
}

#[test]
fn uniform_compression_of_a_cube_pushes_k_dv_over_v0_times_each_face() {
    // A cube of side a scaled by lambda: V = lambda^3 a^3, p = K (1 - lambda^3), and the
    // +x face of area (lambda a)^2 is pushed outward by p (lambda a)^2.
    let a = 0.02;
    let model = cubes(1, a, 0.0, false);
    let mut f = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    let lambda: f64 = 0.995;
    for p in &mut k.pos {
        *p *= lambda;
    }
    f.evaluate(&k.view());
    let p = WATER * (1.0 - lambda.powi(3));
    let exact = p * (lambda * a).powi(2);
    let got = plus_x_face_force(&f, 0);
    println!("face force {got} vs {exact}: {:e}", (got / exact - 1.0));
    assert!((got / exact - 1.0).abs() < 1e-12);
    let mut out = [0.0; 5];
    f.output(0, &mut out);
    assert!(
        (out[0] / (lambda * a).powi(3) - 1.0).abs() < 1e-14,
        "volume {}",
        out[0]
    );
    assert!((out[3] / p - 1.0).abs() < 1e-12, "pressure {}", out[3]);
    // E = K V0 c^2 / 2.
    let e = 0.5 * WATER * a.powi(3) * (1.0 - lambda.powi(3)).powi(2);
    assert!((f.energy() / e - 1.0).abs() < 1e-12);
}

#[test]
fn sheared_stretched_rotated_box_and_rotated_frustum_hold_their_exact_volumes() {
    // x = R F X + t on a box a x b x c: V = det(F) a b c (F a shear with stretch).
    let (a, b, c) = (0.03, 0.02, 0.01);
    let f = Mat3::new(1.1, 0.3, -0.2, 0.0, 0.9, 0.4, 0.1, 0.0, 1.05);
    let r = rotation_of(&Vec3::new(0.4, -1.1, 0.7));
    let t = Vec3::new(0.5, -0.2, 0.1);
    let boxed = CORNERS.map(|k| r * f * Vec3::new(a * k[0], b * k[1], c * k[2]) + t);
    let v = hsm::elements::hexahedron_volume::volume_and_gradient(&boxed).0;
    let exact = f.determinant() * a * b * c;
    println!("sheared box {v} vs {exact}: {:e}", v / exact - 1.0);
    assert!((v / exact - 1.0).abs() < 1e-13);
    // Square frustum, bottom side s1, top side s2 (centred), height h, then rotated:
    // planar faces, V = h (s1^2 + s1 s2 + s2^2) / 3.
    let (s1, s2, h) = (0.04, 0.025, 0.015);
    let frustum = CORNERS.map(|k| {
        let s = if k[2] == 0.0 { s1 } else { s2 };
        r * Vec3::new(s * (k[0] - 0.5), s * (k[1] - 0.5), h * k[2]) + t
    });
    let v = hsm::elements::hexahedron_volume::volume_and_gradient(&frustum).0;
    let exact = h * (s1 * s1 + s1 * s2 + s2 * s2) / 3.0;
    println!("frustum {v} vs {exact}: {:e}", v / exact - 1.0);
    assert!((v / exact - 1.0).abs() < 1e-13);
}

/// Two plates (bodies 0 and 1) with centres `c` and normals along z, the fluid column
/// between them of area `area`.
fn column(
    mb: &mut ModelBuilder,
    masses: [f64; 2],
    height: f64,
    area: f64,
    compression_only: bool,
) -> Hydrodynamic {
    let b0 = mb.body(Vec3::zeros(), masses[0], Mat3::identity() * 1e-4);
    let b1 = mb.body(
        Vec3::new(0.0, 0.0, height),
        masses[1],
        Mat3::identity() * 1e-4,
    );
    let shape = FluidShape::Cylinder {
        nodes: [NodeRef::Primary(b0), NodeRef::Primary(b1)],
        normals: [Vec3::z(); 2],
        area,
    };
    hydro(mb.model(), shape, 0.0, compression_only)
}

#[test]
fn no_force_under_rigid_motion_of_a_compressed_hexahedron_or_cylinder() {
    // Rigid motion (rotation R about the origin, translation, velocity field v0 + w x x)
    // of an element from t = 0 keeps V = V0 and V' = 0: no pressure, no force, no couple.
    let r = rotation_of(&Vec3::new(0.9, 0.3, -0.5));
    let (shift, v0, w) = (
        Vec3::new(0.1, 0.2, -0.3),
        Vec3::new(1.0, -2.0, 0.5),
        Vec3::new(3.0, 1.0, -2.0),
    );
    let model = cubes(1, 0.02, 1e3, false);
    let mut f = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    for (x, v) in k.pos.iter_mut().zip(&mut k.vel) {
        *x = r * *x + shift;
        *v = v0 + w.cross(x);
    }
    f.evaluate(&k.view());
    // Scale: the force of a 1 % compression on a face.
    let scale = WATER * 0.01 * 0.02f64.powi(2);
    let worst = (0..8)
        .map(|p| f.point_loads(0, p).0.norm())
        .fold(0.0, f64::max);
    println!("hexahedron: largest force {worst:e} of scale {scale:e}");
    assert!(worst < 1e-9 * scale);

    let mut mb = ModelBuilder::new("column", 1.0, None);
    let mut h = column(&mut mb, [1.0; 2], 0.01, 1e-3, false);
    h.viscosity = 1e3;
    if let FluidShape::Cylinder { normals, .. } = &mut h.shape {
        // Plates tilted at t = 0 (a wedge of fluid), both turned by R afterwards.
        normals[0] = Vec3::new(0.1, 0.0, 1.0).normalize();
        normals[1] = Vec3::new(0.0, -0.15, 1.0).normalize();
    }
    h.reference_volume = initial_volume(mb.model(), &h.shape);
    mb.elements().hydrodynamics.push(h);
    let model = mb.build();
    let mut f = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    for b in 0..2 {
        k.pos[b] = r * k.pos[b] + shift;
        k.vel[b] = v0 + w.cross(&k.pos[b]);
        k.turn[b] = r;
        k.omega[b] = w;
    }
    f.evaluate(&k.view());
    let scale = WATER * 0.01 * 1e-3;
    let worst = (0..2)
        .map(|p| {
            let (force, couple) = f.point_loads(0, p);
            force.norm().max(couple.norm() / 0.01)
        })
        .fold(0.0, f64::max);
    println!("cylinder: largest force {worst:e} of scale {scale:e}");
    assert!(worst < 1e-9 * scale);
}

#[test]
fn viscous_pressure_and_the_compression_only_clip_follow_their_closed_forms() {
    // Uniform compression x = lambda X at rate lambda' (v = lambda' X): V' = 3 lambda^2
    // lambda' a^3, p = K (1 - lambda^3) - C V' / V0, face force p (lambda a)^2.
    let (a, c) = (0.02, 5e4);
    let (lambda, rate): (f64, f64) = (0.999, -20.0);
    for compression_only in [false, true] {
        let model = cubes(1, a, c, compression_only);
        let mut f = HydrodynamicFamily::new(&model, &primary);
        let mut k = points(&model);
        let x0 = k.pos.clone();
        for ((x, v), x0) in k.pos.iter_mut().zip(&mut k.vel).zip(&x0) {
            *x = lambda * x0;
            *v = rate * x0;
        }
        let power = f.evaluate(&k.view());
        let vdot = 3.0 * lambda * lambda * rate * a.powi(3);
        let p_visc = -c * vdot / a.powi(3);
        let p = WATER * (1.0 - lambda.powi(3)) + p_visc;
        let exact = p * (lambda * a).powi(2);
        let got = plus_x_face_force(&f, 0);
        println!(
            "viscous face force {got} vs {exact}: {:e}",
            got / exact - 1.0
        );
        assert!((got / exact - 1.0).abs() < 1e-12);
        // Dissipation C V'^2 / V0.
        let d = c * vdot * vdot / a.powi(3);
        assert!((power / d - 1.0).abs() < 1e-12, "power {power} vs {d}");
        // Expanding 30 times as fast, the viscous pull (-9.0e7 Pa) exceeds the elastic
        // push (6.6e6 Pa): the fluid pulls unless compression only clips p at 0.
        for (v, x0) in k.vel.iter_mut().zip(&x0) {
            *v = (-rate * 30.0) * x0;
        }
        f.evaluate(&k.view());
        let vdot = -3.0 * lambda * lambda * rate * 30.0 * a.powi(3);
        let p = WATER * (1.0 - lambda.powi(3)) - c * vdot / a.powi(3);
        assert!(p < 0.0, "the case must pull: {p}");
        let got = plus_x_face_force(&f, 0);
        let exact = if compression_only {
            0.0
        } else {
            p * (lambda * a).powi(2)
        };
        println!("expanding (compression only {compression_only}): {got} vs {exact}");
        assert!((got - exact).abs() < 1e-12 * (p * a * a).abs());
    }
    // Expanded past V0 a compression-only fluid carries nothing.
    let model = cubes(1, a, 0.0, true);
    let mut f = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    for x in &mut k.pos {
        *x *= 1.01;
    }
    f.evaluate(&k.view());
    assert_eq!(plus_x_face_force(&f, 0), 0.0);
    assert_eq!(f.energy(), 0.0);
}

/// Relative displacement z1 - z0 - h of the column's plates over `steps` steps, the
/// upward zero crossings (linearly interpolated) and the worst energy balance error
/// over the initial energy.
fn run_column(model: &Model, dt: f64, steps: usize, height: f64) -> (Vec<f64>, f64) {
    let mut s = CentralDifference::new(model, dt);
    let e0 = s.energies().kinetic;
    let mut crossings = vec![];
    let mut last = s.x[1].z - s.x[0].z - height;
    let mut worst: f64 = 0.0;
    for n in 1..=steps {
        s.step();
        let now = s.x[1].z - s.x[0].z - height;
        if last < 0.0 && now >= 0.0 {
            crossings.push(dt * (n as f64 - 1.0 + last / (last - now)));
        }
        last = now;
        worst = worst.max(s.energies().balance_error.abs() / e0);
    }
    (crossings, worst)
}

#[test]
fn undamped_fluid_column_between_two_masses_oscillates_at_its_bulk_frequency() {
    // k = K A^2 / V0 between masses m1, m2: omega^2 = k (1/m1 + 1/m2); the central
    // difference rings at (2 / dt) asin(omega dt / 2). Energy is conserved, and the
    // element's critical step is 2 / omega.
    let (m, height, area) = ([0.5, 0.3], 0.01, 1.5e-3);
    let mut mb = ModelBuilder::new("column", 1.0, None);
    let h = column(&mut mb, m, height, area, false);
    mb.elements().hydrodynamics.push(h);
    mb.model.bodies[1].velocity = Vec3::new(0.0, 0.0, -0.1);
    let model = mb.build();
    let k = WATER * area * area / (area * height);
    let omega = (k * (1.0 / m[0] + 1.0 / m[1])).sqrt();

    let est = timestep::estimate(&model);
    println!(
        "element step {:e} system {:e} vs 2/omega {:e}",
        est.element,
        est.system,
        2.0 / omega
    );
    assert!((est.element * omega / 2.0 - 1.0).abs() < 1e-9);
    assert!((est.system * omega / 2.0 - 1.0).abs() < 1e-6);
    assert_eq!(est.limiting_family, Some(("hydrodynamic", 1)));

    let dt = 0.02 / omega;
    let periods = 10.0;
    let steps = (periods * 2.0 * std::f64::consts::PI / (omega * dt)) as usize + 20;
    let (crossings, worst) = run_column(&model, dt, steps, height);
    let n = crossings.len() - 1;
    let period = (crossings[n] - crossings[0]) / n as f64;
    let discrete = 2.0 / dt * (omega * dt / 2.0).asin();
    let exact = 2.0 * std::f64::consts::PI / discrete;
    println!(
        "period {period:e} vs {exact:e} ({:e}); energy error {worst:e}",
        period / exact - 1.0
    );
    assert!(n >= 9);
    assert!((period / exact - 1.0).abs() < 1e-6);
    assert!(worst < 2e-4, "energy balance {worst:e}");
}

#[test]
fn mass_bouncing_on_a_compression_only_column_leaves_at_its_impact_speed() {
    // A free mass m lands at speed v on a fluid column on a fixed plate: contact lasts
    // half a period pi / omega (omega^2 = k / m) and it leaves at speed v; in flight
    // the column is inactive (it cannot pull).
    let (m, height, area, v) = (0.4, 0.01, 1.5e-3, 0.2);
    let mut mb = ModelBuilder::new("bounce", 1.0, None);
    let h = column(&mut mb, [1.0, m], height, area, true);
    mb.elements().hydrodynamics.push(h);
    mb.model.bodies[0].fixed = [true; 6];
    mb.model.bodies[1].velocity = Vec3::new(0.0, 0.0, -v);
    let model = mb.build();
    let omega = (WATER * area / height / m).sqrt();
    let dt = 0.005 / omega;
    let mut s = CentralDifference::new(&model, dt);
    let mut left = None;
    for n in 1..200_000 {
        s.step();
        if s.x[1].z - height > 0.0 && s.v[1].z > 0.0 {
            // Crossed back above the free height (interpolated).
            let over = (s.x[1].z - height) / s.v[1].z;
            left = Some(n as f64 * dt - over);
            break;
        }
    }
    let contact = left.expect("the mass must bounce");
    let exact = std::f64::consts::PI / omega;
    for _ in 0..50 {
        s.step();
    }
    println!(
        "contact {contact:e} vs {exact:e} ({:e}); exit speed {} vs {v}",
        contact / exact - 1.0,
        s.v[1].z
    );
    assert!((contact / exact - 1.0).abs() < 1e-3);
    assert!((s.v[1].z / v - 1.0).abs() < 1e-3);
}

fn compare(numeric: &nalgebra::DMatrix<f64>, analytic: &nalgebra::DMatrix<f64>, what: &str) {
    let scale = analytic.abs().max().max(1e-300);
    let err = (numeric - analytic).abs().max() / scale;
    println!("{what}: largest difference / largest entry {err:e}");
    assert!(err < 1e-6, "{what}: {err:e}");
}

#[test]
fn hexahedron_tangent_equals_finite_differences_deformed_and_moving() {
    let model = cubes(1, 0.02, 2e4, false);
    let mut f = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    let mut seed = 17u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    for (x, v) in k.pos.iter_mut().zip(&mut k.vel) {
        *x = 0.99 * *x + 0.001 * Vec3::new(rnd(), rnd(), rnd());
        *v = 0.5 * Vec3::new(rnd(), rnd(), rnd());
    }
    let analytic = f.tangent(0, &k.view());
    let numeric = numerical_tangent(&mut f, 0, &k, 1e-7);
    compare(
        &numeric.stiffness,
        &analytic.stiffness,
        "hexahedron stiffness",
    );
    compare(&numeric.damping, &analytic.damping, "hexahedron damping");
}

#[test]
fn cylinder_tangent_equals_finite_differences_tilted_and_moving() {
    let mut mb = ModelBuilder::new("column", 1.0, None);
    let mut h = column(&mut mb, [1.0; 2], 0.01, 1e-3, false);
    h.viscosity = 3e4;
    mb.elements().hydrodynamics.push(h);
    let model = mb.build();
    let mut f = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    k.pos[1] += Vec3::new(0.001, -0.0005, -0.0002);
    k.turn[0] = rotation_of(&Vec3::new(0.05, -0.03, 0.2));
    k.turn[1] = rotation_of(&Vec3::new(-0.04, 0.06, -0.1));
    k.vel[0] = Vec3::new(0.1, 0.2, -0.3);
    k.vel[1] = Vec3::new(-0.2, 0.1, 0.4);
    k.omega[0] = Vec3::new(2.0, -1.0, 0.5);
    k.omega[1] = Vec3::new(-1.0, 3.0, 1.0);
    let analytic = f.tangent(0, &k.view());
    let numeric = numerical_tangent(&mut f, 0, &k, 1e-8);
    compare(
        &numeric.stiffness,
        &analytic.stiffness,
        "cylinder stiffness",
    );
    compare(&numeric.damping, &analytic.damping, "cylinder damping");
}

#[test]
fn serial_and_parallel_evaluation_give_identical_bits() {
    // 600 hexahedra (three of for_each_element's tasks), deformed and moving.
    let model = cubes(600, 0.02, 1e4, true);
    let mut serial = HydrodynamicFamily::new(&model, &primary);
    let mut parallel = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    for (i, (x, v)) in k.pos.iter_mut().zip(&mut k.vel).enumerate() {
        let s = (i as f64 * 0.37).sin();
        *x += Vec3::new(0.001 * s, -0.0007 * s * s, 0.0004);
        *v = Vec3::new(s, 0.3 - s, 0.1);
    }
    let ps = serial.evaluate(&k.view());
    let mut view = k.view();
    view.parallel = true;
    let pp = parallel.evaluate(&view);
    assert_eq!(ps.to_bits(), pp.to_bits());
    assert_eq!(serial.energy().to_bits(), parallel.energy().to_bits());
    for i in 0..600 {
        for p in 0..8 {
            assert_eq!(serial.point_loads(i, p), parallel.point_loads(i, p));
        }
    }
    assert!(ps > 0.0);
}

#[test]
fn stiffening_is_the_ratio_of_pressure_slopes_and_contact_calls_for_an_estimate() {
    // A tabulated law of slope 100 then 300 (scale 1e7) on a column: compressed into
    // the second segment the stiffness has tripled since t = 0. A compression-only
    // column with V0 below its volume at t = 0 (a gap) has no stiffness then, so
    // contact is an infinite ratio; after `mark_stiffness` in contact, 1 again.
    let (height, area) = (0.01, 1e-3);
    let mut mb = ModelBuilder::new("stiffening", 1.0, None);
    let curve = mb.curve(&[0.0, 0.01, 0.02], &[0.0, 1.0, 4.0], Extrapolation::Linear);
    let mut tabulated = column(&mut mb, [1.0; 2], height, area, false);
    tabulated.response = BulkResponse::Tabulated { curve, scale: 1e7 };
    let mut gap = tabulated.clone();
    gap.id = 2;
    gap.compression_only = true;
    gap.reference_volume = 0.99 * area * height;
    mb.elements().hydrodynamics.extend([tabulated, gap]);
    let model = mb.build();
    let mut f = HydrodynamicFamily::new(&model, &primary);
    let mut k = points(&model);
    k.curves = model.curves.clone();
    f.evaluate(&k.view());
    assert_eq!(f.stiffening(), 1.0);
    // Squeezed by 1.5 %: the first column at c = 0.015 (slope 300), the second at
    // c = (0.99 - 0.985) / 0.99 > 0 (in contact).
    k.pos[1].z -= 0.015 * height;
    f.evaluate(&k.view());
    assert_eq!(f.stiffening(), f64::INFINITY);
    f.mark_stiffness();
    assert_eq!(f.stiffening(), 1.0);
    // Back to the first segment: softer, no new estimate needed.
    k.pos[1].z += 0.01 * height;
    f.evaluate(&k.view());
    assert_eq!(f.stiffening(), 1.0);

    // Without the gap element the ratio is the slopes' 300 / 100.
    let mut model = model.clone();
    model.elements.hydrodynamics.truncate(1);
    let mut f = HydrodynamicFamily::new(&model, &primary);
    k.pos[1].z = height * (1.0 - 0.015);
    f.evaluate(&k.view());
    let ratio = f.stiffening();
    println!("stiffening {ratio} vs 3");
    assert!((ratio - 3.0).abs() < 1e-9);
}
