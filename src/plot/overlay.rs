//! Assembling a time-history plot from files: the channel of each run, the measured
//! subjects, the corridor, each brought to the plot's axes by its scale factors and time
//! shift (t -> t * time_scale + shift, y -> y * scale).

use super::corridor::{self, Band};
use super::error::PlotError;
use super::history::{Corner, History, Peaks};
use super::rated::{self, RunRating};
use super::series::{self, Series};
use crate::output::plotfile::PlotFile;
use std::path::{Path, PathBuf};

/// Scale factors and time shift of one kind of curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scaling {
    pub scale: f64,
    pub time_scale: f64,
    pub shift: f64,
}

impl Default for Scaling {
    fn default() -> Self {
        Scaling {
            scale: 1.0,
            time_scale: 1.0,
            shift: 0.0,
        }
    }
}

impl Scaling {
    pub fn apply(&self, s: Series) -> Series {
        s.scaled(self.time_scale, self.shift, self.scale)
    }
}

/// The corridor of a plot.
#[derive(Debug, Clone, PartialEq)]
pub enum CorridorSpec {
    None,
    /// Mean of the measured subjects plus and minus k sample standard deviations.
    MeanSd(f64),
    /// Lower and upper curves from a file of two (time, value) column pairs, scaled like
    /// the measured data.
    File(PathBuf),
}

impl CorridorSpec {
    /// `mean-sd` or `mean-sd:<k>`.
    pub fn parse_mean_sd(s: &str) -> Result<CorridorSpec, String> {
        let k = match s {
            "mean-sd" => Some(1.0),
            _ => s
                .strip_prefix("mean-sd:")
                .and_then(|k| k.parse::<f64>().ok())
                .filter(|k| *k >= 0.0 && k.is_finite()),
        };
        k.map(CorridorSpec::MeanSd)
            .ok_or_else(|| format!("expected mean-sd or mean-sd:<k> (k >= 0), found '{s}'"))
    }
}

/// Everything a time-history plot is made of.
#[derive(Debug, Clone)]
pub struct HistorySpec {
    pub channel: String,
    /// Result folders or CSV files, with their legend labels (None: the file name).
    pub runs: Vec<(PathBuf, Option<String>)>,
    pub run_scaling: Scaling,
    pub measured: Option<PathBuf>,
    /// Subjects to draw by header name; empty: all.
    pub subjects: Vec<String>,
    pub measured_scaling: Scaling,
    pub corridor: CorridorSpec,
    pub peaks: Peaks,
    pub x_range: Option<(f64, f64)>,
    pub title: Option<String>,
    pub x_label: Option<String>,
    pub y_label: Option<String>,
    pub legend: Corner,
    /// SAE J211-1 channel frequency class (Hz) to filter the runs' and the measured
    /// curves with before drawing (each in its own time unit, before scaling).
    pub cfc: Option<f64>,
    /// Rate each run against the measured reference (ISO/TS 18571) in the legend.
    pub rate: bool,
    /// The runs' time unit when their CSV header's is missing or unknown.
    pub run_time_unit: Option<String>,
    /// The measured file's time unit (before its scaling); pairs files state none.
    pub measured_time_unit: Option<String>,
}

impl HistorySpec {
    /// A plot of one channel of one run, everything else at its default.
    pub fn of_channel(channel: &str, run: &Path) -> HistorySpec {
        HistorySpec {
            channel: channel.to_string(),
            runs: vec![(run.to_path_buf(), None)],
            run_scaling: Scaling::default(),
            measured: None,
            subjects: vec![],
            measured_scaling: Scaling::default(),
            corridor: CorridorSpec::None,
            peaks: Peaks::Abs,
            x_range: None,
            title: None,
            x_label: None,
            y_label: None,
            legend: Corner::Auto,
            cfc: None,
            rate: false,
            run_time_unit: None,
            measured_time_unit: None,
        }
    }

    /// Seconds per unit of a run's own time (its header's label or `run_time_unit`).
    fn run_seconds(&self, label: &str, run: &Path) -> Result<f64, PlotError> {
        let l = self.run_time_unit.as_deref().unwrap_or(label);
        rated::seconds_per_unit(l, &run.display().to_string(), "--run-time-unit")
    }

