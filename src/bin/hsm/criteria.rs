//! `hsm criteria --hic15 FILE.csv:COLUMN --dri FILE.csv:COLUMN ...`: injury criteria
//! from columns of any CSV with a time column: hsm result files (header
//! `name [unit]`, time first) and measured (time, value) column-pair files whose
//! header names the subject of each pair (COLUMN is the subject, `PID 1635`).
//!
//! A SPEC is `FILE:COLUMN[,COLUMN...]`; a later entry `FILE2:COLUMN` switches file; a
//! leading `-` negates a column. Three columns make a resultant for HIC, the peak
//! and the clip. Units come from the header labels, or from the unit flags for files
//! without them; an unknown unit is an error naming the flag. Each criterion's
//! result is printed on its own line, `NAME = VALUE [UNIT]  t1 = ... s  t2 = ... s
//! (SPEC)`, components as `NAME.PART = ...`; `-o FILE.csv` writes the same as CSV.
//! Exit status 0, or 2 on bad input.

use clap::Args;
use hsm::plot::series::{Series, Table, fields, read_measured};
use hsm::yardsticks::bric::BricParams;
use hsm::yardsticks::clip::ClipParams;
use hsm::yardsticks::criteria::{Criterion, CriterionResult, InputKind, on_common_grid, resultant};
use hsm::yardsticks::dri::DriParams;
use hsm::yardsticks::filter::cfc_filter_series;
use hsm::yardsticks::hic::HicParams;
use hsm::yardsticks::nic::NicParams;
use hsm::yardsticks::nij::NijParams;
use hsm::yardsticks::report::{csv, lines};
use hsm::yardsticks::units::{self, Dimension};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Flags of `hsm criteria`. Every criterion flag may be repeated.
#[derive(Args, Debug, Default)]
pub struct CriteriaArgs {
    /// A finished run's output folder: compute the deck's *CRITERIA again from its CSV
    /// files (no criterion flags then).
    #[arg(value_name = "RUN_DIR")]
    pub run: Option<PathBuf>,
    /// With RUN_DIR: the deck whose *CRITERIA to compute (default: the deck the run's
    /// listing names).
    #[arg(long, value_name = "DECK", requires = "run")]
    pub deck: Option<PathBuf>,
    /// HIC15 of a resultant head acceleration: FILE:COLUMN or FILE:AX,AY,AZ.
    #[arg(long, value_name = "SPEC")]
    pub hic15: Vec<String>,
    /// HIC36 of a resultant head acceleration.
    #[arg(long, value_name = "SPEC")]
    pub hic36: Vec<String>,
    /// HIC over every pair of samples, no window limit (O(n^2)).
    #[arg(long, value_name = "SPEC")]
    pub hic: Vec<String>,
    /// Peak resultant acceleration and its time.
    #[arg(long, value_name = "SPEC")]
    pub peak: Vec<String>,
    /// 3 ms clip, cumulative (FMVSS 208 S6.3 wording: total time above the level).
    #[arg(long, value_name = "SPEC")]
    pub clip3ms: Vec<String>,
    /// 3 ms clip, continuous (SAE J1727, crash codes: one unbroken interval).
    #[arg(long, value_name = "SPEC")]
    pub clip3ms_continuous: Vec<String>,
    /// BrIC from head angular velocities FILE:WX,WY,WZ (an empty entry: axis not measured).
    #[arg(long, value_name = "SPEC")]
    pub bric: Vec<String>,
    /// Nij from FILE:FZ,MY at the occipital condyles (tension and flexion positive).
    #[arg(long, value_name = "SPEC")]
    pub nij: Vec<String>,
    /// DRI of a seat acceleration FILE:COLUMN (compression positive).
    #[arg(long, value_name = "SPEC")]
    pub dri: Vec<String>,
    /// NIC from FILE:T1X,HEADX (x accelerations of T1 and of the head).
    #[arg(long, value_name = "SPEC")]
    pub nic: Vec<String>,

    /// Filter every input column with the SAE J211 filter of this class (Hz) first.
    #[arg(long, value_name = "CFC")]
    pub cfc: Option<f64>,

