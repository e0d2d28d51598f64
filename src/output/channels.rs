//! Channel definitions shared by the CSV writer, the listing's peak table and the
//! plot-file header: one name, one dimension and one extractor per quantity, so the
//! three files cannot disagree on what a channel means.

use crate::model::{Units, Vec3};
use crate::state::{BodyState, Energies, NodeState, SectionLoad, SpringState};

/// Physical dimension of a channel; turned into a unit label by [`UnitLabels`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    Time,
    Length,
    Velocity,
    Acceleration,
    Angle,
    AngularVelocity,
    AngularAcceleration,
    Force,
    Moment,
    Energy,
    Mass,
    Inertia,
    Stiffness,
    Damping,
    Volume,
    VolumeRate,
    Pressure,
    /// Pure number (quaternion components, relative errors).
    None,
}

/// Unit labels composed from the deck's `*UNITS` labels. They never scale anything.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitLabels {
    pub time: String,
    pub length: String,
    pub velocity: String,
    pub acceleration: String,
    pub angle: String,
    pub angular_velocity: String,
    pub angular_acceleration: String,
    pub force: String,
    pub moment: String,
    pub energy: String,
    pub mass: String,
    pub inertia: String,
    pub stiffness: String,
    pub damping: String,
    pub volume: String,
    pub volume_rate: String,
    pub pressure: String,
    pub none: String,
}

/// A label that is itself compound (`kg*m`, `N/mm`) is parenthesised before it is
/// combined, so `m/s` over `ms` never reads ambiguously.
fn atom(label: &str) -> String {
    if label.contains(['/', '*', '^', ' ']) {
        format!("({label})")
    } else {
        label.to_string()
    }
}

impl UnitLabels {
    pub fn new(units: &Units) -> Self {
        let l = atom(&units.length);
        let t = atom(&units.time);
        let m = atom(&units.mass);
        let f = atom(&units.force);
        UnitLabels {
            time: units.time.clone(),
            length: units.length.clone(),
            velocity: format!("{l}/{t}"),
            acceleration: format!("{l}/{t}^2"),
            angle: "rad".into(),
            angular_velocity: format!("rad/{t}"),
            angular_acceleration: format!("rad/{t}^2"),
            force: units.force.clone(),
            moment: format!("{f}*{l}"),
            energy: format!("{f}*{l}"),
            mass: units.mass.clone(),
            inertia: format!("{m}*{l}^2"),
            stiffness: format!("{f}/{l}"),
            damping: format!("{f}*{t}/{l}"),
            volume: format!("{l}^3"),
            volume_rate: format!("{l}^3/{t}"),
            pressure: format!("{f}/{l}^2"),
            none: "-".into(),
        }
    }

    pub fn of(&self, dim: Dim) -> &str {
        match dim {
            Dim::Time => &self.time,
            Dim::Length => &self.length,
            Dim::Velocity => &self.velocity,
            Dim::Acceleration => &self.acceleration,
            Dim::Angle => &self.angle,
            Dim::AngularVelocity => &self.angular_velocity,
            Dim::AngularAcceleration => &self.angular_acceleration,
            Dim::Force => &self.force,
            Dim::Moment => &self.moment,
            Dim::Energy => &self.energy,
            Dim::Mass => &self.mass,
            Dim::Inertia => &self.inertia,
            Dim::Stiffness => &self.stiffness,
            Dim::Damping => &self.damping,
            Dim::Volume => &self.volume,
            Dim::VolumeRate => &self.volume_rate,
            Dim::Pressure => &self.pressure,
            Dim::None => &self.none,
        }
    }
}

/// The dimension of an element family's channel quantity (units as for every channel).
pub fn dim_of(q: crate::elements::family::Quantity) -> Dim {
    use crate::elements::family::Quantity;
    match q {
        Quantity::Length => Dim::Length,
        Quantity::Angle => Dim::Angle,
        Quantity::Force => Dim::Force,
        Quantity::Moment => Dim::Moment,
        Quantity::Velocity => Dim::Velocity,
        Quantity::AngularVelocity => Dim::AngularVelocity,
        Quantity::Energy => Dim::Energy,
        Quantity::Dimensionless => Dim::None,
        Quantity::Volume => Dim::Volume,
        Quantity::VolumeRate => Dim::VolumeRate,
        Quantity::Pressure => Dim::Pressure,
    }
}

/// Body channels, in CSV column order: `B<id>.<name>`.
pub const BODY_CHANNELS: [(&str, Dim); 25] = [
    ("x", Dim::Length),
    ("y", Dim::Length),
    ("z", Dim::Length),
    ("dx", Dim::Length),
    ("dy", Dim::Length),
    ("dz", Dim::Length),
    ("vx", Dim::Velocity),
    ("vy", Dim::Velocity),
    ("vz", Dim::Velocity),
    ("ax", Dim::Acceleration),
    ("ay", Dim::Acceleration),
    ("az", Dim::Acceleration),
    ("rx", Dim::Angle),
    ("ry", Dim::Angle),
    ("rz", Dim::Angle),
    ("wx", Dim::AngularVelocity),
    ("wy", Dim::AngularVelocity),
    ("wz", Dim::AngularVelocity),
    ("alx", Dim::AngularAcceleration),
    ("aly", Dim::AngularAcceleration),
    ("alz", Dim::AngularAcceleration),
    ("qw", Dim::None),
    ("qx", Dim::None),
    ("qy", Dim::None),
    ("qz", Dim::None),
];

