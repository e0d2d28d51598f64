//! Card layouts (field names, widths and kinds) of every group.

use super::super::card::{Spec, int, real, text};

pub const TITLE: &[Spec] = &[text("TITLE", 80)];
pub const UNITS: &[Spec] = &[
    text("LENGTH", 10),
    text("MASS", 10),
    text("TIME", 10),
    text("FORCE", 10),
];
pub const CONTROL1: &[Spec] = &[
    real("TEND"),
    real("DT"),
    real("DTFRAC"),
    real("DTPRINT"),
    real("DTOUT"),
    real("DTPLOT"),
];
pub const CONTROL2: &[Spec] = &[
    real("GX"),
    real("GY"),
    real("GZ"),
    real("GUNIT"),
    int("NPAR"),
];
pub const PRIMARY1: &[Spec] = &[
    int("ID"),
    real("X"),
    real("Y"),
    real("Z"),
    real("MASS"),
    text("FIXED", 10),
];
pub const PRIMARY2: &[Spec] = &[
    real("IXX"),
    real("IYY"),
    real("IZZ"),
    real("IXY"),
    real("IYZ"),
    real("IZX"),
];
pub const SECONDARY: &[Spec] = &[int("ID"), int("PID"), real("X"), real("Y"), real("Z")];
pub const CURVE_DEF: &[Spec] = &[int("LCID"), int("NPTS"), int("EXTRAP"), text("TITLE", 50)];
pub const CURVE_PTS: &[Spec] = &[
    real("X1"),
    real("Y1"),
    real("X2"),
    real("Y2"),
    real("X3"),
    real("Y3"),
    real("X4"),
    real("Y4"),
];
pub const SPRING1: &[Spec] = &[
    int("ID"),
    int("N1"),
    int("N2"),
    int("ACTION"),
    real("L0"),
    real("SLACK"),
];
pub const SPRING2: &[Spec] = &[real("K"), int("LCID"), real("SCALE"), real("C")];
pub const MOTION: &[Spec] = &[
    int("NODE"),
    int("DOF"),
    int("KIND"),
    int("LCID"),
    real("SF"),
    real("TSF"),
    real("TSTART"),
    int("G"),
];
pub const VELOCITY: &[Spec] = &[
    int("NODE"),
    real("VX"),
    real("VY"),
    real("VZ"),
    real("WX"),
    real("WY"),
    real("WZ"),
];
pub const LOAD: &[Spec] = &[
    int("NODE"),
    int("DOF"),
    int("LCID"),
    real("SF"),
    real("TSF"),
    real("TSTART"),
    int("G"),
];
pub const OUTPUT: &[Spec] = &[
    text("KIND", 10),
    int("ID1"),
    int("ID2"),
    int("ID3"),
    int("ID4"),
    int("ID5"),
    int("ID6"),
    int("ID7"),
];
pub const PLOT: &[Spec] = &[text("CHANNEL", 30), text("TITLE", 50)];
