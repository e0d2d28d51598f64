//! Valid decks read into a Model: values, defaults, scales, free length from
//! geometry, g-flag folding, free format equal to fixed format, shipped decks.

use approx::assert_relative_eq;
use hsm::deck::{read_file, read_str};
use hsm::model::*;
use std::path::{Path, PathBuf};

fn path(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn valid_text() -> String {
    std::fs::read_to_string(path("tests/decks/valid_full.hsm")).unwrap()
}

fn valid() -> Model {
    let l = read_str(&valid_text(), "valid_full.hsm").unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    l.model
}

#[test]
fn title_units_and_control_defaults() {
    let m = valid();
    assert_eq!(m.source, "valid_full.hsm");
    assert_eq!(m.title, "Every group once: two bodies, a ligament, a pulse");
    assert_eq!(
        m.units,
        Units {
            length: "mm".into(),
            mass: "kg".into(),
            time: "ms".into(),
            force: "kN".into()
        }
    );
    let s = &m.solution;
    assert_eq!(s.end_time, 200.0);
    assert_eq!(s.dt, None);
    assert_eq!(s.dt_fraction, 0.5);
    assert_eq!(s.print_interval, 10.0); // end / 20
    assert_eq!(s.output_interval, 0.2); // end / 1000
    assert_eq!(s.plot_interval, 4.0); // end / 50
    assert_eq!(s.gravity, Vec3::new(0.0, 0.0, -9.80665e-3));
    assert_eq!(s.g_unit, 9.80665e-3);
    assert_eq!(s.parallel_threshold, 16);
    assert_eq!(s.dt_tolerance, Solution::DT_TOLERANCE);
}

/// DTTOL, columns 61-70 of *CONTROL card 1: read, 0 allowed (stability alone), a value
/// outside [0, 1) is E113 at its value.
#[test]
fn control_dttol_is_read_and_checked() {
    let text = valid_text();
    let line = text
        .lines()
        .skip_while(|l| !l.starts_with("*CONTROL"))
        .find(|l| !l.starts_with('*') && !l.starts_with('$'))
        .unwrap();
    let with = |tol: &str| {
        let card = format!("{:<60}{tol:>10}", line);
        text.replacen(line, &card, 1)
    };
    let m = read_str(&with("1E-5"), "t.hsm").unwrap().model;
    assert_eq!(m.solution.dt_tolerance, 1e-5);
    let m = read_str(&with("0."), "t.hsm").unwrap().model;
    assert_eq!(m.solution.dt_tolerance, 0.0);
    let e = read_str(&with("1.5"), "t.hsm").unwrap_err();
    let d = &e.errors[0];
    // The caret under the value, right-justified in columns 61-70.
    assert_eq!(
        (d.id, d.column, d.field.as_str()),
        ("E113", 68, "DTTOL"),
        "{e}"
    );
}

#[test]
fn bodies_inertia_tensor_fixed_flags_and_velocity() {
    let m = valid();
    assert_eq!(m.bodies.len(), 2);
    let b0 = &m.bodies[0];
    assert_eq!(b0.id, 1);
    assert_eq!(b0.mass, 2.0);
    assert_eq!(b0.fixed, [false, true, true, true, true, true]);
    assert_eq!(b0.inertia, Mat3::identity());
    let b1 = &m.bodies[1];
    assert_eq!(b1.id, 10);
    assert_eq!(b1.position, Vec3::new(0.0, 0.0, 100.0));
    assert_eq!(b1.fixed, [false; 6]);
    // The deck's IXY IYZ IZX are the tensor's off-diagonal entries as written.
    let want = Mat3::new(22.0, -1.5, -0.25, -1.5, 25.0, 0.5, -0.25, 0.5, 16.0);
    assert_eq!(b1.inertia, want);
    assert_eq!(b1.velocity, Vec3::new(1.5, 0.0, 0.0));
    assert_eq!(b1.angular_velocity, Vec3::new(0.0, 0.2, 0.0));
    assert_eq!(b0.velocity, Vec3::zeros());
}

#[test]
fn secondary_nodes_curves_and_springs() {
    let m = valid();
    let s: Vec<(u32, usize, Vec3)> = m
        .secondary_nodes
        .iter()
        .map(|n| (n.id, n.body, n.position))
        .collect();
    assert_eq!(
        s,
        vec![
            (101, 0, Vec3::new(15.0, 0.0, 5.0)),
            (102, 1, Vec3::new(15.0, 0.0, 95.0)),
            (103, 1, Vec3::new(-15.0, 0.0, 95.0)),
        ]
    );
    assert_eq!(m.curves.len(), 2);
    assert_eq!(m.curves[0].id, 7);
    assert_eq!(m.curves[0].x, vec![0.0, 25.0, 50.0, 75.0, 100.0]);
    assert_eq!(m.curves[0].y, vec![0.0, 0.75, 1.0, 0.75, 0.0]);
    assert_eq!(m.curves[0].extrapolation, Extrapolation::Hold);
    assert_eq!(m.curves[1].extrapolation, Extrapolation::Linear);
    assert_eq!(m.curves[1].y, vec![0.0, 0.12, 1.5]);

    let a = &m.springs[0];
    assert_eq!(a.id, 1);
    assert_eq!(a.nodes, [NodeRef::Secondary(0), NodeRef::Secondary(1)]);
    assert_eq!(a.law, SpringLaw::Linear { stiffness: 50.0 });
    assert_eq!(a.damping, 0.02);
    assert_eq!(a.free_length, 90.0); // blank: the initial distance 5 -> 95
    assert_eq!(a.action, SpringAction::Both);
    assert_eq!(a.slack, 0.0);
    let b = &m.springs[1];
    assert_eq!(
        b.law,
        SpringLaw::Tabulated {
            curve: 1,
            scale: 2.0
        }
    );
    assert_eq!(b.action, SpringAction::TensionOnly);
    assert_eq!(b.free_length, 89.0);
    assert_eq!(b.slack, 0.5);
    assert_eq!(b.damping, 0.0);
}

#[test]
fn time_functions_fold_the_g_unit_and_keep_the_scales() {
    let m = valid();
    assert_eq!(m.prescribed.len(), 1);
    let p = &m.prescribed[0];
    assert_eq!((p.body, p.dof, p.kind), (0, 0, MotionKind::Acceleration));
    assert_eq!(p.function.curve, 0);
    assert_relative_eq!(
        p.function.value_scale,
        -15.0 * 9.80665e-3,
        max_relative = 1e-15
    );
    assert_eq!(p.function.time_scale, 1.0);
    assert_eq!(p.function.time_start, 10.0);
    let l = &m.loads[0];
    assert_eq!((l.node, l.dof), (NodeRef::Secondary(2), 2));
    assert_eq!(
        l.function,
        TimeFunction {
            curve: 0,
            value_scale: 0.1, // G blank: not scaled
            time_scale: 2.0,
            time_start: 0.0
        }
    );
}

#[test]
fn output_and_plot_requests() {
    let m = valid();
    assert_eq!(
        m.outputs,
        OutputRequests {
            bodies: Some(vec![1]),
            secondary_nodes: None,
            springs: Some(vec![1, 0]),
        }
    );
    assert_eq!(
        m.plots,
        vec![PlotRequest {
            channel: "B10.dx".into(),
            title: "Head x displacement, mm".into()
        }]
    );
}

#[test]
fn free_format_cards_equal_fixed_format_cards() {
    let fixed = valid();
    let swaps = [
        (
            "        10        0.        0.      100.       4.5",
            "10, 0., 0., 100., 4.5",
        ),
        (
            "      22.0      25.0      16.0      -1.5       0.5      -.25",
            "22.0,25.0,16.0,-1.5,0.5,-.25",
        ),
        ("      50.0                          0.02", "50.0, , ,0.02"),
        (
            "         8         3         1 force (kN) vs deflection (mm)",
            "8, 3, 1, force (kN) vs deflection (mm)",
        ),
        (
            "        0.        0.        1.      0.12        3.       1.5",
            "0,0,1,.12,3,1.5",
        ),
        (
            "         1         1         1         7      -15.     1.D+0       10.         1",
            "1,1,1,7,-15.,1.D+0,10.,1",
        ),
        (
            "        10       1.5                                      .2",
            "10,1.5,,,,.2",
        ),
        ("mm        kg        ms        kN", "mm, kg, ms, kN"),
        ("SPRING             2         1", "spring,2,1"),
    ];
    let mut text = valid_text();
    for (a, b) in swaps {
        assert!(text.contains(a), "{a}");
        text = text.replace(a, b);
    }
    let free = read_str(&text, "valid_full.hsm")
        .unwrap_or_else(|e| panic!("{e}"))
        .model;
    assert_eq!(free, fixed);
}

#[test]
fn mass_and_inertia_may_be_zero_only_when_constrained() {
    let deck = "*TITLE\nt\n*CONTROL\n       1.0\n*PRIMARY NODE\n         1        0.        0.        0.        0.    111111\n\n         2        0.        0.        1.        0.    000111\n\n*CURVE\n1,2\n0,1,1,1\n*PRESCRIBED MOTION\n2,1,1,1\n2,2,1,1\n2,3,1,1\n";
    // Blank inertia cards are still cards: a blank card is ignored, so the
    // continuation cards here are missing. Use explicit zero cards instead.
    assert!(read_str(deck, "z.hsm").is_err());
    let deck = deck
        .replace("    111111\n\n", "    111111\n0.\n")
        .replace("    000111\n\n", "    000111\n0.\n");
    let m = read_str(&deck, "z.hsm")
        .unwrap_or_else(|e| panic!("{e}"))
        .model;
    assert_eq!(m.bodies[1].mass, 0.0);
    assert_eq!(m.prescribed.len(), 3);
}

fn shipped(name: &str) -> Model {
    let l = read_file(&path(&format!("decks/{name}"))).unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{name}: {:?}", l.warnings);
    l.model
}

#[test]
fn dri_decks() {
    for (name, amp, npts) in [
        ("dri_step.hsm", 10.0, 2),
        ("dri_halfsine_10g_100ms.hsm", 10.0, 201),
        ("dri_halfsine_20g_50ms.hsm", 20.0, 201),
        ("dri_halfsine_15g_200ms.hsm", 15.0, 201),
    ] {
        let m = shipped(name);
        assert_eq!(
            (
                m.bodies.len(),
                m.springs.len(),
                m.curves.len(),
                m.prescribed.len()
            ),
            (2, 1, 1, 1),
            "{name}"
        );
        assert_eq!(m.bodies[1].fixed, [true, true, false, true, true, true]);
        assert_eq!(m.bodies[1].mass, 1.0);
        let s = &m.springs[0];
        assert_relative_eq!(s.free_length, 0.1);
        let omega: f64 = 52.9;
        assert_eq!(s.law, SpringLaw::Linear { stiffness: 2798.41 });
        assert_relative_eq!(2798.41, omega * omega, max_relative = 1e-12);
        assert_relative_eq!(s.damping, 2.0 * 0.224 * omega, max_relative = 1e-12);
        let p = &m.prescribed[0];
        assert_eq!((p.body, p.dof, p.kind), (0, 2, MotionKind::Acceleration));
        assert_relative_eq!(p.function.value_scale, amp * 9.80665, max_relative = 1e-15);
        assert_eq!(p.function.time_scale, 0.001);
        let c = &m.curves[0];
        assert_eq!(c.x.len(), npts);
        assert_eq!(c.y.iter().cloned().fold(0.0, f64::max), 1.0);
        assert_eq!(m.solution.end_time, 0.3);
        assert_eq!(m.solution.dt, Some(1e-5));
    }
}

#[test]
fn chain_decks_match_the_peer_problem() {
    for n in [8usize, 24] {
        let m = shipped(&format!("chain_n{n}.hsm"));
        assert_eq!(m.bodies.len(), n + 1);
        assert_eq!(m.secondary_nodes.len(), 6 * n);
        assert_eq!(m.springs.len(), 6 * n);
        assert_eq!(m.curves[0].x.len(), 10001);
        assert_eq!(m.solution.end_time, 0.25);
        assert_eq!(m.solution.dt, Some(1e-5));
        assert_eq!(m.solution.output_interval, 5e-4);
        assert_eq!(m.bodies[0].fixed, [false, true, true, true, true, true]);
        let head = &m.bodies[n];
        assert_eq!(head.mass, 4.5);
        assert_eq!(
            head.inertia,
            Mat3::from_diagonal(&Vec3::new(0.022, 0.025, 0.016))
        );
        assert_eq!(head.position, Vec3::new(0.0, 0.0, 0.02 * n as f64));
        for b in &m.bodies[1..n] {
            assert_eq!((b.mass, b.inertia[(2, 2)]), (0.2, 3e-4));
        }
        for s in &m.springs {
            assert_relative_eq!(s.free_length, 0.018027756377319945, max_relative = 1e-14);
            assert_eq!(s.law, SpringLaw::Linear { stiffness: 2e5 });
            assert_eq!(s.damping, 10.0);
            assert_ne!(m.body_of(s.nodes[0]), m.body_of(s.nodes[1]));
        }
        // Leg 0 of pair 0: base point at 0 deg -> body-1 point at 60 deg.
        let p0 = m.initial_position(m.springs[0].nodes[0]);
        let p1 = m.initial_position(m.springs[0].nodes[1]);
        assert_eq!((p0.x, p0.y, p0.z), (0.015, 0.0, 0.005));
        assert_relative_eq!(p1.x, 0.0075);
        assert!(p1.y > 0.0);
        // Bit-exact mirror symmetry about the x-z plane.
        for a in &m.secondary_nodes {
            let mirror = m.secondary_nodes.iter().any(|b| {
                b.body == a.body
                    && b.position.x.to_bits() == a.position.x.to_bits()
                    && b.position.y.to_bits() == (-a.position.y).to_bits()
                    && b.position.z.to_bits() == a.position.z.to_bits()
            });
            assert!(mirror || a.position.y == 0.0, "node {} has no mirror", a.id);
        }
        let p = &m.prescribed[0];
        assert_eq!((p.body, p.dof), (0, 0));
        assert_relative_eq!(
            p.function.value_scale,
            -15.0 * 9.80665,
            max_relative = 1e-15
        );
        assert_eq!(p.function.time_scale, 0.001);
        let c = &m.curves[0];
        assert_eq!(
            (c.x[5000], c.y[5000], c.x[10000], c.y[10000]),
            (50.0, 1.0, 100.0, 0.0)
        );
        assert_eq!(m.outputs.bodies, Some(vec![0, n]));
        assert_eq!(m.outputs.springs, Some(vec![0]));
        assert_eq!(m.outputs.secondary_nodes, Some(vec![]));
    }
}

#[test]
fn chain_generator_reproduces_the_committed_decks() {
    let Ok(out) = std::process::Command::new("python3")
        .arg(path("tools/gen_chain_deck.py"))
        .arg("8")
        .output()
    else {
        eprintln!("python3 not available: generator not checked");
        return;
    };
    assert!(out.status.success());
    let committed = std::fs::read(path("decks/chain_n8.hsm")).unwrap();
    assert!(
        out.stdout == committed,
        "tools/gen_chain_deck.py 8 differs from decks/chain_n8.hsm"
    );
}

#[test]
fn worked_deck_of_the_docs_reads_and_equals_the_shipped_step_deck() {
    let doc = std::fs::read_to_string(path("docs/deck-format.md")).unwrap();
    let start = doc.find("## Worked deck").unwrap();
    let block = &doc[start..];
    let a = block.find("```\n").unwrap() + 4;
    let b = a + block[a..].find("```").unwrap();
    let mut worked = read_str(&block[a..b], "worked.hsm")
        .unwrap_or_else(|e| panic!("{e}"))
        .model;
    let step = shipped("dri_step.hsm");
    worked.source = step.source.clone();
    assert_eq!(worked, step);
    assert_relative_eq!(
        worked.prescribed[0].function.value_scale,
        98.0665,
        max_relative = 1e-15
    );
}

const MINI: &str = "*TITLE\nmini, with a comma\n*CONTROL\n       1.0\n*PRIMARY NODE\n         1        0.        0.        0.        1.\n        1.        1.        1.\n";

#[test]
fn commas_in_text_fields_do_not_make_free_format() {
    let deck = format!(
        "{MINI}*CURVE\n         1         2         1 force, N vs mm\n        0.        0.        1.        1.\n*curve\n2, 2, 0, a, b, c\n0,0\n1,1\n*LOAD\n1,1,1\n1,2,2\n"
    );
    let m = read_str(&deck, "c.hsm")
        .unwrap_or_else(|e| panic!("{e}"))
        .model;
    assert_eq!(m.title, "mini, with a comma");
    assert_eq!(m.curves[0].extrapolation, Extrapolation::Linear);
    assert_eq!((m.curves[1].id, m.curves[1].x.clone()), (2, vec![0.0, 1.0]));
    assert_eq!(m.loads.len(), 2);
}

#[test]
fn crlf_blank_cards_and_comments_are_ignored() {
    let deck = format!("$ comment\r\n\r\n{}", MINI.replace('\n', "\r\n\r\n"));
    let m = read_str(&deck, "crlf.hsm")
        .unwrap_or_else(|e| panic!("{e}"))
        .model;
    assert_eq!(m.title, "mini, with a comma");
    assert_eq!(m.bodies[0].inertia, Mat3::identity());
}

#[test]
fn io_path_is_the_model_source() {
    let m = shipped("dri_step.hsm");
    assert!(m.source.ends_with("decks/dri_step.hsm"), "{}", m.source);
}
