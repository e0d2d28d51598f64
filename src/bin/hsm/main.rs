//! `hsm`: the analysis program. `hsm run DECK` reads and checks the whole deck, then
//! integrates it and writes the listing, CSV time histories and plot file.
//! Exit status: 0 success, 1 the run failed (unstable, or results could not be written;
//! everything written so far is kept), 2 input errors (nothing is written).

mod criteria;
mod export;
mod filter;
mod fit;
mod import_iso;
mod rate;
mod run_criteria;
mod run_many;
mod sweep;

use clap::{Parser, Subcommand};
use hsm::deck::{self, Loaded};
use hsm::model::Model;
use hsm::output::listing::ListingOptions;
use hsm::solver::run::{Outcome, run_in_folder_with};
use hsm::state::Summary;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(
    name = "hsm",
    version,
    about = "Head-spine crash model: rigid bodies, springs, explicit central difference"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Read, check and run a deck; write listing, CSV time histories and plot file.
    Run {
        /// The input deck (docs/deck-format.md); several decks run in parallel, each
        /// into its own <deck stem>.out, one summary line each, exit status the worst.
        #[arg(value_name = "DECK", required = true, num_args = 1..)]
        decks: Vec<PathBuf>,
        /// Output folder (created). Default: <deck stem>.out in the current directory.
        /// With several decks: the folder that holds each deck's <deck stem>.out.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Worker threads for element loops of large models (0: one per core; at
        /// most 1024).
        #[arg(long, default_value_t = 0, value_parser = thread_count)]
        threads: usize,
        /// No progress bar and no summary line (warnings and errors are still printed,
        /// on stderr).
        #[arg(short, long)]
        quiet: bool,
        /// List every point of every curve in the listing (by default a curve of more
        /// than 20 points is summarised: count, first and last points, extrema).
        #[arg(long)]
        echo_curves: bool,
        #[command(flatten)]
        set: SetArgs,
    },
    /// Read and check a deck only: report every error and warning.
    Check {
        deck: PathBuf,
        #[command(flatten)]
        set: SetArgs,
    },
    /// Print the model summary: mass, centre of gravity, critical time step and the element that limits it.
    Info {
        deck: PathBuf,
        #[command(flatten)]
        set: SetArgs,
    },
    /// Injury criteria (HIC, peak and 3 ms clip, BrIC, Nij, DRI, NIC): a run's *CRITERIA again from its CSV files, or any criterion from columns of any CSV.
    Criteria(Box<criteria::CriteriaArgs>),
    /// ISO/TS 18571 rating of run channels against measured curves (docs/criteria.md).
    Rate(rate::RateArgs),
    /// Calibration: fit deck parameters within bounds to measured curves (docs/studies.md).
    Fit(fit::FitArgs),
    /// Filter the columns of a CSV (first column time) with the SAE J211-1 channel filter.
    Filter(filter::FilterArgs),
    /// A finished run's results in other tools' formats: OpenSim body kinematics (.sto), ISO-MME test folders.
    Export(export::ExportArgs),
    /// An ISO-MME channel (a measured pulse) as a deck's *CURVE group on stdout.
    ImportIso(import_iso::ImportIsoArgs),
    /// Run every case of a parameter study (TOML study file, docs/studies.md), or a shard
    /// of it, gather its summary, or write Slurm scripts for a cluster.
    Sweep(Box<sweep::SweepArgs>),
}

/// `--set NAME=VALUE`, repeatable: overrides of the deck's *PARAMETER values.
#[derive(clap::Args, Clone, Debug, Default)]
struct SetArgs {
    /// Override a *PARAMETER of the deck: NAME=VALUE, VALUE an expression (e.g.
    /// --set K_LEG=2.5e6); repeatable. A name the deck does not define is an error.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<deck::Override>,
}

impl SetArgs {
    fn options(&self, checks: deck::Checks) -> deck::ReadOptions {
        deck::ReadOptions {
            checks,
            overrides: self.set.clone(),
        }
    }
}

/// `--threads`: a count from 0 to `limits::MAX_THREADS` (a pool of 100000 threads
/// took minutes to start, issue 18).
fn thread_count(text: &str) -> Result<usize, String> {
    let max = hsm::limits::MAX_THREADS;
    match text.trim().parse::<usize>() {
        Ok(n) if n <= max => Ok(n),
        Ok(n) => Err(format!(
            "{n} threads is above the limit of {max}; give at most {max}, or 0 for one per core"
        )),
        Err(_) => Err(format!(
            "`{}` is not a thread count; give an integer from 0 (one per core) to {max}",
            hsm::limits::printable(text, hsm::limits::ECHO_CHARS)
        )),
    }
}

