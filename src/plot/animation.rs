//! Animations: the run's frames as a GIF, one picture per chosen frame, played at a
//! chosen frame rate. Seed 000: "each second of simulation time is divided into a
//! specific number of segments" - here the frames every `every` of model time (a
//! multiple of the plot interval), shown `fps` per second of playback.

use super::canvas::{Canvas, text_of};
use super::configuration::{Layer, Panel};
use super::error::PlotError;
use super::font;
use super::outline::Outlines;
use super::scene::{Camera, Scene};
use super::sheet::{Sheet, share_extents, title};
use super::text::CrispText;
use super::view::View;
use crate::output::plotfile::PlotFile;
use plotters::prelude::*;
use std::path::Path;

/// What to animate and how fast.
#[derive(Debug, Clone)]
pub struct Animation {
    pub views: Vec<View>,
    /// Model time between pictures; None: every frame of the file.
    pub every: Option<f64>,
    /// Pictures per second of playback.
    pub fps: f64,
    /// Draw the undeformed configuration in grey under each picture.
    pub ghost: bool,
    /// Where the pictures are seen from.
    pub camera: Camera,
}

/// Indices of the frames shown: the first, then every `stride`-th, where `stride` is
/// `every` in plot intervals (at least 1).
pub fn chosen_frames(plot: &PlotFile, every: Option<f64>) -> Vec<usize> {
    let n = plot.frames.len();
    let stride = match (every, n) {
        (Some(dt), n) if n > 1 => {
            let interval = (plot.frames[n - 1].time - plot.frames[0].time) / (n - 1) as f64;
            if interval > 0.0 {
                ((dt / interval).round() as usize).max(1)
            } else {
                1
            }
        }
        _ => 1,
    };
    (0..n).step_by(stride).collect()
}

/// Decimals of the time stamp: enough to tell two successive pictures apart.
pub fn stamp_decimals(plot: &PlotFile, every: Option<f64>) -> usize {
    let frames = chosen_frames(plot, every);
    let step = match frames[..] {
        [a, b, ..] => plot.frames[b].time - plot.frames[a].time,
        _ => 0.0,
    };
    if step > 0.0 && step.is_finite() {
        (-(step.log10() - 1e-9).floor()).clamp(0.0, 9.0) as usize
    } else {
        0
    }
}

/// GIF frame delay in milliseconds for `fps` pictures a second (GIF counts in
/// hundredths of a second, so the delay is rounded to 10 ms).
pub fn delay_ms(fps: f64) -> u32 {
    let ms = 1000.0 / fps.max(0.1);
    ((ms / 10.0).round().max(1.0) * 10.0) as u32
}

impl Animation {
    /// The sheet of one picture (one panel per view, fixed extents `extents`).
    fn picture(
        &self,
        plot: &PlotFile,
        outlines: &Outlines,
        undeformed: &Scene,
        frame: usize,
        extents: &[super::configuration::Extent],
    ) -> Result<Sheet, PlotError> {
        let f = &plot.frames[frame];
        let scene = Scene::following(plot, f, outlines, self.camera).map_err(PlotError::Request)?;
        let panels = self
            .views
            .iter()
            .zip(extents)
            .map(|(v, e)| {
                let mut layers = vec![];
                if self.ghost {
                    layers.push((undeformed.clone(), Layer::Ghost));
                }
                layers.push((scene.clone(), Layer::Model));
                Panel {
                    view: *v,
                    layers,
                    caption: format!(
                        "{} view{}: {}",
                        v.short_name(),
                        self.camera.short_note(),
                        title(plot)
                    ),
                    extent: Some(*e),
                }
            })
            .collect();
        // The time stamp is the title, large, with as many decimals as the spacing
        // of the pictures needs (so it does not jitter); the deck's title and the
        // camera go into the captions, which shrink to fit.
        Ok(Sheet {
            title: format!(
                "t = {:.*} {}",
                stamp_decimals(plot, self.every),
                f.time,
                plot.units.time
            ),
            unit: plot.units.length.clone(),
            panels,
            columns: self.views.len(),
            key: vec![],
        })
    }

    /// Writes the animation to `path` (a .gif); returns the number of pictures.
    pub fn save(
        &self,
        plot: &PlotFile,
        outlines: &Outlines,
        path: &Path,
        canvas: &Canvas,
    ) -> Result<usize, PlotError> {
        font::ensure_registered();
        super::canvas::check_folder(path)?;
        let frames = chosen_frames(plot, self.every);
        if frames.is_empty() {
            return Err(PlotError::Request("the plot file has no frames".into()));
        }
        // One extent per view over every picture, so the view does not jump.
        let undeformed = Scene::undeformed(plot, outlines);
        let mut all: Vec<Panel> = Vec::new();
        for v in &self.views {
            for &i in &frames {
                all.push(Panel {
                    view: *v,
                    layers: vec![
                        (undeformed.clone(), Layer::Ghost),
                        (
                            Scene::following(plot, &plot.frames[i], outlines, self.camera)
                                .map_err(PlotError::Request)?,
                            Layer::Model,
                        ),
                    ],
                    caption: String::new(),
                    extent: None,
                });
            }
        }
        share_extents(&mut all);
        let extents: Vec<_> = all
            .iter()
            .step_by(frames.len())
            .map(|p| p.extent())
            .collect();
        let fail = |message: String| PlotError::Draw {
            file: path.to_path_buf(),
            message,
        };
        let root = CrispText(
            BitMapBackend::gif(path, (canvas.width, canvas.height), delay_ms(self.fps))
                .map_err(text_of)
                .map_err(fail)?,
        )
        .into_drawing_area();
        for &i in &frames {
            root.fill(&WHITE).map_err(text_of).map_err(fail)?;
            let sheet = self.picture(plot, outlines, &undeformed, i, &extents)?;
            sheet.draw_with_geometry(&root, canvas).map_err(fail)?;
            root.present().map_err(text_of).map_err(fail)?;
        }
        Ok(frames.len())
    }
}
