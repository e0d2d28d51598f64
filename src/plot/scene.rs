//! The model's geometry at one instant, in global axes, ready to project: body centres,
//! secondary nodes, every spring and element as a line between its two ends, and the
//! bone outlines carried by their bodies.

use super::outline::Outlines;
use crate::elements::FamilyKind;
use crate::model::Vec3;
use crate::output::plotfile::{PlotEnd, PlotFile, PlotFrame};
use nalgebra::UnitQuaternion;
use std::collections::HashMap;

/// Header positions of the plot file's bodies and secondary nodes by user id (the reader
/// has checked that every end an element or spring names is listed).
pub struct EndIndex {
    bodies: HashMap<u32, usize>,
    nodes: HashMap<u32, usize>,
}

impl EndIndex {
    pub fn of(plot: &PlotFile) -> Self {
        EndIndex {
            bodies: plot
                .bodies
                .iter()
                .enumerate()
                .map(|(i, b)| (b.id, i))
                .collect(),
            nodes: plot
                .nodes
                .iter()
                .enumerate()
                .map(|(i, n)| (n.id, i))
                .collect(),
        }
    }

    /// Index of body `id` in `PlotFile::bodies`.
    pub fn body(&self, id: u32) -> usize {
        self.bodies[&id]
    }

    /// Index of secondary node `id` in `PlotFile::nodes`.
    pub fn node(&self, id: u32) -> usize {
        self.nodes[&id]
    }
}

/// Where the pictures are seen from. Pictures move with the model by default: a sled
/// run carries the neck metres away, and a fixed view of all of it shows a dot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Camera {
    /// Fixed in the lab (global axes).
    Fixed,
    /// Moving with a body's centre of gravity (e.g. the sled-driven T1).
    Body(u32),
    /// Moving with the mean of the bodies' centres of gravity (unweighted: the plot
    /// file has no masses).
    Centre,
}

impl Camera {
    /// The default camera for a run: fixed when some body never moves (the model has
    /// a ground, and a view fixed to it keeps the model in the frame and the ground
    /// still), else moving with the model's centre (a sled run, a free flight).
    pub fn default_for(plot: &PlotFile) -> Camera {
        let size = plot
            .bodies
            .iter()
            .flat_map(|a| {
                plot.bodies
                    .iter()
                    .map(move |b| (a.position - b.position).norm())
            })
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let still = |i: usize| {
            plot.frames.iter().all(|f| {
                f.bodies
                    .get(i)
                    .is_some_and(|b| (b.position - plot.bodies[i].position).norm() <= 1e-9 * size)
            })
        };
        if !plot.frames.is_empty() && (0..plot.bodies.len()).any(still) {
            Camera::Fixed
        } else {
            Camera::Centre
        }
    }

    /// How far the camera has moved at `frame` since t = 0.
    pub fn displacement(&self, plot: &PlotFile, frame: &PlotFrame) -> Result<Vec3, String> {
        match *self {
            Camera::Fixed => Ok(Vec3::zeros()),
            Camera::Body(id) => {
                let i = plot
                    .bodies
                    .iter()
                    .position(|b| b.id == id)
                    .ok_or_else(|| format!("body {id} to follow is not in the plot file"))?;
                Ok(frame.bodies[i].position - plot.bodies[i].position)
            }
            Camera::Centre => {
                let n = plot.bodies.len().min(frame.bodies.len());
                if n == 0 {
                    return Ok(Vec3::zeros());
                }
                let sum = (0..n).fold(Vec3::zeros(), |s, i| {
                    s + frame.bodies[i].position - plot.bodies[i].position
                });
                Ok(sum / n as f64)
            }
        }
    }

    /// The note, short, for a caption.
    pub fn short_note(&self) -> String {
        match self {
            Camera::Fixed => String::new(),
            Camera::Body(id) => format!(" (moving with body {id})"),
            Camera::Centre => " (moving with the centre)".into(),
        }
    }

    /// What a title says about the camera.
    pub fn note(&self) -> String {
        match self {
            Camera::Fixed => String::new(),
            Camera::Body(id) => format!(" (camera moving with body {id})"),
            Camera::Centre => " (camera moving with the model's centre)".into(),
        }
    }
}

/// What a line stands for (its colour).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineKind {
    Spring,
    /// An element of a family beyond springs.
    Element(FamilyKind),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub a: Vec3,
    pub b: Vec3,
    pub kind: LineKind,
    /// Axial force (springs) or main force (elements); NaN when the file has none.
    pub force: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub time: f64,
    /// Centre of gravity of each body, header order.
    pub bodies: Vec<Vec3>,
    pub nodes: Vec<Vec3>,
    pub segments: Vec<Segment>,
    /// Bone outlines in global axes.
    pub outlines: Vec<Vec<Vec3>>,
}

