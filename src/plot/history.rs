//! Time-history plots: channels of one or more runs against time, measured curves and
//! a corridor behind them, peak values marked.

use super::canvas::{Canvas, Picture, text_of, titled};
use super::configuration::{decimals, tick};
use super::corridor::Band;
use super::font::FAMILY;
use super::series::Series;
use super::sheet::{significant, time_label};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Which extreme of each curve is marked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Peaks {
    Max,
    Min,
    /// The largest magnitude.
    Abs,
    /// Both the largest and the smallest value.
    Both,
    None,
}

impl Peaks {
    pub fn parse(s: &str) -> Result<Peaks, String> {
        Ok(match s {
            "max" => Peaks::Max,
            "min" => Peaks::Min,
            "abs" => Peaks::Abs,
            "both" => Peaks::Both,
            "none" => Peaks::None,
            _ => return Err(format!("expected max, min, abs, both or none, found '{s}'")),
        })
    }

    /// The marked samples of a curve: (t, y, whether it is a largest value).
    pub fn of(&self, s: &Series) -> Vec<(f64, f64, bool)> {
        let pick = match self {
            Peaks::Max => vec![Some(true)],
            Peaks::Min => vec![Some(false)],
            Peaks::Abs => vec![None],
            Peaks::Both => vec![Some(true), Some(false)],
            Peaks::None => vec![],
        };
        pick.into_iter()
            .filter_map(|m| {
                let (t, y) = s.peak(m)?;
                Some((t, y, m.unwrap_or(y >= 0.0)))
            })
            .collect()
    }
}

/// Colours of the runs, in order.
/// The first six as before; four more so that a 3 x 3 study's cases (hsm sweep) each
/// get their own.
/// Run curves: the Okabe-Ito palette (Okabe and Ito, Color Universal Design, 2008),
/// which readers with any common colour-vision deficiency tell apart, black and the
/// faint yellow last, then two of Paul Tol's muted colours.
pub const RUN_COLOURS: [RGBColor; 10] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(136, 34, 85),
    RGBColor(153, 153, 51),
    RGBColor(51, 34, 136),
];
/// Measured subjects: greys of four lightnesses (the runs carry the colour).
pub const MEASURED_COLOURS: [RGBColor; 4] = [
    RGBColor(110, 110, 110),
    RGBColor(150, 150, 150),
    RGBColor(80, 80, 80),
    RGBColor(175, 175, 175),
];
/// The corridor: a light warm grey, unlike every run colour.
pub const BAND: RGBColor = RGBColor(215, 200, 170);

#[derive(Debug, Clone)]
pub struct History {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub runs: Vec<Series>,
    pub measured: Vec<Series>,
    pub band: Option<Band>,
    pub peaks: Peaks,
    /// Time range shown; None: everything.
    pub x_range: Option<(f64, f64)>,
    /// Corner of the legend.
    pub legend: Corner,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    /// The corner whose legend box covers the fewest samples; the vertical range grows
    /// to make room above the curves when every corner would cover some.
    Auto,
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
}

impl Corner {
    pub fn parse(s: &str) -> Result<Corner, String> {
        Ok(match s {
            "auto" => Corner::Auto,
            "upper-left" => Corner::UpperLeft,
            "upper-right" => Corner::UpperRight,
            "lower-left" => Corner::LowerLeft,
            "lower-right" => Corner::LowerRight,
            _ => {
                return Err(format!(
                    "expected auto, upper-left, upper-right, lower-left or lower-right, found '{s}'"
                ));
            }
        })
    }

    fn position(&self) -> SeriesLabelPosition {
        match self {
            Corner::Auto | Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
}

/// A value with four significant digits.
pub fn value_label(y: f64) -> String {
    significant(y)
}

impl History {
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let curves = self.runs.iter().chain(&self.measured);
        let mut ts: Vec<f64> = curves.clone().flat_map(|s| s.t.iter().copied()).collect();
        if let Some(b) = &self.band {
            ts.extend(&b.t);
        }
        let (t0, t1) = self.x_range.unwrap_or_else(|| {
            ts.iter()
                .filter(|t| t.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &t| {
                    (a.min(t), b.max(t))
                })
        });
        let inside = |t: f64| t >= t0 && t <= t1;
        let mut ys: Vec<f64> = curves
            .flat_map(|s| {
                s.t.iter()
                    .zip(&s.y)
                    .filter(|(t, _)| inside(**t))
                    .map(|(_, y)| *y)
            })
            .collect();
        if let Some(b) = &self.band {
            for (i, &t) in b.t.iter().enumerate() {
                if inside(t) {
                    ys.push(b.lower[i]);
                    ys.push(b.upper[i]);
                }
            }
        }
        let (y0, y1) = ys
            .iter()
            .filter(|y| y.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &y| {
                (a.min(y), b.max(y))
            });
        let fix = |(a, b): (f64, f64)| {
            // A span that overflows (values near f64::MAX) would send the axis's tick
            // search into an endless loop (issue 18): the range is held to half of it.
            let half = 0.5 * f64::MAX;
            let (a, b) = (a.max(-half), b.min(half));
            if !(a.is_finite() && b.is_finite()) {
                (0.0, 1.0)
            } else if b > a {
                (a, b)
            } else {
                (a - 0.5 * a.abs().max(1.0), b + 0.5 * b.abs().max(1.0))
            }
        };
        let (t0, t1) = fix((t0, t1));
        let (y0, y1) = fix((y0, y1));
        let pad = 0.06 * (y1 - y0);
        ((t0, t1), (y0 - pad, y1 + pad))
    }
}

impl History {
    /// Every label the legend lists, in its order.
    fn legend_labels(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .band
            .iter()
            .map(|b| format!("corridor: {}", b.label))
            .collect();
        out.extend(
            self.measured
                .iter()
                .chain(&self.runs)
                .map(|s| s.label.clone()),
        );
        out
    }

