//! *BEAM: two cards per beam, the ends and section orientation, then the section.

use super::super::card::{Card, Section, split};
use super::super::diagnostic::{Loc, Sink};
use super::ends::{RawEnds, ends};
use super::fields::*;
use super::layouts::*;
use super::nodes::coords;
use super::records::records;
use super::*;
use crate::model::{BeamSection, Vec3};

/// How the deck turns the section: towards a node, or along a vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RawOrientation {
    Node(u32),
    Vector(Vec3),
}

#[derive(Debug, Clone)]
pub struct RawBeam {
    pub ends: RawEnds,
    /// None when missing, given twice or unreadable (already reported).
    pub orientation: Option<RawOrientation>,
    /// NREF's value, or VX-VZ when the vector is used.
    pub orientation_loc: Loc,
    /// None when a field of the section card was unreadable or out of range.
    pub section: Option<BeamSection>,
    pub damping: f64,
}

pub(super) fn beam(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*BEAM";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "two cards per beam: ID N1 N2 NREF VX VY VZ BETA, then E G A IY IZ J ASY ASZ",
            sink,
        );
    }
    let layout = |_: &Card, k: usize| if k == 0 { BEAM1 } else { BEAM2 };
    for rec in records(&s.cards, 2, layout, G, "beam", sink) {
        let pair = rec.cards;
        let f = split(&pair[0], G, BEAM1, false, sink);
        let ends = ends(&f, "beam", sink);
        let nref = opt_id(&f[3], sink);
        let v = coords(&f[4..7], sink);
        let v_loc = span(&f[4], &f[6], "VX-VZ");
        let damping = coefficient(&f[7], Some(0.0), "damping", sink).unwrap_or(0.0);
        let expected = "a node id NREF, or NREF blank and a vector VX VY VZ";
        let (orientation, orientation_loc) = match (nref, v) {
            (Some(Some(n)), Some(v)) if v == Vec3::zeros() => {
                (Some(RawOrientation::Node(n)), f[3].value_loc())
            }
            (Some(None), Some(v)) if v != Vec3::zeros() => (Some(RawOrientation::Vector(v)), v_loc),
            (Some(None), Some(_)) => {
                sink.error(
                    "E226",
                    &span(&f[3], &f[6], "NREF-VZ"),
                    format!(
                        "beam {} has no section orientation (NREF blank and V zero)",
                        ends.name()
                    ),
                    expected,
                );
                (None, v_loc)
            }
            (Some(Some(n)), Some(_)) => {
                sink.error(
                    "E226",
                    &span(&f[3], &f[6], "NREF-VZ"),
                    format!(
                        "beam {} has both a reference node NREF = {n} and a vector V",
                        ends.name()
                    ),
                    expected,
                );
                (None, v_loc)
            }
            _ => (None, v_loc),
        };
        let mut b = RawBeam {
            ends,
            orientation,
            orientation_loc,
            section: None,
            damping,
        };
        match pair.get(1) {
            None => missing_second_card(
                &pair[0],
                G,
                format!(
                    "beam {} has no section card {}",
                    b.ends.name(),
                    rec.short_reason("beam")
                ),
                "a second card E G A IY IZ J ASY ASZ after every beam card",
                sink,
            ),
            Some(c2) => b.section = section(&split(c2, G, BEAM2, false, sink), sink),
        }
        raw.beams.push(b);
    }
}

fn section(g: &[super::super::card::Field], sink: &mut Sink) -> Option<BeamSection> {
    let e = coefficient(&g[0], None, "modulus", sink);
    let shear = coefficient(&g[1], None, "modulus", sink);
    let area = coefficient(&g[2], None, "area", sink);
    let iy = coefficient(&g[3], None, "second moment of area", sink);
    let iz = coefficient(&g[4], None, "second moment of area", sink);
    let j = coefficient(&g[5], None, "torsion constant", sink);
    let asy = coefficient(&g[6], Some(0.0), "shear area", sink);
    let asz = coefficient(&g[7], Some(0.0), "shear area", sink);
    for (v, fld) in [(e, &g[0]), (area, &g[2])] {
        if v == Some(0.0) {
            sink.error(
                "E229",
                &fld.value_loc(),
                format!(
                    "{} = 0: the beam would have no axial stiffness",
                    fld.loc.field
                ),
                format!("{} > 0", fld.loc.field),
            );
        }
    }
    Some(BeamSection {
        e: e.filter(|&x| x > 0.0)?,
        g: shear?,
        area: area.filter(|&x| x > 0.0)?,
        iy: iy?,
        iz: iz?,
        j: j?,
        shear_area_z: asz?,
        shear_area_y: asy?,
    })
}
