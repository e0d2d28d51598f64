//! Cost of each element family beyond springs in the time loop: a chain of N = 400
//! bodies joined by one family (`hsm::builder::element_chain`), one thread, the step
//! from the estimate, 2000 steps (in runs of the model's end time, each state checked
//! finite), median of 3; printed as nanoseconds per element per
//! step (the whole step divided by the element count, so body and point work is
//! included), beside criterion's measurement of one step.
//!
//!     cargo bench --bench elements            # everything
//!     cargo bench --bench elements -- table   # only the table

use criterion::{Criterion, Throughput};
use hsm::builder::{ElementKind, element_chain};
use hsm::solver::CentralDifference;
use hsm::solver::timestep::estimate;
use std::time::Instant;

const N: usize = 400;
const STEPS: usize = 2000;

fn table() {
    println!("\nelement chains, N = {N}, {STEPS} steps, one thread, median of 3");
    println!(
        "{:>8} {:>9} {:>12} {:>16}",
        "family", "elements", "dt [s]", "ns/element/step"
    );
    for kind in ElementKind::FAMILIES {
        let model = element_chain(N, kind);
        let dt = estimate(&model).used;
        let elements = model.elements.len();
        // Runs of the model's end time (the pulse and the response to it), from a fresh
        // start until STEPS steps are timed: a fixed step past the end time would let a
        // chain whose elements stiffen (the disc's quadratic fits) outgrow the step
        // estimated at rest, and time arithmetic on NaN.
        let per_run = ((model.solution.end_time / dt) as usize).clamp(1, STEPS);
        let mut walls: Vec<f64> = (0..3)
            .map(|_| {
                let mut wall = 0.0;
                let mut done = 0;
                while done < STEPS {
                    let mut s = CentralDifference::new(&model, dt);
                    s.set_parallel(false);
                    let n = per_run.min(STEPS - done);
                    let t0 = Instant::now();
                    for _ in 0..n {
                        s.step();
                    }
                    wall += t0.elapsed().as_secs_f64();
                    assert!(
                        s.first_non_finite_body().is_none(),
                        "{} chain went non-finite",
                        kind.name()
                    );
                    done += n;
                }
                wall
            })
            .collect();
        walls.sort_by(f64::total_cmp);
        println!(
            "{:>8} {:>9} {:>12.3e} {:>16.1}",
            kind.name(),
            elements,
            dt,
            walls[1] * 1e9 / (STEPS as f64 * elements as f64)
        );
    }
}

fn criterion_steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("element_step");
    for kind in ElementKind::FAMILIES {
        let model = element_chain(N, kind);
        let dt = estimate(&model).used;
        group.throughput(Throughput::Elements(model.elements.len() as u64));
        let mut s = CentralDifference::new(&model, dt);
        s.set_parallel(false);
        group.bench_function(kind.name(), |b| b.iter(|| s.step()));
    }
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
        criterion_steps(&mut c);
        c.final_summary();
    }
}
