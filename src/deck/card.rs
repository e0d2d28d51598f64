//! Lines -> cards -> card groups, and cards -> fields (fixed 10-column or
//! free comma-separated format), with every lexical check located to the column.

use super::diagnostic::{Loc, Sink};
use super::number::{NumberError, parse_int, parse_real};
use crate::elements::FamilyKind;

/// Last column of a card; text beyond it is an error (E104).
pub const CARD_COLUMNS: usize = 80;

/// One non-comment, non-blank line of the deck.
#[derive(Debug, Clone)]
pub struct Card {
    /// 1-based line number.
    pub line: usize,
    /// Columns 1..=80, tabs replaced by blanks.
    pub chars: Vec<char>,
    /// The whole line as shown in diagnostics (tabs shown as blanks).
    pub text: String,
    /// The line held bytes that are not UTF-8 (each shown as U+FFFD).
    pub invalid_utf8: bool,
}

impl Card {
    /// A location spanning `width` columns from `column` on this card.
    pub fn loc(
        &self,
        column: usize,
        width: usize,
        group: &'static str,
        field: &'static str,
    ) -> Loc {
        Loc {
            line: self.line,
            column,
            width,
            group,
            field,
            card_text: self.text.clone(),
        }
    }

    /// Location of the whole card (its non-blank extent).
    pub fn whole(&self, group: &'static str) -> Loc {
        let first = self.chars.iter().position(|&c| c != ' ').unwrap_or(0);
        let last = self.chars.iter().rposition(|&c| c != ' ').unwrap_or(first);
        self.loc(first + 1, last + 1 - first, group, "")
    }
}

/// A header card and the data cards that follow it.
#[derive(Debug, Clone)]
pub struct Section {
    /// Normalised keyword: upper case, single blanks, e.g. "PRIMARY NODE".
    pub keyword: String,
    pub header: Card,
    pub cards: Vec<Card>,
}

/// (keyword, group name) pairs of the groups outside the family registry.
macro_rules! groups {
    ($($keyword:literal),+ $(,)?) => {
        [$(($keyword, concat!("*", $keyword))),+]
    };
}

/// The groups before the element families', in documentation order.
const LEADING: [(&str, &str); 7] = groups![
    "TITLE",
    "UNITS",
    "CONTROL",
    "PRIMARY NODE",
    "SECONDARY NODE",
    "CURVE",
    "FILTER",
];
/// Axes for the coupled springs and discs, documented after `*SPRING`.
const FRAME: (&str, &str) = ("FRAME", "*FRAME");
/// The groups after the element families'.
const TRAILING: [(&str, &str); 8] = groups![
    "CROSS SECTION",
    "CRITERIA",
    "PRESCRIBED MOTION",
    "INITIAL VELOCITY",
    "LOAD",
    "OUTPUT",
    "PLOT",
    "END",
];
const KEYWORD_COUNT: usize = LEADING.len() + 1 + FamilyKind::COUNT + TRAILING.len();

/// Every known header keyword (normalised), in documentation order; the element
/// families' come from the registry (`FamilyInfo::keyword`).
pub const KEYWORDS: [&str; KEYWORD_COUNT] = groups_table(false);

/// Group names as diagnostics show them, in the order of `KEYWORDS`.
pub const GROUP_NAMES: [&str; KEYWORD_COUNT] = groups_table(true);

