//! The fuzzing harness shared by tests/deck_fuzz.rs and tests/fuzz_campaign.rs: a
//! deterministic mutation loop on stable Rust (no libFuzzer, no nightly), seeded from
//! the shipped decks, the malformed-deck corpus and tests/fuzz_corpus. A campaign runs
//! a target over mutants on several threads with a per-input time limit; a panic or an
//! input over its time is saved to tests/fuzz_corpus/found/ (kept in the repository
//! and replayed first by every campaign) and fails the campaign.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// xorshift64 (Marsaglia 2003): fixed seeds make every failure reproducible.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

pub const ALPHABET: &[u8] =
    b" 0123456789.,+-eEdD*$\t\n\r\xff\xc3\xa9\x1b\x00xyzPRIMARYNODESPRINGCURVEBEAMDISCFRAMESOLID3SPRING6MUSCLEHYDRODYNAMICJOINTACTUATOR_";

/// Numbers at the edges: huge, tiny, overflowing, not numbers.
const HOSTILE: &[&[u8]] = &[
    b"9999999999999999999999",
    b"1e999",
    b"1E-300",
    b"1.7E308",
    b"-0",
    b"NaN",
    b"inf",
    b"9223372036854775807",
    b"18446744073709551615",
    b"1E30",
    b"4294967296",
    b",",
];

/// One to eight edits of `src`: truncation, byte changes, insertions, deletions, a line
/// dropped or doubled, random bytes, a hostile number, a piece of `other` spliced in.
pub fn mutate(rng: &mut Rng, src: &[u8], other: &[u8]) -> Vec<u8> {
    let mut v = src.to_vec();
    for _ in 0..1 + rng.below(8) {
        match rng.below(9) {
            0 => v.truncate(rng.below(v.len() + 1)),
            1 if !v.is_empty() => {
                let i = rng.below(v.len());
                v[i] = ALPHABET[rng.below(ALPHABET.len())];
            }
            2 => {
                let i = rng.below(v.len() + 1);
                v.insert(i, ALPHABET[rng.below(ALPHABET.len())]);
            }
            3 if !v.is_empty() => {
                let i = rng.below(v.len());
                let n = rng.below(40).min(v.len() - i);
                v.drain(i..i + n);
            }
            4 => {
                let lines: Vec<&[u8]> = v.split(|&b| b == b'\n').collect();
                let k = rng.below(lines.len());
                let dup = rng.below(2) == 0;
                let mut out = Vec::new();
                for (i, l) in lines.iter().enumerate() {
                    if i == k && !dup {
                        continue;
                    }
                    out.extend_from_slice(l);
                    out.push(b'\n');
                    if i == k {
                        out.extend_from_slice(l);
                        out.push(b'\n');
                    }
                }
                v = out;
            }
            5 => {
                let i = rng.below(v.len() + 1);
                let junk: Vec<u8> = (0..rng.below(120))
                    .map(|_| (rng.next() & 0xff) as u8)
                    .collect();
                v.splice(i..i, junk);
            }
            6 if !v.is_empty() => {
                // A hostile number over a token.
                let i = rng.below(v.len());
                let n = rng.below(12).min(v.len() - i);
                let h = HOSTILE[rng.below(HOSTILE.len())];
                v.splice(i..i + n, h.iter().copied());
            }
            7 if !other.is_empty() => {
                let a = rng.below(other.len());
                let b = (a + rng.below(400)).min(other.len());
                let i = rng.below(v.len() + 1);
                v.splice(i..i, other[a..b].iter().copied());
            }
            _ => {
                let i = rng.below(v.len() + 1);
                v.splice(i..i, b"9999999999999999999999,1e999,-0,".iter().copied());
            }
        }
    }
    v
}

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The files of `dir` whose names end in one of `exts`, sorted, read.
pub fn files(dir: &Path, exts: &[&str]) -> Vec<(PathBuf, Vec<u8>)> {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut v: Vec<PathBuf> = rd
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| exts.iter().any(|x| e == *x)))
        .collect();
    v.sort();
    v.into_iter()
        .map(|p| {
            let b = std::fs::read(&p).unwrap();
            (p, b)
        })
        .collect()
}

/// Seeds of the deck target: the shipped decks, the malformed corpus, the valid full
/// deck and tests/fuzz_corpus/deck.
pub fn deck_seeds() -> Vec<Vec<u8>> {
    let r = root();
    let mut v: Vec<Vec<u8>> = Vec::new();
    for dir in ["decks", "tests/decks/malformed", "tests/fuzz_corpus/deck"] {
        v.extend(files(&r.join(dir), &["hsm"]).into_iter().map(|f| f.1));
    }
    v.push(std::fs::read(r.join("tests/decks/valid_full.hsm")).unwrap());
    // The neck deck is large (tens of kB): its mutants are slow and add no groups.
    v.retain(|s| s.len() < 40_000);
    v
}

