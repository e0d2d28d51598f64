//! Shared fixture of the hsm-plot tests: a hand-made plot file of two bodies whose
//! positions, rotations and velocities are known exactly, with an outline on each.
#![allow(dead_code)]

use hsm::elements::family::Quantity;
use hsm::model::{Units, Vec3};
use hsm::output::plotfile::*;
use hsm::plot::outline::{Attachment, Outlines, Shape};
use nalgebra::UnitQuaternion;
use std::path::PathBuf;

/// Body 2's rotation in frame 1: 30 degrees about y.
pub fn turn() -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vec3::y_axis(), 30f64.to_radians())
}

pub const B2_START: [f64; 3] = [0.0, 0.0, 0.5];
pub const B2_MOVED: [f64; 3] = [0.2, 0.0, 0.45];

/// Body 1 fixed at the origin; body 2 at (0, 0, 0.5) at t = 0, at (0.2, 0, 0.45) and
/// turned 30 degrees about y at t = 0.1, moving at (1, 0, -0.5) and turning at 2 rad/s
/// about y. Node 21 on body 2 at (0.1, 0, 0.5) at t = 0. Spring 31 from body 1 to node
/// 21, muscle 41 from body 1 to body 2 with channels force and length.
pub fn plot_file() -> PlotFile {
    let b2 = Vec3::from(B2_START);
    let n21 = Vec3::new(0.1, 0.0, 0.5);
    let c = Vec3::from(B2_MOVED);
    let q = turn();
    let n21_moved = c + q * (n21 - b2);
    let pose = |p: Vec3, q: UnitQuaternion<f64>| BodyPose {
        position: p,
        rotation: *q.quaternion(),
    };
    let rest = BodyVelocity {
        velocity: Vec3::zeros(),
        angular_velocity: Vec3::zeros(),
    };
    let moving = BodyVelocity {
        velocity: Vec3::new(1.0, 0.0, -0.5),
        angular_velocity: Vec3::new(0.0, 2.0, 0.0),
    };
    let family = PlotFamily {
        kind: hsm::elements::FamilyKind::Muscle,
        name: "muscle".into(),
        prefix: "MU".into(),
        channels: vec![
            PlotChannel {
                name: "force".into(),
                quantity: Quantity::Force,
            },
            PlotChannel {
                name: "length".into(),
                quantity: Quantity::Length,
            },
        ],
        elements: vec![PlotElement {
            id: 41,
            ends: vec![PlotEnd::Body(1), PlotEnd::Body(2)],
        }],
    };
    PlotFile {
        version: 2,
        title: "Two bodies for the picture tests".into(),
        source: "nowhere/two_bodies.hsm".into(),
        units: Units {
            length: "m".into(),
            mass: "kg".into(),
            time: "s".into(),
            force: "N".into(),
        },
        bodies: vec![
            PlotBody {
                id: 1,
                position: Vec3::zeros(),
            },
            PlotBody {
                id: 2,
                position: b2,
            },
        ],
        nodes: vec![PlotNode {
            id: 21,
            body: 2,
            position: n21,
        }],
        springs: vec![PlotSpring {
            id: 31,
            ends: [PlotEnd::Body(1), PlotEnd::Node(21)],
        }],
        families: vec![family],
        sections: vec![],
        plots: vec![],
        frames: vec![
            PlotFrame {
                step: 0,
                time: 0.0,
                bodies: vec![
                    pose(Vec3::zeros(), UnitQuaternion::identity()),
                    pose(b2, UnitQuaternion::identity()),
                ],
                nodes: vec![n21],
                spring_forces: vec![0.0],
                body_velocities: vec![rest, rest],
                node_velocities: vec![Vec3::zeros()],
                element_values: vec![vec![0.0, 0.5]],
                section_loads: vec![],
            },
            PlotFrame {
                step: 1000,
                time: 0.1,
                bodies: vec![pose(Vec3::zeros(), UnitQuaternion::identity()), pose(c, q)],
                nodes: vec![n21_moved],
                spring_forces: vec![-12.5],
                body_velocities: vec![rest, moving],
                node_velocities: vec![
                    moving.velocity + moving.angular_velocity.cross(&(n21_moved - c)),
                ],
                element_values: vec![vec![250.0, (c).norm()]],
                section_loads: vec![],
            },
        ],
        termination: Some(hsm::state::Termination::Normal),
    }
}

/// A square of side 0.1 in the x-z plane around each body: body 1's below it
/// (z from -0.15 to -0.05), body 2's around its centre.
pub fn outlines() -> Outlines {
    let square = |z0: f64| {
        vec![vec![
            Vec3::new(-0.05, 0.0, z0),
            Vec3::new(0.05, 0.0, z0),
            Vec3::new(0.05, 0.0, z0 + 0.1),
            Vec3::new(-0.05, 0.0, z0 + 0.1),
            Vec3::new(-0.05, 0.0, z0),
        ]]
    };
    Outlines {
        shapes: vec![
            Shape {
                name: "below".into(),
                polylines: square(-0.15),
            },
            Shape {
                name: "around".into(),
                polylines: square(-0.05),
            },
        ],
        attachments: vec![
            Attachment {
                body: 1,
                shape: 0,
                offset: Vec3::zeros(),
            },
            Attachment {
                body: 2,
                shape: 1,
                offset: Vec3::zeros(),
            },
        ],
    }
}

/// A fresh, empty directory under cargo's per-target temp dir.
pub fn temp_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("hsm-plot-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// An RGB picture as decoded or rendered: width, height, 3 bytes a pixel.
pub struct Pixels {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
}

impl Pixels {
    pub fn at(&self, x: u32, y: u32) -> [u8; 3] {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// Centroids of the pixels of exactly `colour`, grouped into clusters of pixels
    /// within `radius` of a cluster's first pixel.
    pub fn clusters(&self, colour: [u8; 3], radius: f64) -> Vec<(f64, f64, usize)> {
        let mut c: Vec<(f64, f64, f64, f64, usize)> = vec![]; // seed x, y, sum x, sum y, n
        for y in 0..self.height {
            for x in 0..self.width {
                if self.at(x, y) != colour {
                    continue;
                }
                let (fx, fy) = (x as f64, y as f64);
                match c.iter_mut().find(|k| (k.0 - fx).hypot(k.1 - fy) <= radius) {
                    Some(k) => {
                        k.2 += fx;
                        k.3 += fy;
                        k.4 += 1;
                    }
                    None => c.push((fx, fy, fx, fy, 1)),
                }
            }
        }
        c.into_iter()
            .map(|k| (k.2 / k.4 as f64, k.3 / k.4 as f64, k.4))
            .collect()
    }

    /// Pixels that are not white.
    pub fn inked(&self) -> usize {
        self.rgb.chunks(3).filter(|p| p != &[255, 255, 255]).count()
    }
}
