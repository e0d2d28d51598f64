//! *ACTUATOR: two cards per actuated leg: ID N1 N2 L0 and the stroke's curve
//! LCID SF TSF TSTART, then the penalty K C.

use super::super::card::{Card, Section, split};
use super::super::diagnostic::{Loc, Sink};
use super::ends::{RawEnds, ends};
use super::fields::*;
use super::layouts::*;
use super::muscle::active as time_function;
use super::records::records;
use super::*;

#[derive(Debug, Clone)]
pub struct RawActuator {
    pub ends: RawEnds,
    pub free_length: Option<Option<f64>>,
    pub free_length_loc: Loc,
    /// The stroke s(t); None: a passive leg at L0.
    pub stroke: Option<RawFunction>,
    pub stiffness: f64,
    pub damping: f64,
}

pub(super) fn actuator(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*ACTUATOR";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "two cards per leg: ID N1 N2 L0 LCID SF TSF TSTART, then K C",
            sink,
        );
    }
    let layout = |_: &Card, k: usize| if k == 0 { ACTUATOR1 } else { ACTUATOR2 };
    for rec in records(&s.cards, 2, layout, G, "actuator", sink) {
        let pair = rec.cards;
        let f = split(&pair[0], G, ACTUATOR1, false, sink);
        let ends = ends(&f, "actuator", sink);
        let free_length = free_length(&f[3], sink);
        let stroke = time_function(&f[4..8], sink);
        let mut a = RawActuator {
            ends,
            free_length,
            free_length_loc: f[3].value_loc(),
            stroke,
            stiffness: 0.0,
            damping: 0.0,
        };
        match pair.get(1) {
            None => missing_second_card(
                &pair[0],
                G,
                format!(
                    "actuator {} has no card K C {}",
                    a.ends.name(),
                    rec.short_reason("actuator")
                ),
                "a second card K C after every actuator card",
                sink,
            ),
            Some(c2) => {
                let g = split(c2, G, ACTUATOR2, false, sink);
                let k = coefficient(&g[0], None, "stiffness", sink);
                let c = coefficient(&g[1], Some(0.0), "damping", sink);
                if k == Some(0.0) {
                    sink.warn(
                        "W316",
                        &g[0].value_loc(),
                        format!(
                            "actuator {} has K = 0: it carries no force and only reports its length",
                            a.ends.name()
                        ),
                        "K > 0 for a leg that drives or holds; K = 0 is a free (unactuated) leg",
                    );
                }
                a.stiffness = k.unwrap_or(0.0);
                a.damping = c.unwrap_or(0.0);
            }
        }
        raw.actuators.push(a);
    }
}
