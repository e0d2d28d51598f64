//! The channel names the deck reader checks `*PLOT` requests against
//! (`hsm::output::channel_names`) are exactly the column names a run writes: the
//! headers of bodies.csv, nodes.csv, springs.csv, energies.csv, elements.csv and
//! sections.csv, in that order, for a deck with coupled springs and a deck with a cross
//! section and a constrained body; and the edit distance is Levenshtein's (kitten ->
//! sitting is 3, Levenshtein 1966's example as every textbook gives it).

use hsm::output::channel_names::{channel_names, edit_distance, nearest};
use std::path::Path;

fn written_names(deck: &Path, name: &str) -> Vec<String> {
    let model = hsm::deck::read_file(deck).unwrap().model;
    let dir = std::env::temp_dir().join(format!("hsm-channel-names-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    hsm::solver::run::run_in_folder(&model, &dir, name, &mut |_, _| {}).unwrap();
    let mut out = vec![];
    for f in [
        "bodies", "nodes", "springs", "energies", "elements", "sections",
    ] {
        let Ok(text) = std::fs::read_to_string(dir.join(format!("{f}.csv"))) else {
            continue;
        };
        let header = text.lines().next().unwrap();
        for field in header.split(',').skip(1) {
            out.push(field.split(" [").next().unwrap().to_string());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(channel_names(&model), out, "{name}");
    out
}

#[test]
fn the_checked_channel_names_are_the_csv_headers_of_a_run() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let a = written_names(&root.join("decks/spring6_bushing.hsm"), "bushing");
    assert!(
        a.iter().any(|n| n.starts_with("CS")),
        "coupled-spring channels"
    );
    let b = written_names(
        &root.join("tests/decks/malformed/w325_cross_section_not_crossed.hsm"),
        "section",
    );
    assert!(b.contains(&"XS1.fx".to_string()), "{b:?}");
    assert!(
        b.contains(&"B1.fx".to_string()),
        "reactions of the fixed body"
    );
}

#[test]
fn edit_distances_and_the_nearest_names() {
    assert_eq!(edit_distance("kitten", "sitting"), 3);
    assert_eq!(edit_distance("", "abc"), 3);
    assert_eq!(edit_distance("B2.rz", "B2.rz"), 0);
    let names: Vec<String> = ["B1.rz", "B2.rz", "B2.z", "S1.force"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(nearest("B2.rzz", &names, 2), ["B2.rz", "B1.rz"]);
}
