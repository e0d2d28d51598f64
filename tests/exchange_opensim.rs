//! OpenSim storage files of the bodies' kinematics (src/exchange/opensim.rs): the
//! header of OpenSim's "Storage (.sto) Files" page, the deck's axes turned into
//! OpenSim's (x forward, y up, z right), metres and seconds from the unit labels, and
//! body-fixed X-Y-Z Euler angles that rebuild the rotation. Closed forms: a turn of 30
//! degrees about the deck's y (left) axis is a turn of -30 degrees about OpenSim's z
//! (right) axis; Rx(a) Ry(b) Rz(c) gives back (a, b, c).

mod plot_common;
use hsm::exchange::opensim::{body_kinematics, euler_xyz, to_opensim_axes};
use nalgebra::{Rotation3, Vector3};
use plot_common::*;

#[test]
fn euler_angles_rebuild_the_rotation() {
    for (a, b, c) in [(0.3, -0.4, 1.1), (-2.0, 1.2, 0.2), (0.0, 0.0, 0.0)] {
        let r = Rotation3::from_axis_angle(&Vector3::x_axis(), a)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), b)
            * Rotation3::from_axis_angle(&Vector3::z_axis(), c);
        let e = euler_xyz(r.matrix());
        assert!(
            (e - Vector3::new(a, b, c)).norm() < 1e-12,
            "{e} for ({a}, {b}, {c})"
        );
    }
    // The change of axes is a proper rotation: deck y (left) is OpenSim -z.
    let t = to_opensim_axes();
    assert!((t.determinant() - 1.0).abs() < 1e-15);
    assert_eq!(t * Vector3::y(), -Vector3::z());
    assert_eq!(t * Vector3::z(), Vector3::y());
}

#[test]
fn the_fixture_body_kinematics_in_opensim_axes_and_units() {
    let plot = plot_file();
    // Millimetres per metre the other way: a deck in m written as m.
    let text = body_kinematics(&plot, "two", 1.0, 1.0);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        &lines[..6],
        [
            "two",
            "version=1",
            "nRows=2",
            "nColumns=13",
            "inDegrees=yes",
            "endheader"
        ]
    );
    assert_eq!(
        lines[6].split('\t').collect::<Vec<_>>(),
        [
            "time", "B1_X", "B1_Y", "B1_Z", "B1_Ox", "B1_Oy", "B1_Oz", "B2_X", "B2_Y", "B2_Z",
            "B2_Ox", "B2_Oy", "B2_Oz"
        ]
    );
    let row: Vec<f64> = lines[8].split('\t').map(|x| x.parse().unwrap()).collect();
    assert_eq!(row.len(), 13);
    assert_eq!(row[0], 0.1);
    // Body 2 at (0.2, 0, 0.45) in the deck: (0.2, 0.45, 0) in OpenSim; turned 30 deg
    // about the deck's y axis: -30 deg about OpenSim's z.
    let b2 = &row[7..13];
    for (got, want) in b2
        .iter()
        .zip([B2_MOVED[0], B2_MOVED[2], 0.0, 0.0, 0.0, -30.0])
    {
        assert!((got - want).abs() < 1e-9, "{b2:?}");
    }
    // Scaled: a deck in mm and ms written in m and s.
    let text = body_kinematics(&plot, "two", 1e-3, 1e-3);
    let row: Vec<f64> = text
        .lines()
        .nth(8)
        .unwrap()
        .split('\t')
        .map(|x| x.parse().unwrap())
        .collect();
    assert!((row[0] - 1e-4).abs() < 1e-18 && (row[7] - 2e-4).abs() < 1e-15);
    assert!((row[12] + 30.0).abs() < 1e-9, "angles stay in degrees");
}

/// `hsm export RUN --opensim FILE` on a shipped run, and the error when the length
/// unit is not one hsm knows (it asks for the factor instead of assuming metres).
#[test]
fn hsm_export_writes_the_sto_file_and_asks_for_unknown_units() {
    let dir = temp_dir("export-opensim");
    let deck = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/dri_step.hsm");
    let hsm = env!("CARGO_BIN_EXE_hsm");
    let run = dir.join("run");
    let o = std::process::Command::new(hsm)
        .args([
            "run",
            deck.to_str().unwrap(),
            "-q",
            "-o",
            run.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    let sto = dir.join("out/dri.sto");
    let o = std::process::Command::new(hsm)
        .args([
            "export",
            run.to_str().unwrap(),
            "--opensim",
            sto.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("wrote"));
    let text = std::fs::read_to_string(&sto).unwrap();
    let rows = text.lines().skip(7).count();
    assert_eq!(text.lines().nth(2), Some(format!("nRows={rows}").as_str()));
    // A plot file whose length unit is a bare L.
    let hsp = run.join("dri_step.hsp");
    let bare = dir.join("bare.hsp");
    std::fs::write(
        &bare,
        std::fs::read_to_string(&hsp)
            .unwrap()
            .replace("unit length m\n", "unit length L\n"),
    )
    .unwrap();
    let o = std::process::Command::new(hsm)
        .args([
            "export",
            bare.to_str().unwrap(),
            "--opensim",
            sto.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("'L'") && e.contains("--metres-per-length-unit"),
        "{e}"
    );
}
