//! ISO-MME channel codes for hsm's channels (ISO/TS 13499 RED B, the codification;
//! docs/exchange.md, Channel codes). A code is 16 characters: test object (1),
//! position (1), main location (4), fine locations 1, 2 and 3 (2 each), physical
//! dimension (2), direction (1) and filter class (1).

use crate::yardsticks::units::{self, Dimension};

/// What a channel measures: the ISO physical dimension, the unit ISO-MME writes it in
/// and the SI dimension of hsm's label for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Physical {
    /// Two letters: AC, VE, DS, AN, AV, AA, FO, MO, EN, QU.
    pub code: &'static str,
    /// The ISO default unit of that dimension.
    pub iso_unit: &'static str,
    pub si: Dimension,
}

const fn physical(code: &'static str, iso_unit: &'static str, si: Dimension) -> Physical {
    Physical { code, iso_unit, si }
}

pub const DISPLACEMENT: Physical = physical("DS", "m", Dimension::LENGTH);
pub const VELOCITY: Physical = physical("VE", "m/s", Dimension::VELOCITY);
pub const ACCELERATION: Physical = physical("AC", "m/(s*s)", Dimension::ACCELERATION);
pub const ANGLE: Physical = physical("AN", "rad", Dimension::NONE);
pub const ANGULAR_VELOCITY: Physical = physical("AV", "rad/s", Dimension::ANGULAR_VELOCITY);
pub const ANGULAR_ACCELERATION: Physical =
    physical("AA", "rad/(s*s)", Dimension::ANGULAR_ACCELERATION);
pub const FORCE: Physical = physical("FO", "N", Dimension::FORCE);
pub const MOMENT: Physical = physical("MO", "Nm", Dimension::MOMENT);
pub const ENERGY: Physical = physical("EN", "J", Dimension::MOMENT);
pub const QUATERNION: Physical = physical("QU", "1", Dimension::NONE);

/// How one hsm channel is coded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kind {
    pub physical: Physical,
    /// X, Y, Z or 0 (undefined: along an element, or a scalar).
    pub direction: char,
    /// Whether the channel is a vector component in the deck's axes (x forward, y
    /// left, z up), which ISO-MME wants in SAE J211's (x forward, y right, z down):
    /// its Y and Z components change sign.
    pub deck_axes: bool,
    /// Whether the channel may take a mapped location (`--iso-map`): a body's
    /// position `x y z` and orientation `q*` stay generic (their codes would clash
    /// with `dx` and with each other).
    pub mappable: bool,
}

fn axis(c: char) -> char {
    c.to_ascii_uppercase()
}

/// The kind of a body, node or cross-section quantity (`ax`, `wy`, `fz`, ...).
fn vector_kind(q: &str) -> Option<Kind> {
    let (stem, last) = q.split_at(q.len().checked_sub(1)?);
    let dir = last
        .chars()
        .next()
        .filter(|c| matches!(c, 'x' | 'y' | 'z' | 'w'))?;
    let (physical, mappable) = match stem {
        "" => (DISPLACEMENT, false),
        "d" => (DISPLACEMENT, true),
        "v" => (VELOCITY, true),
        "a" => (ACCELERATION, true),
        "r" => (ANGLE, true),
        "w" => (ANGULAR_VELOCITY, true),
        "al" => (ANGULAR_ACCELERATION, true),
        "q" => (QUATERNION, false),
        "f" => (FORCE, true),
        "m" => (MOMENT, true),
        _ => return None,
    };
    if dir == 'w' && physical != QUATERNION {
        return None;
    }
    Some(Kind {
        physical,
        direction: if dir == 'w' { '0' } else { axis(dir) },
        deck_axes: true,
        mappable,
    })
}

fn scalar(physical: Physical) -> Kind {
    Kind {
        physical,
        direction: '0',
        deck_axes: false,
        mappable: true,
    }
}

