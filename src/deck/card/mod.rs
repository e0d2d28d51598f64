//! Cards: the deck split into lines, cards and sections (`lines`, with the
//! header keywords of `keywords`), each card cut into fields by its layout
//! (`split`), and each field's value read (`fields`).

mod encoding;
mod fields;
mod include;
mod keywords;
mod lines;
mod split;

pub use encoding::too_large;
pub use fields::{Field, V};
pub use keywords::{KEYWORDS, group_name};
pub use lines::{Card, Section, sections};
pub use split::{Kind, Spec, int, real, split, text};
