//! *CURVE: one tabulated function per header.

use super::super::card::{Section, V, split};
use super::super::diagnostic::Sink;
use super::fields::*;
use super::layouts::*;
use super::*;

pub(super) fn curve(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*CURVE";
    let Some(def) = s.cards.first() else {
        no_cards(
            s,
            G,
            "a definition card LCID NPTS EXTRAP TITLE, then the points",
            sink,
        );
        return;
    };
    let f = split(def, G, CURVE_DEF, false, sink);
    let id = req_id(&f[0], "the curve id, an integer >= 1", sink);
    let npts = match f[1].int(sink) {
        V::Val(n) if n >= 2 => Some(n as usize),
        V::Val(n) => {
            range(
                &f[1],
                format!("NPTS = {n}: a curve needs at least 2 points"),
                "a point count >= 2",
                sink,
            );
            None
        }
        V::Blank => {
            missing(&f[1], "the number of points, >= 2", sink);
            None
        }
        V::Bad => None,
    };
    let extrap = code(&f[2], &[0, 1], 0, "0 hold (default) or 1 linear", sink);
    let _title = f[3].text(sink);
    let mut c = RawCurve {
        id,
        id_loc: f[0].value_loc(),
        linear: extrap == Some(1),
        x: Vec::new(),
        y: Vec::new(),
        x_locs: Vec::new(),
        complete: true,
    };
    for card in &s.cards[1..] {
        let p = split(card, G, CURVE_PTS, false, sink);
        let last = p.iter().rposition(|x| !x.is_blank() || x.spoiled);
        let Some(last) = last else { continue };
        let n = last / 2 + 1;
        for k in 0..n {
            let x = opt_real(&p[2 * k], 0.0, sink);
            let y = opt_real(&p[2 * k + 1], 0.0, sink);
            match (x, y) {
                (Some(x), Some(y)) => {
                    c.x.push(x);
                    c.y.push(y);
                    c.x_locs.push(p[2 * k].value_loc());
                }
                _ => c.complete = false,
            }
        }
    }
    let counted = c.x.len();
    if let Some(n) = npts {
        if c.complete && counted != n {
            sink.error(
                "E211",
                &f[1].value_loc(),
                format!("NPTS = {n} but the cards that follow hold {counted} points"),
                format!("NPTS = {counted}, or {n} points on the point cards (up to 4 pairs X Y per card)"),
            );
            c.complete = false;
        }
    } else {
        c.complete = false;
    }
    raw.curves.push(c);
}