    /// Seconds per unit of the measured file's own time (`measured_time_unit`).
    fn measured_seconds(&self, file: &Path) -> Result<f64, PlotError> {
        let l = self.measured_time_unit.as_deref().unwrap_or("");
        rated::seconds_per_unit(l, &file.display().to_string(), "--measured-time-unit")
    }

    /// Reads the files and builds the plot.
    pub fn build(&self) -> Result<History, PlotError> {
        Ok(self.build_rated()?.0)
    }

    /// Reads the files and builds the plot, with the runs' ratings when `rate` is set
    /// (their legend labels then carry them).
    pub fn build_rated(&self) -> Result<(History, Vec<RunRating>), PlotError> {
        if let Some((a, b)) = self.x_range
            && (a.is_nan() || b.is_nan() || a >= b)
        {
            return Err(PlotError::Request(format!(
                "the time range must be FROM,TO with FROM < TO, found {a},{b}"
            )));
        }
        let mut runs = Vec::new();
        let mut units = None;
        for (path, label) in &self.runs {
            let (mut s, unit, tunit) = series::run_channel(path, &self.channel)?;
            s.label = label.clone().unwrap_or_else(|| {
                path.file_name().map_or(path.display().to_string(), |n| {
                    n.to_string_lossy().into_owned()
                })
            });
            if let Some(cfc) = self.cfc {
                s = rated::filtered(s, self.run_seconds(&tunit, path)?, cfc)?;
            }
            units.get_or_insert((unit, tunit));
            runs.push(self.run_scaling.apply(s));
        }
        let measured = match &self.measured {
            Some(m) => self.subjects_of(m)?,
            None => vec![],
        };
        let band = self.band(&measured)?;
        let (unit, tunit) = units.unwrap_or_default();
        let ratings = if self.rate {
            self.ratings(&runs, &measured, &tunit)?
        } else {
            vec![]
        };
        for (s, r) in runs.iter_mut().zip(&ratings) {
            s.label = rated::legend_label(&s.label, &r.rating);
        }
        let note = scaled_unit;
        Ok((
            History {
                title: self.title.clone().unwrap_or_else(|| self.channel.clone()),
                x_label: self
                    .x_label
                    .clone()
                    .unwrap_or_else(|| format!("t [{}]", note(tunit, self.run_scaling.time_scale))),
                y_label: self.y_label.clone().unwrap_or_else(|| {
                    format!("{} [{}]", self.channel, note(unit, self.run_scaling.scale))
                }),
                runs,
                measured,
                band,
                peaks: self.peaks,
                x_range: self.x_range,
                legend: self.legend,
            },
            ratings,
        ))
    }

    /// Each run's rating against the measured reference (one subject, or the mean of
    /// the subjects), on the plot's time axis.
    fn ratings(
        &self,
        runs: &[Series],
        measured: &[Series],
        run_tunit: &str,
    ) -> Result<Vec<RunRating>, PlotError> {
        let Some(reference) = rated::reference(measured) else {
            return Err(PlotError::Request(
                "--rate needs measured data (--measured) to rate the runs against".into(),
            ));
        };
        // Seconds per unit of the plot's time axis, from the runs' time unit and time
        // scale, or else from the measured ones; where both are known they must agree.
        let from_run = self
            .runs
            .first()
            .map(|(p, _)| self.run_seconds(run_tunit, p))
            .transpose();
        let from_measured = match (&self.measured, &self.measured_time_unit) {
            (Some(f), Some(_)) => {
                Some(self.measured_seconds(f)? / self.measured_scaling.time_scale)
            }
            _ => None,
        };
        let axis = match (from_run, from_measured) {
            (Ok(Some(r)), m) => {
                let r = r / self.run_scaling.time_scale;
                if let Some(m) = m
                    && (r / m - 1.0).abs() > 1e-6
                {
                    return Err(PlotError::Request(format!(
                        "the runs' time axis is in units of {r:e} s and the measured one in {m:e} s: check --time-scale and --measured-time-scale"
                    )));
                }
                r
            }
            (_, Some(m)) => m,
            (Err(e), None) => return Err(e),
            (Ok(None), None) => unreachable!("a history has at least one run"),
        };
        rated::rate_runs(runs, &reference, axis, self.x_range)
    }

