//! Time series from CSV files: the result files of a run (`bodies.csv`, ... one
//! channel a column, header `<channel> [<unit>]`, docs/output-format.md) and measured
//! responses laid out as (time, value) column pairs, one pair per subject under a
//! header naming the subject in the pair's first column (the layout of the NBDL
//! files in ../shared/data). Every fault names the file, the line and what was
//! expected.

use super::error::PlotError;
use std::path::{Path, PathBuf};

/// One curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub t: Vec<f64>,
    pub y: Vec<f64>,
}

impl Series {
    /// t -> t * time_scale + shift, y -> y * scale.
    pub fn scaled(mut self, time_scale: f64, shift: f64, scale: f64) -> Series {
        self.t.iter_mut().for_each(|t| *t = *t * time_scale + shift);
        self.y.iter_mut().for_each(|y| *y *= scale);
        self
    }

    /// The sample of largest value (`Some(true)`), smallest (`Some(false)`) or largest
    /// magnitude (`None`); NaNs skipped, the earliest on a tie.
    pub fn peak(&self, max: Option<bool>) -> Option<(f64, f64)> {
        let key = |y: f64| match max {
            Some(true) => y,
            Some(false) => -y,
            None => y.abs(),
        };
        let mut best: Option<(f64, f64)> = None;
        for (&t, &y) in self.t.iter().zip(&self.y) {
            if y.is_nan() {
                continue;
            }
            if best.is_none_or(|(_, b)| key(y) > key(b)) {
                best = Some((t, y));
            }
        }
        best
    }
}

/// Splits a CSV line into fields (RFC 4180 quotes within the line).
pub fn fields(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', q) => quoted = !q,
            (',', false) => out.push(std::mem::take(&mut cur)),
            (c, _) => cur.push(c),
        }
    }
    out.push(cur);
    out
}

fn read_lines(path: &Path) -> Result<Vec<String>, PlotError> {
    let text = std::fs::read_to_string(path).map_err(|e| PlotError::io(path, e))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    Ok(text
        .lines()
        .map(|l| l.trim_end_matches('\r').to_string())
        .collect())
}

/// A number of a CSV field; `what` names the field, and is only formatted for an error
/// (a results file has 1e5-1e6 numbers: naming each one up front cost more than
/// parsing it).
fn number(
    path: &Path,
    line: usize,
    s: &str,
    what: impl FnOnce() -> String,
) -> Result<f64, PlotError> {
    s.trim().parse::<f64>().map_err(|_| {
        PlotError::format(
            path,
            line,
            format!(
                "expected a number for {}, found '{}'",
                what(),
                crate::limits::printable(s.trim(), crate::limits::ECHO_CHARS)
            ),
        )
    })
}

/// A results CSV of hsm: column names and units, and the columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub file: PathBuf,
    /// (channel, unit) per column; column 0 is the time.
    pub header: Vec<(String, String)>,
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    pub fn read(path: &Path) -> Result<Table, PlotError> {
        let lines = read_lines(path)?;
        let Some(first) = lines.first() else {
            return Err(PlotError::format(
                path,
                1,
                "expected a header row 't [<unit>],<channel> [<unit>],...', found an empty file",
            ));
        };
        let header = header_of(first);
        let mut columns = vec![Vec::with_capacity(lines.len()); header.len()];
        for (k, line) in lines.iter().enumerate().skip(1) {
            if line.trim().is_empty() {
                continue;
            }
            let f = fields(line);
            if f.len() != header.len() {
                return Err(PlotError::format(
                    path,
                    k + 1,
                    format!(
                        "expected {} fields as in the header, found {}",
                        header.len(),
                        f.len()
                    ),
                ));
            }
            for (c, (v, h)) in f.iter().zip(&header).enumerate() {
                let what = || {
                    if c == 0 {
                        "the time".to_string()
                    } else {
                        format!("{} (column {})", h.0, c + 1)
                    }
                };
                columns[c].push(number(path, k + 1, v, what)?);
            }
        }
        Ok(Table {
            file: path.to_path_buf(),
            header,
            columns,
        })
    }

    /// The channel's time series and unit, if the table has it.
    pub fn channel(&self, name: &str) -> Option<(Series, String)> {
        let c = self.header.iter().skip(1).position(|h| h.0 == name)? + 1;
        Some((
            Series {
                label: name.to_string(),
                t: self.columns[0].clone(),
                y: self.columns[c].clone(),
            },
            self.header[c].1.clone(),
        ))
    }
}

/// Whether the header row of the CSV file `path` has a column `channel` (false when
/// the file cannot be read: the full read then reports nothing for it either).
fn header_names(path: &Path, channel: &str) -> bool {
    use std::io::BufRead;
    let Ok(file) = std::fs::File::open(path) else {
        return false;
    };
    let mut first = String::new();
    if std::io::BufReader::new(file).read_line(&mut first).is_err() {
        return false;
    }
    let first = first.strip_prefix('\u{feff}').unwrap_or(&first);
    header_of(first.trim_end_matches(['\r', '\n']))
        .iter()
        .skip(1)
        .any(|(name, _)| name == channel)
}

