//! MODE RK against central difference on the same runs: the DRI step deck (0.3 s; RK at
//! RTOL 1E-5, central difference at the deck's 1E-5 s) and the peer hexapod chain N = 8
//! (0.25 s; RK at RTOL 1E-4, central difference at 0.9 of its critical step), each a
//! whole run through `solver::run` with the results discarded.
//!
//!     cargo bench --bench runge_kutta

use criterion::Criterion;
use hsm::builder::hexapod_chain;
use hsm::model::{Analysis, Model, RungeKuttaRequest};
use hsm::output::Discard;
use std::path::Path;

fn dri() -> Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/dri_step.hsm");
    hsm::deck::read_file(&path).unwrap().model
}

fn with_rk(model: &Model, rtol: f64) -> Model {
    let mut m = model.clone();
    m.solution.analysis = Analysis::RungeKutta(RungeKuttaRequest {
        rtol,
        ..RungeKuttaRequest::default()
    });
    m
}

fn whole_runs(c: &mut Criterion) {
    let mut group = c.benchmark_group("rk_vs_central_difference");
    group.sample_size(10);
    let chain = hexapod_chain(8, 1e-5, 1001);
    let cases = [
        ("dri_central_difference", dri()),
        ("dri_rk_1e-5", with_rk(&dri(), 1e-5)),
        ("chain8_central_difference", chain.clone()),
        ("chain8_rk_1e-4", with_rk(&chain, 1e-4)),
    ];
    for (name, model) in &cases {
        group.bench_function(*name, |b| {
            b.iter(|| hsm::solver::run(model, &mut Discard, &mut |_, _| {}).unwrap())
        });
    }
    group.finish();
}

fn main() {
    let mut c = Criterion::default().without_plots().configure_from_args();
    whole_runs(&mut c);
    c.final_summary();
}