    /// The legend box's size in pixels: plotters' layout (a 30 px sample column, 10 px
    /// margins, one row per label of the text's height), with 10 % to spare.
    fn legend_size<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        canvas: &Canvas,
    ) -> (f64, f64) {
        let style = (FAMILY, canvas.text(13.0)).into_text_style(area);
        let labels = self.legend_labels();
        let (mut w, mut h) = (0.0f64, 0.0);
        for l in &labels {
            let (lw, lh) = area.estimate_text_size(l, &style).unwrap_or((0, 0));
            w = w.max(lw as f64);
            h += lh as f64 + canvas.text(2.0);
        }
        let m = canvas.text(10.0);
        (1.1 * (w + canvas.text(30.0) + 3.0 * m), 1.1 * (h + 2.0 * m))
    }

    /// The legend's corner and the vertical range: the chosen corner, or with `Auto`
    /// the corner whose box (legend size plus its 10 px margin, in a plotting area of
    /// `plotting` pixels) holds the fewest samples of curves and corridor, the earliest
    /// of upper-left, upper-right, lower-left, lower-right on a tie. When every corner
    /// holds some, the range grows upwards until the legend fits above the curves.
    fn place_legend(
        &self,
        xr: (f64, f64),
        yr: (f64, f64),
        plotting: (f64, f64),
        legend: (f64, f64),
    ) -> (Corner, (f64, f64)) {
        if self.legend != Corner::Auto {
            return (self.legend, yr);
        }
        let (pw, ph) = (plotting.0.max(1.0), plotting.1.max(1.0));
        let mut points: Vec<(f64, f64)> = self
            .runs
            .iter()
            .chain(&self.measured)
            .flat_map(|s| s.t.iter().copied().zip(s.y.iter().copied()))
            .collect();
        if let Some(b) = &self.band {
            points.extend(b.t.iter().copied().zip(b.lower.iter().copied()));
            points.extend(b.t.iter().copied().zip(b.upper.iter().copied()));
        }
        points.retain(|(t, y)| t.is_finite() && y.is_finite() && *t >= xr.0 && *t <= xr.1);
        // The box's reach along each axis as fractions of the plotting area.
        let fx = ((legend.0 + 10.0) / pw).min(1.0);
        let fy = ((legend.1 + 10.0) / ph).min(1.0);
        let count = |corner: Corner, yr: (f64, f64)| {
            points
                .iter()
                .filter(|(t, y)| {
                    let u = (t - xr.0) / (xr.1 - xr.0);
                    let v = (y - yr.0) / (yr.1 - yr.0);
                    let left = u <= fx;
                    let right = u >= 1.0 - fx;
                    let top = v >= 1.0 - fy;
                    let bottom = v <= fy;
                    match corner {
                        Corner::UpperLeft | Corner::Auto => left && top,
                        Corner::UpperRight => right && top,
                        Corner::LowerLeft => left && bottom,
                        Corner::LowerRight => right && bottom,
                    }
                })
                .count()
        };
        let corners = [
            Corner::UpperLeft,
            Corner::UpperRight,
            Corner::LowerLeft,
            Corner::LowerRight,
        ];
        let best = |yr| {
            corners
                .iter()
                .map(|&c| (count(c, yr), c))
                .min_by_key(|(n, _)| *n)
                .unwrap_or((0, Corner::UpperLeft))
        };
        let (n, corner) = best(yr);
        if n == 0 || fy >= 0.9 {
            return (corner, yr);
        }
        // Room above: the top fy of the grown range lies above every sample.
        let top = points.iter().map(|p| p.1).fold(yr.0, f64::max);
        let grown = (
            yr.0,
            yr.0 + (top - yr.0) / (1.0 - fy) + 0.02 * (yr.1 - yr.0),
        );
        let (upper, c) = [Corner::UpperLeft, Corner::UpperRight]
            .iter()
            .map(|&c| (count(c, grown), c))
            .min_by_key(|(n, _)| *n)
            .unwrap_or((0, Corner::UpperLeft));
        if upper < n { (c, grown) } else { (corner, yr) }
    }
}

