//! One panel of a configuration picture: the model in one view, its deformed
//! configuration over (or without) the undeformed one, axes with equal scales labelled
//! in the deck's length unit.

use super::canvas::{Canvas, text_of};
use super::font::FAMILY;
use super::scene::{LineKind, Scene};
use super::view::{Projection, View, intensity};
use crate::elements::registry::{ELEMENT_FAMILIES, ELEMENT_FAMILY_COUNT, FamilyKind};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Colour of body centres (unique in the picture, so tests can find them): Okabe-Ito
/// vermillion.
pub const BODY: RGBColor = RGBColor(213, 94, 0);
/// Secondary nodes: Okabe-Ito blue.
pub const NODE: RGBColor = RGBColor(0, 114, 178);
pub const SPRING: RGBColor = colour_of(FamilyKind::Spring);
pub const OUTLINE: RGBColor = RGBColor(25, 25, 25);
/// Everything of the undeformed configuration when drawn under the deformed one.
pub const UNDEFORMED: RGBColor = RGBColor(185, 185, 185);

/// A family's colour (`FamilyInfo::colour`).
pub const fn colour_of(kind: FamilyKind) -> RGBColor {
    let [r, g, b] = kind.info().colour;
    RGBColor(r, g, b)
}

/// Element families in `plotfile::FAMILIES` order (the registry's, without the springs).
pub const FAMILY_COLOURS: [RGBColor; ELEMENT_FAMILY_COUNT] = {
    let mut out = [RGBColor(0, 0, 0); ELEMENT_FAMILY_COUNT];
    let mut i = 0;
    while i < ELEMENT_FAMILY_COUNT {
        out[i] = colour_of(ELEMENT_FAMILIES[i]);
        i += 1;
    }
    out
};

/// How a configuration is drawn in a panel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layer {
    /// In colour.
    Model,
    /// In light grey, under the others.
    Ghost,
}

/// A rectangle of page coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extent {
    pub u: (f64, f64),
    pub v: (f64, f64),
}

impl Extent {
    /// The page extent of the scenes in a view, None if there is nothing to draw.
    pub fn of<'a>(scenes: impl IntoIterator<Item = &'a Scene>, p: &Projection) -> Option<Extent> {
        let mut e: Option<Extent> = None;
        for s in scenes {
            for q in s.points() {
                let (u, v) = p.page(q);
                if !(u.is_finite() && v.is_finite()) {
                    continue;
                }
                e = Some(match e {
                    None => Extent {
                        u: (u, u),
                        v: (v, v),
                    },
                    Some(x) => Extent {
                        u: (x.u.0.min(u), x.u.1.max(u)),
                        v: (x.v.0.min(v), x.v.1.max(v)),
                    },
                });
            }
        }
        e
    }

    pub fn union(self, o: Extent) -> Extent {
        Extent {
            u: (self.u.0.min(o.u.0), self.u.1.max(o.u.1)),
            v: (self.v.0.min(o.v.0), self.v.1.max(o.v.1)),
        }
    }

    /// Widened by `fraction` of its larger side on every side (and never empty).
    pub fn padded(self, fraction: f64) -> Extent {
        let size = (self.u.1 - self.u.0).max(self.v.1 - self.v.0);
        let pad = if size > 0.0 { fraction * size } else { 1.0 };
        Extent {
            u: (self.u.0 - pad, self.u.1 + pad),
            v: (self.v.0 - pad, self.v.1 + pad),
        }
    }

    fn centre(&self) -> (f64, f64) {
        (0.5 * (self.u.0 + self.u.1), 0.5 * (self.v.0 + self.v.1))
    }
}

/// One panel: scenes in one view, a caption.
#[derive(Debug, Clone)]
pub struct Panel {
    pub view: View,
    pub layers: Vec<(Scene, Layer)>,
    pub caption: String,
    /// Page extent to show; None: the layers' own.
    pub extent: Option<Extent>,
}

impl Panel {
    /// The page extent the panel must show: its own, or its layers' with a margin.
    pub fn extent(&self) -> Extent {
        let p = self.view.projection();
        self.extent
            .or_else(|| Extent::of(self.layers.iter().map(|l| &l.0), &p).map(|e| e.padded(0.06)))
            .unwrap_or(Extent {
                u: (-1.0, 1.0),
                v: (-1.0, 1.0),
            })
    }
}

/// Where a panel's plotting area is on the picture and what it shows: pixel of the
/// page point (u, v) is (left + (u - u.0) * scale, top + (v.1 - v) * scale).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PanelGeometry {
    pub left: f64,
    pub top: f64,
    /// Pixels per length unit along the page's horizontal and vertical axes (equal
    /// up to the rounding of the plotting area to whole pixels).
    pub scale: (f64, f64),
    pub shown: Extent,
}

