//! Reading a measured source: an hsm-style CSV (`t [ms],name [unit],...`) or a file of
//! (time, value) column pairs, one per subject, with what the file says of its units.

use super::{CompareError, OptionNames};
use crate::exchange::iso_mme::{self, IsoChannel};
use crate::plot::PlotError;
use crate::plot::series::{self, Series, Table};
use crate::yardsticks::units::{self, Dimension};
use std::path::{Path, PathBuf};

/// Measured curves of one source, with what their file says of their units.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredSource {
    pub file: PathBuf,
    /// One curve per subject (or the one column picked).
    pub curves: Vec<Series>,
    /// Seconds per time unit and the unit's name.
    pub time: (f64, String),
    /// Unit label of each curve's values, where the file (or the caller) gives one.
    pub units: Vec<Option<String>>,
}

/// FILE or FILE:COLUMN (the colon split only where FILE exists).
pub fn split_spec(
    spec: &str,
    names: &OptionNames,
) -> Result<(PathBuf, Option<String>), CompareError> {
    if Path::new(spec).is_file() {
        return Ok((PathBuf::from(spec), None));
    }
    if let Some((f, c)) = spec.rsplit_once(':')
        && Path::new(f).is_file()
    {
        return Ok((PathBuf::from(f), Some(c.to_string())));
    }
    Err(CompareError(format!(
        "{} {spec}: no such file (give FILE or FILE:COLUMN)",
        names.measured
    )))
}

/// Whether a CSV's header is hsm's `name [unit]` kind (else: column pairs).
fn has_unit_header(file: &Path) -> Result<bool, CompareError> {
    let text = std::fs::read_to_string(file).map_err(|e| PlotError::io(file, e))?;
    let first = text.lines().next().unwrap_or("");
    let f = series::fields(first.trim_start_matches('\u{feff}'));
    Ok(f.first()
        .is_some_and(|h| h.trim().ends_with(']') && h.contains(" [")))
}

fn iso_series(c: IsoChannel) -> (Series, Option<String>) {
    let t = c.times();
    let unit = c.unit.as_deref().map(iso_mme::hsm_unit_label);
    (
        Series {
            label: c.code,
            t,
            y: c.values,
        },
        unit,
    )
}

/// The curves of an ISO-MME source (times in seconds): a channel file, or the channel
/// of a test header `.mme` named by its code (`TEST.mme:11HEAD0000VHACX0`; every
/// channel without one).
fn iso_curves(
    file: &Path,
    column: Option<&str>,
) -> Result<(Vec<Series>, Vec<Option<String>>), CompareError> {
    let channels = if iso_mme::read::is_test_header(file) {
        match column {
            Some(code) => vec![iso_mme::read::read_test_channel(file, code).map_err(CompareError)?],
            None => iso_mme::read::test_channels(file)
                .map_err(CompareError)?
                .iter()
                .map(|(_, f)| iso_mme::read::read_channel(f))
                .collect::<Result<_, _>>()
                .map_err(CompareError)?,
        }
    } else {
        vec![iso_mme::read::read_channel(file).map_err(CompareError)?]
    };
    Ok(channels.into_iter().map(iso_series).unzip())
}

pub(super) fn time_unit(label: &str, whose: &str) -> Result<f64, CompareError> {
    units::si_factor(label, Dimension::TIME).map_err(|e| {
        CompareError(format!(
            "{whose}: time unit: {e} (give a time unit such as s or ms)"
        ))
    })
}

impl MeasuredSource {
    /// Reads `spec` (FILE or FILE:COLUMN, a column named by its header label or its
    /// subject). `time_unit` and `unit` stand in where the file states none; a time
    /// unit that contradicts the header is an error.
    pub fn read(
        spec: &str,
        time_unit: Option<&str>,
        unit: Option<&str>,
        names: &OptionNames,
    ) -> Result<MeasuredSource, CompareError> {
        let (file, column) = split_spec(spec, names)?;
        Self::read_file(&file, column.as_deref(), time_unit, unit, names)
    }

    /// Reads `file`, all its curves or the one `column`.
    pub fn read_file(
        file: &Path,
        column: Option<&str>,
        flag_time: Option<&str>,
        flag_unit: Option<&str>,
        names: &OptionNames,
    ) -> Result<MeasuredSource, CompareError> {
        let file = file.to_path_buf();
        if !file.is_file() {
            return Err(CompareError(format!(
                "{} {}: no such file",
                names.measured,
                file.display()
            )));
        }
        let (curves, label, units): (Vec<Series>, Option<String>, Vec<Option<String>>) =
            if iso_mme::read::is_test_header(&file) || iso_mme::read::is_channel_file(&file) {
                let (c, u) = iso_curves(&file, column)?;
                (c, Some("s".into()), u)
            } else if has_unit_header(&file)? {
                let t = Table::read(&file)?;
                let names: Vec<String> = t.header.iter().skip(1).map(|h| h.0.clone()).collect();
                let mut curves = Vec::new();
                let mut units = Vec::new();
                for n in &names {
                    let (s, u) = t.channel(n).expect("a header column");
                    curves.push(s);
                    units.push((!u.is_empty()).then_some(u));
                }
                let tl = t.header[0].1.clone();
                (curves, (!tl.is_empty()).then_some(tl), units)
            } else {
                let c = series::read_measured(&file)?;
                let n = c.len();
                (c, None, vec![None; n])
            };
        let time = match (label.as_deref(), flag_time) {
            (Some(l), Some(f)) if l != f => {
                return Err(CompareError(format!(
                    "{}: the header gives the time in '{l}', {} says '{f}'",
                    file.display(),
                    names.measured_time_unit
                )));
            }
            (Some(l), _) | (None, Some(l)) => {
                let l = l.to_string();
                (time_unit(&l, &file.display().to_string())?, l)
            }
            (None, None) => {
                return Err(CompareError(format!(
                    "{}: the file does not state its time unit (no `[unit]` in the header); give {} (e.g. ms)",
                    file.display(),
                    names.measured_time_unit
                )));
            }
        };
        let units = units
            .into_iter()
            .map(|u| u.or_else(|| flag_unit.map(String::from)))
            .collect();
        let mut m = MeasuredSource {
            file,
            curves,
            time,
            units,
        };
        if let Some(c) = column {
            let Some(i) = m.curves.iter().position(|s| s.label == c.trim()) else {
                return Err(CompareError(format!(
                    "{}: no column '{c}' (the file has {})",
                    m.file.display(),
                    m.curves
                        .iter()
                        .map(|s| s.label.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            };
            m.curves = vec![m.curves.swap_remove(i)];
            m.units = vec![m.units.swap_remove(i)];
        }
        if m.curves.is_empty() {
            return Err(CompareError(format!("{}: no curves", m.file.display())));
        }
        Ok(m)
    }
}
