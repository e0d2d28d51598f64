//! The SAE J211-1 channel frequency class (CFC) filter, for any class value.
//!
//! One pass is the standard's second-order Butterworth section (J211-1, Appendix C;
//! the same classes in ISO 6487), the bilinear transform of
//! wa^2 / (s^2 + sqrt(2) wa s + wa^2) with
//!
//! ```text
//! wd = 2 pi CFC 2.0775,  wa = sin(wd T/2) / cos(wd T/2),  D = 1 + sqrt(2) wa + wa^2
//! a0 = wa^2 / D,  a1 = 2 a0,  a2 = a0
//! b1 = -2 (wa^2 - 1) / D,  b2 = (-1 + sqrt(2) wa - wa^2) / D
//! Y[n] = a0 X[n] + a1 X[n-1] + a2 X[n-2] + b1 Y[n-1] + b2 Y[n-2]
//! ```
//!
//! run forward, then backward over the result: zero phase, and the amplitude is
//! multiplied by the one-pass power gain, 1 / (1 + (tan(pi f T) / wa)^4), -3 dB at
//! 5/3 CFC (100 Hz for CFC 60).
//!
//! Ends: the record is extended at each end by its point reflection about the end
//! sample (x[-k] = 2 x[0] - x[k]), for at least 10 ms as J211-1 recommends for
//! pre- and post-data, and each pass starts at rest at its first padded value; the
//! padding is dropped afterwards. A constant passes exactly.
//! Sampling: at least 10 samples per CFC hertz (J211-1's rule for its filter,
//! e.g. 600 Hz for CFC 60). Sources and the reasoning: docs/criteria.md, Filters.

use super::resample;
use std::f64::consts::{FRAC_1_SQRT_2, PI, SQRT_2};

/// J211-1: the digital filter's design frequency is 2.0775 CFC (the one-pass -3 dB
/// point, so that the forward-backward pair is -3 dB near 1.667 CFC).
pub const DESIGN_FACTOR: f64 = 2.0775;

/// The lowest sampling rate for a class, in multiples of the CFC (SAE J211-1, 1995,
/// as implemented by its tool vendors: "fs should be at least 10 times cfc").
pub const MIN_SAMPLES_PER_CFC: f64 = 10.0;

/// J211-1's recommended minimum of pre- and post-data for the filter, in seconds.
pub const MIN_PAD_SECONDS: f64 = 0.010;

/// Why a series could not be filtered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FilterError {
    #[error("the channel frequency class must be a positive number of hertz, found {0}")]
    BadClass(f64),
    #[error("the sample period must be a positive number of seconds, found {0}")]
    BadPeriod(f64),
    #[error(
        "sampling rate {rate_hz:.6} Hz is too low for CFC {cfc}: the class needs at least {minimum_hz:.6} Hz \
         (10 x CFC, SAE J211-1); resample the data finer or choose a lower class"
    )]
    SamplingTooCoarse {
        rate_hz: f64,
        minimum_hz: f64,
        cfc: f64,
    },
    #[error("time samples: {times}, values: {values} (one value per time sample)")]
    LengthMismatch { times: usize, values: usize },
    #[error("at least 2 samples are needed to know the sampling rate, found {0}")]
    TooFewSamples(usize),
    #[error("sample {index} (counted from 0) is not a finite number")]
    NotFinite { index: usize },
    #[error("times must increase: sample {index} (counted from 0) is at {time} after {previous}")]
    TimeNotIncreasing {
        index: usize,
        previous: f64,
        time: f64,
    },
    #[error("the time unit must be a positive number of seconds, found {0}")]
    BadTimeUnit(f64),
    #[error("the resampling interval must be positive and finite, found {0}")]
    BadInterval(f64),
    #[error(
        "resampling at an interval of {interval} would make {points:e} samples (at most {limit}); give a larger interval"
    )]
    TooManySamples {
        interval: f64,
        points: f64,
        limit: usize,
    },
}

/// The difference equation's coefficients (J211-1's names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    pub a0: f64,
    pub a1: f64,
    pub a2: f64,
    pub b1: f64,
    pub b2: f64,
}

/// wa of J211-1 (the prewarped design frequency times T/2).
fn warped(period_s: f64, cfc: f64) -> f64 {
    let half = 2.0 * PI * cfc * DESIGN_FACTOR * period_s / 2.0;
    half.sin() / half.cos()
}

