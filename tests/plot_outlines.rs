//! Bone outline files: the format of docs/plotting.md read with its includes, scale and
//! offsets, faults located by file and line, the file found next to the deck that the
//! plot file names, and the shipped head and vertebra sketches attached to the bodies of
//! decks/nbdl_neck_1635.hsm, placed where the deck's anatomy says.

use hsm::model::Vec3;
use hsm::plot::PlotError;
use hsm::plot::outline::{Outlines, find_for};
use std::path::{Path, PathBuf};

fn temp(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("hsm-outlines-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("bones")).unwrap();
    d
}

fn decks() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("decks")
}

#[test]
fn includes_scale_and_offsets_are_applied() {
    let d = temp("format");
    std::fs::write(
        d.join("bones/square.outline"),
        "hsm-outlines 1\n$ a 10 mm square\nscale 0.001\nshape square\nline\n0 0 0\n10 0 0\n10 0 10\n",
    )
    .unwrap();
    std::fs::write(
        d.join("run.outlines"),
        "# comment\n\nhsm-outlines 1\ninclude bones/square.outline\nbody 7 square\nbody 8 square 1 2 3\n",
    )
    .unwrap();
    let o = Outlines::read(&d.join("run.outlines")).unwrap();
    assert_eq!(o.shapes.len(), 1);
    assert_eq!(
        o.of_body(7),
        vec![vec![
            Vec3::zeros(),
            Vec3::new(0.01, 0.0, 0.0),
            Vec3::new(0.01, 0.0, 0.01)
        ]]
    );
    // The offset is in the file's own units: no scale in the including file.
    assert_eq!(o.of_body(8)[0][1], Vec3::new(1.01, 2.0, 3.0));
    assert!(o.of_body(9).is_empty());
}

fn fault(text: &str) -> (usize, String) {
    let d = temp("fault");
    let p = d.join("bad.outlines");
    std::fs::write(&p, text).unwrap();
    match Outlines::read(&p).unwrap_err() {
        e @ PlotError::Format { .. } => {
            let msg = e.to_string();
            assert!(msg.contains("bad.outlines:"), "{msg}");
            (e.line().unwrap(), msg)
        }
        e => panic!("expected a format error, got {e}"),
    }
}

#[test]
fn faults_name_the_line_and_what_was_expected() {
    let (l, m) = fault("shape x\n");
    assert_eq!(l, 1);
    assert!(m.contains("expected 'hsm-outlines 1'"), "{m}");
    let (l, m) = fault("hsm-outlines 1\nshape x\nline\n0 0\n");
    assert_eq!(l, 4);
    assert!(m.contains("expected a point 'x y z'"), "{m}");
    let (l, m) = fault("hsm-outlines 1\nshape x\n0 0 0\n");
    assert_eq!(l, 3);
    assert!(m.contains("expected 'line' first"), "{m}");
    let (l, m) = fault("hsm-outlines 1\nbody 3 skull\n");
    assert_eq!(l, 2);
    assert!(m.contains("shape skull is not defined above"), "{m}");
    let (l, m) = fault("hsm-outlines 1\nscale -1\n");
    assert_eq!(l, 2);
    assert!(m.contains("positive number"), "{m}");
    let e = Outlines::read(Path::new("/nonexistent/x.outlines")).unwrap_err();
    assert!(
        e.to_string().starts_with("/nonexistent/x.outlines: "),
        "{e}"
    );
}

#[test]
fn the_outline_file_is_found_next_to_the_deck() {
    let d = temp("find");
    std::fs::create_dir_all(d.join("decks")).unwrap();
    std::fs::create_dir_all(d.join("decks/run.out")).unwrap();
    std::fs::write(d.join("decks/run.outlines"), "hsm-outlines 1\n").unwrap();
    let plot = d.join("decks/run.out/run.hsp");
    // The deck path as the run saw it, relative to a working directory that is the
    // plot file's folder's parent's parent here: found by walking up from the plot file.
    assert_eq!(
        find_for(&plot, "decks/run.hsm"),
        Some(d.join("decks/run.outlines"))
    );
    let abs = d.join("decks/run.hsm");
    assert_eq!(
        find_for(&plot, abs.to_str().unwrap()),
        Some(d.join("decks/run.outlines"))
    );
    assert_eq!(find_for(&plot, "decks/other.hsm"), None);
}

