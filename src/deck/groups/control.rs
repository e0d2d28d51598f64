//! *TITLE, *UNITS and *CONTROL (card 3, the solution mode, is read by
//! `solution_mode`).

use super::super::card::{Section, V, split};
use super::super::diagnostic::Sink;
use super::fields::*;
use super::layouts::*;
use super::solution_mode::solution_mode;
use super::*;
use crate::model::{Analysis, Solution, Units, Vec3};

pub(super) fn title(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*TITLE";
    let Some(card) = s.cards.first() else {
        sink.error(
            "E116",
            &s.header.whole(G),
            "*TITLE is followed by no title card",
            "a card with the title text in columns 1-80",
        );
        raw.title = Some(String::new());
        return;
    };
    let f = split(card, G, TITLE, true, sink);
    raw.title = Some(f[0].text(sink));
    if let Some(c) = s.cards.get(1) {
        extra_card(c, G, "the title is one card", sink);
    }
}

pub(super) fn units(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*UNITS";
    let Some(card) = s.cards.first() else {
        no_cards(
            s,
            G,
            "a card with the length, mass, time and force unit names",
            sink,
        );
        return;
    };
    let f = split(card, G, UNITS, false, sink);
    let d = Units::default();
    let pick = |t: String, d: String| if t.is_empty() { d } else { t };
    raw.units = Some(Units {
        length: pick(f[0].text(sink), d.length),
        mass: pick(f[1].text(sink), d.mass),
        time: pick(f[2].text(sink), d.time),
        force: pick(f[3].text(sink), d.force),
    });
    if let Some(c) = s.cards.get(1) {
        extra_card(c, G, "*UNITS has one card", sink);
    }
}

pub(super) fn control(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*CONTROL";
    let mut c = Control {
        end_time: None,
        dt: None,
        dt_loc: None,
        card1_locs: Vec::new(),
        dt_fraction: Solution::DT_FRACTION,
        dt_tolerance: Solution::DT_TOLERANCE,
        print: None,
        output: None,
        plot: None,
        gravity: Vec3::zeros(),
        g_unit: Solution::G_UNIT,
        parallel_threshold: Solution::PARALLEL_THRESHOLD,
        analysis: Analysis::default(),
    };
    let Some(card) = s.cards.first() else {
        no_cards(s, G, "a card with at least the end time TEND", sink);
        raw.control = Some(c);
        return;
    };
    // Card 2 is optional: a card after card 1 whose first field is a word (a MODE,
    // which no gravity component GX can be) is card 3, and card 2 takes its defaults.
    let (card2, card3, extra) = match s.cards.get(1) {
        Some(c) if mode_word(c).starts_with(|ch: char| ch.is_ascii_alphabetic()) => {
            (None, Some(c), s.cards.get(2))
        }
        _ => (s.cards.get(1), s.cards.get(2), s.cards.get(3)),
    };
    // Card 3 first: a modal analysis needs no end time (nor does a deck whose mode
    // is already an error).
    // An unknown mode (reported) asks for nothing more.
    let mode = card3.map(|card| solution_mode(card, sink));
    c.analysis = mode.flatten().unwrap_or_default();
    let f = split(card, G, CONTROL1, false, sink);
    c.card1_locs = f.iter().map(|x| x.value_loc()).collect();
    if matches!(mode, Some(None) | Some(Some(Analysis::Modal(_)))) && f[0].is_blank() {
        // Not used by a modal analysis; the plot files' frames span one cycle.
        c.end_time = Some(1.0);
    } else {
        let end = req_real(&f[0], "the end time of the run, > 0", sink);
        c.end_time = positive(&f[0], end, "an end time > 0", sink);
    }
    match blank_real(&f[1], sink) {
        Some(Some(dt)) => {
            c.dt_loc = Some(f[1].value_loc());
            c.dt = positive(
                &f[1],
                Some(dt),
                "a time step > 0, or blank for DTFRAC x critical step",
                sink,
            )
        }
        // The implicit integration's step is the user's choice, not a fraction of the
        // explicit limit.
        Some(None) if matches!(c.analysis, Analysis::Implicit(_)) => sink.error(
            "E271",
            &f[1].value_loc(),
            "MODE IMPLICIT needs the time step DT",
            "a time step > 0 (an implicit step may exceed the explicit critical step many times)",
        ),
        _ => {}
    }
    if let Some(fr) = opt_real(&f[2], 0.9, sink) {
        if fr > 0.0 && fr <= 1.0 {
            c.dt_fraction = fr;
        } else {
            range(
                &f[2],
                format!("DTFRAC = {fr} is not in (0, 1]"),
                "a fraction 0 < DTFRAC <= 1 (default 0.9)",
                sink,
            );
        }
    }
    let iv = |k: usize, sink: &mut Sink| -> Option<f64> {
        match blank_real(&f[k], sink) {
            Some(Some(v)) => positive(
                &f[k],
                Some(v),
                "an interval > 0, or blank for the default",
                sink,
            ),
            _ => None,
        }
    };
    if let Some(tol) = opt_real(&f[6], Solution::DT_TOLERANCE, sink) {
        if (0.0..1.0).contains(&tol) {
            c.dt_tolerance = tol;
        } else {
            range(
                &f[6],
                format!("DTTOL = {tol} is not in [0, 1)"),
                "an accuracy tolerance 0 <= DTTOL < 1 (default 1E-4; 0: the stability limit alone)",
                sink,
            );
        }
    }
    c.print = iv(3, sink);
    c.output = iv(4, sink);
    c.plot = iv(5, sink);
    if let Some(card) = card2 {
        let f = split(card, G, CONTROL2, false, sink);
        for (k, fk) in f.iter().take(3).enumerate() {
            c.gravity[k] = opt_real(fk, 0.0, sink).unwrap_or(0.0);
        }
        let gu = opt_real(&f[3], Solution::G_UNIT, sink);
        if let Some(g) = positive(
            &f[3],
            gu,
            "standard gravity in deck units, > 0 (9.80665 in SI)",
            sink,
        ) {
            c.g_unit = g;
        }
        match f[4].int(sink) {
            V::Val(n) if n >= 0 => c.parallel_threshold = n as usize,
            V::Val(n) => range(
                &f[4],
                format!("NPAR = {n} must be >= 0"),
                "an element count >= 0 (default 4096)",
                sink,
            ),
            _ => {}
        }
    }
    if let Some(card) = extra {
        let what = if card2.is_none() {
            "*CONTROL has three cards, and card 3 (the MODE) was the last of them"
        } else {
            "*CONTROL has three cards"
        };
        extra_card(card, G, what, sink);
    }
    raw.control = Some(c);
}