/// The keywords (or group names): LEADING, the springs', FRAME, the other families',
/// TRAILING.
const fn groups_table(names: bool) -> [&'static str; KEYWORD_COUNT] {
    const fn pick(pair: (&'static str, &'static str), names: bool) -> &'static str {
        if names { pair.1 } else { pair.0 }
    }
    let mut out = [""; KEYWORD_COUNT];
    let mut n = 0;
    let mut i = 0;
    while i < LEADING.len() {
        out[n] = pick(LEADING[i], names);
        (n, i) = (n + 1, i + 1);
    }
    let mut i = 0;
    while i < FamilyKind::COUNT {
        let kind = FamilyKind::ALL[i];
        let info = kind.info();
        out[n] = pick((info.keyword, info.group), names);
        n += 1;
        if matches!(kind, FamilyKind::Spring) {
            out[n] = pick(FRAME, names);
            n += 1;
        }
        i += 1;
    }
    let mut i = 0;
    while i < TRAILING.len() {
        out[n] = pick(TRAILING[i], names);
        (n, i) = (n + 1, i + 1);
    }
    out
}

/// The group name of a normalised keyword ("" when unknown).
pub fn group_name(keyword: &str) -> &'static str {
    KEYWORDS
        .iter()
        .position(|k| *k == keyword)
        .map(|i| GROUP_NAMES[i])
        .unwrap_or("")
}

fn is_plain(c: char) -> bool {
    c == ' ' || c.is_ascii_graphic()
}

/// Warns once per comment/text line about tabs, non-ASCII and non-UTF-8 text.
fn check_text_chars(
    chars: &[char],
    invalid_utf8: bool,
    loc: impl Fn(usize) -> Loc,
    sink: &mut Sink,
    tabs: bool,
) {
    if tabs && let Some(p) = chars.iter().position(|&c| c == '\t') {
        sink.warn(
            "W305",
            &loc(p),
            "tab character in a comment card",
            "blanks instead of tabs",
        );
    }
    if invalid_utf8 && let Some(p) = chars.iter().position(|&c| c == '\u{FFFD}') {
        sink.warn(
            "W307",
            &loc(p),
            "non-UTF-8 byte in text (shown as U+FFFD)",
            "ASCII or UTF-8 text",
        );
        return;
    }
    if let Some(p) = chars.iter().position(|&c| c != '\t' && !is_plain(c)) {
        sink.warn(
            "W306",
            &loc(p),
            format!("non-ASCII character {:?} in text", chars[p]),
            "ASCII text",
        );
    }
}

fn normalise_keyword(s: &str) -> String {
    s.split([' ', '_'])
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
        .to_ascii_uppercase()
}

