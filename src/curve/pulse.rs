//! Closed-form pulse shapes (`*CURVE` with a shape word): value, slope, exact
//! integral, breakpoints and a faithful sampling. The formulas and their sources are
//! in docs/theory.md, section 6.1. With tau = x - start, every shape is zero for
//! tau < 0; at a jump (a step's edges, a triangle of zero rise) the value is the one
//! after the jump (right-continuous) and the slope is that of the piece after it.

use crate::model::{PulseKind, PulseShape};
use std::f64::consts::PI;

/// Segments of the sampling of the half-sine and the haversine: linear
/// interpolation of the sampling is within pi^2 / (8 * 100^2) = 1.2e-4 of the
/// amplitude (half-sine) of the closed form.
pub const SAMPLE_SEGMENTS: usize = 100;

impl PulseKind {
    /// Every shape, in documentation order.
    pub const ALL: [PulseKind; 6] = [
        PulseKind::HalfSine,
        PulseKind::Haversine,
        PulseKind::Triangle,
        PulseKind::Trapezoid,
        PulseKind::Step,
        PulseKind::Ramp,
    ];

    /// The deck's word for the shape (upper case).
    pub fn word(self) -> &'static str {
        match self {
            PulseKind::HalfSine => "HALFSINE",
            PulseKind::Haversine => "HAVERSINE",
            PulseKind::Triangle => "TRIANGLE",
            PulseKind::Trapezoid => "TRAPEZOID",
            PulseKind::Step => "STEP",
            PulseKind::Ramp => "RAMP",
        }
    }

    /// The shape a deck word names: case-insensitive, with blanks, '-' and '_'
    /// ignored (`HalfSine`, `half-sine`, `HALF_SINE` are all `HALFSINE`).
    pub fn from_word(word: &str) -> Option<PulseKind> {
        let w: String = word
            .chars()
            .filter(|c| !matches!(c, ' ' | '-' | '_'))
            .collect::<String>()
            .to_ascii_uppercase();
        PulseKind::ALL.into_iter().find(|k| k.word() == w)
    }
}

impl PulseShape {
    fn checked(self) -> Self {
        if let Err(e) = self.check() {
            panic!("{e}");
        }
        self
    }

    /// A sin(pi (x - start) / duration) on [start, start + duration], 0 elsewhere.
    pub fn half_sine(amplitude: f64, duration: f64, start: f64) -> Self {
        Self::plain(PulseKind::HalfSine, amplitude, duration, start)
    }

    /// A sin^2(pi (x - start) / duration) on [start, start + duration], 0 elsewhere.
    pub fn haversine(amplitude: f64, duration: f64, start: f64) -> Self {
        Self::plain(PulseKind::Haversine, amplitude, duration, start)
    }

    /// Linear from 0 at `start` to A at `start + rise`, back to 0 at `start + duration`.
    pub fn triangle(amplitude: f64, duration: f64, start: f64, rise: f64) -> Self {
        PulseShape {
            kind: PulseKind::Triangle,
            amplitude,
            start,
            duration,
            rise,
            fall: duration - rise,
        }
        .checked()
    }

    /// Linear to A over `rise`, A, linear to 0 over `fall`, in all `duration`.
    pub fn trapezoid(amplitude: f64, duration: f64, start: f64, rise: f64, fall: f64) -> Self {
        PulseShape {
            kind: PulseKind::Trapezoid,
            amplitude,
            start,
            duration,
            rise,
            fall,
        }
        .checked()
    }

    /// A from `start` on: for `duration` (a rectangular pulse), or for ever (None).
    pub fn step(amplitude: f64, start: f64, duration: Option<f64>) -> Self {
        Self::plain(
            PulseKind::Step,
            amplitude,
            duration.unwrap_or(f64::INFINITY),
            start,
        )
    }

    /// Linear from 0 at `start` to A at `start + duration`, then A.
    pub fn ramp(amplitude: f64, duration: f64, start: f64) -> Self {
        PulseShape {
            kind: PulseKind::Ramp,
            amplitude,
            start,
            duration,
            rise: duration,
            fall: 0.0,
        }
        .checked()
    }

