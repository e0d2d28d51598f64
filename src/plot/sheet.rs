//! Pictures made of configuration panels: the model at one time in several views, and
//! a sheet of frames at several times (seed 000's whiplash figure). One scale (pixels
//! per length unit) serves every panel of a picture, so lengths compare across views.

use super::canvas::{Canvas, Picture, titled};
use super::configuration::{
    Layer, Panel, PanelGeometry, draw_panel, fit_scale, plotting_size, under_caption,
};
use super::error::PlotError;
use super::key;
use super::outline::Outlines;
use super::scene::{Camera, Scene};
use super::view::View;
use crate::output::plotfile::{PlotFile, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;

/// How the undeformed configuration is shown with the deformed one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compare {
    /// In light grey under the deformed configuration.
    Superpose,
    /// In a panel of its own beside the deformed one.
    Beside,
    /// Not at all.
    None,
}

impl Compare {
    pub fn parse(s: &str) -> Result<Compare, String> {
        match s {
            "superpose" => Ok(Compare::Superpose),
            "beside" => Ok(Compare::Beside),
            "none" => Ok(Compare::None),
            _ => Err(format!("expected superpose, beside or none, found '{s}'")),
        }
    }
}

/// Panels in a grid under a title.
#[derive(Debug, Clone)]
pub struct Sheet {
    pub title: String,
    /// The deck's length unit, for the axis labels.
    pub unit: String,
    pub panels: Vec<Panel>,
    pub columns: usize,
    /// What each colour is, in a row under the panels (none when empty).
    pub key: Vec<key::Entry>,
}

impl Picture for Sheet {
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        canvas: &Canvas,
    ) -> Result<(), String> {
        self.draw_with_geometry(area, canvas).map(|_| ())
    }
}

impl Sheet {
    /// Draws the sheet and returns where each panel's plotting area is.
    pub fn draw_with_geometry<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        canvas: &Canvas,
    ) -> Result<Vec<PanelGeometry>, String> {
        let area = titled(area, canvas, &self.title, 21.0)?;
        let area = if self.key.is_empty() {
            area
        } else {
            let h = area.dim_in_pixel().1;
            let (panels, strip) = area.split_vertically(h.saturating_sub(key::height(canvas)));
            key::draw(&strip, canvas, &self.key)?;
            panels
        };
        let columns = self.columns.clamp(1, self.panels.len().max(1));
        let rows = self.panels.len().div_ceil(columns).max(1);
        let cells = area.split_evenly((rows, columns));
        let mut charts = Vec::with_capacity(self.panels.len());
        for (panel, cell) in self.panels.iter().zip(&cells) {
            charts.push(under_caption(cell, canvas, &panel.caption)?);
        }
        // The common scale: the largest at which every panel's extent fits.
        let scale = self
            .panels
            .iter()
            .zip(&charts)
            .map(|(p, c)| fit_scale(&p.extent(), plotting_size(c.dim_in_pixel(), canvas)))
            .fold(f64::INFINITY, f64::min);
        let mut out = Vec::with_capacity(self.panels.len());
        for (panel, chart) in self.panels.iter().zip(&charts) {
            out.push(draw_panel(chart, canvas, panel, scale, &self.unit)?);
        }
        Ok(out)
    }
}

/// Panels of the same view show the same page extent (the union of theirs), so a
/// motion reads against a fixed background.
pub fn share_extents(panels: &mut [Panel]) {
    for i in 0..panels.len() {
        let view = panels[i].view;
        let union = panels
            .iter()
            .filter(|p| p.view == view)
            .map(|p| p.extent())
            .reduce(|a, b| a.union(b));
        for p in panels.iter_mut().filter(|p| p.view == view) {
            p.extent = union;
        }
    }
}

