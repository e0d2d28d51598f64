//! Picture files: PNG or SVG by the file's extension, size in pixels, and a resolution
//! that scales text and lines (a 2400x1600 picture at 200 dpi looks like a 1200x800
//! one at 100 dpi, with twice the detail).

use super::error::PlotError;
use super::font;
use super::text::CrispText;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Size and resolution of a picture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Canvas {
    pub width: u32,
    pub height: u32,
    /// Dots per inch; 100 draws text and lines at their nominal pixel sizes.
    pub dpi: f64,
}

impl Default for Canvas {
    fn default() -> Self {
        Canvas {
            width: 1200,
            height: 800,
            dpi: 100.0,
        }
    }
}

impl Canvas {
    pub fn scale(&self) -> f64 {
        self.dpi / 100.0
    }
    /// A text size (pixels at 100 dpi) at this resolution.
    pub fn text(&self, size: f64) -> f64 {
        size * self.scale()
    }
    /// A length in pixels (lines, margins, markers) at this resolution, at least 1.
    pub fn px(&self, size: f64) -> u32 {
        (size * self.scale()).round().max(1.0) as u32
    }
}

/// Something hsm-plot draws: the same code draws on a bitmap and on SVG.
pub trait Picture {
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        canvas: &Canvas,
    ) -> Result<(), String>;
}

/// Draws `title` at the top of `area` at `size` (pixels at 100 dpi), smaller if it
/// would not fit the width, and returns the area below it.
pub fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    canvas: &Canvas,
    title: &str,
    size: f64,
) -> Result<DrawingArea<DB, Shift>, String> {
    // A title is one readable line: a 10 MB title line took minutes to lay out per
    // frame (issue 18). Control characters are shown escaped.
    let title = &crate::limits::printable(title, crate::limits::ECHO_CHARS);
    let mut size = canvas.text(size);
    let room = area.dim_in_pixel().0 as f64 - 2.0 * canvas.text(10.0);
    if let Ok((w, _)) =
        area.estimate_text_size(title, &(super::font::FAMILY, size).into_text_style(area))
        && w as f64 > room
        && w > 0
    {
        size *= room / w as f64;
    }
    area.titled(title, (super::font::FAMILY, size))
        .map_err(text_of)
}

/// The drawing error as text (plotters' errors depend on the backend type).
pub fn text_of<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    Png,
    Svg,
    Gif,
}

/// The kind of picture a file name asks for, by its extension.
pub fn file_kind(path: &Path) -> Result<FileKind, PlotError> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        Some("png") => Ok(FileKind::Png),
        Some("svg") => Ok(FileKind::Svg),
        Some("gif") => Ok(FileKind::Gif),
        _ => Err(PlotError::Request(format!(
            "{}: the picture file must end in .png or .svg (.gif for animations)",
            path.display()
        ))),
    }
}

/// Creates a picture's folder when it does not exist (as `hsm run -o` does).
pub fn check_folder(path: &Path) -> Result<(), PlotError> {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() && !d.is_dir() => {
            std::fs::create_dir_all(d).map_err(|e| {
                PlotError::Request(format!(
                    "{}: cannot create the folder {}: {e}",
                    path.display(),
                    d.display()
                ))
            })
        }
        _ => Ok(()),
    }
}

/// Draws `picture` into the PNG or SVG file `path`.
pub fn save(picture: &impl Picture, path: &Path, canvas: &Canvas) -> Result<(), PlotError> {
    font::ensure_registered();
    check_folder(path)?;
    let size = (canvas.width, canvas.height);
    let fail = |message: String| PlotError::Draw {
        file: path.to_path_buf(),
        message,
    };
    match file_kind(path)? {
        FileKind::Png => {
            let root = CrispText(BitMapBackend::new(path, size)).into_drawing_area();
            root.fill(&WHITE).map_err(text_of).map_err(fail)?;
            picture.draw(&root, canvas).map_err(fail)?;
            root.present().map_err(text_of).map_err(fail)
        }
        FileKind::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            root.fill(&WHITE).map_err(text_of).map_err(fail)?;
            picture.draw(&root, canvas).map_err(fail)?;
            root.present().map_err(text_of).map_err(fail)
        }
        FileKind::Gif => Err(PlotError::Request(format!(
            "{}: a single picture is written as .png or .svg",
            path.display()
        ))),
    }
}

/// Draws `picture` into an RGB buffer (3 bytes a pixel, rows top down): for tests and
/// for callers that encode the pixels themselves.
pub fn render_rgb(picture: &impl Picture, canvas: &Canvas) -> Result<Vec<u8>, PlotError> {
    font::ensure_registered();
    let mut buf = vec![0u8; canvas.width as usize * canvas.height as usize * 3];
    {
        let root = CrispText(BitMapBackend::with_buffer(
            &mut buf,
            (canvas.width, canvas.height),
        ))
        .into_drawing_area();
        let fail = PlotError::Request;
        root.fill(&WHITE).map_err(text_of).map_err(fail)?;
        picture.draw(&root, canvas).map_err(fail)?;
        root.present().map_err(text_of).map_err(fail)?;
    }
    Ok(buf)
}