    fn plain(kind: PulseKind, amplitude: f64, duration: f64, start: f64) -> Self {
        PulseShape {
            kind,
            amplitude,
            start,
            duration,
            rise: 0.0,
            fall: 0.0,
        }
        .checked()
    }

    /// Whether the parameters make a shape: finite amplitude and start, duration > 0
    /// (infinite only for a step), rise and fall >= 0 with rise + fall <= duration.
    pub fn check(&self) -> Result<(), String> {
        let PulseShape {
            kind,
            amplitude,
            start,
            duration,
            rise,
            fall,
        } = *self;
        let word = kind.word();
        if !amplitude.is_finite() || !start.is_finite() {
            return Err(format!("{word}: amplitude and start must be finite"));
        }
        let held_step = kind == PulseKind::Step && duration == f64::INFINITY;
        let positive = duration > 0.0 && (duration.is_finite() || held_step);
        if !positive {
            return Err(format!(
                "{word}: duration {duration} must be > 0 and finite"
            ));
        }
        let times_ok = rise >= 0.0 && fall >= 0.0 && rise + fall <= duration * (1.0 + 1e-12);
        if !times_ok {
            return Err(format!(
                "{word}: rise {rise} and fall {fall} must be >= 0 and add up to at most the duration {duration}"
            ));
        }
        Ok(())
    }

    /// The abscissa where the pulse ends (infinite for a held step).
    pub fn end(&self) -> f64 {
        self.start + self.duration
    }

    /// Value at tau = x - start, from the right of a jump (`right`) or from its left.
    #[inline]
    fn value_at(&self, tau: f64, right: bool) -> f64 {
        // `lt(a, b)`: a < b seen from the right of a jump, a <= b from its left.
        let lt = |a: f64, b: f64| if right { a < b } else { a <= b };
        let (a, d) = (self.amplitude, self.duration);
        if lt(tau, 0.0) {
            return 0.0;
        }
        match self.kind {
            PulseKind::Step => {
                if lt(tau, d) {
                    a
                } else {
                    0.0
                }
            }
            PulseKind::Ramp => {
                if lt(tau, d) {
                    a * tau / d
                } else {
                    a
                }
            }
            _ if !lt(tau, d) => 0.0,
            PulseKind::HalfSine => a * (PI * tau / d).sin(),
            PulseKind::Haversine => {
                let s = (PI * tau / d).sin();
                a * s * s
            }
            PulseKind::Triangle | PulseKind::Trapezoid => {
                if lt(tau, self.rise) {
                    a * tau / self.rise
                } else if lt(tau, d - self.fall) {
                    a
                } else {
                    a * (d - tau) / self.fall
                }
            }
        }
    }

