//! Card groups: the card layouts of every group and their field-level checks.
//! Produces raw records (user ids, values, locations); `check` resolves them.

use super::card::{Card, Field, Section, Spec, V, int, real, split, text};
use super::diagnostic::{Loc, Sink};
use crate::model::{Mat3, Units, Vec3};

pub const TITLE: &[Spec] = &[text("TITLE", 80)];
pub const UNITS: &[Spec] = &[
    text("LENGTH", 10),
    text("MASS", 10),
    text("TIME", 10),
    text("FORCE", 10),
];
pub const CONTROL1: &[Spec] = &[
    real("TEND"),
    real("DT"),
    real("DTFRAC"),
    real("DTPRINT"),
    real("DTOUT"),
    real("DTPLOT"),
];
pub const CONTROL2: &[Spec] = &[
    real("GX"),
    real("GY"),
    real("GZ"),
    real("GUNIT"),
    int("NPAR"),
];
pub const PRIMARY1: &[Spec] = &[
    int("ID"),
    real("X"),
    real("Y"),
    real("Z"),
    real("MASS"),
    text("FIXED", 10),
];
pub const PRIMARY2: &[Spec] = &[
    real("IXX"),
    real("IYY"),
    real("IZZ"),
    real("IXY"),
    real("IYZ"),
    real("IZX"),
];
pub const SECONDARY: &[Spec] = &[int("ID"), int("PID"), real("X"), real("Y"), real("Z")];
pub const CURVE_DEF: &[Spec] = &[int("LCID"), int("NPTS"), int("EXTRAP"), text("TITLE", 50)];
pub const CURVE_PTS: &[Spec] = &[
    real("X1"),
    real("Y1"),
    real("X2"),
    real("Y2"),
    real("X3"),
    real("Y3"),
    real("X4"),
    real("Y4"),
];
pub const SPRING1: &[Spec] = &[
    int("ID"),
    int("N1"),
    int("N2"),
    int("ACTION"),
    real("L0"),
    real("SLACK"),
];
pub const SPRING2: &[Spec] = &[real("K"), int("LCID"), real("SCALE"), real("C")];
pub const MOTION: &[Spec] = &[
    int("NODE"),
    int("DOF"),
    int("KIND"),
    int("LCID"),
    real("SF"),
    real("TSF"),
    real("TSTART"),
    int("G"),
];
pub const VELOCITY: &[Spec] = &[
    int("NODE"),
    real("VX"),
    real("VY"),
    real("VZ"),
    real("WX"),
    real("WY"),
    real("WZ"),
];
pub const LOAD: &[Spec] = &[
    int("NODE"),
    int("DOF"),
    int("LCID"),
    real("SF"),
    real("TSF"),
    real("TSTART"),
    int("G"),
];
pub const OUTPUT: &[Spec] = &[
    text("KIND", 10),
    int("ID1"),
    int("ID2"),
    int("ID3"),
    int("ID4"),
    int("ID5"),
    int("ID6"),
    int("ID7"),
];
pub const PLOT: &[Spec] = &[text("CHANNEL", 30), text("TITLE", 50)];

#[derive(Debug, Clone)]
pub struct Control {
    pub end_time: Option<f64>,
    pub dt: Option<f64>,
    pub dt_fraction: f64,
    pub print: Option<f64>,
    pub output: Option<f64>,
    pub plot: Option<f64>,
    pub gravity: Vec3,
    pub g_unit: f64,
    pub parallel_threshold: usize,
}

#[derive(Debug, Clone)]
pub struct Primary {
    pub id: Option<u32>,
    pub id_loc: Loc,
    /// None when a coordinate was unreadable.
    pub position: Option<Vec3>,
    pub mass: Option<f64>,
    pub mass_loc: Loc,
    /// None when a field of the second card was unreadable or the card is missing.
    pub inertia: Option<Mat3>,
    pub inertia_loc: Loc,
    pub fixed: [bool; 6],
    pub fixed_loc: Loc,
}

#[derive(Debug, Clone)]
pub struct Secondary {
    pub id: Option<u32>,
    pub id_loc: Loc,
    pub parent: Option<u32>,
    pub parent_loc: Loc,
    /// None when a coordinate was unreadable.
    pub position: Option<Vec3>,
}

