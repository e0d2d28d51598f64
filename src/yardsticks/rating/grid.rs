//! The rating's common grid: both curves are interpolated linearly at t0 + k h,
//! k = 0 .. N - 1, h the step of the standard's sampling rate (10 kHz), over the
//! evaluation interval [t0, t1], N = floor((t1 - t0) / h) + 1.

use super::RatingError;

/// A sampled curve: times (strictly increasing) and values.
#[derive(Debug, Clone, Copy)]
pub struct Curve<'a> {
    pub t: &'a [f64],
    pub y: &'a [f64],
}

/// The grid t0 + k h from t0 to t1 (t1 itself when it falls on the grid, to round-off).
pub fn uniform_grid(t0: f64, t1: f64, h: f64) -> Vec<f64> {
    let n = ((t1 - t0) / h + 1e-9).floor() as usize + 1;
    (0..n).map(|k| t0 + k as f64 * h).collect()
}

fn check(name: &'static str, c: &Curve) -> Result<(), RatingError> {
    let err = |message: String| {
        Err(RatingError::Curve {
            curve: name,
            message,
        })
    };
    if c.t.len() != c.y.len() {
        return err(format!(
            "time samples: {}, values: {} (one value per time sample)",
            c.t.len(),
            c.y.len()
        ));
    }
    if c.t.len() < 2 {
        return err(format!("{} samples; at least 2 are needed", c.t.len()));
    }
    for (what, v) in [("time", c.t), ("value", c.y)] {
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return err(format!(
                "the {what} of sample {} is not a finite number",
                i + 1
            ));
        }
    }
    for (i, w) in c.t.windows(2).enumerate() {
        if w[1] <= w[0] {
            return err(format!(
                "time of sample {} ({}) is not after the one before ({}): times must increase",
                i + 2,
                w[1],
                w[0]
            ));
        }
    }
    Ok(())
}

/// Linear interpolation at increasing times `at`, all inside the curve's span.
fn interpolate(c: &Curve, at: &[f64]) -> Vec<f64> {
    let mut j = 0;
    let last = c.t.len() - 1;
    at.iter()
        .map(|&x| {
            while j + 1 < last && c.t[j + 1] < x {
                j += 1;
            }
            let (t0, t1) = (c.t[j], c.t[j + 1]);
            let u = ((x - t0) / (t1 - t0)).clamp(0.0, 1.0);
            // A grid time on a sample takes the sample itself, not a round-off blend.
            if u == 0.0 {
                c.y[j]
            } else if u == 1.0 {
                c.y[j + 1]
            } else {
                c.y[j] + u * (c.y[j + 1] - c.y[j])
            }
        })
        .collect()
}

/// Both curves on one grid.
#[derive(Debug)]
pub(super) struct Resampled {
    pub reference: Vec<f64>,
    pub comparison: Vec<f64>,
}

/// Both curves on the grid over `interval` (None: where both are defined).
pub(super) fn common(
    reference: Curve,
    comparison: Curve,
    interval: Option<(f64, f64)>,
    h: f64,
) -> Result<Resampled, RatingError> {
    check("reference", &reference)?;
    check("comparison", &comparison)?;
    let span = |c: &Curve| (c.t[0], c.t[c.t.len() - 1]);
    let (rs, re) = span(&reference);
    let (cs, ce) = span(&comparison);
    let (t0, t1) = interval.unwrap_or((rs.max(cs), re.min(ce)));
    if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
        return Err(RatingError::Parameter(format!(
            "the evaluation interval {t0} .. {t1} is empty{}",
            if interval.is_none() {
                " (the curves do not overlap in time)"
            } else {
                ""
            }
        )));
    }
    let slack = 1e-9 * h.max(t1 - t0);
    for (name, (s, e)) in [("reference", (rs, re)), ("comparison", (cs, ce))] {
        if t0 < s - slack || t1 > e + slack {
            return Err(RatingError::Curve {
                curve: name,
                message: format!(
                    "defined from {s} to {e} only; the evaluation interval {t0} .. {t1} must lie inside it"
                ),
            });
        }
    }
    let t = uniform_grid(t0, t1, h);
    Ok(Resampled {
        reference: interpolate(&reference, &t),
        comparison: interpolate(&comparison, &t),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_ends_on_the_interval_end_and_interpolation_is_exact_for_a_line() {
        let t = uniform_grid(0.0, 10.0, 0.1);
        assert_eq!(t.len(), 101);
        assert!((t[100] - 10.0).abs() < 1e-12);
        let ct = [-1.0, 0.3, 4.0, 11.0];
        let cy: Vec<f64> = ct.iter().map(|x| 2.0 * x - 1.0).collect();
        let c = Curve { t: &ct, y: &cy };
        let g = common(c, c, Some((0.0, 10.0)), 0.1).unwrap();
        for (x, y) in t.iter().zip(&g.reference) {
            assert!((y - (2.0 * x - 1.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn an_interval_outside_a_curve_and_decreasing_times_are_refused() {
        let t = [0.0, 1.0, 2.0];
        let y = [0.0, 1.0, 0.0];
        let c = Curve { t: &t, y: &y };
        assert!(common(c, c, Some((0.5, 2.5)), 0.1).is_err());
        let bad = [0.0, 2.0, 1.0];
        let b = Curve { t: &bad, y: &y };
        let e = common(c, b, None, 0.1).unwrap_err().to_string();
        assert!(e.contains("comparison") && e.contains("sample 3"), "{e}");
    }
}
