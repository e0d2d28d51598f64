//! Section 1 of the listing, continued: the element families beyond springs as
//! interpreted (nodes as user ids, defaults and free lengths resolved).

use super::super::channels::UnitLabels;
use super::super::num::Sci;
use crate::elements::FamilyKind;
use crate::model::{
    BulkResponse, DISC_DOF_NAMES, DiscResponse, FluidShape, Model, SectionOrientation,
};
use nalgebra::{Matrix3, Matrix6};
use std::io::{self, Write};

/// `label = value` pairs after an indent, four to a line.
fn pairs(w: &mut impl Write, items: &[(&str, f64)]) -> io::Result<()> {
    for line in items.chunks(4) {
        write!(w, "       ")?;
        for (label, v) in line {
            write!(w, "  {label:>8} ={}", Sci(*v))?;
        }
        writeln!(w)?;
    }
    Ok(())
}

fn frame(w: &mut impl Write, m: &Matrix3<f64>) -> io::Result<()> {
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        let c = m.column(k);
        writeln!(
            w,
            "         frame {axis} axis ({}, {}, {})",
            Sci(c[0]),
            Sci(c[1]),
            Sci(c[2])
        )?;
    }
    Ok(())
}

fn matrix(w: &mut impl Write, name: &str, m: &Matrix6<f64>) -> io::Result<()> {
    writeln!(
        w,
        "         {name} (element frame; rows and columns x y z rx ry rz)"
    )?;
    for r in 0..6 {
        write!(w, "       ")?;
        for c in 0..6 {
            write!(w, "{:11.3e}", m[(r, c)])?;
        }
        writeln!(w)?;
    }
    Ok(())
}

/// The families' sections, springs first, in the registry's order except the surfaces,
/// which come last (with their patches: the order of the listing before the registry).
pub(super) fn write_families(
    w: &mut impl Write,
    model: &Model,
    labels: &UnitLabels,
) -> io::Result<()> {
    let order = FamilyKind::ALL
        .into_iter()
        .filter(|&k| k != FamilyKind::Surface)
        .chain([FamilyKind::Surface]);
    for kind in order {
        match kind {
            FamilyKind::Spring => super::springs::write_springs(w, model, labels)?,
            FamilyKind::Beam => beams(w, model)?,
            FamilyKind::CoupledSpring => coupled_springs(w, model)?,
            FamilyKind::Disc => discs(w, model)?,
            FamilyKind::ViscoelasticLink => viscoelastic_links(w, model)?,
            FamilyKind::Muscle => muscles(w, model)?,
            FamilyKind::Hydrodynamic => hydrodynamics(w, model)?,
            FamilyKind::Surface => super::surfaces::write_surfaces(w, model)?,
            FamilyKind::Joint => joints(w, model)?,
            FamilyKind::Actuator => actuators(w, model)?,
        }
    }
    Ok(())
}

/// "nodes a - b" of a two-node element, as user ids.
fn ends(model: &Model, n: &[crate::model::NodeRef; 2]) -> String {
    format!("nodes {} - {}", model.node_id(n[0]), model.node_id(n[1]))
}

fn beams(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.beams.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(w, "  beams: {}  (convected coordinates)", e.beams.len())?;
    for b in &e.beams {
        let s = &b.section;
        let orientation = match b.orientation {
            SectionOrientation::Node(n) => {
                format!("section y towards node {}", model.node_id(n))
            }
            SectionOrientation::Vector(v) => {
                format!("section y along ({}, {}, {})", Sci(v.x), Sci(v.y), Sci(v.z))
            }
        };
        writeln!(
            w,
            "     beam {}  {}  {orientation}",
            b.id,
            ends(model, &b.nodes)
        )?;
        pairs(
            w,
            &[
                ("E", s.e),
                ("G", s.g),
                ("A", s.area),
                ("Iy", s.iy),
                ("Iz", s.iz),
                ("J", s.j),
                ("As y", s.shear_area_y),
                ("As z", s.shear_area_z),
                ("beta", b.damping),
            ],
        )?;
    }

    Ok(())
}

fn coupled_springs(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.coupled_springs.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(
        w,
        "  coupled springs (6 x 6): {}  (frame fixed to the first node's body)",
        e.coupled_springs.len()
    )?;
    for c in &e.coupled_springs {
        writeln!(w, "     spring6 {}  {}", c.id, ends(model, &c.nodes))?;
        frame(w, &c.frame)?;
        matrix(w, "stiffness", &c.stiffness)?;
        matrix(w, "damping", &c.damping)?;
    }

    Ok(())
}

fn discs(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.discs.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(
        w,
        "  discs: {}  (curve fits Y = aX + bX^2 per side; frame fixed to the first node's body)",
        e.discs.len()
    )?;
    for d in &e.discs {
        writeln!(w, "     disc {}  {}", d.id, ends(model, &d.nodes))?;
        frame(w, &d.frame)?;
        for (name, dof) in DISC_DOF_NAMES.iter().zip(&d.dofs) {
            match dof.response {
                DiscResponse::Fit { positive, negative } => writeln!(
                    w,
                    "         {name:<16} + a{} b{}   - a{} b{}   damping{}",
                    Sci(positive[0]),
                    Sci(positive[1]),
                    Sci(negative[0]),
                    Sci(negative[1]),
                    Sci(dof.damping)
                )?,
                DiscResponse::Tabulated { curve, scale } => writeln!(
                    w,
                    "         {name:<16} curve {} scale{}   damping{}",
                    model.curves[curve].id,
                    Sci(scale),
                    Sci(dof.damping)
                )?,
            }
        }
    }

    Ok(())
}

