//! CSV time histories: headers, exact values, filtering, due flags.

mod output_common;
use hsm::model::{OutputRequests, Units};
use hsm::output::{CsvWriter, ResultSink};
use hsm::state::{Due, Termination};
use output_common::*;

/// Runs the CSV writer over `states` in a directory of its own and returns the
/// four files' text.
fn run(name: &str, model: &hsm::model::Model, states: &[(u64, Due)]) -> [String; 4] {
    let dir = temp_dir(&format!("csv-{name}"));
    let mut w = CsvWriter::create(&dir).unwrap();
    w.begin(model, &summary()).unwrap();
    for &(k, due) in states {
        w.record(&state(k), due).unwrap();
    }
    w.finish(
        &state(states.last().map_or(0, |s| s.0)),
        &Termination::Normal,
    )
    .unwrap();
    ["bodies.csv", "nodes.csv", "springs.csv", "energies.csv"]
        .map(|f| std::fs::read_to_string(dir.join(f)).unwrap())
}

fn header(text: &str) -> Vec<String> {
    text.lines()
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect()
}

fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect()
}

#[test]
fn headers_name_every_column_with_its_unit() {
    let [bodies, nodes, springs, energies] = run("headers", &model(), &[(0, ALL)]);
    let h = header(&bodies);
    // Body 101 is constrained (fixed DOFs and a prescribed motion): 25 + 6 reaction columns.
    // Body 102 is free: 25 columns.
    assert_eq!(h.len(), 1 + 31 + 25);
    assert_eq!(h[0], "t [s]");
    assert_eq!(&h[1..4], ["B101.x [m]", "B101.y [m]", "B101.z [m]"]);
    assert_eq!(h[4], "B101.dx [m]");
    assert_eq!(h[7], "B101.vx [m/s]");
    assert_eq!(h[10], "B101.ax [m/s^2]");
    assert_eq!(h[13], "B101.rx [rad]");
    assert_eq!(h[16], "B101.wx [rad/s]");
    assert_eq!(h[19], "B101.alx [rad/s^2]");
    assert_eq!(
        &h[22..26],
        ["B101.qw [-]", "B101.qx [-]", "B101.qy [-]", "B101.qz [-]"]
    );
    assert_eq!(
        &h[26..32],
        [
            "B101.fx [N]",
            "B101.fy [N]",
            "B101.fz [N]",
            "B101.mx [N*m]",
            "B101.my [N*m]",
            "B101.mz [N*m]"
        ]
    );
    assert_eq!(h[32], "B102.x [m]");
    assert_eq!(h.last().unwrap(), "B102.qz [-]");
    assert!(!h.iter().any(|c| c.starts_with("B102.f")));

    assert_eq!(
        header(&nodes),
        [
            "t [s]",
            "N201.x [m]",
            "N201.y [m]",
            "N201.z [m]",
            "N201.vx [m/s]",
            "N201.vy [m/s]",
            "N201.vz [m/s]"
        ]
    );
    assert_eq!(
        header(&springs),
        [
            "t [s]",
            "S301.length [m]",
            "S301.elongation [m]",
            "S301.rate [m/s]",
            "S301.force [N]",
            "S301.damping_force [N]",
            "S301.energy [N*m]"
        ]
    );
    assert_eq!(
        header(&energies),
        [
            "t [s]",
            "E.kinetic [N*m]",
            "E.internal [N*m]",
            "E.damping [N*m]",
            "E.external_work [N*m]",
            "E.reaction_work [N*m]",
            "E.balance_error [N*m]",
            "E.relative_error [-]"
        ]
    );
}

#[test]
fn default_units_name_dimensions() {
    let mut m = model();
    m.units = Units::default();
    m.title = "default units".into();
    let [bodies, _, springs, _] = run("default-units", &m, &[(0, ALL)]);
    let h = header(&bodies);
    assert_eq!(h[0], "t [T]");
    assert_eq!(h[7], "B101.vx [L/T]");
    assert_eq!(h[10], "B101.ax [L/T^2]");
    assert_eq!(h[29], "B101.mx [F*L]");
    assert_eq!(header(&springs)[6], "S301.energy [F*L]");
}

