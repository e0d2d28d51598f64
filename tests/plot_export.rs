//! ParaView export and GIF animation of the fixture: the VTU holds every body, node and
//! outline point and every cell, the velocity of an outline point is v + w x (p - c) of
//! its body, element forces and channels are cell data, the PVD indexes every frame by
//! its time; the GIF decodes to one picture per chosen frame at the chosen delay, and
//! the pictures differ where the model moved.

mod plot_common;
use hsm::model::Vec3;
use hsm::plot::scene::Camera;
use hsm::plot::animation::{Animation, chosen_frames, delay_ms};
use hsm::plot::canvas::Canvas;
use hsm::plot::paraview::{self, KIND_FAMILY, KIND_OUTLINE};
use hsm::plot::view::View;
use image::AnimationDecoder;
use plot_common::*;

/// The numbers of the VTU DataArray named `name`.
fn array(vtu: &str, name: &str) -> Vec<f64> {
    let key = format!("Name=\"{name}\"");
    let start = vtu.find(&key).unwrap_or_else(|| panic!("no array {name}"));
    let open = start + vtu[start..].find('>').unwrap() + 1;
    let close = open + vtu[open..].find("</DataArray>").unwrap();
    vtu[open..close]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect()
}

#[test]
fn the_vtu_holds_points_cells_velocities_and_element_forces() {
    let plot = plot_file();
    let o = outlines();
    let vtu = paraview::vtu(&plot, &plot.frames[1], &o);
    // 2 bodies + 1 node + 2 outlines of 5 points; cells: 2 + 1 vertices, a spring, a
    // muscle, 2 outline polylines.
    assert!(
        vtu.contains("NumberOfPoints=\"13\" NumberOfCells=\"7\""),
        "{}",
        &vtu[..400]
    );
    let points = array(&vtu, "points");
    let v = array(&vtu, "velocity");
    assert_eq!((points.len(), v.len()), (39, 39));
    // Point 10 is the third corner (0.05, 0, 0.05) of body 2's square.
    let p = Vec3::new(points[30], points[31], points[32]);
    let c = Vec3::from(B2_MOVED);
    let expected = Vec3::new(1.0, 0.0, -0.5) + Vec3::new(0.0, 2.0, 0.0).cross(&(p - c));
    let got = Vec3::new(v[30], v[31], v[32]);
    assert!((got - expected).norm() < 1e-15, "{got} vs {expected}");
    // Body 2's own velocity, and the node's as the file gives it.
    assert_eq!(&v[3..6], &[1.0, 0.0, -0.5]);
    let kinds = array(&vtu, "kind");
    assert_eq!(
        kinds,
        vec![
            0.0,
            0.0,
            1.0,
            2.0,
            KIND_FAMILY as f64,
            KIND_OUTLINE as f64,
            KIND_OUTLINE as f64
        ]
    );
    assert_eq!(
        array(&vtu, "id"),
        vec![1.0, 2.0, 21.0, 31.0, 41.0, 1.0, 2.0]
    );
    // force: the spring's, then the muscle's main force (its first force channel).
    assert_eq!(
        array(&vtu, "force"),
        vec![0.0, 0.0, 0.0, -12.5, 250.0, 0.0, 0.0]
    );
    let length = array(&vtu, "MU.length");
    assert_eq!(length[4], c.norm());
    // Connectivity: the muscle joins point 0 (body 1) and point 1 (body 2).
    let conn = array(&vtu, "connectivity");
    assert_eq!(&conn[3..7], &[0.0, 2.0, 0.0, 1.0]);
    assert_eq!(
        array(&vtu, "offsets"),
        vec![1.0, 2.0, 3.0, 5.0, 7.0, 12.0, 17.0]
    );
    assert_eq!(
        array(&vtu, "types"),
        vec![1.0, 1.0, 1.0, 3.0, 3.0, 4.0, 4.0]
    );
}

#[test]
fn the_pvd_indexes_every_frame_by_time() {
    let plot = plot_file();
    let dir = temp_dir("paraview");
    let pvd = paraview::export(&plot, &outlines(), &dir, "two").unwrap();
    let text = std::fs::read_to_string(&pvd).unwrap();
    assert!(
        text.contains("<DataSet timestep=\"0e0\" group=\"\" part=\"0\" file=\"two_0000.vtu\"/>"),
        "{text}"
    );
    assert!(
        text.contains("<DataSet timestep=\"1e-1\" group=\"\" part=\"0\" file=\"two_0001.vtu\"/>"),
        "{text}"
    );
    for k in 0..2 {
        let vtu = std::fs::read_to_string(dir.join(format!("two_{k:04}.vtu"))).unwrap();
        assert!(vtu.ends_with("</VTKFile>\n"));
    }
}

#[test]
fn the_gif_has_one_picture_per_chosen_frame() {
    let mut plot = plot_file();
    // Frames at t = 0, 0.1, 0.2, 0.3: every 0.2 picks 0 and 2.
    for k in 2..4 {
        let mut f = plot.frames[1].clone();
        f.time = 0.1 * k as f64;
        plot.frames.push(f);
    }
    assert_eq!(chosen_frames(&plot, Some(0.2)), vec![0, 2]);
    assert_eq!(chosen_frames(&plot, None), vec![0, 1, 2, 3]);
    assert_eq!(delay_ms(10.0), 100);
    assert_eq!(
        delay_ms(30.0),
        30,
        "GIF delays are whole hundredths of a second"
    );
    let dir = temp_dir("gif");
    let path = dir.join("run.gif");
    let a = Animation {
        views: vec![View::Side],
        every: None,
        fps: 5.0,
        ghost: true,
        camera: Camera::Fixed,
    };
    let canvas = Canvas {
        width: 320,
        height: 300,
        dpi: 100.0,
    };
    assert_eq!(a.save(&plot, &outlines(), &path, &canvas).unwrap(), 4);
    let decoder = image::codecs::gif::GifDecoder::new(std::fs::File::open(&path).unwrap()).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    assert_eq!(frames.len(), 4);
    let (num, den) = frames[0].delay().numer_denom_ms();
    assert_eq!(num / den, 200);
    let inked = |f: &image::Frame| {
        f.buffer()
            .pixels()
            .filter(|p| p.0[..3] != [255, 255, 255])
            .count()
    };
    assert!(inked(&frames[0]) > 2000, "the first picture is not blank");
    let differ = frames[0]
        .buffer()
        .pixels()
        .zip(frames[1].buffer().pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        differ > 100,
        "frames 0 and 1 differ where body 2 moved: {differ} pixels"
    );
    let same = frames[1]
        .buffer()
        .pixels()
        .zip(frames[2].buffer().pixels())
        .filter(|(a, b)| a != b)
        .count();
    // Frames 1 and 2 show the same pose: only the time in the title differs.
    assert!(same < differ, "{same} vs {differ}");
}
