//! Cost of the solution modes beyond the explicit time loop (issue 6), on the shipped
//! models: the modal analysis of the NBDL neck (48 free degrees of freedom), the static
//! cantilever deck (four load steps), and the implicit integration of the peer hexapod
//! chain N = 8 at ten times its explicit critical step beside the explicit run of the
//! same chain. Printed as a table (wall time, median of 3) under `cargo bench`, and
//! measured by criterion.
//!
//!     cargo bench --bench solution_modes            # everything
//!     cargo bench --bench solution_modes -- table   # only the table

use criterion::Criterion;
use hsm::model::{ImplicitRequest, Model, StaticRequest};
use hsm::output::Discard;
use std::path::Path;
use std::time::Instant;

fn deck(name: &str) -> Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("decks")
        .join(name);
    hsm::deck::read_file(&path).unwrap().model
}

fn chain() -> (Model, f64) {
    let model = hsm::builder::hexapod_chain(8, 1e-5, 1001);
    let mut free = model.clone();
    free.solution.dt = None;
    let t = hsm::solver::summary(&free).time_step;
    (model, t.system.min(t.element))
}

fn modal() {
    let model = deck("nbdl_neck_1635.hsm");
    let r = hsm::solver::modal::modal(&model).unwrap();
    assert!(r.modes[0].eigenvalue > 0.0);
}

fn statics() {
    let model = deck("cantilever_static.hsm");
    let request = StaticRequest {
        steps: 4,
        ..StaticRequest::default()
    };
    hsm::solver::statics::run_static(&model, &request, &mut Discard, &mut |_, _| {}).unwrap();
}

fn implicit(model: &Model) -> u64 {
    let (stats, state) = hsm::solver::newmark::run_implicit(
        model,
        &ImplicitRequest::default(),
        &mut Discard,
        &mut |_, _| {},
    )
    .unwrap();
    assert!(state.bodies.iter().all(|b| b.position.x.is_finite()));
    stats.iterations
}

fn explicit(model: &Model) {
    hsm::solver::run(model, &mut Discard, &mut |_, _| {}).unwrap();
}

fn median(mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..3)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[1]
}

fn table() {
    let (chain_model, critical) = chain();
    let mut coarse = chain_model.clone();
    coarse.solution.dt = Some(10.0 * critical);
    let mut iterations = 0;
    println!("\nsolution modes, wall time, median of 3");
    println!("{:<52} {:>10}", "case", "time [ms]");
    println!(
        "{:<52} {:>10.2}",
        "modal: NBDL neck, 48 dofs",
        1e3 * median(modal)
    );
    println!(
        "{:<52} {:>10.2}",
        "static: cantilever deck, 4 load steps",
        1e3 * median(statics)
    );
    let t = median(|| iterations = implicit(&coarse));
    println!(
        "{:<52} {:>10.2}",
        format!("implicit: chain N = 8, DT = 10 x critical ({iterations} iterations)"),
        1e3 * t
    );
    println!(
        "{:<52} {:>10.2}",
        "explicit: the same chain, DT 1e-5 (25 000 steps)",
        1e3 * median(|| explicit(&chain_model))
    );
}

fn criterion_modes(c: &mut Criterion) {
    let (chain_model, critical) = chain();
    let mut coarse = chain_model.clone();
    coarse.solution.dt = Some(10.0 * critical);
    let mut group = c.benchmark_group("solution_modes");
    group.sample_size(10);
    group.bench_function("modal_neck", |b| b.iter(modal));
    group.bench_function("static_cantilever", |b| b.iter(statics));
    group.bench_function("implicit_chain_10x", |b| b.iter(|| implicit(&coarse)));
    group.finish();
}

fn main() {
    // As in benches/chain.rs: the table only under `cargo bench`; `cargo test
    // --all-targets` runs criterion's test mode once per case.
    let args: Vec<String> = std::env::args().collect();
    let benchmarking = args.iter().any(|a| a == "--bench");
    let table_only = args.iter().any(|a| a == "table");
    if benchmarking {
        table();
    }
    if !table_only {
        let mut c = Criterion::default().without_plots().configure_from_args();
        criterion_modes(&mut c);
        c.final_summary();
    }
}