#[derive(Debug, Clone)]
pub struct RawCurve {
    pub id: Option<u32>,
    pub id_loc: Loc,
    pub linear: bool,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Location of each point's abscissa field.
    pub x_locs: Vec<Loc>,
    /// All point fields read and the count matched.
    pub complete: bool,
}

#[derive(Debug, Clone)]
pub struct RawSpring {
    pub id: Option<u32>,
    pub id_loc: Loc,
    pub nodes: [Option<u32>; 2],
    pub node_locs: [Loc; 2],
    pub action: u8,
    /// Outer None: unreadable; inner None: blank (initial distance).
    pub free_length: Option<Option<f64>>,
    pub free_length_loc: Loc,
    pub slack: f64,
    pub stiffness: f64,
    /// Curve id (None: linear).
    pub curve: Option<u32>,
    pub curve_loc: Loc,
    pub scale: f64,
    pub damping: f64,
}

#[derive(Debug, Clone)]
pub struct RawFunction {
    pub curve: Option<u32>,
    pub curve_loc: Loc,
    pub value_scale: f64,
    pub time_scale: f64,
    pub time_start: f64,
    pub in_g: bool,
}

#[derive(Debug, Clone)]
pub struct RawMotion {
    pub node: Option<u32>,
    pub node_loc: Loc,
    pub dof: Option<usize>,
    pub dof_loc: Loc,
    pub kind: u8,
    pub function: RawFunction,
}

#[derive(Debug, Clone)]
pub struct RawVelocity {
    pub node: Option<u32>,
    pub node_loc: Loc,
    pub v: [f64; 6],
    pub v_locs: Vec<Loc>,
}

