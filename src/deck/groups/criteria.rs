//! *CRITERIA: injury criteria computed when the run ends. One card per criterion,
//! the criterion's name in columns 1-10 choosing the card's layout (like *CONTROL
//! card 3's MODE), and an optional UNITS card giving the SI value of the model's time,
//! length and force units.

use super::super::card::{Card, Section, split};
use super::super::diagnostic::{Loc, Sink};
use super::fields::*;
use super::layouts::*;
use super::*;

/// What a criterion card names, before ids are resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CriterionName {
    Hic15,
    Hic36,
    Hic,
    Peak,
    A3ms,
    A3msContinuous,
    Bric,
    Nij,
    Dri,
    Nic,
}

impl CriterionName {
    pub const ALL: [(&'static str, CriterionName); 10] = [
        ("HIC15", CriterionName::Hic15),
        ("HIC36", CriterionName::Hic36),
        ("HIC", CriterionName::Hic),
        ("PEAK", CriterionName::Peak),
        ("A3MS", CriterionName::A3ms),
        ("A3MSC", CriterionName::A3msContinuous),
        ("BRIC", CriterionName::Bric),
        ("NIJ", CriterionName::Nij),
        ("DRI", CriterionName::Dri),
        ("NIC", CriterionName::Nic),
    ];

    fn layout(self) -> &'static [super::super::card::Spec] {
        match self {
            CriterionName::Bric => CRITERIA_BRIC,
            CriterionName::Nij => CRITERIA_NIJ,
            CriterionName::Dri => CRITERIA_DRI,
            CriterionName::Nic => CRITERIA_NIC,
            _ => CRITERIA_ACCELERATION,
        }
    }
}

/// One criterion card as read: its item (a body or a cross section), its filter class
/// (None: the criterion's default class; Some(0): unfiltered), and up to four optional
/// numbers whose meaning the criterion gives (None: blank, the default).
#[derive(Debug, Clone)]
pub struct RawCriterion {
    pub name: CriterionName,
    pub name_loc: Loc,
    pub item: Option<u32>,
    pub item_loc: Loc,
    pub cfc: Option<f64>,
    pub cfc_loc: Loc,
    /// Integer fields after CFC (BrIC's CID, DRI's DOF, NIC's T1 and DOF).
    pub ints: Vec<(Option<i64>, Loc)>,
    /// Real parameters (BrIC's critical speeds, Nij's intercepts, ...).
    pub reals: Vec<(Option<f64>, Loc)>,
}

/// The UNITS card: SI value of one model unit of time, length and force.
#[derive(Debug, Clone, Default)]
pub struct RawCriteriaUnits {
    pub seconds: Option<f64>,
    pub metres: Option<f64>,
    pub newtons: Option<f64>,
    pub loc: Option<Loc>,
}

#[derive(Debug, Clone, Default)]
pub struct RawCriteria {
    pub units: RawCriteriaUnits,
    pub criteria: Vec<RawCriterion>,
    /// The group's header, where group-level messages point.
    pub header: Option<Loc>,
}

const NAMES: &str = "UNITS, HIC15, HIC36, HIC, PEAK, A3MS, A3MSC, BRIC, NIJ, DRI or NIC";

pub(super) fn criteria(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*CRITERIA";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "one card per criterion: NAME ITEM CFC ... (NAME = HIC15, HIC36, HIC, PEAK, A3MS, A3MSC, BRIC, NIJ, DRI or NIC)",
            sink,
        );
    }
    let c = raw.criteria.get_or_insert_with(RawCriteria::default);
    c.header.get_or_insert_with(|| s.header.whole(G));
    for card in &s.cards {
        let word = mode_word(card);
        if word == "UNITS" {
            units_card(card, c, sink);
            continue;
        }
        let Some(&(_, name)) = CriterionName::ALL.iter().find(|(w, _)| *w == word) else {
            let f = split(card, G, CRITERIA_ACCELERATION, false, sink);
            let what = format!("a criterion name: {NAMES}");
            if word.is_empty() {
                missing(&f[0], &what, sink);
            } else {
                sink.error(
                    "E290",
                    &f[0].value_loc(),
                    format!("criterion `{word}` is not known"),
                    what,
                );
            }
            continue;
        };
        let f = split(card, G, name.layout(), false, sink);
        let item = req_id(
            &f[1],
            match name {
                CriterionName::Nij => "the id of the *CROSS SECTION at the occipital condyles",
                CriterionName::Dri => "the seat's body (a primary node id)",
                CriterionName::Nic | CriterionName::Bric => "the head's body (a primary node id)",
                _ => {
                    "the body whose centre-of-gravity acceleration is measured (a primary node id)"
                }
            },
            sink,
        );
        let cfc = match blank_real(&f[2], sink) {
            Some(Some(v)) if v < 0.0 || !v.is_finite() => {
                range(
                    &f[2],
                    format!("CFC = {v} is not a channel frequency class"),
                    "a class > 0 in Hz (60, 180, 600, 1000, ...), 0 for unfiltered, or blank for the criterion's default class",
                    sink,
                );
                None
            }
            Some(v) => v,
            None => None,
        };
        let (ints, reals) = match name {
            CriterionName::Bric => (1, 3),
            CriterionName::Nij => (0, 4),
            CriterionName::Dri => (1, 2),
            CriterionName::Nic => (2, 1),
            _ => (0, 0),
        };
        let mut r = RawCriterion {
            name,
            name_loc: f[0].value_loc(),
            item,
            item_loc: f[1].value_loc(),
            cfc,
            cfc_loc: f[2].value_loc(),
            ints: vec![],
            reals: vec![],
        };
        for field in &f[3..3 + ints] {
            let v = match field.int(sink) {
                super::super::card::V::Val(v) => Some(v),
                _ => None,
            };
            r.ints.push((v, field.value_loc()));
        }
        for field in &f[3 + ints..3 + ints + reals] {
            r.reals
                .push((blank_real(field, sink).flatten(), field.value_loc()));
        }
        c.criteria.push(r);
    }
}

fn units_card(card: &Card, c: &mut RawCriteria, sink: &mut Sink) {
    const G: &str = "*CRITERIA";
    let f = split(card, G, CRITERIA_UNITS, false, sink);
    if let Some(first) = &c.units.loc {
        sink.error(
            "E118",
            &f[0].value_loc(),
            format!(
                "a second UNITS card in *CRITERIA (the first is on line {}); this one is ignored",
                first.line
            ),
            "one UNITS card",
        );
        return;
    }
    let mut read = |k: usize, what: &str| {
        let v = blank_real(&f[k], sink).flatten();
        positive(&f[k], v, what, sink)
    };
    c.units = RawCriteriaUnits {
        seconds: read(
            1,
            "the SI value of the model's time unit in s, > 0 (0.001 for ms)",
        ),
        metres: read(
            2,
            "the SI value of the model's length unit in m, > 0 (0.001 for mm)",
        ),
        newtons: read(
            3,
            "the SI value of the model's force unit in N, > 0 (1000 for kN)",
        ),
        loc: Some(f[0].value_loc()),
    };
}
