//! The key of a configuration picture: what each colour stands for (body centres,
//! secondary nodes, each element family the model has, bone outlines, the undeformed
//! configuration), drawn in one row under the panels.

use super::canvas::{Canvas, text_of};
use super::configuration::{BODY, NODE, OUTLINE, SPRING, UNDEFORMED, colour_of};
use super::font::FAMILY;
use crate::output::plotfile::PlotFile;
use plotters::coord::Shift;
use plotters::prelude::*;

/// How an entry's sample is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    Dot,
    Line,
}

/// One entry: sample colour, its mark, and what it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub colour: RGBColor,
    pub mark: Mark,
    pub label: String,
}

/// The entries for a model: only what the picture can show.
pub fn entries(plot: &PlotFile, outlines: bool, ghost: bool) -> Vec<Entry> {
    let e = |colour, mark, label: &str| Entry {
        colour,
        mark,
        label: label.to_string(),
    };
    let mut out = vec![e(BODY, Mark::Dot, "body centre")];
    if !plot.nodes.is_empty() {
        out.push(e(NODE, Mark::Dot, "secondary node"));
    }
    if !plot.springs.is_empty() {
        out.push(e(SPRING, Mark::Line, "springs"));
    }
    for f in &plot.families {
        out.push(e(colour_of(f.kind), Mark::Line, f.kind.info().counted));
    }
    if outlines {
        out.push(e(OUTLINE, Mark::Line, "bone outlines"));
    }
    if ghost {
        out.push(e(UNDEFORMED, Mark::Line, "undeformed (t = 0)"));
    }
    out
}

/// Text size of the key.
fn size(canvas: &Canvas) -> f64 {
    canvas.text(13.0)
}

/// Height of the key's row.
pub fn height(canvas: &Canvas) -> u32 {
    canvas.px(26.0)
}

/// Draws the entries centred in a row across `area` (its height: `height`), as many as
/// fit the width.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    canvas: &Canvas,
    entries: &[Entry],
) -> Result<(), String> {
    if entries.is_empty() {
        return Ok(());
    }
    let style = (FAMILY, size(canvas)).into_text_style(area);
    let sample = canvas.px(22.0) as i32;
    let gap = canvas.px(6.0) as i32;
    let spacing = canvas.px(18.0) as i32;
    let widths: Vec<i32> = entries
        .iter()
        .map(|e| {
            let (w, _) = area.estimate_text_size(&e.label, &style).unwrap_or((0, 0));
            sample + gap + w as i32
        })
        .collect();
    let (aw, ah) = area.dim_in_pixel();
    // As many entries as fit.
    let mut n = entries.len();
    let total = |n: usize| widths[..n].iter().sum::<i32>() + spacing * (n as i32 - 1).max(0);
    while n > 1 && total(n) > aw as i32 {
        n -= 1;
    }
    let mut x = ((aw as i32 - total(n)) / 2).max(0);
    let y = ah as i32 / 2;
    for (e, w) in entries[..n].iter().zip(&widths) {
        match e.mark {
            Mark::Dot => area
                .draw(&Circle::new(
                    (x + sample / 2, y),
                    canvas.px(4.0),
                    e.colour.filled(),
                ))
                .map_err(text_of)?,
            Mark::Line => area
                .draw(&PathElement::new(
                    vec![(x, y), (x + sample, y)],
                    e.colour.stroke_width(canvas.px(2.5)),
                ))
                .map_err(text_of)?,
        }
        area.draw(&Text::new(
            e.label.clone(),
            (x + sample + gap, y),
            style.pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            )),
        ))
        .map_err(text_of)?;
        x += w + spacing;
    }
    Ok(())
}
