//! `hsm sweep STUDY`: every case of a parameter study run on the local cores, each in its
//! own folder, and `summary.csv`; `--shard I/N` runs a shard only, `--gather` builds the
//! summary from the case folders, `--slurm` writes (and `--submit` submits) the job-array
//! and gather scripts for a cluster (docs/studies.md).

use clap::Args;
use hsm::study::slurm::{self, SlurmOptions};
use hsm::study::{self, Shard, Status, runner, sampling, summary};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Mutex;
use std::time::Instant;

#[derive(Args)]
pub struct SweepArgs {
    /// The study file (TOML; docs/studies.md).
    study: PathBuf,
    /// The study's output folder (case folders, summary.csv). Default: <study stem>.out
    /// in the current directory.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Run only the cases of shard I of N: I from 0 to N-1 (as SLURM_ARRAY_TASK_ID), case
    /// k in shard (k - 1) mod N. No summary is written: --gather makes it.
    #[arg(long, value_name = "I/N", conflicts_with_all = ["gather", "slurm"])]
    shard: Option<Shard>,
    /// Build summary.csv from the case folders' status files; run nothing.
    #[arg(long, conflicts_with = "slurm")]
    gather: bool,
    /// Write <out>/sweep.sbatch (a job array, one shard a task) and <out>/gather.sbatch.
    #[arg(long)]
    slurm: bool,
    /// Slurm partition (#SBATCH --partition).
    #[arg(long, requires = "slurm")]
    partition: Option<String>,
    /// Slurm time limit of each task, e.g. 00:30:00 (#SBATCH --time).
    #[arg(long, requires = "slurm")]
    time: Option<String>,
    /// Slurm account (#SBATCH --account).
    #[arg(long, requires = "slurm")]
    account: Option<String>,
    /// CPUs of each array task, which runs its shard's cases on them (default 1).
    #[arg(long, requires = "slurm")]
    cpus_per_task: Option<usize>,
    /// Shards, one array task each (default: one per case).
    #[arg(long, requires = "slurm")]
    shards: Option<usize>,
    /// Submit both scripts with sbatch --parsable (the gather job after the array with
    /// --dependency=afterany) and print the job ids.
    #[arg(long, requires = "slurm")]
    submit: bool,
    /// Cases run at once (0: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// No progress bar.
    #[arg(short, long)]
    quiet: bool,
}