/// (channel, unit) of each column of a header row `name [unit],...`.
fn header_of(first: &str) -> Vec<(String, String)> {
    fields(first)
        .iter()
        .map(|f| match f.trim().rsplit_once(" [") {
            Some((name, unit)) if unit.ends_with(']') => {
                (name.to_string(), unit.trim_end_matches(']').to_string())
            }
            _ => (f.trim().to_string(), String::new()),
        })
        .collect()
}

/// The result files a run's folder may have, searched in this order.
pub const RESULT_FILES: [&str; 6] = [
    "bodies.csv",
    "nodes.csv",
    "springs.csv",
    "elements.csv",
    "sections.csv",
    "energies.csv",
];

/// A channel of a run: `run` is a result folder (its CSV files are searched) or one
/// CSV file. Returns the series, its unit and the time unit.
///
/// `A-B` names the difference of two channels of the run (both in the same unit and
/// on the same time samples), e.g. `B10.dx-B8.dx`: the head's displacement relative
/// to T1. No channel name holds a `-`, so the name is never ambiguous.
pub fn run_channel(run: &Path, channel: &str) -> Result<(Series, String, String), PlotError> {
    match channel.split_once('-') {
        Some((a, b)) => channel_difference(run, channel, a.trim(), b.trim()),
        None => single_channel(run, channel),
    }
}

/// `a - b` of two channels of one run, sample by sample.
fn channel_difference(
    run: &Path,
    name: &str,
    a: &str,
    b: &str,
) -> Result<(Series, String, String), PlotError> {
    let fault = |what: String| {
        PlotError::Request(format!(
            "{}: channel {name}: {what} (a difference is CHANNEL-CHANNEL, e.g. B10.dx-B8.dx)",
            run.display()
        ))
    };
    if a.is_empty() || b.is_empty() || b.contains('-') {
        return Err(fault("expected exactly two channel names".into()));
    }
    let (sa, ua, ta) = single_channel(run, a)?;
    let (sb, ub, _) = single_channel(run, b)?;
    if ua != ub {
        return Err(fault(format!("{a} is in [{ua}] but {b} in [{ub}]")));
    }
    if sa.t != sb.t {
        return Err(fault(format!(
            "{a} and {b} are not on the same time samples (they come from files written at different intervals)"
        )));
    }
    let y = sa.y.iter().zip(&sb.y).map(|(p, q)| p - q).collect();
    let series = Series {
        label: name.to_string(),
        t: sa.t,
        y,
    };
    Ok((series, ua, ta))
}

fn single_channel(run: &Path, channel: &str) -> Result<(Series, String, String), PlotError> {
    let files: Vec<PathBuf> = if run.is_dir() {
        RESULT_FILES
            .iter()
            .map(|f| run.join(f))
            .filter(|f| f.is_file())
            .collect()
    } else {
        vec![run.to_path_buf()]
    };
    if files.is_empty() {
        return Err(PlotError::Request(format!(
            "{}: no result CSV file ({}) in this folder",
            run.display(),
            RESULT_FILES.join(", ")
        )));
    }
    for f in &files {
        // Only the file whose header names the channel is read whole.
        if files.len() > 1 && !header_names(f, channel) {
            continue;
        }
        let table = Table::read(f)?;
        if let Some((s, unit)) = table.channel(channel) {
            return Ok((s, unit, table.header[0].1.clone()));
        }
    }
    Err(PlotError::Request(format!(
        "{}: no channel {channel} in {} (channel names: docs/output-format.md; a selective output request may leave it out)",
        run.display(),
        files
            .iter()
            .map(|f| f
                .file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned())
            .collect::<Vec<_>>()
            .join(", ")
    )))
}

/// A column header that names time: `t`, `time`, or either with a unit (`t [s]`,
/// `Time (ms)`).
fn is_time_header(h: &str) -> bool {
    let h = h.to_ascii_lowercase();
    let word = h
        .split(|c: char| c.is_whitespace() || c == '[' || c == '(')
        .next()
        .unwrap_or("");
    word == "t" || word == "time"
}