/// Splits the deck into sections, reporting lexical errors of every line.
pub fn sections(bytes: &[u8], sink: &mut Sink) -> Vec<Section> {
    let mut out: Vec<Section> = Vec::new();
    let mut skipping = false; // inside an unknown or reserved group
    let mut orphan_reported = false;
    let mut ended = false;
    let mut end_warned = false;
    let mut lines: Vec<&[u8]> = bytes.split(|&b| b == b'\n').collect();
    if lines.last().is_some_and(|l| l.is_empty()) {
        lines.pop();
    }
    for (i, raw) in lines.into_iter().enumerate() {
        let line = i + 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        let (decoded, invalid_utf8) = match std::str::from_utf8(raw) {
            Ok(s) => (s.to_string(), false),
            Err(_) => (String::from_utf8_lossy(raw).into_owned(), true),
        };
        let all: Vec<char> = decoded.chars().collect();
        let text: String = all
            .iter()
            .map(|&c| if c == '\t' { ' ' } else { c })
            .collect();
        let group = if ended {
            "*END"
        } else if skipping {
            ""
        } else {
            out.last().map(|s| group_name(&s.keyword)).unwrap_or("")
        };
        let mk = |col: usize, width: usize| Loc {
            line,
            column: col,
            width,
            group,
            field: "",
            card_text: text.clone(),
        };
        if all.first() == Some(&'$') {
            check_text_chars(&all, invalid_utf8, |p| mk(p + 1, 1), sink, true);
            continue;
        }
        if ended {
            if !end_warned && all.iter().any(|&c| c != ' ' && c != '\t') {
                sink.warn(
                    "W304",
                    &mk(1, text.trim_end().chars().count()),
                    "card after *END ignored (and every card after it)",
                    "nothing after *END",
                );
                end_warned = true;
            }
            continue;
        }
        let tabs = all.iter().filter(|&&c| c == '\t').count();
        if tabs > 0 {
            let p = all.iter().position(|&c| c == '\t').unwrap_or(0);
            sink.error(
                "E105",
                &mk(p + 1, 1),
                format!("tab character in a card ({tabs} on this line); read as one blank each"),
                "blanks: every column is one character",
            );
        }
        let mut chars: Vec<char> = all
            .iter()
            .map(|&c| if c == '\t' { ' ' } else { c })
            .collect();
        if chars.len() > CARD_COLUMNS {
            let tail = &chars[CARD_COLUMNS..];
            if let Some(f) = tail.iter().position(|&c| c != ' ') {
                let l = tail.iter().rposition(|&c| c != ' ').unwrap_or(f);
                sink.error(
                    "E104",
                    &mk(CARD_COLUMNS + 1 + f, l + 1 - f),
                    format!(
                        "text past column 80: `{}`",
                        tail[f..=l].iter().collect::<String>()
                    ),
                    "nothing after column 80",
                );
            }
            chars.truncate(CARD_COLUMNS);
        }
        let Some(first) = chars.iter().position(|&c| c != ' ') else {
            continue; // blank card: ignored
        };
        let card = Card {
            line,
            chars,
            text,
            invalid_utf8,
        };
        if card.chars[first] == '*' {
            if first > 0 {
                sink.error(
                    "E111",
                    &card.loc(first + 1, 1, "", ""),
                    format!(
                        "header card starts in column {} (read as a header)",
                        first + 1
                    ),
                    "'*' in column 1",
                );
            }
            let kw_text: String = card.chars[first + 1..].iter().collect();
            let keyword = normalise_keyword(&kw_text);
            let width = kw_text.trim_end().chars().count() + 1;
            orphan_reported = false;
            if KEYWORDS.contains(&keyword.as_str()) {
                skipping = false;
                if keyword == "END" {
                    ended = true;
                    continue;
                }
                out.push(Section {
                    keyword,
                    header: card,
                    cards: Vec::new(),
                });
            } else {
                skipping = true;
                sink.error(
                    "E108",
                    &card.loc(first + 1, width, "", ""),
                    format!(
                        "unknown header keyword `*{}`; its cards are skipped",
                        kw_text.trim()
                    ),
                    format!("one of *{}", KEYWORDS.join(", *")),
                );
            }
            continue;
        }
        if skipping {
            continue;
        }
        match out.last_mut() {
            Some(s) => s.cards.push(card),
            None => {
                if !orphan_reported {
                    sink.error(
                        "E110",
                        &card.whole(""),
                        "data card before any header card (this and the following data cards are skipped)",
                        "a header card such as *TITLE or *CONTROL first",
                    );
                    orphan_reported = true;
                }
            }
        }
    }
    out
}

/// What a field holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Int,
    Text,
}

/// One field of a card layout.
#[derive(Debug, Clone, Copy)]
pub struct Spec {
    pub name: &'static str,
    pub kind: Kind,
    /// Width in columns in fixed format.
    pub width: usize,
}

pub const fn real(name: &'static str) -> Spec {
    Spec {
        name,
        kind: Kind::Real,
        width: 10,
    }
}
pub const fn int(name: &'static str) -> Spec {
    Spec {
        name,
        kind: Kind::Int,
        width: 10,
    }
}
pub const fn text(name: &'static str, width: usize) -> Spec {
    Spec {
        name,
        kind: Kind::Text,
        width,
    }
}

/// A field cut from a card: its text and where it is.
#[derive(Debug, Clone)]
pub struct Field {
    /// Characters of the field (untrimmed in fixed format, trimmed in free format).
    pub chars: Vec<char>,
    pub loc: Loc,
    pub invalid_utf8: bool,
    /// An error already covers this field (overflow across fields): no more.
    pub spoiled: bool,
}