pub fn run(a: SweepArgs) -> ExitCode {
    let study = match study::read_study(&a.study) {
        Ok(s) => s,
        Err(errors) => {
            eprintln!("{}", study::file::render(&errors));
            return ExitCode::from(2);
        }
    };
    let cases = sampling::cases(&study);
    let stem = a
        .study
        .file_stem()
        .map_or("study".into(), |s| s.to_string_lossy().into_owned());
    let out = a
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{stem}.out")));
    if a.slurm {
        return write_slurm(&a, &out, cases.len());
    }
    if a.gather {
        return gather(&study, &out, &cases, a.quiet);
    }
    if a.threads > 0 {
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(a.threads)
            .build_global();
    }
    let mine: Vec<sampling::Case> = cases
        .iter()
        .filter(|c| a.shard.is_none_or(|s| s.has(c.index)))
        .cloned()
        .collect();
    let todo = runner::pending(&study, &out, &mine);
    let which = match a.shard {
        Some(s) => format!("shard {s}: {} of {}", mine.len(), cases.len()),
        None => format!("{}", cases.len()),
    };
    // Summaries on stdout, diagnostics on stderr, as every hsm command
    // (docs/output-format.md, "What the programs print").
    summary_line(
        a.quiet,
        format!(
            "{}: {which} cases, {} to run ({} already done) in {}",
            a.study.display(),
            todo.len(),
            mine.len() - todo.len(),
            out.display()
        ),
    );
    if let Err(e) = std::fs::create_dir_all(&out) {
        eprintln!(
            "error: cannot create the study folder {}: {e}",
            out.display()
        );
        return ExitCode::from(1);
    }
    let bar = bar(a.quiet, todo.len() as u64);
    let lock = Mutex::new(());
    let started = Instant::now();
    let records = runner::run_cases(&study, &out, &todo, &|r| {
        let _guard = lock.lock();
        if r.status != Status::Ok {
            let line = format!("case {}: {}: {}", r.case, r.status.word(), r.message);
            match &bar {
                Some(b) => b.println(line),
                None => eprintln!("{line}"),
            }
        }
        if let Some(b) = &bar {
            b.inc(1);
        }
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let seconds = started.elapsed().as_secs_f64();
    let unwritten = records
        .iter()
        .filter(|r| r.message.starts_with("cannot write the status file"))
        .count();
    summary_line(
        a.quiet,
        format!(
            "{} run in {seconds:.2} s ({})",
            hsm::output::counted(records.len() as u64, "case", "cases"),
            status_counts(&records.iter().map(|r| r.status).collect::<Vec<_>>())
        ),
    );
    let code = if unwritten > 0 {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    };
    if a.shard.is_some() {
        return code;
    }
    let gathered = gather(&study, &out, &cases, a.quiet);
    if unwritten > 0 { code } else { gathered }
}

/// A summary line: stdout, none with `-q`.
fn summary_line(quiet: bool, line: String) {
    if !quiet {
        println!("{line}");
    }
}

fn status_counts(s: &[Status]) -> String {
    let parts: Vec<String> = Status::ALL
        .iter()
        .map(|w| (w, s.iter().filter(|x| *x == w).count()))
        .filter(|(_, n)| *n > 0)
        .map(|(w, n)| format!("{n} {}", w.word()))
        .collect();
    if parts.is_empty() {
        "none".into()
    } else {
        parts.join(", ")
    }
}

fn gather(study: &study::Study, out: &Path, cases: &[sampling::Case], quiet: bool) -> ExitCode {
    let s = summary::gather(study, out, cases);
    if let Err(e) = summary::write(out, &s) {
        eprintln!(
            "error: cannot write {}: {e}",
            out.join("summary.csv").display()
        );
        return ExitCode::from(1);
    }
    let counts: Vec<String> = Status::ALL
        .iter()
        .zip(s.counts)
        .filter(|(_, n)| *n > 0)
        .map(|(w, n)| format!("{n} {}", w.word()))
        .chain((!s.missing.is_empty()).then(|| format!("{} missing", s.missing.len())))
        .collect();
    summary_line(
        quiet,
        format!(
            "{}: {} ({}); summary in {}",
            study.file.display(),
            hsm::output::counted(cases.len() as u64, "case", "cases"),
            counts.join(", "),
            out.join("summary.csv").display()
        ),
    );
    if s.missing.is_empty() {
        ExitCode::SUCCESS
    } else {
        let first: Vec<String> = s.missing.iter().take(10).map(|c| c.to_string()).collect();
        eprintln!(
            "error: {} without a status file (cases {}{}): run the study again to run only them",
            hsm::output::counted(s.missing.len() as u64, "case", "cases"),
            first.join(", "),
            if s.missing.len() > 10 { ", ..." } else { "" }
        );
        ExitCode::from(1)
    }
}

fn write_slurm(a: &SweepArgs, out: &Path, cases: usize) -> ExitCode {
    let abs = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let exe = std::env::current_exe().unwrap_or_else(|_| PathBuf::from("hsm"));
    let workdir = abs(Path::new("."));
    let o = SlurmOptions {
        partition: a.partition.clone(),
        time: a.time.clone(),
        account: a.account.clone(),
        cpus_per_task: a.cpus_per_task,
        shards: a.shards.unwrap_or(cases).clamp(1, cases.max(1)),
    };
    let (array, gather) = slurm::scripts(&exe, &abs(&a.study), &abs(out), &workdir, &o);
    let (pa, pg) = (out.join("sweep.sbatch"), out.join("gather.sbatch"));
    let written = std::fs::create_dir_all(out)
        .and_then(|_| std::fs::write(&pa, array))
        .and_then(|_| std::fs::write(&pg, gather));
    if let Err(e) = written {
        eprintln!(
            "error: cannot write the Slurm scripts in {}: {e}",
            out.display()
        );
        return ExitCode::from(1);
    }
    eprintln!(
        "{}: {} in {} shards: wrote {} and {}",
        a.study.display(),
        hsm::output::counted(cases as u64, "case", "cases"),
        o.shards,
        pa.display(),
        pg.display()
    );
    if !a.submit {
        eprintln!(
            "submit with: jobid=$(sbatch --parsable {}) && sbatch --dependency=afterany:${{jobid%%;*}} {}",
            pa.display(),
            pg.display()
        );
        return ExitCode::SUCCESS;
    }
    let sbatch = |args: &[&str]| -> Result<String, String> {
        let o = std::process::Command::new("sbatch")
            .args(args)
            .output()
            .map_err(|e| format!("cannot run sbatch: {e} (is Slurm installed here?)"))?;
        if !o.status.success() {
            return Err(format!(
                "sbatch {} failed: {}",
                args.join(" "),
                String::from_utf8_lossy(&o.stderr).trim()
            ));
        }
        let text = String::from_utf8_lossy(&o.stdout);
        // --parsable prints "jobid" or "jobid;cluster".
        Ok(text.trim().split(';').next().unwrap_or("").to_string())
    };
    let array_path = pa.display().to_string();
    let gather_path = pg.display().to_string();
    let array_id = match sbatch(&["--parsable", &array_path]) {
        Ok(id) => id,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    };
    let dependency = format!("--dependency=afterany:{array_id}");
    match sbatch(&["--parsable", &dependency, &gather_path]) {
        Ok(gather_id) => {
            println!("array job {array_id}");
            println!("gather job {gather_id}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            println!("array job {array_id}");
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

/// A bar of cases on stderr, only on a terminal and outside CI.
fn bar(quiet: bool, cases: u64) -> Option<indicatif::ProgressBar> {
    if quiet || !std::io::stderr().is_terminal() || std::env::var_os("CI").is_some() {
        return None;
    }
    let b = indicatif::ProgressBar::new(cases);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {eta} left")
    {
        b.set_style(style);
    }
    Some(b)
}
