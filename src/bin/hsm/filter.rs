//! `hsm filter IN.csv --cfc 60`: the SAE J211-1 channel filter on the columns of a CSV
//! whose first column is time, so measured inputs can be prepared and results filtered
//! (docs/criteria.md, Filters). Two layouts:
//! - a table (hsm's result files, or any CSV with one time column first): every other
//!   column, or the chosen ones, is filtered against that time; the time unit comes
//!   from the header label `t [ms]` or from `--time-unit`;
//! - measured (time, value) column pairs under a header naming each subject in the
//!   pair's first field and leaving the second empty (the NBDL files): each value
//!   column is filtered against its own time column; no units, so `--time-unit`.
//!
//! The output has the input's header line and columns in their order, unfiltered ones
//! with their values unchanged; numbers in hsm's `{:e}` form. Exit 0 done, 2 bad input
//! (nothing written), 1 the output could not be written.

use hsm::plot::series::{Series, Table, fields, read_measured};
use hsm::yardsticks::filter::{FilterError, cfc_filter_series};
use hsm::yardsticks::resample;
use hsm::yardsticks::units::{self, Dimension};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct FilterArgs {
    /// CSV whose first column is time: an hsm result file, or measured (time, value) pairs.
    input: PathBuf,
    /// Channel frequency class in Hz (60, 180, 600, 1000 or any positive value).
    #[arg(long)]
    cfc: f64,
    /// Output CSV. Default: <input stem>_cfc<CFC>.csv beside the input (never the input itself).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Columns to filter, by name (table: the channel without its unit; pairs: the
    /// subject). Default: all. The others are copied unchanged.
    #[arg(long, value_delimiter = ',')]
    columns: Option<Vec<String>>,
    /// Time unit of the first column: a label (s, ms, us) or seconds per unit (0.001).
    /// Needed when the header has no recognised unit (measured pairs always).
    #[arg(long)]
    time_unit: Option<String>,
    /// Resampling interval (in the file's time unit) for series whose times are not
    /// uniform. Default: their median spacing.
    #[arg(long)]
    interval: Option<f64>,
}

/// An input fault: the message, already naming file, line and column where known.
struct Bad(String);

pub fn run(a: FilterArgs) -> ExitCode {
    let out = a
        .output
        .clone()
        .unwrap_or_else(|| default_output(&a.input, a.cfc));
    let text = match prepare(&a, &out) {
        Ok(t) => t,
        Err(Bad(m)) => {
            eprintln!("error: {m}");
            return ExitCode::from(2);
        }
    };
    if let Err(e) = std::fs::write(&out, text.csv) {
        eprintln!("error: cannot write {}: {e}", out.display());
        return ExitCode::from(1);
    }
    for n in &text.notes {
        eprintln!("{}: {n}", a.input.display());
    }
    eprintln!(
        "{}: {} filtered at CFC {}; written to {}",
        a.input.display(),
        hsm::output::counted(text.filtered as u64, "column", "columns"),
        a.cfc,
        out.display()
    );
    ExitCode::SUCCESS
}

/// `<stem>_cfc<CFC>.csv` beside the input.
pub fn default_output(input: &Path, cfc: f64) -> PathBuf {
    let stem = input
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "filtered".into());
    input.with_file_name(format!("{stem}_cfc{cfc}.csv"))
}

struct Written {
    csv: String,
    notes: Vec<String>,
    filtered: usize,
}

fn prepare(a: &FilterArgs, out: &Path) -> Result<Written, Bad> {
    let file = a.input.display().to_string();
    if !(a.cfc.is_finite() && a.cfc > 0.0) {
        return Err(Bad(format!(
            "--cfc {}: the class must be a positive number of hertz (60, 180, 600, 1000)",
            a.cfc
        )));
    }
    if same_file(&a.input, out) {
        return Err(Bad(format!(
            "{}: the output would overwrite the input; give another path with -o",
            out.display()
        )));
    }
    let text = std::fs::read_to_string(&a.input).map_err(|e| Bad(format!("{file}: {e}")))?;
    let header = text
        .strip_prefix('\u{feff}')
        .unwrap_or(&text)
        .lines()
        .next()
        .unwrap_or("")
        .trim_end_matches('\r')
        .to_string();
    let flag = a.time_unit.as_deref().map(flag_seconds).transpose()?;
    if is_pair_header(&header) {
        pairs(a, &file, &header, flag)
    } else {
        table(a, &file, &header, flag)
    }
}

