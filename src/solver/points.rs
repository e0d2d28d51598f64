//! Points where elements attach: every primary node (a body's centre of gravity) and
//! every secondary node. A point is carried rigidly by its body: p = x + R r,
//! v_p = v + omega x (p - x), with r its offset in the body's principal axes. A force f
//! at p acts on the body as f and (p - x) x f; the gather writes that once for every
//! element family.
//!
//! Points are stored body by body: body b owns the contiguous range
//! `first[b]..first[b + 1]`, its centre first, then its secondary nodes in deck order,
//! so the loops over a body's points run over plain slices.

use crate::model::{Mat3, Model, NodeRef, Vec3};
use std::ops::Range;

#[derive(Debug, Clone)]
pub struct PointSet {
    pub body: Vec<u32>,
    /// Offset from the centre of gravity in principal body axes.
    pub offset: Vec<Vec3>,
    pub pos: Vec<Vec3>,
    pub vel: Vec<Vec3>,
    /// p - x of the body, world axes (written with `pos`).
    pub arm: Vec<Vec3>,
    /// Force summed on each point in the current evaluation.
    pub force: Vec<Vec3>,
    /// Body b owns points `first[b]..first[b + 1]`.
    pub first: Vec<usize>,
    /// Point index of each primary node (a body's centre) and of each secondary node.
    primary: Vec<u32>,
    secondary: Vec<u32>,
}

impl PointSet {
    /// `to_body[b]` maps world offsets at t = 0 into body b's principal axes.
    pub fn new(model: &Model, to_body: &[Mat3]) -> Self {
        let nb = model.bodies.len();
        let n = nb + model.secondary_nodes.len();
        let mut on_body: Vec<Vec<usize>> = vec![vec![]; nb];
        for (s, node) in model.secondary_nodes.iter().enumerate() {
            on_body[node.body].push(s);
        }
        let mut set = PointSet {
            body: Vec::with_capacity(n),
            offset: Vec::with_capacity(n),
            pos: Vec::with_capacity(n),
            vel: vec![Vec3::zeros(); n],
            arm: Vec::with_capacity(n),
            force: vec![Vec3::zeros(); n],
            first: Vec::with_capacity(nb + 1),
            primary: vec![0; nb],
            secondary: vec![0; model.secondary_nodes.len()],
        };
        for (b, body) in model.bodies.iter().enumerate() {
            set.first.push(set.body.len());
            set.primary[b] = set.body.len() as u32;
            set.push(b, Vec3::zeros(), body.position, Vec3::zeros());
            for &s in &on_body[b] {
                let p = model.secondary_nodes[s].position;
                set.secondary[s] = set.body.len() as u32;
                set.push(b, to_body[b] * (p - body.position), p, p - body.position);
            }
        }
        set.first.push(set.body.len());
        set
    }

    fn push(&mut self, body: usize, offset: Vec3, pos: Vec3, arm: Vec3) {
        self.body.push(body as u32);
        self.offset.push(offset);
        self.pos.push(pos);
        self.arm.push(arm);
    }

    pub fn index(&self, node: NodeRef) -> usize {
        match node {
            NodeRef::Primary(b) => self.primary[b] as usize,
            NodeRef::Secondary(s) => self.secondary[s] as usize,
        }
    }

    /// The points of body b.
    pub fn of_body(&self, b: usize) -> Range<usize> {
        self.first[b]..self.first[b + 1]
    }

    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
}