/// The kind of an hsm channel `<item>.<quantity>` with unit label `unit`, or `None`
/// for a channel ISO-MME has no dimension for (a pure number such as
/// `E.relative_error`).
pub fn kind_of(channel: &str, unit: &str) -> Option<Kind> {
    let (item, q) = channel.split_once('.')?;
    let prefix: String = item
        .chars()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect();
    match prefix.as_str() {
        "B" | "N" | "XS" => return vector_kind(q),
        "S" => {
            return Some(scalar(match q {
                "length" | "elongation" => DISPLACEMENT,
                "rate" => VELOCITY,
                "force" | "damping_force" => FORCE,
                "energy" => ENERGY,
                _ => return None,
            }));
        }
        "E" if q != "relative_error" => return Some(scalar(ENERGY)),
        _ => {}
    }
    // Element channels: by the dimension of their unit.
    let u = units::parse(unit)?;
    let energy = ["energy", "dissipated", "work"]
        .iter()
        .any(|w| q.contains(w));
    let d = u.dimension;
    let physical = if d == Dimension::LENGTH {
        DISPLACEMENT
    } else if d == Dimension::VELOCITY {
        VELOCITY
    } else if d == Dimension::FORCE {
        FORCE
    } else if d == Dimension::MOMENT {
        if energy { ENERGY } else { MOMENT }
    } else if d == Dimension::ANGULAR_VELOCITY {
        ANGULAR_VELOCITY
    } else if d == Dimension::NONE && unit.trim() == "rad" {
        ANGLE
    } else {
        return None;
    };
    Some(scalar(physical))
}

/// The parts of a code that are the same for every channel of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Occupant {
    /// Test object, one character (`1`: vehicle 1).
    pub test_object: char,
    /// Seat position, one character (`1`: front left).
    pub position: char,
    /// Fine location 3, two characters: the dummy or human model (`00`: not
    /// defined; `VH`: 50th percentile human male model).
    pub model: String,
}

impl Default for Occupant {
    fn default() -> Self {
        Occupant {
            test_object: '1',
            position: '1',
            model: "00".into(),
        }
    }
}

/// The main location and fine locations 1 and 2 (8 characters) of a channel that
/// has no mapped location: `0000` (undefined) and `0000`.
pub const GENERIC_LOCATION: &str = "00000000";

/// Filter class of hsm's results: `0`, unfiltered.
pub const UNFILTERED: char = '0';

/// Whether `s` is `n` upper-case letters or digits (the characters of a code).
pub fn is_code_part(s: &str, n: usize) -> bool {
    s.len() == n
        && s.chars()
            .all(|c| c.is_ascii_digit() || c.is_ascii_uppercase())
}

/// The 16-character code of a channel of kind `kind` at `location` (8 characters).
pub fn code(occupant: &Occupant, location: &str, kind: &Kind) -> String {
    format!(
        "{}{}{location}{}{}{}{UNFILTERED}",
        occupant.test_object, occupant.position, occupant.model, kind.physical.code, kind.direction
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO/TS 13499 RED B codes of the channels the brief names: head CG acceleration
    /// x of a 50th male human model in vehicle 1, front left, unfiltered, is
    /// 11HEAD0000VHACX0; upper neck moment y is 11NECKUP00VHMOY0.
    #[test]
    fn codes_of_head_acceleration_and_upper_neck_moment() {
        let occ = Occupant {
            model: "VH".into(),
            ..Occupant::default()
        };
        let k = kind_of("B10.ax", "m/s^2").unwrap();
        assert_eq!(code(&occ, "HEAD0000", &k), "11HEAD0000VHACX0");
        let k = kind_of("XS1.my", "N*m").unwrap();
        assert_eq!(code(&occ, "NECKUP00", &k), "11NECKUP00VHMOY0");
        assert!(kind_of("E.relative_error", "-").is_none());
        assert_eq!(kind_of("B3.qw", "-").unwrap().direction, '0');
        assert!(!kind_of("B3.x", "m").unwrap().mappable);
        assert_eq!(kind_of("DS4.axial_force", "N").unwrap().physical, FORCE);
    }
}
