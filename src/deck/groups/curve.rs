//! *CURVE: one tabulated function or one closed-form pulse shape per header.

use super::super::card::{Field, Section, V, split};
use super::super::diagnostic::Sink;
use super::fields::*;
use super::layouts::*;
use super::*;
use crate::model::{PulseKind, PulseShape};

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
    if let Some(word) = shape_word(&f[1]) {
        pulse(s, &f, id, &word, raw, sink);
        return;
    }
    let npts = match f[1].int(sink) {
        V::Val(n) if n as u64 > crate::limits::MAX_CURVE_POINTS as u64 => {
            sink.error(
                "E149",
                &f[1].value_loc(),
                format!(
                    "NPTS = {n} is above the limit of {} points",
                    crate::limits::MAX_CURVE_POINTS
                ),
                format!(
                    "a point count from 2 to {}",
                    crate::limits::MAX_CURVE_POINTS
                ),
            );
            None
        }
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
        shape: None,
    };
    for card in &s.cards[1..] {
        if c.x.len() >= crate::limits::MAX_CURVE_POINTS {
            sink.error(
                "E149",
                &card.whole(G),
                format!(
                    "curve has more than {} points (the cards from here on are not read)",
                    crate::limits::MAX_CURVE_POINTS
                ),
                format!(
                    "at most {} points per curve",
                    crate::limits::MAX_CURVE_POINTS
                ),
            );
            c.complete = false;
            break;
        }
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

/// The word in NPTS when it names (or tries to name) a pulse shape: the field's text
/// when it starts with a letter; None for a number, a blank or a spoiled field,
/// which read as a point count as always.
fn shape_word(f: &Field) -> Option<String> {
    if f.spoiled {
        return None;
    }
    let t: String = f.chars.iter().collect();
    let t = t.trim();
    t.starts_with(|c: char| c.is_ascii_alphabetic())
        .then(|| t.to_string())
}

const SHAPES: &str =
    "a point count >= 2, or a pulse shape: HALFSINE, HAVERSINE, TRIANGLE, TRAPEZOID, STEP or RAMP";

/// A *CURVE whose NPTS is a shape word: the definition card, then one parameter card
/// AMP DUR START RISE FALL.
fn pulse(s: &Section, f: &[Field], id: Option<u32>, word: &str, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*CURVE";
    let kind = PulseKind::from_word(word);
    let mut c = RawCurve {
        id,
        id_loc: f[0].value_loc(),
        linear: false,
        x: Vec::new(),
        y: Vec::new(),
        x_locs: Vec::new(),
        complete: false,
        shape: None,
    };
    let _title = f[3].text(sink);
    let Some(kind) = kind else {
        // The cards that follow may be points or parameters: what they mean is unknown,
        // so they are not read (no echo of this one mistake).
        sink.error(
            "E190",
            &f[1].value_loc(),
            format!("NPTS = `{word}` is neither a point count nor a pulse shape"),
            SHAPES,
        );
        raw.curves.push(c);
        return;
    };
    let mut ok = true;
    let shape_name = kind.word();
    match f[2].int(sink) {
        V::Blank | V::Val(0) => {}
        V::Val(1) => {
            sink.error(
                "E194",
                &f[2].value_loc(),
                format!(
                    "EXTRAP = 1 on the pulse shape {shape_name}: a pulse is zero outside its duration (a ramp and a held step keep their end value)"
                ),
                "EXTRAP blank or 0 on a pulse shape",
            );
            ok = false;
        }
        V::Val(v) => {
            range(
                &f[2],
                format!("EXTRAP = {v} is not allowed"),
                "blank or 0 on a pulse shape",
                sink,
            );
            ok = false;
        }
        V::Bad => ok = false,
    }
    let Some(card) = s.cards.get(1) else {
        missing_second_card(
            &s.cards[0],
            G,
            format!(
                "curve {}: the pulse shape {shape_name} needs its parameter card",
                id.unwrap_or(0)
            ),
            "a card AMP DUR START RISE FALL after the definition card",
            sink,
        );
        raw.curves.push(c);
        return;
    };
    if let Some(extra) = s.cards.get(2) {
        extra_card(
            extra,
            G,
            "a pulse shape has one parameter card and no points",
            sink,
        );
    }
    let p = split(card, G, CURVE_SHAPE, false, sink);
    let amplitude = opt_real(&p[0], 1.0, sink);
    let duration = blank_real(&p[1], sink);
    let start = opt_real(&p[2], 0.0, sink);
    let rise = blank_real(&p[3], sink);
    let fall = blank_real(&p[4], sink);
    let (Some(amplitude), Some(duration), Some(start), Some(rise), Some(fall)) =
        (amplitude, duration, start, rise, fall)
    else {
        raw.curves.push(c);
        return;
    };
    let name = kind.word();
    // DUR: > 0; blank only for a step, which is then held for ever.
    let duration = match duration {
        Some(d) if d > 0.0 => Some(d),
        None if kind == PulseKind::Step => Some(f64::INFINITY),
        d => {
            let what = match d {
                Some(d) => format!("DUR = {d}"),
                None => "DUR is blank".to_string(),
            };
            sink.error(
                "E191",
                &p[1].value_loc(),
                format!("{what}: the pulse shape {name} needs a duration > 0"),
                if kind == PulseKind::Step {
                    "a duration > 0 in the curve's abscissa unit, or blank for a step held for ever"
                } else {
                    "a duration > 0 in the curve's abscissa unit"
                },
            );
            None
        }
    };
    // RISE and FALL: only where the shape has them.
    let takes = |field: usize| match kind {
        PulseKind::Trapezoid => true,
        PulseKind::Triangle => field == 3,
        _ => false,
    };
    for (k, v) in [(3, rise), (4, fall)] {
        if v.is_some() && !takes(k) {
            sink.error(
                "E193",
                &p[k].value_loc(),
                format!(
                    "{} = {} given for the pulse shape {name}, which has no {}",
                    p[k].loc.field,
                    v.unwrap_or(0.0),
                    if k == 3 { "rise time" } else { "fall time" }
                ),
                match kind {
                    PulseKind::Triangle => "RISE only (the time to the peak); FALL blank: it is DUR - RISE",
                    _ => "RISE and FALL blank: only TRIANGLE (RISE) and TRAPEZOID (RISE, FALL) take them",
                },
            );
            ok = false;
        }
    }
    let Some(duration) = duration else {
        raw.curves.push(c);
        return;
    };
    let out_of_range = |k: usize, msg: String, expected: &str, sink: &mut Sink| {
        sink.error("E192", &p[k].value_loc(), msg, expected.to_string());
    };
    let shape = match kind {
        PulseKind::HalfSine => Some(PulseShape::half_sine(amplitude, duration, start)),
        PulseKind::Haversine => Some(PulseShape::haversine(amplitude, duration, start)),
        PulseKind::Ramp => Some(PulseShape::ramp(amplitude, duration, start)),
        PulseKind::Step => Some(PulseShape::step(
            amplitude,
            start,
            duration.is_finite().then_some(duration),
        )),
        PulseKind::Triangle => {
            let r = rise.unwrap_or(0.5 * duration);
            if (0.0..=duration).contains(&r) {
                Some(PulseShape::triangle(amplitude, duration, start, r))
            } else {
                out_of_range(
                    3,
                    format!(
                        "RISE = {r}: the triangle's peak must lie within its duration DUR = {duration}"
                    ),
                    "a time to the peak from 0 to DUR (blank: DUR / 2, a symmetric triangle)",
                    sink,
                );
                None
            }
        }
        PulseKind::Trapezoid => {
            let mut times = [None, None];
            for (i, (k, v, what)) in [(3, rise, "rise"), (4, fall, "fall")]
                .into_iter()
                .enumerate()
            {
                match v {
                    None => missing(
                        &p[k],
                        &format!("the {what} time of the trapezoid, >= 0"),
                        sink,
                    ),
                    Some(t) if t < 0.0 => out_of_range(
                        k,
                        format!(
                            "{} = {t}: the trapezoid's {what} time must be >= 0",
                            p[k].loc.field
                        ),
                        "a time >= 0 (0: a jump)",
                        sink,
                    ),
                    Some(t) => times[i] = Some(t),
                }
            }
            match times {
                [Some(r), Some(fl)] if r + fl <= duration => {
                    Some(PulseShape::trapezoid(amplitude, duration, start, r, fl))
                }
                [Some(r), Some(fl)] => {
                    out_of_range(
                        4,
                        format!(
                            "RISE + FALL = {r} + {fl} = {} is longer than the trapezoid's duration DUR = {duration}",
                            r + fl
                        ),
                        "RISE + FALL <= DUR (equal: a triangle)",
                        sink,
                    );
                    None
                }
                _ => None,
            }
        }
    };
    if let (Some(shape), true) = (shape, ok) {
        (c.x, c.y) = shape.sample();
        c.shape = Some(shape);
        c.complete = true;
    }
    raw.curves.push(c);
}