#[test]
fn the_shipped_neck_outlines_carry_a_head_and_eight_vertebrae() {
    let o = Outlines::read(&decks().join("nbdl_neck_1635.outlines")).unwrap();
    let names: Vec<&str> = o.shapes.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["head", "cervical_vertebra"]);
    let mut bodies: Vec<u32> = o.attachments.iter().map(|a| a.body).collect();
    bodies.sort();
    assert_eq!(bodies, [1, 2, 3, 4, 5, 6, 7, 8, 10]);
    // Head (origin at its CG, 10 mm anterior and 45 mm superior of the condyles):
    // 0.195 m long, 0.15 m wide, vertex to menton 0.225 m within 10 %.
    let head: Vec<Vec3> = o.of_body(10).into_iter().flatten().collect();
    let span = |k: usize| {
        let (lo, hi) = head
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p[k]), b.max(p[k]))
            });
        hi - lo
    };
    let (lx, ly, lz) = (span(0), span(1), span(2));
    println!("head outline spans x {lx:.3}, y {ly:.3}, z {lz:.3} m");
    assert!((lx - 0.215).abs() < 0.025, "length with the nose {lx}");
    assert!((ly - 0.152).abs() < 0.015, "breadth {ly}");
    assert!((lz - 0.225).abs() < 0.0225, "height {lz}");
    // The skull's base reaches the condyles: a point within 5 mm of CG - (0.01, 0, 0.045).
    let condyles = Vec3::new(-0.01, 0.0, -0.045);
    assert!(head.iter().any(|p| (p - condyles).norm() < 0.005));
    // A vertebra is no higher than the 17 mm between the deck's vertebral centres
    // (it must not overlap the next one), and its spinous process is behind the body.
    let v: Vec<Vec3> = o.of_body(4).into_iter().flatten().collect();
    let zmax = v.iter().map(|p| p.z).fold(f64::NEG_INFINITY, f64::max);
    let zmin = v.iter().map(|p| p.z).fold(f64::INFINITY, f64::min);
    let xmin = v.iter().map(|p| p.x).fold(0.0, f64::min);
    assert!(zmax - zmin < 0.017, "vertebra height {}", zmax - zmin);
    assert!((xmin + 0.040).abs() < 1e-12, "spinous process tip {xmin}");
}

/// Issue 17: a run started in decks/ records its deck as `nbdl.hsm`; plotted from
/// elsewhere, with the results written beside the deck (`-o` into a sibling folder),
/// the outline file is found by the deck's name in the plot file's parent folders,
/// and the search says whether the deck itself was found.
#[test]
fn the_outline_file_is_found_by_the_decks_name_beside_the_results() {
    let root = std::env::temp_dir().join(format!("hsm-outline-search-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(root.join("decks/results/run1")).unwrap();
    std::fs::write(root.join("decks/neck.hsm"), "*TITLE\nx\n").unwrap();
    std::fs::write(root.join("decks/neck.outlines"), "hsm-outlines 1\n").unwrap();
    let hsp = root.join("decks/results/run1/neck.hsp");
    // The source as the run saw it: relative to a working directory that is not here.
    let found = hsm::plot::outline::search(&hsp, "elsewhere/neck.hsm");
    assert_eq!(found.found, Some(root.join("decks/neck.outlines")));
    assert!(found.deck_found);
    let lost = hsm::plot::outline::search(&root.join("x.hsp"), "elsewhere/neck.hsm");
    assert_eq!(lost.found, None);
    assert!(!lost.deck_found);
    let _ = std::fs::remove_dir_all(&root);
}
