//! *OUTPUT and *PLOT.

use super::super::card::{Section, split};
use super::super::diagnostic::Sink;
use super::fields::*;
use super::layouts::*;
use super::*;

pub(super) fn output(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*OUTPUT";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "cards KIND ID1 .. ID7 with KIND = BODY, NODE or SPRING",
            sink,
        );
    }
    for card in &s.cards {
        let f = split(card, G, OUTPUT, false, sink);
        let k = f[0].text(sink).to_ascii_uppercase();
        let kind = match k.as_str() {
            "BODY" => OutKind::Body,
            "NODE" => OutKind::Node,
            "SPRING" => OutKind::Spring,
            _ => {
                if k.is_empty() {
                    missing(&f[0], "BODY, NODE or SPRING", sink);
                } else {
                    range(
                        &f[0],
                        format!("output kind `{k}` is unknown"),
                        "BODY, NODE or SPRING",
                        sink,
                    );
                }
                continue;
            }
        };
        let mut ids = Vec::new();
        for x in &f[1..] {
            if let Some(Some(id)) = opt_id(x, sink) {
                ids.push((id, x.value_loc()));
            }
        }
        raw.outputs.push(RawOutput { kind, ids });
    }
}

pub(super) fn plot(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*PLOT";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "cards CHANNEL (columns 1-30) TITLE (columns 31-80)",
            sink,
        );
    }
    for card in &s.cards {
        let f = split(card, G, PLOT, true, sink);
        let ch = f[0].text(sink);
        let title = f[1].text(sink);
        if ch.is_empty() {
            missing(&f[0], "a CSV channel name in columns 1-30", sink);
            continue;
        }
        let loc = f[0].value_loc();
        raw.plots.push((ch, title, loc));
    }
}