/// J211-1's coefficients for sample period `period_s` (s) and class `cfc` (Hz).
/// Checks the class, the period and the sampling rate.
pub fn coefficients(period_s: f64, cfc: f64) -> Result<Coefficients, FilterError> {
    if !(cfc.is_finite() && cfc > 0.0) {
        return Err(FilterError::BadClass(cfc));
    }
    if !(period_s.is_finite() && period_s > 0.0) {
        return Err(FilterError::BadPeriod(period_s));
    }
    check_rate(1.0 / period_s, cfc)?;
    let wa = warped(period_s, cfc);
    let d = 1.0 + SQRT_2 * wa + wa * wa;
    let a0 = wa * wa / d;
    Ok(Coefficients {
        a0,
        a1: 2.0 * a0,
        a2: a0,
        b1: -2.0 * (wa * wa - 1.0) / d,
        b2: (-1.0 + SQRT_2 * wa - wa * wa) / d,
    })
}

/// The lowest sampling rate (Hz) the class allows.
pub fn minimum_rate_hz(cfc: f64) -> f64 {
    MIN_SAMPLES_PER_CFC * cfc
}

fn check_rate(rate_hz: f64, cfc: f64) -> Result<(), FilterError> {
    let minimum_hz = minimum_rate_hz(cfc);
    // A relative margin for periods like 1/600 s that round to just below 600 Hz.
    if rate_hz < minimum_hz * (1.0 - 1e-9) {
        return Err(FilterError::SamplingTooCoarse {
            rate_hz,
            minimum_hz,
            cfc,
        });
    }
    Ok(())
}

/// Pre- and post-data length in samples: 10 ms (J211-1), lengthened for low classes
/// to ten envelope time constants of one pass, 1 / (zeta wd) with zeta = 1/sqrt(2),
/// so that the start transient has decayed by e^-10 before the record begins.
fn pad_samples(period_s: f64, cfc: f64) -> usize {
    let tau = 1.0 / (FRAC_1_SQRT_2 * 2.0 * PI * DESIGN_FACTOR * cfc);
    let seconds = MIN_PAD_SECONDS.max(10.0 * tau);
    (seconds / period_s).ceil() as usize
}

/// One pass of the difference equation, starting at rest at x[0] (the steady state
/// of a constant x[0], since the DC gain is 1). It runs on the deviation from x[0]:
/// the recursion's rounding grows like eps / (1 - b1 - b2) (~170 eps for CFC 60 at
/// 10 kHz) times the values it carries, so a constant offset is kept out of it.
fn pass(c: &Coefficients, x: &mut [f64]) {
    let Some(&first) = x.first() else { return };
    let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
    for v in x.iter_mut() {
        let x0 = *v - first;
        let y0 = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
        (x2, x1, y2, y1) = (x1, x0, y1, y0);
        *v = y0 + first;
    }
}

/// Filters uniformly sampled values `y` (sample period `period_s` seconds) with the
/// J211-1 filter of class `cfc` (Hz): forward and backward, ends padded by point
/// reflection (module docs). Errors: a class or period that is not positive, a
/// sampling rate below 10 x CFC.
pub fn cfc_filter(y: &[f64], period_s: f64, cfc: f64) -> Result<Vec<f64>, FilterError> {
    let c = coefficients(period_s, cfc)?;
    if let Some(index) = y.iter().position(|v| !v.is_finite()) {
        return Err(FilterError::NotFinite { index });
    }
    let n = y.len();
    if n < 2 {
        return Ok(y.to_vec());
    }
    let pad = pad_samples(period_s, cfc).min(n - 1);
    let mut x = Vec::with_capacity(n + 2 * pad);
    x.extend((1..=pad).rev().map(|k| 2.0 * y[0] - y[k]));
    x.extend_from_slice(y);
    x.extend((1..=pad).map(|k| 2.0 * y[n - 1] - y[n - 1 - k]));
    pass(&c, &mut x);
    x.reverse();
    pass(&c, &mut x);
    x.reverse();
    Ok(x[pad..pad + n].to_vec())
}

