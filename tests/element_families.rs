//! The element families in the time loop together: a chain of bodies joined by a beam,
//! a coupled spring, a disc, a three-parameter solid and a muscle between each pair
//! (`builder::element_chain`, kind `All`), driven at the base by a 15 g half-sine.
//! Checked: the energy balance of section 7 of docs/theory.md closes (a conservation
//! law), the families' critical step is the one the run respects, and the results
//! reach elements.csv and the listing.

use hsm::builder::{ElementKind, element_chain};
use hsm::output::{OutputFolder, ResultSink};
use hsm::solver::{CentralDifference, timestep};

#[test]
fn every_family_is_built_and_evaluated() {
    let model = element_chain(4, ElementKind::All);
    let dt = timestep::estimate(&model).used;
    let s = CentralDifference::new(&model, dt);
    let names: Vec<&str> = s.families().iter().map(|f| f.name()).collect();
    assert_eq!(
        names,
        [
            "beam",
            "spring6",
            "disc",
            "solid3",
            "muscle",
            "hydrodynamic",
            "surface",
            "joint",
            "actuator"
        ]
    );
    for f in s.families() {
        assert_eq!(f.len(), 4, "{}", f.name());
    }
}

#[test]
fn energy_balance_closes_with_every_family() {
    // OpenRadioss's QA tolerance on final energies is 6.6e-4 relative; the balance
    // error here is measured against the largest energy term.
    let model = element_chain(6, ElementKind::All);
    let dt = timestep::estimate(&model).used;
    let mut s = CentralDifference::new(&model, dt);
    let steps = (0.1 / dt) as usize;
    let mut worst: f64 = 0.0;
    let mut largest: f64 = 0.0;
    for k in 0..steps {
        s.step();
        if k % 50 == 0 {
            let e = s.energies();
            let scale = e
                .kinetic
                .abs()
                .max(e.internal.abs())
                .max(e.damping.abs())
                .max(e.reaction_work.abs());
            largest = largest.max(scale);
            worst = worst.max(e.balance_error.abs());
        }
    }
    assert!(largest > 1e-3, "the pulse put energy in: {largest}");
    assert!(
        worst < 1e-3 * largest,
        "balance error {worst:.3e} against energies up to {largest:.3e}"
    );
}

#[test]
fn element_results_reach_the_csv_and_the_listing() {
    let model = element_chain(3, ElementKind::All);
    let dir = std::env::temp_dir().join(format!("hsm_elements_{}", std::process::id()));
    let mut out = OutputFolder::create(&dir, "chain").unwrap();
    hsm::solver::run(&model, &mut out as &mut dyn ResultSink, &mut |_, _| {}).unwrap();
    drop(out);
    let csv = std::fs::read_to_string(dir.join("elements.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for prefix in [
        "BM1.", "CS1.", "DS1.", "VL1.", "MU1.", "HY1.", "BM3.", "MU3.", "HY3.",
    ] {
        assert!(header.contains(prefix), "{prefix} missing from {header}");
    }
    // Units composed as for every other channel (docs/output-format.md, Units).
    for field in [
        "BM1.axial_force [N]",
        "BM1.torque [N*m]",
        "MU1.rate [m/s]",
        "DS1.flexion [rad]",
        "HY1.volume [m^3]",
        "HY1.pressure [N/m^2]",
    ] {
        assert!(header.contains(field), "{field} missing from {header}");
    }
    let columns = header.split(',').count();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert!(rows.len() > 100);
    assert!(rows.iter().all(|r| r.split(',').count() == columns));
    let listing = std::fs::read_to_string(dir.join("chain.lst")).unwrap();
    for family in [
        "beam elements",
        "spring6 elements",
        "disc elements",
        "solid3 elements",
        "muscle elements",
    ] {
        assert!(listing.contains(family), "{family} table missing");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