/// Seeds of the plot-file target: tests/fuzz_corpus/plot.
pub fn plot_seeds() -> Vec<Vec<u8>> {
    files(&root().join("tests/fuzz_corpus/plot"), &["hsp"])
        .into_iter()
        .map(|f| f.1)
        .collect()
}

/// Inputs found by earlier campaigns for `target` (file names start with it).
pub fn found(target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    files(
        &root().join("tests/fuzz_corpus/found"),
        &["bin", "hsm", "hsp"],
    )
    .into_iter()
    .filter(|(p, _)| {
        p.file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with(target))
    })
    .collect()
}

/// FNV-1a of an input, to name a saved one.
fn fnv(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf2_9ce4_8422_2325, |h, &x| {
        (h ^ x as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// Saves an input that failed into tests/fuzz_corpus/found/ and returns its path.
pub fn save(target: &str, kind: &str, input: &[u8]) -> PathBuf {
    let dir = root().join("tests/fuzz_corpus/found");
    let _ = std::fs::create_dir_all(&dir);
    let p = dir.join(format!("{target}-{kind}-{:016x}.bin", fnv(input)));
    let _ = std::fs::write(&p, input);
    p
}

/// What a campaign did.
#[derive(Debug)]
pub struct Report {
    pub inputs: usize,
    pub panics: Vec<PathBuf>,
    pub seconds: f64,
    pub slowest: f64,
    /// Peak resident memory of the process, bytes (Linux; 0 elsewhere).
    pub peak_memory: u64,
}

/// Peak resident set size (VmHWM of /proc/self/status) in bytes.
pub fn peak_memory() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
        })
        .map_or(0, |kb| kb * 1024)
}

/// Runs `target` on the saved inputs of `name`, then on `inputs` mutants of `seeds`
/// over `threads` threads. An input that runs past `limit` is saved and the process
/// exits with status 101 (a thread cannot be stopped; the hang is the failure).
pub fn campaign(
    name: &str,
    seeds: &[Vec<u8>],
    inputs: usize,
    threads: usize,
    limit: Duration,
    seed: u64,
    target: fn(&[u8]),
) -> Report {
    assert!(!seeds.is_empty(), "{name}: no seeds");
    let t0 = Instant::now();
    let replay: Vec<Vec<u8>> = found(name).into_iter().map(|f| f.1).collect();
    let next = AtomicUsize::new(0);
    let done = AtomicBool::new(false);
    let started: Vec<AtomicU64> = (0..threads).map(|_| AtomicU64::new(0)).collect();
    let current: Vec<Mutex<Vec<u8>>> = (0..threads).map(|_| Mutex::new(Vec::new())).collect();
    let panics = Mutex::new(Vec::new());
    let slowest = Mutex::new(0.0f64);
    let total = replay.len() + inputs;
    std::thread::scope(|s| {
        for w in 0..threads {
            let (next, started, current, panics, slowest, replay) =
                (&next, &started, &current, &panics, &slowest, &replay);
            s.spawn(move || {
                let mut rng = Rng(seed ^ (0x9E37_79B9_7F4A_7C15u64.wrapping_mul(w as u64 + 1)));
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= total {
                        break;
                    }
                    let input = if i < replay.len() {
                        replay[i].clone()
                    } else {
                        let a = &seeds[rng.below(seeds.len())];
                        let b = &seeds[rng.below(seeds.len())];
                        mutate(&mut rng, a, b)
                    };
                    current[w].lock().unwrap().clone_from(&input);
                    let start = Instant::now();
                    started[w].store(t0.elapsed().as_millis() as u64 + 1, Ordering::Relaxed);
                    let r = std::panic::catch_unwind(|| target(&input));
                    started[w].store(0, Ordering::Relaxed);
                    let took = start.elapsed().as_secs_f64();
                    {
                        let mut s = slowest.lock().unwrap();
                        *s = s.max(took);
                    }
                    if r.is_err() {
                        panics.lock().unwrap().push(save(name, "panic", &input));
                    }
                }
            });
        }
        // The watchdog: the per-input time limit.
        s.spawn(|| {
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(50));
                let now = t0.elapsed().as_millis() as u64 + 1;
                for (w, st) in started.iter().enumerate() {
                    let since = st.load(Ordering::Relaxed);
                    if since > 0 && now.saturating_sub(since) > limit.as_millis() as u64 {
                        let input = current[w].lock().unwrap().clone();
                        let p = save(name, "hang", &input);
                        eprintln!(
                            "{name}: an input ran past {limit:?}: saved as {}",
                            p.display()
                        );
                        std::process::exit(101);
                    }
                }
            }
        });
        // Each worker takes one index past the end as it leaves: all have left when
        // the counter reaches total + threads. Then the watchdog may stop.
        while next.load(Ordering::Relaxed) < total + threads {
            std::thread::sleep(Duration::from_millis(20));
        }
        done.store(true, Ordering::Relaxed);
    });
    Report {
        inputs: total,
        panics: panics.into_inner().unwrap(),
        seconds: t0.elapsed().as_secs_f64(),
        slowest: slowest.into_inner().unwrap(),
        peak_memory: peak_memory(),
    }
}
