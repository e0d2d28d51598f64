//! hsm-plot configuration pictures, looked at pixel by pixel: a frame is not blank,
//! each body's centre is drawn where its coordinates and the panel's axes put it
//! (less than a pixel off along each axis: plotters draws on whole pixels), the axis scales are equal, the deformed and undeformed frames
//! differ where the model moved and only there, the outline follows its body's pose,
//! and the PNG file decodes to the pixels drawn.

mod plot_common;
use hsm::plot::canvas::{self, Canvas};
use hsm::plot::configuration::{BODY, Extent, Layer, OUTLINE, Panel, PanelGeometry};
use hsm::plot::font;
use hsm::plot::scene::{Camera, Scene};
use hsm::plot::sheet::{self, Compare, Sheet};
use hsm::plot::text::CrispText;
use hsm::plot::view::View;
use plot_common::*;
use plotters::prelude::*;

const CANVAS: Canvas = Canvas {
    width: 900,
    height: 700,
    dpi: 100.0,
};

/// Draws a sheet into a buffer; returns the pixels and each panel's geometry.
fn render(s: &Sheet) -> (Pixels, Vec<PanelGeometry>) {
    font::ensure_registered();
    let mut rgb = vec![0u8; (CANVAS.width * CANVAS.height * 3) as usize];
    let geometry = {
        // The backend hsm-plot draws bitmaps with (its own text layout).
        let root = CrispText(BitMapBackend::with_buffer(
            &mut rgb,
            (CANVAS.width, CANVAS.height),
        ))
        .into_drawing_area();
        root.fill(&WHITE).unwrap();
        let g = s.draw_with_geometry(&root, &CANVAS).unwrap();
        root.present().unwrap();
        g
    };
    (
        Pixels {
            width: CANVAS.width,
            height: CANVAS.height,
            rgb,
        },
        geometry,
    )
}

fn rgb(c: RGBColor) -> [u8; 3] {
    [c.0, c.1, c.2]
}

#[test]
fn each_body_centre_is_drawn_where_its_coordinates_put_it() {
    let plot = plot_file();
    let mut s = sheet::configuration(
        &plot,
        &outlines(),
        0.1,
        &[View::Side],
        Compare::None,
        0,
        Camera::Fixed,
    )
    .unwrap();
    s.key.clear(); // its body dot is no body (tests/plot_defaults.rs looks at the key)
    let (px, g) = render(&s);
    let g = g[0];
    // Equal axis scales: the same pixels per metre across and up (to the rounding
    // of the plotting area to whole pixels).
    assert!(
        (g.scale.0 / g.scale.1 - 1.0).abs() < 2e-3,
        "scales {:?}",
        g.scale
    );
    let mut found = px.clusters(rgb(BODY), 10.0);
    found.sort_by(|a, b| a.1.total_cmp(&b.1)); // top first: body 2 is higher
    assert_eq!(found.len(), 2, "{found:?}");
    // Side view: page (u, v) = (x, z).
    for (cluster, (x, z)) in found.iter().zip([(B2_MOVED[0], B2_MOVED[2]), (0.0, 0.0)]) {
        let (ex, ey) = g.pixel(x, z);
        let (dx, dy) = (cluster.0 - ex, cluster.1 - ey);
        println!(
            "body at ({x}, {z}): drawn at ({:.2}, {:.2}), expected ({ex:.2}, {ey:.2}): off by ({dx:.2}, {dy:.2}) px",
            cluster.0, cluster.1
        );
        // plotters puts a point on a whole pixel: off by less than one along each axis.
        assert!(dx.abs() < 1.0 && dy.abs() < 1.0, "({dx}, {dy}) px");
        assert!(cluster.2 > 30, "a filled marker, {} pixels", cluster.2);
    }
}

