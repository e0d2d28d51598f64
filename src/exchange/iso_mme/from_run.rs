//! A run's channels as ISO-MME channels: codes (`codes`), SI values in ISO's default
//! units from the run's unit labels, SAE J211 axes, and the sampling checked constant
//! (docs/exchange.md, ISO-MME).

use super::IsoChannel;
use super::codes::{self, GENERIC_LOCATION, Kind, Occupant, QUATERNION};
use crate::plot::series::Table;
use crate::yardsticks::units::{Dimension, si_factor};

/// What the user chose for the codes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ExportOptions {
    pub occupant: Occupant,
    /// (item, location): `B10` -> `HEAD0000`, `XS1` -> `NECKUP00`.
    pub map: Vec<(String, String)>,
    /// Write only the channels of mapped items.
    pub mapped_only: bool,
}

/// The channels to write, and the run channels left out (no ISO dimension).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunChannels {
    pub channels: Vec<IsoChannel>,
    pub skipped: Vec<String>,
}

/// Parses `ITEM=LOCATION` of `--iso-map`: LOCATION is the main location and fine
/// locations 1 and 2, 8 upper-case letters or digits (`HEAD0000`, `NECKUP00`).
pub fn parse_map(spec: &str) -> Result<(String, String), String> {
    let Some((item, loc)) = spec.split_once('=') else {
        return Err(format!(
            "--iso-map {spec}: expected ITEM=LOCATION, e.g. B10=HEAD0000 or XS1=NECKUP00"
        ));
    };
    let (item, loc) = (item.trim(), loc.trim());
    if !codes::is_code_part(loc, 8) {
        return Err(format!(
            "--iso-map {spec}: the location must be 8 upper-case letters or digits (main location and fine locations 1 and 2 of ISO/TS 13499, e.g. HEAD0000, NECKUP00, THSP0100)"
        ));
    }
    if item.is_empty() || item.contains('.') {
        return Err(format!(
            "--iso-map {spec}: ITEM is a body, node or cross section of the run (B10, N3, XS1), not a channel"
        ));
    }
    Ok((item.to_string(), loc.to_string()))
}

/// Seconds per time unit of a table and its sampling (first time, interval), or why
/// the table cannot be written (ISO-MME has one constant interval per channel).
fn sampling(t: &Table) -> Result<(f64, f64), String> {
    let file = t.file.display();
    let label = &t.header[0].1;
    let s = si_factor(label, Dimension::TIME).map_err(|e| {
        format!("{file}: time: {e}; ISO-MME is in seconds: give the deck a *UNITS card (docs/deck-format.md) and run it again")
    })?;
    let time = &t.columns[0];
    if time.len() < 2 {
        return Err(format!(
            "{file}: {} rows: a channel needs two samples at least",
            time.len()
        ));
    }
    let n = time.len();
    let dt = (time[n - 1] - time[0]) / (n - 1) as f64;
    if dt <= 0.0 {
        return Err(format!("{file}: the time does not increase"));
    }
    // The CSV rounds times to its digits; a row off the grid by more than 1 % of the
    // interval is a change of interval.
    for (k, &tk) in time.iter().enumerate() {
        if (tk - (time[0] + k as f64 * dt)).abs() > 0.01 * dt {
            return Err(format!(
                "{file}: row {}: t = {tk} is off the constant interval {dt} of the file; ISO-MME needs one sampling interval per channel (write the results at a fixed interval: *OUTPUT, docs/deck-format.md)",
                k + 2
            ));
        }
    }
    Ok((time[0] * s, dt * s))
}

fn reference_of(item: &str) -> Option<String> {
    if item.starts_with("XS") {
        Some("local".into())
    } else if item.starts_with('B') || item.starts_with('N') {
        Some("global".into())
    } else {
        None
    }
}