/// A value with four significant digits (`-23.81`, `0.1250`, `1234`).
pub fn significant(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// A time as a short label: four significant digits at most, trailing zeros dropped
/// (`0.12`, `0.005`, `0`).
pub fn time_label(t: f64) -> String {
    let s = significant(t);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The frame nearest to time `t`; an error when `t` is outside the frames' times by
/// more than half a plot interval.
pub fn frame_at(plot: &PlotFile, t: f64) -> Result<&PlotFrame, PlotError> {
    let (first, last) = match (plot.frames.first(), plot.frames.last()) {
        (Some(a), Some(b)) => (a, b),
        _ => return Err(PlotError::Request("the plot file has no frames".into())),
    };
    let interval = if plot.frames.len() > 1 {
        (last.time - first.time) / (plot.frames.len() - 1) as f64
    } else {
        0.0
    };
    let tol = 0.5 * interval + 1e-12 * last.time.abs().max(1.0);
    if !(t >= first.time - tol && t <= last.time + tol) {
        return Err(PlotError::Request(format!(
            "time {t} is outside the run's frames ({} to {} {})",
            first.time, last.time, plot.units.time
        )));
    }
    Ok(plot
        .frames
        .iter()
        .min_by(|a, b| (a.time - t).abs().total_cmp(&(b.time - t).abs()))
        .unwrap_or(first))
}

/// The frame in which the model, as `camera` sees it, is farthest from its undeformed
/// configuration: the largest distance of a body centre or secondary node from its
/// t = 0 position, less the camera's displacement. The earliest such frame; the last
/// frame when nothing moves. (The last frame of a mode shape's period is the
/// undeformed shape again, and would show nothing.)
pub fn farthest_frame(plot: &PlotFile, camera: Camera) -> Result<&PlotFrame, PlotError> {
    let last = plot
        .frames
        .last()
        .ok_or_else(|| PlotError::Request("the plot file has no frames".into()))?;
    let mut best = (last, 0.0);
    for f in &plot.frames {
        let d = camera.displacement(plot, f).map_err(PlotError::Request)?;
        let bodies = f
            .bodies
            .iter()
            .zip(&plot.bodies)
            .map(|(b, b0)| (b.position - d - b0.position).norm());
        let nodes = f
            .nodes
            .iter()
            .zip(&plot.nodes)
            .map(|(n, n0)| (n - d - n0.position).norm());
        let far = bodies.chain(nodes).fold(0.0, f64::max);
        if far > best.1 * (1.0 + 1e-12) && far > 0.0 {
            best = (f, far);
        }
    }
    Ok(best.0)
}

/// `count` times spread evenly over the run's frames, first and last included (the last
/// alone for a count of 1).
pub fn spread_times(plot: &PlotFile, count: usize) -> Vec<f64> {
    let (Some(a), Some(b)) = (plot.frames.first(), plot.frames.last()) else {
        return vec![];
    };
    match count {
        0 | 1 => vec![b.time],
        n => (0..n)
            .map(|i| a.time + (b.time - a.time) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

pub fn title(plot: &PlotFile) -> String {
    if plot.title.is_empty() {
        plot.source.clone()
    } else {
        plot.title.clone()
    }
}

/// The model at time `t` in each of `views`, with the undeformed configuration as
/// `compare` says; panels laid out in at most `columns` columns (0: automatic); seen
/// from `camera`.
pub fn configuration(
    plot: &PlotFile,
    outlines: &Outlines,
    t: f64,
    views: &[View],
    compare: Compare,
    columns: usize,
    camera: Camera,
) -> Result<Sheet, PlotError> {
    let frame = frame_at(plot, t)?;
    let deformed = Scene::following(plot, frame, outlines, camera).map_err(PlotError::Request)?;
    let undeformed = Scene::undeformed(plot, outlines);
    let tl = format!("t = {} {}", time_label(frame.time), plot.units.time);
    let mut panels = Vec::new();
    for v in views {
        let name = v.name();
        match compare {
            Compare::Superpose => panels.push(Panel {
                view: *v,
                layers: vec![
                    (undeformed.clone(), Layer::Ghost),
                    (deformed.clone(), Layer::Model),
                ],
                caption: format!("{name} view: {tl} over t = 0 (grey)"),
                extent: None,
            }),
            Compare::Beside => {
                panels.push(Panel {
                    view: *v,
                    layers: vec![(undeformed.clone(), Layer::Model)],
                    caption: format!("{name} view: undeformed"),
                    extent: None,
                });
                panels.push(Panel {
                    view: *v,
                    layers: vec![(deformed.clone(), Layer::Model)],
                    caption: format!("{name} view: {tl}"),
                    extent: None,
                });
            }
            Compare::None => panels.push(Panel {
                view: *v,
                layers: vec![(deformed.clone(), Layer::Model)],
                caption: format!("{name} view: {tl}"),
                extent: None,
            }),
        }
    }
    share_extents(&mut panels);
    let key = key::entries(
        plot,
        !undeformed.outlines.is_empty(),
        compare == Compare::Superpose,
    );
    let n = panels.len();
    let columns = match (columns, compare) {
        (0, Compare::Beside) => 2 * views.len().min(2),
        (0, _) if n == 4 => 2,
        (0, _) => n.min(3),
        (c, _) => c,
    };
    Ok(Sheet {
        title: format!("{}, {tl}{}", title(plot), camera.note()),
        unit: plot.units.length.clone(),
        panels,
        columns,
        key,
    })
}

/// The model at several times in one view per row, times across; the undeformed
/// configuration in grey under each when `ghost`; seen from `camera`.
pub fn sheet(
    plot: &PlotFile,
    outlines: &Outlines,
    times: &[f64],
    views: &[View],
    ghost: bool,
    camera: Camera,
) -> Result<Sheet, PlotError> {
    let undeformed = Scene::undeformed(plot, outlines);
    let mut panels = Vec::new();
    for v in views {
        for &t in times {
            let frame = frame_at(plot, t)?;
            let mut layers = vec![];
            if ghost {
                layers.push((undeformed.clone(), Layer::Ghost));
            }
            let scene =
                Scene::following(plot, frame, outlines, camera).map_err(PlotError::Request)?;
            layers.push((scene, Layer::Model));
            panels.push(Panel {
                view: *v,
                layers,
                caption: format!(
                    "{}: t = {} {}",
                    v.short_name(),
                    time_label(frame.time),
                    plot.units.time
                ),
                extent: None,
            });
        }
    }
    share_extents(&mut panels);
    Ok(Sheet {
        title: format!("{}{}", title(plot), camera.note()),
        unit: plot.units.length.clone(),
        panels,
        columns: times.len().max(1),
        key: key::entries(plot, !undeformed.outlines.is_empty(), ghost),
    })
}
