//! *MUSCLE: two cards per muscle, the ends and active-state tension, then the
//! elements of Enderle's linear muscle.

use super::super::card::{Card, Field, Section, split};
use super::super::diagnostic::{Loc, Sink};
use super::ends::{RawEnds, ends};
use super::fields::*;
use super::layouts::*;
use super::records::records;
use super::*;

#[derive(Debug, Clone)]
pub struct RawMuscle {
    pub ends: RawEnds,
    pub free_length: Option<Option<f64>>,
    pub free_length_loc: Loc,
    /// Active-state tension F(t); None: passive.
    pub active: Option<RawFunction>,
    pub k_se: f64,
    pub k_lt: f64,
    pub b1: f64,
    pub b2: f64,
}

/// LCID SF TSF TSTART from `f[0..4]`; LCID blank or 0: passive.
pub(super) fn active(f: &[Field], sink: &mut Sink) -> Option<RawFunction> {
    let curve = opt_id(&f[0], sink).flatten();
    let value_scale = opt_real(&f[1], 1.0, sink).unwrap_or(1.0);
    let ts = opt_real(&f[2], 1.0, sink);
    let time_scale = positive(
        &f[2],
        ts,
        "model time per curve abscissa unit, > 0 (default 1)",
        sink,
    )
    .unwrap_or(1.0);
    let time_start = opt_real(&f[3], 0.0, sink).unwrap_or(0.0);
    Some(RawFunction {
        curve: Some(curve?),
        curve_loc: f[0].value_loc(),
        value_scale,
        time_scale,
        time_start,
        in_g: false,
    })
}

pub(super) fn muscle(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*MUSCLE";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "two cards per muscle: ID N1 N2 L0 LCID SF TSF TSTART, then KSE KLT B1 B2",
            sink,
        );
    }
    let layout = |_: &Card, k: usize| if k == 0 { MUSCLE1 } else { MUSCLE2 };
    for rec in records(&s.cards, 2, layout, G, "muscle", sink) {
        let pair = rec.cards;
        let f = split(&pair[0], G, MUSCLE1, false, sink);
        let ends = ends(&f, "muscle", sink);
        let free_length = free_length(&f[3], sink);
        let active = active(&f[4..8], sink);
        let mut m = RawMuscle {
            ends,
            free_length,
            free_length_loc: f[3].value_loc(),
            active,
            k_se: 0.0,
            k_lt: 0.0,
            b1: 0.0,
            b2: 0.0,
        };
        match pair.get(1) {
            None => missing_second_card(
                &pair[0],
                G,
                format!(
                    "muscle {} has no card KSE KLT B1 B2 {}",
                    m.ends.name(),
                    rec.short_reason("muscle")
                ),
                "a second card KSE KLT B1 B2 after every muscle card",
                sink,
            ),
            Some(c2) => {
                let g = split(c2, G, MUSCLE2, false, sink);
                let k_se = coefficient(&g[0], Some(0.0), "stiffness", sink);
                let k_lt = coefficient(&g[1], Some(0.0), "stiffness", sink);
                let b1 = coefficient(&g[2], Some(0.0), "damping", sink);
                let b2 = coefficient(&g[3], Some(0.0), "damping", sink);
                if k_se == Some(0.0) && k_lt == Some(0.0) {
                    sink.error(
                        "E229",
                        &span(&g[0], &g[1], "KSE-KLT"),
                        format!(
                            "muscle {}: KSE + KLT = 0, its internal node would have no stiffness",
                            m.ends.name()
                        ),
                        "KSE + KLT > 0",
                    );
                }
                m.k_se = k_se.unwrap_or(0.0);
                m.k_lt = k_lt.unwrap_or(0.0);
                m.b1 = b1.unwrap_or(0.0);
                m.b2 = b2.unwrap_or(0.0);
            }
        }
        raw.muscles.push(m);
    }
}