impl Picture for History {
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        canvas: &Canvas,
    ) -> Result<(), String> {
        let area = titled(area, canvas, &self.title, 20.0)?;
        let (xr, yr) = self.ranges();
        let (dw, dh) = area.dim_in_pixel();
        let plotting = (
            dw as f64 - (2 * canvas.px(12.0) + canvas.px(72.0)) as f64,
            dh as f64 - (2 * canvas.px(12.0) + canvas.px(46.0)) as f64,
        );
        let legend_box = self.legend_size(&area, canvas);
        let (corner, yr) = self.place_legend(xr, yr, plotting, legend_box);
        let (xd, yd) = (decimals(xr.1 - xr.0), decimals(yr.1 - yr.0));
        let x_fmt = move |x: &f64| tick(*x, xd);
        let y_fmt = move |y: &f64| tick(*y, yd);
        let mut chart = ChartBuilder::on(&area)
            .margin(canvas.px(12.0))
            .x_label_area_size(canvas.px(46.0))
            .y_label_area_size(canvas.px(72.0))
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(text_of)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .label_style((FAMILY, canvas.text(14.0)))
            .axis_desc_style((FAMILY, canvas.text(15.0)))
            .light_line_style(WHITE)
            .bold_line_style(RGBColor(220, 220, 220))
            .draw()
            .map_err(text_of)?;
        let inside = |t: f64| t >= xr.0 && t <= xr.1;
        // Legend swatches scale with the resolution like the text beside them.
        let (sw, sh) = (canvas.px(20.0) as i32, canvas.px(5.0) as i32);

        if let Some(b) = &self.band {
            let mut outline: Vec<(f64, f64)> = Vec::with_capacity(2 * b.t.len());
            for (i, &t) in b.t.iter().enumerate() {
                if inside(t) && b.upper[i].is_finite() {
                    outline.push((t, b.upper[i]));
                }
            }
            for (i, &t) in b.t.iter().enumerate().rev() {
                if inside(t) && b.lower[i].is_finite() {
                    outline.push((t, b.lower[i]));
                }
            }
            let fill = BAND.mix(0.45).filled();
            chart
                .draw_series(std::iter::once(Polygon::new(outline, fill)))
                .map_err(text_of)?
                .label(format!("corridor: {}", b.label))
                .legend(move |(x, y)| Rectangle::new([(x, y - sh), (x + sw, y + sh)], fill));
        }
        let width = canvas.px(2.2);
        let thin = canvas.px(1.3);
        let marker = canvas.px(4.0) as i32;
        let curves = self
            .measured
            .iter()
            .enumerate()
            .map(|(i, s)| (s, MEASURED_COLOURS[i % MEASURED_COLOURS.len()], thin, false))
            .chain(
                self.runs
                    .iter()
                    .enumerate()
                    .map(|(i, s)| (s, RUN_COLOURS[i % RUN_COLOURS.len()], width, true)),
            );
        for (s, colour, w, labelled) in curves {
            let style = colour.stroke_width(w);
            let points =
                s.t.iter()
                    .zip(&s.y)
                    .filter(|(t, y)| inside(**t) && y.is_finite())
                    .map(|(t, y)| (*t, *y));
            chart
                .draw_series(LineSeries::new(points, style))
                .map_err(text_of)?
                .label(s.label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + sw, y)], style));
            for (t, y, high) in self.peaks.of(s) {
                if !inside(t) {
                    continue;
                }
                let dot = EmptyElement::at((t, y)) + Circle::new((0, 0), marker, colour.filled());
                if labelled {
                    // The label beside the marker, above it for a maximum, below for a
                    // minimum, so it does not sit on the curve.
                    let text = format!("{} at {}", value_label(y), time_label(t));
                    let font = (FAMILY, canvas.text(13.0)).into_font().color(&colour);
                    let dy = if high {
                        -(canvas.px(22.0) as i32)
                    } else {
                        canvas.px(8.0) as i32
                    };
                    let label = dot + Text::new(text, (canvas.px(6.0) as i32, dy), font);
                    chart.draw_series(std::iter::once(label)).map_err(text_of)?;
                } else {
                    chart.draw_series(std::iter::once(dot)).map_err(text_of)?;
                }
            }
        }
        chart
            .configure_series_labels()
            .position(corner.position())
            .legend_area_size(canvas.px(30.0))
            .margin(canvas.px(10.0))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font((FAMILY, canvas.text(13.0)))
            .draw()
            .map_err(text_of)?;
        Ok(())
    }
}
