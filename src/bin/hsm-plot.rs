//! `hsm-plot`: pictures of an hsm run from its plot file and CSV results, with no rerun
//! of the analysis (docs/plotting.md). Argument parsing only; the work is in
//! `hsm::plot`. Exit status: 0 success, 2 an input or output fault (the message names
//! the file, and the line where there is one).

use clap::{Args, Parser, Subcommand};
use hsm::output::plotfile::PlotFile;
use hsm::output::read_plot_file;
use hsm::plot::animation::Animation;
use hsm::plot::canvas::{self, Canvas};
use hsm::plot::history::{Corner, Peaks};
use hsm::plot::outline::{self, Outlines};
use hsm::plot::overlay::{self, CorridorSpec, HistorySpec, Scaling};
use hsm::plot::scene::Camera;
use hsm::plot::sheet::{self, Compare, time_label};
use hsm::plot::view::View;
use hsm::plot::{PlotError, paraview};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

#[derive(Parser)]
#[command(
    name = "hsm-plot",
    version,
    about = "Pictures of an hsm run: configurations, sheets, animations, time histories, ParaView export"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Print no summary lines (files written, outlines read); results (ratings),
    /// warnings and errors are still printed.
    #[arg(short, long, global = true)]
    quiet: bool,
}

/// Set once from `--quiet` before any command runs.
static QUIET: AtomicBool = AtomicBool::new(false);

/// A summary line on stdout, unless `--quiet`.
fn say(line: &str) {
    if !QUIET.load(Ordering::Relaxed) {
        println!("{line}");
    }
}

/// A warning on stderr (always: it is a diagnostic).
fn warn(line: &str) {
    eprintln!("hsm-plot: warning: {line}");
}

#[derive(Args)]
struct Picture {
    /// Output file (.png or .svg). Default: beside the plot file, named after it.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Picture size in pixels, WIDTHxHEIGHT.
    #[arg(long, value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// Resolution in dots per inch: text and lines scale with it (100: nominal).
    #[arg(long, default_value_t = 100.0)]
    dpi: f64,
}

#[derive(Args)]
struct Model {
    /// The plot file `<deck stem>.hsp` that `hsm run` wrote.
    plot: PathBuf,
    /// Bone outline file. Default: `<deck stem>.outlines` next to the deck the plot
    /// file names, if there is one.
    #[arg(long, conflicts_with = "no_outlines")]
    outlines: Option<PathBuf>,
    /// Draw no bone outlines.
    #[arg(long)]
    no_outlines: bool,
    /// Draw the model as seen from a camera moving with this body's centre of
    /// gravity (e.g. the sled-driven T1). Default: fixed when some body never moves,
    /// else moving with the mean of the bodies' centres, so the model stays in view.
    #[arg(long, conflicts_with = "fixed")]
    follow: Option<u32>,
    /// A camera fixed in the lab (global axes): the model's whole travel is shown.
    #[arg(long)]
    fixed: bool,
}