/// A field's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum V<T> {
    Blank,
    Val(T),
    /// Unreadable; the error is already reported.
    Bad,
}

const REAL_FORMS: &str = "a real number, e.g. 1.5, -2., .5, 1.5E-3, 1.5D-3, 1.5-3, 2+4, or blank";
const INT_FORMS: &str = "an integer: optional sign and digits, e.g. 12 or -3, or blank";

impl Field {
    pub fn is_blank(&self) -> bool {
        self.chars.iter().all(|&c| c == ' ')
    }

    /// The field text, trimmed; non-ASCII text is accepted with a warning.
    pub fn text(&self, sink: &mut Sink) -> String {
        let t: String = self.chars.iter().collect();
        let loc = self.loc.clone();
        check_text_chars(
            &self.chars,
            self.invalid_utf8,
            |p| Loc {
                column: loc.column + p,
                width: 1,
                ..loc.clone()
            },
            sink,
            false,
        );
        t.trim().to_string()
    }

    /// Location of the field's non-blank text (the whole field when blank).
    pub fn value_loc(&self) -> Loc {
        let f = self.chars.iter().position(|&c| c != ' ');
        match f {
            None => self.loc.clone(),
            Some(f) => {
                let l = self.chars.iter().rposition(|&c| c != ' ').unwrap_or(f);
                Loc {
                    column: self.loc.column + f,
                    width: l + 1 - f,
                    ..self.loc.clone()
                }
            }
        }
    }

    /// Rejects non-ASCII content in a data field; true when the field is clean.
    fn ascii(&self, sink: &mut Sink) -> bool {
        if let Some(p) = self.chars.iter().position(|&c| !is_plain(c)) {
            let loc = Loc {
                column: self.loc.column + p,
                width: 1,
                ..self.loc.clone()
            };
            if self.invalid_utf8 && self.chars[p] == '\u{FFFD}' {
                sink.error(
                    "E107",
                    &loc,
                    "non-UTF-8 byte in a data field",
                    "ASCII digits, sign, '.', E or D",
                );
            } else {
                sink.error(
                    "E106",
                    &loc,
                    format!("non-ASCII character {:?} in a data field", self.chars[p]),
                    "ASCII digits, sign, '.', E or D",
                );
            }
            return false;
        }
        true
    }

    /// The field's text for a number: Blank, Bad (spoiled or not ASCII, already
    /// reported), or the characters.
    fn number_text(&self, sink: &mut Sink) -> V<String> {
        if self.spoiled {
            return V::Bad;
        }
        if self.is_blank() {
            return V::Blank;
        }
        if !self.ascii(sink) {
            return V::Bad;
        }
        V::Val(self.chars.iter().collect())
    }

    pub fn real(&self, sink: &mut Sink) -> V<f64> {
        let t = match self.number_text(sink) {
            V::Val(t) => t,
            V::Blank => return V::Blank,
            V::Bad => return V::Bad,
        };
        match parse_real(&t) {
            Ok(v) => V::Val(v),
            Err(e) => {
                let t = t.trim();
                let msg = match e {
                    NumberError::EmbeddedBlank => {
                        format!("blank inside the number `{t}` (blanks are not ignored)")
                    }
                    NumberError::Overflow => format!("`{t}` is too large for a real number"),
                    _ => format!("`{t}` is not a real number"),
                };
                sink.error("E101", &self.value_loc(), msg, REAL_FORMS);
                V::Bad
            }
        }
    }