/// SIGINT and SIGTERM (and SIGHUP) stop a run at its next step boundary, its files
/// complete and its listing closed with the reason (`solver::interrupt`); a second
/// signal while the first is served ends the program at once, as by default.
fn stop_on_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;
    let again = Arc::new(AtomicBool::new(false));
    for sig in [SIGINT, SIGTERM, SIGHUP] {
        let _ = signal_hook::flag::register_conditional_default(sig, again.clone());
        let _ = signal_hook::flag::register(sig, again.clone());
        let _ = signal_hook::flag::register_usize(
            sig,
            hsm::solver::interrupt::stop_flag(),
            sig as usize,
        );
    }
}

/// The exit status of a signal's stop: 128 + its number, as a shell reports a process
/// the signal ended (130 for SIGINT, 143 for SIGTERM).
pub(crate) fn signal_status(signal: i32) -> u8 {
    (128 + signal.clamp(1, 127)) as u8
}

/// A file-size limit (`ulimit -f`) raises SIGXFSZ, whose default action kills the
/// program mid-row; with a handler the write fails with EFBIG instead, and the run
/// names the file and closes its listing (issue 18).
fn survive_file_size_limit() {
    let ignored = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let _ = signal_hook::flag::register(signal_hook::consts::SIGXFSZ, ignored);
}

fn main() -> ExitCode {
    survive_file_size_limit();
    let cli = Cli::parse();
    if matches!(cli.command, Command::Run { .. }) {
        stop_on_signals();
    }
    match cli.command {
        Command::Criteria(args) => criteria::run(*args),
        Command::Rate(a) => rate::run(a),
        Command::Fit(a) => fit::run(a),
        Command::Filter(a) => filter::run(a),
        Command::Export(a) => export::run(a),
        Command::ImportIso(a) => import_iso::run(a),
        Command::Sweep(a) => sweep::run(*a),
        Command::Check { deck, set } => match load(&deck, &set.options(deck::Checks::default())) {
            Some(l) => {
                println!(
                    "{}: 0 errors, {}; {}, {}, {}, {}{}{}",
                    deck.display(),
                    count(l.warnings.len(), "warning"),
                    counted(l.model.bodies.len(), "body", "bodies"),
                    count(l.model.secondary_nodes.len(), "secondary node"),
                    count(l.model.springs.len(), "spring"),
                    count(l.model.curves.len(), "curve"),
                    element_counts(&l.model.elements),
                    match l.model.sections.len() {
                        0 => String::new(),
                        n => format!(", {}", count(n, "cross section")),
                    }
                );
                ExitCode::SUCCESS
            }
            None => ExitCode::from(2),
        },
        // Read without E298: info shows the estimate next to a DT above it.
        Command::Info { deck, set } => {
            match load(&deck, &set.options(deck::Checks { step: false })) {
                Some(l) => {
                    let summary = hsm::solver::summary(&l.model);
                    if let Err(e) = hsm::solver::run::step_limit(&l.model, &summary) {
                        eprintln!("error: {e}");
                        return ExitCode::from(2);
                    }
                    print!("{}", summary_text(&l.model, &summary));
                    ExitCode::SUCCESS
                }
                None => ExitCode::from(2),
            }
        }
        Command::Run {
            decks,
            output,
            threads,
            quiet: _,
            echo_curves,
            set,
        } if decks.len() > 1 => run_many::run(
            &decks,
            output,
            threads,
            &set.options(deck::Checks::default()),
            ListingOptions { echo_curves },
        ),
        Command::Run {
            decks,
            output,
            threads,
            quiet,
            echo_curves,
            set,
        } => {
            let deck = decks[0].clone();
            let Some(l) = load(&deck, &set.options(deck::Checks::default())) else {
                return ExitCode::from(2);
            };
            if threads > 0 {
                // Only fails if a pool exists already, which cannot happen here.
                let _ = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build_global();
            }
            run(
                &deck,
                output,
                &l.model,
                quiet,
                ListingOptions { echo_curves },
            )
        }
    }
}

