//! Modal analysis (issue 6) against closed-form frequencies: spring chains, a string of
//! masses under tension (the springs' geometric stiffness), a cantilever beam carrying a
//! rigid body, a damped oscillator, and the frequencies of a free-floating model that
//! do not depend on how the whole model is turned.

use hsm::builder::ModelBuilder;
use hsm::model::{Beam, BeamSection, Mat3, Model, NodeRef, SectionOrientation, Vec3};
use hsm::solver::modal::{ModalError, modal};
use std::f64::consts::PI;

/// Relative error.
fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// n bodies of mass m on a line along x, joined by springs k, the first spring to a
/// fixed body; only the axial degree of freedom of each body is free.
fn axial_chain(n: usize, m: f64, k: f64, c: f64) -> Model {
    let mut mb = ModelBuilder::new("chain", 1.0, Some(1e-4));
    let base = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[base].fixed = [true; 6];
    let mut prev = base;
    for i in 0..n {
        let b = mb.body(
            Vec3::new((i + 1) as f64 * 0.1, 0.0, 0.0),
            m,
            Mat3::identity(),
        );
        mb.model.bodies[b].fixed = [false, true, true, true, true, true];
        mb.spring(NodeRef::Primary(prev), NodeRef::Primary(b), k, c);
        prev = b;
    }
    mb.build()
}

/// Fixed-free chain of n equal masses and springs (e.g. Meirovitch, Elements of
/// Vibration Analysis, the lumped chain): omega_j = 2 sqrt(k/m) sin((2j-1) pi / (2(2n+1))).
#[test]
fn fixed_free_spring_chain_matches_its_closed_form_frequencies() {
    let (n, m, k) = (12, 0.7, 3.0e4);
    let result = modal(&axial_chain(n, m, k, 0.0)).unwrap();
    assert_eq!(result.modes.len(), n);
    let mut worst = 0.0f64;
    for (j, mode) in result.modes.iter().enumerate() {
        let exact = 2.0
            * (k / m).sqrt()
            * ((2 * (j + 1) - 1) as f64 * PI / (2.0 * (2 * n + 1) as f64)).sin();
        worst = worst.max(rel(mode.omega(), exact));
        // Mass-normalised shapes.
        let mm = (mode.shape.transpose() * &result.linearised.mass * &mode.shape)[(0, 0)];
        assert!((mm - 1.0).abs() < 1e-12, "phi^T M phi = {mm}");
    }
    println!("fixed-free chain, worst frequency error {worst:.2e}");
    assert!(worst < 1e-12, "{worst:e}");
}

/// n masses on a taut string of tension T between two fixed ends, spacing a, moving
/// transversely (the classical beaded string, Lagrange): omega_j = 2 sqrt(T/(m a))
/// sin(j pi / (2 (n + 1))). The stiffness is all geometric: f/L (I - u u^T).
#[test]
fn beaded_string_under_tension_matches_lagrange() {
    let (n, m, a, stiffness, stretch) = (7, 0.05, 0.1, 2.0e3, 0.01);
    let mut mb = ModelBuilder::new("string", 1.0, Some(1e-4));
    let left = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[left].fixed = [true; 6];
    let mut prev = left;
    let mut springs = vec![];
    for i in 0..=n {
        let b = mb.body(Vec3::new((i + 1) as f64 * a, 0.0, 0.0), m, Mat3::identity());
        // Transverse motion in y only.
        mb.model.bodies[b].fixed = [true, false, true, true, true, true];
        springs.push(mb.spring(NodeRef::Primary(prev), NodeRef::Primary(b), stiffness, 0.0));
        prev = b;
    }
    mb.model.bodies[prev].fixed = [true; 6];
    // Every spring's free length shorter by `stretch`: the tension T = k stretch.
    for &s in &springs {
        mb.model.springs[s].free_length -= stretch;
    }
    let tension = stiffness * stretch;
    let result = modal(&mb.build()).unwrap();
    assert_eq!(result.modes.len(), n);
    let mut worst = 0.0f64;
    for (j, mode) in result.modes.iter().enumerate() {
        let exact =
            2.0 * (tension / (m * a)).sqrt() * ((j + 1) as f64 * PI / (2.0 * (n + 1) as f64)).sin();
        worst = worst.max(rel(mode.omega(), exact));
    }
    println!("beaded string, worst frequency error {worst:.2e}");
    assert!(worst < 1e-12, "{worst:e}");
}