/// Measured curves: (time, value) column pairs, one per subject, under a header row
/// whose pair's first field names the subject. A pair may end early (empty fields
/// from there on). A pair whose first field names time (`time [ms],force [N]`)
/// is named by its second field.
///
/// An ISO-MME channel file (`TEST/Channel/TEST.001`) or test header (`TEST.mme`, every
/// channel) is read as its channels, each named by its code, times in seconds
/// (docs/exchange.md, Reading ISO-MME).
pub fn read_measured(path: &Path) -> Result<Vec<Series>, PlotError> {
    use crate::exchange::iso_mme::read as iso;
    if iso::is_test_header(path) || iso::is_channel_file(path) {
        let files = if iso::is_test_header(path) {
            iso::test_channels(path)
                .map_err(PlotError::Request)?
                .into_iter()
                .map(|(_, f)| f)
                .collect()
        } else {
            vec![path.to_path_buf()]
        };
        return files
            .iter()
            .map(|f| {
                let c = iso::read_channel(f).map_err(PlotError::Request)?;
                Ok(Series {
                    label: c.code.clone(),
                    t: c.times(),
                    y: c.values,
                })
            })
            .collect();
    }
    let lines = read_lines(path)?;
    let Some(first) = lines.first() else {
        return Err(PlotError::format(
            path,
            1,
            "expected a header row naming the subjects, found an empty file",
        ));
    };
    let mut names = fields(first);
    // A trailing empty field past the last pair is tolerated.
    if names.len() % 2 == 1 && names.last().is_some_and(|n| n.trim().is_empty()) {
        names.pop();
    }
    if names.is_empty() || names.len() % 2 == 1 {
        return Err(PlotError::format(
            path,
            1,
            format!(
                "expected (time, value) column pairs, found {} columns",
                names.len()
            ),
        ));
    }
    let mut out: Vec<Series> = names
        .chunks(2)
        .enumerate()
        .map(|(i, p)| Series {
            // A pair headed like a plain CSV's (`time [ms],force [N]`) is named by
            // its value column; the NBDL layout names the subject over its time.
            label: match (p[0].trim(), p[1].trim()) {
                (t, y) if is_time_header(t) && !y.is_empty() => y.to_string(),
                ("", _) => format!("subject {}", i + 1),
                (t, _) => t.to_string(),
            },
            t: vec![],
            y: vec![],
        })
        .collect();
    let mut ended = vec![false; out.len()];
    for (k, line) in lines.iter().enumerate().skip(1) {
        if line.trim().is_empty() {
            continue;
        }
        let f = fields(line);
        if f.len() > names.len() + 1 || (f.len() > names.len() && !f[names.len()].trim().is_empty())
        {
            return Err(PlotError::format(
                path,
                k + 1,
                format!("expected at most {} fields, found {}", names.len(), f.len()),
            ));
        }
        for (i, s) in out.iter_mut().enumerate() {
            let t = f.get(2 * i).map_or("", |x| x.trim());
            let y = f.get(2 * i + 1).map_or("", |x| x.trim());
            match (t.is_empty(), y.is_empty()) {
                (true, true) => ended[i] = true,
                (false, false) if !ended[i] => {
                    s.t.push(number(path, k + 1, t, || {
                        format!("the time of {} (column {})", s.label, 2 * i + 1)
                    })?);
                    s.y.push(number(path, k + 1, y, || {
                        format!("the value of {} (column {})", s.label, 2 * i + 2)
                    })?);
                }
                (false, false) => {
                    return Err(PlotError::format(
                        path,
                        k + 1,
                        format!("{} continues after an empty row of its columns", s.label),
                    ));
                }
                _ => {
                    return Err(PlotError::format(
                        path,
                        k + 1,
                        format!(
                            "expected both a time and a value for {} (columns {} and {}), found one empty",
                            s.label,
                            2 * i + 1,
                            2 * i + 2
                        ),
                    ));
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression (a sweep case spent two thirds of its time parsing CSV files it did not
    /// need): a channel is read from the one result file whose header names it; the
    /// others are not parsed, so a bad number in one of them does not stop the read.
    #[test]
    fn run_channel_reads_only_the_file_whose_header_names_the_channel() {
        let dir = std::env::temp_dir().join(format!("hsm-series-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("bodies.csv"), "t [s],B1.x [m]\n0,oops\n").unwrap();
        std::fs::write(
            dir.join("springs.csv"),
            "t [s],S1.force [N],S1.elongation [m]\n0,1.5,-0.25\n0.1,2.5,-0.5\n",
        )
        .unwrap();
        let (s, unit, time_unit) = run_channel(&dir, "S1.elongation").unwrap();
        assert_eq!((s.t, s.y), (vec![0.0, 0.1], vec![-0.25, -0.5]));
        assert_eq!((unit.as_str(), time_unit.as_str()), ("m", "s"));
        // The bad file is still reported when it is the one asked for.
        let e = run_channel(&dir, "B1.x").unwrap_err().to_string();
        assert!(
            e.contains("bodies.csv") && e.contains("B1.x (column 2)"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// `A-B` is the difference of two channels, sample by sample; a unit mismatch and
    /// a missing operand are errors that name the channel.
    #[test]
    fn run_channel_difference_of_two_channels() {
        let dir = std::env::temp_dir().join(format!("hsm-series-diff-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("bodies.csv"),
            "t [s],B10.dx [m],B8.dx [m],B8.ry [rad]\n0,0,0,0\n0.1,0.25,-1.5,0.5\n",
        )
        .unwrap();
        let (s, unit, _) = run_channel(&dir, "B10.dx-B8.dx").unwrap();
        assert_eq!((s.y, unit.as_str()), (vec![0.0, 1.75], "m"));
        assert_eq!(s.label, "B10.dx-B8.dx");
        let e = run_channel(&dir, "B10.dx-B8.ry").unwrap_err().to_string();
        assert!(e.contains("[m]") && e.contains("[rad]"), "{e}");
        let e = run_channel(&dir, "B10.dx-").unwrap_err().to_string();
        assert!(e.contains("two channel names"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
