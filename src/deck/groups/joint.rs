//! *JOINT: two cards per joint: ID N1 N2 TYPE CID, then the penalties KT KR CT CR.

use super::super::card::{Card, Section, split};
use super::super::diagnostic::{Loc, Sink};
use super::ends::{RawEnds, ends};
use super::fields::*;
use super::layouts::*;
use super::records::records;
use super::*;
use crate::model::JointKind;

#[derive(Debug, Clone)]
pub struct RawJoint {
    pub ends: RawEnds,
    /// None when unreadable (already reported).
    pub kind: Option<JointKind>,
    pub frame: Option<u32>,
    pub frame_loc: Loc,
    /// KT, KR, CT, CR (None when unreadable or out of range, already reported).
    pub penalties: Option<[f64; 4]>,
}

const TYPES: &str = "1 spherical, 2 revolute, 3 cylindrical, 4 universal, 5 welded";

pub(super) fn joint(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*JOINT";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "two cards per joint: ID N1 N2 TYPE CID, then KT KR CT CR",
            sink,
        );
    }
    let layout = |_: &Card, k: usize| if k == 0 { JOINT1 } else { JOINT2 };
    for rec in records(&s.cards, 2, layout, G, "joint", sink) {
        let pair = rec.cards;
        let f = split(&pair[0], G, JOINT1, false, sink);
        let ends = ends(&f, "joint", sink);
        let kind = req_code(&f[3], &[1, 2, 3, 4, 5], TYPES, sink).map(|c| match c {
            1 => JointKind::Spherical,
            2 => JointKind::Revolute,
            3 => JointKind::Cylindrical,
            4 => JointKind::Universal,
            _ => JointKind::Welded,
        });
        let frame = opt_id(&f[4], sink).flatten();
        let mut j = RawJoint {
            ends,
            kind,
            frame,
            frame_loc: f[4].value_loc(),
            penalties: None,
        };
        match pair.get(1) {
            None => missing_second_card(
                &pair[0],
                G,
                format!(
                    "joint {} has no card KT KR CT CR {}",
                    j.ends.name(),
                    rec.short_reason("joint")
                ),
                "a second card KT KR CT CR after every joint card",
                sink,
            ),
            Some(c2) => {
                let g = split(c2, G, JOINT2, false, sink);
                let kt = positive(
                    &g[0],
                    req_real(&g[0], "the translational penalty stiffness, > 0", sink),
                    "a translational penalty stiffness > 0",
                    sink,
                );
                let spherical = j.kind == Some(JointKind::Spherical);
                let kr = if spherical {
                    let v = opt_real(&g[1], 0.0, sink);
                    if v.is_some_and(|v| v != 0.0) {
                        sink.warn(
                            "W315",
                            &g[1].value_loc(),
                            format!(
                                "joint {} is spherical: its rotations are free and KR is ignored",
                                j.ends.name()
                            ),
                            "leave KR and CR blank for a spherical joint",
                        );
                    }
                    v
                } else {
                    let v = req_real(&g[1], "the rotational penalty stiffness, > 0", sink);
                    match v {
                        Some(x) if x <= 0.0 => {
                            sink.error(
                                "E261",
                                &g[1].value_loc(),
                                format!(
                                    "joint {}: KR = {x}, its blocked rotations would be free",
                                    j.ends.name()
                                ),
                                "a rotational penalty stiffness KR > 0 (moment per radian) for every joint but a spherical one",
                            );
                            None
                        }
                        v => v,
                    }
                };
                let ct = coefficient(&g[2], Some(0.0), "damping", sink);
                let cr = coefficient(&g[3], Some(0.0), "damping", sink);
                if let (Some(kt), Some(kr), Some(ct), Some(cr)) = (kt, kr, ct, cr) {
                    j.penalties = Some([kt, kr, ct, cr]);
                }
            }
        }
        raw.joints.push(j);
    }
}
