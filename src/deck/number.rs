//! FORTRAN numbers, parsed with nom.
//!
//! A real field accepts what a FORTRAN list or `F`/`E` read accepts:
//! `1.5`, `-2.`, `.5`, `1.5E-3`, `1.5e-3`, `1.5D-3`, `1.5-3` (exponent sign
//! without a letter), `2+4`, `1.5E+03`, `+7`, and plain integers. Leading and
//! trailing blanks are ignored. Blanks *inside* a number are rejected (FORTRAN
//! BZ/BN would silently read `1 5` as `15` or `1.05`; in a deck that is almost
//! always a value typed into the wrong columns). An integer field accepts an
//! optional sign and digits only: `1.5`, `1.` and `1E3` are errors, never
//! truncated.

use nom::{
    IResult, Parser,
    branch::alt,
    character::complete::{char, digit0, digit1, one_of},
    combinator::{all_consuming, opt},
};

/// Why a number was rejected; the text is for the diagnostic message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NumberError {
    /// Blank inside the number.
    EmbeddedBlank,
    /// Not a number at all.
    Syntax,
    /// A real number (or exponent form) in an integer field.
    RealInInteger,
    /// A valid form whose value does not fit (e.g. 1E999, or an integer > 2^63).
    Overflow,
}

fn sign(i: &str) -> IResult<&str, Option<char>> {
    opt(one_of("+-")).parse(i)
}

/// `digits[.digits]` or `.digits`. The consumed slice is taken by hand: with
/// nom 8.0.0, `recognize((char('.'), digit0))` on ".5" consumes ".5" but returns
/// "." (seen when writing this parser), which would read 1.5 as 1.
fn mantissa(i: &str) -> IResult<&str, &str> {
    let (rest, _) = alt((
        (digit1, opt((char('.'), digit0))).map(|_| ()),
        (char('.'), digit1).map(|_| ()),
    ))
    .parse(i)?;
    Ok((rest, &i[..i.len() - rest.len()]))
}

/// `E[+-]dd`, `D[+-]dd` (either case), or `+dd`/`-dd` without a letter.
fn exponent(i: &str) -> IResult<&str, (Option<char>, &str)> {
    alt((
        (one_of("EeDd"), sign, digit1).map(|(_, s, d)| (s, d)),
        (one_of("+-"), digit1).map(|(s, d)| (Some(s), d)),
    ))
    .parse(i)
}

/// Sign, mantissa and optional (exponent sign, exponent digits).
type RealParts<'a> = (Option<char>, &'a str, Option<(Option<char>, &'a str)>);

fn real_form(i: &str) -> IResult<&str, RealParts<'_>> {
    all_consuming((sign, mantissa, opt(exponent))).parse(i)
}

fn integer_form(i: &str) -> IResult<&str, (Option<char>, &str)> {
    all_consuming((sign, digit1)).parse(i)
}

/// Parses a non-blank real field (the caller handles blank = default).
pub fn parse_real(text: &str) -> Result<f64, NumberError> {
    let t = text.trim_matches(' ');
    if t.contains(' ') {
        return Err(NumberError::EmbeddedBlank);
    }
    let (_, (s, m, e)) = real_form(t).map_err(|_| NumberError::Syntax)?;
    // Rebuild a Rust float literal and let the standard library round it
    // correctly (17 significant digits read back bit-exactly).
    let mut lit = String::with_capacity(t.len() + 4);
    if s == Some('-') {
        lit.push('-');
    }
    if m.starts_with('.') {
        lit.push('0');
    }
    lit.push_str(m);
    if m.ends_with('.') {
        lit.push('0');
    }
    if let Some((es, ed)) = e {
        lit.push('e');
        if es == Some('-') {
            lit.push('-');
        }
        lit.push_str(ed);
    }
    let v: f64 = lit.parse().map_err(|_| NumberError::Syntax)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(NumberError::Overflow)
    }
}