#[derive(Debug, Clone)]
pub struct RawLoad {
    pub node: Option<u32>,
    pub node_loc: Loc,
    pub dof: Option<usize>,
    pub function: RawFunction,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutKind {
    Body,
    Node,
    Spring,
}

#[derive(Debug, Clone)]
pub struct RawOutput {
    pub kind: OutKind,
    pub ids: Vec<(u32, Loc)>,
}

/// Everything the groups held, before cross-checks.
#[derive(Debug, Default)]
pub struct Raw {
    pub title: Option<String>,
    pub units: Option<Units>,
    pub control: Option<Control>,
    pub primaries: Vec<Primary>,
    pub secondaries: Vec<Secondary>,
    pub curves: Vec<RawCurve>,
    pub springs: Vec<RawSpring>,
    pub motions: Vec<RawMotion>,
    pub velocities: Vec<RawVelocity>,
    pub loads: Vec<RawLoad>,
    pub outputs: Vec<RawOutput>,
    pub plots: Vec<(String, String)>,
    /// First header card of the deck (where deck-level messages point).
    pub first_card: Option<Loc>,
}

// ---- field helpers -------------------------------------------------------

fn missing(f: &Field, what: &str, sink: &mut Sink) {
    sink.error(
        "E112",
        &f.loc,
        format!("missing required field {}: {what}", f.loc.field),
        what.to_string(),
    );
}

fn range(f: &Field, msg: String, expected: &str, sink: &mut Sink) {
    sink.error("E113", &f.value_loc(), msg, expected.to_string());
}

/// Required real.
fn req_real(f: &Field, what: &str, sink: &mut Sink) -> Option<f64> {
    match f.real(sink) {
        V::Val(v) => Some(v),
        V::Blank => {
            missing(f, what, sink);
            None
        }
        V::Bad => None,
    }
}

/// Real with a default for blank; None when unreadable.
fn opt_real(f: &Field, default: f64, sink: &mut Sink) -> Option<f64> {
    match f.real(sink) {
        V::Val(v) => Some(v),
        V::Blank => Some(default),
        V::Bad => None,
    }
}

/// Real or blank (Some(None)); None when unreadable.
fn blank_real(f: &Field, sink: &mut Sink) -> Option<Option<f64>> {
    match f.real(sink) {
        V::Val(v) => Some(Some(v)),
        V::Blank => Some(None),
        V::Bad => None,
    }
}

/// Required id: integer 1..=4294967295.
fn req_id(f: &Field, what: &str, sink: &mut Sink) -> Option<u32> {
    match f.int(sink) {
        V::Val(v) if v >= 1 && v <= u32::MAX as i64 => Some(v as u32),
        V::Val(v) => {
            range(
                f,
                format!("id {v} out of range"),
                "an id from 1 to 4294967295",
                sink,
            );
            None
        }
        V::Blank => {
            missing(f, what, sink);
            None
        }
        V::Bad => None,
    }
}

/// Optional id: blank or 0 means none.
fn opt_id(f: &Field, sink: &mut Sink) -> Option<Option<u32>> {
    match f.int(sink) {
        V::Val(0) | V::Blank => Some(None),
        V::Val(v) if v >= 1 && v <= u32::MAX as i64 => Some(Some(v as u32)),
        V::Val(v) => {
            range(
                f,
                format!("id {v} out of range"),
                "blank, 0 or an id from 1 to 4294967295",
                sink,
            );
            None
        }
        V::Bad => None,
    }
}

/// Small integer code among `allowed`, blank = `default`.
fn code(f: &Field, allowed: &[i64], default: i64, expected: &str, sink: &mut Sink) -> Option<i64> {
    match f.int(sink) {
        V::Blank => Some(default),
        V::Val(v) if allowed.contains(&v) => Some(v),
        V::Val(v) => {
            range(
                f,
                format!("{} = {v} is not allowed", f.loc.field),
                expected,
                sink,
            );
            None
        }
        V::Bad => None,
    }
}

/// Required code among `allowed`.
fn req_code(f: &Field, allowed: &[i64], expected: &str, sink: &mut Sink) -> Option<i64> {
    if f.is_blank() && !f.spoiled {
        missing(f, expected, sink);
        return None;
    }
    code(f, allowed, 0, expected, sink)
}

fn positive(f: &Field, v: Option<f64>, what: &str, sink: &mut Sink) -> Option<f64> {
    match v {
        Some(x) if x > 0.0 => Some(x),
        Some(x) => {
            range(f, format!("{} = {x} must be > 0", f.loc.field), what, sink);
            None
        }
        None => None,
    }
}

fn nonneg(f: &Field, v: Option<f64>, what: &str, sink: &mut Sink) -> Option<f64> {
    match v {
        Some(x) if x >= 0.0 => Some(x),
        Some(x) => {
            range(f, format!("{} = {x} must be >= 0", f.loc.field), what, sink);
            None
        }
        None => None,
    }
}

/// Reports a group that needs at least one card but has none.
fn no_cards(s: &Section, group: &'static str, what: &str, sink: &mut Sink) {
    sink.error(
        "E114",
        &s.header.whole(group),
        format!("{group} is followed by no data card"),
        what.to_string(),
    );
}

/// E114: the first card of a two-card record has no second card before the group ends.
fn missing_second_card(
    c: &Card,
    group: &'static str,
    message: String,
    expected: &str,
    sink: &mut Sink,
) {
    let end = c.chars.iter().rposition(|&ch| ch != ' ').unwrap_or(0) + 1;
    sink.error("E114", &c.loc(1, end, group, ""), message, expected);
}

fn extra_card(card: &Card, group: &'static str, what: &str, sink: &mut Sink) {
    sink.error(
        "E117",
        &card.whole(group),
        format!("extra card in {group}: {what}"),
        "a new header card before further data",
    );
}

const DOF_EXPECTED: &str = "1 X, 2 Y, 3 Z, 4 RX, 5 RY, 6 RZ";

// ---- groups ----------------------------------------------------------------

pub fn parse(sections: &[Section], sink: &mut Sink) -> Raw {
    let mut raw = Raw::default();
    let mut seen: Vec<(&str, usize)> = Vec::new();
    for s in sections {
        if raw.first_card.is_none() {
            raw.first_card = Some(s.header.whole(""));
        }
        let once = matches!(s.keyword.as_str(), "TITLE" | "UNITS" | "CONTROL");
        if once {
            if let Some(&(_, l)) = seen.iter().find(|(k, _)| *k == s.keyword) {
                sink.error(
                    "E118",
                    &s.header.whole(super::card::group_name(&s.keyword)),
                    format!(
                        "*{} given twice (first on line {l}); this one is ignored",
                        s.keyword
                    ),
                    format!("one *{} group", s.keyword),
                );
                continue;
            }
            seen.push((s.keyword.as_str(), s.header.line));
        }
        match s.keyword.as_str() {
            "TITLE" => title(s, &mut raw, sink),
            "UNITS" => units(s, &mut raw, sink),
            "CONTROL" => control(s, &mut raw, sink),
            "PRIMARY NODE" => primary(s, &mut raw, sink),
            "SECONDARY NODE" => secondary(s, &mut raw, sink),
            "CURVE" => curve(s, &mut raw, sink),
            "SPRING" => spring(s, &mut raw, sink),
            "PRESCRIBED MOTION" => motion(s, &mut raw, sink),
            "INITIAL VELOCITY" => velocity(s, &mut raw, sink),
            "LOAD" => load(s, &mut raw, sink),
            "OUTPUT" => output(s, &mut raw, sink),
            "PLOT" => plot(s, &mut raw, sink),
            _ => {}
        }
    }
    raw
}

fn title(s: &Section, raw: &mut Raw, sink: &mut Sink) {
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

fn units(s: &Section, raw: &mut Raw, sink: &mut Sink) {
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

fn control(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*CONTROL";
    let mut c = Control {
        end_time: None,
        dt: None,
        dt_fraction: 0.9,
        print: None,
        output: None,
        plot: None,
        gravity: Vec3::zeros(),
        g_unit: 9.80665,
        parallel_threshold: 4096,
    };
    let Some(card) = s.cards.first() else {
        no_cards(s, G, "a card with at least the end time TEND", sink);
        raw.control = Some(c);
        return;
    };
    let f = split(card, G, CONTROL1, false, sink);
    let end = req_real(&f[0], "the end time of the run, > 0", sink);
    c.end_time = positive(&f[0], end, "an end time > 0", sink);
    if let Some(Some(dt)) = blank_real(&f[1], sink) {
        c.dt = positive(
            &f[1],
            Some(dt),
            "a time step > 0, or blank for DTFRAC x critical step",
            sink,
        );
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
    c.print = iv(3, sink);
    c.output = iv(4, sink);
    c.plot = iv(5, sink);
    if let Some(card) = s.cards.get(1) {
        let f = split(card, G, CONTROL2, false, sink);
        for (k, fk) in f.iter().take(3).enumerate() {
            c.gravity[k] = opt_real(fk, 0.0, sink).unwrap_or(0.0);
        }
        let gu = opt_real(&f[3], 9.80665, sink);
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
    if let Some(card) = s.cards.get(2) {
        extra_card(card, G, "*CONTROL has two cards", sink);
    }
    raw.control = Some(c);
}

/// Three coordinates (blank = 0); None when one is unreadable.
fn coords(f: &[Field], sink: &mut Sink) -> Option<Vec3> {
    let v: Vec<Option<f64>> = f.iter().map(|x| opt_real(x, 0.0, sink)).collect();
    Some(Vec3::new(v[0]?, v[1]?, v[2]?))
}

fn fixed_code(f: &Field, sink: &mut Sink) -> [bool; 6] {
    let mut out = [false; 6];
    if f.spoiled || f.is_blank() {
        return out;
    }
    let t = f.text(sink);
    if t.len() != 6 || !t.chars().all(|c| c == '0' || c == '1') {
        sink.error(
            "E119",
            &f.value_loc(),
            format!("fixed-DOF code `{t}` is not six digits 0 or 1"),
            "six digits 0/1 for X Y Z RX RY RZ, e.g. 110111, or blank (all free)",
        );
        return out;
    }
    for (k, c) in t.chars().enumerate() {
        out[k] = c == '1';
    }
    out
}

fn primary(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*PRIMARY NODE";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "two cards per node: ID X Y Z MASS FIXED, then IXX IYY IZZ IXY IYZ IZX",
            sink,
        );
    }
    for pair in s.cards.chunks(2) {
        let f = split(&pair[0], G, PRIMARY1, false, sink);
        let id = req_id(&f[0], "the node id, an integer >= 1", sink);
        let position = coords(&f[1..4], sink);
        let mass = opt_real(&f[4], 0.0, sink);
        let fixed = fixed_code(&f[5], sink);
        let mut p = Primary {
            id,
            id_loc: f[0].value_loc(),
            position,
            mass,
            mass_loc: f[4].value_loc(),
            inertia: None,
            inertia_loc: pair[0].loc(1, 60, G, "IXX-IZX"),
            fixed,
            fixed_loc: f[5].loc.clone(),
        };
        match pair.get(1) {
            None => missing_second_card(
                &pair[0],
                G,
                format!(
                    "primary node {} has no inertia card (the group ends here)",
                    id.map(|i| i.to_string()).unwrap_or("?".into())
                ),
                "a second card IXX IYY IZZ IXY IYZ IZX after every node card",
                sink,
            ),
            Some(c2) => {
                let g = split(c2, G, PRIMARY2, false, sink);
                let v: Vec<Option<f64>> = g.iter().map(|x| opt_real(x, 0.0, sink)).collect();
                if v.iter().all(|x| x.is_some()) {
                    let v: Vec<f64> = v.into_iter().flatten().collect();
                    p.inertia = Some(Mat3::new(
                        v[0], v[3], v[5], //
                        v[3], v[1], v[4], //
                        v[5], v[4], v[2],
                    ));
                }
                p.inertia_loc = c2.loc(1, 60, G, "IXX-IZX");
            }
        }
        raw.primaries.push(p);
    }
}

fn secondary(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*SECONDARY NODE";
    if s.cards.is_empty() {
        no_cards(s, G, "one card per node: ID PID X Y Z", sink);
    }
    for card in &s.cards {
        let f = split(card, G, SECONDARY, false, sink);
        let id = req_id(&f[0], "the node id, an integer >= 1", sink);
        let parent = req_id(
            &f[1],
            "the id of the primary node that carries this node",
            sink,
        );
        let position = coords(&f[2..5], sink);
        raw.secondaries.push(Secondary {
            id,
            id_loc: f[0].value_loc(),
            parent,
            parent_loc: f[1].value_loc(),
            position,
        });
    }
}

fn curve(s: &Section, raw: &mut Raw, sink: &mut Sink) {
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

fn spring(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*SPRING";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "two cards per spring: ID N1 N2 ACTION L0 SLACK, then K LCID SCALE C",
            sink,
        );
    }
    for pair in s.cards.chunks(2) {
        let f = split(&pair[0], G, SPRING1, false, sink);
        let id = req_id(&f[0], "the spring id, an integer >= 1", sink);
        let n1 = req_id(&f[1], "the id of the first node", sink);
        let n2 = req_id(&f[2], "the id of the second node", sink);
        let action = code(
            &f[3],
            &[0, 1, 2],
            0,
            "0 both (default), 1 tension only, 2 compression only",
            sink,
        );
        let l0 = match blank_real(&f[4], sink) {
            Some(Some(v)) => nonneg(
                &f[4],
                Some(v),
                "a free length >= 0, or blank for the initial distance",
                sink,
            )
            .map(Some),
            other => other,
        };
        let slack = nonneg(
            &f[5],
            opt_real(&f[5], 0.0, sink),
            "a slack >= 0 (default 0)",
            sink,
        );
        if action.is_some_and(|a| a != 1) && slack.is_some_and(|s| s != 0.0) {
            sink.warn(
                "W308",
                &f[5].value_loc(),
                "SLACK acts only on a tension-only spring (ACTION 1); ignored",
                "blank SLACK, or ACTION = 1",
            );
        }
        let mut sp = RawSpring {
            id,
            id_loc: f[0].value_loc(),
            nodes: [n1, n2],
            node_locs: [f[1].value_loc(), f[2].value_loc()],
            action: action.unwrap_or(0) as u8,
            free_length: l0,
            free_length_loc: f[4].value_loc(),
            slack: slack.unwrap_or(0.0),
            stiffness: 0.0,
            curve: None,
            curve_loc: f[0].loc.clone(),
            scale: 1.0,
            damping: 0.0,
        };
        match pair.get(1) {
            None => missing_second_card(
                &pair[0],
                G,
                format!(
                    "spring {} has no law card (the group ends here)",
                    id.map(|i| i.to_string()).unwrap_or("?".into())
                ),
                "a second card K LCID SCALE C after every spring card",
                sink,
            ),
            Some(c2) => {
                let g = split(c2, G, SPRING2, false, sink);
                let k = opt_real(&g[0], 0.0, sink);
                let lc = opt_id(&g[1], sink).flatten();
                sp.scale = opt_real(&g[2], 1.0, sink).unwrap_or(1.0);
                let c = opt_real(&g[3], 0.0, sink);
                for (v, fld, what) in [(k, &g[0], "stiffness"), (c, &g[3], "damping")] {
                    if let Some(x) = v
                        && x < 0.0
                    {
                        sink.error(
                            "E215",
                            &fld.value_loc(),
                            format!("negative {what} {} = {x}", fld.loc.field),
                            format!("a {what} >= 0"),
                        );
                    }
                }
                if lc.is_some() && k.is_some_and(|k| k != 0.0) {
                    sink.error(
                        "E217",
                        &g[0].value_loc(),
                        format!(
                            "spring has both K = {} and curve LCID = {}",
                            k.unwrap_or(0.0),
                            lc.unwrap_or(0)
                        ),
                        "K blank when LCID is given (SCALE multiplies the curve)",
                    );
                }
                sp.stiffness = k.unwrap_or(0.0).max(0.0);
                sp.damping = c.unwrap_or(0.0).max(0.0);
                sp.curve = lc;
                sp.curve_loc = g[1].value_loc();
            }
        }
        raw.springs.push(sp);
    }
}

fn function(f: &[Field], lcid: usize, sink: &mut Sink) -> RawFunction {
    let curve = req_id(&f[lcid], "the id of a *CURVE", sink);
    let value_scale = opt_real(&f[lcid + 1], 1.0, sink).unwrap_or(1.0);
    let ts = opt_real(&f[lcid + 2], 1.0, sink);
    let time_scale = positive(
        &f[lcid + 2],
        ts,
        "model time per curve abscissa unit, > 0 (default 1)",
        sink,
    )
    .unwrap_or(1.0);
    let time_start = opt_real(&f[lcid + 3], 0.0, sink).unwrap_or(0.0);
    let g = code(
        &f[lcid + 4],
        &[0, 1],
        0,
        "0 (default) or 1: the curve is in g",
        sink,
    );
    RawFunction {
        curve,
        curve_loc: f[lcid].value_loc(),
        value_scale,
        time_scale,
        time_start,
        in_g: g == Some(1),
    }
}

fn motion(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*PRESCRIBED MOTION";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "one card per motion: NODE DOF KIND LCID SF TSF TSTART G",
            sink,
        );
    }
    for card in &s.cards {
        let f = split(card, G, MOTION, false, sink);
        let node = req_id(&f[0], "the id of a primary node", sink);
        let dof = req_code(&f[1], &[1, 2, 3, 4, 5, 6], DOF_EXPECTED, sink).map(|d| d as usize - 1);
        let kind = req_code(
            &f[2],
            &[1, 2, 3],
            "1 acceleration, 2 velocity, 3 displacement",
            sink,
        );
        let function = function(&f, 3, sink);
        raw.motions.push(RawMotion {
            node,
            node_loc: f[0].value_loc(),
            dof,
            dof_loc: f[1].value_loc(),
            kind: kind.unwrap_or(1) as u8,
            function,
        });
    }
}

