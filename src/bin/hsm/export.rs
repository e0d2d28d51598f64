//! `hsm export RUN_DIR`: a finished run's results in other tools' formats
//! (docs/exchange.md): `--opensim FILE` writes the bodies' kinematics as an OpenSim
//! storage file (.sto, or .mot); `--iso-mme DIR` writes the run's channels as an
//! ISO-MME test folder.

use hsm::exchange::iso_mme::codes::{Occupant, is_code_part};
use hsm::exchange::iso_mme::from_run::{ExportOptions, channels_of_tables, parse_map};
use hsm::exchange::iso_mme::write::{TestHeader, write_test};
use hsm::exchange::opensim;
use hsm::output::read_plot_file;
use hsm::plot::series::{RESULT_FILES, Table};
use hsm::yardsticks::units::{Dimension, si_factor};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub struct ExportArgs {
    /// The run's output folder (it holds <stem>.hsp), or the plot file itself.
    run: PathBuf,
    /// Write the bodies' kinematics as an OpenSim storage file (.sto or .mot).
    #[arg(long, value_name = "FILE")]
    opensim: Option<PathBuf>,
    /// Write the run's channels as an ISO-MME (ISO/TS 13499) test folder DIR
    /// (created): DIR/<name>.mme, DIR/Channel/<name>.chn and .001, .002, ...
    #[arg(long, value_name = "DIR")]
    iso_mme: Option<PathBuf>,
    /// ISO location of a run item: ITEM=LOCATION, e.g. B10=HEAD0000 (head CG),
    /// B8=THSP0100 (T1), XS1=NECKUP00 (upper neck load cell). Repeatable.
    #[arg(long, value_name = "ITEM=LOCATION")]
    iso_map: Vec<String>,
    /// ISO test object character of the codes (1: vehicle 1, S: sled, ...).
    #[arg(long, default_value = "1")]
    iso_test_object: String,
    /// ISO seat position character of the codes (1: front left).
    #[arg(long, default_value = "1")]
    iso_position: String,
    /// ISO fine location 3 of the codes: the dummy or human model (00: not defined,
    /// VH: 50th percentile human male model).
    #[arg(long, default_value = "00")]
    iso_occupant: String,
    /// Write only the channels of the items given by --iso-map.
    #[arg(long)]
    iso_mapped_only: bool,
    /// Metres per length unit, when the plot file's length unit is not one hsm knows.
    #[arg(long)]
    metres_per_length_unit: Option<f64>,
    /// Seconds per time unit, when the plot file's time unit is not one hsm knows.
    #[arg(long)]
    seconds_per_time_unit: Option<f64>,
    /// Print no summary line.
    #[arg(short, long)]
    quiet: bool,
}

