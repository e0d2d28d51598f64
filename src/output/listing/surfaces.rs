//! Section 1 of the listing, continued: the elastic surfaces and their contact pairs as
//! interpreted (patch and contact nodes as user ids, defaults resolved).

use super::super::num::Sci;
use crate::model::{Model, PatchShape, PenetrationLaw};
use std::io::{self, Write};

pub(super) fn write_surfaces(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.surfaces.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(
        w,
        "  surfaces: {}  contact pairs: {}  (rigid patches, one-sided)",
        e.surfaces.len(),
        e.contacts.len()
    )?;
    for (i, s) in e.surfaces.iter().enumerate() {
        let shape = match s.shape {
            PatchShape::Plane => "plane",
            PatchShape::Triangle => "triangle",
            PatchShape::Quadrilateral => "quadrilateral",
        };
        let nodes: Vec<String> = s
            .patch
            .iter()
            .map(|&n| model.node_id(n).to_string())
            .collect();
        let side = if s.reversed { "  side reversed" } else { "" };
        writeln!(
            w,
            "     surface {}  {shape} through nodes {}{side}",
            s.id,
            nodes.join(" ")
        )?;
        let law = match s.law {
            PenetrationLaw::Linear { stiffness } => format!("linear, k ={}", Sci(stiffness)),
            PenetrationLaw::Tabulated { curve, scale } => format!(
                "curve {} scale {}",
                model.curves[curve].id,
                Sci(scale).to_string().trim()
            ),
        };
        writeln!(
            w,
            "         law {law}  c ={}  mu ={}  v_s ={}",
            Sci(s.damping),
            Sci(s.friction),
            Sci(s.stick_velocity)
        )?;
        let pairs: Vec<String> = e
            .contacts
            .iter()
            .filter(|c| c.surface == i)
            .map(|c| format!("{}:{}", c.id, model.node_id(c.node)))
            .collect();
        for line in pairs.chunks(8) {
            writeln!(w, "         contacts (pair:node) {}", line.join(" "))?;
        }
    }
    Ok(())
}
