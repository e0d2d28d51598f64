//! *SURFACE read into `Model::elements` (surfaces and contact pairs): the shipped
//! decks/head_on_headrest.hsm against the values its cards state, the defaults of blank
//! fields (SCALE 1, C 0, MU 0, VS 1e-3, SIDE 0) and a curve law in free format with
//! commas, and several surface errors reported together.

use hsm::deck::{read_file, read_str};
use hsm::model::*;
use std::path::Path;

const BASE: &str = "*TITLE
surface deck
*CONTROL
       1.0
*PRIMARY NODE
         1        0.        0.        0.        1.    111111
        1.        1.        1.
         2        0.        0.        1.        1.
        1.        1.        1.
*SECONDARY NODE
        11         1        1.        0.        0.
        12         1        0.        1.        0.
*CURVE
         7         3         0 force against penetration
        0.        0.      0.01      100.      0.02      400.
";

#[test]
fn head_on_headrest_deck_reads_its_surface_and_pairs() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/head_on_headrest.hsm");
    let l = read_file(&path).unwrap();
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    let e = &l.model.elements;
    assert_eq!(e.surfaces.len(), 1);
    let s = &e.surfaces[0];
    assert_eq!(
        (s.id, s.shape, s.reversed),
        (1, PatchShape::Quadrilateral, false)
    );
    let ids: Vec<u32> = s.patch.iter().map(|&n| l.model.node_id(n)).collect();
    assert_eq!(ids, [11, 12, 13, 14]);
    assert_eq!(s.law, PenetrationLaw::Linear { stiffness: 2.0e4 });
    assert_eq!((s.damping, s.friction, s.stick_velocity), (90.0, 0.3, 0.01));
    let pairs: Vec<(u32, usize, u32)> = e
        .contacts
        .iter()
        .map(|c| (c.id, c.surface, l.model.node_id(c.node)))
        .collect();
    assert_eq!(pairs, [(1, 0, 21), (2, 0, 22)]);
}

#[test]
fn blank_fields_take_their_defaults_and_a_curve_law_reads_in_free_format() {
    let deck = format!("{BASE}*SURFACE\n5,2,1,11,12,,1\n,7\n3,2\n");
    let l = read_str(&deck, "ok.hsm").unwrap_or_else(|e| panic!("{e}"));
    let s = &l.model.elements.surfaces[0];
    assert_eq!((s.id, s.shape, s.reversed), (5, PatchShape::Triangle, true));
    assert_eq!(
        s.law,
        PenetrationLaw::Tabulated {
            curve: 0,
            scale: 1.0
        }
    );
    assert_eq!(
        (s.damping, s.friction, s.stick_velocity),
        (0.0, 0.0, DEFAULT_STICK_VELOCITY)
    );
    let c = l.model.elements.contacts[0];
    assert_eq!((c.id, c.surface, l.model.node_id(c.node)), (3, 0, 2));
}

#[test]
fn surface_errors_are_all_reported() {
    // N4 on a triangle, then a second surface on two bodies with both K and LCID, and
    // a contact id used twice.
    let deck =
        format!("{BASE}*SURFACE\n1,2,1,11,12,2\n1000.\n1,2\n*SURFACE\n2,2,1,11,2\n1000.,7\n1,2\n");
    let e = read_str(&deck, "x.hsm").unwrap_err();
    let ids: Vec<&str> = e.errors.iter().map(|d| d.id).collect();
    assert_eq!(ids, ["E250", "E251", "E255", "E220"], "{e}");
}
