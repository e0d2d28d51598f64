//! What hsm-plot draws without flags (issue 17): the camera follows the model so a
//! sled run stays in the frame (and stays still when the model has a ground), the
//! configuration shows the frame where the model is farthest from its undeformed
//! shape (not the last frame of a mode's period, which is the undeformed shape), the
//! legend goes where it covers no data, unit labels of known scalings, a plain
//! two-column CSV named by its value column, colours from the Okabe-Ito palette with a
//! key on sheets. Closed forms: the mean of the bodies' displacements; sin(2 pi j / N)
//! peaks at j = N / 4; exp(-t) leaves the upper right and lower left of its plot empty;
//! 180 / pi rad = 1 deg (ISO 80000-3).

mod plot_common;
use hsm::output::plotfile::PlotFile;
use hsm::plot::canvas::{self, Canvas};
use hsm::plot::configuration::{BODY, NODE};
use hsm::plot::history::{Corner, History, Peaks, RUN_COLOURS};
use hsm::plot::key::{self, Mark};
use hsm::plot::overlay::scaled_unit;
use hsm::plot::scene::{Camera, Scene};
use hsm::plot::series::{Series, read_measured};
use hsm::plot::sheet::{self, Compare, farthest_frame};
use hsm::plot::view::View;
use nalgebra::{UnitQuaternion, Vector3};
use plot_common::*;
use plotters::prelude::*;

/// The fixture with body 1 carried along x as a sled carries T1: every frame moves
/// the whole model by (2 t / 0.1, 0, 0) metres (2 m at t = 0.1).
fn sled() -> PlotFile {
    let mut p = plot_file();
    for f in &mut p.frames {
        let d = Vector3::new(20.0 * f.time, 0.0, 0.0);
        for b in &mut f.bodies {
            b.position += d;
        }
        for n in &mut f.nodes {
            *n += d;
        }
    }
    p
}

#[test]
fn the_centre_camera_moves_with_the_mean_of_the_body_displacements() {
    let p = sled();
    let f = &p.frames[1];
    let d = Camera::Centre.displacement(&p, f).unwrap();
    // Body 1 moved (2, 0, 0); body 2 from (0, 0, 0.5) to (2.2, 0, 0.45).
    let expected: Vector3<f64> =
        0.5 * (Vector3::new(2.0, 0.0, 0.0) + Vector3::new(2.2, 0.0, -0.05));
    assert!((d - expected).norm() < 1e-15, "{d} against {expected}");
    let s = Scene::following(&p, f, &outlines(), Camera::Centre).unwrap();
    let mean = 0.5 * (s.bodies[0] + s.bodies[1]);
    let mean0 = 0.5 * (p.bodies[0].position + p.bodies[1].position);
    assert!(
        (mean - mean0).norm() < 1e-15,
        "the model's centre stays put"
    );
    assert_eq!(
        Camera::Body(1).displacement(&p, f).unwrap(),
        Vector3::new(2.0, 0.0, 0.0)
    );
    assert_eq!(Camera::Fixed.displacement(&p, f).unwrap(), Vector3::zeros());
}

#[test]
fn the_default_camera_is_fixed_when_a_body_never_moves_and_follows_the_model_otherwise() {
    assert_eq!(Camera::default_for(&plot_file()), Camera::Fixed);
    assert_eq!(Camera::default_for(&sled()), Camera::Centre);
}

/// In a sled run seen by the default camera the model fills its panel: its extent is
/// that of the model (about 0.4 m), not of its 2 m travel.
#[test]
fn a_sled_run_fills_the_panel_by_default_and_shows_its_travel_with_a_fixed_camera() {
    let p = sled();
    let span = |camera| {
        let s = sheet::sheet(&p, &outlines(), &[0.0, 0.1], &[View::Side], true, camera).unwrap();
        let e = s.panels[0].extent();
        e.u.1 - e.u.0
    };
    let (moving, fixed) = (span(Camera::default_for(&p)), span(Camera::Fixed));
    println!("side view width: {moving:.3} m moving with the model, {fixed:.3} m fixed");
    // The model alone spans x from -0.05 (outline squares of side 0.1) to 0.2 + 0.05 -
    // 0.1 = 0.15 in the camera's frame; padded by 6 % of the larger side.
    assert!(moving < 0.6, "{moving}");
    assert!(fixed > 2.0, "{fixed}");
}

