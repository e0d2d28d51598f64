//! ParaView export and GIF animation of the fixture: the VTU holds every body, node and
//! outline point and every cell, the velocity of an outline point is v + w x (p - c) of
//! its body, element forces and channels are cell data, the PVD indexes every frame by
//! its time; the GIF decodes to one picture per chosen frame at the chosen delay, and
//! the pictures differ where the model moved.

mod plot_common;
use hsm::model::Vec3;
use hsm::plot::animation::{Animation, chosen_frames, delay_ms};
use hsm::plot::canvas::Canvas;
use hsm::plot::paraview::{self, Encoding, KIND_FAMILY, KIND_OUTLINE};
use hsm::plot::scene::Camera;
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
    // muscle, 2 x 4 outline segments (VTK_LINE, which meshio reads; it dropped
    // polylines).
    assert!(
        vtu.contains("NumberOfPoints=\"13\" NumberOfCells=\"13\""),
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
        vec![0.0, 0.0, 1.0, 2.0, KIND_FAMILY as f64,]
            .into_iter()
            .chain([KIND_OUTLINE as f64; 8])
            .collect::<Vec<_>>()
    );
    assert_eq!(
        array(&vtu, "id"),
        [1.0, 2.0, 21.0, 31.0, 41.0]
            .into_iter()
            .chain([1.0; 4])
            .chain([2.0; 4])
            .collect::<Vec<_>>()
    );
    // force: the spring's, then the muscle's main force (its first force channel).
    assert_eq!(
        array(&vtu, "force"),
        [0.0, 0.0, 0.0, -12.5, 250.0]
            .into_iter()
            .chain([0.0; 8])
            .collect::<Vec<_>>()
    );
    // Displacement from t = 0: body 2's centre moved from B2_START to B2_MOVED; the
    // corner of its square (point 10, (0.05, 0, 0.05) from the centre) by c + R p0 -
    // (c0 + p0).
    let d = array(&vtu, "displacement");
    let moved = Vec3::from(B2_MOVED) - Vec3::from(B2_START);
    assert!((Vec3::new(d[3], d[4], d[5]) - moved).norm() < 1e-15);
    let p0 = Vec3::new(0.05, 0.0, 0.05);
    let corner = Vec3::from(B2_MOVED) + turn() * p0 - (Vec3::from(B2_START) + p0);
    assert!((Vec3::new(d[30], d[31], d[32]) - corner).norm() < 1e-15);
    assert_eq!(&d[0..3], &[0.0, 0.0, 0.0], "body 1 does not move");
    let length = array(&vtu, "MU.length");
    assert_eq!(length[4], c.norm());
    // Connectivity: the muscle joins point 0 (body 1) and point 1 (body 2).
    let conn = array(&vtu, "connectivity");
    assert_eq!(&conn[3..7], &[0.0, 2.0, 0.0, 1.0]);
    assert_eq!(&conn[7..9], &[3.0, 4.0], "the first outline segment");
    assert_eq!(
        array(&vtu, "offsets"),
        (1..=3)
            .chain((5..=23).step_by(2))
            .map(|x| x as f64)
            .collect::<Vec<_>>()
    );
    assert_eq!(
        array(&vtu, "types"),
        [1.0, 1.0, 1.0]
            .into_iter()
            .chain([3.0; 10])
            .collect::<Vec<_>>()
    );
}