    /// The chosen subjects of a measured file, scaled.
    fn subjects_of(&self, m: &Path) -> Result<Vec<Series>, PlotError> {
        let all = series::read_measured(m)?;
        let chosen = if self.subjects.is_empty() {
            all
        } else {
            let mut v = Vec::new();
            for name in &self.subjects {
                let s = all.iter().find(|s| s.label == name.trim()).ok_or_else(|| {
                    PlotError::Request(format!(
                        "{}: no subject '{name}' (the file has {})",
                        m.display(),
                        all.iter()
                            .map(|s| s.label.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                })?;
                v.push(s.clone());
            }
            v
        };
        let mut out = Vec::with_capacity(chosen.len());
        for mut s in chosen {
            if let Some(cfc) = self.cfc {
                s = rated::filtered(s, self.measured_seconds(m)?, cfc)?;
            }
            out.push(self.measured_scaling.apply(s));
        }
        Ok(out)
    }

    fn band(&self, measured: &[Series]) -> Result<Option<Band>, PlotError> {
        match &self.corridor {
            CorridorSpec::None => Ok(None),
            CorridorSpec::MeanSd(k) => corridor::mean_sd(measured, *k).map(Some).ok_or_else(|| {
                PlotError::Request(
                    "a mean-sd corridor needs measured data with at least two subjects".into(),
                )
            }),
            CorridorSpec::File(f) => {
                let curves = series::read_measured(f)?;
                if curves.len() != 2 {
                    return Err(PlotError::Request(format!(
                        "{}: a corridor file has two (time, value) column pairs, lower and upper; found {}",
                        f.display(),
                        curves.len()
                    )));
                }
                let sc = |s: &Series| self.measured_scaling.apply(s.clone());
                let label = f
                    .file_stem()
                    .map_or("corridor".into(), |s| s.to_string_lossy().into_owned());
                Ok(Some(corridor::between(
                    &sc(&curves[0]),
                    &sc(&curves[1]),
                    &label,
                )))
            }
        }
    }
}

/// The unit label of values in `unit` multiplied by `k`: the unit they are then in
/// when `k` is a known conversion (rad x 180/pi = deg, s x 1000 = ms, m x 1000 = mm,
/// m/s^2 / 9.80665 = g, N x 0.001 = kN: to 1e-6), else `unit x k` (k with four
/// significant digits), or `x k` when the unit is unknown.
pub fn scaled_unit(unit: String, k: f64) -> String {
    if k == 1.0 {
        return unit;
    }
    let near = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-6;
    let u = unit.trim();
    if near(k, 180.0 / std::f64::consts::PI) && u.contains("rad") {
        return u.replace("rad", "deg");
    }
    let prefixed = match (u, k) {
        ("s", k) if near(k, 1000.0) => Some("ms"),
        ("m", k) if near(k, 1000.0) => Some("mm"),
        ("m/s", k) if near(k, 1000.0) => Some("mm/s"),
        ("N", k) if near(k, 0.001) => Some("kN"),
        ("N*m", k) if near(k, 0.001) => Some("kN*m"),
        ("m/s^2", k) if near(k, 1.0 / crate::yardsticks::units::STANDARD_GRAVITY) => Some("g"),
        _ => None,
    };
    match prefixed {
        Some(p) => p.to_string(),
        None if u.is_empty() => format!("x {}", super::sheet::significant(k)),
        None => format!("{u} x {}", super::sheet::significant(k)),
    }
}

/// The plots a deck asks for (`*PLOT`, the plot file's `plot` records), each from the
/// CSV files in `run`: (channel, plot).
pub fn requested(plot: &PlotFile, run: &Path) -> Result<Vec<(String, History)>, PlotError> {
    let mut out = Vec::new();
    for r in &plot.plots {
        let mut spec = HistorySpec::of_channel(&r.channel, run);
        spec.title = Some(if r.title.is_empty() {
            format!("{}: {}", plot.title, r.channel)
        } else {
            r.title.clone()
        });
        out.push((r.channel.clone(), spec.build()?));
    }
    Ok(out)
}
