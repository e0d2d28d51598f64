//! OpenSim storage (`.sto`) and motion (`.mot`) files of the bodies' kinematics, the
//! layout of OpenSim's BodyKinematics analysis (`<body>_X`, `_Y`, `_Z` the centre of
//! mass, `_Ox`, `_Oy`, `_Oz` its orientation as body-fixed X-Y-Z Euler angles in
//! degrees), so a run's motion opens in OpenSim's plotter and tools.
//!
//! The file (OpenSim documentation, "Storage (.sto) Files" and "Motion (.mot)
//! Files"): a header of lines `name`, `version=1`, `nRows=N`, `nColumns=M` (time
//! included), `inDegrees=yes`, `endheader`, then a tab-separated row of column labels,
//! `time` first, and N rows of numbers. A .sto file's times need not be uniform.
//!
//! Axes: OpenSim's model frame has x forward, y up and z to the right; hsm's decks x
//! forward, y left and z up. A point (x, y, z) of a deck is (x, z, -y) in OpenSim, and a
//! rotation R is T R T^T with T that change of axes. Units: OpenSim works in metres
//! and seconds; the plot file's length and time labels must name units
//! (`yardsticks::units`), or the caller gives the factors.

use crate::model::Vec3;
use crate::output::plotfile::PlotFile;
use nalgebra::{Matrix3, UnitQuaternion};
use std::fmt::Write as _;

/// The change of axes from a deck's (x forward, y left, z up) to OpenSim's (x forward,
/// y up, z right).
pub fn to_opensim_axes() -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0)
}

/// Body-fixed X-Y-Z Euler angles (a, b, c), radians, of R = Rx(a) Ry(b) Rz(c)
/// (Craig, Introduction to Robotics, appendix B: the X-Y-Z fixed-angle set read in
/// reverse); b in [-pi/2, pi/2].
pub fn euler_xyz(r: &Matrix3<f64>) -> Vec3 {
    let b = r[(0, 2)].clamp(-1.0, 1.0).asin();
    if (r[(0, 2)].abs() - 1.0).abs() < 1e-12 {
        // Gimbal lock: a and c turn about one axis; put it all in a.
        return Vec3::new(r[(2, 1)].atan2(r[(1, 1)]), b, 0.0);
    }
    Vec3::new(
        (-r[(1, 2)]).atan2(r[(2, 2)]),
        b,
        (-r[(0, 1)]).atan2(r[(0, 0)]),
    )
}

/// The storage file of the bodies' kinematics: positions in metres (`metres` per
/// length unit), times in seconds (`seconds` per time unit), in OpenSim's axes.
pub fn body_kinematics(plot: &PlotFile, name: &str, metres: f64, seconds: f64) -> String {
    let t = to_opensim_axes();
    let mut labels = vec!["time".to_string()];
    for b in &plot.bodies {
        for c in ["X", "Y", "Z", "Ox", "Oy", "Oz"] {
            labels.push(format!("B{}_{c}", b.id));
        }
    }
    let mut s = String::new();
    let _ = writeln!(s, "{name}");
    let _ = writeln!(s, "version=1");
    let _ = writeln!(s, "nRows={}", plot.frames.len());
    let _ = writeln!(s, "nColumns={}", labels.len());
    let _ = writeln!(s, "inDegrees=yes");
    let _ = writeln!(s, "endheader");
    let _ = writeln!(s, "{}", labels.join("\t"));
    for f in &plot.frames {
        let mut row = vec![f.time * seconds];
        for b in &f.bodies {
            let p = t * b.position * metres;
            let r = UnitQuaternion::from_quaternion(b.rotation).to_rotation_matrix();
            let e = euler_xyz(&(t * r.matrix() * t.transpose())).map(f64::to_degrees);
            row.extend([p.x, p.y, p.z, e.x, e.y, e.z]);
        }
        let _ = writeln!(
            s,
            "{}",
            row.iter()
                .map(|x| format!("{:.10e}", x + 0.0)) // + 0.0: no "-0"
                .collect::<Vec<_>>()
                .join("\t")
        );
    }
    s
}