/// The element families the model has, for `hsm check` ("" when none): each family's
/// count in the registry's order (a surface's are its contact pairs, after the number
/// of patches).
fn element_counts(e: &hsm::model::Elements) -> String {
    use hsm::elements::FamilyKind;
    let mut counts = Vec::new();
    for kind in FamilyKind::element_families() {
        if kind == FamilyKind::Surface {
            counts.push((e.surfaces.len(), "surfaces"));
        }
        counts.push((e.count(kind), kind.info().counted));
    }
    // The registry's counted nouns are plurals ending in s ("coupled springs",
    // "surfaces", "contact pairs"): one of them drops the s.
    counts
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, name)| format!(", {}", counted(*n, name.trim_end_matches('s'), name)))
        .collect()
}

/// Read and check the deck with the reader's options (checks, `--set` overrides),
/// printing every diagnostic to stderr.
fn load(deck: &Path, opts: &deck::ReadOptions) -> Option<Loaded> {
    match deck::read_file_opts(deck, opts) {
        Ok(l) => {
            for w in &l.warnings {
                eprintln!("{w}");
            }
            Some(l)
        }
        Err(e) => {
            eprintln!("{e}");
            None
        }
    }
}

fn stem(deck: &Path) -> String {
    deck.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "hsm".into())
}

fn run(
    deck: &Path,
    output: Option<PathBuf>,
    model: &Model,
    quiet: bool,
    listing: ListingOptions,
) -> ExitCode {
    let stem = stem(deck);
    let dir = output.unwrap_or_else(|| PathBuf::from(format!("{stem}.out")));
    let (code, text) = run_into(deck, &dir, model, quiet, listing);
    text.print(quiet);
    ExitCode::from(code)
}

/// A run's printed text, by the convention of both binaries (docs/output-format.md,
/// "What the programs print"): results and summaries on stdout (none with `-q`),
/// diagnostics (warnings, errors) on stderr.
#[derive(Default)]
struct Printed {
    out: String,
    err: String,
}

impl Printed {
    fn print(&self, quiet: bool) {
        if !quiet {
            print!("{}", self.out);
        }
        eprint!("{}", self.err);
    }
}

/// Runs the model into `dir`; returns the exit status (0 or 1) and what `hsm run`
/// prints: the summary line (stdout), warnings and errors (stderr).
fn run_into(
    deck: &Path,
    dir: &Path,
    model: &Model,
    quiet: bool,
    listing: ListingOptions,
) -> (u8, Printed) {
    use std::fmt::Write;
    let stem = stem(deck);
    let mut text = Printed::default();
    let mut bar = Progress::new(quiet, model);
    let started = Instant::now();
    let result = run_in_folder_with(model, dir, &stem, listing, &mut |step, steps| {
        bar.update(step, steps)
    });
    bar.finish();
    let seconds = started.elapsed().as_secs_f64();
    match result {
        Ok(Outcome::Modal { result, files }) => {
            let lowest: Vec<String> = result
                .modes
                .iter()
                .filter(|m| {
                    m.eigenvalue.abs()
                        > 1e-9 * result.modes.last().map_or(0.0, |t| t.eigenvalue.abs())
                })
                .take(3)
                .map(|m| format!("{:.4e}", m.frequency()))
                .collect();
            let _ = writeln!(
                text.out,
                "{}: modal analysis of {} in {seconds:.2} s; lowest elastic {} {} per {}; {}; results in {}",
                deck.display(),
                counted(
                    result.linearised.len(),
                    "degree of freedom",
                    "degrees of freedom"
                ),
                if lowest.len() == 1 {
                    "frequency"
                } else {
                    "frequencies"
                },
                lowest.join(", "),
                model.units.time,
                counted(files.plots.len(), "mode plot file", "mode plot files"),
                dir.display()
            );
            (0, text)
        }
        Ok(Outcome::Integration(report)) if !report.detail.is_empty() => {
            let _ = writeln!(
                text.out,
                "{}: {} to t = {:.6e} in {seconds:.2} s; results in {}",
                deck.display(),
                report.detail,
                report.state.time,
                dir.display()
            );
            (0, text)
        }
        Ok(Outcome::Integration(report)) => {
            let e = report.state.energies;
            let sc = report.step_control;
            let set_by: Vec<String> = hsm::solver::step_policy::StepBound::ALL
                .into_iter()
                .zip(sc.bounds)
                .filter(|(_, u)| u.steps > 0)
                .map(|(b, u)| format!("{} {}", u.steps, b.short_name()))
                .collect();
            let steps = if sc.largest <= sc.smallest * (1.0 + 1e-9) || !sc.recorded() {
                format!("{} steps of {:.4e}", report.state.step, sc.largest)
            } else {
                format!(
                    "{} steps of {:.4e} to {:.4e} (set by {})",
                    report.state.step,
                    sc.smallest,
                    sc.largest,
                    set_by.join(", ")
                )
            };
            let _ = writeln!(
                text.out,
                "{}: {steps} to t = {:.6e} in {seconds:.2} s; energy balance error {:.3e}; results in {}",
                deck.display(),
                report.state.time,
                e.balance_error,
                dir.display()
            );
            for w in &report.warnings {
                let _ = writeln!(text.err, "warning: {w}");
            }
            (0, text)
        }
        Err(hsm::solver::RunError::Interrupted(signal, m)) => {
            let _ = writeln!(
                text.err,
                "{}: {m}\nresults up to the interruption are complete in {}",
                deck.display(),
                dir.display()
            );
            (signal_status(signal), text)
        }
        Err(e @ (hsm::solver::RunError::Limit(_) | hsm::solver::RunError::Locked(_))) => {
            let _ = writeln!(text.err, "error: {e}");
            (2, text)
        }
        Err(e) if matches!(model.solution.analysis, hsm::model::Analysis::Modal(_)) => {
            let _ = writeln!(text.err, "error: {}: {e}", deck.display());
            (1, text)
        }
        Err(e) => {
            let _ = writeln!(
                text.err,
                "error: {e}\nresults written up to the failure are kept in {}",
                dir.display()
            );
            (1, text)
        }
    }
}

