//! Evaluation of tabulated functions: piecewise linear between points, held or
//! linearly extrapolated outside (see `Extrapolation`), plus the exact integral of
//! that piecewise-linear function (for spring strain energy).

use crate::model::{Curve, Extrapolation, TimeFunction};

impl Curve {
    /// Index i of the segment [x_i, x_{i+1}] used for abscissa `x`
    /// (the first or last segment outside the range). Needs at least two points.
    fn segment(&self, x: f64) -> usize {
        let n = self.x.len();
        // partition_point: number of abscissae <= x.
        let p = self.x.partition_point(|&xi| xi <= x);
        p.clamp(1, n - 1) - 1
    }

    /// Value at `x`.
    pub fn eval(&self, x: f64) -> f64 {
        let n = self.x.len();
        if n == 1 {
            return self.y[0];
        }
        let hold = self.extrapolation == Extrapolation::Hold;
        if hold && x <= self.x[0] {
            return self.y[0];
        }
        if hold && x >= self.x[n - 1] {
            return self.y[n - 1];
        }
        let i = self.segment(x);
        let (x0, x1, y0, y1) = (self.x[i], self.x[i + 1], self.y[i], self.y[i + 1]);
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    /// Slope of the function at `x` (of the segment that contains it; zero where a
    /// held end applies).
    pub fn slope(&self, x: f64) -> f64 {
        let n = self.x.len();
        if n == 1 {
            return 0.0;
        }
        let hold = self.extrapolation == Extrapolation::Hold;
        if hold && (x < self.x[0] || x > self.x[n - 1]) {
            return 0.0;
        }
        let i = self.segment(x);
        (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i])
    }

    /// Largest |slope| of the function (used for the critical time step of springs).
    pub fn max_abs_slope(&self) -> f64 {
        self.x
            .windows(2)
            .zip(self.y.windows(2))
            .map(|(x, y)| ((y[1] - y[0]) / (x[1] - x[0])).abs())
            .fold(0.0, f64::max)
    }

    /// Exact integral of the piecewise-linear function from 0 to `x` (negative for x < 0).
    pub fn integral_from_zero(&self, x: f64) -> f64 {
        self.integral_to(x) - self.integral_to(0.0)
    }

    /// Integral from the first abscissa to `x`, extending the function as `eval` does.
    fn integral_to(&self, x: f64) -> f64 {
        let n = self.x.len();
        if n == 1 {
            return self.y[0] * (x - self.x[0]);
        }
        // Trapezoid of the linear function between a and b (both inside one piece).
        let piece = |a: f64, b: f64| 0.5 * (self.eval(a) + self.eval(b)) * (b - a);
        let x0 = self.x[0];
        let xn = self.x[n - 1];
        if x <= x0 {
            // Below the range the function is linear (or constant) too.
            return -piece(x, x0);
        }
        let mut sum = 0.0;
        for i in 0..n - 1 {
            let (a, b) = (self.x[i], self.x[i + 1]);
            if x <= b {
                return sum + piece(a, x);
            }
            sum += piece(a, b);
        }
        sum + piece(xn, x)
    }
}

impl TimeFunction {
    /// value_scale * curve(time_start + t / time_scale).
    pub fn eval(&self, curves: &[Curve], t: f64) -> f64 {
        self.value_scale * curves[self.curve].eval(self.time_start + t / self.time_scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(x: &[f64], y: &[f64], e: Extrapolation) -> Curve {
        Curve {
            id: 1,
            x: x.to_vec(),
            y: y.to_vec(),
            extrapolation: e,
        }
    }

    #[test]
    fn interpolates_and_holds() {
        let c = curve(&[0.0, 1.0, 3.0], &[0.0, 2.0, 0.0], Extrapolation::Hold);
        assert_eq!(c.eval(0.5), 1.0);
        assert_eq!(c.eval(2.0), 1.0);
        assert_eq!(c.eval(-1.0), 0.0);
        assert_eq!(c.eval(9.0), 0.0);
        assert_eq!(c.eval(1.0), 2.0);
        assert_eq!(c.max_abs_slope(), 2.0);
        assert_eq!(
            (c.slope(0.5), c.slope(2.0), c.slope(-1.0), c.slope(9.0)),
            (2.0, -1.0, 0.0, 0.0)
        );
    }

    #[test]
    fn extrapolates_linearly() {
        let c = curve(&[-1.0, 0.0, 1.0], &[-3.0, 0.0, 1.0], Extrapolation::Linear);
        assert_eq!(c.eval(2.0), 2.0);
        assert_eq!(c.eval(-2.0), -6.0);
    }

    #[test]
    fn integral_of_linear_law_is_half_k_x_squared() {
        // f = 5 x on a curve through the origin, extrapolated: energy 2.5 x^2 everywhere.
        let c = curve(&[-1.0, 0.0, 2.0], &[-5.0, 0.0, 10.0], Extrapolation::Linear);
        for x in [-3.0, -0.5, 0.7, 2.0, 4.0] {
            assert!(
                (c.integral_from_zero(x) - 2.5 * x * x).abs() < 1e-12,
                "x = {x}"
            );
        }
    }

    #[test]
    fn time_function_scales() {
        let c = vec![curve(&[0.0, 10.0], &[0.0, 1.0], Extrapolation::Hold)];
        // curve in ms, value in g: at t = 5 ms (model s) with time_start 0 -> 0.5 g.
        let f = TimeFunction {
            curve: 0,
            value_scale: 9.80665,
            time_scale: 1e-3,
            time_start: 0.0,
        };
        assert!((f.eval(&c, 0.005) - 0.5 * 9.80665).abs() < 1e-12);
        let shifted = TimeFunction {
            time_start: 5.0,
            ..f
        };
        assert!((shifted.eval(&c, 0.0) - 0.5 * 9.80665).abs() < 1e-12);
    }
}
