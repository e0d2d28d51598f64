//! *SURFACE: one elastic surface per header: the patch card, the law card, then one
//! card per contact pair (its id and the node that may touch the patch).

use super::super::card::{Section, split};
use super::super::diagnostic::{Loc, Sink};
use super::fields::*;
use super::layouts::*;
use super::*;
use crate::model::{DEFAULT_STICK_VELOCITY, PatchShape};

/// The penetration law as read: K, or a curve and its scale.
#[derive(Debug, Clone)]
pub enum RawPenetration {
    Linear(f64),
    Curve {
        curve: Option<u32>,
        curve_loc: Loc,
        scale: f64,
    },
}

#[derive(Debug, Clone)]
pub struct RawContact {
    pub id: Option<u32>,
    pub id_loc: Loc,
    pub node: Option<u32>,
    pub node_loc: Loc,
}

#[derive(Debug, Clone)]
pub struct RawSurface {
    pub id: Option<u32>,
    pub id_loc: Loc,
    /// None when the type was unreadable or out of range (reported).
    pub shape: Option<PatchShape>,
    /// The patch nodes (as many as the shape needs; None where unreadable).
    pub patch: Vec<Option<u32>>,
    pub patch_locs: Vec<Loc>,
    pub reversed: bool,
    /// None when unreadable or missing (reported).
    pub law: Option<RawPenetration>,
    pub damping: f64,
    pub friction: f64,
    pub stick_velocity: f64,
    pub contacts: Vec<RawContact>,
}

const LAW_EXPECTED: &str = "K > 0 for a linear law, or LCID (with SCALE) for a curve, not both";

pub(super) fn surface(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*SURFACE";
    let Some(first) = s.cards.first() else {
        no_cards(
            s,
            G,
            "a patch card ID TYPE N1 N2 N3 N4 SIDE, a law card K LCID SCALE C MU VS, then contact cards CID NODE",
            sink,
        );
        return;
    };
    let f = split(first, G, SURFACE1, false, sink);
    let id = req_id(&f[0], "the surface id, an integer >= 1", sink);
    let shape = req_code(
        &f[1],
        &[1, 2, 3],
        "1 plane, 2 triangle, 3 quadrilateral",
        sink,
    )
    .map(|c| match c {
        1 => PatchShape::Plane,
        2 => PatchShape::Triangle,
        _ => PatchShape::Quadrilateral,
    });
    let count = shape.map_or(3, |s| s.nodes());
    let mut patch = Vec::new();
    let mut patch_locs = Vec::new();
    for field in &f[2..2 + count] {
        patch.push(req_id(field, "a patch node id", sink));
        patch_locs.push(field.value_loc());
    }
    if count == 3 && !f[5].is_blank() {
        sink.error(
            "E250",
            &f[5].value_loc(),
            "N4 given for a patch of three nodes (TYPE 1 plane or 2 triangle)",
            "N4 blank, or TYPE 3 for a quadrilateral",
        );
    }
    let reversed = code(
        &f[6],
        &[0, 1],
        0,
        "0 front side by the right-hand rule N1 -> N2 -> N3 (default), 1 the other side",
        sink,
    ) == Some(1);
    let mut surface = RawSurface {
        id,
        id_loc: f[0].value_loc(),
        shape,
        patch,
        patch_locs,
        reversed,
        law: None,
        damping: 0.0,
        friction: 0.0,
        stick_velocity: DEFAULT_STICK_VELOCITY,
        contacts: Vec::new(),
    };
    let name = id.map_or("?".to_string(), |i| i.to_string());
    let Some(second) = s.cards.get(1) else {
        missing_second_card(
            first,
            G,
            format!("surface {name} has no law card K LCID SCALE C MU VS (the group ends here)"),
            "a law card after the patch card, then contact cards CID NODE",
            sink,
        );
        raw.surfaces.push(surface);
        return;
    };
    let g = split(second, G, SURFACE2, false, sink);
    let k = blank_real(&g[0], sink);
    let curve = opt_id(&g[1], sink);
    let scale = opt_real(&g[2], 1.0, sink);
    let scale = positive(&g[2], scale, "a curve scale > 0 (default 1)", sink);
    surface.law = match (k, curve) {
        (Some(Some(_)), Some(Some(_))) | (Some(None), Some(None)) => {
            sink.error(
                "E255",
                &span(&g[0], &g[1], "K-LCID"),
                format!("surface {name}: give either K or LCID for the penetration law"),
                LAW_EXPECTED,
            );
            None
        }
        (Some(Some(k)), Some(None)) => {
            positive(&g[0], Some(k), "a contact stiffness > 0", sink).map(RawPenetration::Linear)
        }
        (Some(None), Some(Some(c))) => scale.map(|scale| RawPenetration::Curve {
            curve: Some(c),
            curve_loc: g[1].value_loc(),
            scale,
        }),
        _ => None,
    };
    surface.damping = coefficient(&g[3], Some(0.0), "damping", sink).unwrap_or(0.0);
    surface.friction = coefficient(&g[4], Some(0.0), "friction coefficient", sink).unwrap_or(0.0);
    let vs = opt_real(&g[5], DEFAULT_STICK_VELOCITY, sink);
    surface.stick_velocity = positive(&g[5], vs, "a slip speed > 0 (default 1e-3)", sink)
        .unwrap_or(DEFAULT_STICK_VELOCITY);
    for card in &s.cards[2..] {
        let c = split(card, G, CONTACT, false, sink);
        surface.contacts.push(RawContact {
            id: req_id(&c[0], "the contact pair id, an integer >= 1", sink),
            id_loc: c[0].value_loc(),
            node: req_id(&c[1], "the id of the node that may touch the patch", sink),
            node_loc: c[1].value_loc(),
        });
    }
    if surface.contacts.is_empty() {
        sink.error(
            "E256",
            &second.whole(G),
            format!("surface {name} has no contact card: nothing can touch it"),
            "one card CID NODE per node that may touch the patch",
        );
    }
    raw.surfaces.push(surface);
}
