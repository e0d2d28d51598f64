//! Reading never panics: thousands of truncated, mutated and random decks, seeded with
//! the malformed corpus, a deck of every classic group and one deck per element group.
//! Deterministic (xorshift PRNG with a fixed seed), so a failure reproduces.

use hsm::deck::read_bytes;
use std::path::Path;

mod fuzz_support;
use fuzz_support::{ALPHABET, Rng, mutate};

fn read_all(dir: &Path) -> Vec<Vec<u8>> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "hsm"))
        .collect();
    v.sort();
    v.iter().map(|p| std::fs::read(p).unwrap()).collect()
}

#[test]
fn mutated_decks_never_panic() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut seeds = read_all(&root.join("tests/decks/malformed"));
    seeds.push(std::fs::read(root.join("tests/decks/valid_full.hsm")).unwrap());
    seeds.push(std::fs::read(root.join("decks/dri_step.hsm")).unwrap());
    // The element groups: one shipped deck per family.
    for deck in [
        "beam_cantilever",
        "spring6_bushing",
        "disc_motion_segment",
        "ligament_creep",
        "muscle_isometric",
        "nucleus_compression",
        "head_on_headrest",
        "lumbar_parallel_segment",
    ] {
        seeds.push(std::fs::read(root.join(format!("decks/{deck}.hsm"))).unwrap());
    }
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut failures = 0usize;
    for i in 0..8000 {
        let src = &seeds[i % seeds.len()];
        let deck = mutate(&mut rng, src, &[]);
        let r = std::panic::catch_unwind(|| read_bytes(&deck, "fuzz.hsm"));
        match r {
            Ok(Ok(_)) => {}
            Ok(Err(e)) => {
                // Every error is located and renders, with no control byte but the
                // line breaks (issue 18: a deck must not drive the terminal).
                assert!(!e.errors.is_empty());
                let text = e.to_string();
                assert!(
                    !text.bytes().any(|b| (b < 0x20 && b != b'\n') || b == 0x7f),
                    "control byte in {text:?}"
                );
            }
            Err(_) => {
                failures += 1;
                eprintln!("panic on input {i}: {:?}", String::from_utf8_lossy(&deck));
            }
        }
    }
    assert_eq!(failures, 0);
}

#[test]
fn random_bytes_and_truncations_never_panic() {
    let mut rng = Rng(42);
    for _ in 0..500 {
        let n = rng.below(400);
        let bytes: Vec<u8> = (0..n)
            .map(|_| ALPHABET[rng.below(ALPHABET.len())])
            .collect();
        let _ = read_bytes(&bytes, "r.hsm");
        let raw: Vec<u8> = (0..n).map(|_| (rng.next() & 0xff) as u8).collect();
        let _ = read_bytes(&raw, "r.hsm");
    }
    for deck in ["chain_n8", "spring6_bushing", "disc_motion_segment"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("decks/{deck}.hsm"));
        let text = std::fs::read(path).unwrap();
        for k in 0..40 {
            let cut = text.len() * k / 40;
            let _ = read_bytes(&text[..cut], "cut.hsm");
        }
    }
    let _ = read_bytes(b"", "empty.hsm");
    let _ = read_bytes(b"\n\n\n", "blank.hsm");
}

/// Every 10-column field of every data card of the element decks replaced in turn by
/// each of a list of bad values (blank, negative, zero, huge, not a number, a comma that
/// turns the card to free format): each deck reads or reports, never panics.
#[test]
fn every_field_of_the_element_decks_replaced_by_junk_never_panics() {
    const JUNK: [&str; 9] = [
        "",
        "-1.",
        "0",
        "0.",
        "1e999",
        "abc",
        "4294967296",
        ",",
        "1,2,3,4,5,6,7,8,9",
    ];
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut decks = 0;
    for deck in [
        "beam_cantilever",
        "spring6_bushing",
        "disc_motion_segment",
        "ligament_creep",
        "muscle_isometric",
        "nucleus_compression",
        "head_on_headrest",
    ] {
        let text = std::fs::read_to_string(root.join(format!("decks/{deck}.hsm"))).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if line.starts_with(['$', '*']) {
                continue;
            }
            for field in 0..8 {
                let (a, z) = (10 * field, 10 * field + 10);
                if a >= line.len() {
                    break;
                }
                for junk in JUNK {
                    let mut edited = lines.clone();
                    let new = format!("{}{junk:>10}{}", &line[..a], &line[z.min(line.len())..]);
                    edited[i] = &new;
                    let deck = edited.join("\n");
                    let r = std::panic::catch_unwind(|| read_bytes(deck.as_bytes(), "junk.hsm"));
                    assert!(r.is_ok(), "panic on {deck}");
                    decks += 1;
                }
            }
        }
    }
    assert!(decks > 2000, "{decks}");
}
