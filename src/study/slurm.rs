//! `hsm sweep STUDY --slurm`: a Slurm job-array script running the shards
//! (`--array=0-(N-1)`, shard `$SLURM_ARRAY_TASK_ID/N`) and a gather script, submitted
//! after the array with `--dependency=afterany:<array job id>`. The scripts name the
//! program, the study and the output folder by absolute paths, so they run from
//! anywhere on a cluster that shares the file system.

use std::path::Path;

/// The `#SBATCH` choices of `--slurm`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SlurmOptions {
    pub partition: Option<String>,
    pub time: Option<String>,
    pub account: Option<String>,
    /// CPUs of each array task (each task runs its shard's cases on them); default 1.
    pub cpus_per_task: Option<usize>,
    /// Shards, one array task each (at least 1).
    pub shards: usize,
}

/// Quotes a word for bash (single quotes).
pub fn quoted(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\\''"))
}

fn header(job: &str, o: &SlurmOptions, out: &Path, log: &str, cpus: usize) -> String {
    // Values in double quotes: sbatch splits a directive at blanks otherwise and
    // refuses the script ("Invalid directive") for a folder with a space in its name.
    let mut s = format!("#!/bin/bash\n#SBATCH --job-name=\"{job}\"\n");
    if let Some(p) = &o.partition {
        s += &format!("#SBATCH --partition={p}\n");
    }
    if let Some(t) = &o.time {
        s += &format!("#SBATCH --time={t}\n");
    }
    if let Some(a) = &o.account {
        s += &format!("#SBATCH --account={a}\n");
    }
    s += &format!("#SBATCH --cpus-per-task={cpus}\n");
    s += &format!("#SBATCH --output=\"{}/{log}\"\n", out.display());
    s
}

/// The job-array script and the gather script (`exe`, `study`, `out`, `workdir`
/// absolute).
pub fn scripts(
    exe: &Path,
    study: &Path,
    out: &Path,
    workdir: &Path,
    o: &SlurmOptions,
) -> (String, String) {
    let stem = study
        .file_stem()
        .map_or("study".into(), |s| s.to_string_lossy().into_owned());
    let cpus = o.cpus_per_task.unwrap_or(1);
    let n = o.shards.max(1);
    let common = |verb: &str| {
        format!(
            "set -euo pipefail\ncd {}\n{} sweep {} --output {} {verb}\n",
            quoted(&workdir.display().to_string()),
            quoted(&exe.display().to_string()),
            quoted(&study.display().to_string()),
            quoted(&out.display().to_string()),
        )
    };
    let mut array = header(&format!("hsm-{stem}"), o, out, "slurm-%A_%a.out", cpus);
    array += &format!("#SBATCH --array=0-{}\n", n - 1);
    array +=
        "# One shard per array task: shard I/N (I from 0) runs cases k with (k - 1) mod N = I.\n";
    // No --quiet: the shard's summary lines (cases to run, cases run) are its log; the
    // progress bar stays off anyway, as the log is not a terminal.
    array += &common(&format!(
        "--shard \"${{SLURM_ARRAY_TASK_ID}}/{n}\" --threads \"${{SLURM_CPUS_PER_TASK:-{cpus}}}\""
    ));
    let mut gather = header(
        &format!("hsm-{stem}-gather"),
        o,
        out,
        "slurm-gather-%j.out",
        1,
    );
    gather +=
        "# Submitted with --dependency=afterany:<array job id>: runs when every shard has ended.\n";
    gather += &common("--gather");
    (array, gather)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_array_covers_the_shards_and_the_options_become_directives() {
        let o = SlurmOptions {
            partition: Some("short".into()),
            time: Some("00:10:00".into()),
            account: None,
            cpus_per_task: Some(2),
            shards: 3,
        };
        let (a, g) = scripts(
            Path::new("/w/bin/hsm"),
            Path::new("/w/s.toml"),
            Path::new("/w/s.out"),
            Path::new("/w"),
            &o,
        );
        assert!(a.contains("#SBATCH --array=0-2\n"));
        assert!(a.contains("#SBATCH --partition=short\n"));
        assert!(a.contains("#SBATCH --time=00:10:00\n"));
        assert!(a.contains("#SBATCH --cpus-per-task=2\n"));
        assert!(!a.contains("--account"));
        assert!(a.contains("--shard \"${SLURM_ARRAY_TASK_ID}/3\""));
        assert!(g.contains("--gather\n"));
        assert!(!g.contains("--array"));
        assert_eq!(quoted("it's"), "'it'\\''s'");
    }

    #[test]
    fn an_output_folder_with_a_space_stays_one_sbatch_directive() {
        let o = SlurmOptions {
            shards: 2,
            ..SlurmOptions::default()
        };
        let (a, g) = scripts(
            Path::new("/w/bin/hsm"),
            Path::new("/w/my study.toml"),
            Path::new("/w/my study.out"),
            Path::new("/w"),
            &o,
        );
        assert!(
            a.contains("#SBATCH --output=\"/w/my study.out/slurm-%A_%a.out\"\n"),
            "{a}"
        );
        assert!(a.contains("#SBATCH --job-name=\"hsm-my study\"\n"), "{a}");
        assert!(
            g.contains("#SBATCH --output=\"/w/my study.out/slurm-gather-%j.out\"\n"),
            "{g}"
        );
    }
}
