//! The six-degree-of-freedom coupled spring-dashpot ("spring6", seed 004): its small-motion
//! stiffness is Panjabi's, its coupling terms give the coupled reaction, it is silent
//! under rigid motion, its tangent is the derivative of its loads, its free oscillations
//! conserve energy and run at the frequencies of Panjabi's stiffness, and its parallel
//! loop gives the serial bits.

mod relative_common;

use hsm::elements::coupled_spring::CoupledSpringFamily;
use hsm::elements::family::{ElementFamily, EndLoads, numerical_tangent};
use hsm::model::{CoupledSpring, Mat3, Model, NodeRef, Vec3};
use hsm::solver::CentralDifference;
use nalgebra::{Matrix6, SMatrix, SymmetricEigen, Vector6};
use relative_common::*;
use std::f64::consts::PI;

type M12 = SMatrix<f64, 12, 12>;

/// A symmetric positive definite K with all 21 coefficients non-zero, translations of
/// the order of `kt` (N/m), rotations `kr` (N m/rad), couplings their geometric mean.
fn coupled_matrix(rng: &mut Rng, kt: f64, kr: f64) -> Matrix6<f64> {
    let a = Matrix6::from_fn(|_, _| rng.next());
    let d = Matrix6::from_diagonal(&Vector6::new(
        kt.sqrt(),
        kt.sqrt(),
        kt.sqrt(),
        kr.sqrt(),
        kr.sqrt(),
        kr.sqrt(),
    ));
    d * (a * a.transpose() / 6.0 + Matrix6::identity()) * d
}

/// Principal axes (columns, a proper rotation) and moments of an inertia tensor.
fn principal(inertia: &Mat3) -> (Mat3, Vec3) {
    let e = SymmetricEigen::new(*inertia);
    let mut axes = e.eigenvectors;
    if axes.determinant() < 0.0 {
        axes.column_mut(2).neg_mut();
    }
    (axes, e.eigenvalues)
}

fn block_diag(a: &Mat3) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(a);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(a);
    m
}

/// [[I, B], [0, I]].
fn shear(b: &Mat3) -> Matrix6<f64> {
    let mut m = Matrix6::identity();
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(b);
    m
}

/// Panjabi's stiffness of two bodies i, j joined by spring k (seed 004, eq. (7)):
/// K_ab = U_a^T Phi_a^T Psi^T S_ab Psi Phi_b U_b, with
///   U = [[I, -[u]x], [0, I]]   (eq. (10): c.g. motion -> attachment motion, u the
///                               attachment in body axes),
///   Phi = diag(phi, phi)        (eq. (11): body axes -> global, phi's columns the axes),
///   Psi = diag(psi, psi)        (eq. (12): global -> spring axes abc, psi's rows a, b, c),
///   S_jj = S, S_ji = -S T, S_ij = -T^T S, S_ii = T^T S T   (eqs. (16)-(19), our reading),
///   T = [[I, -l [a]x], [0, I]]  (eq. (19): the i-end's motion carried over the spring's
///                               length l along a to the j-end).
fn panjabi(phi: &[Mat3; 2], u: &[Vec3; 2], psi: &Mat3, s: &Matrix6<f64>, l: f64) -> M12 {
    let uu: [Matrix6<f64>; 2] = std::array::from_fn(|b| shear(&(-u[b].cross_matrix())));
    let ph: [Matrix6<f64>; 2] = std::array::from_fn(|b| block_diag(&phi[b]));
    let ps = block_diag(psi);
    let t = shear(&(-(l * Vec3::x()).cross_matrix()));
    let sab = [[t.transpose() * s * t, -t.transpose() * s], [-s * t, *s]];
    let mut k = M12::zeros();
    for a in 0..2 {
        for b in 0..2 {
            let block = uu[a].transpose()
                * ph[a].transpose()
                * ps.transpose()
                * sab[a][b]
                * ps
                * ph[b]
                * uu[b];
            k.fixed_view_mut::<6, 6>(6 * a, 6 * b).copy_from(&block);
        }
    }
    k
}