#[test]
fn the_frame_is_not_blank_and_shows_every_kind_of_item() {
    let plot = plot_file();
    let views = [View::Side, View::Front, View::Top, View::OBLIQUE];
    let s = sheet::configuration(
        &plot,
        &outlines(),
        0.1,
        &views,
        Compare::Superpose,
        0,
        Camera::Fixed,
    )
    .unwrap();
    assert_eq!(s.panels.len(), 4);
    let (px, _) = render(&s);
    let inked = px.inked() as f64 / (CANVAS.width * CANVAS.height) as f64;
    println!("inked fraction {inked:.3}");
    assert!(inked > 0.03, "{inked}");
    // Body markers in every panel, outlines and the grey undeformed configuration.
    assert!(px.clusters(rgb(BODY), 10.0).len() >= 6);
    let count = |c: [u8; 3]| px.rgb.chunks(3).filter(|p| *p == c).count();
    assert!(count(rgb(OUTLINE)) > 100, "outline pixels");
    assert!(
        count(rgb(hsm::plot::configuration::UNDEFORMED)) > 100,
        "undeformed pixels"
    );
    assert!(
        count(rgb(hsm::plot::configuration::FAMILY_COLOURS[4])) > 20,
        "muscle pixels"
    );
}

/// One side-view panel of one scene in a fixed extent.
fn single(scene: Scene, extent: Extent) -> Sheet {
    Sheet {
        title: "t".into(),
        unit: "m".into(),
        panels: vec![Panel {
            view: View::Side,
            layers: vec![(scene, Layer::Model)],
            caption: "side".into(),
            extent: Some(extent),
        }],
        columns: 1,
        key: vec![],
    }
}

#[test]
fn deformed_and_undeformed_differ_where_the_model_moved_and_only_there() {
    let plot = plot_file();
    let o = outlines();
    let extent = Extent {
        u: (-0.3, 0.5),
        v: (-0.25, 0.65),
    };
    let (a, g) = render(&single(Scene::undeformed(&plot, &o), extent));
    let (b, _) = render(&single(Scene::of_frame(&plot, &plot.frames[1], &o), extent));
    let g = g[0];
    let diff: Vec<(u32, u32)> = (0..CANVAS.height)
        .flat_map(|y| (0..CANVAS.width).map(move |x| (x, y)))
        .filter(|&(x, y)| a.at(x, y) != b.at(x, y))
        .collect();
    assert!(diff.len() > 200, "{} pixels differ", diff.len());
    let near = |p: (f64, f64), r: f64| {
        diff.iter()
            .filter(|d| (d.0 as f64 - p.0).hypot(d.1 as f64 - p.1) < r)
            .count()
    };
    // Body 2 left its place and arrived at its new one.
    assert!(near(g.pixel(B2_START[0], B2_START[2]), 5.0) > 20);
    assert!(near(g.pixel(B2_MOVED[0], B2_MOVED[2]), 5.0) > 20);
    // Body 1 and its outline below it (z < -0.03: nothing else is there) did not move.
    let (_, y_cut) = g.pixel(0.0, -0.03);
    let below = diff.iter().filter(|d| d.1 as f64 > y_cut).count();
    assert_eq!(below, 0, "pixels differ below z = -0.03");
    assert_eq!(near(g.pixel(0.0, 0.0), 3.0), 0);
}

#[test]
fn an_outline_corner_follows_its_body_pose() {
    // Corner (0.05, 0, 0.05) of body 2's square at c + R p0 in frame 1.
    let plot = plot_file();
    let s = Scene::of_frame(&plot, &plot.frames[1], &outlines());
    let corner = s.outlines[1][2];
    let c = nalgebra::Vector3::from(B2_MOVED);
    let expected = c + turn() * nalgebra::Vector3::new(0.05, 0.0, 0.05);
    assert!((corner - expected).norm() < 1e-15, "{corner} vs {expected}");
    // Rotation by +30 deg about y turns +z towards +x: x = 0.2 + 0.05 (cos + sin).
    let (s30, c30) = (0.5f64, 3f64.sqrt() / 2.0);
    assert!((corner.x - (0.2 + 0.05 * (c30 + s30))).abs() < 1e-15);
    assert!((corner.z - (0.45 + 0.05 * (c30 - s30))).abs() < 1e-15);
}