    /// Time unit of files whose time column has no recognised label (s, ms, ...).
    #[arg(long, value_name = "UNIT")]
    pub time_unit: Option<String>,
    /// Acceleration unit of columns without a recognised label (g, m/s^2, mm/ms^2, ...).
    #[arg(long, value_name = "UNIT")]
    pub accel_unit: Option<String>,
    /// Angular velocity unit of unlabelled columns (rad/s, deg/s, ...).
    #[arg(long, value_name = "UNIT")]
    pub angvel_unit: Option<String>,
    /// Force unit of unlabelled columns (N, kN, lbf, ...).
    #[arg(long, value_name = "UNIT")]
    pub force_unit: Option<String>,
    /// Moment unit of unlabelled columns (N*m, N*mm, ...).
    #[arg(long, value_name = "UNIT")]
    pub moment_unit: Option<String>,

    /// Nij tension intercept, N.
    #[arg(long, default_value_t = 6806.0)]
    pub nij_tension: f64,
    /// Nij compression intercept, N.
    #[arg(long, default_value_t = 6160.0)]
    pub nij_compression: f64,
    /// Nij flexion intercept, N*m.
    #[arg(long, default_value_t = 310.0)]
    pub nij_flexion: f64,
    /// Nij extension intercept, N*m.
    #[arg(long, default_value_t = 135.0)]
    pub nij_extension: f64,
    /// BrIC critical angular velocities about x, y, z, rad/s.
    #[arg(long, value_name = "WX,WY,WZ", value_delimiter = ',', num_args = 3, default_values_t = [66.25, 56.45, 42.87])]
    pub bric_critical: Vec<f64>,
    /// DRI natural frequency, rad/s.
    #[arg(long, default_value_t = 52.9)]
    pub dri_omega: f64,
    /// DRI damping ratio.
    #[arg(long, default_value_t = 0.224)]
    pub dri_zeta: f64,
    /// NIC: seek the maximum within this many seconds of the first sample (0: whole record).
    #[arg(long, default_value_t = 0.150)]
    pub nic_limit: f64,
    /// Duration of the clips, s.
    #[arg(long, default_value_t = 0.003)]
    pub clip_duration: f64,

    /// Also write the results as CSV.
    #[arg(short, long, value_name = "FILE.csv")]
    pub output: Option<PathBuf>,
}

/// One requested computation: the criterion and where its inputs are.
struct Request {
    criterion: Criterion,
    /// The flag and its SPEC, for messages and the output.
    flag: &'static str,
    spec: String,
    columns: Vec<ColumnRef>,
    /// Several columns combine to one resultant input.
    resultant: bool,
}

/// A column of a file; an empty name is an input left out (BrIC's axes).
#[derive(Clone, Debug)]
struct ColumnRef {
    file: PathBuf,
    name: String,
    negate: bool,
}

/// A file read once: its columns as series with their unit labels.
enum Source {
    Table(Table),
    Measured(Vec<Series>),
}