/// Loads on each body at its centre, in the body axes `phi` (the load vector q of
/// Panjabi's eq. (1) for the two bodies).
fn body_loads(
    loads: &EndLoads,
    pos: &[Vec3],
    centre: &[Vec3; 2],
    phi: &[Mat3; 2],
) -> [Vector6<f64>; 2] {
    std::array::from_fn(|b| {
        let f = loads.force[b];
        let m = loads.moment[b] + (pos[b] - centre[b]).cross(&f);
        let (f, m) = (phi[b].transpose() * f, phi[b].transpose() * m);
        Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
    })
}

struct Fixture {
    pair: Pair,
    frame: Mat3,
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
}

impl Fixture {
    /// Two vertebra-like bodies 30 mm apart, the attachment points 18 mm apart on the
    /// line of the element's a axis (as Panjabi draws it), off both centres.
    fn new(rng: &mut Rng) -> Self {
        let p0 = Vec3::new(0.004, -0.003, 0.011);
        let a = Vec3::new(0.2, -0.3, 1.0).normalize();
        // b, c completing a right-handed frame.
        let b = a.cross(&Vec3::new(1.0, 0.4, 0.0)).normalize();
        let frame = Mat3::from_columns(&[a, b, a.cross(&b)]);
        Fixture {
            pair: Pair {
                centre: [Vec3::zeros(), Vec3::new(-0.002, 0.003, 0.03)],
                point: [p0, p0 + 0.018 * a],
            },
            frame,
            stiffness: coupled_matrix(rng, 2.0e5, 8.0),
            damping: coupled_matrix(rng, 40.0, 2e-3),
        }
    }

    fn model(&self, inertia: Mat3, damped: bool) -> Model {
        let (mut mb, nodes) = self.pair.builder(0.25, inertia);
        mb.elements().coupled_springs.push(CoupledSpring {
            id: 7,
            nodes,
            frame: self.frame,
            stiffness: self.stiffness,
            damping: if damped {
                self.damping
            } else {
                Matrix6::zeros()
            },
        });
        mb.build()
    }
}

fn vertebra_inertia() -> Mat3 {
    Mat3::new(
        3.0e-4, -4.0e-5, 2.0e-5, -4.0e-5, 2.2e-4, -3.0e-5, 2.0e-5, -3.0e-5, 4.1e-4,
    )
}