fn velocity(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*INITIAL VELOCITY";
    if s.cards.is_empty() {
        no_cards(s, G, "one card per node: NODE VX VY VZ WX WY WZ", sink);
    }
    for card in &s.cards {
        let f = split(card, G, VELOCITY, false, sink);
        let node = req_id(&f[0], "the id of a primary node", sink);
        let mut v = [0.0; 6];
        for k in 0..6 {
            v[k] = opt_real(&f[k + 1], 0.0, sink).unwrap_or(0.0);
        }
        raw.velocities.push(RawVelocity {
            node,
            node_loc: f[0].value_loc(),
            v,
            v_locs: f[1..].iter().map(|x| x.value_loc()).collect(),
        });
    }
}

fn load(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*LOAD";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "one card per load: NODE DOF LCID SF TSF TSTART G",
            sink,
        );
    }
    for card in &s.cards {
        let f = split(card, G, LOAD, false, sink);
        let node = req_id(&f[0], "the id of a primary or secondary node", sink);
        let dof = req_code(
            &f[1],
            &[1, 2, 3, 4, 5, 6],
            "1 FX, 2 FY, 3 FZ, 4 MX, 5 MY, 6 MZ",
            sink,
        )
        .map(|d| d as usize - 1);
        let function = function(&f, 2, sink);
        raw.loads.push(RawLoad {
            node,
            node_loc: f[0].value_loc(),
            dof,
            function,
        });
    }
}

fn output(s: &Section, raw: &mut Raw, sink: &mut Sink) {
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

fn plot(s: &Section, raw: &mut Raw, sink: &mut Sink) {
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
        raw.plots.push((ch, title));
    }
}
