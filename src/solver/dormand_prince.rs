//! The Dormand-Prince 5(4) embedded Runge-Kutta pair (Dormand and Prince 1980; Hairer,
//! Norsett and Wanner, Solving Ordinary Differential Equations I, section II.5): seven
//! stages, the fifth-order solution propagated, the fourth-order one only for the error
//! estimate, and the last stage's derivative first of the next step (FSAL). With the
//! weighted RMS error norm and the elementary step-size controller
//! h_new = h min(5, max(0.2, 0.9 err^-(1/5 - 0.75 beta) err_prev^beta)), beta = 0.04
//! (PI control, Gustafsson 1991) (docs/theory.md, section 22).

/// Stage times as fractions of the step.
pub const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// Stage coefficients a_ij (row i, columns j < i); row 7 is the fifth-order weights.
pub const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// Fifth-order weights minus the fourth-order ones: the local error estimate is
/// h sum_i E_i k_i.
pub const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Order of the error estimate plus one: the exponent of the step-size controller.
pub const ORDER: f64 = 5.0;
pub const SAFETY: f64 = 0.9;
pub const SHRINK_LIMIT: f64 = 0.2;
pub const GROW_LIMIT: f64 = 5.0;

/// The stage derivatives and the trial solution of one step, allocated once.
pub struct DormandPrince {
    /// k[0] is f(t_n, y_n) at the start of a step (FSAL); k[6] is f(t_n + h, y_new).
    pub k: [Vec<f64>; 7],
    /// The fifth-order solution of the last attempt.
    pub y_new: Vec<f64>,
    stage: Vec<f64>,
}

impl DormandPrince {
    pub fn new(n: usize) -> Self {
        DormandPrince {
            k: std::array::from_fn(|_| vec![0.0; n]),
            y_new: vec![0.0; n],
            stage: vec![0.0; n],
        }
    }

    /// One attempt of a step h from (t, y) with k[0] = f(t, y) already set; `f(t, dt, y,
    /// k)` writes the derivative at time t = t_n + dt into k and may change the
    /// components of y that it does not integrate (prescribed motion). Returns the error
    /// norm: the RMS over the components with `weight_floor[i] >= 0` of
    /// e_i / (floor_i + rtol max(|y_i|, |y_new_i|)).
    pub fn attempt(
        &mut self,
        t: f64,
        h: f64,
        y: &[f64],
        rtol: f64,
        weight_floor: &[f64],
        mut f: impl FnMut(f64, f64, &mut [f64], &mut [f64]),
    ) -> f64 {
        let n = y.len();
        for s in 1..7 {
            let (done, rest) = self.k.split_at_mut(s);
            for i in 0..n {
                let mut acc = 0.0;
                for (j, kj) in done.iter().enumerate() {
                    acc += A[s][j] * kj[i];
                }
                self.stage[i] = y[i] + h * acc;
            }
            if s == 6 {
                self.y_new.copy_from_slice(&self.stage);
                f(t + h, h, &mut self.y_new, &mut rest[0]);
            } else {
                f(t + C[s] * h, C[s] * h, &mut self.stage, &mut rest[0]);
            }
        }
        let mut sum = 0.0;
        let mut count = 0usize;
        for i in 0..n {
            let floor = weight_floor[i];
            if floor < 0.0 {
                continue;
            }
            let mut e = 0.0;
            for (s, ks) in self.k.iter().enumerate() {
                e += E[s] * ks[i];
            }
            let scale = floor + rtol * y[i].abs().max(self.y_new[i].abs());
            let r = if scale > 0.0 { h * e / scale } else { 0.0 };
            sum += r * r;
            count += 1;
        }
        if count == 0 {
            0.0
        } else {
            (sum / count as f64).sqrt()
        }
    }

    /// Moves the last stage's derivative to the front for the next step (FSAL).
    pub fn accept(&mut self) {
        self.k.swap(0, 6);
    }
}

/// Weight of the last accepted step's error in the PI controller (Gustafsson; the value
/// of Hairer's DOPRI5 code).
pub const PI_BETA: f64 = 0.04;

/// The factor on the step after an attempt with error norm `err` (the step is accepted
/// when err <= 1), given the error of the last accepted step `previous` (PI control:
/// 0.9 err^-(1/5 - 0.75 beta) previous^beta); after a rejection the step never grows.
pub fn step_factor(err: f64, previous: f64, after_rejection: bool) -> f64 {
    let raw = if err > 0.0 {
        SAFETY * err.powf(-(1.0 / ORDER - 0.75 * PI_BETA)) * previous.max(1e-4).powf(PI_BETA)
    } else {
        GROW_LIMIT
    };
    let high = if after_rejection { 1.0 } else { GROW_LIMIT };
    raw.clamp(SHRINK_LIMIT, high)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tableau's consistency: rows sum to c_i, the fifth-order weights integrate
    /// t^k exactly for k < 5, and the error weights sum to zero.
    #[test]
    fn tableau_is_consistent() {
        for s in 0..7 {
            let row: f64 = A[s].iter().sum();
            assert!((row - C[s]).abs() < 1e-15, "row {s}");
        }
        let b = &A[6];
        for k in 0..5 {
            let q: f64 = (0..6).map(|j| b[j] * C[j].powi(k)).sum();
            assert!((q - 1.0 / (k as f64 + 1.0)).abs() < 1e-14, "t^{k}");
        }
        assert!(E.iter().sum::<f64>().abs() < 1e-16);
    }

    /// y' = y from y = 1 over h = 0.1: the fifth-order step matches e^h to O(h^6).
    #[test]
    fn exponential_step_is_fifth_order() {
        let mut dp = DormandPrince::new(1);
        let h = 0.1;
        dp.k[0][0] = 1.0;
        let err = dp.attempt(0.0, h, &[1.0], 1e-6, &[1e-6], |_, _, y, k| k[0] = y[0]);
        let e5 = (dp.y_new[0] - h.exp()).abs();
        println!("y' = y, h = 0.1: |y5 - e^h| = {e5:.2e}, error norm {err:.2e}");
        assert!(e5 < 1e-8, "{e5:e}");
        assert!((dp.k[6][0] - dp.y_new[0]).abs() < 1e-15);
    }
}