fn section() -> BeamSection {
    BeamSection {
        e: 2.0e5,
        g: 7.5e4,
        area: 12.0,
        iy: 3.0,
        iz: 0.8,
        j: 2.2,
        shear_area_z: 0.0,
        shear_area_y: 0.0,
    }
}

/// A massless Euler-Bernoulli cantilever of length L carrying a rigid body (mass m,
/// rotary inertia J about the bending axis) at its tip, in the x-y plane: the tip
/// stiffness [[12, -6L], [-6L, 4L^2]] EI/L^3 on (v, theta) with mass diag(m, J), whose
/// 2 x 2 eigenvalues are the two bending frequencies; axially sqrt(EA/(L m)) and in
/// torsion sqrt(GJ/(L I_x)).
#[test]
fn cantilever_beam_with_tip_body_matches_its_two_degree_of_freedom_closed_form() {
    let (l, m) = (2.0, 3.0);
    let inertia = Mat3::from_diagonal(&Vec3::new(0.4, 0.9, 0.25));
    let s = section();
    let mut mb = ModelBuilder::new("cantilever", 1.0, Some(1e-4));
    let root = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[root].fixed = [true; 6];
    let tip = mb.body(Vec3::new(l, 0.0, 0.0), m, inertia);
    mb.elements().beams.push(Beam {
        id: 1,
        nodes: [NodeRef::Primary(root), NodeRef::Primary(tip)],
        orientation: SectionOrientation::Vector(Vec3::y()),
        section: s,
        damping: 0.0,
    });
    let result = modal(&mb.build()).unwrap();
    let mut omegas: Vec<f64> = result.modes.iter().map(|m| m.omega()).collect();
    // Bending in x-y (iz, rotation about z: J = Izz) and x-z (iy, J = Iyy).
    let bending = |ei: f64, j: f64| {
        let kk = nalgebra::Matrix2::new(12.0, -6.0 * l, -6.0 * l, 4.0 * l * l) * (ei / l.powi(3));
        let minv = nalgebra::Matrix2::new((1.0 / m).sqrt(), 0.0, 0.0, (1.0 / j).sqrt());
        let e = nalgebra::SymmetricEigen::new(minv * kk * minv).eigenvalues;
        [e[0].sqrt(), e[1].sqrt()]
    };
    let mut exact = vec![
        (s.e * s.area / (l * m)).sqrt(),
        (s.g * s.j / (l * 0.4)).sqrt(),
    ];
    exact.extend(bending(s.e * s.iz, 0.25));
    exact.extend(bending(s.e * s.iy, 0.9));
    exact.sort_by(f64::total_cmp);
    omegas.sort_by(f64::total_cmp);
    assert_eq!(omegas.len(), 6);
    let worst = omegas
        .iter()
        .zip(&exact)
        .map(|(a, b)| rel(*a, *b))
        .fold(0.0, f64::max);
    println!("cantilever with tip body: {omegas:?}, worst error {worst:.2e}");
    assert!(worst < 1e-9, "{worst:e}");
}

/// One mass on a spring-damper: lambda = -zeta omega +- i omega sqrt(1 - zeta^2), with
/// omega = sqrt(k/m), zeta = c / (2 sqrt(k m)); the modal damping ratio equals it.
#[test]
fn damped_oscillator_roots_give_damped_frequency_and_ratio() {
    let (m, k, c) = (2.0, 8.0e3, 24.0);
    let result = modal(&axial_chain(1, m, k, c)).unwrap();
    let omega = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    assert!(rel(result.modes[0].omega(), omega) < 1e-14);
    assert!(rel(result.modes[0].modal_damping, zeta) < 1e-12);
    assert_eq!(result.damped.len(), 1);
    let d = result.damped[0];
    println!("damped root: {d:?}; exact omega {omega}, zeta {zeta}");
    assert!(rel(d.omega_natural, omega) < 1e-12);
    assert!(rel(d.damping_ratio, zeta) < 1e-12);
    assert!(rel(d.omega_damped, omega * (1.0 - zeta * zeta).sqrt()) < 1e-12);
}

