//! The names of every channel a run of a model writes to its CSV files
//! (docs/output-format.md), without running it: for `*PLOT` requests checked when the
//! deck is read, and for messages naming the nearest valid names.

use super::channels::{
    BODY_CHANNELS, ENERGY_CHANNELS, NODE_CHANNELS, REACTION_CHANNELS, SECTION_CHANNELS,
    SECTION_PREFIX, SPRING_CHANNELS, SPRING_PREFIX,
};
use super::families::layouts;
use crate::model::Model;

/// Every CSV channel name of a run of `model`, in file order: bodies.csv, nodes.csv,
/// springs.csv, energies.csv, elements.csv, sections.csv (the output requests choose
/// the bodies, nodes and springs, as for the CSV writer).
pub fn channel_names(model: &Model) -> Vec<String> {
    let all = |n: usize| (0..n).collect::<Vec<_>>();
    let pick = |chosen: &Option<Vec<usize>>, n: usize| {
        chosen
            .clone()
            .unwrap_or_else(|| all(n))
            .into_iter()
            .filter(move |&i| i < n)
    };
    let mut out = Vec::new();
    for b in pick(&model.outputs.bodies, model.bodies.len()) {
        let id = model.bodies[b].id;
        out.extend(BODY_CHANNELS.iter().map(|(c, _)| format!("B{id}.{c}")));
        if model.is_constrained(b) {
            out.extend(REACTION_CHANNELS.iter().map(|(c, _)| format!("B{id}.{c}")));
        }
    }
    for n in pick(&model.outputs.secondary_nodes, model.secondary_nodes.len()) {
        let id = model.secondary_nodes[n].id;
        out.extend(NODE_CHANNELS.iter().map(|(c, _)| format!("N{id}.{c}")));
    }
    for s in pick(&model.outputs.springs, model.springs.len()) {
        let id = model.springs[s].id;
        out.extend(
            SPRING_CHANNELS
                .iter()
                .map(|(c, _)| format!("{SPRING_PREFIX}{id}.{c}")),
        );
    }
    out.extend(ENERGY_CHANNELS.iter().map(|(c, _)| format!("E.{c}")));
    for f in layouts(model) {
        for id in &f.ids {
            out.extend(
                f.channels
                    .iter()
                    .map(|c| format!("{}{id}.{}", f.prefix, c.name)),
            );
        }
    }
    for s in &model.sections {
        out.extend(
            SECTION_CHANNELS
                .iter()
                .map(|(c, _)| format!("{SECTION_PREFIX}{}.{c}", s.id)),
        );
    }
    out
}

/// Levenshtein's edit distance (insertions, deletions and substitutions of one
/// character each cost 1), by the Wagner-Fischer recurrence.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let next = (row[j + 1] + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

/// The `n` names nearest to `name` by edit distance (ties in file order).
pub fn nearest<'a>(name: &str, names: &'a [String], n: usize) -> Vec<&'a str> {
    let mut scored: Vec<(usize, usize, &str)> = names
        .iter()
        .enumerate()
        .map(|(i, s)| (edit_distance(name, s), i, s.as_str()))
        .collect();
    scored.sort();
    scored.into_iter().take(n).map(|(_, _, s)| s).collect()
}