/// A mode shape's plot file: frame j at sin(2 pi j / 8) times the mode; the default
/// frame is j = 2, a quarter period, where the amplitude is largest (the last frame,
/// j = 8, is the undeformed shape and looked blank).
#[test]
fn the_default_frame_of_a_mode_is_its_quarter_period() {
    let mut p = plot_file();
    let template = p.frames[0].clone();
    let b2 = p.bodies[1].position;
    p.frames = (0..=8)
        .map(|j| {
            let mut f = template.clone();
            f.time = j as f64 / 8.0;
            let s = (2.0 * std::f64::consts::PI * j as f64 / 8.0).sin();
            f.bodies[1].position = b2 + Vector3::new(0.05 * s, 0.0, 0.0);
            f.bodies[1].rotation = *UnitQuaternion::identity().quaternion();
            f
        })
        .collect();
    let f = farthest_frame(&p, Camera::default_for(&p)).unwrap();
    assert_eq!(f.time, 0.25);
    // Nothing moves: the last frame, as before.
    let mut still = plot_file();
    still.frames[1] = still.frames[0].clone();
    still.frames[1].time = 0.1;
    assert_eq!(farthest_frame(&still, Camera::Fixed).unwrap().time, 0.1);
}

fn history(runs: Vec<Series>, legend: Corner) -> History {
    History {
        title: "exp(-t)".into(),
        x_label: "t [s]".into(),
        y_label: "y [-]".into(),
        runs,
        measured: vec![],
        band: None,
        peaks: Peaks::None,
        x_range: None,
        legend,
    }
}

/// The legend box: the extent of the runs of at least 40 pixels of its border's grey
/// (160, 160, 160) along rows, its top and bottom edges (anti-aliased text has that
/// grey too, in short runs).
fn legend_box(rgb: &[u8], w: usize, h: usize) -> (usize, usize, usize, usize) {
    let grey = |x: usize, y: usize| rgb[3 * (y * w + x)..3 * (y * w + x) + 3] == [160, 160, 160];
    let mut b = (w, h, 0, 0);
    for y in 0..h {
        let mut run = 0;
        for x in 0..w {
            run = if grey(x, y) { run + 1 } else { 0 };
            if run == 40 {
                let x0 = x + 1 - 40;
                let x1 = (x..w).take_while(|&x| grey(x, y)).last().unwrap_or(x);
                b = (b.0.min(x0), b.1.min(y), b.2.max(x1), b.3.max(y));
            }
        }
    }
    b
}

#[test]
fn the_legend_goes_to_a_corner_without_data() {
    // exp(-5 t) over [0, 1]: from the upper left to the lower right.
    let t: Vec<f64> = (0..=200).map(|i| i as f64 / 200.0).collect();
    let run = Series {
        label: "a run with a long legend label".into(),
        y: t.iter().map(|t| (-5.0 * t).exp()).collect(),
        t,
    };
    let c = Canvas::default();
    let (w, h) = (c.width as usize, c.height as usize);
    let rgb = canvas::render_rgb(&history(vec![run.clone()], Corner::Auto), &c).unwrap();
    let (x0, y0, x1, y1) = legend_box(&rgb, w, h);
    println!("legend box ({x0}, {y0}) .. ({x1}, {y1}) in {w} x {h}");
    assert!(
        x0 > w / 2 && y1 < h / 2,
        "the legend is not in the upper right"
    );
    // No run-coloured pixel in the box but its own sample line (20 px long).
    let colour = [RUN_COLOURS[0].0, RUN_COLOURS[0].1, RUN_COLOURS[0].2];
    let inside = (y0..=y1)
        .flat_map(|y| (x0..=x1).map(move |x| (x, y)))
        .filter(|&(x, y)| rgb[3 * (y * w + x)..3 * (y * w + x) + 3] == colour)
        .count();
    println!("run-coloured pixels in the legend box: {inside}");
    assert!(
        inside <= 25 * 3,
        "the legend covers the curve ({inside} pixels)"
    );
    // Asked for, the upper left is where it goes, over the curve.
    let rgb = canvas::render_rgb(&history(vec![run], Corner::UpperLeft), &c).unwrap();
    let (x0, _, _, y1) = legend_box(&rgb, w, h);
    assert!(x0 < w / 4 && y1 < h / 2);
}

