//! Steps an element chain for profiling:
//! `cargo run --release --example element_steps -- beam 400 2000`
//! (family: any name of `hsm::elements::FamilyKind`, or "all").
use hsm::builder::{ElementKind, element_chain};
use hsm::elements::FamilyKind;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let kind = match args.first().map(String::as_str).unwrap_or("beam") {
        "all" => ElementKind::All,
        name => match FamilyKind::of_name(name) {
            Some(kind) => ElementKind::Family(kind),
            None => panic!("unknown family {name}"),
        },
    };
    let n: usize = args.get(1).map_or(400, |a| a.parse().expect("N"));
    let steps: usize = args.get(2).map_or(2000, |a| a.parse().expect("steps"));
    let model = element_chain(n, kind);
    let dt = hsm::solver::timestep::estimate(&model).used;
    let mut s = hsm::solver::CentralDifference::new(&model, dt);
    s.set_parallel(false);
    let t0 = std::time::Instant::now();
    for _ in 0..steps {
        s.step();
    }
    let w = t0.elapsed().as_secs_f64();
    println!(
        "{} N = {n}: {:.1} ns per element per step, head x = {}",
        kind.name(),
        w * 1e9 / (steps as f64 * model.elements.len() as f64),
        s.x[n].x
    );
}