/// Value of body channel `i` (index into [`BODY_CHANNELS`]); `initial` is the
/// body's centre of gravity at t = 0.
pub fn body_value(i: usize, s: &BodyState, initial: &Vec3) -> f64 {
    let q = s.rotation.quaternion();
    match i {
        0..=2 => s.position[i],
        3..=5 => s.position[i - 3] - initial[i - 3],
        6..=8 => s.velocity[i - 6],
        9..=11 => s.acceleration[i - 9],
        12..=14 => s.planar_angles[i - 12],
        15..=17 => s.angular_velocity[i - 15],
        18..=20 => s.angular_acceleration[i - 18],
        21 => q.w,
        22 => q.i,
        23 => q.j,
        24 => q.k,
        _ => unreachable!("body channel index {i}"),
    }
}

/// Body channels that have a meaningful peak (the listing's peak table): all but the
/// absolute position (its peak is the displacement's plus a constant) and the
/// quaternion components (no physical peak).
pub const BODY_PEAK_CHANNELS: [usize; 18] = [
    3, 4, 5, 12, 13, 14, 6, 7, 8, 9, 10, 11, 15, 16, 17, 18, 19, 20,
];

/// Reaction channels of a constrained body, appended after [`BODY_CHANNELS`].
pub const REACTION_CHANNELS: [(&str, Dim); 6] = [
    ("fx", Dim::Force),
    ("fy", Dim::Force),
    ("fz", Dim::Force),
    ("mx", Dim::Moment),
    ("my", Dim::Moment),
    ("mz", Dim::Moment),
];

pub fn reaction_value(i: usize, s: &BodyState) -> f64 {
    load_component(i, &s.reaction_force, &s.reaction_moment)
}

/// Component i of the load (force, moment): fx fy fz mx my mz.
fn load_component(i: usize, force: &Vec3, moment: &Vec3) -> f64 {
    match i {
        0..=2 => force[i],
        3..=5 => moment[i - 3],
        _ => unreachable!("load component index {i}"),
    }
}

/// Secondary-node channels: `N<id>.<name>`.
pub const NODE_CHANNELS: [(&str, Dim); 6] = [
    ("x", Dim::Length),
    ("y", Dim::Length),
    ("z", Dim::Length),
    ("vx", Dim::Velocity),
    ("vy", Dim::Velocity),
    ("vz", Dim::Velocity),
];

pub fn node_value(i: usize, s: &NodeState) -> f64 {
    match i {
        0..=2 => s.position[i],
        3..=5 => s.velocity[i - 3],
        _ => unreachable!("node channel index {i}"),
    }
}

/// Prefix of the spring channels (the registry's): `S<id>.force`.
pub const SPRING_PREFIX: &str = crate::elements::FamilyKind::Spring.prefix();

/// Spring channels: `S<id>.<name>`.
pub const SPRING_CHANNELS: [(&str, Dim); 6] = [
    ("length", Dim::Length),
    ("elongation", Dim::Length),
    ("rate", Dim::Velocity),
    ("force", Dim::Force),
    ("damping_force", Dim::Force),
    ("energy", Dim::Energy),
];

pub fn spring_value(i: usize, s: &SpringState) -> f64 {
    match i {
        0 => s.length,
        1 => s.elongation,
        2 => s.rate,
        3 => s.force,
        4 => s.damping_force,
        5 => s.energy,
        _ => unreachable!("spring channel index {i}"),
    }
}

/// Prefix of the cross-section channels: `XS<id>.fx`.
pub const SECTION_PREFIX: &str = "XS";

/// Cross-section channels: `XS<id>.<name>`, the force and the moment about the
/// section's point that side B applies to side A, in the section's axes.
/// The same six components as a body's reaction.
pub const SECTION_CHANNELS: [(&str, Dim); 6] = REACTION_CHANNELS;

pub fn section_value(i: usize, s: &SectionLoad) -> f64 {
    load_component(i, &s.force, &s.moment)
}

/// Energy channels: `E.<name>`.
pub const ENERGY_CHANNELS: [(&str, Dim); 7] = [
    ("kinetic", Dim::Energy),
    ("internal", Dim::Energy),
    ("damping", Dim::Energy),
    ("external_work", Dim::Energy),
    ("reaction_work", Dim::Energy),
    ("balance_error", Dim::Energy),
    ("relative_error", Dim::None),
];

pub fn energy_value(i: usize, e: &Energies) -> f64 {
    match i {
        0 => e.kinetic,
        1 => e.internal,
        2 => e.damping,
        3 => e.external_work,
        4 => e.reaction_work,
        5 => e.balance_error,
        6 => relative_error(e),
        _ => unreachable!("energy channel index {i}"),
    }
}

/// The largest magnitude among the energy terms of the balance: kinetic, internal,
/// damping, external work and reaction work.
pub fn largest_energy(e: &Energies) -> f64 {
    [
        e.kinetic,
        e.internal,
        e.damping,
        e.external_work,
        e.reaction_work,
    ]
    .iter()
    .fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Balance error divided by [`largest_energy`]; 0 when both are 0 (a model at rest
/// balances exactly), +-inf when only the denominator is 0.
pub fn relative_error(e: &Energies) -> f64 {
    let d = largest_energy(e);
    if d == 0.0 && e.balance_error == 0.0 {
        0.0
    } else {
        e.balance_error / d
    }
}
