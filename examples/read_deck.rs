//! Reads a deck and prints its diagnostics and a summary: `cargo run --example read_deck -- deck.hsm`.

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: read_deck DECK");
        std::process::exit(2);
    };
    match hsm::deck::read_file(std::path::Path::new(&path)) {
        Ok(l) => {
            for w in &l.warnings {
                eprintln!("{w}");
            }
            let m = &l.model;
            println!(
                "{}: {} bodies, {} secondary nodes, {} springs, {} curves, {} prescribed, {} loads",
                m.title,
                m.bodies.len(),
                m.secondary_nodes.len(),
                m.springs.len(),
                m.curves.len(),
                m.prescribed.len(),
                m.loads.len()
            );
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}