/// Two masses, the second spring with a damper only (non-proportional damping): the
/// roots solve det(lambda^2 M + lambda C + K) = 0, checked by the determinant itself.
#[test]
fn non_proportional_damping_roots_solve_the_characteristic_equation() {
    let mut model = axial_chain(2, 1.5, 2.0e3, 0.0);
    model.springs[1].damping = 9.0;
    let result = modal(&model).unwrap();
    let lin = &result.linearised;
    assert_eq!(result.damped.len(), 2);
    for d in &result.damped {
        let lambda = nalgebra::Complex::new(-d.damping_ratio * d.omega_natural, d.omega_damped);
        let q = lin.mass.map(|x| nalgebra::Complex::new(x, 0.0)) * lambda * lambda
            + lin.damping.map(|x| nalgebra::Complex::new(x, 0.0)) * lambda
            + lin.stiffness.map(|x| nalgebra::Complex::new(x, 0.0));
        let det = q.determinant().norm();
        let size = (lin.stiffness.norm()).powi(2);
        println!("root {d:?}: |det| / |K|^2 = {:.2e}", det / size);
        assert!(det / size < 1e-12);
        assert!(d.damping_ratio > 0.0 && d.damping_ratio < 1.0);
    }
}

/// Turns a whole model about the origin by `r` (positions, inertias, element frames).
fn turned(model: &Model, r: &Mat3) -> Model {
    let mut m = model.clone();
    for b in &mut m.bodies {
        b.position = r * b.position;
        b.inertia = r * b.inertia * r.transpose();
    }
    for n in &mut m.secondary_nodes {
        n.position = r * n.position;
    }
    for beam in &mut m.elements.beams {
        if let SectionOrientation::Vector(v) = &mut beam.orientation {
            *v = r * *v;
        }
    }
    m
}

/// A free-floating model at rest in equilibrium (three bodies, springs between secondary
/// nodes, a beam): six rigid-body modes at zero and elastic frequencies that do not
/// depend on the model's orientation. (Unbalanced preloads would give the rigid
/// rotations a stiffness: the model must be in equilibrium for its rigid modes to be
/// free.)
#[test]
fn frequencies_do_not_depend_on_the_orientation_of_the_model() {
    // The peer problem's hexapod stack, released (no base motion, nothing fixed), with a
    // beam from the head to one more body.
    let mut model = hsm::builder::hexapod_chain(2, 1e-5, 11);
    model.prescribed.clear();
    for b in &mut model.bodies {
        b.fixed = [false; 6];
    }
    let mut mb = ModelBuilder::new("floating", 1.0, Some(1e-4));
    mb.model = model;
    let head = mb.model.bodies.len() - 1;
    let tip = mb.body(
        Vec3::new(0.02, 0.01, 0.16),
        1.0,
        Mat3::from_diagonal(&Vec3::new(0.008, 0.006, 0.007)),
    );
    mb.elements().beams.push(Beam {
        id: 1,
        nodes: [NodeRef::Primary(head), NodeRef::Primary(tip)],
        orientation: SectionOrientation::Vector(Vec3::new(1.0, 0.2, 0.0)),
        section: BeamSection {
            e: 1.0e7,
            g: 4.0e6,
            area: 1e-4,
            iy: 1e-9,
            iz: 2e-9,
            j: 2e-9,
            shear_area_z: 0.0,
            shear_area_y: 0.0,
        },
        damping: 0.0,
    });
    let model = mb.build();
    let reference = modal(&model).unwrap();
    assert_eq!(reference.modes.len(), 24);
    println!(
        "floating model eigenvalues: {:?}",
        reference
            .modes
            .iter()
            .map(|m| m.eigenvalue)
            .collect::<Vec<_>>()
    );
    let top = reference.modes.last().unwrap().eigenvalue;
    // Six rigid-body modes (zero to round-off against the highest eigenvalue).
    for m in &reference.modes[..6] {
        assert!(m.eigenvalue.abs() < 1e-9 * top, "{}", m.eigenvalue);
    }
    assert!(reference.modes[6].eigenvalue > 1e-6 * top);
    let mut worst = 0.0f64;
    for axis in [Vec3::new(1.0, 2.0, -0.5), Vec3::new(-0.3, 0.1, 0.9)] {
        let r = *nalgebra::Rotation3::new(axis.normalize() * 1.9).matrix();
        let result = modal(&turned(&model, &r)).unwrap();
        for (a, b) in result.modes[6..].iter().zip(&reference.modes[6..]) {
            worst = worst.max(rel(a.omega(), b.omega()));
        }
    }
    println!("turned model: worst elastic frequency change {worst:.2e}");
    assert!(worst < 1e-9, "{worst:e}");
}