    pub fn int(&self, sink: &mut Sink) -> V<i64> {
        let t = match self.number_text(sink) {
            V::Val(t) => t,
            V::Blank => return V::Blank,
            V::Bad => return V::Bad,
        };
        match parse_int(&t) {
            Ok(v) => V::Val(v),
            Err(e) => {
                let t = t.trim();
                let msg = match e {
                    NumberError::RealInInteger => {
                        format!("integer field holds the real number `{t}` (it is not truncated)")
                    }
                    NumberError::EmbeddedBlank => {
                        format!("blank inside the integer `{t}` (blanks are not ignored)")
                    }
                    NumberError::Overflow => format!("`{t}` is too large for an integer"),
                    NumberError::Syntax => format!("`{t}` is not an integer"),
                };
                sink.error("E102", &self.value_loc(), msg, INT_FORMS);
                V::Bad
            }
        }
    }
}

/// True when the card is in free format: a comma among its data columns.
/// `text_card` cards (title, plot) are never free format; a trailing wide text
/// field (the curve title) does not count.
pub fn is_free(card: &Card, specs: &[Spec], text_card: bool) -> bool {
    if text_card {
        return false;
    }
    let mut end = CARD_COLUMNS;
    if let Some(last) = specs.last()
        && last.kind == Kind::Text
        && last.width > 10
    {
        end = specs[..specs.len() - 1].iter().map(|s| s.width).sum();
    }
    card.chars.iter().take(end).any(|&c| c == ',')
}

/// Cuts a card into the fields of `specs` (always `specs.len()` fields).
pub fn split(
    card: &Card,
    group: &'static str,
    specs: &[Spec],
    text_card: bool,
    sink: &mut Sink,
) -> Vec<Field> {
    if is_free(card, specs, text_card) {
        split_free(card, group, specs, sink)
    } else {
        split_fixed(card, group, specs, sink)
    }
}

fn split_fixed(card: &Card, group: &'static str, specs: &[Spec], sink: &mut Sink) -> Vec<Field> {
    let at = |i: usize| card.chars.get(i).copied().unwrap_or(' ');
    let mut fields = Vec::with_capacity(specs.len());
    let mut start = 0;
    for s in specs {
        let chars: Vec<char> = (start..start + s.width).map(at).collect();
        fields.push(Field {
            chars,
            loc: card.loc(start + 1, s.width, group, s.name),
            invalid_utf8: card.invalid_utf8,
            spoiled: false,
        });
        start += s.width;
    }
    // A value running across a field boundary.
    let mut b = 0;
    for i in 0..specs.len().saturating_sub(1) {
        b += specs[i].width; // 0-based index of the next field's first column
        if fields[i].spoiled {
            continue;
        }
        if at(b - 1) != ' ' && at(b) != ' ' {
            let (lo, hi) = run_at(&at, b);
            let run: String = (lo..=hi).map(at).collect();
            let (a, z) = (b - specs[i].width + 1, b);
            sink.error(
                "E103",
                &card.loc(lo + 1, hi + 1 - lo, group, specs[i].name),
                format!(
                    "`{run}` runs from field {} (columns {a}-{z}) into field {} (columns {}-{})",
                    specs[i].name,
                    specs[i + 1].name,
                    z + 1,
                    z + specs[i + 1].width
                ),
                format!("field {} within columns {a}-{z}, then a blank or the next value in its own columns", specs[i].name),
            );
            fields[i].spoiled = true;
            fields[i + 1].spoiled = true;
        }
    }
    if start < CARD_COLUMNS && start > 0 {
        let tail = &card.chars[start.min(card.chars.len())..];
        if let Some(f) = tail.iter().position(|&c| c != ' ') {
            let l = tail.iter().rposition(|&c| c != ' ').unwrap_or(f);
            let last = specs.len() - 1;
            if f == 0 && at(start - 1) != ' ' {
                if !fields[last].spoiled {
                    let (lo, hi) = run_at(&at, start);
                    let run: String = (lo..=hi).map(at).collect();
                    sink.error(
                        "E103",
                        &card.loc(lo + 1, hi + 1 - lo, group, specs[last].name),
                        format!(
                            "`{run}` runs past column {start}, the last column of field {}",
                            specs[last].name
                        ),
                        format!(
                            "field {} ends at column {start}; columns {}-80 blank",
                            specs[last].name,
                            start + 1
                        ),
                    );
                    fields[last].spoiled = true;
                }
            } else {
                sink.error(
                    "E120",
                    &card.loc(start + f + 1, l + 1 - f, group, ""),
                    format!(
                        "text after the last field of the card (columns {}-80 must be blank)",
                        start + 1
                    ),
                    format!("{} fields: {}", specs.len(), names(specs)),
                );
            }
        }
    }
    fields
}

