//! The modal analysis as a user runs it (issue 6): *CONTROL card 3 MODE = MODAL read
//! from a deck, `hsm run` writing the listing, modes.csv, damped_roots.csv and one plot
//! file per mode; the DRI model's published constants (omega = 52.9 rad/s, zeta =
//! 0.224, shared/data/README.md) come back; the NBDL neck's fundamental mode equals the
//! period of a free vibration integrated by the explicit solver; bad solution cards are
//! located errors.

use hsm::model::{Analysis, MotionKind, Vec3};
use hsm::output::read_plot_file;
use hsm::solver::CentralDifference;
use hsm::solver::modal::modal;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hsm-modal-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// decks/dri_modes.hsm: one mode at the DRI constants, through the whole program.
#[test]
fn dri_deck_modal_run_gives_the_dri_frequency_and_damping() {
    let deck = root().join("decks/dri_modes.hsm");
    let loaded = hsm::deck::read_file(&deck).unwrap();
    let Analysis::Modal(request) = loaded.model.solution.analysis else {
        panic!("the deck asks for a modal analysis");
    };
    assert_eq!(
        (request.modes, request.amplitude, request.frames),
        (1, Some(0.02), 24)
    );

    let out = scratch("dri");
    let status = Command::new(env!("CARGO_BIN_EXE_hsm"))
        .args(["run", deck.to_str().unwrap(), "-o", out.to_str().unwrap()])
        .status()
        .unwrap();
    assert!(status.success());
    let csv = std::fs::read_to_string(out.join("modes.csv")).unwrap();
    let row: Vec<f64> = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let (omega, zeta) = (52.9, 0.224);
    // mode, eigenvalue, omega, frequency, period, modal damping, shape (B2.z).
    assert_eq!(row[0], 1.0);
    assert!(rel(row[2], omega) < 1e-12, "omega {}", row[2]);
    assert!(rel(row[3], omega / std::f64::consts::TAU) < 1e-12);
    assert!(rel(row[5], zeta) < 1e-9, "zeta {}", row[5]);
    // Mass-normalised shape of a 1 kg body.
    assert!(rel(row[6].abs(), 1.0) < 1e-12);
    let damped = std::fs::read_to_string(out.join("damped_roots.csv")).unwrap();
    let root: Vec<f64> = damped
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        rel(root[2], omega * (1.0 - zeta * zeta).sqrt()) < 1e-9,
        "omega_d {}",
        root[2]
    );
    assert!(rel(root[3], zeta) < 1e-9);
    let listing = std::fs::read_to_string(out.join("dri_modes.lst")).unwrap();
    assert!(listing.contains("NATURAL FREQUENCIES AND MODES"));
    assert!(listing.contains("5.290000e1"));

    // One period in 25 frames; at a quarter period the mass is displaced by AMPL.
    let plot = read_plot_file(&out.join("dri_modes.mode1.hsp")).unwrap();
    assert_eq!(plot.frames.len(), 25);
    let period = std::f64::consts::TAU / omega;
    let quarter = &plot.frames[6];
    assert!(rel(quarter.time, period / 4.0) < 1e-12);
    let dz = (quarter.bodies[1].position.z - 0.1).abs();
    assert!(rel(dz, 0.02) < 1e-12, "displacement {dz}");
    assert!(rel(plot.frames[24].time, period) < 1e-12);
    let _ = std::fs::remove_dir_all(&out);
}

/// The NBDL neck (decks/nbdl_neck_1635.hsm) with T1 fixed and no gravity: its lowest
/// damped root against a free vibration integrated by the central-difference solver
/// (head started at 0.1 m/s in x, as the deck's generator describes): the time between
/// the head's first and third zero crossings of x displacement is one damped period.
#[test]
fn neck_fundamental_mode_matches_an_explicit_free_vibration() {
    let deck = root().join("decks/nbdl_neck_1635.hsm");
    let mut model = hsm::deck::read_file(&deck).unwrap().model;
    model
        .prescribed
        .retain(|p| p.kind != MotionKind::Acceleration);
    for b in &mut model.bodies {
        if b.id == 8 {
            b.fixed = [true; 6];
        }
    }
    model.solution.gravity = Vec3::zeros();
    let result = modal(&model).unwrap();
    let lowest = result.damped.iter().find(|d| d.omega_damped > 0.0).unwrap();
    let period = std::f64::consts::TAU / lowest.omega_damped;
    println!(
        "neck: lowest mode {:.4} Hz, zeta {:.4} (modal damping {:.4}); damped period {period:.5} s",
        result.modes[0].frequency(),
        lowest.damping_ratio,
        result.modes[0].modal_damping
    );

    let head = model.bodies.iter().position(|b| b.id == 10).unwrap();
    model.bodies[head].velocity = Vec3::new(0.1, 0.0, 0.0);
    let dt = hsm::solver::summary(&model).time_step.used;
    let mut cd = CentralDifference::new(&model, dt);
    // Zero crossings of the head's x displacement after the first few milliseconds
    // (the start excites the stiff modes briefly): half a period apart.
    let x0 = cd.x[head].x;
    let mut crossings = vec![];
    let mut last = 0.0;
    while crossings.len() < 3 && cd.time() < 1.0 {
        cd.step();
        let u = cd.x[head].x - x0;
        if cd.time() > 0.02 && (u > 0.0) != (last > 0.0) {
            // Linear interpolation of the crossing inside the step.
            crossings.push(cd.time() - dt * u / (u - last));
        }
        last = u;
    }
    let measured = crossings[2] - crossings[0];
    println!(
        "explicit free vibration (dt {dt:.3e} s): period {measured:.6} s, {:.2e} from the modal period",
        rel(measured, period)
    );
    assert!(rel(measured, period) < 1e-4, "{measured} vs {period}");
}

/// A solution mode that does not exist, and a mode count of zero: located errors.
#[test]
fn bad_solution_cards_are_located_errors() {
    let deck = std::fs::read_to_string(root().join("decks/dri_modes.hsm")).unwrap();
    for (card, id, column, field) in [
        ("DYNAMIC            1", "E270", 1, "MODE"),
        ("MODAL              0", "E113", 20, "NMODES"),
        ("MODAL              2     -0.01", "E113", 26, "AMPL"),
    ] {
        let text = deck.replace("MODAL              1      0.02        24", card);
        let e = hsm::deck::read_str(&text, "modes.hsm").unwrap_err();
        assert_eq!(e.errors.len(), 1, "{e}");
        let d = &e.errors[0];
        let line = text.lines().position(|l| l == card).unwrap() + 1;
        assert_eq!(
            (d.id, d.line, d.column, d.field.as_str(), d.group.as_str()),
            (id, line, column, field, "*CONTROL"),
            "{e}"
        );
    }
}