impl PanelGeometry {
    pub fn pixel(&self, u: f64, v: f64) -> (f64, f64) {
        (
            self.left + (u - self.shown.u.0) * self.scale.0,
            self.top + (self.shown.v.1 - v) * self.scale.1,
        )
    }
}

/// Sizes of the frame around a panel's plotting area, in pixels.
struct Frame {
    margin: u32,
    x_labels: u32,
    y_labels: u32,
}

fn frame(canvas: &Canvas) -> Frame {
    Frame {
        margin: canvas.px(8.0),
        x_labels: canvas.px(42.0),
        y_labels: canvas.px(62.0),
    }
}

/// Plotting-area size of a panel drawn in an area of `dim` pixels below its caption.
pub fn plotting_size(dim: (u32, u32), canvas: &Canvas) -> (f64, f64) {
    let f = frame(canvas);
    let w = dim.0 as f64 - (2 * f.margin + f.y_labels) as f64;
    let h = dim.1 as f64 - (2 * f.margin + f.x_labels) as f64;
    (w.max(1.0), h.max(1.0))
}

/// Caption text size of a panel.
pub fn caption_size(canvas: &Canvas) -> f64 {
    canvas.text(17.0)
}

/// The area left for a panel's chart under its caption; a caption wider than the
/// area is drawn smaller, down to 11 px at 100 dpi, and cut with an ellipsis below
/// that (text under 11 px does not read).
pub fn under_caption<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    canvas: &Canvas,
    caption: &str,
) -> Result<DrawingArea<DB, Shift>, String> {
    // Cut to a readable line first: the fitting below measures the text once per
    // character it drops (a plot file's 10 MB title took it minutes, issue 18).
    let caption = &crate::limits::printable(caption, crate::limits::ECHO_CHARS);
    let nominal = caption_size(canvas);
    let smallest = canvas.text(11.0);
    let room = area.dim_in_pixel().0 as f64 - canvas.text(8.0);
    let width = |text: &str, size: f64| {
        area.estimate_text_size(text, &(FAMILY, size).into_text_style(area))
            .map_or(0.0, |(w, _)| w as f64)
    };
    let w = width(caption, nominal);
    let (text, size) = if w <= room || w == 0.0 {
        (caption.to_string(), nominal)
    } else if w * smallest / nominal <= room {
        (caption.to_string(), nominal * room / w)
    } else {
        let mut chars: Vec<char> = caption.chars().collect();
        let mut text = caption.to_string();
        while chars.len() > 1 && width(&text, smallest) > room {
            chars.pop();
            text = format!("{}...", chars.iter().collect::<String>().trim_end());
        }
        (text, smallest)
    };
    // The caption's row keeps its nominal height, so that panels line up.
    let row = area
        .estimate_text_size("Xg", &(FAMILY, nominal).into_text_style(area))
        .map_or(0, |(_, h)| h);
    let pad = (row / 2).min(5) as i32;
    let style = (FAMILY, size)
        .into_text_style(area)
        .pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ));
    let (w, _) = area.dim_in_pixel();
    area.draw(&Text::new(
        text,
        (w as i32 / 2, pad + row as i32 / 2),
        style,
    ))
    .map_err(text_of)?;
    Ok(area.split_vertically(2 * pad + row as i32).1)
}

/// An extent the axes can be drawn over: finite, of positive length, and within
/// `limits::MAX_COORDINATE` of the origin. Beyond that the axis's tick search never ends
/// (a span that overflows to infinity, issue 18) or its ticks cannot be told apart.
pub fn drawable(shown: &Extent, caption: &str) -> Result<(), String> {
    let limit = crate::limits::MAX_COORDINATE;
    let ends = [shown.u.0, shown.u.1, shown.v.0, shown.v.1];
    let ok = ends.iter().all(|x| x.is_finite() && x.abs() <= limit)
        && shown.u.1 > shown.u.0
        && shown.v.1 > shown.v.0;
    if ok {
        return Ok(());
    }
    Err(format!(
        "panel `{}`: the picture would span {:e} to {:e} across and {:e} to {:e} up (length units): positions beyond {limit:e} from the origin cannot be drawn (a run gone unstable?): draw a time before they appear",
        crate::limits::printable(caption, crate::limits::ECHO_CHARS),
        shown.u.0,
        shown.u.1,
        shown.v.0,
        shown.v.1
    ))
}

/// The largest scale (pixels per length unit) at which `extent` fits a plotting area.
pub fn fit_scale(extent: &Extent, size: (f64, f64)) -> f64 {
    let du = (extent.u.1 - extent.u.0).max(f64::MIN_POSITIVE);
    let dv = (extent.v.1 - extent.v.0).max(f64::MIN_POSITIVE);
    (size.0 / du).min(size.1 / dv)
}

/// Decimals that tick labels need over an axis of length `range` (about 5 ticks).
pub fn decimals(range: f64) -> usize {
    if range > 0.0 && range.is_finite() {
        (1.0 - (range / 5.0).log10().floor()).max(0.0) as usize
    } else {
        0
    }
}

