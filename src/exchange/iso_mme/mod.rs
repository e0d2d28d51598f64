//! ISO-MME (ISO/TS 13499), the crash-test data exchange format: a test folder holds
//! the test header `<test>.mme`, and in `Channel/` the channel list `<test>.chn` and
//! one file per channel, `<test>.001`, `<test>.002`, ... Every header line is a field
//! name padded to 28 characters, a colon and the value; a channel file's header is
//! followed by its samples, one a line. docs/exchange.md gives the fields written and
//! their sources.

pub mod codes;
pub mod from_run;
pub mod read;
pub mod write;

/// Width of the field-name column of every ISO-MME header line.
pub const NAME_WIDTH: usize = 28;

/// The value ISO-MME writes for a field that has none.
pub const NO_VALUE: &str = "NOVALUE";

/// One channel: the header fields hsm reads and writes, and the samples.
#[derive(Debug, Clone, PartialEq)]
pub struct IsoChannel {
    /// The 16-character channel code (docs/exchange.md, Channel codes).
    pub code: String,
    /// "Name of the channel": free text.
    pub name: String,
    /// "Laboratory channel code": hsm writes the run's channel name (`B10.ax`).
    pub lab_code: String,
    /// "Unit", as ISO-MME spells it (`m/(s*s)`, `N`, `Nm`, `g`); `None` for NOVALUE.
    pub unit: Option<String>,
    /// "Reference system": `global` or `local`, where known.
    pub reference: Option<String>,
    /// "Sampling interval", seconds.
    pub interval: f64,
    /// "Time of first sample", seconds.
    pub first: f64,
    /// The samples (NOVALUE read as NaN).
    pub values: Vec<f64>,
}

impl IsoChannel {
    /// The time of each sample, seconds: first + k * interval.
    pub fn times(&self) -> Vec<f64> {
        (0..self.values.len())
            .map(|k| self.first + k as f64 * self.interval)
            .collect()
    }
}

/// A header line: the name padded to [`NAME_WIDTH`], a colon, the value.
pub fn header_line(name: &str, value: &str) -> String {
    format!("{name:<NAME_WIDTH$}:{value}")
}

/// The unit label hsm's unit reader (src/yardsticks/units.rs) understands for an
/// ISO-MME unit spelling: `Nm` is `N*m`, `(s*s)` is `s^2`; others are kept.
pub fn hsm_unit_label(iso: &str) -> String {
    match iso.trim() {
        "Nm" => "N*m".into(),
        "kNm" => "kN*m".into(),
        "m/(s*s)" => "m/s^2".into(),
        "rad/(s*s)" => "rad/s^2".into(),
        "deg/(s*s)" => "deg/s^2".into(),
        "1" => "-".into(),
        other => other.to_string(),
    }
}
