//! The peer benchmark (shared/peers/chain_problem.md): hexapod chain, N = 8, under a
//! 15 g 100 ms half-sine base pulse, against the MuJoCo RK4 reference (dt = 2e-6,
//! cross-checked in OpenSim to 3e-13 m), kept in tests/reference/peer_chain_ref_n8.csv.
//! MuJoCo's first-order Euler at dt = 1e-5 is off by 6.0e-6 m in head x, 1.2e-5 rad in
//! head rotation and 0.97 N in leg force; a second-order scheme must do better and
//! its error must fall by about four when dt halves.

use hsm::builder::hexapod_chain;
use hsm::solver::CentralDifference;

struct Reference {
    rows: Vec<[f64; 6]>,
}

fn reference() -> Reference {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/reference/peer_chain_ref_n8.csv"
    ))
    .unwrap();
    let rows = text
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3], v[4], v[5]]
        })
        .collect();
    Reference { rows }
}

/// Largest differences over the 501 rows: head x, head z, head rot y, leg force.
fn errors(dt: f64) -> [f64; 4] {
    let model = hexapod_chain(8, dt, 4001);
    let mut s = CentralDifference::new(&model, dt);
    let mut state = s.new_state();
    let every = (5e-4 / dt).round() as u64;
    let mut err = [0.0f64; 4];
    for (k, row) in reference().rows.iter().enumerate() {
        while s.step < k as u64 * every {
            s.step();
        }
        s.fill_state(&mut state);
        let head = &state.bodies[8];
        let got = [
            head.position.x,
            head.position.z,
            head.planar_angles[1],
            state.springs[0].force,
        ];
        for c in 0..4 {
            err[c] = err[c].max((got[c] - row[c + 1]).abs());
        }
    }
    err
}

#[test]
fn peer_chain_n8_matches_reference_better_than_first_order_and_converges_at_second_order() {
    let e1 = errors(1e-5);
    eprintln!(
        "dt = 1e-5: head x {:.3e} m, head z {:.3e} m, rot y {:.3e} rad, leg force {:.3e} N",
        e1[0], e1[1], e1[2], e1[3]
    );
    assert!(e1[0] < 6.0e-6 / 4.0, "head x error {:e}", e1[0]);
    assert!(e1[2] < 1.2e-5 / 4.0, "head rot y error {:e}", e1[2]);
    assert!(e1[3] < 0.97 / 4.0, "leg force error {:e}", e1[3]);
    let e2 = errors(2e-5);
    eprintln!(
        "dt = 2e-5: head x {:.3e} m, head z {:.3e} m, rot y {:.3e} rad, leg force {:.3e} N",
        e2[0], e2[1], e2[2], e2[3]
    );
    for c in [0, 2] {
        let ratio = e2[c] / e1[c];
        assert!(
            (3.0..5.5).contains(&ratio),
            "channel {c}: error ratio {ratio} for dt halving"
        );
    }
}
