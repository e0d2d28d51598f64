//! How many points a tabulated half-sine needs: the DRI model (decks/
//! dri_halfsine_20g_50ms.hsm, 20 g 50 ms) and the peer chain problem N = 8 (15 g
//! 100 ms, ../shared/peers/chain_problem.md) driven by a half-sine tabulated on N
//! equally spaced points (first and last at the pulse's ends), each against the same
//! model driven by the closed-form `HALFSINE` at the same fixed step (1e-5 s), so that
//! the difference is the tabulation's alone. Prints the table of docs/deck-format.md
//! ("How many points a tabulated pulse needs"); tests/pulse_shapes.rs asserts rows.
//!
//! `cargo run --release --example pulse_points`

use hsm::builder::hexapod_chain;
use hsm::deck::read_file;
use hsm::model::{Curve, Extrapolation, Model, PulseShape};
use hsm::solver::CentralDifference;
use std::f64::consts::PI;
use std::path::Path;

/// The point counts of the table.
pub const POINTS: [usize; 8] = [5, 11, 21, 51, 101, 201, 501, 1001];

/// A half-sine of `amplitude` over [0, duration] tabulated on `n` equally spaced points.
pub fn tabulated_half_sine(id: u32, amplitude: f64, duration: f64, n: usize) -> Curve {
    let x: Vec<f64> = (0..n)
        .map(|k| duration * k as f64 / (n - 1) as f64)
        .collect();
    let y = x
        .iter()
        .map(|&t| amplitude * (PI * t / duration).sin())
        .collect();
    Curve::tabulated(id, x, y, Extrapolation::Hold)
}

/// Relative error of the velocity change (the pulse's area) of an n-point polyline:
/// the trapezoid rule on a half-sine gives 2 (h / 2) cot(h / 2) for 2, h = pi / (n - 1).
pub fn area_error(n: usize) -> f64 {
    let h = PI / (n - 1) as f64;
    1.0 - 0.5 * h / (0.5 * h).tan()
}

/// DRI of the 20 g 50 ms deck with its pulse curve (g against ms) replaced by `curve`.
pub fn dri(curve: Curve) -> f64 {
    let deck = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/dri_halfsine_20g_50ms.hsm");
    let mut model = read_file(&deck).unwrap_or_else(|e| panic!("{e}")).model;
    model.curves[0] = curve;
    let omega2 = match model.springs[0].law {
        hsm::model::SpringLaw::Linear { stiffness } => stiffness / model.bodies[1].mass,
        _ => unreachable!("the DRI deck has a linear spring"),
    };
    let dt = model.solution.dt.expect("the DRI deck gives its step");
    let steps = (model.solution.end_time / dt).round() as u64;
    let mut s = CentralDifference::new(&model, dt);
    let mut max_compression: f64 = 0.0;
    for _ in 0..steps {
        s.step();
        max_compression =
            max_compression.max(model.springs[0].free_length - s.spring_out(0).length);
    }
    omega2 * max_compression / model.solution.g_unit
}

/// The DRI deck's pulse in closed form: unit half-sine over 50 ms.
pub fn dri_exact() -> f64 {
    dri(Curve::pulse(1, PulseShape::half_sine(1.0, 50.0, 0.0)))
}

/// The peer chain N = 8 at dt = 1e-5 s with `pulse` (m/s^2 against s) as the base
/// acceleration: head x, head rotation about y and the reference leg force every 0.5 ms.
pub fn chain(pulse: Curve) -> Vec<[f64; 3]> {
    let dt = 1e-5;
    let mut model: Model = hexapod_chain(8, dt, 2);
    let c = model.prescribed[0].function.curve;
    model.curves[c] = Curve {
        id: model.curves[c].id,
        ..pulse
    };
    let mut s = CentralDifference::new(&model, dt);
    let mut state = s.new_state();
    let every = (5e-4 / dt).round() as u64;
    let rows = (0.25 / 5e-4) as u64 + 1;
    (0..rows)
        .map(|k| {
            while s.step < k * every {
                s.step();
            }
            s.fill_state(&mut state);
            let head = &state.bodies[8];
            [
                head.position.x,
                head.planar_angles[1],
                state.springs[0].force,
            ]
        })
        .collect()
}

/// The chain's base pulse, -15 g over 100 ms, in closed form.
pub fn chain_exact() -> Vec<[f64; 3]> {
    chain(Curve::pulse(
        1,
        PulseShape::half_sine(-15.0 * 9.80665, 0.1, 0.0),
    ))
}

/// Largest differences (head x [m], rotation [rad], leg force [N]) of the chain
/// driven by an n-point half-sine from `exact`.
pub fn chain_errors(n: usize, exact: &[[f64; 3]]) -> [f64; 3] {
    let got = chain(tabulated_half_sine(1, -15.0 * 9.80665, 0.1, n));
    let mut e = [0.0f64; 3];
    for (g, x) in got.iter().zip(exact) {
        for c in 0..3 {
            e[c] = e[c].max((g[c] - x[c]).abs());
        }
    }
    e
}

#[allow(dead_code)]
fn main() {
    let exact = dri_exact();
    let analytic = hsm::analytic::dri_half_sine(20.0, 0.05, 52.9, 0.224);
    println!(
        "DRI 20 g 50 ms: closed-form pulse {exact:.6}, closed-form response {analytic:.6} (published 20.885)"
    );
    let chain_ref = chain_exact();
    println!();
    println!(
        "| points N | area (delta-V) error | DRI error (20 g 50 ms) | chain head x error [m] | head rotation error [rad] | leg force error [N] |"
    );
    println!("|---|---|---|---|---|---|");
    for n in POINTS {
        let d = dri(tabulated_half_sine(1, 1.0, 50.0, n));
        let e = chain_errors(n, &chain_ref);
        println!(
            "| {n} | {:.2e} | {:.2e} ({:+.4}) | {:.2e} | {:.2e} | {:.2e} |",
            area_error(n),
            (d - exact).abs() / exact,
            d - exact,
            e[0],
            e[1],
            e[2]
        );
    }
}