#[test]
fn the_png_file_decodes_to_the_pixels_drawn() {
    let plot = plot_file();
    let s = sheet::configuration(
        &plot,
        &outlines(),
        0.1,
        &[View::Side, View::Top],
        Compare::Beside,
        0,
        Camera::Fixed,
    )
    .unwrap();
    let dir = temp_dir("png");
    let path = dir.join("config.png");
    canvas::save(&s, &path, &CANVAS).unwrap();
    let decoded = image::open(&path).unwrap().to_rgb8();
    assert_eq!(decoded.dimensions(), (CANVAS.width, CANVAS.height));
    let (px, g) = render(&s);
    assert_eq!(g.len(), 4, "undeformed and deformed panels for each view");
    assert!(
        decoded.as_raw() == &px.rgb,
        "the PNG holds the drawn pixels"
    );
    // Beside: the undeformed side panel shows body 2 at its start.
    let found = px.clusters(rgb(BODY), 10.0);
    let (ex, ey) = g[0].pixel(B2_START[0], B2_START[2]);
    assert!(
        found.iter().any(|c| (c.0 - ex).hypot(c.1 - ey) < 1.0),
        "{found:?} vs ({ex}, {ey})"
    );
}

#[test]
fn a_sheet_has_a_panel_per_time_with_one_scale() {
    let plot = plot_file();
    let s = sheet::sheet(
        &plot,
        &outlines(),
        &[0.0, 0.1],
        &[View::Side, View::Front],
        true,
        Camera::Fixed,
    )
    .unwrap();
    assert_eq!(s.panels.len(), 4);
    assert_eq!(s.columns, 2);
    assert!(
        s.panels[1].caption.contains("t = 0.1 s"),
        "{}",
        s.panels[1].caption
    );
    let (_, g) = render(&s);
    for p in &g {
        assert!(
            (p.scale.0 / g[0].scale.0 - 1.0).abs() < 5e-3,
            "{:?} vs {:?}",
            p.scale,
            g[0].scale
        );
    }
    // Panels of one view show the same extent: the motion reads against fixed axes.
    assert_eq!(g[0].shown, g[1].shown);
    // A time outside the run is refused with the run's span.
    let e = sheet::sheet(
        &plot,
        &outlines(),
        &[0.5],
        &[View::Side],
        true,
        Camera::Fixed,
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("outside the run's frames (0 to 0.1 s)"),
        "{e}"
    );
}

#[test]
fn the_oblique_view_draws_far_lines_fainter() {
    // Two equal squares, one 0.2 in front of the page plane (y = -0.2, nearer the
    // observer of the side-on oblique view, azimuth 0 and elevation 0) and one 0.2 behind.
    // The nearer is drawn at intensity 1 (the outline colour itself), the farther at 0.3:
    // 255 - (255 - c) 0.3 for each colour component c.
    let mut plot = plot_file();
    plot.springs.clear();
    plot.families.clear();
    plot.nodes.clear();
    plot.bodies[0].position = nalgebra::Vector3::new(0.0, -0.2, 0.0);
    plot.bodies[1].position = nalgebra::Vector3::new(0.4, 0.2, 0.0);
    let mut o = outlines();
    o.attachments[0].shape = 1; // both the square around the centre
    let scene = Scene::undeformed(&plot, &o);
    let s = Sheet {
        title: String::new(),
        unit: "m".into(),
        panels: vec![Panel {
            view: View::Oblique {
                azimuth: 0.0,
                elevation: 0.0,
            },
            layers: vec![(scene, Layer::Model)],
            caption: String::new(),
            extent: None,
        }],
        columns: 1,
        key: vec![],
    };
    let (px, g) = render(&s);
    let g = g[0];
    let far = {
        let f = |c: u8| (255.0 - (255.0 - c as f64) * 0.3).round() as u8;
        [f(OUTLINE.0), f(OUTLINE.1), f(OUTLINE.2)]
    };
    // Count each colour in a box around each square (page u = x, v = z).
    let count = |u0: f64, colour: [u8; 3]| {
        let (x0, y0) = g.pixel(u0 - 0.06, 0.06);
        let (x1, y1) = g.pixel(u0 + 0.06, -0.06);
        (y0 as u32..y1 as u32)
            .flat_map(|y| (x0 as u32..x1 as u32).map(move |x| (x, y)))
            .filter(|&(x, y)| px.at(x, y) == colour)
            .count()
    };
    let (near_dark, near_faint) = (count(0.0, rgb(OUTLINE)), count(0.0, far));
    let (far_dark, far_faint) = (count(0.4, rgb(OUTLINE)), count(0.4, far));
    println!(
        "near square: {near_dark} dark, {near_faint} faint; far square: {far_dark} dark, {far_faint} faint"
    );
    assert!(near_dark > 100 && near_faint == 0);
    assert!(far_faint > 100 && far_dark == 0);
}
