//! decks/nucleus_compression.hsm run end to end (deck -> model -> run): a fluid
//! nucleus between two vertebral bodies under a 1000 N axial load. Parallel plates
//! keep V = A (h - d), so the nucleus is a linear spring of stiffness K A^2 / V0: the
//! load held, the upper body rests at d = F V0 / (K A^2) = 9.391e-6 m with the nucleus
//! at p = F / A = 2.066e6 Pa, and the critical step is that of the damped axial mode.

use hsm::model::Model;
use hsm::output::ResultSink;
use hsm::solver::timestep;
use hsm::state::{Due, State, Summary, Termination};
use std::path::Path;

#[derive(Default)]
struct Capture {
    states: Vec<State>,
    ended: Option<Termination>,
}

impl ResultSink for Capture {
    fn begin(&mut self, _: &Model, _: &Summary) -> std::io::Result<()> {
        Ok(())
    }
    fn record(&mut self, state: &State, due: Due) -> std::io::Result<()> {
        if due.csv {
            self.states.push(state.clone());
        }
        Ok(())
    }
    fn finish(&mut self, _: &State, t: &Termination) -> std::io::Result<()> {
        self.ended = Some(t.clone());
        Ok(())
    }
}

#[test]
fn nucleus_deck_compresses_by_the_bulk_stiffness() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/nucleus_compression.hsm");
    let read = hsm::deck::read_file(&path).unwrap_or_else(|e| panic!("{e:?}"));
    let model = read.model;
    let (k_bulk, area, height, force, mass, c) = (2.2e9, 0.022 * 0.022, 0.01, 1000.0, 0.5, 1.5e5);
    let v0 = area * height;
    assert!((model.elements.hydrodynamics[0].reference_volume / v0 - 1.0).abs() < 1e-12);

    // The critical step of the damped axial mode: k = K A^2 / V0, c = C A^2 / V0.
    let k = k_bulk * area * area / v0;
    let omega = (k / mass).sqrt();
    let zeta = c * area * area / v0 / (2.0 * mass * omega);
    let est = timestep::estimate(&model);
    let exact = timestep::critical_step(omega, zeta);
    eprintln!("element step {:e} vs {exact:e} (zeta {zeta})", est.element);
    assert!((est.element / exact - 1.0).abs() < 1e-9);

    let mut capture = Capture::default();
    hsm::solver::run(&model, &mut capture, &mut |_, _| {}).unwrap();
    assert_eq!(capture.ended, Some(Termination::Normal));
    let last = capture.states.last().unwrap();
    let d = model.bodies[1].position.z - last.bodies[1].position.z;
    let f = last
        .elements
        .iter()
        .position(|f| f.name == "hydrodynamic")
        .unwrap();
    let family = &last.elements[f];
    let at = |name: &str| family.channels.iter().position(|c| c.name == name).unwrap();
    let values = family.element(0);
    let d_exact = force * v0 / (k_bulk * area * area);
    let p_exact = force / area;
    eprintln!(
        "t = {}: d {d:e} vs {d_exact:e} ({:e}), p {:e} vs {p_exact:e} ({:e}), strain {:e}",
        last.time,
        d / d_exact - 1.0,
        values[at("pressure")],
        values[at("pressure")] / p_exact - 1.0,
        values[at("volume_strain")]
    );
    assert!((d / d_exact - 1.0).abs() < 1e-6);
    assert!((values[at("pressure")] / p_exact - 1.0).abs() < 1e-6);
    assert!((values[at("volume_strain")] + d_exact / height).abs() < 1e-6 * d_exact / height);
    // Stored energy k d^2 / 2.
    assert!((values[at("energy")] / (0.5 * k * d_exact * d_exact) - 1.0).abs() < 1e-5);
}