impl Model {
    fn camera(&self, plot: &PlotFile) -> Camera {
        match (self.follow, self.fixed) {
            (Some(id), _) => Camera::Body(id),
            (None, true) => Camera::Fixed,
            (None, false) => Camera::default_for(plot),
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// The model at one time in several views, with the undeformed configuration.
    Config {
        #[command(flatten)]
        model: Model,
        /// Model time of the frame (nearest frame). Default: the frame where the model
        /// is farthest from its undeformed configuration (as the camera sees it).
        #[arg(short, long)]
        time: Option<f64>,
        /// Views: side, front, top, oblique, oblique:<azimuth>:<elevation> (degrees).
        #[arg(long, value_delimiter = ',', default_value = "side,front,top,oblique", value_parser = View::parse)]
        views: Vec<View>,
        /// The undeformed configuration: superpose (grey, under), beside, none.
        #[arg(long, default_value = "superpose", value_parser = Compare::parse)]
        compare: Compare,
        /// Panels per row (0: automatic).
        #[arg(long, default_value_t = 0)]
        columns: usize,
        #[command(flatten)]
        picture: Picture,
    },
    /// A sheet of frames at several times, one view per row.
    Sheet {
        #[command(flatten)]
        model: Model,
        /// Model times (nearest frames). Default: `--count` times spread over the run.
        #[arg(long, value_delimiter = ',')]
        times: Vec<f64>,
        /// Number of times when `--times` is not given.
        #[arg(long, default_value_t = 5)]
        count: usize,
        /// Views: side, front, top, oblique, oblique:<azimuth>:<elevation> (degrees).
        #[arg(long, value_delimiter = ',', default_value = "side", value_parser = View::parse)]
        views: Vec<View>,
        /// Leave out the grey undeformed configuration.
        #[arg(long)]
        no_ghost: bool,
        #[command(flatten)]
        picture: Picture,
    },
    /// A GIF animation of the run's frames.
    Animate {
        #[command(flatten)]
        model: Model,
        /// Views: side, front, top, oblique, oblique:<azimuth>:<elevation> (degrees).
        #[arg(long, value_delimiter = ',', default_value = "side", value_parser = View::parse)]
        views: Vec<View>,
        /// Pictures per second of playback.
        #[arg(long, default_value_t = 10.0)]
        fps: f64,
        /// Model time between pictures (rounded to a multiple of the plot interval).
        /// Default: every frame.
        #[arg(long)]
        every: Option<f64>,
        /// Leave out the grey undeformed configuration.
        #[arg(long)]
        no_ghost: bool,
        /// Output file (.gif). Default: `<plot stem>.gif` beside the plot file.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Picture size in pixels, WIDTHxHEIGHT.
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
        /// Resolution in dots per inch: text and lines scale with it (100: nominal).
        #[arg(long, default_value_t = 100.0)]
        dpi: f64,
    },
    /// A channel of one or more runs against time, over measured data and a corridor.
    History(Box<HistoryArgs>),
    /// The plot requests of the deck (`*PLOT`), each from the CSV files beside the plot file.
    Requests {
        /// The plot file; its folder holds the run's CSV files.
        plot: PathBuf,
        /// Output folder. Default: the plot file's folder.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Write SVG instead of PNG.
        #[arg(long)]
        svg: bool,
        /// Picture size in pixels, WIDTHxHEIGHT.
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
        /// Resolution in dots per inch: text and lines scale with it (100: nominal).
        #[arg(long, default_value_t = 100.0)]
        dpi: f64,
    },
    /// ParaView files: a VTU per frame and a PVD time index.
    Paraview {
        #[command(flatten)]
        model: Model,
        /// Output folder. Default: `<plot stem>_paraview` beside the plot file.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// VTU arrays: compressed (appended binary, zlib), binary (appended raw) or
        /// ascii.
        #[arg(long, default_value = "compressed", value_parser = paraview::Encoding::parse)]
        encoding: paraview::Encoding,
    },
}

#[derive(Args)]
struct HistoryArgs {
    /// Channel name as in the CSV headers, e.g. B10.ry (docs/output-format.md).
    channel: String,
    /// A run: its output folder or one of its CSV files. Repeat to overlay runs.
    #[arg(short, long, required = true)]
    run: Vec<PathBuf>,
    /// Legend label of each run, in order (default: the folder name).
    #[arg(long)]
    label: Vec<String>,
    /// Runs: value -> value * scale (e.g. 57.29578 for rad to deg).
    #[arg(long, default_value_t = 1.0)]
    scale: f64,
    /// Runs: time -> time * time-scale + shift (e.g. 1000 for s to ms).
    #[arg(long, default_value_t = 1.0)]
    time_scale: f64,
    /// Runs: time shift added after the time scale.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    shift: f64,
    /// Measured data: (time, value) column pairs, one per subject.
    #[arg(long)]
    measured: Option<PathBuf>,
    /// Subjects to draw (header names, comma-separated). Default: all.
    #[arg(long, value_delimiter = ',')]
    subjects: Vec<String>,
    /// Measured: value -> value * measured-scale.
    #[arg(long, default_value_t = 1.0)]
    measured_scale: f64,
    /// Measured: time -> time * measured-time-scale + measured-shift.
    #[arg(long, default_value_t = 1.0)]
    measured_time_scale: f64,
    /// Measured: time shift added after the measured time scale.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    measured_shift: f64,
    /// Corridor from the measured subjects: mean-sd or mean-sd:<k> (mean +- k SD).
    #[arg(long)]
    corridor: Option<String>,
    /// Corridor from a file of two (time, value) column pairs, the lower and upper
    /// curves (scaled and shifted like the measured data).
    #[arg(long, conflicts_with = "corridor")]
    corridor_file: Option<PathBuf>,
    /// Peaks marked: max, min, abs, both, none.
    #[arg(long, default_value = "abs", value_parser = Peaks::parse)]
    peaks: Peaks,
    /// Corner of the legend: auto (where it covers the fewest samples), upper-left,
    /// upper-right, lower-left, lower-right.
    #[arg(long, default_value = "auto", value_parser = Corner::parse)]
    legend: Corner,
    /// Time range shown, FROM,TO (after scaling).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    xlim: Vec<f64>,
    /// Title (default: the channel).
    #[arg(long)]
    title: Option<String>,
    /// Horizontal axis label (default: t [unit]).
    #[arg(long)]
    xlabel: Option<String>,
    /// Vertical axis label (default: channel [unit]).
    #[arg(long)]
    ylabel: Option<String>,
    /// Filter the runs' and the measured curves with the SAE J211-1 filter of this
    /// channel frequency class (Hz, e.g. 60) before drawing; the mean-sd corridor is
    /// then made of the filtered subjects.
    #[arg(long)]
    cfc: Option<f64>,
    /// Show each run's ISO/TS 18571 rating against the measured curve (the mean of the
    /// subjects when there are several) in the legend, over the shown time range.
    #[arg(long)]
    rate: bool,
    /// The runs' time unit when their CSV header's is missing or unknown.
    #[arg(long)]
    run_time_unit: Option<String>,
    /// The measured file's own time unit (e.g. ms), for --cfc and --rate.
    #[arg(long)]
    measured_time_unit: Option<String>,
    /// Output file (.png or .svg). Default: `<channel>.png` in the working directory.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Picture size in pixels, WIDTHxHEIGHT.
    #[arg(long, value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// Resolution in dots per inch: text and lines scale with it (100: nominal).
    #[arg(long, default_value_t = 100.0)]
    dpi: f64,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("expected WIDTHxHEIGHT in pixels (e.g. 1200x800), found '{s}'");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h) = (
        w.parse::<u32>().map_err(|_| bad())?,
        h.parse::<u32>().map_err(|_| bad())?,
    );
    if (16..=16384).contains(&w) && (16..=16384).contains(&h) {
        Ok((w, h))
    } else {
        Err(format!(
            "picture size {w}x{h} out of range (16 to 16384 pixels a side)"
        ))
    }
}

fn canvas(size: Option<(u32, u32)>, dpi: f64, default: (u32, u32)) -> Canvas {
    let (width, height) = size.unwrap_or_else(|| {
        let k = dpi / 100.0;
        ((default.0 as f64 * k) as u32, (default.1 as f64 * k) as u32)
    });
    Canvas { width, height, dpi }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    QUIET.store(cli.quiet, Ordering::Relaxed);
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!(
                "hsm-plot: {}",
                hsm::limits::printable_message(&e.to_string())
            );
            ExitCode::from(2)
        }
    }
}

