//! Text in the bitmaps, looked at pixel by pixel (issue 17: at 100 dpi decimal points
//! were drawn raised, "80·84", and letters spaced oddly, "corri dor"; at 300 dpi the
//! title was clipped at the top). The closed forms are the font's own metrics
//! (DejaVu Sans, read with ab_glyph): a glyph's ink starts at its pen position (the
//! advances and kerning of the glyphs before it) plus its left side bearing, every
//! glyph stands on one baseline at the ascent below the top of the text's box, and
//! the box is ascent - descent high (OpenType hhea metrics; the OpenType
//! specification, "hhea" and "hmtx" tables).

use ab_glyph::{Font, PxScale, ScaleFont};
use hsm::plot::canvas::{self, Canvas};
use hsm::plot::font;
use hsm::plot::text::{CrispText, measure, rasterise};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Ink coverage of `text` at `size` px in a grid from the box's top left corner.
fn ink(text: &str, size: f64) -> (usize, usize, Vec<f32>) {
    let (w, h, _) = measure(text, size);
    let (w, h) = (w.ceil() as usize + 4, h.ceil() as usize + 4);
    let mut g = vec![0.0f32; w * h];
    rasterise(text, size, |x, y, c| {
        if x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h {
            g[y as usize * w + x as usize] += c;
        }
    });
    (w, h, g)
}

/// Pen position (left edge of the advance box) of each character of `text`, then the
/// end of the last one.
fn pens(text: &str, size: f64) -> Vec<f32> {
    let f = font::face().as_scaled(PxScale::from(size as f32));
    let mut pen = 0.0;
    let mut prev = None;
    let mut out = vec![];
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(p) = prev {
            pen += f.kern(p, id);
        }
        out.push(pen);
        pen += f.h_advance(id);
        prev = Some(id);
    }
    out.push(pen); // the end of the last advance
    out
}

/// The lower edge of the ink in a column range, to a fraction of a pixel: the last
/// inked row plus its coverage against the row above it (a glyph whose foot is a
/// vertical stroke or a dot covers the last row by the fraction the baseline reaches
/// into it).
fn lower_edge(g: &[f32], w: usize, c0: usize, c1: usize) -> f32 {
    let rows: Vec<f32> = (0..g.len() / w)
        .map(|y| (c0..c1.min(w)).map(|x| g[y * w + x]).sum())
        .collect();
    let m = rows.iter().cloned().fold(0.0, f32::max);
    let last = rows.iter().rposition(|&r| r > 0.02 * m).unwrap();
    last as f32 + rows[last] / rows[last - 1].max(rows[last])
}

/// The decimal point of "80.84" at 13 px (the tick and peak label size at 100 dpi),
/// and at 14, 17 and 39 px, stands on the digits' baseline, the font's ascent below
/// the top of the box: the lower edges of the point's and the 4's ink are the baseline
/// to 0.3 px (plotters drew the point a whole pixel higher).
#[test]
fn the_decimal_point_stands_on_the_digits_baseline() {
    for size in [13.0, 14.0, 17.0, 39.0] {
        let text = "80.84";
        let (w, _, g) = ink(text, size);
        let p = pens(text, size);
        let col = |i: usize| (p[i].floor() as usize, p[i + 1].ceil() as usize);
        let edge = |(a, b): (usize, usize)| lower_edge(&g, w, a, b);
        let (point, four) = (edge(col(2)), edge(col(4)));
        let (_, _, baseline) = measure(text, size);
        println!("{size} px: baseline {baseline:.2}, lower edge of . {point:.2}, of 4 {four:.2}");
        assert!(
            (point - baseline).abs() < 0.3,
            "{size} px: the point at {point}"
        );
        assert!((four - baseline).abs() < 0.3, "{size} px: the 4 at {four}");
    }
}