#[test]
fn known_scalings_name_their_unit() {
    assert_eq!(scaled_unit("rad".into(), 57.29578), "deg");
    assert_eq!(
        scaled_unit("rad/s".into(), 180.0 / std::f64::consts::PI),
        "deg/s"
    );
    assert_eq!(scaled_unit("s".into(), 1000.0), "ms");
    assert_eq!(scaled_unit("m".into(), 1000.0), "mm");
    assert_eq!(scaled_unit("m/s^2".into(), 1.0 / 9.80665), "g");
    assert_eq!(scaled_unit("N".into(), 0.001), "kN");
    assert_eq!(scaled_unit("N".into(), 2.0), "N x 2.000");
    assert_eq!(scaled_unit("N".into(), 1.0), "N");
    assert_eq!(scaled_unit(String::new(), 3.0), "x 3.000");
}

#[test]
fn a_two_column_csv_is_named_by_its_value_column() {
    let d = temp_dir("two-column");
    let f = d.join("force.csv");
    std::fs::write(&f, "time [ms],force [N]\n0,0\n1,2\n").unwrap();
    let s = read_measured(&f).unwrap();
    assert_eq!(s[0].label, "force [N]");
    assert_eq!(s[0].y, vec![0.0, 2.0]);
    // The NBDL layout names the subject over its time column, as before.
    std::fs::write(&f, "PID 1635,,PID 1636,\n0,1,0,2\n").unwrap();
    let s = read_measured(&f).unwrap();
    assert_eq!(
        (s[0].label.as_str(), s[1].label.as_str()),
        ("PID 1635", "PID 1636")
    );
}

#[test]
fn the_key_lists_what_the_model_has_in_its_colours() {
    let p = plot_file();
    let k = key::entries(&p, true, true);
    let labels: Vec<&str> = k.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "body centre",
            "secondary node",
            "springs",
            "muscles",
            "bone outlines",
            "undeformed (t = 0)"
        ]
    );
    assert_eq!((k[0].colour, k[0].mark), (BODY, Mark::Dot));
    assert_eq!((k[1].colour, k[1].mark), (NODE, Mark::Dot));
    // Okabe-Ito vermillion and blue.
    assert_eq!(BODY, RGBColor(213, 94, 0));
    assert_eq!(NODE, RGBColor(0, 114, 178));
    // Drawn: the body colour appears in the row under the panels.
    let s = sheet::configuration(
        &p,
        &outlines(),
        0.1,
        &[View::Side],
        Compare::Superpose,
        0,
        Camera::Fixed,
    )
    .unwrap();
    let c = Canvas {
        width: 900,
        height: 700,
        dpi: 100.0,
    };
    let rgb = canvas::render_rgb(&s, &c).unwrap();
    let strip = (c.height - 26)..c.height;
    let body = strip
        .flat_map(|y| (0..c.width).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let i = 3 * (y * c.width + x) as usize;
            rgb[i..i + 3] == [BODY.0, BODY.1, BODY.2]
        })
        .count();
    println!("body-coloured pixels in the key: {body}");
    assert!(body > 20, "the key's body dot");
}