fn load(m: &Model) -> Result<(PlotFile, Outlines), PlotError> {
    let plot = read_plot_file(&m.plot)?;
    let path = if m.no_outlines {
        None
    } else if let Some(p) = &m.outlines {
        Some(p.clone())
    } else {
        let found = outline::search(&m.plot, &plot.source);
        if found.found.is_none() && !found.deck_found && !plot.source.is_empty() {
            warn(&format!(
                "{}: the deck {} it was run from is not found (from here or beside the plot file), so its bone outlines, if it has any, are not drawn; give --outlines FILE, or --no-outlines",
                m.plot.display(),
                plot.source
            ));
        }
        found.found
    };
    let outlines = match path {
        Some(p) => {
            let o = Outlines::read(&p)?;
            say(&format!("outlines: {}", p.display()));
            o
        }
        None => Outlines::default(),
    };
    Ok((plot, outlines))
}

/// `<plot stem><suffix>` beside the plot file.
fn beside(plot: &Path, suffix: &str) -> PathBuf {
    let stem = plot
        .file_stem()
        .map_or("hsm".into(), |s| s.to_string_lossy().into_owned());
    plot.with_file_name(format!("{stem}{suffix}"))
}

fn wrote(path: &Path) {
    say(&format!("wrote {}", path.display()));
}