pub fn run(args: CriteriaArgs) -> ExitCode {
    match run_inner(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

fn run_inner(args: &CriteriaArgs) -> Result<(), String> {
    let requests = requests(args)?;
    if let Some(dir) = &args.run {
        if !requests.is_empty() {
            return Err("give either RUN_DIR (the deck's *CRITERIA) or criterion flags on CSV columns, not both".into());
        }
        return super::run_criteria::run(dir, args.deck.as_deref(), args.output.as_deref());
    }
    if requests.is_empty() {
        return Err(
            "name a run folder (`hsm criteria RUN_DIR`) or at least one criterion, e.g. `hsm criteria --hic15 bodies.csv:B10.ax,B10.ay,B10.az` (hsm criteria --help lists them)"
                .into(),
        );
    }
    let mut sources: HashMap<PathBuf, Source> = HashMap::new();
    let mut results = Vec::new();
    for r in &requests {
        let result = evaluate(args, r, &mut sources)?;
        print!("{}", lines(&result, &r.spec));
        results.push((result, r.spec.clone()));
    }
    if let Some(out) = &args.output {
        std::fs::write(out, csv(&results))
            .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    }
    Ok(())
}

fn requests(args: &CriteriaArgs) -> Result<Vec<Request>, String> {
    let [cx, cy, cz] = [
        args.bric_critical[0],
        args.bric_critical[1],
        args.bric_critical[2],
    ];
    let clip = ClipParams {
        duration_s: args.clip_duration,
        ..ClipParams::default()
    };
    let kinds: [(&'static str, &Vec<String>, Criterion, bool); 10] = [
        ("--hic15", &args.hic15, Criterion::HIC15, true),
        ("--hic36", &args.hic36, Criterion::HIC36, true),
        (
            "--hic",
            &args.hic,
            Criterion::Hic(HicParams::UNLIMITED),
            true,
        ),
        ("--peak", &args.peak, Criterion::PeakAcceleration, true),
        ("--clip3ms", &args.clip3ms, Criterion::Clip(clip), true),
        (
            "--clip3ms-continuous",
            &args.clip3ms_continuous,
            Criterion::Clip(ClipParams {
                method: hsm::yardsticks::clip::ClipMethod::Continuous,
                ..clip
            }),
            true,
        ),
        (
            "--bric",
            &args.bric,
            Criterion::Bric(BricParams {
                critical_rad_s: [cx, cy, cz],
            }),
            false,
        ),
        (
            "--nij",
            &args.nij,
            Criterion::Nij(NijParams {
                tension_n: args.nij_tension,
                compression_n: args.nij_compression,
                flexion_nm: args.nij_flexion,
                extension_nm: args.nij_extension,
            }),
            false,
        ),
        (
            "--dri",
            &args.dri,
            Criterion::Dri(DriParams {
                omega_rad_s: args.dri_omega,
                zeta: args.dri_zeta,
            }),
            false,
        ),
        (
            "--nic",
            &args.nic,
            Criterion::Nic(NicParams {
                limit_s: (args.nic_limit > 0.0).then_some(args.nic_limit),
            }),
            false,
        ),
    ];
    let mut out = Vec::new();
    for (flag, specs, criterion, resultant) in kinds {
        for spec in specs {
            let columns = parse_spec(flag, spec)?;
            let wanted = criterion.inputs().len();
            let ok = if resultant {
                (1..=3).contains(&columns.len())
            } else {
                columns.len() == wanted
            };
            if !ok {
                let names: Vec<&str> = criterion.inputs().iter().map(|i| i.name).collect();
                return Err(format!(
                    "{flag} {spec}: expected {} ({}), found {}",
                    if resultant {
                        "1 to 3 columns".to_string()
                    } else {
                        hsm::output::counted(wanted as u64, "column", "columns")
                    },
                    if resultant {
                        "one resultant, or the components to combine".to_string()
                    } else {
                        names.join(", ")
                    },
                    columns.len()
                ));
            }
            if let Some(c) = columns.iter().find(|c| c.name.is_empty())
                && !criterion.inputs().iter().all(|i| i.optional)
            {
                return Err(format!(
                    "{flag} {spec}: an empty column name (in {}); only --bric may leave an axis out",
                    c.file.display()
                ));
            }
            out.push(Request {
                criterion,
                flag,
                spec: spec.clone(),
                columns,
                resultant,
            });
        }
    }
    Ok(out)
}

/// `FILE:COL[,COL...]`, a later entry with a ':' naming another file.
fn parse_spec(flag: &str, spec: &str) -> Result<Vec<ColumnRef>, String> {
    let mut file: Option<PathBuf> = None;
    let mut out = Vec::new();
    for part in spec.split(',') {
        let name = match part.rsplit_once(':') {
            Some((f, c)) if !f.is_empty() => {
                file = Some(PathBuf::from(f));
                c
            }
            _ => part,
        };
        let Some(file) = &file else {
            return Err(format!(
                "{flag} {spec}: expected FILE.csv:COLUMN[,COLUMN...] (the file first, then ':' and the column)"
            ));
        };
        let name = name.trim();
        let (negate, name) = match name.strip_prefix('-') {
            Some(rest) => (true, rest.trim()),
            None => (false, name),
        };
        out.push(ColumnRef {
            file: file.clone(),
            name: name.to_string(),
            negate,
        });
    }
    Ok(out)
}

/// Reads a file once and keeps it.
fn source<'a>(
    sources: &'a mut HashMap<PathBuf, Source>,
    path: &Path,
) -> Result<&'a Source, String> {
    if !sources.contains_key(path) {
        let s = read_source(path).map_err(|e| e.to_string())?;
        sources.insert(path.to_path_buf(), s);
    }
    Ok(&sources[path])
}

/// A header whose every second field is empty is the (time, value) pair layout of
/// measured files; anything else is a table with the time first.
fn read_source(path: &Path) -> Result<Source, hsm::plot::PlotError> {
    let text = std::fs::read_to_string(path).map_err(|e| hsm::plot::PlotError::io(path, e))?;
    let first = text
        .trim_start_matches('\u{feff}')
        .lines()
        .next()
        .unwrap_or("");
    let mut names = fields(first.trim_end_matches('\r'));
    if names.len() % 2 == 1 && names.last().is_some_and(|n| n.trim().is_empty()) {
        names.pop();
    }
    let pairs = names.len() >= 2
        && names.len().is_multiple_of(2)
        && names
            .chunks(2)
            .all(|p| !p[0].trim().is_empty() && p[1].trim().is_empty());
    if pairs {
        Ok(Source::Measured(read_measured(path)?))
    } else {
        Ok(Source::Table(Table::read(path)?))
    }
}

/// A column as (times in the file's unit, values, value label, time label).
fn column(source: &Source, c: &ColumnRef) -> Result<(Series, String, String), String> {
    match source {
        Source::Table(table) => match table.channel(&c.name) {
            Some((s, unit)) => Ok((s, unit, table.header[0].1.clone())),
            None => Err(format!(
                "{}: no column '{}'; the columns are {}",
                c.file.display(),
                c.name,
                list(table.header.iter().skip(1).map(|h| h.0.as_str()))
            )),
        },
        Source::Measured(series) => match series.iter().find(|s| s.label == c.name) {
            Some(s) => Ok((s.clone(), String::new(), String::new())),
            None => Err(format!(
                "{}: no subject '{}'; the subjects are {}",
                c.file.display(),
                c.name,
                list(series.iter().map(|s| s.label.as_str()))
            )),
        },
    }
}

fn list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<String> = names.map(|n| format!("'{n}'")).collect();
    if names.len() > 12 {
        format!("{}, ... ({} in all)", names[..12].join(", "), names.len())
    } else {
        names.join(", ")
    }
}

