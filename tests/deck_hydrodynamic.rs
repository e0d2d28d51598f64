//! The *HYDRODYNAMIC card group (docs/deck-format.md): the worked example of the docs
//! reads to the model it describes (a hexahedral nucleus with V0 from the geometry, a
//! compression-only tabulated cylinder whose blank normal is the axis N1 -> N2), its
//! first element is the nucleus of decks/nucleus_compression.hsm, and free format
//! reads as fixed.

use hsm::deck::read_str;
use hsm::model::{BulkResponse, FluidShape, Model, NodeRef, Vec3};
use std::path::Path;

fn root(rel: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)).unwrap()
}

/// Two bodies 30 mm apart along z, the nucleus corners of the nucleus deck (11-14 on
/// body 1, 21-24 on body 2) and two plate centres 31 (body 1) and 41 (body 2).
fn base() -> String {
    let card = |f: &[&str]| {
        let mut s: String = f.iter().map(|x| format!("{x:>10}")).collect();
        s.truncate(s.trim_end().len());
        s + "\n"
    };
    let mut s = String::from(
        "*TITLE\nt\n*CONTROL\n       1.0\n*PRIMARY NODE\n\
         \x20        1        0.        0.        0.        1.    111111\n\
         \x20       1.        1.        1.\n\
         \x20        2        0.        0.      0.03        1.\n\
         \x20       1.        1.        1.\n*SECONDARY NODE\n",
    );
    for (k, (x, y)) in [
        ("-0.011", "-0.011"),
        ("0.011", "-0.011"),
        ("0.011", "0.011"),
        ("-0.011", "0.011"),
    ]
    .iter()
    .enumerate()
    {
        s += &card(&[&(11 + k).to_string(), "1", x, y, "0.01"]);
        s += &card(&[&(21 + k).to_string(), "2", x, y, "0.02"]);
    }
    s += &card(&["31", "1", "0.", "0.", "0.005"]);
    s += &card(&["41", "2", "0.", "0.", "0.025"]);
    s += "*CURVE\n";
    s += &card(&["5", "2", "1"]);
    s += &card(&["0.", "0.", "0.1", "1."]);
    s
}

/// The example block of the *HYDRODYNAMIC section, without its ruler.
fn docs_example() -> String {
    let docs = root("docs/deck-format.md");
    let at = docs.find("\n*HYDRODYNAMIC\n$").expect("no example");
    let block = &docs[at + 1..];
    block[..block.find("```").unwrap()].to_string()
}

fn read(groups: &str) -> Model {
    let l = read_str(&format!("{}{groups}", base()), "ok.hsm").unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    l.model
}

#[test]
fn docs_example_reads_to_the_nucleus_and_the_column_it_describes() {
    let m = read(&docs_example());
    let h = &m.elements.hydrodynamics;
    assert_eq!(h.len(), 2);
    // The nucleus: 22 mm square, 10 mm high, water, C = 1.5e5, V0 = A h.
    assert_eq!(h[0].id, 1);
    assert!(matches!(h[0].shape, FluidShape::Hexahedron { .. }));
    assert_eq!(
        h[0].response,
        BulkResponse::Linear {
            bulk_modulus: 2.2e9
        }
    );
    assert_eq!((h[0].viscosity, h[0].compression_only), (1.5e5, false));
    assert!((h[0].reference_volume / (0.022 * 0.022 * 0.01) - 1.0).abs() < 1e-12);
    // The column: curve 5 scaled by 1e6, compression only, its normal the axis z, V0
    // = A times the 20 mm between the plate centres.
    assert_eq!(
        h[1].response,
        BulkResponse::Tabulated {
            curve: 0,
            scale: 1e6
        }
    );
    assert!(h[1].compression_only);
    match h[1].shape {
        FluidShape::Cylinder {
            nodes,
            normals,
            area,
        } => {
            assert_eq!(nodes, [NodeRef::Secondary(8), NodeRef::Secondary(9)]);
            assert_eq!(normals, [Vec3::z(); 2]);
            assert_eq!(area, 4.8e-4);
        }
        _ => panic!("not a cylinder"),
    }
    assert!((h[1].reference_volume / (4.8e-4 * 0.02) - 1.0).abs() < 1e-12);
}

#[test]
fn docs_nucleus_is_the_nucleus_of_the_shipped_deck() {
    let deck = root("decks/nucleus_compression.hsm");
    let cards: Vec<&str> = deck.lines().collect();
    let example = docs_example();
    let first: Vec<&str> = example
        .lines()
        .filter(|l| !l.starts_with(['$', '*']))
        .take(2)
        .collect();
    for line in first {
        assert!(cards.contains(&line), "`{line}` is not in the nucleus deck");
    }
}

#[test]
fn free_format_equals_fixed_format() {
    let fixed = read(&docs_example());
    let free = read(
        "*HYDRODYNAMIC\n1,1,2.2E9,,1.5E5\n11,12,13,14,21,22,23,24\n\
         2,2,1E6,5,,1\n31,41,4.8E-4\n",
    );
    assert_eq!(fixed.elements, free.elements);
}