/// Seed 004 (Panjabi 1973), eqs. (7)-(8): for small displacements, the stiffness of a
/// body on the spring, at its centre of gravity in its principal axes, is
/// K = U^T Phi^T Psi^T S Psi Phi U (body j alone on a grounded spring, eq. (8)), and for
/// two bodies the blocks K_ij of eq. (7). Reference computed here from the seed's
/// definitions; compared with central differences of the element's loads under
/// small body motions, and with the element's tangent carried to the centres.
#[test]
fn small_motion_stiffness_is_panjabis_u_phi_psi_s_psi_phi_u() {
    let mut rng = Rng(4);
    let fx = Fixture::new(&mut rng);
    let model = fx.model(vertebra_inertia(), false);
    let mut family = CoupledSpringFamily::new(&model, &point_of);
    let inertias = [
        vertebra_inertia(),
        Mat3::new(
            2.0e-4, 1.0e-5, 0.0, 1.0e-5, 3.0e-4, 5.0e-5, 0.0, 5.0e-5, 2.5e-4,
        ),
    ];
    let phi: [Mat3; 2] = std::array::from_fn(|b| principal(&inertias[b]).0);
    let u: [Vec3; 2] =
        std::array::from_fn(|b| phi[b].transpose() * (fx.pair.point[b] - fx.pair.centre[b]));
    let l = (fx.pair.point[1] - fx.pair.point[0]).norm();
    let reference = panjabi(&phi, &u, &fx.frame.transpose(), &fx.stiffness, l);

    // Central differences in Panjabi's coordinates d = [r, phi] of each body.
    let h = 1e-7;
    let mut fd = M12::zeros();
    for col in 0..12 {
        let (b, d) = (col / 6, col % 6);
        let mut q = [[Vector6::zeros(); 2]; 2];
        for (s, sign) in [1.0, -1.0].into_iter().enumerate() {
            let mut motion = [BodyMotion::rest(); 2];
            let mut e = Vec3::zeros();
            e[d % 3] = sign * h;
            if d < 3 {
                motion[b].shift = phi[b] * e;
            } else {
                motion[b].turn = rot(phi[b] * e, h);
            }
            let k = fx.pair.kinematics(&motion);
            family.evaluate(&k.view());
            let centre = [0, 1].map(|i| fx.pair.centre[i] + motion[i].shift);
            q[s] = body_loads(&family.end_loads(0), &k.pos, &centre, &phi);
        }
        for (a, (plus, minus)) in q[0].iter().zip(&q[1]).enumerate() {
            let column = -(plus - minus) / (2.0 * h);
            fd.fixed_view_mut::<6, 1>(6 * a, col).copy_from(&column);
        }
    }
    let e_fd = normalised_error(&fd, &reference);

    // The element's tangent at rest, carried from the points to the centres:
    // [dx_p, th] = A [dr, th] with A = [[I, -[arm]x], [0, I]], then to body axes.
    let k = fx.pair.kinematics(&[BodyMotion::rest(); 2]);
    let t = family.tangent(0, &k.view());
    let mut carry = M12::zeros();
    for (b, axes) in phi.iter().enumerate() {
        let arm = fx.pair.point[b] - fx.pair.centre[b];
        let block = shear(&(-arm.cross_matrix())) * block_diag(axes);
        carry.fixed_view_mut::<6, 6>(6 * b, 6 * b).copy_from(&block);
    }
    let from_tangent = carry.transpose() * t.stiffness * carry;
    let e_tangent = normalised_error(&from_tangent, &reference);
    println!("Panjabi K: finite differences {e_fd:.2e}, tangent {e_tangent:.2e}");
    assert!(e_fd < 1e-6, "finite differences vs Panjabi: {e_fd:.2e}");
    assert!(e_tangent < 1e-12, "tangent vs Panjabi: {e_tangent:.2e}");
    // The single body of eq. (8) is the jj block, S_jj = S.
    let uj = shear(&(-u[1].cross_matrix()));
    let ps = block_diag(&fx.frame.transpose());
    let ph = block_diag(&phi[1]);
    let eq8 = uj.transpose() * ph.transpose() * ps.transpose() * fx.stiffness * ps * ph * uj;
    let fd_jj: Matrix6<f64> = fd.fixed_view::<6, 6>(6, 6).into_owned();
    assert!(normalised_error(&fd_jj, &eq8) < 1e-6);
}