#[test]
fn values_parse_back_exactly() {
    let [bodies, nodes, springs, energies] =
        run("values", &model(), &[(0, ALL), (7, ALL), (33, ALL)]);
    let (b, n, s, e) = (rows(&bodies), rows(&nodes), rows(&springs), rows(&energies));
    assert_eq!(b.len(), 3);
    let m = model();
    for (r, k) in [7u64, 33].iter().enumerate().map(|(i, k)| (i + 1, *k)) {
        let st = state(k);
        assert_eq!(b[r][0], st.time);
        let b0 = &st.bodies[0];
        let b1 = &st.bodies[1];
        assert_eq!(b[r][1], b0.position.x);
        assert_eq!(b[r][2], b0.position.y);
        // displacement from the initial CG (body 102 starts at z = 0.5)
        assert_eq!(b[r][32 + 5], b1.position.z - m.bodies[1].position.z);
        assert_eq!(b[r][7], b0.velocity.x);
        assert_eq!(b[r][9], 1.0 / 3.0);
        assert_eq!(b[r][10], b0.acceleration.x);
        assert_eq!(b[r][15], b0.planar_angles[2]);
        assert_eq!(b[r][18], b0.angular_velocity.z);
        assert_eq!(b[r][20], b0.angular_acceleration.y); // 1e-300 * k: tiny values survive
        let q = b1.rotation.quaternion();
        assert_eq!(&b[r][32 + 21..32 + 25], [q.w, q.i, q.j, q.k]);
        assert_eq!(b[r][26], b0.reaction_force.x);
        assert_eq!(b[r][28], -0.1 - 0.2); // 0.30000000000000004, not 0.3
        assert_eq!(b[r][30], std::f64::consts::PI);
        assert_eq!(
            n[r][1..],
            [
                st.nodes[0].position.x,
                st.nodes[0].position.y,
                0.4,
                1.0,
                2.0,
                f64::MIN_POSITIVE
            ]
        );
        let sp = &st.springs[0];
        assert_eq!(
            s[r][1..],
            [
                sp.length,
                sp.elongation,
                sp.rate,
                sp.force,
                sp.damping_force,
                sp.energy
            ]
        );
        let en = &st.energies;
        assert_eq!(
            e[r][1..7],
            [
                en.kinetic,
                en.internal,
                en.damping,
                en.external_work,
                en.reaction_work,
                en.balance_error
            ]
        );
    }
}

#[test]
fn relative_error_is_balance_error_over_largest_energy_term() {
    let [_, _, _, energies] = run("relative", &model(), &[(0, ALL), (10, ALL)]);
    let e = rows(&energies);
    // k = 0: kinetic 3, internal 4, damping 1, external -20, reaction 2: largest |.| is 20.
    assert_eq!(e[0][7], 0.5 / 20.0);
    // k = 10: kinetic 13, external work -30: largest is 30.
    assert_eq!(e[1][7], 0.5 / 30.0);
}

#[test]
fn only_states_with_csv_due_make_rows() {
    let no_csv = Due {
        csv: false,
        print: true,
        plot: true,
    };
    let [bodies, nodes, springs, energies] = run(
        "due",
        &model(),
        &[(0, ALL), (1, no_csv), (2, ALL), (3, no_csv)],
    );
    for text in [&bodies, &nodes, &springs, &energies] {
        let times: Vec<f64> = rows(text).iter().map(|r| r[0]).collect();
        assert_eq!(times, [state(0).time, state(2).time]);
    }
}

#[test]
fn output_requests_select_items_in_requested_order() {
    let mut m = model();
    m.title = "filtered".into();
    let b2 = m.bodies[1].clone();
    m.bodies.push(hsm::model::Body { id: 103, ..b2 });
    m.outputs = OutputRequests {
        bodies: Some(vec![2, 1]),
        secondary_nodes: Some(vec![]),
        springs: None,
    };
    // The fixture's states have 2 bodies: give them a third.
    let dir = temp_dir("csv-filter");
    let mut w = CsvWriter::create(&dir).unwrap();
    w.begin(&m, &summary()).unwrap();
    let mut st = state(4);
    st.bodies.push(st.bodies[1]);
    st.bodies[2].position.x = 42.0;
    w.record(&st, ALL).unwrap();
    w.finish(&st, &Termination::Normal).unwrap();
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    let bodies = read("bodies.csv");
    let h = header(&bodies);
    assert_eq!(h.len(), 1 + 25 + 25);
    assert_eq!(h[1], "B103.x [m]");
    assert_eq!(h[26], "B102.x [m]");
    assert!(!h.iter().any(|c| c.starts_with("B101")));
    assert_eq!(rows(&bodies)[0][1], 42.0);
    assert_eq!(rows(&bodies)[0][26], st.bodies[1].position.x);
    assert_eq!(read("nodes.csv"), format!("t [s]\n{:e}\n", st.time));
    assert_eq!(header(&read("springs.csv")).len(), 7);
}

#[test]
fn an_output_request_out_of_range_is_an_error_not_a_panic() {
    let mut m = model();
    m.outputs.springs = Some(vec![5]);
    let dir = temp_dir("csv-bad-request");
    let mut w = CsvWriter::create(&dir).unwrap();
    let e = w.begin(&m, &summary()).unwrap_err();
    assert!(e.to_string().contains("spring index 5"), "{e}");
}