/// The plot file of a run folder (its only .hsp) or the file given.
fn plot_file(run: &Path) -> Result<PathBuf, String> {
    if !run.is_dir() {
        return Ok(run.to_path_buf());
    }
    let mut found: Vec<PathBuf> = std::fs::read_dir(run)
        .map_err(|e| format!("{}: {e}", run.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "hsp"))
        .collect();
    found.sort();
    match found.len() {
        1 => Ok(found.remove(0)),
        0 => Err(format!(
            "{}: no plot file (.hsp) in the folder",
            run.display()
        )),
        _ => Err(format!(
            "{}: several plot files ({}): name the one to export",
            run.display(),
            found
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

fn factor(label: &str, dim: Dimension, given: Option<f64>, flag: &str) -> Result<f64, String> {
    match given {
        Some(k) if k.is_finite() && k > 0.0 => Ok(k),
        Some(k) => Err(format!("--{flag}: expected a positive number, found {k}")),
        None => si_factor(label, dim)
            .map_err(|e| format!("{e}: OpenSim needs SI units; give --{flag} (e.g. 0.001 for mm)")),
    }
}

fn export(a: &ExportArgs) -> Result<Vec<PathBuf>, String> {
    let path = plot_file(&a.run)?;
    let plot = read_plot_file(&path).map_err(|e| e.to_string())?;
    let mut wrote = vec![];
    if let Some(out) = &a.opensim {
        let m = factor(
            &plot.units.length,
            Dimension::LENGTH,
            a.metres_per_length_unit,
            "metres-per-length-unit",
        )?;
        let s = factor(
            &plot.units.time,
            Dimension::TIME,
            a.seconds_per_time_unit,
            "seconds-per-time-unit",
        )?;
        let name = out
            .file_stem()
            .map_or("hsm".into(), |s| s.to_string_lossy().into_owned());
        if let Some(d) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
        }
        std::fs::write(out, opensim::body_kinematics(&plot, &name, m, s))
            .map_err(|e| format!("{}: {e}", out.display()))?;
        wrote.push(out.clone());
    }
    if let Some(dir) = &a.iso_mme {
        wrote.push(export_iso(a, &path, &plot.title, dir)?);
    }
    if wrote.is_empty() {
        return Err("nothing to export: give --opensim FILE or --iso-mme DIR".into());
    }
    Ok(wrote)
}

fn one_char(s: &str, flag: &str) -> Result<char, String> {
    match s.chars().collect::<Vec<_>>()[..] {
        [c] if is_code_part(&c.to_string(), 1) => Ok(c),
        _ => Err(format!(
            "--{flag} {s}: expected one upper-case letter or digit (ISO/TS 13499 codes)"
        )),
    }
}

/// The ISO-MME folder of the run whose plot file is `plot_path`.
fn export_iso(
    a: &ExportArgs,
    plot_path: &Path,
    title: &str,
    dir: &Path,
) -> Result<PathBuf, String> {
    if !is_code_part(&a.iso_occupant, 2) {
        return Err(format!(
            "--iso-occupant {}: expected two upper-case letters or digits (00, VH, H3, ...)",
            a.iso_occupant
        ));
    }
    let opt = ExportOptions {
        occupant: Occupant {
            test_object: one_char(&a.iso_test_object, "iso-test-object")?,
            position: one_char(&a.iso_position, "iso-position")?,
            model: a.iso_occupant.clone(),
        },
        map: a
            .iso_map
            .iter()
            .map(|m| parse_map(m))
            .collect::<Result<_, _>>()?,
        mapped_only: a.iso_mapped_only,
    };
    let folder = plot_path.parent().unwrap_or(Path::new("."));
    let folder = if folder.as_os_str().is_empty() {
        Path::new(".")
    } else {
        folder
    };
    let mut tables = vec![];
    for f in RESULT_FILES {
        let p = folder.join(f);
        if p.is_file() {
            tables.push(Table::read(&p).map_err(|e| e.to_string())?);
        }
    }
    if tables.is_empty() {
        return Err(format!(
            "{}: no result CSV file ({}) next to the plot file",
            folder.display(),
            RESULT_FILES.join(", ")
        ));
    }
    let run = channels_of_tables(&tables, &opt)?;
    if run.channels.is_empty() {
        return Err("no channel to write (check --iso-map and --iso-mapped-only)".into());
    }
    let number = dir
        .file_name()
        .map_or("hsm".into(), |s| s.to_string_lossy().into_owned());
    let header = TestHeader {
        number,
        test_type: "simulation".into(),
        comments: vec![
            title.to_string(),
            format!(
                "hsm {} results of {}",
                env!("CARGO_PKG_VERSION"),
                plot_path.display()
            ),
            "unfiltered (filter class 0); axes SAE J211: x forward, y right, z down".into(),
        ],
    };
    if !run.skipped.is_empty() && !a.quiet {
        eprintln!(
            "hsm export: ISO-MME has no physical dimension for {}, not written: {}",
            hsm::output::counted(run.skipped.len() as u64, "channel", "channels"),
            run.skipped.join(", ")
        );
    }
    write_test(dir, &header, &run.channels, opt.occupant.test_object)
}

pub fn run(a: ExportArgs) -> ExitCode {
    match export(&a) {
        Ok(files) => {
            if !a.quiet {
                for f in files {
                    println!("wrote {}", f.display());
                }
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("hsm export: {e}");
            ExitCode::from(2)
        }
    }
}
