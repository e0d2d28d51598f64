//! The peer benchmark (shared/peers/chain_problem.md) timed as the peer does it:
//! one thread, dt = 1e-5, 25 000 steps (0.25 s), median of 3, for N = 8, 24, 100, 400;
//! printed as nanoseconds per leg (spring) per step and steps per second, beside
//! criterion's own measurement of a single step.
//!
//!     cargo bench --bench chain            # everything
//!     cargo bench --bench chain -- table   # only the peer-style table

use criterion::{Criterion, Throughput};
use hsm::builder::hexapod_chain;
use hsm::solver::CentralDifference;
use std::time::Instant;

const NS: [usize; 4] = [8, 24, 100, 400];

fn peer_table() {
    println!("\nhexapod chain, dt = 1e-5, 25 000 steps, one thread, median of 3");
    println!(
        "{:>5} {:>6} {:>10} {:>14} {:>12}",
        "N", "legs", "wall [s]", "ns/leg/step", "steps/s"
    );
    for n in NS {
        let model = hexapod_chain(n, 1e-5, 4001);
        let legs = model.springs.len();
        let mut walls: Vec<f64> = (0..3)
            .map(|_| {
                let mut s = CentralDifference::new(&model, 1e-5);
                s.set_parallel(false);
                let t0 = Instant::now();
                for _ in 0..25_000 {
                    s.step();
                }
                std::hint::black_box(s.x[n]);
                t0.elapsed().as_secs_f64()
            })
            .collect();
        walls.sort_by(f64::total_cmp);
        let w = walls[1];
        println!(
            "{:>5} {:>6} {:>10.4} {:>14.1} {:>12.0}",
            n,
            legs,
            w,
            w * 1e9 / (25_000.0 * legs as f64),
            25_000.0 / w
        );
    }
}

fn criterion_steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("chain_step");
    for n in NS {
        let model = hexapod_chain(n, 1e-5, 4001);
        group.throughput(Throughput::Elements(model.springs.len() as u64));
        let mut s = CentralDifference::new(&model, 1e-5);
        s.set_parallel(false);
        group.bench_function(format!("N{n}"), |b| b.iter(|| s.step()));
    }
    group.finish();
}

fn main() {
    // `cargo bench` passes --bench; `cargo test --all-targets` does not, and then the
    // benchmark only checks that it runs (criterion's test mode, no table).
    let args: Vec<String> = std::env::args().collect();
    let benchmarking = args.iter().any(|a| a == "--bench");
    let table_only = args.iter().any(|a| a == "table");
    if benchmarking {
        peer_table();
    }
    if !table_only {
        let mut c = Criterion::default().without_plots().configure_from_args();
        criterion_steps(&mut c);
        c.final_summary();
    }
}