/// A pure translation dx of the second body along the element's x axis with K coupling
/// x to the rotation about y (K_xry): the second body feels the force -K_xx dx along x
/// and the moment -K_xry dx about y at its attachment point; the first body feels
/// +K_xx dx at its point and the moment d x f + K_xry dx about y (d the arm between the
/// points): force and moment balance. And the converse: a rotation ry about the second
/// point gives the force -K_xry ry along x (exact at finite ry: g_r is along psi).
#[test]
fn coupling_term_gives_the_coupled_reaction_with_its_sign_and_arm() {
    let (kxx, kry, kxry) = (1.5e5, 6.0, 420.0);
    let mut stiffness = Matrix6::from_diagonal(&Vector6::new(kxx, 2e5, 3e5, 5.0, kry, 4.0));
    stiffness[(0, 4)] = kxry;
    stiffness[(4, 0)] = kxry;
    let frame = rot(Vec3::new(0.3, 1.0, -0.2), 0.8);
    let pair = Pair {
        centre: [Vec3::zeros(), Vec3::new(0.0, 0.0, 0.03)],
        point: [
            Vec3::new(0.001, 0.002, 0.012),
            Vec3::new(-0.003, 0.001, 0.02),
        ],
    };
    let (mut mb, nodes) = pair.builder(0.2, Mat3::identity() * 1e-4);
    mb.elements().coupled_springs.push(CoupledSpring {
        id: 1,
        nodes,
        frame,
        stiffness,
        damping: Matrix6::zeros(),
    });
    let model = mb.build();
    let mut family = CoupledSpringFamily::new(&model, &point_of);
    let (ex, ey) = (frame.column(0).into_owned(), frame.column(1).into_owned());
    let close = |a: Vec3, b: Vec3, scale: f64| (a - b).norm() <= 1e-12 * scale;

    let dx = 1.3e-3;
    let mut motion = [BodyMotion::rest(); 2];
    motion[1].shift = dx * ex;
    let k = pair.kinematics(&motion);
    family.evaluate(&k.view());
    let l = family.end_loads(0);
    let d = k.pos[1] - k.pos[0];
    assert!(close(l.force[1], -kxx * dx * ex, kxx * dx));
    assert!(close(l.moment[1], -kxry * dx * ey, kxry * dx));
    assert!(close(l.force[0], kxx * dx * ex, kxx * dx));
    assert!(close(
        l.moment[0],
        d.cross(&(kxx * dx * ex)) + kxry * dx * ey,
        kxx * dx * 0.03
    ));
    // Balance: resultant and moment about the origin vanish.
    let resultant = l.force[0] + l.force[1];
    let moment =
        k.pos[0].cross(&l.force[0]) + k.pos[1].cross(&l.force[1]) + l.moment[0] + l.moment[1];
    assert!(resultant.norm() <= 1e-12 * kxx * dx && moment.norm() <= 1e-12 * kxx * dx * 0.03);
    // The channels: q = (dx, 0, ...) and g = K q.
    let mut out = [0.0; 13];
    family.output(0, &mut out);
    assert!((out[0] - dx).abs() < 1e-15 && out[1..6].iter().all(|v| v.abs() < 1e-15));
    assert!((out[6] - kxx * dx).abs() < 1e-9 && (out[10] - kxry * dx).abs() < 1e-12);
    assert!((out[12] - 0.5 * kxx * dx * dx).abs() < 1e-12);

    // Rotation ry about the second point (the point stays put).
    let ry = 0.2;
    let mut motion = [BodyMotion::rest(); 2];
    motion[1].turn = rot(ey, ry);
    motion[1].shift =
        pair.point[1] - pair.centre[1] - motion[1].turn * (pair.point[1] - pair.centre[1]);
    let k = pair.kinematics(&motion);
    family.evaluate(&k.view());
    let l = family.end_loads(0);
    assert!((k.pos[1] - pair.point[1]).norm() < 1e-15);
    assert!(close(l.force[1], -kxry * ry * ex, kxry * ry));
    assert!(close(l.moment[1], -kry * ry * ey, kry * ry));
}