/// The non-blank run of columns around the boundary before 0-based column `b`.
fn run_at(at: &impl Fn(usize) -> char, b: usize) -> (usize, usize) {
    let mut lo = b - 1;
    while lo > 0 && at(lo - 1) != ' ' {
        lo -= 1;
    }
    let mut hi = b;
    while hi + 1 < CARD_COLUMNS && at(hi + 1) != ' ' {
        hi += 1;
    }
    (lo, hi)
}

fn names(specs: &[Spec]) -> String {
    specs.iter().map(|s| s.name).collect::<Vec<_>>().join(" ")
}

fn split_free(card: &Card, group: &'static str, specs: &[Spec], sink: &mut Sink) -> Vec<Field> {
    // Segments between commas; a trailing wide text field takes the rest.
    let n = specs.len();
    let tail_text = specs
        .last()
        .is_some_and(|s| s.kind == Kind::Text && s.width > 10);
    let mut segs: Vec<(usize, usize)> = Vec::new(); // [start, end) 0-based
    let mut start = 0;
    for (i, &c) in card.chars.iter().enumerate() {
        if c == ',' && !(tail_text && segs.len() + 1 == n) {
            segs.push((start, i));
            start = i + 1;
        }
    }
    segs.push((start, card.chars.len()));
    let mut fields = Vec::with_capacity(n);
    for (k, s) in specs.iter().enumerate() {
        let (a, z) = segs
            .get(k)
            .copied()
            .unwrap_or((card.chars.len(), card.chars.len()));
        let seg = &card.chars[a..z];
        let f = seg.iter().position(|&c| c != ' ');
        let (col, chars) = match f {
            None => (a + 1, Vec::new()),
            Some(f) => {
                let l = seg.iter().rposition(|&c| c != ' ').unwrap_or(f);
                (a + f + 1, seg[f..=l].to_vec())
            }
        };
        let width = chars.len().max(1);
        fields.push(Field {
            chars,
            loc: card.loc(col, width, group, s.name),
            invalid_utf8: card.invalid_utf8,
            spoiled: false,
        });
    }
    for &(a, z) in segs.iter().skip(n) {
        let seg = &card.chars[a..z];
        if let Some(f) = seg.iter().position(|&c| c != ' ') {
            let l = seg.iter().rposition(|&c| c != ' ').unwrap_or(f);
            sink.error(
                "E120",
                &card.loc(a + f + 1, l + 1 - f, group, ""),
                format!("free-format card has more than {n} fields"),
                format!("{n} fields: {}", names(specs)),
            );
            break;
        }
    }
    fields
}

#[cfg(test)]
mod keyword_tests {
    use super::*;

    /// The keywords as built from the registry are the groups of docs/deck-format.md's
    /// table of card groups, in its order, and each group name is "*" and its keyword.
    #[test]
    fn keywords_are_the_documented_groups_in_their_order() {
        let doc = include_str!("../../docs/deck-format.md");
        let documented: Vec<&str> = doc
            .lines()
            .filter_map(|l| l.strip_prefix("| `*"))
            .filter_map(|l| l.split_once('`').map(|(k, _)| k))
            .collect();
        assert_eq!(KEYWORDS.as_slice(), documented.as_slice());
        for (k, g) in KEYWORDS.iter().zip(GROUP_NAMES) {
            assert_eq!(g, format!("*{k}"));
            assert_eq!(group_name(k), g);
        }
    }
}
