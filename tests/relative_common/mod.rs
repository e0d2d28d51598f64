//! Shared fixture of the coupled-spring and disc element tests: two bodies, one
//! attachment point (secondary node) on each, their motion written out by hand as
//! element kinematics, and an entry-by-entry comparison of tangents.
#![allow(dead_code)]

use hsm::builder::ModelBuilder;
use hsm::elements::family::{KinematicsBuffers, rotation_of};
use hsm::model::{Mat3, NodeRef, Vec3};

/// Deterministic numbers in [-1, 1) (a 64-bit LCG), for "arbitrary" but fixed states.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    pub fn vec(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next())
    }
}

/// Rotation by `angle` about `axis` (any length).
pub fn rot(axis: Vec3, angle: f64) -> Mat3 {
    rotation_of(&(axis.normalize() * angle))
}

/// Two bodies (centres `centre`) with attachment points `point` (t = 0, global): body 0
/// carries point 0 (node 1 of the element, the element frame), body 1 point 1.
#[derive(Debug, Clone, Copy)]
pub struct Pair {
    pub centre: [Vec3; 2],
    pub point: [Vec3; 2],
}

/// Motion of one body from t = 0: its centre moves by `shift`, it turns by `turn` about
/// its centre, with centre velocity `v` and angular velocity `w`.
#[derive(Debug, Clone, Copy)]
pub struct BodyMotion {
    pub shift: Vec3,
    pub turn: Mat3,
    pub v: Vec3,
    pub w: Vec3,
}

impl BodyMotion {
    pub fn rest() -> Self {
        BodyMotion {
            shift: Vec3::zeros(),
            turn: Mat3::identity(),
            v: Vec3::zeros(),
            w: Vec3::zeros(),
        }
    }

    /// The rigid motion x -> r (x - o) + o + c with velocity field v + w x (x - o - c)
    /// evaluated for a body whose centre is at `centre` at t = 0.
    pub fn rigid(centre: Vec3, r: Mat3, o: Vec3, c: Vec3, v: Vec3, w: Vec3) -> Self {
        let now = r * (centre - o) + o + c;
        BodyMotion {
            shift: now - centre,
            turn: r,
            v: v + w.cross(&(now - o - c)),
            w,
        }
    }
}

impl Pair {
    /// Element kinematics of the two attachment points (point i on body i).
    pub fn kinematics(&self, motion: &[BodyMotion; 2]) -> KinematicsBuffers {
        let mut k = KinematicsBuffers::at_rest(&self.point);
        for (b, m) in motion.iter().enumerate() {
            let arm = m.turn * (self.point[b] - self.centre[b]);
            k.pos[b] = self.centre[b] + m.shift + arm;
            k.vel[b] = m.v + m.w.cross(&arm);
            k.turn[b] = m.turn;
            k.omega[b] = m.w;
        }
        k
    }

    /// A builder with the two bodies (free, mass `mass`, inertia `inertia`) and the two
    /// attachment points as secondary nodes 0 and 1 (point indices 0 and 1 of
    /// `kinematics`).
    pub fn builder(&self, mass: f64, inertia: Mat3) -> (ModelBuilder, [NodeRef; 2]) {
        let mut mb = ModelBuilder::new("pair", 1.0, Some(1e-5));
        for b in 0..2 {
            mb.body(self.centre[b], mass, inertia);
        }
        let nodes = [mb.node(0, self.point[0]), mb.node(1, self.point[1])];
        (mb, nodes)
    }
}

/// Point index of the fixture's nodes.
pub fn point_of(n: NodeRef) -> usize {
    match n {
        NodeRef::Secondary(i) => i,
        NodeRef::Primary(b) => panic!("the fixture attaches to secondary nodes, not body {b}"),
    }
}

/// Largest entry-by-entry error of `a` against `reference`, each entry measured against
/// the geometric mean of its row's and column's largest entries of `reference` (the
/// blocks of a tangent differ by orders of magnitude in their units).
pub fn normalised_error<R, C, S1, S2>(
    a: &nalgebra::Matrix<f64, R, C, S1>,
    reference: &nalgebra::Matrix<f64, R, C, S2>,
) -> f64
where
    R: nalgebra::Dim,
    C: nalgebra::Dim,
    S1: nalgebra::storage::Storage<f64, R, C>,
    S2: nalgebra::storage::Storage<f64, R, C>,
{
    let (nr, nc) = reference.shape();
    assert_eq!(a.shape(), (nr, nc), "matrices of different shapes");
    let row: Vec<f64> = (0..nr)
        .map(|i| reference.row(i).amax().max(f64::MIN_POSITIVE))
        .collect();
    let col: Vec<f64> = (0..nc)
        .map(|j| reference.column(j).amax().max(f64::MIN_POSITIVE))
        .collect();
    let mut worst = 0.0f64;
    for i in 0..nr {
        for j in 0..nc {
            let e = (a[(i, j)] - reference[(i, j)]).abs() / (row[i] * col[j]).sqrt();
            worst = worst.max(e);
        }
    }
    worst
}