/// A progress bar on stderr, only on a terminal, outside CI (`CI` set to anything
/// but `false`), and only once a run has taken a second. It shows the model time
/// reached against the end time, the rate (model time per second of wall clock, over
/// the run so far) and the time left at that rate.
struct Progress {
    enabled: bool,
    started: Instant,
    bar: Option<indicatif::ProgressBar>,
    /// End time and its unit label; None: a static solution (load steps).
    end: Option<(f64, String)>,
}

impl Progress {
    fn new(quiet: bool, model: &Model) -> Self {
        let ci = std::env::var("CI").is_ok_and(|v| !v.eq_ignore_ascii_case("false"));
        let enabled = !quiet && std::io::stderr().is_terminal() && !ci;
        let end = match model.solution.analysis {
            hsm::model::Analysis::Static(_) => None,
            _ => Some((model.solution.end_time, model.units.time.clone())),
        };
        Progress {
            enabled,
            started: Instant::now(),
            bar: None,
            end,
        }
    }

    fn update(&mut self, done: u64, of: u64) {
        let elapsed = self.started.elapsed();
        if !self.enabled || elapsed < Duration::from_secs(1) || of == 0 {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let b = indicatif::ProgressBar::new(of);
            if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {msg}") {
                b.set_style(style);
            }
            b
        });
        bar.set_length(of);
        bar.set_position(done.min(of));
        let fraction = done as f64 / of as f64;
        let wall = elapsed.as_secs_f64();
        let left = if fraction > 0.0 {
            format!("{} left", clock(wall * (1.0 - fraction) / fraction))
        } else {
            "time left not known yet".into()
        };
        bar.set_message(match &self.end {
            Some((end, unit)) => format!(
                "t = {:.4e} of {end:.4e} {unit}, {:.3e} {unit} per second, {left}",
                fraction * end,
                fraction * end / wall
            ),
            None => format!("load step {done} of {of}, {left}"),
        });
    }

    fn finish(&mut self) {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

/// A wall-clock duration as `1 h 02 min`, `3 min 05 s` or `12 s`.
fn clock(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    match s {
        0..60 => format!("{s} s"),
        60..3600 => format!("{} min {:02} s", s / 60, s % 60),
        _ => format!("{} h {:02} min", s / 3600, (s % 3600) / 60),
    }
}

/// 1.234560E+02, the listing's style of number.
fn e(x: f64) -> String {
    let t = format!("{x:.6E}");
    match t.split_once('E') {
        Some((m, exp)) => match exp.parse::<i32>() {
            Ok(k) => format!("{m}E{}{:02}", if k < 0 { '-' } else { '+' }, k.abs()),
            Err(_) => t,
        },
        None => t, // inf, NaN
    }
}

/// `n noun`, the noun in the plural unless n is 1 ("1 curve", "0 curves").
fn count(n: usize, noun: &str) -> String {
    counted(n, noun, &format!("{noun}s"))
}

/// `n one` or `n many`.
fn counted(n: usize, one: &str, many: &str) -> String {
    hsm::output::counted(n as u64, one, many)
}

fn summary_text(model: &Model, s: &Summary) -> String {
    use hsm::model::Analysis;
    let u = &model.units;
    let ts = &s.time_step;
    let limiting = match ts.limiting_spring {
        Some(i) => {
            let sp = &model.springs[i];
            format!(
                "spring {} (nodes {} - {})",
                sp.id,
                model.node_id(sp.nodes[0]),
                model.node_id(sp.nodes[1])
            )
        }
        None => match ts.limiting_family {
            Some((family, id)) => format!("{family} {id}"),
            None => "none (no elements)".into(),
        },
    };
    let c = s.centre_of_gravity;
    let line = |label: &str, value: String| format!("{label:<32}{value}\n");
    let mut out = format!(
        "{title}\n\
         bodies {nb} ({free} free, {cons} constrained), secondary nodes {nn}, springs {ns}, curves {nc}\n",
        title = hsm::limits::printable(&model.title, 8 * hsm::limits::ECHO_CHARS),
        nb = model.bodies.len(),
        free = s.free_bodies,
        cons = s.constrained_bodies,
        nn = model.secondary_nodes.len(),
        ns = model.springs.len(),
        nc = model.curves.len(),
    );
    out += &line("total mass", format!("{} [{}]", e(s.total_mass), u.mass));
    out += &line(
        "centre of gravity",
        format!("({}, {}, {}) [{}]", e(c.x), e(c.y), e(c.z), u.length),
    );
    for (label, value) in model.solution.mode_parameters(&model.units) {
        out += &line(label, value);
    }
    out += &line(
        "critical time step (model)",
        format!("{} [{}]", e(ts.system), u.time),
    );
    out += &line(
        "smallest element estimate",
        format!("{} [{}] at {limiting}", e(ts.element), u.time),
    );
    let end = e(model.solution.end_time);
    match model.solution.analysis {
        Analysis::Explicit { equilibrium } => {
            let tol = model.solution.dt_tolerance;
            let from = if !ts.from_deck && tol > 0.0 {
                format!(
                    "stability bound, DTFRAC x critical estimate; the accuracy bound of DTTOL = {tol:.1e} may lower it"
                )
            } else if !ts.from_deck {
                "DTFRAC x critical estimate; DTTOL = 0: no accuracy bound".to_string()
            } else if ts.used > ts.system && equilibrium.is_none() {
                format!(
                    "from the deck; ABOVE the critical estimate {} by a factor {:.3}: hsm check reports E298 and the run does not start",
                    e(ts.system),
                    ts.used / ts.system
                )
            } else if ts.used > ts.system {
                format!(
                    "from the deck; above the critical estimate {} at the deck's positions: the run checks it again at the settled pose",
                    e(ts.system)
                )
            } else {
                "from the deck".to_string()
            };
            out += &line(
                "time step used",
                format!("{} [{}] ({from})", e(ts.used), u.time),
            );
            let at_least = if !ts.from_deck && tol > 0.0 {
                " (at least; steps also land on every output instant)"
            } else {
                ""
            };
            out += &format!("steps to end time {end}    {}{at_least}\n", s.steps);
        }
        Analysis::Implicit(_) => {
            out += &line(
                "time step used",
                format!(
                    "{} [{}] (from the deck, {:.3} x the explicit critical estimate)",
                    e(ts.used),
                    u.time,
                    ts.used / ts.system
                ),
            );
            out += &format!("steps to end time {end}    {}\n", s.steps);
        }
        Analysis::RungeKutta(_) => {
            out += &line(
                "time step used",
                "chosen by the local error estimate between DTMIN and DTMAX (DT, DTFRAC not used)"
                    .into(),
            );
            out += &line(
                "steps to end time",
                format!("{end}: known only after the run (the listing and run summary give them)"),
            );
        }
        Analysis::Static(r) => {
            out += &line(
                "load steps",
                format!("{} to pseudo-time {end} (no time step)", r.steps),
            );
        }
        Analysis::Modal(_) => {
            out += &line(
                "time step used",
                "none (a modal analysis does not integrate)".into(),
            );
        }
    }
    out
}