/// The SI factor of a column's unit: its label when hsm recognises it (a label of
/// the wrong kind is an error even with a flag), else the flag; errors name the flag.
fn factor(
    label: &str,
    dimension: Dimension,
    flag: &str,
    given: Option<&str>,
    what: &str,
) -> Result<f64, String> {
    let label = label.trim();
    if let Some(u) = units::parse(label).filter(|_| !label.is_empty()) {
        return if u.dimension == dimension {
            Ok(u.si)
        } else {
            Err(format!(
                "{what}: the unit '{label}' is {}, not {}",
                u.dimension.name(),
                dimension.name()
            ))
        };
    }
    match given {
        Some(u) => units::si_factor(u, dimension).map_err(|e| format!("{flag} {u}: {e}")),
        None if label.is_empty() => Err(format!(
            "{what} has no unit label; give its unit with {flag} (e.g. {flag} {})",
            example(dimension)
        )),
        None => Err(format!(
            "{what}: the unit '{label}' is not one hsm recognises; give its unit with {flag} (e.g. {flag} {})",
            example(dimension)
        )),
    }
}

fn example(d: Dimension) -> &'static str {
    match (d.length, d.mass, d.time) {
        (0, 0, 1) => "ms",
        (1, 0, -2) => "g",
        (0, 0, -1) => "rad/s",
        (1, 1, -2) => "N",
        _ => "N*m",
    }
}