/// Rigid motions of the pair (rotations up to 3 rad about arbitrary axes through an
/// arbitrary point, with translation and a rigid velocity field) leave the relative
/// motion zero: no force, no moment, no damper power. And a deformed pair moved
/// rigidly carries its loads along, rotated (objectivity).
#[test]
fn rigid_motion_of_the_pair_gives_no_load() {
    let mut rng = Rng(11);
    let fx = Fixture::new(&mut rng);
    let model = fx.model(vertebra_inertia(), true);
    let mut family = CoupledSpringFamily::new(&model, &point_of);
    let scale = fx.stiffness.amax() * 0.03;
    let mut deformed = [BodyMotion::rest(); 2];
    deformed[1].shift = Vec3::new(1e-3, -2e-3, 5e-4);
    deformed[1].turn = rot(Vec3::new(1.0, 0.5, 0.2), 0.3);
    deformed[1].v = Vec3::new(0.1, 0.0, -0.2);
    let base = fx.pair.kinematics(&deformed);
    family.evaluate(&base.view());
    let base_loads = family.end_loads(0);
    let mut worst: f64 = 0.0;
    for (axis, angle) in [
        (Vec3::new(1.0, 2.0, -0.5), 0.7),
        (Vec3::new(-0.3, 0.1, 1.0), 2.1),
        (Vec3::new(0.0, 1.0, 1.0), 3.0),
    ] {
        let r = rot(axis, angle);
        let (o, c) = (Vec3::new(0.05, -0.02, 0.1), Vec3::new(-0.3, 0.2, 0.4));
        let (v, w) = (Vec3::new(0.5, -1.0, 2.0), Vec3::new(3.0, -7.0, 4.0));
        let motion = [0, 1].map(|b| BodyMotion::rigid(fx.pair.centre[b], r, o, c, v, w));
        let k = fx.pair.kinematics(&motion);
        let power = family.evaluate(&k.view());
        let l = family.end_loads(0);
        for e in 0..2 {
            worst = worst.max(l.force[e].norm()).max(l.moment[e].norm() / 0.03);
        }
        assert!(power.abs() < 1e-20, "damper power {power:e}");
        // Objectivity: the deformed pair turned by r (its velocities turned with it).
        let moved: [BodyMotion; 2] = std::array::from_fn(|b| {
            let now = r * (fx.pair.centre[b] + deformed[b].shift - o) + o + c;
            BodyMotion {
                shift: now - fx.pair.centre[b],
                turn: r * deformed[b].turn,
                v: r * deformed[b].v,
                w: r * deformed[b].w,
            }
        });
        family.evaluate(&fx.pair.kinematics(&moved).view());
        let l = family.end_loads(0);
        for e in 0..2 {
            let df = (l.force[e] - r * base_loads.force[e]).norm();
            let dm = (l.moment[e] - r * base_loads.moment[e]).norm();
            assert!(
                df < 1e-9 * base_loads.force[e].norm().max(1.0),
                "force {df:e}"
            );
            assert!(
                dm < 1e-9 * base_loads.moment[e].norm().max(1.0),
                "moment {dm:e}"
            );
        }
    }
    println!("largest rigid-motion load {worst:.2e} N against K L = {scale:.2e} N");
    assert!(worst < 1e-12 * scale, "rigid motion loads {worst:e}");
}

/// The tangent (stiffness and damping, geometric terms included) against central
/// differences of the loads (`numerical_tangent`) at a general deformed, moving state:
/// both bodies turned (0.9 rad and a relative 0.45 rad), translated, with velocities.
#[test]
fn tangent_matches_finite_differences_at_a_deformed_moving_state() {
    let mut rng = Rng(23);
    let fx = Fixture::new(&mut rng);
    let model = fx.model(vertebra_inertia(), true);
    let mut family = CoupledSpringFamily::new(&model, &point_of);
    let r0 = rot(Vec3::new(0.4, -1.0, 0.3), 0.9);
    let motion = [
        BodyMotion {
            shift: Vec3::new(0.01, -0.02, 0.005),
            turn: r0,
            v: Vec3::new(0.3, -0.4, 0.1),
            w: Vec3::new(2.0, -1.0, 3.0),
        },
        BodyMotion {
            shift: Vec3::new(0.012, -0.017, 0.002),
            turn: rot(Vec3::new(1.0, 0.2, -0.6), 0.45) * r0,
            v: Vec3::new(-0.2, 0.5, 0.3),
            w: Vec3::new(-1.0, 4.0, 0.5),
        },
    ];
    let k = fx.pair.kinematics(&motion);
    family.evaluate(&k.view());
    let analytic = family.tangent(0, &k.view());
    let numeric = numerical_tangent(&mut family, 0, &k, 1e-6);
    let es = normalised_error(&analytic.stiffness, &numeric.stiffness);
    let ec = normalised_error(&analytic.damping, &numeric.damping);
    println!("tangent vs finite differences: stiffness {es:.2e}, damping {ec:.2e}");
    assert!(es < 1e-6 && ec < 1e-6, "stiffness {es:e}, damping {ec:e}");
    // The state is far from linear: the geometric terms matter.
    let material = {
        let rm = hsm::elements::relative_motion::RelativeMotion::new(
            &hsm::elements::relative_motion::Reference::new(
                fx.frame,
                fx.pair.point[0],
                fx.pair.point[1],
            ),
            &k.view().end(0),
            &k.view().end(1),
        );
        rm.tangent(&fx.stiffness, &fx.damping, &Vector6::zeros())
    };
    assert!(
        normalised_error(
            &nalgebra::DMatrix::from_column_slice(12, 12, material.stiffness.as_slice()),
            &numeric.stiffness
        ) > 1e-3
    );
}