/// A model whose free rotation has no inertia cannot be analysed: the error names the
/// body and the direction.
#[test]
fn a_free_degree_of_freedom_without_inertia_is_an_error() {
    let mut model = axial_chain(2, 1.0, 1.0e3, 0.0);
    model.bodies[2].fixed[4] = false;
    model.bodies[2].inertia = Mat3::from_diagonal(&Vec3::new(1.0, 0.0, 1.0));
    let err = modal(&model).unwrap_err();
    assert_eq!(
        err,
        ModalError::SingularMass {
            body: 3,
            direction: "RY"
        }
    );
}

/// A mass hanging from a fixed point on a spring (stiffness k, free length L0) under
/// gravity, free in x and z: about the deck's unstretched configuration its swing has
/// no stiffness; about its static equilibrium (length L = L0 + m g / k, tension m g)
/// the geometric stiffness T / L makes it a pendulum, omega^2 = g / L, beside the
/// bounce omega^2 = k / m.
#[test]
fn hanging_mass_about_its_equilibrium_swings_as_a_pendulum() {
    let (k, m, l0, g) = (2.0e3, 0.5, 0.3, 9.81);
    let mut mb = ModelBuilder::new("hanging", 1.0, Some(1e-4));
    let top = mb.body(Vec3::zeros(), 1.0, Mat3::identity());
    mb.model.bodies[top].fixed = [true; 6];
    let bob = mb.body(Vec3::new(0.0, 0.0, -l0), m, Mat3::identity());
    mb.model.bodies[bob].fixed = [false, true, false, true, true, true];
    mb.spring(NodeRef::Primary(top), NodeRef::Primary(bob), k, 0.0);
    mb.model.solution.gravity = Vec3::new(0.0, 0.0, -g);
    let model = mb.build();
    let at_deck = modal(&model).unwrap();
    assert!(
        at_deck.modes[0].eigenvalue.abs() < 1e-9,
        "{}",
        at_deck.modes[0].eigenvalue
    );
    let request = hsm::model::StaticRequest {
        steps: 1,
        tolerance: 1e-12,
        max_iterations: 20,
    };
    let settled = hsm::solver::modal::modal_about(&model, Some(&request)).unwrap();
    let length = l0 + m * g / k;
    let sag = -settled.base.displacement[1].z;
    let swing = (g / length).sqrt();
    let bounce = (k / m).sqrt();
    println!(
        "sag {sag:.8e} (m g / k {:.8e}); swing {:.8} vs sqrt(g / L) {swing:.8}; bounce {:.8} vs {bounce:.8}",
        m * g / k,
        settled.modes[0].omega(),
        settled.modes[1].omega()
    );
    assert!(rel(sag, m * g / k) < 1e-9);
    assert!(rel(settled.modes[0].omega(), swing) < 1e-9);
    assert!(rel(settled.modes[1].omega(), bounce) < 1e-9);
}