    /// Value at abscissa `x`.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        self.value_at(x - self.start, true)
    }

    /// Slope at abscissa `x` (of the piece after `x` at a corner; a jump adds none).
    #[inline]
    pub fn slope(&self, x: f64) -> f64 {
        let tau = x - self.start;
        let (a, d) = (self.amplitude, self.duration);
        if tau < 0.0 {
            return 0.0;
        }
        match self.kind {
            PulseKind::Step => 0.0,
            PulseKind::Ramp => {
                if tau < d {
                    a / d
                } else {
                    0.0
                }
            }
            _ if tau >= d => 0.0,
            PulseKind::HalfSine => a * PI / d * (PI * tau / d).cos(),
            PulseKind::Haversine => a * PI / d * (2.0 * PI * tau / d).sin(),
            PulseKind::Triangle | PulseKind::Trapezoid => {
                if tau < self.rise {
                    a / self.rise
                } else if tau < d - self.fall {
                    0.0
                } else {
                    -a / self.fall
                }
            }
        }
    }

    /// Largest |slope| (jumps, which have no finite slope, are not counted).
    pub fn max_abs_slope(&self) -> f64 {
        let (a, d) = (self.amplitude.abs(), self.duration);
        let inv = |t: f64| if t > 0.0 { 1.0 / t } else { 0.0 };
        match self.kind {
            PulseKind::HalfSine | PulseKind::Haversine => a * PI / d,
            PulseKind::Triangle | PulseKind::Trapezoid => a * inv(self.rise).max(inv(self.fall)),
            PulseKind::Step => 0.0,
            PulseKind::Ramp => a / d,
        }
    }

    /// Exact integral of the pulse from -infinity (where it is zero) to `x`.
    pub fn integral_to(&self, x: f64) -> f64 {
        let tau = x - self.start;
        let (a, d) = (self.amplitude, self.duration);
        if tau <= 0.0 {
            return 0.0;
        }
        match self.kind {
            PulseKind::Step => a * tau.min(d),
            PulseKind::Ramp => {
                if tau < d {
                    0.5 * a * tau * tau / d
                } else {
                    a * (tau - 0.5 * d)
                }
            }
            PulseKind::HalfSine => {
                // A D / pi (1 - cos(pi t / D)), written without the cancellation.
                let s = (0.5 * PI * tau.min(d) / d).sin();
                2.0 * a * d / PI * s * s
            }
            PulseKind::Haversine => {
                let t = tau.min(d);
                0.5 * a * (t - d / (2.0 * PI) * (2.0 * PI * t / d).sin())
            }
            PulseKind::Triangle | PulseKind::Trapezoid => {
                let (r, f) = (self.rise, self.fall);
                if tau >= d {
                    a * (d - 0.5 * (r + f))
                } else if tau < r {
                    0.5 * a * tau * tau / r
                } else if tau < d - f {
                    a * (tau - 0.5 * r)
                } else {
                    let rest = d - tau;
                    a * (d - 0.5 * (r + f)) - 0.5 * a * rest * rest / f
                }
            }
        }
    }

    /// The abscissae where the pulse has a corner or a jump, ascending (repeats
    /// possible when a rise or a fall is zero): start and end, and the corners of a
    /// triangle or a trapezoid. The half-sine has corners at both ends; the
    /// haversine's slope is continuous there, its curvature is not.
    #[inline]
    pub fn breakpoints(&self) -> ([f64; 4], usize) {
        let (s, e) = (self.start, self.end());
        match self.kind {
            PulseKind::Step if !e.is_finite() => ([s, 0.0, 0.0, 0.0], 1),
            PulseKind::HalfSine | PulseKind::Haversine | PulseKind::Step | PulseKind::Ramp => {
                ([s, e, 0.0, 0.0], 2)
            }
            PulseKind::Triangle => ([s, s + self.rise, e, 0.0], 3),
            PulseKind::Trapezoid => ([s, s + self.rise, s + (self.duration - self.fall), e], 4),
        }
    }

    /// The smallest breakpoint > x, if any.
    #[inline]
    pub fn next_breakpoint(&self, x: f64) -> Option<f64> {
        let (b, n) = self.breakpoints();
        b[..n].iter().copied().find(|&b| b > x)
    }

    /// A sampling whose linear interpolation (held outside) follows the shape: the
    /// breakpoints, SAMPLE_SEGMENTS + 1 points over a half-sine or a haversine, and at
    /// a jump two points, the second 1e-6 of the shortest piece later (1e-6 max(|start|,
    /// 1) for a held step). Polygonal shapes are reproduced exactly but for the jumps.
    pub fn sample(&self) -> (Vec<f64>, Vec<f64>) {
        let mut at: Vec<f64> = match self.kind {
            PulseKind::HalfSine | PulseKind::Haversine => (0..=SAMPLE_SEGMENTS)
                .map(|k| self.start + self.duration * k as f64 / SAMPLE_SEGMENTS as f64)
                .collect(),
            _ => {
                let (b, n) = self.breakpoints();
                b[..n].to_vec()
            }
        };
        at.dedup();
        let shortest = at
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let eps = 1e-6
            * if shortest.is_finite() {
                shortest
            } else {
                self.start.abs().max(1.0)
            };
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for b in at {
            let tau = b - self.start;
            let (left, right) = (self.value_at(tau, false), self.value_at(tau, true));
            x.push(b);
            // Rounding (sin(pi), A r / r) is no jump.
            if (left - right).abs() <= 1e-9 * self.amplitude.abs() {
                y.push(right);
            } else {
                y.push(left);
                x.push(b + eps);
                y.push(right);
            }
        }
        (x, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Curve, TimeFunction};

    /// One of each shape, amplitude 3, starting at 2 (abscissa units), duration 10.
    fn shapes() -> Vec<PulseShape> {
        vec![
            PulseShape::half_sine(3.0, 10.0, 2.0),
            PulseShape::haversine(3.0, 10.0, 2.0),
            PulseShape::triangle(3.0, 10.0, 2.0, 4.0),
            PulseShape::trapezoid(3.0, 10.0, 2.0, 2.0, 5.0),
            PulseShape::step(3.0, 2.0, Some(10.0)),
            PulseShape::ramp(3.0, 10.0, 2.0),
        ]
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * (1.0 + b.abs())
    }

    #[test]
    fn values_slopes_and_integrals_match_the_formulas() {
        let pi = PI;
        // (shape, x, value, slope, integral from -infinity), worked by hand.
        let hs = PulseShape::half_sine(3.0, 10.0, 2.0);
        let hv = PulseShape::haversine(3.0, 10.0, 2.0);
        let tr = PulseShape::triangle(3.0, 10.0, 2.0, 4.0);
        let tz = PulseShape::trapezoid(3.0, 10.0, 2.0, 2.0, 5.0);
        let st = PulseShape::step(3.0, 2.0, Some(10.0));
        let rp = PulseShape::ramp(3.0, 10.0, 2.0);
        let s30 = (pi * 0.3).sin();
        let cases: Vec<(PulseShape, f64, f64, f64, f64)> = vec![
            // tau = 5: the half-sine's peak, slope 0, half its area 2 A D / pi.
            (hs, 7.0, 3.0, 0.0, 30.0 / pi),
            // tau = 3: A sin(0.3 pi), A pi / D cos(0.3 pi), A D / pi (1 - cos(0.3 pi)).
            (
                hs,
                5.0,
                3.0 * s30,
                3.0 * pi / 10.0 * (0.3 * pi).cos(),
                30.0 / pi * (1.0 - (0.3 * pi).cos()),
            ),
            (hs, 13.0, 0.0, 0.0, 60.0 / pi),
            (hs, 1.0, 0.0, 0.0, 0.0),
            // Haversine at tau = 2.5: A / 2, slope A pi / D, A / 2 (2.5 - 10 / (2 pi)).
            (
                hv,
                4.5,
                1.5,
                3.0 * pi / 10.0,
                1.5 * (2.5 - 10.0 / (2.0 * pi)),
            ),
            (hv, 12.0, 0.0, 0.0, 15.0),
            // Triangle, peak at tau = 4: rising at tau = 1, falling at tau = 7.
            (tr, 3.0, 0.75, 0.75, 0.375),
            (tr, 6.0, 3.0, -0.5, 6.0),
            // Falling at tau = 7: A (10 - 7) / 6, area A D / 2 - A 3^2 / (2 * 6).
            (tr, 9.0, 1.5, -0.5, 15.0 - 2.25),
            (tr, 20.0, 0.0, 0.0, 15.0),
            // Trapezoid: rise 2, plateau 3, fall 5 (tau 5..10); area 3 (10 - 3.5) = 19.5.
            (tz, 3.0, 1.5, 1.5, 0.75),
            (tz, 5.0, 3.0, 0.0, 6.0),
            // Falling at tau = 8: A (10 - 8) / 5, area 19.5 - A 2^2 / (2 * 5).
            (tz, 10.0, 1.2, -0.6, 19.5 - 1.2),
            (tz, 12.0, 0.0, 0.0, 19.5),
            // Step: A on [2, 12).
            (st, 2.0, 3.0, 0.0, 0.0),
            (st, 8.0, 3.0, 0.0, 18.0),
            (st, 12.0, 0.0, 0.0, 30.0),
            // Ramp: A tau / D, then held at A.
            (rp, 6.0, 1.2, 0.3, 2.4),
            (rp, 15.0, 3.0, 0.0, 15.0 + 9.0),
        ];
        for (k, (p, x, v, s, i)) in cases.into_iter().enumerate() {
            assert!(
                close(p.eval(x), v, 1e-14),
                "case {k}: value {} against {v}",
                p.eval(x)
            );
            assert!(
                close(p.slope(x), s, 1e-14),
                "case {k}: slope {} against {s}",
                p.slope(x)
            );
            assert!(
                close(p.integral_to(x), i, 1e-14),
                "case {k}: integral {} against {i}",
                p.integral_to(x)
            );
        }
        assert_eq!(
            [hs, hv, tr, tz, st, rp].map(|p| p.max_abs_slope()),
            [3.0 * pi / 10.0, 3.0 * pi / 10.0, 0.75, 1.5, 0.0, 0.3]
        );
    }

    #[test]
    fn slopes_are_the_derivative_and_integrals_the_quadrature() {
        for p in shapes() {
            let (b, n) = p.breakpoints();
            let h = 1e-6;
            // Central differences away from the breakpoints.
            for k in 0..200 {
                let x = 0.5 + 0.07 * k as f64;
                if b[..n].iter().any(|&b| (x - b).abs() < 2.0 * h) {
                    continue;
                }
                let fd = (p.eval(x + h) - p.eval(x - h)) / (2.0 * h);
                assert!(
                    (fd - p.slope(x)).abs() < 1e-6,
                    "{:?} at {x}: slope {} against {fd}",
                    p.kind,
                    p.slope(x)
                );
            }
            // Composite Simpson between consecutive breakpoints (the integrand is
            // smooth inside), from x = 0 (before the start) to x = 15 (after the end).
            let mut edges = vec![0.0];
            edges.extend(b[..n].iter().copied().filter(|&b| b > 0.0 && b < 15.0));
            edges.push(15.0);
            let mut sum = 0.0;
            for w in edges.windows(2) {
                let (a, z) = (w[0], w[1]);
                if z <= a {
                    continue;
                }
                let m = 200;
                let hh = (z - a) / m as f64;
                // Values just inside the piece, so that a jump at an edge is not
                // sampled from the wrong side.
                let f = |i: usize| {
                    let x = a + hh * i as f64;
                    let x = x.clamp(a + 1e-12, z - 1e-12);
                    p.eval(x)
                };
                let mut s = f(0) + f(m);
                for i in 1..m {
                    s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i);
                }
                sum += s * hh / 3.0;
                let exact = p.integral_to(z) - p.integral_to(0.0);
                assert!(
                    (sum - exact).abs() < 1e-8,
                    "{:?}: quadrature to {z} gives {sum}, closed form {exact}",
                    p.kind
                );
            }
        }
    }

    #[test]
    fn breakpoints_of_each_shape() {
        let next_all = |p: &PulseShape| {
            let mut out = Vec::new();
            let mut x = f64::NEG_INFINITY;
            while let Some(b) = p.next_breakpoint(x) {
                out.push(b);
                x = b;
            }
            out
        };
        let s = shapes();
        assert_eq!(next_all(&s[0]), [2.0, 12.0]);
        assert_eq!(next_all(&s[1]), [2.0, 12.0]);
        assert_eq!(next_all(&s[2]), [2.0, 6.0, 12.0]);
        assert_eq!(next_all(&s[3]), [2.0, 4.0, 7.0, 12.0]);
        assert_eq!(next_all(&s[4]), [2.0, 12.0]);
        assert_eq!(next_all(&s[5]), [2.0, 12.0]);
        assert_eq!(next_all(&PulseShape::step(1.0, -1.0, None)), [-1.0]);
        // A sawtooth (zero rise): the start and the peak are one breakpoint.
        assert_eq!(
            next_all(&PulseShape::triangle(1.0, 4.0, 0.0, 0.0)),
            [0.0, 4.0]
        );
        // Strictly after x: at a breakpoint, the next one.
        assert_eq!(s[3].next_breakpoint(4.0), Some(7.0));
        assert_eq!(s[3].next_breakpoint(3.999), Some(4.0));
        assert_eq!(s[3].next_breakpoint(12.0), None);
    }

    #[test]
    fn time_function_breakpoints_in_model_time() {
        // A trapezoid in ms (corners at 2, 4, 7 and 12 ms) used with TSF = 1e-3 (model
        // time in s) and TSTART = 3 ms (model t = 0 is curve abscissa 3).
        let curves = vec![Curve::pulse(
            1,
            PulseShape::trapezoid(3.0, 10.0, 2.0, 2.0, 5.0),
        )];
        let f = TimeFunction {
            curve: 0,
            value_scale: 9.80665,
            time_scale: 1e-3,
            time_start: 3.0,
        };
        let want = [1e-3, 4e-3, 9e-3];
        let mut t = 0.0;
        for w in want {
            let b = f.next_breakpoint(&curves, t).expect("a breakpoint");
            assert!((b - w).abs() < 1e-15, "after {t}: {b} against {w}");
            assert!(b > t);
            t = b;
        }
        assert_eq!(f.next_breakpoint(&curves, t), None);
        // Model times before 0 see the start too: abscissa 2 is t = -1 ms.
        let b = f.next_breakpoint(&curves, -0.01).unwrap();
        assert!((b + 1e-3).abs() < 1e-15);
        // A breakpoint that maps back onto t itself is passed over.
        let g = TimeFunction {
            time_start: 0.0,
            time_scale: 0.1,
            ..f
        };
        let at_corner = (4.0 - 0.0) * 0.1;
        let b = g.next_breakpoint(&curves, at_corner).unwrap();
        assert!((b - 0.7).abs() < 1e-15 && b > at_corner);
    }

    #[test]
    fn sampling_follows_the_shape() {
        for p in shapes()
            .into_iter()
            .chain([PulseShape::step(2.0, 1.0, None)])
        {
            let c = Curve::pulse(7, p);
            let tab = Curve::tabulated(7, c.x.clone(), c.y.clone(), c.extrapolation);
            assert!(c.x.windows(2).all(|w| w[1] > w[0]), "{:?}", p.kind);
            let tol = match p.kind {
                // pi^2 / (8 n^2) of the amplitude for the half-sine; the haversine
                // (curvature 2 pi^2 A / D^2 at most) twice that.
                PulseKind::HalfSine | PulseKind::Haversine => {
                    2.0 * PI * PI / (8.0 * (SAMPLE_SEGMENTS * SAMPLE_SEGMENTS) as f64) * 3.0
                }
                _ => 1e-12,
            };
            let (b, n) = p.breakpoints();
            for k in 0..3000 {
                let x = -1.0 + 0.005 * k as f64;
                // Within 1e-6 of the shortest piece after a jump the sampling ramps.
                if b[..n].iter().any(|&b| x >= b && x < b + 1e-5) {
                    continue;
                }
                let e = (tab.eval(x) - p.eval(x)).abs();
                assert!(e <= tol, "{:?} at {x}: sampling off by {e}", p.kind);
            }
        }
        assert_eq!(
            Curve::pulse(1, PulseShape::half_sine(1.0, 50.0, 0.0))
                .x
                .len(),
            SAMPLE_SEGMENTS + 1
        );
        // The trapezoid is its four corners; the rectangular step six points.
        assert_eq!(Curve::pulse(1, shapes()[3]).x, [2.0, 4.0, 7.0, 12.0]);
        assert_eq!(Curve::pulse(1, shapes()[4]).x.len(), 4);
    }

    #[test]
    fn shape_words() {
        assert_eq!(PulseKind::from_word("halfsine"), Some(PulseKind::HalfSine));
        assert_eq!(PulseKind::from_word("Half-Sine"), Some(PulseKind::HalfSine));
        assert_eq!(PulseKind::from_word("HALF_SINE"), Some(PulseKind::HalfSine));
        assert_eq!(
            PulseKind::from_word("trapezoid"),
            Some(PulseKind::Trapezoid)
        );
        assert_eq!(PulseKind::from_word("HALFSIN"), None);
        for k in PulseKind::ALL {
            assert_eq!(PulseKind::from_word(k.word()), Some(k));
        }
    }

    #[test]
    #[should_panic(expected = "must be >= 0 and add up to at most the duration")]
    fn a_trapezoid_longer_than_its_duration_is_refused() {
        PulseShape::trapezoid(1.0, 5.0, 0.0, 3.0, 3.0);
    }
}
