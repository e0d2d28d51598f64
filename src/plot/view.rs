//! Views and their projection. A view is an orthographic projection: a point p goes to
//! (u, v) = (p . right, p . up) on the page, and its distance from the observer along
//! the line of sight is depth = -p . toward (toward: the unit vector from the scene to
//! the observer, right x up = toward). Axes of the decks: x forward, y left, z up.
//!
//! | view | observer | right | up |
//! | --- | --- | --- | --- |
//! | side | on the right of the subject (-y) | x | z |
//! | front | in front (+x) | y | z |
//! | top | above (+z) | x | y |
//! | oblique | azimuth a from the side view towards the front, elevation e above | | |
//!
//! The oblique observer is at toward = (cos e sin a, -cos e cos a, sin e); up is the
//! global z projected on the page, right = up x toward. Its depth is shown by line
//! intensity (seed 000's varying-intensity method): far lines are drawn fainter.

use crate::model::Vec3;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum View {
    Side,
    Front,
    Top,
    /// Angles in degrees.
    Oblique {
        azimuth: f64,
        elevation: f64,
    },
}

impl View {
    /// The default oblique view: 35 degrees round from the side towards the front,
    /// 20 degrees above.
    pub const OBLIQUE: View = View::Oblique {
        azimuth: 35.0,
        elevation: 20.0,
    };

    /// A view by name: side, front, top, oblique, or oblique:<azimuth>:<elevation>.
    pub fn parse(s: &str) -> Result<View, String> {
        let s = s.trim().to_ascii_lowercase();
        match s.as_str() {
            "side" => return Ok(View::Side),
            "front" => return Ok(View::Front),
            "top" => return Ok(View::Top),
            "oblique" => return Ok(View::OBLIQUE),
            _ => {}
        }
        let angles = s
            .strip_prefix("oblique:")
            .and_then(|r| r.split_once(':'))
            .and_then(|(a, e)| Some((a.parse::<f64>().ok()?, e.parse::<f64>().ok()?)));
        match angles {
            Some((azimuth, elevation)) if elevation.abs() < 90.0 => {
                Ok(View::Oblique { azimuth, elevation })
            }
            _ => Err(format!(
                "unknown view '{s}': expected side, front, top, oblique or oblique:<azimuth deg>:<elevation deg> (|elevation| < 90)"
            )),
        }
    }

    pub fn name(&self) -> String {
        match self {
            View::Side => "side".into(),
            View::Front => "front".into(),
            View::Top => "top".into(),
            View::Oblique { azimuth, elevation } => {
                format!("oblique (azimuth {azimuth} deg, elevation {elevation} deg)")
            }
        }
    }

    /// The name without the oblique view's angles, for small panels.
    pub fn short_name(&self) -> &'static str {
        match self {
            View::Side => "side",
            View::Front => "front",
            View::Top => "top",
            View::Oblique { .. } => "oblique",
        }
    }

    pub fn projection(&self) -> Projection {
        let (right, up) = match *self {
            View::Side => (Vec3::x(), Vec3::z()),
            View::Front => (Vec3::y(), Vec3::z()),
            View::Top => (Vec3::x(), Vec3::y()),
            View::Oblique { azimuth, elevation } => {
                let (a, e) = (azimuth.to_radians(), elevation.to_radians());
                let toward = Vec3::new(e.cos() * a.sin(), -e.cos() * a.cos(), e.sin());
                let up = (Vec3::z() - toward * toward.z).normalize();
                (up.cross(&toward), up)
            }
        };
        Projection {
            right,
            up,
            toward: right.cross(&up),
            // Every view fades far lines: the front view of a neck, its facets and
            // ligaments behind the vertebral bodies, is a tangle without it.
            depth_cue: true,
        }
    }

    /// Labels of the page axes, with the length unit.
    pub fn axis_labels(&self, unit: &str) -> (String, String) {
        match self {
            View::Side => (format!("x [{unit}]"), format!("z [{unit}]")),
            View::Front => (format!("y [{unit}]"), format!("z [{unit}]")),
            View::Top => (format!("x [{unit}]"), format!("y [{unit}]")),
            View::Oblique { .. } => (
                format!("across the view [{unit}]"),
                format!("up the view [{unit}]"),
            ),
        }
    }
}

/// An orthographic projection (see the module comment).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    pub right: Vec3,
    pub up: Vec3,
    pub toward: Vec3,
    /// Lines fade with depth.
    pub depth_cue: bool,
}

impl Projection {
    /// Page coordinates (u, v) of a point.
    pub fn page(&self, p: &Vec3) -> (f64, f64) {
        (p.dot(&self.right), p.dot(&self.up))
    }

    /// Distance behind the page plane through the origin, seen from the observer.
    pub fn depth(&self, p: &Vec3) -> f64 {
        -p.dot(&self.toward)
    }
}

/// Line intensity for a depth within [near, far]: 1 at the nearest, 0.3 at the
/// farthest, linear between (the seed's varying-intensity method).
pub fn intensity(depth: f64, near: f64, far: f64) -> f64 {
    if far > near {
        1.0 - 0.7 * ((depth - near) / (far - near)).clamp(0.0, 1.0)
    } else {
        1.0
    }
}