fn unit_flag(kind: InputKind, args: &CriteriaArgs) -> (&'static str, Option<&str>) {
    match kind {
        InputKind::AccelerationG | InputKind::AccelerationSi => {
            ("--accel-unit", args.accel_unit.as_deref())
        }
        InputKind::AngularVelocity => ("--angvel-unit", args.angvel_unit.as_deref()),
        InputKind::Force => ("--force-unit", args.force_unit.as_deref()),
        InputKind::Moment => ("--moment-unit", args.moment_unit.as_deref()),
    }
}

/// A column in seconds and in the criterion's unit, filtered when asked.
fn load(
    args: &CriteriaArgs,
    sources: &mut HashMap<PathBuf, Source>,
    c: &ColumnRef,
    kind: InputKind,
) -> Result<(Vec<f64>, Vec<f64>), String> {
    let src = source(sources, &c.file)?;
    let (s, label, time_label) = column(src, c)?;
    let what = format!("{}: column '{}'", c.file.display(), c.name);
    let time = factor(
        &time_label,
        Dimension::TIME,
        "--time-unit",
        args.time_unit.as_deref(),
        &format!("{}: the time", c.file.display()),
    )?;
    let (flag, given) = unit_flag(kind, args);
    let scale = factor(&label, kind.dimension(), flag, given, &what)? * kind.per_si();
    let sign = if c.negate { -1.0 } else { 1.0 };
    let (t, y) = match args.cfc {
        Some(cfc) => {
            let f = cfc_filter_series(&s.t, &s.y, time, cfc, None)
                .map_err(|e| format!("{what}: --cfc {cfc}: {e}"))?;
            if let Some(h) = f.resampled {
                eprintln!(
                    "note: {what}: the times are not uniform; resampled linearly every {h} (file time unit) before filtering"
                );
            }
            (f.t, f.y)
        }
        None => (s.t, s.y),
    };
    Ok((
        t.iter().map(|x| x * time).collect(),
        y.iter().map(|v| v * sign * scale).collect(),
    ))
}

fn evaluate(
    args: &CriteriaArgs,
    r: &Request,
    sources: &mut HashMap<PathBuf, Source>,
) -> Result<CriterionResult, String> {
    let inputs = r.criterion.inputs();
    let mut loaded: Vec<Option<(Vec<f64>, Vec<f64>)>> = Vec::new();
    for (k, c) in r.columns.iter().enumerate() {
        if c.name.is_empty() {
            loaded.push(None);
            continue;
        }
        let kind = inputs[if r.resultant { 0 } else { k }].kind;
        loaded.push(Some(load(args, sources, c, kind)?));
    }
    let present: Vec<(&[f64], &[f64])> = loaded
        .iter()
        .flatten()
        .map(|(t, y)| (t.as_slice(), y.as_slice()))
        .collect();
    if present.is_empty() {
        return Err(format!("{} {}: every column is empty", r.flag, r.spec));
    }
    let same_grid = present.iter().all(|(t, _)| *t == present[0].0);
    let (t, values): (Vec<f64>, Vec<Vec<f64>>) = if same_grid {
        (
            present[0].0.to_vec(),
            present.iter().map(|(_, y)| y.to_vec()).collect(),
        )
    } else {
        on_common_grid(&present).ok_or_else(|| {
            format!(
                "{} {}: the columns' time spans do not overlap",
                r.flag, r.spec
            )
        })?
    };
    let mut present_values = values.into_iter();
    let series: Vec<Vec<f64>> = loaded
        .iter()
        .map(|l| match l {
            Some(_) => present_values.next().unwrap_or_default(),
            None => Vec::new(),
        })
        .collect();
    let series: Vec<Vec<f64>> = if r.resultant {
        let parts: Vec<&[f64]> = series.iter().map(Vec::as_slice).collect();
        vec![resultant(&parts)]
    } else {
        series
    };
    let slices: Vec<&[f64]> = series.iter().map(Vec::as_slice).collect();
    r.criterion.compute(&t, &slices).map_err(|e| {
        let mut m = format!("{} {}: {}", r.flag, r.spec, e);
        if let Some(k) = e.sample
            && let Some(tk) = t.get(k)
        {
            m.push_str(&format!(" (at t = {tk} s)"));
        }
        m
    })
}
