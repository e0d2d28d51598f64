//! `hsm export RUN_DIR`: a finished run's results in other tools' formats
//! (docs/exchange.md): `--opensim FILE` writes the bodies' kinematics as an OpenSim
//! storage file (.sto, or .mot).

use hsm::exchange::opensim;
use hsm::output::read_plot_file;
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
    if wrote.is_empty() {
        return Err("nothing to export: give --opensim FILE".into());
    }
    Ok(wrote)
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