/// The closed-form amplitude gain of the forward-backward filter at `frequency_hz`
/// for sample period `period_s` (s): the one-pass power gain
/// |H|^2 = 1 / (1 + (tan(pi f T) / wa)^4) of the bilinear Butterworth section.
/// Periodic in f with period 1/T like every sampled response. No sampling check.
pub fn cfc_gain(frequency_hz: f64, period_s: f64, cfc: f64) -> f64 {
    let r = (PI * frequency_hz * period_s).tan() / warped(period_s, cfc);
    1.0 / (1.0 + r.powi(4))
}

/// A series after filtering: its times, the filtered values, and the interval it was
/// resampled to (in the series' time unit) when its times were not uniform.
#[derive(Debug, Clone, PartialEq)]
pub struct Filtered {
    pub t: Vec<f64>,
    pub y: Vec<f64>,
    pub resampled: Option<f64>,
}

/// Filters a sampled series (t, y), `t` in a unit of `seconds_per_time_unit` seconds
/// (0.001 for ms). A series whose times are not uniform within
/// [`resample::UNIFORM_TOLERANCE`] of an interval is first interpolated linearly onto
/// a uniform grid of `interval` (same unit as `t`; default the median spacing), and
/// `resampled` says so; `interval` is not used for a uniform series.
pub fn cfc_filter_series(
    t: &[f64],
    y: &[f64],
    seconds_per_time_unit: f64,
    cfc: f64,
    interval: Option<f64>,
) -> Result<Filtered, FilterError> {
    if !(seconds_per_time_unit.is_finite() && seconds_per_time_unit > 0.0) {
        return Err(FilterError::BadTimeUnit(seconds_per_time_unit));
    }
    if !(cfc.is_finite() && cfc > 0.0) {
        return Err(FilterError::BadClass(cfc));
    }
    resample::check_series(t, y)?;
    if let Some(h) = resample::uniform_interval(t) {
        let y = cfc_filter(y, h * seconds_per_time_unit, cfc)?;
        return Ok(Filtered {
            t: t.to_vec(),
            y,
            resampled: None,
        });
    }
    let h = interval.unwrap_or_else(|| resample::median_spacing(t));
    if !(h.is_finite() && h > 0.0) {
        return Err(FilterError::BadInterval(h));
    }
    // Check the rate and the size before interpolating a possibly huge grid.
    check_rate(1.0 / (h * seconds_per_time_unit), cfc)?;
    let points = (t[t.len() - 1] - t[0]) / h + 1.0;
    if points > resample::MAX_SAMPLES as f64 {
        return Err(FilterError::TooManySamples {
            interval: h,
            points,
            limit: resample::MAX_SAMPLES,
        });
    }
    let (ts, ys) = resample::linear(t, y, h);
    let y = cfc_filter(&ys, h * seconds_per_time_unit, cfc)?;
    Ok(Filtered {
        t: ts,
        y,
        resampled: Some(h),
    })
}

/// A class's corner frequencies of the J211-1 corridor (Table 1): F_H, F_N (Hz), and
/// the stopband level N (dB). The four named classes take the table's values; any
/// other class F_H = CFC, F_N = 5/3 CFC, N = -30 dB below 600 and -40 dB from 600 on.
pub fn corridor_corners(cfc: f64) -> (f64, f64, f64) {
    let f_n = if cfc == 1000.0 {
        1650.0
    } else {
        cfc * 5.0 / 3.0
    };
    let n = if cfc >= 600.0 { -40.0 } else { -30.0 };
    (cfc, f_n, n)
}

