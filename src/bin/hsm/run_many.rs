//! `hsm run D1 D2 ...`: several decks run in parallel on the cores (one deck a thread),
//! each into its own `<deck stem>.out` (under `--output DIR` when given), each deck's
//! diagnostics and summary line printed together as it ends, exit status the worst
//! (2 input errors > 1 a run failed > 0). `--set NAME=VALUE` applies to every deck.

use hsm::deck;
use hsm::output::listing::ListingOptions;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Mutex;

pub fn run(
    decks: &[PathBuf],
    output: Option<PathBuf>,
    threads: usize,
    options: &deck::ReadOptions,
    listing: ListingOptions,
) -> ExitCode {
    // Two decks of one stem would write into one folder: refused before anything runs.
    let mut by_stem: BTreeMap<String, Vec<&PathBuf>> = BTreeMap::new();
    for d in decks {
        by_stem.entry(crate::stem(d)).or_default().push(d);
    }
    let clashes: Vec<String> = by_stem
        .iter()
        .filter(|(_, d)| d.len() > 1)
        .map(|(stem, d)| {
            format!(
                "error: {} would all write {stem}.out: run them separately (with -o) or rename one",
                d.iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
        .collect();
    if !clashes.is_empty() {
        eprintln!("{}", clashes.join("\n"));
        return ExitCode::from(2);
    }
    if threads > 0 {
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build_global();
    }
    let printing = Mutex::new(());
    let codes: Vec<u8> = decks
        .par_iter()
        .with_max_len(1)
        .map(|d| {
            let dir = match &output {
                Some(o) => o.join(format!("{}.out", crate::stem(d))),
                None => PathBuf::from(format!("{}.out", crate::stem(d))),
            };
            let (code, text) = match deck::read_file_opts(d, options) {
                Ok(l) => {
                    let mut warnings = String::new();
                    for w in &l.warnings {
                        let _ = writeln!(warnings, "{w}");
                    }
                    let (code, mut text) = crate::run_into(d, &dir, &l.model, true, listing);
                    text.err.insert_str(0, &warnings);
                    (code, text)
                }
                Err(e) => (
                    2,
                    crate::Printed {
                        out: String::new(),
                        err: format!("{e}\n"),
                    },
                ),
            };
            let _guard = printing.lock();
            text.print(false);
            code
        })
        .collect();
    let worst = codes.iter().copied().max().unwrap_or(0);
    let n = |c: u8| codes.iter().filter(|x| **x == c).count();
    println!(
        "{}: {} ran, {} failed, {} with input errors; exit status {worst}",
        hsm::output::counted(decks.len() as u64, "deck", "decks"),
        n(0),
        n(1),
        n(2)
    );
    ExitCode::from(worst)
}
