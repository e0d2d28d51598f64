//! The element card groups (*FRAME, *BEAM, *SPRING6, *DISC, *SOLID3, *MUSCLE) read into
//! `Model::elements`. Each shipped element deck (decks/*.hsm) is read and the model it
//! gives is checked against the numbers its header states: counts, values as written
//! (FORTRAN exponent forms converted), free lengths resolved from the geometry of t = 0
//! (3-4-5 triangles, so the exact length is known), frames as orthonormal right-handed
//! matrices against their closed form, and the closed-form responses the headers quote
//! (cantilever P L^3 / 3EI, three-parameter creep, Enderle isometric tension) computed
//! from the values read. Then every element diagnostic, located to line, column and
//! field, in each family it applies to, and all of them reported together.

use hsm::deck::{Diagnostic, read_file, read_str};
use hsm::model::*;
use nalgebra::Matrix6;
use std::path::{Path, PathBuf};

fn path(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn shipped(name: &str) -> Model {
    let l = read_file(&path(&format!("decks/{name}"))).unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{name}: {:?}", l.warnings);
    l.model
}

/// Columns of `r` orthonormal and right-handed, to round-off.
fn assert_rotation(r: &Mat3) {
    let e = (r.transpose() * r - Mat3::identity()).abs().max();
    assert!(e < 1e-15, "R^T R - I = {e:e}");
    assert!(
        (r.determinant() - 1.0).abs() < 1e-15,
        "det {}",
        r.determinant()
    );
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(f64::MIN_POSITIVE)
}

/// Cantilever of decks/beam_cantilever.hsm: five beams of a 10 mm square aluminium bar,
/// E = 70 GPa; static tip deflection P L^3 / (3 E IZ) = 7.143E-3 m for P = 10 N.
#[test]
fn beam_cantilever_deck_is_five_beams_of_the_square_bar() {
    let m = shipped("beam_cantilever.hsm");
    let e = &m.elements;
    assert_eq!(
        (
            m.bodies.len(),
            e.beams.len(),
            e.coupled_springs.len(),
            e.discs.len(),
            e.viscoelastic_links.len(),
            e.muscles.len()
        ),
        (6, 5, 0, 0, 0, 0)
    );
    let section = BeamSection {
        e: 7.0e10,
        g: 2.6e10,
        area: 1.0e-4,
        iy: 8.333e-10,
        iz: 8.333e-10,
        j: 1.406e-9,
        shear_area_z: 8.333e-5,
        shear_area_y: 8.333e-5,
    };
    for (k, b) in e.beams.iter().enumerate() {
        assert_eq!(b.id, k as u32 + 1);
        assert_eq!(b.nodes, [NodeRef::Primary(k), NodeRef::Primary(k + 1)]);
        assert_eq!(b.section, section);
        assert_eq!(b.damping, 1.0e-5);
    }
    // Beam 1 points its section at node 100, 0.1 m above the clamp; the others use V.
    assert_eq!(
        e.beams[0].orientation,
        SectionOrientation::Node(NodeRef::Secondary(0))
    );
    assert_eq!(m.secondary_nodes[0].position, Vec3::new(0.0, 0.0, 0.1));
    for b in &e.beams[1..] {
        assert_eq!(b.orientation, SectionOrientation::Vector(Vec3::z()));
    }
    // The bar's length from the geometry and the deflection the header quotes.
    let length: f64 = e
        .beams
        .iter()
        .map(|b| (m.initial_position(b.nodes[1]) - m.initial_position(b.nodes[0])).norm())
        .sum();
    assert!(close(length, 0.5, 1e-15), "{length}");
    let p = -m.loads[0].function.value_scale;
    let deflection = p * length.powi(3) / (3.0 * section.e * section.iz);
    assert!(close(deflection, 7.143e-3, 1e-4), "{deflection}");
    assert_eq!(m.loads[0].node, NodeRef::Primary(5));
}

/// Bushing of decks/spring6_bushing.hsm: frame 1 from x = (4, 0, -3), V = (0, 1, 0) is
/// the rotation with columns (0.8, 0, -0.6), (0, 1, 0), (0.6, 0, 0.8); K has the 21
/// coefficients written, symmetric, positive definite; C = 1E-3 s times K.
#[test]
fn spring6_bushing_deck_frame_is_the_3_4_5_rotation_and_k_is_symmetric() {
    let m = shipped("spring6_bushing.hsm");
    assert_eq!(m.elements.len(), 1);
    let s = &m.elements.coupled_springs[0];
    assert_eq!(s.id, 1);
    assert_eq!(s.nodes, [NodeRef::Secondary(0), NodeRef::Secondary(1)]);
    assert_eq!((m.body_of(s.nodes[0]), m.body_of(s.nodes[1])), (0, 1));
    assert_rotation(&s.frame);
    let want = Mat3::new(0.8, 0.0, 0.6, 0.0, 1.0, 0.0, -0.6, 0.0, 0.8);
    assert!((s.frame - want).abs().max() < 1e-16, "{}", s.frame);
    let mut k = Matrix6::zeros();
    for (i, v) in [2.0e5, 2.0e5, 5.0e5, 40.0, 40.0, 20.0]
        .into_iter()
        .enumerate()
    {
        k[(i, i)] = v;
    }
    k[(0, 4)] = -1500.0;
    k[(4, 0)] = -1500.0;
    k[(1, 3)] = 1500.0;
    k[(3, 1)] = 1500.0;
    assert_eq!(s.stiffness, k);
    assert_eq!(s.stiffness, s.stiffness.transpose());
    assert!(
        (s.damping - k * 1e-3).abs().max() <= 1e-16 * 5e5,
        "{}",
        s.damping
    );
    // Eigenvalues: the two coupled blocks [[2E5, -+1500], [-+1500, 40]] twice each,
    // the axial 5E5 and the torsion 20: all positive.
    let (a, b, d) = (2.0e5_f64, 1500.0_f64, 40.0_f64);
    let r = (((a - d) / 2.0).powi(2) + b * b).sqrt();
    let (lo, hi) = ((a + d) / 2.0 - r, (a + d) / 2.0 + r);
    let mut want = [20.0, lo, lo, hi, hi, 5.0e5];
    want.sort_by(f64::total_cmp);
    let mut eig: Vec<f64> = s
        .stiffness
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .copied()
        .collect();
    eig.sort_by(f64::total_cmp);
    for (e, w) in eig.iter().zip(want) {
        assert!(close(*e, w, 1e-9), "{eig:?} vs {want:?}");
    }
    assert!(lo > 0.0, "{lo}");
}

/// Motion segment of decks/disc_motion_segment.hsm: the nine motions of seed 000 on the
/// six degrees of freedom, values as written (6.0D4 and 2.0+6 are FORTRAN forms), the
/// symmetric ones with blank A- B-, the axial law from curve 2, global axes.
#[test]
fn disc_motion_segment_deck_maps_the_nine_motions_onto_six_dofs() {
    let m = shipped("disc_motion_segment.hsm");
    assert_eq!(m.elements.len(), 1);
    let d = &m.elements.discs[0];
    assert_eq!(d.id, 45);
    assert_eq!(d.nodes, [NodeRef::Secondary(0), NodeRef::Secondary(1)]);
    assert_eq!((m.body_of(d.nodes[0]), m.body_of(d.nodes[1])), (0, 1));
    assert_eq!(d.frame, Mat3::identity());
    let fit = |p: [f64; 2], n: [f64; 2]| DiscResponse::Fit {
        positive: p,
        negative: n,
    };
    let want = [
        (fit([6.0e4, 2.0e6], [4.0e4, 1.0e6]), 50.0),
        (fit([5.0e4, 1.5e6], [5.0e4, 1.5e6]), 40.0),
        (
            DiscResponse::Tabulated {
                curve: 1,
                scale: 1.0,
            },
            300.0,
        ),
        (fit([0.6, 8.0], [0.6, 8.0]), 0.01),
        (fit([0.5, 6.0], [0.9, 12.0]), 0.01),
        (fit([0.4, 3.0], [0.4, 3.0]), 0.008),
    ];
    for (k, (response, damping)) in want.into_iter().enumerate() {
        assert_eq!(
            d.dofs[k],
            DiscDof { response, damping },
            "{}",
            DISC_DOF_NAMES[k]
        );
    }
    assert_eq!(m.curves[1].id, 2);
    assert_eq!(m.curves[1].extrapolation, Extrapolation::Linear);
    // The flexion moment is about global y, the disc's flexion axis.
    assert_eq!((m.loads[0].dof, m.loads[0].function.value_scale), (4, 1.5));
}

/// Ligament of decks/ligament_creep.hsm: L0 blank resolves to the 3-4-5 length 0.02 m;
/// the 50 N load lies along the ligament; creep F/K2 + F/K1 (1 - exp(-K1 t / C)) reaches
/// the 3.5E-3 m the header quotes by t = 0.1 s (to 0.1 %).
#[test]
fn ligament_creep_deck_resolves_the_free_length_from_the_geometry() {
    let m = shipped("ligament_creep.hsm");
    assert_eq!(m.elements.len(), 1);
    let l = &m.elements.viscoelastic_links[0];
    assert_eq!(
        (l.id, l.nodes, l.k1, l.k2, l.c, l.tension_only),
        (
            1,
            [NodeRef::Primary(0), NodeRef::Primary(1)],
            2.0e4,
            5.0e4,
            300.0,
            true
        )
    );
    assert!(close(l.free_length, 0.02, 1e-15), "{}", l.free_length);
    let load = Vec3::new(
        m.loads[0].function.value_scale,
        m.loads[1].function.value_scale,
        0.0,
    );
    let axis = m.bodies[1].position - m.bodies[0].position;
    assert!(load.cross(&axis).norm() < 1e-15 * load.norm() * axis.norm());
    let f = load.norm();
    assert!(close(f, 50.0, 1e-15));
    let t = m.solution.end_time;
    let creep = f / l.k2 + f / l.k1 * (1.0 - (-l.k1 * t / l.c).exp());
    assert!(close(creep, 3.5e-3, 1e-3), "{creep}");
}

/// Muscle of decks/muscle_isometric.hsm: rest length 0.04 m from the geometry; a 5 N
/// step of active tension; Enderle's isometric tension (tests/linear_muscle.rs) starts
/// at F B2 / (B1 + B2) = 1 N and ends at F KSE / (KSE + KLT) = 3.981 N, tau = 15.92 ms.
#[test]
fn muscle_isometric_deck_gives_the_rest_length_and_the_active_step() {
    let m = shipped("muscle_isometric.hsm");
    assert_eq!(m.elements.len(), 1);
    let mu = &m.elements.muscles[0];
    assert_eq!(mu.id, 1);
    assert_eq!(mu.nodes, [NodeRef::Secondary(0), NodeRef::Secondary(1)]);
    assert!(close(mu.free_length, 0.04, 1e-15), "{}", mu.free_length);
    assert_eq!((mu.k_se, mu.k_lt, mu.b1, mu.b2), (125.0, 32.0, 2.0, 0.5));
    assert_eq!(
        mu.active,
        Some(TimeFunction {
            curve: 0,
            value_scale: 5.0,
            time_scale: 1.0,
            time_start: 0.0
        })
    );
    let f = mu.active.unwrap().value_scale;
    let tau = (mu.b1 + mu.b2) / (mu.k_se + mu.k_lt);
    assert!(close(tau, 15.92e-3, 3e-4), "{tau}");
    assert!(close(f * mu.b2 / (mu.b1 + mu.b2), 1.0, 1e-15));
    assert!(close(f * mu.k_se / (mu.k_se + mu.k_lt), 3.981, 1e-4));
    assert!(m.bodies.iter().all(|b| b.fixed == [true; 6]));
}

/// The worked example of each element group in docs/deck-format.md is cut from the
/// shipped deck it names: every card of the example is a card of that deck.
#[test]
fn docs_examples_are_cards_of_the_shipped_decks() {
    let docs = std::fs::read_to_string(path("docs/deck-format.md")).unwrap();
    for (group, deck) in [
        ("*FRAME", "spring6_bushing"),
        ("*BEAM", "beam_cantilever"),
        ("*SPRING6", "spring6_bushing"),
        ("*DISC", "disc_motion_segment"),
        ("*SOLID3", "ligament_creep"),
        ("*MUSCLE", "muscle_isometric"),
    ] {
        let text = std::fs::read_to_string(path(&format!("decks/{deck}.hsm"))).unwrap();
        let cards: Vec<&str> = text.lines().collect();
        let at = docs
            .find(&format!("\n{group}\n$"))
            .unwrap_or_else(|| panic!("no example of {group}"));
        let block = &docs[at + 1..];
        let block = &block[..block.find("```").unwrap()];
        let mut n = 0;
        for line in block.lines().filter(|l| !l.starts_with(['$', '*'])) {
            assert!(
                cards.contains(&line),
                "{group}: `{line}` is not in {deck}.hsm"
            );
            n += 1;
        }
        assert!(n > 0, "{group}: empty example");
    }
}

#[test]
fn hsm_check_names_the_element_counts() {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_hsm"))
        .arg("check")
        .arg(path("decks/beam_cantilever.hsm"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.trim_end().ends_with("1 curve, 5 beams"), "{text}");
}

/// Two bodies 1 m apart along z, each with a secondary node; lines 1-12.
const BASE: &str = "*TITLE
t
*CONTROL
       1.0
*PRIMARY NODE
         1        0.        0.        0.        1.    111111
        1.        1.        1.
         2        0.        0.        1.        1.
        1.        1.        1.
*SECONDARY NODE
         3         1        0.        0.       0.5
         4         2        1.        0.        1.
";

fn model(groups: &str) -> Model {
    let l = read_str(&format!("{BASE}{groups}"), "ok.hsm").unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    l.model
}

fn errors(groups: &str) -> Vec<Diagnostic> {
    read_str(&format!("{BASE}{groups}"), "x.hsm")
        .expect_err("an error")
        .errors
}

/// The one error of a deck as (id, line, column, field).
fn only(groups: &str) -> (&'static str, usize, usize, String) {
    let e = errors(groups);
    assert_eq!(e.len(), 1, "{e:#?}");
    (e[0].id, e[0].line, e[0].column, e[0].field.clone())
}

fn only_message(groups: &str) -> String {
    let e = errors(groups);
    assert_eq!(e.len(), 1, "{e:#?}");
    e[0].message.clone()
}

const SECTION: &str = "    7.0E10    2.6E10    1.0E-4    1.0E-9    1.0E-9    2.0E-9\n";
const ZERO: &str = "        0.\n";

/// A coupled spring from node `n1` to `n2` with diagonal stiffness `k` and no damping.
fn spring6(n1: u32, n2: u32, k: f64) -> String {
    let d = format!("{k:10.1}");
    format!(
        "*SPRING6\n{:>10}{n1:>10}{n2:>10}\n{d}{z}{z}{z}{z}{z}{d}\n{z}{z}{z}{d}{z}{z}{z}{d}\n{z}{z}{d}{z}{d}\n{ZERO}{ZERO}{ZERO}",
        1,
        z = "        0."
    )
}

#[test]
fn frames_from_any_two_vectors_are_orthonormal_with_x_along_x_and_y_towards_v() {
    let cases = [
        ([1.0, 2.0, 3.0], [-2.0, 0.5, 1.0]),
        ([0.0, 0.0, -7.0], [1.0, 1.0, 0.0]),
        ([1e-3, 0.0, 0.0], [1e3, 1e3, 0.0]),
        ([3.0, -1.0, 0.25], [3.0, -1.0, 0.5]),
    ];
    let mut cards = String::from("*FRAME\n");
    for (k, (x, v)) in cases.iter().enumerate() {
        cards += &format!(
            "{}, {}, {}, {}, {}, {}, {}\n",
            k + 1,
            x[0],
            x[1],
            x[2],
            v[0],
            v[1],
            v[2]
        );
    }
    for k in 0..cases.len() {
        cards += &format!(
            "*SPRING6\n{},3,4,{}\n1.,,,,,,1.\n,,,1.,,,,1.\n,,1.,,1.\n{ZERO}{ZERO}{ZERO}",
            k + 1,
            k + 1
        );
    }
    let m = model(&cards);
    for ((x, v), s) in cases.iter().zip(&m.elements.coupled_springs) {
        let (x, v) = (Vec3::from(*x), Vec3::from(*v));
        let r = s.frame;
        assert_rotation(&r);
        assert!((r.column(0) - x.normalize()).norm() < 1e-15);
        // y is in the plane of x and v, on v's side: v = a x + b y with b > 0.
        assert!(r.column(2).dot(&v).abs() < 1e-15 * v.norm());
        assert!(r.column(1).dot(&v) > 0.0);
    }
}

#[test]
fn several_discs_under_one_header_each_with_its_own_dofs() {
    let rz = format!("{:<10}{:>10}{:>10}{:>10}", "RZ", "0.5", "", "0.7");
    let m = model(&format!(
        "*DISC\n         1         3         4\nflexion, 1.0, 2.0\n         2         4         3\n{rz}\n"
    ));
    let d = &m.elements.discs;
    assert_eq!(d.len(), 2);
    let fit = |p: [f64; 2], n: [f64; 2]| DiscResponse::Fit {
        positive: p,
        negative: n,
    };
    assert_eq!(d[0].dofs[4].response, fit([1.0, 2.0], [1.0, 2.0]));
    // A- given, B- blank: the negative side is [A-, 0], not the positive side.
    assert_eq!(d[1].dofs[5].response, fit([0.5, 0.0], [0.7, 0.0]));
    for (disc, given) in [(&d[0], 4), (&d[1], 5)] {
        for k in (0..6).filter(|&k| k != given) {
            assert_eq!(disc.dofs[k], DiscDof::default(), "free dof {k}");
        }
    }
    assert_eq!(d[1].nodes, [NodeRef::Secondary(1), NodeRef::Secondary(0)]);
}

#[test]
fn a_dof_given_by_number_opens_a_disc_and_is_an_error_not_a_silent_read() {
    // "5" in the DOF field starts a new disc whose N1 would be the real 0.5: E102.
    let e = errors("*DISC\n         1         3         4\n         5       0.5       6.0\n");
    let got: Vec<_> = e.iter().map(|d| (d.id, d.line, d.field.as_str())).collect();
    assert!(got.contains(&("E102", 15, "N1")), "{got:?}");
}

#[test]
fn element_cards_in_free_format_equal_fixed_format() {
    let fixed = model(&format!(
        "*BEAM
         7         3         4                  0.        1.        0.     1.E-5
{SECTION}*SOLID3
         1         3         4     2.0E4     5.0E4      300.      0.75         1
*MUSCLE
         1         3         4
      125.       32.        2.       0.5
*FRAME
         1        1.        1.        0.        0.        0.        1.
*DISC
         1         3         4         1
FLEXION          0.5       6.0       0.9      12.0                          0.01
"
    ));
    let free = model(
        "*BEAM
7,3,4,,0.,1.,0.,1.E-5
7.0E10,2.6E10,1.0E-4,1.0E-9,1.0E-9,2.0E-9
*SOLID3
1, 3, 4, 2.0E4, 5.0E4, 300., 0.75, 1
*MUSCLE
1,3,4
125.,32.,2.,0.5
*FRAME
1,1,1,0,0,0,1
*DISC
1,3,4,1
FLEXION,.5,6.,.9,12.,,,.01
",
    );
    assert_eq!(free, fixed);
    let e = &fixed.elements;
    assert_eq!(e.len(), 4);
    assert_eq!(e.viscoelastic_links[0].free_length, 0.75);
    // Blank ASY ASZ: Euler-Bernoulli; blank LCID: a passive muscle.
    assert_eq!(e.beams[0].section.shear_area_y, 0.0);
    assert_eq!(e.muscles[0].active, None);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    // x = (1, 1, 0) / sqrt 2, y towards V = global z, z = x cross y = (1, -1, 0) / sqrt 2.
    let want = Mat3::new(s, 0.0, s, s, 0.0, -s, 0.0, 1.0, 0.0);
    assert!(
        (e.discs[0].frame - want).abs().max() < 2e-16,
        "{}",
        e.discs[0].frame
    );
}

/// Diagnostic id, line, column, field.
type Located = (&'static str, usize, usize, &'static str);

/// (id, line, column, field) of the one error each deck gives. BASE is lines 1-12, so
/// a group's header is line 13 and its first card line 14.
#[test]
fn every_element_diagnostic_is_located_in_each_family() {
    let curve = "*CURVE\n1,2\n0,0,1,1\n";
    let node5 = |body: u32, x: f64| format!("*SECONDARY NODE\n5,{body},{x},0,0\n");
    let cases: Vec<(String, Located)> = vec![
        // *BEAM
        (
            format!(
                "*BEAM\n         1         1         3         0        0.        1.\n{SECTION}"
            ),
            ("E224", 14, 30, "N2"),
        ),
        (
            "*BEAM\n1,1,2,,0,1\n    7.0E10    2.6E10   -1.0E-4    1.0E-9    1.0E-9    2.0E-9\n"
                .into(),
            ("E215", 15, 24, "A"),
        ),
        (
            "*BEAM\n1,1,2,,0,1\n        0.    2.6E10    1.0E-4    1.0E-9    1.0E-9    2.0E-9\n"
                .into(),
            ("E229", 15, 9, "E"),
        ),
        (
            "*BEAM\n1,1,2,,0,1\n    7.0E10    2.6E10    1.0E-4    1.0E-9    1.0E-9\n".into(),
            ("E112", 15, 51, "J"),
        ),
        ("*BEAM\n1,1,2,,0,1\n".into(), ("E114", 14, 1, "")),
        (
            format!(
                "*BEAM\n         1         1         2         3        0.        1.\n{SECTION}"
            ),
            ("E226", 14, 31, "NREF-VZ"),
        ),
        (
            format!("*BEAM\n1,1,2,3\n{SECTION}"),
            ("E228", 14, 7, "NREF"),
        ),
        (
            format!("*BEAM\n1,1,2,99\n{SECTION}"),
            ("E204", 14, 7, "NREF"),
        ),
        (
            format!("{}*BEAM\n1,1,2,5\n{SECTION}", node5(1, 0.0)),
            ("E227", 16, 7, "NREF"),
        ),
        (
            format!("*BEAM\n1,1,2,,1\n{SECTION}1,3,4,,0,1\n{SECTION}"),
            ("E220", 16, 1, "ID"),
        ),
        (
            format!("*BEAM\n1,1,2,,1,,,-1.\n{SECTION}"),
            ("E215", 14, 12, "BETA"),
        ),
        // *SPRING6
        (spring6(1, 3, 100.0), ("E224", 14, 30, "N2")),
        (
            "*SPRING6\n1,1,2\n1.,,,,,,1.\n,,,-2.,,,,1.\n,,1.,,1.\n0.\n0.\n0.\n".into(),
            ("E215", 16, 4, "K33"),
        ),
        (
            "*SPRING6\n1,1,2\n1.,,,,,,1.\n,,,1.,,,,1.\n,,1.,,1.\n1.,2.,,,,,1.\n0.\n0.\n".into(),
            ("E230", 18, 1, "C11-C66"),
        ),
        (
            "*SPRING6\n1,1,2\n0.\n0.\n0.\n0.\n0.\n0.\n".into(),
            ("E229", 14, 1, ""),
        ),
        (
            "*SPRING6\n1,1,2\n1.,,,,,,1.\n,,,1.,,,,1.\n,,1.,,1.\n0.\n".into(),
            ("E114", 18, 1, ""),
        ),
        (
            "*SPRING6\n1,1,2,9\n1.,,,,,,1.\n,,,1.,,,,1.\n,,1.,,1.\n0.\n0.\n0.\n".into(),
            ("E222", 14, 7, "CID"),
        ),
        // *DISC
        ("*DISC\n1,1,3\nFLEXION,1.\n".into(), ("E224", 14, 5, "N2")),
        (
            "*DISC\n1,1,2\nFLEXION,1.,2.,-1.\n".into(),
            ("E215", 15, 15, "A-"),
        ),
        (
            format!("*DISC\n1,1,2\nAXIAL,1.,,,,1\n{curve}"),
            ("E217", 15, 7, "A+"),
        ),
        (
            "*DISC\n1,1,2\nAXIAL,,,,,9\n".into(),
            ("E212", 15, 11, "LCID"),
        ),
        ("*DISC\nFLEXION,1.\n".into(), ("E114", 14, 1, "")),
        (
            "*DISC\n1,1,2\nFLEXION,1.\n1,3,4\nRY,1.\n".into(),
            ("E220", 16, 1, "ID"),
        ),
        (
            "*DISC\n1,1,2,4\nFLEXION,1.\n".into(),
            ("E222", 14, 7, "CID"),
        ),
        (
            "*DISC\n1,1,2\nFLEXION,1.,,,,,,-0.5\n".into(),
            ("E215", 15, 17, "DAMP"),
        ),
        // *SOLID3
        ("*SOLID3\n1,1,2,1.,1.,-3.\n".into(), ("E215", 14, 13, "C")),
        ("*SOLID3\n1,1,2,1.,0.\n".into(), ("E229", 14, 10, "K2")),
        ("*SOLID3\n1,1,2,,1.\n".into(), ("E112", 14, 7, "K1")),
        (
            "*SOLID3\n1,1,2,1.,1.,,,2\n".into(),
            ("E113", 14, 15, "TONLY"),
        ),
        (
            "*SOLID3\n1,1,2,1.,1.,,-0.5\n".into(),
            ("E113", 14, 14, "L0"),
        ),
        (
            format!("{}*SOLID3\n1,1,5,1.,1.\n", node5(2, 0.0)),
            ("E207", 16, 12, "L0"),
        ),
        ("*SOLID3\n1,3,1,1.,1.\n".into(), ("E224", 14, 5, "N2")),
        ("*SOLID3\n1,3,8,1.,1.\n".into(), ("E204", 14, 5, "N2")),
        // *MUSCLE
        ("*MUSCLE\n1,1,3\n1.\n".into(), ("E224", 14, 5, "N2")),
        (
            "*MUSCLE\n1,1,2\n0.,0.,1.,1.\n".into(),
            ("E229", 15, 1, "KSE-KLT"),
        ),
        ("*MUSCLE\n1,1,2\n1.,1.,-1.\n".into(), ("E215", 15, 7, "B1")),
        ("*MUSCLE\n1,1,2,,7\n1.\n".into(), ("E212", 14, 8, "LCID")),
        (
            format!("*MUSCLE\n1,1,2,,1,1.,0.\n1.\n{curve}"),
            ("E113", 14, 13, "TSF"),
        ),
        ("*MUSCLE\n1,1,2\n".into(), ("E114", 14, 1, "")),
        (
            format!("{}*MUSCLE\n1,5,1\n1.\n", node5(2, 0.0)),
            ("E207", 16, 6, "L0"),
        ),
        (
            "*MUSCLE\n1,1,2\n1.\n1,3,4\n1.\n".into(),
            ("E220", 16, 1, "ID"),
        ),
        // *FRAME
        ("*FRAME\n1,0,0,0,0,1,0\n".into(), ("E223", 14, 3, "XX-XZ")),
        ("*FRAME\n1,1,0,0\n".into(), ("E223", 14, 8, "VX-VZ")),
    ];
    for (groups, want) in &cases {
        let (id, line, column, field) = only(groups);
        assert_eq!((id, line, column, field.as_str()), *want, "deck:\n{groups}");
    }
}

#[test]
fn messages_name_the_element_and_what_is_wrong() {
    assert_eq!(
        only_message(&format!("*BEAM\n1,1,2,3\n{SECTION}")),
        "beam 1: the section orientation (0, 0, 0.5) is parallel to the chord (0, 0, 1)"
    );
    assert_eq!(
        only_message(&format!("*BEAM\n1,1,2,1,0,1\n{SECTION}")),
        "beam 1 has both a reference node NREF = 1 and a vector V"
    );
    assert_eq!(
        only_message("*MUSCLE\n4,1,3\n1.\n"),
        "muscle 4 joins nodes 1 and 3, both on the body of primary node 1: it cannot deform"
    );
    assert_eq!(
        only_message("*SOLID3\n2,4,4,1.,1.\n"),
        "viscoelastic link 2 joins node 4 to itself: it cannot deform"
    );
    assert_eq!(
        only_message("*MUSCLE\n1,1,2\n0.,0.,1.,1.\n"),
        "muscle 1: KSE + KLT = 0, its internal node would have no stiffness"
    );
    assert_eq!(
        only_message("*DISC\n1,1,2\nAXIAL,,,,,9\n"),
        "curve 9 is not defined"
    );
    assert_eq!(
        only_message("*FRAME\n1,0,0,0,0,1,0\n"),
        "frame 1 has a zero x axis"
    );
    // Damping [[1, 2], [2, 1]]: eigenvalues -1 and 3.
    let m =
        only_message("*SPRING6\n1,1,2\n1.,,,,,,1.\n,,,1.,,,,1.\n,,1.,,1.\n1.,2.,,,,,1.\n0.\n0.\n");
    assert!(
        m.starts_with(
            "the damping matrix of coupled spring 1 is not positive semi-definite: its smallest eigenvalue is -1.000000e0"
        ),
        "{m}"
    );
}

#[test]
fn a_positive_semi_definite_matrix_with_free_dofs_is_accepted() {
    // Rank one: K = k u u^T couples x and rotation about y, the other four free.
    let m = model("*SPRING6\n1,1,2\n4.,,,,2.\n,,,0.\n,,1.\n0.\n0.\n0.\n");
    let k = m.elements.coupled_springs[0].stiffness;
    assert_eq!(
        (k[(0, 0)], k[(0, 4)], k[(4, 0)], k[(4, 4)]),
        (4.0, 2.0, 2.0, 1.0)
    );
    assert!(k.symmetric_eigen().eigenvalues.min().abs() < 1e-15);
}

#[test]
fn all_element_errors_are_reported_together() {
    let deck = format!(
        "*BEAM\n1,1,2\n{SECTION}*SPRING6\n1,1,2\n1.,3.,,,,,1.\n0.\n0.\n0.\n0.\n0.\n*DISC\n1,1,2\nFLEX,1.\n*SOLID3\n1,1,2,0.,1.\n*MUSCLE\n1,1,2,,7\n1.\n*FRAME\n1,0,0,0\n"
    );
    let got: Vec<(&str, usize)> = errors(&deck).iter().map(|d| (d.id, d.line)).collect();
    assert_eq!(
        got,
        vec![
            ("E226", 14),
            ("E230", 18),
            ("E231", 26),
            ("E229", 28),
            ("E212", 30),
            ("E223", 33),
        ]
    );
}