/// Whether two paths name the same file (the output may not exist yet).
fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// Measured pairs: an even number of header fields, every value field empty.
fn is_pair_header(header: &str) -> bool {
    let f = fields(header);
    f.len() >= 2
        && f.len().is_multiple_of(2)
        && f.chunks(2)
            .all(|p| !p[0].trim().is_empty() && p[1].trim().is_empty())
}

/// `--time-unit`: a time label (`ms`) or seconds per unit (`0.001`).
fn flag_seconds(s: &str) -> Result<f64, Bad> {
    if let Ok(v) = s.trim().parse::<f64>() {
        return if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(Bad(format!(
                "--time-unit {s}: seconds per time unit must be positive"
            )))
        };
    }
    units::si_factor(s, Dimension::TIME).map_err(|m| {
        Bad(format!(
            "--time-unit {s}: {m}; give a time label (s, ms, us) or the seconds per unit (0.001)"
        ))
    })
}

fn table(a: &FilterArgs, file: &str, header: &str, flag: Option<f64>) -> Result<Written, Bad> {
    let t = Table::read(&a.input).map_err(|e| Bad(e.to_string()))?;
    if t.header.len() < 2 {
        return Err(Bad(format!(
            "{file}:1: expected a time column and at least one column to filter, found {}",
            hsm::output::counted(t.header.len() as u64, "column", "columns")
        )));
    }
    let label = &t.header[0].1;
    let from_label = (!label.is_empty()).then(|| units::si_factor(label, Dimension::TIME));
    let seconds = match (from_label, flag) {
        (Some(Ok(h)), Some(f)) if (h - f).abs() > 1e-12 * h => {
            return Err(Bad(format!(
                "{file}:1: column 1: the header says the time is in '{label}' ({h} s) but --time-unit says {f} s; drop the flag or correct the header"
            )));
        }
        (_, Some(f)) => f,
        (Some(Ok(h)), None) => h,
        (Some(Err(m)), None) => {
            return Err(Bad(format!(
                "{file}:1: column 1: {m} as a time unit; give it with --time-unit (a label such as ms, or seconds per unit such as 0.001)"
            )));
        }
        (None, None) => {
            return Err(Bad(format!(
                "{file}:1: column 1 ('{}') has no unit label such as 't [ms]'; give the time unit with --time-unit (e.g. --time-unit ms)",
                t.header[0].0
            )));
        }
    };
    let names: Vec<&str> = t.header.iter().skip(1).map(|h| h.0.as_str()).collect();
    let chosen = choose(file, a.columns.as_deref(), &names, "columns")?;
    let time = &t.columns[0];
    let mut columns = t.columns.clone();
    let mut grid: Option<(f64, Vec<f64>)> = None;
    for &c in &chosen {
        let col = c + 1;
        let r = cfc_filter_series(time, &t.columns[col], seconds, a.cfc, a.interval)
            .map_err(|e| located(file, &e, col + 1, &t.header[col].0, 1, seconds))?;
        if let Some(h) = r.resampled {
            grid = Some((h, r.t));
        }
        columns[col] = r.y;
    }
    let mut notes = Vec::new();
    if let Some((h, new_t)) = grid {
        // Every column goes onto the new grid, the unfiltered ones by interpolation.
        for (c, col) in columns.iter_mut().enumerate().skip(1) {
            if !chosen.contains(&(c - 1)) {
                *col = resample::linear(time, &t.columns[c], h).1;
            }
        }
        notes.push(format!(
            "the times are not uniform: every column was resampled linearly to an interval of {h:e} ({} rows instead of {})",
            new_t.len(),
            time.len()
        ));
        columns[0] = new_t;
    }
    let mut csv = String::new();
    csv.push_str(header);
    csv.push('\n');
    for i in 0..columns[0].len() {
        for (c, col) in columns.iter().enumerate() {
            if c > 0 {
                csv.push(',');
            }
            let _ = write!(csv, "{:e}", col[i]);
        }
        csv.push('\n');
    }
    Ok(Written {
        csv,
        notes,
        filtered: chosen.len(),
    })
}

