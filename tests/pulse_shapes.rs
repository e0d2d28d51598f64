//! Closed-form pulse shapes in *CURVE (docs/deck-format.md, *CURVE; docs/theory.md
//! section 6.1): the cards read into the shapes with their defaults, in fixed and free
//! format; the diagnostics of the parameter card that reuse general ids; the shipped
//! closed-form DRI deck gives the published DRI; and the accuracy of tabulated
//! half-sines against the closed form (the table of docs/deck-format.md, measured by
//! examples/pulse_points.rs).

#[path = "../examples/pulse_points.rs"]
mod pulse_points;

mod alloc_counter;
use alloc_counter::mine;

use hsm::deck::{read_file, read_str};
use hsm::model::{Curve, PulseKind, PulseShape};
use std::path::Path;

/// The small base deck of the malformed corpus with `curve` as its *CURVE group
/// (curve 5, used by a prescribed acceleration).
fn deck(curve: &str) -> String {
    format!(
        "*TITLE
base deck
*CONTROL
       1.0
*PRIMARY NODE
         1        0.        0.        0.        1.    111111
        1.        1.        1.
         2        0.        0.        1.        1.
        1.        1.        1.
*SPRING
         1         1         2
      100.
*PRESCRIBED MOTION
         2         3         1         5
*CURVE
{curve}
"
    )
}

fn curve_of(curve: &str) -> Curve {
    let l = read_str(&deck(curve), "shape.hsm").unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    l.model.curves[0].clone()
}

/// The only error of a deck: (id, line, field, message).
fn error_of(curve: &str) -> (String, usize, String, String) {
    let e = read_str(&deck(curve), "shape.hsm").expect_err("an error");
    assert_eq!(e.errors.len(), 1, "{e}");
    let d = &e.errors[0];
    (d.id.to_string(), d.line, d.field.clone(), d.message.clone())
}

#[test]
fn every_shape_reads_with_its_parameters_and_defaults() {
    let cases: [(&str, PulseShape); 8] = [
        (
            "         5  HALFSINE         0 half-sine\n       20.       50.        5.",
            PulseShape::half_sine(20.0, 50.0, 5.0),
        ),
        // AMP blank = 1, START blank = 0; the word in any case, written with a '-'.
        (
            "         5 half-sine\n                 50.",
            PulseShape::half_sine(1.0, 50.0, 0.0),
        ),
        (
            "         5 HAVERSINE\n        2.        8.       -1.",
            PulseShape::haversine(2.0, 8.0, -1.0),
        ),
        // A triangle's RISE blank: the symmetric triangle, peak at DUR / 2.
        (
            "         5  Triangle\n        3.       10.",
            PulseShape::triangle(3.0, 10.0, 0.0, 5.0),
        ),
        (
            "         5  TRIANGLE\n        3.       10.        0.        2.",
            PulseShape::triangle(3.0, 10.0, 0.0, 2.0),
        ),
        (
            "         5 TRAPEZOID\n        3.       10.        1.        2.        5.",
            PulseShape::trapezoid(3.0, 10.0, 1.0, 2.0, 5.0),
        ),
        // A step with DUR blank is held for ever.
        (
            "         5      STEP\n       10.",
            PulseShape::step(10.0, 0.0, None),
        ),
        (
            "         5      RAMP\n        5.       0.2",
            PulseShape::ramp(5.0, 0.2, 0.0),
        ),
    ];
    for (text, want) in cases {
        let c = curve_of(text);
        assert_eq!(c.id, 5);
        assert_eq!(c.shape, Some(want), "{text}");
        // The points are the shape's sampling.
        assert_eq!((c.x.clone(), c.y.clone()), want.sample(), "{text}");
    }
    let step = curve_of("         5      STEP\n       10.").shape.unwrap();
    assert_eq!(step.duration, f64::INFINITY);
    assert_eq!(step.kind, PulseKind::Step);
}

#[test]
fn free_format_shape_cards_equal_fixed_format_ones() {
    let fixed = curve_of(
        "         5 TRAPEZOID         0 pulse\n        3.       10.        1.        2.        5.",
    );
    let free = curve_of("5, TRAPEZOID, 0, pulse\n3., 10., 1., 2., 5.");
    assert_eq!(fixed, free);
    let sparse = curve_of("5,halfsine\n,50.");
    assert_eq!(sparse.shape, Some(PulseShape::half_sine(1.0, 50.0, 0.0)));
}

#[test]
fn tabulated_curves_read_as_before() {
    // The docs' five-point half-sine: points, not a shape.
    let c = curve_of(
        "         1         5         0 half-sine, g vs ms
        0.        0.       25.  .7071068       50.        1.       75.  .7071068
      100.        0."
            .replace("         1", "         5")
            .as_str(),
    );
    assert_eq!(c.shape, None);
    assert_eq!(c.x, [0.0, 25.0, 50.0, 75.0, 100.0]);
    assert!((2.0 * c.eval(12.5) - c.eval(25.0)).abs() < 1e-15 && c.eval(25.0) > 0.7);
    // A word that is no shape, followed by points: the one error, no echo.
    let (id, line, _, _) = error_of("         5      FIVE\n0., 0., 1., 1., 2., 2., 3., 3.\n4., 4.");
    assert_eq!((id.as_str(), line), ("E190", 16));
    // A number that is no count is still E102/E113, not a shape error.
    assert_eq!(error_of("         5       1.5\n0., 0.").0, "E102");
    assert_eq!(error_of("         5         1\n0., 0.").0, "E113");
}

