//! Allocation-free number formatting for the listing: Fortran-style `E` notation
//! with a two-digit (or longer) signed exponent, right-aligned in the field width.

use std::fmt::{self, Write};

/// A fixed stack buffer that `write!` can target; used to format without the heap.
struct StackBuf {
    buf: [u8; 64],
    len: usize,
}

impl StackBuf {
    fn new() -> Self {
        StackBuf {
            buf: [0; 64],
            len: 0,
        }
    }
    fn as_str(&self) -> &str {
        // Only whole `&str`s are ever copied in, so the bytes are valid UTF-8.
        std::str::from_utf8(&self.buf[..self.len]).unwrap_or("?")
    }
}

impl Write for StackBuf {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let end = self.len + s.len();
        if end > self.buf.len() {
            return Err(fmt::Error);
        }
        self.buf[self.len..end].copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// `Sci(x)` displays `x` as `-1.23456E-02` (5 decimals unless the format gives a
/// precision), right-aligned in the format's width (default 13), always with at
/// least one leading space so adjacent columns never run together.
#[derive(Debug, Clone, Copy)]
pub struct Sci(pub f64);

impl fmt::Display for Sci {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let width = f.width().unwrap_or(13);
        let prec = f.precision().unwrap_or(5);
        let x = self.0;
        if !x.is_finite() {
            let s = if x.is_nan() {
                "NaN"
            } else if x > 0.0 {
                "Inf"
            } else {
                "-Inf"
            };
            let width = width.max(s.len() + 1);
            return write!(f, "{s:>width$}");
        }
        let mut b = StackBuf::new();
        write!(b, "{x:.prec$e}")?;
        let s = b.as_str();
        let (mant, exp) = s.split_once('e').unwrap_or((s, "0"));
        let exp: i32 = exp.parse().unwrap_or(0);
        let sign = if exp < 0 { '-' } else { '+' };
        let e = exp.unsigned_abs();
        let exp_digits = if e >= 100 { 3 } else { 2 };
        let len = mant.len() + 2 + exp_digits;
        // Non-finite values are handled above; here `len` counts every character.
        for _ in len..width.max(len + 1) {
            f.write_char(' ')?;
        }
        write!(f, "{mant}E{sign}{e:0exp_digits$}")
    }
}

#[cfg(test)]
mod tests {
    use super::Sci;

    #[test]
    fn fortran_style() {
        assert_eq!(format!("{}", Sci(0.0123456789)), "  1.23457E-02");
        assert_eq!(format!("{}", Sci(-1.0)), " -1.00000E+00");
        assert_eq!(format!("{:10.2}", Sci(1.5e300)), " 1.50E+300");
        assert_eq!(format!("{:6}", Sci(f64::NAN)), "   NaN");
        // A field too narrow still gets one separating space.
        assert_eq!(format!("{}", Sci(-2e-300)), " -2.00000E-300");
        assert_eq!(format!("{:2}", Sci(f64::NEG_INFINITY)), " -Inf");
    }
}