fn pairs(a: &FilterArgs, file: &str, header: &str, flag: Option<f64>) -> Result<Written, Bad> {
    let Some(seconds) = flag else {
        return Err(Bad(format!(
            "{file}:1: measured (time, value) column pairs carry no units; give the time unit with --time-unit (the NBDL files are in ms: --time-unit ms)"
        )));
    };
    let mut series = read_measured(&a.input).map_err(|e| Bad(e.to_string()))?;
    let names: Vec<&str> = series.iter().map(|s| s.label.as_str()).collect();
    let chosen = choose(file, a.columns.as_deref(), &names, "subjects")?;
    let mut notes = Vec::new();
    for &i in &chosen {
        let s: &Series = &series[i];
        let r = cfc_filter_series(&s.t, &s.y, seconds, a.cfc, a.interval)
            .map_err(|e| located(file, &e, 2 * i + 2, &s.label, 2 * i + 1, seconds))?;
        if let Some(h) = r.resampled {
            notes.push(format!(
                "{} (columns {} and {}): the times are not uniform: resampled linearly to an interval of {h:e} ({} rows instead of {})",
                s.label,
                2 * i + 1,
                2 * i + 2,
                r.t.len(),
                s.t.len()
            ));
        }
        series[i].t = r.t;
        series[i].y = r.y;
    }
    let rows = series.iter().map(|s| s.t.len()).max().unwrap_or(0);
    let mut csv = String::new();
    csv.push_str(header);
    csv.push('\n');
    for k in 0..rows {
        for (i, s) in series.iter().enumerate() {
            if i > 0 {
                csv.push(',');
            }
            if k < s.t.len() {
                let _ = write!(csv, "{:e},{:e}", s.t[k], s.y[k]);
            } else {
                csv.push(',');
            }
        }
        csv.push('\n');
    }
    Ok(Written {
        csv,
        notes,
        filtered: chosen.len(),
    })
}

/// Indices (into `names`) of the columns to filter: all, or the named ones in file order.
fn choose(
    file: &str,
    wanted: Option<&[String]>,
    names: &[&str],
    what: &str,
) -> Result<Vec<usize>, Bad> {
    let Some(wanted) = wanted else {
        return Ok((0..names.len()).collect());
    };
    for w in wanted {
        if !names.iter().any(|n| n.trim() == w.trim()) {
            return Err(Bad(format!(
                "{file}: --columns: no {} '{w}'; the file's {what}: {}",
                if what == "columns" {
                    "column"
                } else {
                    "subject"
                },
                names.join(", ")
            )));
        }
    }
    Ok((0..names.len())
        .filter(|&i| wanted.iter().any(|w| w.trim() == names[i].trim()))
        .collect())
}

/// A filter error as a located message: value column `col` (1-based) named `name`,
/// its time in column `time_col`; data lines start at line 2.
fn located(
    file: &str,
    e: &FilterError,
    col: usize,
    name: &str,
    time_col: usize,
    seconds: f64,
) -> Bad {
    Bad(match e {
        FilterError::NotFinite { index } => format!(
            "{file}:{}: column {col} ({name}) or its time (column {time_col}): not a finite number",
            index + 2
        ),
        FilterError::TimeNotIncreasing {
            index,
            previous,
            time,
        } => format!(
            "{file}:{}: column {time_col} (the time of {name}): {time} does not increase from {previous} on the line before",
            index + 2
        ),
        FilterError::SamplingTooCoarse {
            rate_hz,
            minimum_hz,
            cfc,
        } => format!(
            "{file}: column {col} ({name}): sampling rate {rate_hz} Hz (time step {:e} s) is too low for CFC {cfc}, which needs at least {minimum_hz} Hz (10 x CFC, SAE J211-1); choose a lower class or data sampled at {minimum_hz} Hz or more",
            1.0 / rate_hz
        ),
        FilterError::TooFewSamples(n) => format!(
            "{file}: column {col} ({name}): {}; at least 2 are needed to know the sampling rate",
            hsm::output::counted(*n as u64, "sample", "samples")
        ),
        FilterError::BadInterval(h) => {
            format!("--interval {h}: the resampling interval must be positive")
        }
        other => format!("{file}: column {col} ({name}): {other} (time unit {seconds} s)"),
    })
}