#[test]
fn parameter_card_errors_are_located() {
    // A trapezoid needs both its rise and its fall time.
    let (id, line, field, msg) =
        error_of("         5 TRAPEZOID\n        1.       10.        0.        2.");
    assert_eq!((id.as_str(), line, field.as_str()), ("E112", 17, "FALL"));
    assert_eq!(
        msg,
        "missing required field FALL: the fall time of the trapezoid, >= 0"
    );
    // No parameter card.
    let (id, line, _, msg) = error_of("         5  HALFSINE");
    assert_eq!((id.as_str(), line), ("E114", 16));
    assert_eq!(
        msg,
        "curve 5: the pulse shape HALFSINE needs its parameter card"
    );
    // Points after the parameter card.
    let (id, line, _, _) =
        error_of("         5  HALFSINE\n        1.       50.\n        0.        0.");
    assert_eq!((id.as_str(), line), ("E117", 18));
    // A bad number in a parameter.
    let (id, _, field, _) = error_of("         5  HALFSINE\n        1.      5O.");
    assert_eq!((id.as_str(), field.as_str()), ("E101", "DUR"));
    // Negative times and a peak outside the triangle (E192), FALL on a triangle (E193).
    let (id, _, field, msg) =
        error_of("         5 TRAPEZOID\n        1.       10.        0.       -1.        2.");
    assert_eq!((id.as_str(), field.as_str()), ("E192", "RISE"));
    assert_eq!(msg, "RISE = -1: the trapezoid's rise time must be >= 0");
    let (id, _, field, msg) =
        error_of("         5  TRIANGLE\n        1.       10.        0.       12.");
    assert_eq!((id.as_str(), field.as_str()), ("E192", "RISE"));
    assert_eq!(
        msg,
        "RISE = 12: the triangle's peak must lie within its duration DUR = 10"
    );
    let (id, _, field, _) =
        error_of("         5  TRIANGLE\n        1.       10.        0.        2.        8.");
    assert_eq!((id.as_str(), field.as_str()), ("E193", "FALL"));
    // A step given a duration must give a positive one; a ramp must give one.
    assert_eq!(
        error_of("         5      STEP\n        1.       -2.").0,
        "E191"
    );
    let (id, _, _, msg) = error_of("         5      RAMP\n        1.");
    assert_eq!(id, "E191");
    assert_eq!(
        msg,
        "DUR is blank: the pulse shape RAMP needs a duration > 0"
    );
    // EXTRAP other than 0 or 1.
    assert_eq!(
        error_of("         5  HALFSINE         2\n        1.       50.").0,
        "E113"
    );
}

#[test]
fn a_shape_curve_may_be_a_spring_law() {
    // A ramp of 100 N over 0.01 m, held: the spring's force, stiffness and energy.
    let text = deck(
        "         5         2\n0., 0., 1., 1.\n*CURVE\n         7      RAMP\n      100.      0.01",
    )
    .replace(
        "         1         1         2\n      100.",
        "         1         1         2\n                   7        1.",
    );
    let m = read_str(&text, "law.hsm")
        .unwrap_or_else(|e| panic!("{e}"))
        .model;
    let c = m.curves.iter().find(|c| c.id == 7).unwrap();
    assert_eq!(c.shape, Some(PulseShape::ramp(100.0, 0.01, 0.0)));
    assert_eq!(c.eval(0.005), 50.0);
    assert_eq!(c.max_abs_slope(), 1e4);
    // Energy: 100 * 0.01 / 2 over the ramp, then 100 N per metre.
    assert!((c.integral_from_zero(0.02) - (0.5 + 1.0)).abs() < 1e-12);
    assert_eq!(c.integral_from_zero(-0.01), 0.0);
}

/// DRI of a shipped deck at its fixed step (omega^2 x_max / g).
fn dri_of(deck: &str) -> f64 {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("decks")
        .join(deck);
    let model = read_file(&path).unwrap_or_else(|e| panic!("{e}")).model;
    let omega2 = match model.springs[0].law {
        hsm::model::SpringLaw::Linear { stiffness } => stiffness / model.bodies[1].mass,
        _ => unreachable!("the DRI decks use a linear spring"),
    };
    let dt = model.solution.dt.expect("the DRI decks give the step");
    let mut s = hsm::solver::CentralDifference::new(&model, dt);
    let mut max_compression: f64 = 0.0;
    for _ in 0..(model.solution.end_time / dt).round() as u64 {
        s.step();
        max_compression =
            max_compression.max(model.springs[0].free_length - s.spring_out(0).length);
    }
    omega2 * max_compression / model.solution.g_unit
}

