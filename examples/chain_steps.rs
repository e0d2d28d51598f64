//! Steps the peer chain problem for profiling: `cargo run --release --example chain_steps -- 400 25000`.
fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("N and steps"))
        .collect();
    let (n, steps) = (
        args.first().copied().unwrap_or(400),
        args.get(1).copied().unwrap_or(25_000),
    );
    let model = hsm::builder::hexapod_chain(n, 1e-5, 4001);
    let mut s = hsm::solver::CentralDifference::new(&model, 1e-5);
    s.set_parallel(false);
    let t0 = std::time::Instant::now();
    for _ in 0..steps {
        s.step();
    }
    let w = t0.elapsed().as_secs_f64();
    println!(
        "N = {n}: {:.1} ns per leg per step, head x = {}",
        w * 1e9 / (steps as f64 * model.springs.len() as f64),
        s.x[n].x
    );
}