/// Body on a grounded spring: the squared frequencies of small free vibration are the
/// eigenvalues of M^-1/2 K M^-1/2 with Panjabi's K of eq. (8) and M = diag(m, m, m,
/// I1, I2, I3) (seed 004, eq. (1) without damping and load). Started with the velocity
/// of mode k, the body moves as d(t) = a_k sin(w_k t) / w_k through the time loop.
#[test]
fn free_vibration_runs_at_the_frequencies_of_panjabis_stiffness() {
    let mut rng = Rng(31);
    let fx = Fixture::new(&mut rng);
    let inertia = vertebra_inertia();
    let (phi, moments) = principal(&inertia);
    let u = phi.transpose() * (fx.pair.point[1] - fx.pair.centre[1]);
    let uj = shear(&(-u.cross_matrix()));
    let (ps, ph) = (block_diag(&fx.frame.transpose()), block_diag(&phi));
    let k_body = uj.transpose() * ph.transpose() * ps.transpose() * fx.stiffness * ps * ph * uj;
    let m = 0.25;
    let inv_sqrt_m = Vector6::new(m, m, m, moments.x, moments.y, moments.z).map(|x| 1.0 / x.sqrt());
    let a = Matrix6::from_diagonal(&inv_sqrt_m) * k_body * Matrix6::from_diagonal(&inv_sqrt_m);
    let eig = SymmetricEigen::new(a);
    let w_max = eig.eigenvalues.max().sqrt();
    let dt = 2.0 * PI / w_max / 400.0;
    let mut worst: f64 = 0.0;
    for mode in [eig.eigenvalues.imin(), eig.eigenvalues.imax()] {
        let w = eig.eigenvalues[mode].sqrt();
        // Mode shape in Panjabi's coordinates, scaled to a rotation of ~1e-5 rad.
        let shape = inv_sqrt_m.component_mul(&eig.eigenvectors.column(mode));
        let rate = shape * (1e-5 * w / shape.fixed_rows::<3>(3).norm());
        let mut model = fx.model(inertia, false);
        model.bodies[0].fixed = [true; 6];
        model.bodies[1].velocity = phi * rate.fixed_rows::<3>(0);
        model.bodies[1].angular_velocity = phi * rate.fixed_rows::<3>(3);
        let mut s = CentralDifference::new(&model, dt);
        let steps = (3.0 * 2.0 * PI / w / dt).ceil() as usize;
        let amplitude = rate.norm() / w;
        for n in 1..=steps {
            s.step();
            if n % 7 != 0 {
                continue;
            }
            let t = s.time();
            let r = phi.transpose() * (s.x[1] - fx.pair.centre[1]);
            let th = phi.transpose() * s.rotation_from_initial(1).scaled_axis();
            let got = Vector6::new(r.x, r.y, r.z, th.x, th.y, th.z);
            let expected = rate * (w * t).sin() / w;
            worst = worst.max((got - expected).norm() / amplitude);
        }
    }
    println!("modal motion error {worst:.2e} of the amplitude (dt = T_min / 400, 3 periods)");
    assert!(worst < 1e-3, "{worst:e}");
}