#[test]
fn the_closed_form_dri_deck_gives_the_published_dri() {
    let dri = dri_of("dri_halfsine_20g_50ms_exact.hsm");
    let exact = hsm::analytic::dri_half_sine(20.0, 0.05, 52.9, 0.224);
    eprintln!("closed-form pulse: DRI {dri:.7}; closed-form response {exact:.7}; published 20.885");
    // At DT = 1e-5 s the central-difference error (omega dt)^2 / 24 is 1e-8 and the
    // peak falls between steps by at most omega^2 (dt / 2)^2 / 2 = 4e-8, relative.
    assert!((dri - exact).abs() < 1e-6 * exact, "{dri} against {exact}");
    // The published value is given to five digits.
    assert!((dri - 20.885).abs() < 5e-4, "{dri}");
    // The tabulated deck (201 points) is 2e-5 low: its polyline's area deficit.
    let tabulated = dri_of("dri_halfsine_20g_50ms.hsm");
    let rel = (exact - tabulated) / exact;
    assert!(
        (1.5e-5..2.5e-5).contains(&rel),
        "tabulated deck off by {rel:e}"
    );
}

#[test]
fn tabulated_half_sines_against_the_closed_form() {
    use pulse_points::*;
    let exact = dri_exact();
    let rel = |n: usize| (exact - dri(tabulated_half_sine(1, 1.0, 50.0, n))) / exact;
    // The DRI error of an n-point half-sine is its area deficit, (pi / (n - 1))^2 / 12
    // to leading order: 5 points 5.1 %, 21 points 0.21 %, 101 points 8e-5.
    let (e5, e21, e101) = (rel(5), rel(21), rel(101));
    eprintln!("DRI relative error: 5 points {e5:.3e}, 21 points {e21:.3e}, 101 points {e101:.3e}");
    assert!((0.050..0.052).contains(&e5), "{e5}");
    assert!((2.0e-3..2.1e-3).contains(&e21), "{e21}");
    assert!((8.0e-5..8.5e-5).contains(&e101), "{e101}");
    for (n, e) in [(5, e5), (21, e21), (101, e101)] {
        assert!((e - area_error(n)).abs() < 0.03 * area_error(n), "{n}: {e}");
    }
    // The chain: the docs' five-point example is 9.2e-2 m in head x and 1.23 kN in
    // leg force off (issue 13); 201 points bring the leg force within 1 N.
    let chain_ref = chain_exact();
    let e = chain_errors(5, &chain_ref);
    eprintln!(
        "chain, 5 points: head x {:.3e} m, rotation {:.3e} rad, leg force {:.3e} N",
        e[0], e[1], e[2]
    );
    assert!(
        (0.090..0.095).contains(&e[0]) && (1200.0..1260.0).contains(&e[2]),
        "{e:?}"
    );
    let e = chain_errors(201, &chain_ref);
    eprintln!(
        "chain, 201 points: head x {:.3e} m, rotation {:.3e} rad, leg force {:.3e} N",
        e[0], e[1], e[2]
    );
    assert!(e[0] < 5e-5 && e[2] < 1.0 && e[2] > 0.3, "{e:?}");
}

#[test]
fn stepping_a_closed_form_pulse_and_asking_its_breakpoints_allocate_nothing() {
    // The peer chain driven by the closed-form half-sine (every shape through
    // `TimeFunction::next_breakpoint`).
    let mut model = hsm::builder::hexapod_chain(8, 1e-5, 2);
    let c = model.prescribed[0].function.curve;
    model.curves[c] = Curve::pulse(1, PulseShape::half_sine(-147.1, 0.1, 0.0));
    let extra = [
        PulseShape::haversine(1.0, 2.0, 0.5),
        PulseShape::triangle(1.0, 2.0, 0.5, 0.3),
        PulseShape::trapezoid(1.0, 2.0, 0.5, 0.3, 0.4),
        PulseShape::step(1.0, 0.5, None),
        PulseShape::ramp(1.0, 2.0, 0.5),
    ];
    let mut curves: Vec<Curve> = extra.iter().map(|&p| Curve::pulse(9, p)).collect();
    curves.push(model.curves[c].clone());
    let f = model.prescribed[0].function;
    let mut s = hsm::solver::CentralDifference::new(&model, 1e-5);
    s.step();
    let before = mine();
    let mut sum = 0.0;
    for k in 0..2000 {
        s.step();
        let t = k as f64 * 1e-3;
        for (i, _) in curves.iter().enumerate() {
            let g = hsm::model::TimeFunction { curve: i, ..f };
            sum += g.eval(&curves, t) + g.next_breakpoint(&curves, t).unwrap_or(0.0);
        }
    }
    let n = mine() - before;
    assert_eq!(n, 0, "{n} allocations");
    assert!(sum.is_finite());
    assert!(s.time() > 0.02);
}
