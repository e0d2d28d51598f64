//! Text on bitmaps, drawn right. plotters 0.3.7 draws ab_glyph text (its
//! `style/font/ab_glyph.rs`) with two faults that show at small sizes: each glyph's
//! left side bearing (`px_bounds().min.x`) is dropped, so every letter starts at the
//! pen position and narrow ones crowd the next ("corri dor"); and the glyph's vertical
//! offset `size / 2 + min.y` is truncated toward zero, which moves glyphs that reach
//! below the middle line (a decimal point) up by a pixel against the others
//! ("80·84"). Its layout box is also `size / 1.24` high while the glyphs reach
//! `ascent` above the baseline, so a title at the top of a picture is clipped at high
//! resolution. `CrispText` wraps a bitmap backend and draws text itself: every glyph
//! at its pen position plus kerning on one shared baseline (ab_glyph positions each
//! outline at sub-pixel precision and reports its bounds), inside a box from the
//! font's ascent to its descent.

use super::font;
use ab_glyph::{Font, PxScale, ScaleFont, point};
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};

/// A bitmap backend whose text is drawn by `draw_line_of_text`.
pub struct CrispText<B: DrawingBackend>(pub B);

/// Width and height (ascent minus descent) of `text` at `size` pixels, and the
/// baseline's distance below the box's top (the ascent).
pub fn measure(text: &str, size: f64) -> (f32, f32, f32) {
    let font = font::face().as_scaled(PxScale::from(size as f32));
    let mut width = 0.0;
    let mut prev = None;
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(p) = prev {
            width += font.kern(p, id);
        }
        width += font.h_advance(id);
        prev = Some(id);
    }
    (width, font.ascent() - font.descent(), font.ascent())
}

/// Calls `pixel(x, y, coverage)` for every pixel of `text` at `size`, in coordinates
/// whose origin is the top left corner of its layout box.
pub fn rasterise(text: &str, size: f64, mut pixel: impl FnMut(i32, i32, f32)) {
    let scale = PxScale::from(size as f32);
    let font = font::face().as_scaled(scale);
    let baseline = font.ascent();
    let mut pen = 0.0;
    let mut prev = None;
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(p) = prev {
            pen += font.kern(p, id);
        }
        prev = Some(id);
        let glyph = id.with_scale_and_position(scale, point(pen, baseline));
        pen += font.h_advance(id);
        if let Some(outline) = font.outline_glyph(glyph) {
            let b = outline.px_bounds();
            let (x0, y0) = (b.min.x as i32, b.min.y as i32);
            outline.draw(|x, y, c| pixel(x0 + x as i32, y0 + y as i32, c));
        }
    }
}

impl<B: DrawingBackend> DrawingBackend for CrispText<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.0.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.present()
    }
    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_pixel(point, color)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.fill_polygon(vert, style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let (w, h, _) = measure(text, style.size());
        Ok((w.ceil() as u32, h.ceil() as u32))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let (w, h, _) = measure(text, style.size());
        let anchor = style.anchor();
        let dx = match anchor.h_pos {
            HPos::Left => 0.0,
            HPos::Center => -0.5 * w,
            HPos::Right => -w,
        };
        let dy = match anchor.v_pos {
            VPos::Top => 0.0,
            VPos::Center => -0.5 * h,
            VPos::Bottom => -h,
        };
        let (dx, dy) = (dx.round() as i32, dy.round() as i32);
        let turn = style.transform();
        let (width, height) = self.get_size();
        let mut result = Ok(());
        rasterise(text, style.size(), |x, y, c| {
            if result.is_err() || c <= 0.0 {
                return;
            }
            let (x, y) = turn.transform(x + dx, y + dy);
            let (x, y) = (pos.0 + x, pos.1 + y);
            if x >= 0 && y >= 0 && (x as u32) < width && (y as u32) < height {
                let shade = BackendColor {
                    alpha: color.alpha * c.min(1.0) as f64,
                    rgb: color.rgb,
                };
                result = self.0.draw_pixel((x, y), shade);
            }
        });
        result
    }
}