fn run(command: Command) -> Result<(), PlotError> {
    match command {
        Command::Config {
            model,
            time,
            views,
            compare,
            columns,
            picture,
        } => {
            let (plot, outlines) = load(&model)?;
            let t = match time {
                Some(t) => t,
                None => sheet::farthest_frame(&plot, model.camera(&plot))?.time,
            };
            let s = sheet::configuration(
                &plot,
                &outlines,
                t,
                &views,
                compare,
                columns,
                model.camera(&plot),
            )?;
            let frame_t = sheet::frame_at(&plot, t)?.time;
            let out = picture.output.unwrap_or_else(|| {
                beside(
                    &model.plot,
                    &format!("_config_t{}.png", time_label(frame_t)),
                )
            });
            let c = canvas(picture.size, picture.dpi, (1400, 1000));
            canvas::save(&s, &out, &c)?;
            wrote(&out);
        }
        Command::Sheet {
            model,
            times,
            count,
            views,
            no_ghost,
            picture,
        } => {
            let (plot, outlines) = load(&model)?;
            let times = if times.is_empty() {
                sheet::spread_times(&plot, count)
            } else {
                times
            };
            let s = sheet::sheet(
                &plot,
                &outlines,
                &times,
                &views,
                !no_ghost,
                model.camera(&plot),
            )?;
            let out = picture
                .output
                .unwrap_or_else(|| beside(&model.plot, "_sheet.png"));
            let default = (
                300 * times.len().max(1) as u32 + 60,
                380 * views.len().max(1) as u32 + 60,
            );
            canvas::save(&s, &out, &canvas(picture.size, picture.dpi, default))?;
            wrote(&out);
        }
        Command::Animate {
            model,
            views,
            fps,
            every,
            no_ghost,
            output,
            size,
            dpi,
        } => {
            let (plot, outlines) = load(&model)?;
            let out = output.unwrap_or_else(|| beside(&model.plot, ".gif"));
            if canvas::file_kind(&out)? != canvas::FileKind::Gif {
                return Err(PlotError::Request(format!(
                    "{}: an animation is written as .gif",
                    out.display()
                )));
            }
            let a = Animation {
                views: views.clone(),
                every,
                fps,
                ghost: !no_ghost,
                camera: model.camera(&plot),
            };
            let c = canvas(size, dpi, (420 * views.len().max(1) as u32, 520));
            let n = a.save(&plot, &outlines, &out, &c)?;
            say(&format!("{n} pictures at {fps} per second"));
            wrote(&out);
        }
        Command::History(h) => history(*h)?,
        Command::Requests {
            plot: path,
            output,
            svg,
            size,
            dpi,
        } => {
            let plot = read_plot_file(&path)?;
            if plot.plots.is_empty() {
                warn(&format!(
                    "{}: the deck asks for no plots (*PLOT)",
                    path.display()
                ));
            }
            // A plot file named without a folder has the parent "", which is no folder.
            let run = match path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            let dir = output.unwrap_or_else(|| run.clone());
            for (channel, h) in overlay::requested(&plot, &run)? {
                let out = dir.join(format!("{channel}.{}", if svg { "svg" } else { "png" }));
                canvas::save(&h, &out, &canvas(size, dpi, (1000, 640)))?;
                wrote(&out);
            }
        }
        Command::Paraview {
            model,
            output,
            encoding,
        } => {
            let (plot, outlines) = load(&model)?;
            let stem = model
                .plot
                .file_stem()
                .map_or("hsm".into(), |s| s.to_string_lossy().into_owned());
            let dir = output.unwrap_or_else(|| beside(&model.plot, "_paraview"));
            let pvd = paraview::export(&plot, &outlines, &dir, &stem, encoding)?;
            say(&format!("{} frames", plot.frames.len()));
            wrote(&pvd);
        }
    }
    Ok(())
}

fn history(h: HistoryArgs) -> Result<(), PlotError> {
    let x_range = match h.xlim[..] {
        [] => None,
        [a, b] => Some((a, b)),
        _ => {
            return Err(PlotError::Request(format!(
                "--xlim: expected FROM,TO, found {} numbers",
                h.xlim.len()
            )));
        }
    };
    let corridor = match (&h.corridor, h.corridor_file) {
        (Some(c), _) => CorridorSpec::parse_mean_sd(c)
            .map_err(|e| PlotError::Request(format!("--corridor: {e}")))?,
        (None, Some(f)) => CorridorSpec::File(f),
        (None, None) => CorridorSpec::None,
    };
    let spec = HistorySpec {
        channel: h.channel.clone(),
        runs: h
            .run
            .iter()
            .enumerate()
            .map(|(i, r)| (r.clone(), h.label.get(i).cloned()))
            .collect(),
        run_scaling: Scaling {
            scale: h.scale,
            time_scale: h.time_scale,
            shift: h.shift,
        },
        measured: h.measured,
        subjects: h.subjects,
        measured_scaling: Scaling {
            scale: h.measured_scale,
            time_scale: h.measured_time_scale,
            shift: h.measured_shift,
        },
        corridor,
        peaks: h.peaks,
        x_range,
        title: h.title,
        x_label: h.xlabel,
        y_label: h.ylabel,
        legend: h.legend,
        cfc: h.cfc,
        rate: h.rate,
        run_time_unit: h.run_time_unit,
        measured_time_unit: h.measured_time_unit,
    };
    let (picture, ratings) = spec.build_rated()?;
    for r in &ratings {
        let g = &r.rating;
        println!(
            "ISO/TS 18571 {} against {} over {} .. {}: corridor {:.3}, phase {:.3}, magnitude {:.3}, slope {:.3}, rating {:.3} ({}), shift {:+}",
            r.run,
            r.reference,
            r.window.0,
            r.window.1,
            g.corridor,
            g.phase,
            g.magnitude,
            g.slope,
            g.overall,
            g.grade,
            g.shift
        );
    }
    let out = h
        .output
        .unwrap_or_else(|| PathBuf::from(format!("{}.png", h.channel)));
    canvas::save(&picture, &out, &canvas(h.size, h.dpi, (1000, 640)))?;
    wrote(&out);
    Ok(())
}