impl Scene {
    /// The model at t = 0 as the header gives it (every rotation the identity).
    pub fn undeformed(plot: &PlotFile, outlines: &Outlines) -> Scene {
        let bodies: Vec<Vec3> = plot.bodies.iter().map(|b| b.position).collect();
        let rotations = vec![UnitQuaternion::identity(); bodies.len()];
        let nodes: Vec<Vec3> = plot.nodes.iter().map(|n| n.position).collect();
        build(plot, 0.0, bodies, rotations, nodes, None, outlines)
    }

    /// The model in one frame of the file.
    pub fn of_frame(plot: &PlotFile, frame: &PlotFrame, outlines: &Outlines) -> Scene {
        let bodies = frame.bodies.iter().map(|b| b.position).collect();
        // The file keeps the quaternions as written; normalise for the rotation.
        let rotations = frame
            .bodies
            .iter()
            .map(|b| UnitQuaternion::from_quaternion(b.rotation))
            .collect();
        build(
            plot,
            frame.time,
            bodies,
            rotations,
            frame.nodes.clone(),
            Some(frame),
            outlines,
        )
    }

    /// The scene moved by `d` (to draw it relative to a moving body, say).
    pub fn shifted(mut self, d: Vec3) -> Scene {
        let points = self
            .bodies
            .iter_mut()
            .chain(&mut self.nodes)
            .chain(self.segments.iter_mut().flat_map(|s| [&mut s.a, &mut s.b]))
            .chain(self.outlines.iter_mut().flatten());
        for p in points {
            *p += d;
        }
        self
    }

    /// The model in a frame as seen from `camera` (translation only): every point
    /// less the camera's displacement since t = 0.
    pub fn following(
        plot: &PlotFile,
        frame: &PlotFrame,
        outlines: &Outlines,
        camera: Camera,
    ) -> Result<Scene, String> {
        let scene = Scene::of_frame(plot, frame, outlines);
        Ok(scene.shifted(-camera.displacement(plot, frame)?))
    }

    /// Every point drawn: for bounds.
    pub fn points(&self) -> impl Iterator<Item = &Vec3> {
        self.bodies
            .iter()
            .chain(&self.nodes)
            .chain(self.segments.iter().flat_map(|s| [&s.a, &s.b]))
            .chain(self.outlines.iter().flatten())
    }
}

fn build(
    plot: &PlotFile,
    time: f64,
    bodies: Vec<Vec3>,
    rotations: Vec<UnitQuaternion<f64>>,
    nodes: Vec<Vec3>,
    frame: Option<&PlotFrame>,
    outlines: &Outlines,
) -> Scene {
    let index = EndIndex::of(plot);
    let at = |e: PlotEnd| match e {
        PlotEnd::Body(id) => bodies[index.body(id)],
        PlotEnd::Node(id) => nodes[index.node(id)],
    };
    let mut segments = Vec::new();
    for (i, s) in plot.springs.iter().enumerate() {
        let force = frame.map_or(f64::NAN, |f| f.spring_forces[i]);
        segments.push(Segment {
            a: at(s.ends[0]),
            b: at(s.ends[1]),
            kind: LineKind::Spring,
            force,
        });
    }
    for (f, fam) in plot.families.iter().enumerate() {
        let main = fam.main_force();
        let kind = fam.kind;
        for (i, e) in fam.elements.iter().enumerate() {
            let force = match (frame, main) {
                (Some(fr), Some(c)) => fr.element(fam, f, i)[c],
                _ => f64::NAN,
            };
            for (a, b) in element_edges(e.ends.len()) {
                segments.push(Segment {
                    a: at(e.ends[a]),
                    b: at(e.ends[b]),
                    kind: LineKind::Element(kind),
                    force,
                });
            }
        }
    }
    let mut lines = Vec::new();
    for (i, b) in plot.bodies.iter().enumerate() {
        for l in outlines.of_body(b.id) {
            let (c, r) = (bodies[i], rotations[i]);
            lines.push(l.iter().map(|p| c + r * p).collect());
        }
    }
    Scene {
        time,
        bodies,
        nodes,
        segments,
        outlines: lines,
    }
}

/// The edges drawn for an element of `n` points: the line of a two-point element, the
/// twelve edges of an eight-point hexahedron (points 1-4 one face, 5-8 the other, in
/// order), otherwise the closed polygon through the points in order.
pub fn element_edges(n: usize) -> Vec<(usize, usize)> {
    match n {
        2 => vec![(0, 1)],
        8 => (0..4)
            .flat_map(|i| [(i, (i + 1) % 4), (4 + i, 4 + (i + 1) % 4), (i, i + 4)])
            .collect(),
        _ => (0..n).map(|i| (i, (i + 1) % n)).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::element_edges;

    #[test]
    fn element_edges_of_a_line_a_hexahedron_and_a_polygon() {
        assert_eq!(element_edges(2), vec![(0, 1)]);
        let hex = element_edges(8);
        assert_eq!(hex.len(), 12);
        // Every point of a hexahedron is on three edges.
        for p in 0..8 {
            assert_eq!(hex.iter().filter(|(a, b)| *a == p || *b == p).count(), 3);
        }
        assert_eq!(element_edges(3), vec![(0, 1), (1, 2), (2, 0)]);
    }
}