/// A tick label: `decimals` decimals, trailing zeros dropped, no negative zero.
pub fn tick(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

fn shade(c: RGBColor, i: f64) -> RGBColor {
    let mix = |x: u8| (255.0 - (255.0 - x as f64) * i).round() as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// Draws a panel at `scale` pixels per length unit, centred on its extent; `area` is
/// the area under the panel's caption (`under_caption`).
pub fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    canvas: &Canvas,
    panel: &Panel,
    scale: f64,
    unit: &str,
) -> Result<PanelGeometry, String> {
    let p = panel.view.projection();
    let extent = panel.extent();
    let f = frame(canvas);
    let (w, h) = plotting_size(area.dim_in_pixel(), canvas);
    let (cu, cv) = extent.centre();
    let shown = Extent {
        u: (cu - 0.5 * w / scale, cu + 0.5 * w / scale),
        v: (cv - 0.5 * h / scale, cv + 0.5 * h / scale),
    };
    drawable(&shown, &panel.caption)?;
    let (xl, yl) = panel.view.axis_labels(unit);
    let (xd, yd) = (
        decimals(shown.u.1 - shown.u.0),
        decimals(shown.v.1 - shown.v.0),
    );
    let x_fmt = move |x: &f64| tick(*x, xd);
    let y_fmt = move |y: &f64| tick(*y, yd);
    let spacing = canvas.text(70.0);
    let mut chart = ChartBuilder::on(area)
        .margin(f.margin)
        .x_label_area_size(f.x_labels)
        .y_label_area_size(f.y_labels)
        .build_cartesian_2d(shown.u.0..shown.u.1, shown.v.0..shown.v.1)
        .map_err(text_of)?;
    chart
        .configure_mesh()
        .x_desc(xl)
        .y_desc(yl)
        .x_labels(((w / spacing) as usize).max(2))
        .y_labels(((h / (0.6 * spacing)) as usize).max(2))
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style((FAMILY, canvas.text(13.0)))
        .axis_desc_style((FAMILY, canvas.text(14.0)))
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(228, 228, 228))
        .draw()
        .map_err(text_of)?;

    // Depth range over everything in the panel, for the intensity of far lines.
    let (near, far) = panel
        .layers
        .iter()
        .flat_map(|l| l.0.points())
        .map(|q| p.depth(q))
        .filter(|d| d.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| {
            (a.min(d), b.max(d))
        });
    let cue = |c: RGBColor, pts: &[&crate::model::Vec3]| {
        if !p.depth_cue {
            return c;
        }
        let d = pts.iter().map(|q| p.depth(q)).sum::<f64>() / pts.len() as f64;
        shade(c, intensity(d, near, far))
    };
    let thin = canvas.px(1.2);
    let thick = canvas.px(1.8);
    for layer in [Layer::Ghost, Layer::Model] {
        for (scene, _) in panel.layers.iter().filter(|l| l.1 == layer) {
            let ghost = layer == Layer::Ghost;
            for line in &scene.outlines {
                for w in line.windows(2) {
                    let c = if ghost {
                        UNDEFORMED
                    } else {
                        cue(OUTLINE, &[&w[0], &w[1]])
                    };
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![p.page(&w[0]), p.page(&w[1])],
                            c.stroke_width(thin),
                        )))
                        .map_err(text_of)?;
                }
            }
            for s in &scene.segments {
                let base = match s.kind {
                    LineKind::Spring => SPRING,
                    LineKind::Element(f) => colour_of(f),
                };
                let c = if ghost {
                    UNDEFORMED
                } else {
                    cue(base, &[&s.a, &s.b])
                };
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![p.page(&s.a), p.page(&s.b)],
                        c.stroke_width(thick),
                    )))
                    .map_err(text_of)?;
            }
            let r_node = canvas.px(2.0) as i32;
            for n in &scene.nodes {
                let c = if ghost { UNDEFORMED } else { cue(NODE, &[n]) };
                chart
                    .draw_series(std::iter::once(Circle::new(p.page(n), r_node, c.filled())))
                    .map_err(text_of)?;
            }
            let r_body = canvas.px(4.0) as i32;
            for b in &scene.bodies {
                let c = if ghost { UNDEFORMED } else { BODY };
                chart
                    .draw_series(std::iter::once(Circle::new(p.page(b), r_body, c.filled())))
                    .map_err(text_of)?;
            }
        }
    }
    let (left, top) = chart.backend_coord(&(shown.u.0, shown.v.1));
    let (right, bottom) = chart.backend_coord(&(shown.u.1, shown.v.0));
    Ok(PanelGeometry {
        left: left as f64,
        top: top as f64,
        scale: (
            (right - left) as f64 / (shown.u.1 - shown.u.0),
            (bottom - top) as f64 / (shown.v.1 - shown.v.0),
        ),
        shown,
    })
}
