//! Diagnostics: one located message per problem in a deck, rendered like rustc,
//! and the `Sink` that collects them while a deck is read. The ids' meanings and
//! remedies are the catalogue in `messages`.

use super::messages::remedy;
use std::fmt;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    Error,
    Warning,
}

/// One problem found in a deck, located to the column.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// Stable id, e.g. "E101"; see [`CODES`](super::CODES) and docs/deck-format.md.
    pub id: &'static str,
    pub severity: Severity,
    pub file: String,
    /// 1-based line of the card (0 only when the file could not be read).
    pub line: usize,
    /// 1-based column of the first character the message is about.
    pub column: usize,
    /// Number of columns the caret line underlines (at least 1).
    pub width: usize,
    /// Card group, e.g. "*SPRING" (empty for a card outside any group).
    pub group: String,
    /// Field name, e.g. "K" (empty when the message is about a whole card).
    pub field: String,
    pub message: String,
    /// What would be accepted there.
    pub expected: String,
    /// The card line as read (tabs shown as blanks).
    pub card_text: String,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        writeln!(f, "{kind}[{}]: {}", self.id, self.message)?;
        if self.line == 0 {
            writeln!(f, "  --> {}", self.file)?;
        } else {
            let num = self.line.to_string();
            let pad = " ".repeat(num.len());
            writeln!(f, "{pad}--> {}:{}:{}", self.file, self.line, self.column)?;
            writeln!(f, "{pad} |")?;
            writeln!(f, "{num} | {}", self.card_text)?;
            let col = self.column.max(1);
            writeln!(
                f,
                "{pad} | {}{}",
                " ".repeat(col - 1),
                "^".repeat(self.width.max(1))
            )?;
        }
        let field = if self.field.is_empty() {
            String::new()
        } else {
            format!(", field {}", self.field)
        };
        if !self.group.is_empty() {
            writeln!(f, "  = card {}{field}", self.group)?;
        }
        if !self.expected.is_empty() {
            writeln!(f, "  = expected: {}", self.expected)?;
        }
        if let Some(r) = remedy(self.id) {
            writeln!(f, "  = help: {r}")?;
        }
        Ok(())
    }
}

/// Everything wrong with a deck that could not be read into a `Model`.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckErrors {
    pub errors: Vec<Diagnostic>,
    pub warnings: Vec<Diagnostic>,
}

impl fmt::Display for DeckErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut all: Vec<&Diagnostic> = self.errors.iter().chain(&self.warnings).collect();
        all.sort_by_key(|d| (d.line, d.column));
        for d in &all {
            writeln!(f, "{d}")?;
        }
        let file = all.first().map(|d| d.file.as_str()).unwrap_or("deck");
        let ne = self.errors.len();
        let nw = self.warnings.len();
        write!(
            f,
            "{file}: {ne} error{}, {nw} warning{}",
            if ne == 1 { "" } else { "s" },
            if nw == 1 { "" } else { "s" }
        )
    }
}

impl std::error::Error for DeckErrors {}

/// Where a diagnostic points: built by the card splitter for every field.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Loc {
    pub line: usize,
    pub column: usize,
    pub width: usize,
    pub group: &'static str,
    pub field: &'static str,
    pub card_text: String,
}

/// Collects diagnostics while a deck is read.
pub(crate) struct Sink {
    pub file: String,
    pub errors: Vec<Diagnostic>,
    pub warnings: Vec<Diagnostic>,
}

impl Sink {
    pub fn new(file: &str) -> Self {
        Sink {
            file: file.to_string(),
            errors: Vec::new(),
            warnings: Vec::new(),
        }
    }

    fn make(
        &self,
        id: &'static str,
        severity: Severity,
        loc: &Loc,
        message: String,
        expected: String,
    ) -> Diagnostic {
        Diagnostic {
            id,
            severity,
            file: self.file.clone(),
            line: loc.line,
            column: loc.column,
            width: loc.width.max(1),
            group: loc.group.to_string(),
            field: loc.field.to_string(),
            message,
            expected,
            card_text: loc.card_text.clone(),
        }
    }

    pub fn error(
        &mut self,
        id: &'static str,
        loc: &Loc,
        message: impl Into<String>,
        expected: impl Into<String>,
    ) {
        let d = self.make(id, Severity::Error, loc, message.into(), expected.into());
        self.errors.push(d);
    }

    pub fn warn(
        &mut self,
        id: &'static str,
        loc: &Loc,
        message: impl Into<String>,
        expected: impl Into<String>,
    ) {
        let d = self.make(id, Severity::Warning, loc, message.into(), expected.into());
        self.warnings.push(d);
    }
}
