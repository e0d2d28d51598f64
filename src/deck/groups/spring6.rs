//! *SPRING6: seven cards per coupled spring: the ends and frame, the 21 stiffness
//! coefficients on three cards, the 21 damping coefficients on three cards.

use super::super::card::{Card, Section, split};
use super::super::diagnostic::{Loc, Sink};
use super::ends::{RawEnds, ends};
use super::fields::*;
use super::layouts::*;
use super::records::records;
use super::*;
use nalgebra::Matrix6;

#[derive(Debug, Clone)]
pub struct RawSpring6 {
    pub ends: RawEnds,
    /// Frame id (None: global axes).
    pub frame: Option<u32>,
    pub frame_loc: Loc,
    /// None when a coefficient was unreadable, a card missing, or the matrix is not
    /// positive semi-definite (already reported).
    pub stiffness: Option<Matrix6<f64>>,
    pub damping: Option<Matrix6<f64>>,
}

/// Cards per coupled spring.
const CARDS: usize = 7;

pub(super) fn spring6(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*SPRING6";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "seven cards per coupled spring: ID N1 N2 CID, three stiffness cards K11..K66, three damping cards C11..C66",
            sink,
        );
    }
    let layout = |_: &Card, k: usize| match k {
        0 => ENDS_FRAME,
        1..=3 => K_CARDS[k - 1],
        _ => C_CARDS[(k - 4).min(2)],
    };
    for rec in records(&s.cards, CARDS, layout, G, "coupled spring", sink) {
        let group = rec.cards;
        let f = split(&group[0], G, ENDS_FRAME, false, sink);
        let ends = ends(&f, "coupled spring", sink);
        let frame = opt_id(&f[3], sink).flatten();
        let mut sp = RawSpring6 {
            ends,
            frame,
            frame_loc: f[3].value_loc(),
            stiffness: None,
            damping: None,
        };
        if group.len() < CARDS {
            missing_second_card(
                group.last().unwrap_or(&group[0]),
                G,
                format!(
                    "coupled spring {} has {} of its {CARDS} cards {}",
                    sp.ends.name(),
                    group.len(),
                    rec.short_reason("coupled spring")
                ),
                "after ID N1 N2 CID: K11..K23, K24..K44, K45..K66, then C11..C23, C24..C44, C45..C66 (write 0. on a card of zeros)",
                sink,
            );
        } else {
            let name = sp.ends.name();
            sp.stiffness = matrix(&group[1..4], &K_CARDS, "stiffness", &name, sink);
            sp.damping = matrix(&group[4..7], &C_CARDS, "damping", &name, sink);
            if sp.stiffness == Some(Matrix6::zeros()) && sp.damping == Some(Matrix6::zeros()) {
                sink.error(
                    "E229",
                    &group[0].whole(G),
                    format!("coupled spring {name} has neither stiffness nor damping"),
                    "a non-zero stiffness or damping coefficient",
                );
            }
        }
        raw.springs6.push(sp);
    }
}

/// Reads a symmetric matrix from its three cards: diagonal terms >= 0 (E215), the whole
/// positive semi-definite (E230).
fn matrix(
    cards: &[Card],
    layouts: &[&[super::super::card::Spec]; 3],
    what: &str,
    name: &str,
    sink: &mut Sink,
) -> Option<Matrix6<f64>> {
    const G: &str = "*SPRING6";
    let mut m = Matrix6::zeros();
    let mut ok = true;
    let mut k = 0;
    for (card, specs) in cards.iter().zip(layouts) {
        for field in split(card, G, specs, false, sink) {
            let (i, j) = UPPER[k];
            k += 1;
            let v = if i == j {
                coefficient(&field, Some(0.0), what, sink)
            } else {
                opt_real(&field, 0.0, sink)
            };
            match v {
                Some(v) => {
                    m[(i, j)] = v;
                    m[(j, i)] = v;
                }
                None => ok = false,
            }
        }
    }
    if !ok {
        return None;
    }
    if let Some((lambda, vector)) = negative_mode(&m) {
        let mut loc = cards[0].whole(G);
        loc.field = if what == "stiffness" {
            "K11-K66"
        } else {
            "C11-C66"
        };
        // Components that round to zero are printed as 0.000, never -0.000.
        let v: Vec<String> = vector
            .iter()
            .map(|&x| format!("{:.3}", if x.abs() < 5e-4 { 0.0 } else { x }))
            .collect();
        sink.error(
            "E230",
            &loc,
            format!(
                "the {what} matrix of coupled spring {name} is not positive semi-definite: its smallest eigenvalue is {lambda:.6e}, along ({})",
                v.join(", ")
            ),
            format!("a {what} matrix with no negative eigenvalue (coupling terms K_ij^2 <= K_ii K_jj at least)"),
        );
        return None;
    }
    Some(m)
}

/// The smallest eigenvalue and its eigenvector when the symmetric matrix `m` is not
/// positive semi-definite. The test is made on the matrix scaled to a unit diagonal,
/// whose eigenvalues are free of the units of translation and rotation, so that a
/// round-off negative of the order of 1e-16 of the largest term is not taken for one.
fn negative_mode(m: &Matrix6<f64>) -> Option<(f64, nalgebra::Vector6<f64>)> {
    let d: Vec<f64> = (0..6).map(|i| m[(i, i)]).collect();
    let mut scaled = Matrix6::zeros();
    let mut indefinite = false;
    for i in 0..6 {
        for j in 0..6 {
            if d[i] > 0.0 && d[j] > 0.0 {
                scaled[(i, j)] = m[(i, j)] / (d[i] * d[j]).sqrt();
            } else if m[(i, j)] != 0.0 {
                // A coupling to a degree of freedom without stiffness of its own.
                indefinite = true;
            }
        }
    }
    let smallest = |e: &nalgebra::SymmetricEigen<f64, nalgebra::U6>| {
        (0..6)
            .min_by(|&a, &b| e.eigenvalues[a].total_cmp(&e.eigenvalues[b]))
            .unwrap_or(0)
    };
    if !indefinite {
        let e = scaled.symmetric_eigen();
        if e.eigenvalues[smallest(&e)] >= -1e-12 {
            return None;
        }
    }
    let e = m.symmetric_eigen();
    let k = smallest(&e);
    let mut v = e.eigenvectors.column(k).into_owned();
    // The sign that makes the largest component positive, so the message is one text.
    if v.iter()
        .fold(0.0_f64, |a, &x| if x.abs() > a.abs() { x } else { a })
        < 0.0
    {
        v = -v;
    }
    Some((e.eigenvalues[k], v))
}
