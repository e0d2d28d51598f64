//! Section 1 of the listing, continued: the axial springs as interpreted (node ids as
//! user ids, free lengths resolved).

use super::super::channels::{Dim, UnitLabels};
use super::super::num::Sci;
use super::{COL_W, ID_W, action_name, u};
use crate::model::{Model, SpringLaw};
use std::io::{self, Write};

pub(super) fn write_springs(w: &mut impl Write, model: &Model, l: &UnitLabels) -> io::Result<()> {
    writeln!(w)?;
    writeln!(
        w,
        "  springs: {}  (tension positive; node ids are user ids)",
        model.springs.len()
    )?;
    if !model.springs.is_empty() {
        writeln!(w)?;
        writeln!(
            w,
            "{:>ID_W$}{:>8}{:>8}  {:<12}{:<8}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}",
            "id",
            "node a",
            "node b",
            "action",
            "law",
            "k / curve",
            "scale",
            "damping",
            "free length",
            "slack"
        )?;
        writeln!(
            w,
            "{:>ID_W$}{:>8}{:>8}  {:<12}{:<8}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}",
            "",
            "",
            "",
            "",
            "",
            u(l, Dim::Stiffness),
            format!("[{}]", l.force),
            u(l, Dim::Damping),
            u(l, Dim::Length),
            u(l, Dim::Length)
        )?;
        for s in &model.springs {
            write!(
                w,
                "{:>ID_W$}{:>8}{:>8}  {:<12}",
                s.id,
                model.node_id(s.nodes[0]),
                model.node_id(s.nodes[1]),
                action_name(s.action)
            )?;
            match s.law {
                SpringLaw::Linear { stiffness } => {
                    write!(w, "{:<8}{}{:>COL_W$}", "linear", Sci(stiffness), "-")?
                }
                SpringLaw::Tabulated { curve, scale } => write!(
                    w,
                    "{:<8}{:>COL_W$}{}",
                    "curve",
                    model.curves[curve].id,
                    Sci(scale)
                )?,
            }
            writeln!(
                w,
                "{}{}{}",
                Sci(s.damping),
                Sci(s.free_length),
                Sci(s.slack)
            )?;
        }
    }
    Ok(())
}