#[test]
fn the_pvd_indexes_every_frame_by_time() {
    let plot = plot_file();
    let dir = temp_dir("paraview");
    let pvd = paraview::export(&plot, &outlines(), &dir, "two", Encoding::Ascii).unwrap();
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

/// A reader of VTK XML unstructured grids with appended raw data, written from the
/// file format's description ("VTK File Formats", XML formats: `AppendedData`
/// `encoding="raw"` starts with `_`; each DataArray's `offset` counts bytes from
/// there; an uncompressed array is a `header_type` (UInt64) byte count and its
/// little-endian values; a compressed one (`compressor="vtkZLibDataCompressor"`) a
/// header of block count, uncompressed block size, size of the last block and each
/// block's compressed size, all UInt64, then the zlib streams). It knows nothing of
/// hsm's writer.
mod vtk_spec_reader {
    use std::collections::HashMap;
    use std::io::Read;

    fn attribute(tag: &str, name: &str) -> Option<String> {
        let key = format!(" {name}=\"");
        let i = tag.find(&key)? + key.len();
        Some(tag[i..i + tag[i..].find('"')?].to_string())
    }

    fn u64_at(b: &[u8], at: usize) -> usize {
        u64::from_le_bytes(b[at..at + 8].try_into().unwrap()) as usize
    }

    /// Every DataArray of the piece: name -> (type, values as f64).
    pub fn read(file: &[u8]) -> HashMap<String, (String, Vec<f64>)> {
        let marker = b"<AppendedData encoding=\"raw\">";
        let at = file
            .windows(marker.len())
            .position(|w| w == marker)
            .expect("appended data");
        let xml = std::str::from_utf8(&file[..at]).unwrap();
        let underscore = at + file[at..].iter().position(|&c| c == b'_').unwrap() + 1;
        let data = &file[underscore..];
        let compressed = xml.contains("compressor=\"vtkZLibDataCompressor\"");
        assert!(xml.contains("header_type=\"UInt64\""));
        let mut out = HashMap::new();
        for piece in xml.split("<DataArray").skip(1) {
            let tag = &piece[..piece.find('>').unwrap()];
            let Some(offset) = attribute(tag, "offset") else {
                continue; // the ASCII TimeValue
            };
            let offset: usize = offset.parse().unwrap();
            let name = attribute(tag, "Name").unwrap();
            let kind = attribute(tag, "type").unwrap();
            let bytes: Vec<u8> = if compressed {
                let blocks = u64_at(data, offset);
                let mut sizes = vec![];
                for k in 0..blocks {
                    sizes.push(u64_at(data, offset + 8 * (3 + k)));
                }
                let mut at = offset + 8 * (3 + blocks);
                let mut raw = vec![];
                for s in sizes {
                    flate2::read::ZlibDecoder::new(&data[at..at + s])
                        .read_to_end(&mut raw)
                        .unwrap();
                    at += s;
                }
                let (block, last) = (u64_at(data, offset + 8), u64_at(data, offset + 16));
                if blocks > 0 {
                    assert_eq!(
                        raw.len(),
                        block * (blocks - 1) + last,
                        "{name}: block sizes"
                    );
                }
                raw
            } else {
                let n = u64_at(data, offset);
                data[offset + 8..offset + 8 + n].to_vec()
            };
            let values = match kind.as_str() {
                "Float64" => bytes
                    .chunks(8)
                    .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
                    .collect(),
                "Int64" => bytes
                    .chunks(8)
                    .map(|c| i64::from_le_bytes(c.try_into().unwrap()) as f64)
                    .collect(),
                "UInt8" => bytes.iter().map(|&b| b as f64).collect(),
                t => panic!("{name}: type {t}"),
            };
            out.insert(name, (kind, values));
        }
        out
    }
}

/// The binary and compressed VTU files hold, bit for bit, the values of the ASCII one
/// (whose numbers are the shortest decimals that read back to the same doubles), read
/// by the spec reader above; a frame with more than one zlib block (an array over
/// 32768 bytes) reads back whole.
#[test]
fn binary_and_compressed_vtu_files_read_back_by_the_vtk_format_hold_the_ascii_values() {
    let plot = plot_file();
    let o = outlines();
    let frame = &plot.frames[1];
    let text = paraview::vtu(&plot, frame, &o);
    let g = paraview::grid(&plot, frame, &o);
    for compress in [false, true] {
        let file = paraview::appended(&g, compress);
        let arrays = vtk_spec_reader::read(&file);
        for name in [
            "velocity",
            "angular_velocity",
            "displacement",
            "body",
            "kind",
            "id",
            "force",
            "MU.force",
            "MU.length",
            "points",
            "connectivity",
            "offsets",
            "types",
        ] {
            let (_, v) = &arrays[name];
            assert_eq!(v, &array(&text, name), "{name}, compressed {compress}");
        }
    }
    // Many blocks: a synthetic grid with 10000 points (240 kB of coordinates).
    let mut big = g.clone();
    let n = 10_000;
    big.coordinates = paraview::Values::Float64 {
        components: 3,
        v: (0..3 * n).map(|i| (i as f64).sqrt()).collect(),
    };
    let arrays = vtk_spec_reader::read(&paraview::appended(&big, true));
    let (_, v) = &arrays["points"];
    assert_eq!(v.len(), 3 * n);
    assert!(v.iter().enumerate().all(|(i, x)| *x == (i as f64).sqrt()));
}

/// The export writes compressed files by default, a fraction of the ASCII size.
#[test]
fn the_compressed_export_is_smaller_than_the_ascii_one() {
    let plot = plot_file();
    let dir = temp_dir("paraview-sizes");
    let size = |e: Encoding, name: &str| {
        paraview::export(&plot, &outlines(), &dir, name, e).unwrap();
        std::fs::metadata(dir.join(format!("{name}_0001.vtu")))
            .unwrap()
            .len()
    };
    let (a, c) = (size(Encoding::Ascii, "a"), size(Encoding::Compressed, "c"));
    println!("ASCII {a} bytes, compressed {c} bytes");
    assert!(c < a, "{c} >= {a}");
    assert_eq!(Encoding::default(), Encoding::Compressed);
}
