//! The bundled font. Text in every picture uses DejaVu Sans (assets/fonts, Bitstream
//! Vera licence beside it), compiled into the program: bitmaps draw it with
//! `text::CrispText` through ab_glyph, and plotters gets it too (for its size
//! estimates on SVG), so no system font or font library is needed.

use ab_glyph::FontRef;
use plotters::style::FontStyle;
use std::sync::{Once, OnceLock};

/// The family name the pictures ask for.
pub const FAMILY: &str = "sans-serif";

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
static REGISTER: Once = Once::new();
static FACE: OnceLock<FontRef<'static>> = OnceLock::new();

/// Registers the font with plotters (once per process; cheap after the first call).
pub fn ensure_registered() {
    REGISTER.call_once(|| {
        // The file is compiled in and known to parse; a failure would be a build fault.
        if plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_err() {
            panic!("the bundled font assets/fonts/DejaVuSans.ttf does not parse");
        }
    });
}

/// The bundled face, parsed once.
pub fn face() -> &'static FontRef<'static> {
    FACE.get_or_init(|| {
        FontRef::try_from_slice(FONT).unwrap_or_else(|_| {
            panic!("the bundled font assets/fonts/DejaVuSans.ttf does not parse")
        })
    })
}