/// The SI factor of one column, or the error that asks for its unit.
fn factor(t: &Table, name: &str, unit: &str, kind: &Kind) -> Result<f64, String> {
    if kind.physical == QUATERNION {
        return Ok(1.0);
    }
    si_factor(unit, kind.physical.si).map_err(|e| {
        format!(
            "{}: {name}: {e}; ISO-MME writes it in {}: give the deck a *UNITS card naming units hsm knows (docs/deck-format.md) and run it again",
            t.file.display(),
            kind.physical.iso_unit
        )
    })
}

/// The ISO-MME channels of a run's tables.
pub fn channels_of_tables(tables: &[Table], opt: &ExportOptions) -> Result<RunChannels, String> {
    let mut out = RunChannels::default();
    let mut used = vec![false; opt.map.len()];
    for t in tables {
        let (first, interval) = sampling(t)?;
        let mut accel: Vec<(String, [Option<usize>; 3])> = vec![];
        for (c, (name, unit)) in t.header.iter().enumerate().skip(1) {
            let Some(kind) = codes::kind_of(name, unit) else {
                out.skipped.push(name.clone());
                continue;
            };
            let item = name.split_once('.').map_or("", |s| s.0);
            let mapped = opt.map.iter().position(|(i, _)| i == item);
            if let Some(m) = mapped {
                used[m] = true;
            }
            let location = match mapped {
                Some(m) if kind.mappable => opt.map[m].1.as_str(),
                _ if opt.mapped_only => continue,
                _ => GENERIC_LOCATION,
            };
            let k = factor(t, name, unit, &kind)?;
            let flip = kind.deck_axes && matches!(kind.direction, 'Y' | 'Z');
            let k = if flip { -k } else { k };
            let values: Vec<f64> = t.columns[c].iter().map(|v| v * k).collect();
            if location != GENERIC_LOCATION && kind.physical == codes::ACCELERATION {
                let slot = match accel.iter().position(|(i, _)| i == item) {
                    Some(p) => p,
                    None => {
                        accel.push((item.to_string(), [None; 3]));
                        accel.len() - 1
                    }
                };
                let axis = match kind.direction {
                    'X' => 0,
                    'Y' => 1,
                    _ => 2,
                };
                accel[slot].1[axis] = Some(out.channels.len());
            }
            out.channels.push(IsoChannel {
                code: codes::code(&opt.occupant, location, &kind),
                name: format!("hsm {name}"),
                lab_code: name.clone(),
                unit: Some(kind.physical.iso_unit.into()),
                reference: reference_of(item),
                interval,
                first,
                values,
            });
        }
        // A mapped body's resultant acceleration (what HIC and the 3 ms clip read).
        for (item, [x, y, z]) in accel {
            let (Some(x), Some(y), Some(z)) = (x, y, z) else {
                continue;
            };
            let c = &out.channels;
            let values = (0..c[x].values.len())
                .map(|k| {
                    (c[x].values[k].powi(2) + c[y].values[k].powi(2) + c[z].values[k].powi(2))
                        .sqrt()
                })
                .collect();
            let mut code = c[x].code.clone();
            code.replace_range(14..15, "R");
            let r = IsoChannel {
                code,
                name: format!("hsm {item} resultant acceleration"),
                lab_code: format!("{item}.a"),
                values,
                ..c[x].clone()
            };
            out.channels.push(r);
        }
    }
    if let Some(m) = used.iter().position(|u| !u) {
        return Err(format!(
            "--iso-map {}={}: the run has no channel of {} (its CSV files name bodies B<id>, nodes N<id>, cross sections XS<id>: docs/output-format.md)",
            opt.map[m].0, opt.map[m].1, opt.map[m].0
        ));
    }
    let mut seen: Vec<(&str, &str)> = vec![];
    for c in &out.channels {
        if c.code.get(2..10) == Some(GENERIC_LOCATION) {
            continue;
        }
        if let Some((_, other)) = seen.iter().find(|(code, _)| *code == c.code) {
            return Err(format!(
                "{} and {} would both be {}: map each location to one item only",
                other, c.lab_code, c.code
            ));
        }
        seen.push((&c.code, &c.lab_code));
    }
    Ok(out)
}