/// Energy: with the moment conjugate to the rotation vector (m = E J^-T(psi) K_r q), the
/// elastic loads derive from W = q^T K q / 2, so the free oscillation of a body on the
/// spring conserves kinetic + elastic energy up to the integrator's O(dt^2) error
/// (bounded, no drift: halving dt divides it by 4) at rotations of 0.3 rad and more;
/// with damping, the dissipated energy the family reports closes the balance.
#[test]
fn free_oscillation_at_large_rotation_conserves_energy() {
    let mut rng = Rng(47);
    let fx = Fixture::new(&mut rng);
    let run = |dt: f64, damped: bool| {
        let mut model = fx.model(vertebra_inertia(), damped);
        model.bodies[0].fixed = [true; 6];
        model.bodies[1].velocity = Vec3::new(0.4, -0.3, 0.2);
        model.bodies[1].angular_velocity = Vec3::new(30.0, -20.0, 45.0);
        let mut s = CentralDifference::new(&model, dt);
        let e0 = s.kinetic_energy();
        let (mut worst, mut max_rotation): (f64, f64) = (0.0, 0.0);
        while s.time() < 0.2 {
            s.step();
            worst = worst.max(s.energies().balance_error.abs() / e0);
            max_rotation = max_rotation.max(s.rotation_from_initial(1).angle());
        }
        (worst, max_rotation, s.energies().damping / e0)
    };
    let (e1, rotation, _) = run(2e-5, false);
    let (e2, _, _) = run(1e-5, false);
    let (ed, _, dissipated) = run(1e-5, true);
    println!(
        "energy error {e1:.2e} (dt 2e-5), {e2:.2e} (dt 1e-5), ratio {:.2}; rotation up to {rotation:.2} rad; damped: error {ed:.2e}, dissipated {dissipated:.2} of E0",
        e1 / e2
    );
    assert!(rotation > 0.3, "rotation {rotation}");
    assert!(
        e1 < 1e-3 && (3.0..5.0).contains(&(e1 / e2)),
        "{e1:e} {e2:e}"
    );
    assert!(dissipated > 0.3 && ed < 1e-3, "{dissipated} {ed:e}");
}

/// Serial and parallel loops give identical bits (`for_each_element`): 700 springs
/// between 1400 bodies in arbitrary states, loads and damper power compared bit for bit.
#[test]
fn parallel_evaluation_gives_the_serial_bits() {
    let mut rng = Rng(5);
    let n = 700;
    let mut mb = hsm::builder::ModelBuilder::new("many", 1.0, Some(1e-5));
    for b in 0..2 * n {
        mb.body(
            0.05 * rng.vec() + Vec3::new(0.0, 0.0, 0.03 * b as f64),
            0.1,
            Mat3::identity() * 1e-4,
        );
    }
    for i in 0..n {
        let s = CoupledSpring {
            id: i as u32 + 1,
            nodes: [NodeRef::Primary(2 * i), NodeRef::Primary(2 * i + 1)],
            frame: rot(rng.vec(), rng.next()),
            stiffness: coupled_matrix(&mut rng, 1e5, 5.0),
            damping: coupled_matrix(&mut rng, 10.0, 1e-3),
        };
        mb.elements().coupled_springs.push(s);
    }
    let model = mb.build();
    let primary = |r: NodeRef| match r {
        NodeRef::Primary(b) => b,
        NodeRef::Secondary(_) => unreachable!(),
    };
    let mut family = CoupledSpringFamily::new(&model, &primary);
    let pos: Vec<Vec3> = model
        .bodies
        .iter()
        .map(|b| b.position + 1e-3 * rng.vec())
        .collect();
    let mut k = hsm::elements::family::KinematicsBuffers::at_rest(&pos);
    for b in 0..2 * n {
        k.turn[b] = rot(rng.vec(), 0.3 * rng.next());
        k.vel[b] = rng.vec();
        k.omega[b] = 10.0 * rng.vec();
    }
    let serial_power = family.evaluate(&k.view());
    let serial: Vec<EndLoads> = (0..n).map(|i| family.end_loads(i)).collect();
    let mut view = k.view();
    view.parallel = true;
    let parallel_power = family.evaluate(&view);
    assert_eq!(serial_power.to_bits(), parallel_power.to_bits());
    for (i, s) in serial.iter().enumerate() {
        assert_eq!(*s, family.end_loads(i), "element {i}");
    }
    assert!(serial_power > 0.0);
}
