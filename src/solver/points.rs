//! Points where elements attach: every primary node (a body's centre of gravity,
//! points 0..n_bodies) and every secondary node (points n_bodies..). A point is
//! carried rigidly by its body: p = x + R r, v_p = v + omega x (p - x), with r its
//! offset in the body's principal axes. A force f at p acts on the body as f and
//! (p - x) x f; `gather` writes that once for every element family.

use crate::model::{Model, NodeRef, Vec3};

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
    /// Points of each body (CSR): body b owns `members[first[b]..first[b + 1]]`, in index order.
    pub first: Vec<usize>,
    pub members: Vec<u32>,
    pub n_bodies: usize,
}

impl PointSet {
    /// `to_body[b]` maps world offsets at t = 0 into body b's principal axes.
    pub fn new(model: &Model, to_body: &[crate::model::Mat3]) -> Self {
        let nb = model.bodies.len();
        let n = nb + model.secondary_nodes.len();
        let mut body = Vec::with_capacity(n);
        let mut offset = Vec::with_capacity(n);
        let mut pos = Vec::with_capacity(n);
        for (b, body_in) in model.bodies.iter().enumerate() {
            body.push(b as u32);
            offset.push(Vec3::zeros());
            pos.push(body_in.position);
        }
        for s in &model.secondary_nodes {
            body.push(s.body as u32);
            offset.push(to_body[s.body] * (s.position - model.bodies[s.body].position));
            pos.push(s.position);
        }
        let mut counts = vec![0usize; nb + 1];
        for &b in &body {
            counts[b as usize + 1] += 1;
        }
        for b in 0..nb {
            counts[b + 1] += counts[b];
        }
        let mut fill = counts.clone();
        let mut members = vec![0u32; n];
        for (p, &b) in body.iter().enumerate() {
            members[fill[b as usize]] = p as u32;
            fill[b as usize] += 1;
        }
        let arm = (0..n)
            .map(|p| pos[p] - model.bodies[body[p] as usize].position)
            .collect();
        PointSet {
            body,
            offset,
            pos,
            vel: vec![Vec3::zeros(); n],
            arm,
            force: vec![Vec3::zeros(); n],
            first: counts,
            members,
            n_bodies: nb,
        }
    }

    pub fn index(&self, node: NodeRef) -> usize {
        match node {
            NodeRef::Primary(b) => b,
            NodeRef::Secondary(s) => self.n_bodies + s,
        }
    }

    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
}