fn viscoelastic_links(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.viscoelastic_links.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(
        w,
        "  three-parameter solids: {}  (k1 parallel to c, in series with k2)",
        e.viscoelastic_links.len()
    )?;
    for v in &e.viscoelastic_links {
        let action = if v.tension_only {
            "tension only"
        } else {
            "both ways"
        };
        writeln!(
            w,
            "     solid3 {}  {}  {action}",
            v.id,
            ends(model, &v.nodes)
        )?;
        pairs(
            w,
            &[
                ("k1", v.k1),
                ("k2", v.k2),
                ("c", v.c),
                ("L0", v.free_length),
            ],
        )?;
    }

    Ok(())
}

fn muscles(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.muscles.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(w, "  muscles: {}  (Enderle linear model)", e.muscles.len())?;
    for m in &e.muscles {
        let active = match &m.active {
            Some(f) => format!(
                "active tension curve {} scale {} time scale {} start {}",
                model.curves[f.curve].id,
                Sci(f.value_scale).to_string().trim(),
                Sci(f.time_scale).to_string().trim(),
                Sci(f.time_start).to_string().trim()
            ),
            None => "passive".into(),
        };
        writeln!(
            w,
            "     muscle {}  {}  {active}",
            m.id,
            ends(model, &m.nodes)
        )?;
        pairs(
            w,
            &[
                ("K_SE", m.k_se),
                ("K_LT", m.k_lt),
                ("B1", m.b1),
                ("B2", m.b2),
                ("L0", m.free_length),
            ],
        )?;
    }

    Ok(())
}

fn hydrodynamics(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.hydrodynamics.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(
        w,
        "  hydrodynamic: {}  (fluid-filled volumes)",
        e.hydrodynamics.len()
    )?;
    for h in &e.hydrodynamics {
        let nodes: Vec<String> = h
            .nodes()
            .iter()
            .map(|&n| model.node_id(n).to_string())
            .collect();
        let shape = match h.shape {
            FluidShape::Hexahedron { .. } => "hexahedron".to_string(),
            FluidShape::Cylinder { area, .. } => format!("cylinder area{}", Sci(area)),
        };
        let law = match h.response {
            BulkResponse::Linear { bulk_modulus } => {
                format!("bulk modulus{}", Sci(bulk_modulus))
            }
            BulkResponse::Tabulated { curve, scale } => format!(
                "pressure curve {} scale {}",
                model.curves[curve].id,
                Sci(scale).to_string().trim()
            ),
        };
        let action = if h.compression_only {
            "compression only"
        } else {
            "both ways"
        };
        writeln!(
            w,
            "     hydrodynamic {}  {shape}  nodes {}  {law}  {action}",
            h.id,
            nodes.join(" ")
        )?;
        if let FluidShape::Cylinder { normals, .. } = h.shape {
            for (k, n) in normals.iter().enumerate() {
                writeln!(
                    w,
                    "         normal {} ({}, {}, {})",
                    k + 1,
                    Sci(n.x),
                    Sci(n.y),
                    Sci(n.z)
                )?;
            }
        }
        pairs(w, &[("C", h.viscosity), ("V0", h.reference_volume)])?;
    }

    Ok(())
}

fn joints(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.joints.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(w, "  joints: {}  (penalty)", e.joints.len())?;
    for j in &e.joints {
        let kind = format!("{:?}", j.kind).to_lowercase();
        writeln!(w, "     joint {}  {}  {kind}", j.id, ends(model, &j.nodes))?;
        let z = j.frame.column(2);
        writeln!(
            w,
            "         z axis ({}, {}, {})",
            Sci(z.x),
            Sci(z.y),
            Sci(z.z)
        )?;
        pairs(
            w,
            &[
                ("KT", j.translational_stiffness),
                ("KR", j.rotational_stiffness),
                ("CT", j.translational_damping),
                ("CR", j.rotational_damping),
            ],
        )?;
    }

    Ok(())
}

fn actuators(w: &mut impl Write, model: &Model) -> io::Result<()> {
    let e = &model.elements;
    if e.actuators.is_empty() {
        return Ok(());
    }
    writeln!(w)?;
    writeln!(
        w,
        "  actuators: {}  (legs with prescribed stroke)",
        e.actuators.len()
    )?;
    for a in &e.actuators {
        let stroke = match &a.stroke {
            Some(f) => format!(
                "stroke curve {} scale {} time scale {} start {}",
                model.curves[f.curve].id,
                Sci(f.value_scale).to_string().trim(),
                Sci(f.time_scale).to_string().trim(),
                Sci(f.time_start).to_string().trim()
            ),
            None => "no stroke".into(),
        };
        writeln!(
            w,
            "     actuator {}  {}  {stroke}",
            a.id,
            ends(model, &a.nodes)
        )?;
        pairs(
            w,
            &[("K", a.stiffness), ("C", a.damping), ("L0", a.free_length)],
        )?;
    }

    Ok(())
}