/// Lower and upper limits (dB) of SAE J211-1's frequency-response corridor for a data
/// channel of class `cfc` at `frequency_hz` (J211-1 Figure 1 and Table 1, as ISO 6487):
/// +-0.5 dB up to F_H; from F_H to F_N the lower limit falls from -1 to -4 dB along a
/// straight line in log f, the upper stays +0.5; beyond F_N the upper falls at 9 dB per
/// octave down to N and stays there, the lower at 24 dB per octave down to N and is
/// -infinity below it.
pub fn j211_corridor(cfc: f64, frequency_hz: f64) -> (f64, f64) {
    let (f_h, f_n, n) = corridor_corners(cfc);
    let f = frequency_hz;
    if f < f_h {
        return (-0.5, 0.5);
    }
    if f <= f_n {
        let s = (f / f_h).ln() / (f_n / f_h).ln();
        return (-1.0 - 3.0 * s, 0.5);
    }
    let octaves = (f / f_n).log2();
    let upper = (0.5 - 9.0 * octaves).max(n);
    let lower = -4.0 - 24.0 * octaves;
    (if lower < n { f64::NEG_INFINITY } else { lower }, upper)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_have_unit_dc_gain_and_match_the_transfer_function() {
        // DC gain of one pass: (a0 + a1 + a2) / (1 - b1 - b2) = 1 (J211-1's section
        // is a low-pass with unit static gain); and |H(e^{jw})|^2 computed from the
        // coefficients equals the closed form cfc_gain at any frequency.
        let t = 1e-4;
        let c = coefficients(t, 60.0).unwrap();
        let dc = (c.a0 + c.a1 + c.a2) / (1.0 - c.b1 - c.b2);
        assert!((dc - 1.0).abs() < 1e-13, "{dc}");
        for f in [5.0, 60.0, 100.0, 124.65, 400.0, 3000.0] {
            let w = 2.0 * PI * f * t;
            let (cr, ci) = (w.cos(), -w.sin()); // z^-1
            let (c2r, c2i) = ((2.0 * w).cos(), -(2.0 * w).sin()); // z^-2
            let nr = c.a0 + c.a1 * cr + c.a2 * c2r;
            let ni = c.a1 * ci + c.a2 * c2i;
            let dr = 1.0 - c.b1 * cr - c.b2 * c2r;
            let di = -c.b1 * ci - c.b2 * c2i;
            let h2 = (nr * nr + ni * ni) / (dr * dr + di * di);
            assert!((h2 - cfc_gain(f, t, 60.0)).abs() < 1e-12, "f {f}");
        }
        // One pass is -3 dB in power (|H|^2 = 1/2) at the design frequency 2.0775 CFC.
        assert!((cfc_gain(2.0775 * 60.0, t, 60.0) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn corridor_of_cfc_60_at_its_corners() {
        // J211-1 Table 1, CFC 60: F_H = 60 Hz, F_N = 100 Hz, N = -30 dB.
        assert_eq!(j211_corridor(60.0, 10.0), (-0.5, 0.5));
        assert_eq!(j211_corridor(60.0, 60.0), (-1.0, 0.5));
        let (lo, hi) = j211_corridor(60.0, 100.0);
        assert!((lo + 4.0).abs() < 1e-12 && hi == 0.5);
        let (lo, hi) = j211_corridor(60.0, 200.0);
        assert!((lo + 28.0).abs() < 1e-12 && (hi + 8.5).abs() < 1e-12);
        assert_eq!(j211_corridor(60.0, 1e4), (f64::NEG_INFINITY, -30.0));
        assert_eq!(corridor_corners(1000.0), (1000.0, 1650.0, -40.0));
    }

    #[test]
    fn sampling_rate_error_names_both_rates() {
        // CFC 600 needs 6000 Hz (10 x CFC); 2000 Hz (the NBDL 0.5 ms step) is refused.
        let e = cfc_filter(&[0.0; 10], 5e-4, 600.0).unwrap_err();
        assert_eq!(
            e,
            FilterError::SamplingTooCoarse {
                rate_hz: 2000.0,
                minimum_hz: 6000.0,
                cfc: 600.0
            }
        );
        let m = e.to_string();
        assert!(m.contains("2000") && m.contains("6000"), "{m}");
        assert!(cfc_filter(&[0.0; 10], 1.0 / 600.0, 60.0).is_ok());
    }

    #[test]
    fn records_shorter_than_the_padding_are_filtered_too() {
        // The reflection takes what the record has (n - 1 samples each side): a short
        // constant still passes exactly, one sample is returned as it is.
        assert_eq!(cfc_filter(&[2.5; 3], 1e-4, 60.0).unwrap(), vec![2.5; 3]);
        assert_eq!(cfc_filter(&[7.0], 1e-4, 60.0).unwrap(), vec![7.0]);
        // tau = 1 / (2 pi 2.0775 x 60 / sqrt 2) = 1.806 ms: 10 tau = 18.06 ms > 10 ms.
        assert_eq!(pad_samples(1e-4, 60.0), 181);
        assert_eq!(pad_samples(1e-5, 1000.0), 1000); // 10 ms > 10 tau = 1.1 ms
    }
}
