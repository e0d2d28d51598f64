//! `hsm rate RUN --channel CH --measured FILE[:COLUMN] ...`: the ISO/TS 18571 rating of
//! run channels against measured curves (docs/criteria.md). The measured curve is
//! the reference; the run's channel, brought onto the measured axes (time scale, shift,
//! value scale), is the comparison. Prints a table per channel and measured source and
//! writes every row to a CSV file. Exit status 0, or 2 on bad input. The pairing,
//! scaling, filtering and rating are `hsm::yardsticks::channel_rating`'s.

use clap::Args;
use hsm::yardsticks::channel_rating::{
    CompareError, CompareOptions, MeasuredSource, RunCurve, compare,
};
use hsm::yardsticks::rating::Rating;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args)]
pub struct RateArgs {
    /// The run: its output folder or one of its result CSV files.
    run: PathBuf,
    /// Channel of the run, as in the CSV headers (e.g. B10.ry). Repeat for several.
    #[arg(long, required = true)]
    channel: Vec<String>,
    /// Measured curves: an hsm-style CSV (`t [ms],name [unit],...`) or a file of
    /// (time, value) column pairs, one per subject, or ISO-MME (a channel file
    /// TEST/Channel/TEST.001, or TEST.mme:CODE); `:COLUMN` picks one column or
    /// subject (default: all). Repeat for several. Channels and measured sources pair
    /// in order; a single one of either goes with each of the other.
    #[arg(long, required = true)]
    measured: Vec<String>,
    /// Evaluation interval T0,T1 on the measured time axis (default: where the run and
    /// the measured curve overlap).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    window: Vec<f64>,
    /// Run: time shift added after the time scale, in measured time units (moves the
    /// run onto the measured time axis).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    shift: f64,
    /// Run: value -> value * scale (e.g. 57.29578 for rad to deg). Default: from the
    /// two unit labels when both are known.
    #[arg(long, allow_hyphen_values = true)]
    scale: Option<f64>,
    /// Run: time -> time * time-scale + shift (e.g. 1000 for s to ms). Default: from the
    /// two time units.
    #[arg(long)]
    time_scale: Option<f64>,
    /// Time unit of the measured file when its header has none (e.g. ms): one for
    /// every --measured, or one per --measured in order.
    #[arg(long)]
    measured_time_unit: Vec<String>,
    /// Unit of the measured values when the file has none (e.g. deg): one for every
    /// --measured, or one per --measured in order.
    #[arg(long)]
    measured_unit: Vec<String>,
    /// Time unit of the run when its header's is not one hsm recognises.
    #[arg(long)]
    run_time_unit: Option<String>,
    /// Filter the run's channel and the measured curves with the SAE J211-1 filter of
    /// this channel frequency class (Hz, e.g. 60) before rating, each over its whole
    /// record.
    #[arg(long)]
    cfc: Option<f64>,
    /// Output CSV. Default: rating.csv in the run's folder.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// A fault of the inputs: the message names the file (and line where there is one).
struct Fault(String);

impl From<CompareError> for Fault {
    fn from(e: CompareError) -> Self {
        Fault(e.0)
    }
}

pub fn run(a: RateArgs) -> ExitCode {
    match rate(&a) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Fault(m)) => {
            eprintln!("hsm rate: {m}");
            ExitCode::from(2)
        }
    }
}

/// The value of a per-source flag for source `j` of `n`: none, one for all, or one each.
fn per_source<'a>(
    flag: &'a [String],
    name: &str,
    j: usize,
    n: usize,
) -> Result<Option<&'a str>, Fault> {
    match flag.len() {
        0 => Ok(None),
        1 => Ok(Some(&flag[0])),
        k if k == n => Ok(Some(&flag[j])),
        k => Err(Fault(format!(
            "{name} is given {k} times for {n} --measured sources: give it once for all, or once per source"
        ))),
    }
}

/// One rated pair, for the table and the CSV.
struct Row {
    channel: String,
    file: PathBuf,
    subject: String,
    window: (f64, f64),
    time_unit: String,
    rating: Rating,
}

fn window(a: &RateArgs) -> Result<Option<(f64, f64)>, Fault> {
    match a.window[..] {
        [] => Ok(None),
        [t0, t1] if t1 > t0 => Ok(Some((t0, t1))),
        _ => Err(Fault(format!(
            "--window: expected T0,T1 with T0 < T1, found {:?}",
            a.window
        ))),
    }
}