/// Parses a non-blank integer field.
pub fn parse_int(text: &str) -> Result<i64, NumberError> {
    let t = text.trim_matches(' ');
    if t.contains(' ') {
        return Err(NumberError::EmbeddedBlank);
    }
    match integer_form(t) {
        Ok((_, (s, d))) => {
            let mut lit = String::new();
            if s == Some('-') {
                lit.push('-');
            }
            lit.push_str(d);
            lit.parse().map_err(|_| NumberError::Overflow)
        }
        Err(_) => {
            if real_form(t).is_ok() {
                Err(NumberError::RealInInteger)
            } else {
                Err(NumberError::Syntax)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_fortran_real_form() {
        let cases: &[(&str, f64)] = &[
            ("1.5", 1.5),
            ("-2.", -2.0),
            (".5", 0.5),
            ("-.5", -0.5),
            ("+.25", 0.25),
            ("1.5E-3", 1.5e-3),
            ("1.5e-3", 1.5e-3),
            ("1.5D-3", 1.5e-3),
            ("1.5d-3", 1.5e-3),
            ("1.5-3", 1.5e-3),
            ("2+4", 2.0e4),
            ("1.5E+03", 1500.0),
            ("1.5E3", 1500.0),
            ("1E3", 1000.0),
            ("7", 7.0),
            ("-12", -12.0),
            ("+7", 7.0),
            ("   3.25  ", 3.25),
            ("0", 0.0),
            ("-0.", 0.0),
            ("5.-1", 0.5),
            (".5+1", 5.0),
            ("0.018027756377319945", 0.018027756377319945),
            ("-1.2246467991473532E-16", -1.2246467991473532e-16),
        ];
        for &(t, v) in cases {
            assert_eq!(parse_real(t), Ok(v), "form {t:?}");
        }
    }

    #[test]
    fn seventeen_digits_read_back_bit_exactly() {
        let x = 0.015_f64 * (3.0_f64.sqrt() / 2.0);
        let s = format!("{x:.16e}");
        assert_eq!(parse_real(&s).unwrap().to_bits(), x.to_bits());
    }

    #[test]
    fn real_rejections() {
        use NumberError::*;
        let cases: &[(&str, NumberError)] = &[
            ("1 5", EmbeddedBlank),
            ("1.5 E3", EmbeddedBlank),
            ("- 2.", EmbeddedBlank),
            ("1.5.3", Syntax),
            ("abc", Syntax),
            (".", Syntax),
            ("-", Syntax),
            ("E5", Syntax),
            ("1.5E", Syntax),
            ("1.5E+", Syntax),
            ("1.5+", Syntax),
            ("1.5Q3", Syntax),
            ("--1", Syntax),
            ("1,5", Syntax),
            ("inf", Syntax),
            ("NaN", Syntax),
            ("0x10", Syntax),
            ("1e999", Overflow),
            ("-1D400", Overflow),
        ];
        for (t, e) in cases {
            assert_eq!(parse_real(t), Err(e.clone()), "form {t:?}");
        }
    }

    #[test]
    fn integers() {
        assert_eq!(parse_int("  42 "), Ok(42));
        assert_eq!(parse_int("-7"), Ok(-7));
        assert_eq!(parse_int("+7"), Ok(7));
        assert_eq!(parse_int("007"), Ok(7));
        assert_eq!(parse_int("1.5"), Err(NumberError::RealInInteger));
        assert_eq!(parse_int("1."), Err(NumberError::RealInInteger));
        assert_eq!(parse_int("1E3"), Err(NumberError::RealInInteger));
        assert_eq!(parse_int("2+4"), Err(NumberError::RealInInteger));
        assert_eq!(parse_int("1 2"), Err(NumberError::EmbeddedBlank));
        assert_eq!(parse_int("x1"), Err(NumberError::Syntax));
        assert_eq!(
            parse_int("99999999999999999999"),
            Err(NumberError::Overflow)
        );
    }
}
