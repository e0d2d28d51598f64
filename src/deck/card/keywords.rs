//! The header keywords a deck may hold, and the group name diagnostics show
//! for each: the one list of card groups the line splitter knows.

/// Every known header keyword (normalised), in documentation order.
pub const KEYWORDS: &[&str] = &[
    "TITLE",
    "UNITS",
    "CONTROL",
    "PRIMARY NODE",
    "SECONDARY NODE",
    "CURVE",
    "FILTER",
    "SPRING",
    "FRAME",
    "BEAM",
    "SPRING6",
    "DISC",
    "SOLID3",
    "MUSCLE",
    "HYDRODYNAMIC",
    "SURFACE",
    "JOINT",
    "ACTUATOR",
    "CROSS SECTION",
    "CRITERIA",
    "PRESCRIBED MOTION",
    "INITIAL VELOCITY",
    "LOAD",
    "OUTPUT",
    "PLOT",
    "END",
];

/// Group names as diagnostics show them, in the order of `KEYWORDS`.
pub const GROUP_NAMES: &[&str] = &[
    "*TITLE",
    "*UNITS",
    "*CONTROL",
    "*PRIMARY NODE",
    "*SECONDARY NODE",
    "*CURVE",
    "*FILTER",
    "*SPRING",
    "*FRAME",
    "*BEAM",
    "*SPRING6",
    "*DISC",
    "*SOLID3",
    "*MUSCLE",
    "*HYDRODYNAMIC",
    "*SURFACE",
    "*JOINT",
    "*ACTUATOR",
    "*CROSS SECTION",
    "*CRITERIA",
    "*PRESCRIBED MOTION",
    "*INITIAL VELOCITY",
    "*LOAD",
    "*OUTPUT",
    "*PLOT",
    "*END",
];

/// The group name of a normalised keyword ("" when unknown).
pub fn group_name(keyword: &str) -> &'static str {
    KEYWORDS
        .iter()
        .position(|k| *k == keyword)
        .map(|i| GROUP_NAMES[i])
        .unwrap_or("")
}