/// Each letter's ink starts at its pen position plus its left side bearing (to a
/// pixel: the outline is rasterised at its sub-pixel position), so the gaps between
/// letters are the font's, not the bearing-less ones plotters drew.
#[test]
fn each_letter_starts_at_its_pen_position_plus_its_side_bearing() {
    let text = "corridor";
    let size = 13.0;
    let f = font::face().as_scaled(PxScale::from(size as f32));
    let p = pens(text, size);
    for (k, c) in text.chars().enumerate() {
        // The ink the k-th letter adds to the first k letters.
        let before: String = text.chars().take(k).collect();
        let upto: String = text.chars().take(k + 1).collect();
        let (w, _, a) = ink(&before, size);
        let (w2, h2, b) = ink(&upto, size);
        let first = (0..w2)
            .find(|&x| {
                (0..h2).any(|y| {
                    let old = if x < w && y * w + x < a.len() {
                        a[y * w + x]
                    } else {
                        0.0
                    };
                    b[y * w2 + x] - old > 0.2
                })
            })
            .unwrap();
        let bearing = f.h_side_bearing(f.glyph_id(c));
        let expected = p[k] + bearing;
        println!(
            "{c}: ink from column {first}, pen {:.2} + bearing {bearing:.2} = {expected:.2}",
            p[k]
        );
        assert!(
            (first as f32 - expected).abs() <= 1.0,
            "{c}: ink starts at {first}, the metrics put it at {expected:.2}"
        );
    }
}

/// The layout box is ascent - descent high (the font's line height at that size), and
/// no glyph of a title reaches above its top: a title drawn at the top of a 300 dpi
/// picture (63 px text) keeps the picture's top rows white.
#[test]
fn a_title_at_300_dpi_is_not_clipped_at_the_top() {
    let f = font::face().as_scaled(PxScale::from(63.0));
    let (_, h, ascent) = measure("NBDL 1635 (Ég)", 63.0);
    assert!((h - (f.ascent() - f.descent())).abs() < 1e-4);
    assert!((ascent - f.ascent()).abs() < 1e-4);
    let canvas = Canvas {
        width: 1800,
        height: 300,
        dpi: 300.0,
    };
    struct Title;
    impl canvas::Picture for Title {
        fn draw<DB: DrawingBackend>(
            &self,
            area: &plotters::drawing::DrawingArea<DB, plotters::coord::Shift>,
            canvas: &Canvas,
        ) -> Result<(), String> {
            canvas::titled(area, canvas, "NBDL 1635 15 g frontal: Ég", 21.0).map(|_| ())
        }
    }
    let rgb = canvas::render_rgb(&Title, &canvas).unwrap();
    let row_ink = |y: usize| {
        (0..canvas.width as usize)
            .filter(|&x| rgb[3 * (y * canvas.width as usize + x)] < 200)
            .count()
    };
    let inked: Vec<usize> = (0..canvas.height as usize)
        .filter(|&y| row_ink(y) > 0)
        .collect();
    println!(
        "title ink from row {} to {}",
        inked[0],
        inked.last().unwrap()
    );
    assert!(inked.len() > 30, "the title is drawn");
    assert!(inked[0] >= 2, "the title's ink reaches row {}", inked[0]);
}

/// The backend draws at the anchor it is asked for: a centred text's ink is centred
/// on the anchor to a pixel, left and right anchors put the box's edge there.
#[test]
fn text_anchors_place_the_box() {
    let mut buf = vec![255u8; 400 * 100 * 3];
    {
        let root = CrispText(BitMapBackend::with_buffer(&mut buf, (400, 100))).into_drawing_area();
        font::ensure_registered();
        let style = (font::FAMILY, 20.0)
            .into_text_style(&root)
            .pos(Pos::new(HPos::Center, VPos::Center));
        root.draw(&Text::new("HH", (200, 50), style)).unwrap();
        root.present().unwrap();
    }
    let dark = |x: usize, y: usize| buf[3 * (y * 400 + x)] < 128;
    let cols: Vec<usize> = (0..400).filter(|&x| (0..100).any(|y| dark(x, y))).collect();
    let rows: Vec<usize> = (0..100).filter(|&y| (0..400).any(|x| dark(x, y))).collect();
    let cx = 0.5 * (cols[0] + cols.last().unwrap()) as f64;
    // H is symmetric in its advance box (equal side bearings in DejaVu Sans), so its ink
    // is centred; its cap height is centred about the box's centre less half the
    // difference of ascent and cap height to descent.
    println!(
        "ink columns {}..{}, centre {cx}",
        cols[0],
        cols.last().unwrap()
    );
    assert!((cx - 200.0).abs() <= 1.0, "ink centred at {cx}");
    let f = font::face().as_scaled(PxScale::from(20.0));
    let (_, h, ascent) = measure("HH", 20.0);
    let top_of_box = 50.0 - 0.5 * h as f64;
    let baseline = top_of_box + ascent as f64;
    let bottom = *rows.last().unwrap() as f64 + 1.0;
    println!(
        "baseline {baseline:.2}, ink bottom {bottom}, descent {:.2}",
        f.descent()
    );
    assert!((bottom - baseline).abs() <= 1.0);
}