fn rate(a: &RateArgs) -> Result<(), Fault> {
    let options = CompareOptions {
        window: window(a)?,
        shift: a.shift,
        scale: a.scale,
        time_scale: a.time_scale,
        run_time_unit: a.run_time_unit.clone(),
        cfc: a.cfc,
        ..CompareOptions::default()
    };
    // (channel, measured source) by index.
    let n = a.measured.len();
    let pairs: Vec<(usize, usize)> = match (a.channel.len(), n) {
        (c, m) if c == m => (0..c).map(|i| (i, i)).collect(),
        (1, _) => (0..n).map(|j| (0, j)).collect(),
        (c, 1) => (0..c).map(|i| (i, 0)).collect(),
        (c, m) => {
            return Err(Fault(format!(
                "{c} channels and {m} measured sources: give as many of each, or one of either"
            )));
        }
    };
    let mut rows = Vec::new();
    let mut report = String::new();
    for (i, j) in pairs {
        let channel = &a.channel[i];
        let run = RunCurve::read(&a.run, channel)?;
        let m = MeasuredSource::read(
            &a.measured[j],
            per_source(&a.measured_time_unit, "--measured-time-unit", j, n)?,
            per_source(&a.measured_unit, "--measured-unit", j, n)?,
            &options.names,
        )?;
        let rated = compare(&run, &m, &options)?;
        for note in &rated.notes {
            println!("{note}");
        }
        let scales: Vec<f64> = rated.subjects.iter().map(|s| s.scale).collect();
        let table: Vec<Row> = rated
            .subjects
            .into_iter()
            .map(|s| Row {
                channel: channel.clone(),
                file: rated.measured.clone(),
                subject: s.subject,
                window: s.window,
                time_unit: rated.time_unit.clone(),
                rating: s.rating,
            })
            .collect();
        write_table(
            &mut report,
            a.cfc,
            &run.unit,
            &run.time_unit,
            rated.time_scale,
            a.shift,
            &scales,
            &table,
        );
        rows.extend(table);
    }
    print!("{report}");
    let out = a.output.clone().unwrap_or_else(|| {
        if a.run.is_dir() {
            a.run.join("rating.csv")
        } else {
            a.run.parent().unwrap_or(Path::new(".")).join("rating.csv")
        }
    });
    std::fs::write(&out, csv(a, &rows))
        .map_err(|e| Fault(format!("{}: cannot write: {e}", out.display())))?;
    println!("wrote {}", out.display());
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn write_table(
    out: &mut String,
    cfc: Option<f64>,
    run_unit: &str,
    run_tunit: &str,
    ts: f64,
    shift: f64,
    scales: &[f64],
    rows: &[Row],
) {
    let Some(first) = rows.first() else { return };
    // Display only: six decimals say which factor was used (57.29578 for rad -> deg).
    let short = |x: f64| (x * 1e6).round() / 1e6;
    let scale = if scales.iter().all(|s| *s == scales[0]) {
        format!("x {}", short(scales[0]))
    } else {
        "scaled per unit".into()
    };
    let _ = writeln!(
        out,
        "ISO/TS 18571 rating of {} [{run_unit} {scale}], time [{run_tunit}] x {} + {shift}, against {}",
        first.channel,
        short(ts),
        first.file.display()
    );
    let (t0, t1) = first.window;
    let _ = writeln!(
        out,
        "window {t0} .. {t1} {} ({} samples at 10 kHz){}",
        first.time_unit,
        first.rating.samples,
        cfc.map_or(String::new(), |c| format!(", both curves filtered CFC {c}"))
    );
    let width = rows
        .iter()
        .map(|r| r.subject.len())
        .max()
        .unwrap_or(0)
        .max(7);
    let _ = writeln!(
        out,
        "{:width$}  corridor  phase  magnitude  slope  rating  grade      shift [{}]",
        "subject", first.time_unit
    );
    for r in rows {
        let g = &r.rating;
        let _ = writeln!(
            out,
            "{:width$}  {:8.3}  {:5.3}  {:9.3}  {:5.3}  {:6.3}  {:9}  {:+.3}",
            r.subject,
            g.corridor,
            g.phase,
            g.magnitude,
            g.slope,
            g.overall,
            g.grade.to_string(),
            g.shift
        );
    }
    out.push('\n');
}

/// A CSV field, quoted where it has a comma or a quote.
fn field(s: &str) -> String {
    if s.contains([',', '"']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn csv(a: &RateArgs, rows: &[Row]) -> String {
    let mut s = String::from(
        "run,channel,measured,subject,cfc,t0,t1,time_unit,samples,corridor,phase,magnitude,slope,rating,grade,shift,correlation,magnitude_error,slope_error\n",
    );
    for r in rows {
        let g = &r.rating;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            field(&a.run.display().to_string()),
            field(&r.channel),
            field(&r.file.display().to_string()),
            field(&r.subject),
            a.cfc.map_or(String::new(), |c| c.to_string()),
            r.window.0,
            r.window.1,
            field(&r.time_unit),
            g.samples,
            g.corridor,
            g.phase,
            g.magnitude,
            g.slope,
            g.overall,
            g.grade,
            g.shift,
            g.correlation,
            g.magnitude_error,
            g.slope_error
        );
    }
    s
}
