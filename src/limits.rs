//! The resource limits hsm enforces, in one place (docs/robustness.md lists them).
//! Each is an input error with the numbers and a remedy, at `hsm check`, `hsm info`
//! and `hsm run` alike, so that no deck makes a run hang or a file grow past reason.
//! The values are generous for crash models (the shipped decks use less than a
//! thousandth of each) and small enough that the worst accepted deck ends in hours.

/// Largest number of time steps (or load steps) a run may take: TEND / DT, and with DT
/// blank TEND over DTFRAC x the element estimate. The step floor is TEND / MAX_STEPS.
pub const MAX_STEPS: u64 = 100_000_000;

/// Largest number of output instants per schedule: TEND / DTOUT, TEND / DTPRINT,
/// TEND / DTPLOT (each CSV row, listing table row and plot frame is one).
pub const MAX_OUTPUTS: u64 = 10_000_000;

/// Largest deck file (each file, includes counted one by one) in bytes: 64 MiB, some
/// 750 000 springs. The reader takes some 32 bytes of memory per byte of deck (a deck of
/// 200 000 springs, 17.6 MB, peaked at 550 MB), so a deck at the limit stays near 2 GB.
pub const MAX_DECK_BYTES: u64 = 64 << 20;

/// Longest line of a deck file (comment lines included) in bytes.
pub const MAX_LINE_BYTES: usize = 100_000;

/// Most points of one curve.
pub const MAX_CURVE_POINTS: usize = 1_000_000;

/// Largest magnitude of a coordinate, in the deck's length unit: beyond it a squared
/// distance of two such points loses every digit of a millimetre-sized deformation
/// (f64 carries 16 digits), and at 1e154 it overflows.
pub const MAX_COORDINATE: f64 = 1e15;

/// Largest count in a count field of *CONTROL card 3 (NSTEPS, MAXIT, NMODES, NFRAME).
pub const MAX_COUNT: i64 = 1_000_000;

/// Most worker threads `--threads` may ask for.
pub const MAX_THREADS: usize = 1024;

/// Characters of user text (a card, a field, a file name, a plot title) a message
/// echoes; longer text is cut with a note of how much was left out.
pub const ECHO_CHARS: usize = 160;

/// Steps of `dt` to reach `end`, as a real number (infinite for a step that is not
/// positive), so that a count beyond any integer is still compared, not wrapped.
pub fn steps_needed(end: f64, dt: f64) -> f64 {
    if dt > 0.0 && dt.is_finite() {
        (end / dt).max(0.0)
    } else {
        f64::INFINITY
    }
}

/// `text` made safe to print on a terminal: control characters (ESC, CR, BEL, DEL, the
/// C1 range) written as `\x1b`-style escapes, and cut to `max` characters with a note
/// of the rest, so that a hostile deck can neither drive the terminal nor flood it.
pub fn printable(text: &str, max: usize) -> String {
    let mut out = String::new();
    let mut chars = text.chars();
    for (shown, c) in chars.by_ref().enumerate() {
        if shown >= max {
            let rest = 1 + chars.count();
            out.push_str(&format!("... ({rest} more characters)"));
            return out;
        }
        push_escaped(&mut out, c);
    }
    out
}

/// A message of several lines made safe to print: line breaks kept, other control
/// characters escaped, each line cut to `4 * ECHO_CHARS` characters and the whole to
/// 40 lines (10 MB of echoed CSV field must not become 10 MB of messages).
pub fn printable_message(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let mut out: Vec<String> = lines
        .iter()
        .take(40)
        .map(|l| printable(l, 4 * ECHO_CHARS))
        .collect();
    if lines.len() > 40 {
        out.push(format!("... ({} more lines)", lines.len() - 40));
    }
    out.join("\n")
}

/// Control characters escaped, nothing cut (for text already cut to a window).
pub fn escaped(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        push_escaped(&mut out, c);
    }
    out
}

fn push_escaped(out: &mut String, c: char) {
    if c.is_control() {
        let n = c as u32;
        if n < 0x100 {
            out.push_str(&format!("\\x{n:02x}"));
        } else {
            out.push_str(&format!("\\u{{{n:x}}}"));
        }
    } else {
        out.push(c);
    }
}

/// The part of a card line a diagnostic shows: at most `ECHO_CHARS` characters around
/// the columns `column..column + width` (1-based), control characters escaped. Returns
/// the text and the column of the caret within it, so that the caret still points at
/// the field.
pub fn echo_window(line: &str, column: usize, width: usize) -> (String, usize, usize) {
    let chars: Vec<char> = line.chars().collect();
    let width = width.max(1);
    let col = column.max(1);
    if chars.len() <= ECHO_CHARS && chars.iter().all(|c| !c.is_control()) {
        return (line.to_string(), col, width);
    }
    let (start, end) = if chars.len() <= ECHO_CHARS {
        (0, chars.len())
    } else {
        let start = (col - 1).saturating_sub(ECHO_CHARS / 4).min(chars.len());
        (start, (start + ECHO_CHARS).min(chars.len()))
    };
    let mut text = String::new();
    if start > 0 {
        text.push_str("...");
    }
    // Caret column within the shown text, counted in printed characters.
    let mut caret = text.chars().count() + 1;
    let mut caret_width = 0;
    for (i, &c) in chars.iter().enumerate().take(end).skip(start) {
        let before = text.chars().count();
        push_escaped(&mut text, c);
        let printed = text.chars().count() - before;
        if i + 1 < col {
            caret += printed;
        } else if i + 1 < col + width {
            caret_width += printed;
        }
    }
    if end < chars.len() {
        text.push_str(&format!("... ({} more characters)", chars.len() - end));
    }
    (text, caret, caret_width.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_sequences_are_printed_not_sent() {
        // ESC [ 2 J clears a VT100 screen (ECMA-48, CSI ED).
        assert_eq!(printable("a\u{1b}[2Jb", 80), "a\\x1b[2Jb");
        assert_eq!(printable("\u{7}\u{7f}\u{9b}", 80), "\\x07\\x7f\\x9b");
    }

    #[test]
    fn long_text_is_cut_with_the_count_left_out() {
        let s = "x".repeat(1000);
        assert_eq!(
            printable(&s, 10),
            format!("{}... (990 more characters)", "x".repeat(10))
        );
    }

    #[test]
    fn the_caret_follows_the_field_into_the_window() {
        let line = format!("{}1.5.3{}", " ".repeat(5000), " ".repeat(5000));
        let (text, caret, width) = echo_window(&line, 5001, 5);
        assert!(text.chars().count() < ECHO_CHARS + 40);
        assert_eq!(&text[caret - 1..caret - 1 + width], "1.5.3");
        let (text, caret, width) = echo_window("ab\u{1b}cd", 4, 1);
        assert_eq!(text, "ab\\x1bcd");
        assert_eq!((caret, width), (7, 1));
    }

    #[test]
    fn a_step_of_zero_needs_infinitely_many_steps() {
        assert_eq!(steps_needed(1.0, 0.0), f64::INFINITY);
        assert_eq!(steps_needed(1e30, 1e-5), 1e35);
        assert_eq!(steps_needed(0.3, 1e-5), 0.3 / 1e-5);
    }
}
