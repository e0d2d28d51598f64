//! Closed-form solutions the tests compare against, each with its source.

use std::f64::consts::PI;

/// Dynamic Response Index of a step of `a_g` g (shared/data/README.md; the DRI model of
/// Stech & Payne, AMRL-TR-66-157, 1969): DRI = A (1 + exp(-pi zeta / sqrt(1 - zeta^2))).
pub fn dri_step(a_g: f64, zeta: f64) -> f64 {
    a_g * (1.0 + (-PI * zeta / (1.0 - zeta * zeta).sqrt()).exp())
}

/// Dynamic Response Index of a half-sine of peak `a_g` g lasting `duration` (the DRI
/// model x'' + 2 zeta omega x' + omega^2 x = a(t), x the compression, DRI = omega^2
/// x_max / g), from the closed-form response: the forced solution of a sine with its
/// transient from rest while the pulse lasts, the damped free vibration after it
/// (e.g. Harris' Shock and Vibration Handbook, ch. 8, shock response of a damped
/// oscillator). The maximum is bracketed on a grid of duration / 2000 and refined by
/// golden-section search to 1e-12 of the duration. 20 g 50 ms: 20.885 (shared/data).
pub fn dri_half_sine(a_g: f64, duration: f64, omega: f64, zeta: f64) -> f64 {
    let big = PI / duration;
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let sw = zeta * omega;
    // Forced part P sin + Q cos of the unit-g pulse.
    let k = omega * omega - big * big;
    let c = 2.0 * zeta * omega * big;
    let den = k * k + c * c;
    let (p, q) = (a_g * k / den, -a_g * c / den);
    // Transient from rest: x(0) = 0, x'(0) = 0.
    let c1 = -q;
    let c2 = (sw * c1 - p * big) / wd;
    let during = |t: f64| {
        let e = (-sw * t).exp();
        let (s, co) = (wd * t).sin_cos();
        let x = p * (big * t).sin() + q * (big * t).cos() + e * (c1 * co + c2 * s);
        let v = p * big * (big * t).cos() - q * big * (big * t).sin()
            + e * ((-sw * c1 + wd * c2) * co + (-sw * c2 - wd * c1) * s);
        (x, v)
    };
    let (xt, vt) = during(duration);
    let x = |t: f64| {
        if t <= duration {
            during(t).0
        } else {
            let s = t - duration;
            (-sw * s).exp() * (xt * (wd * s).cos() + (vt + sw * xt) / wd * (wd * s).sin())
        }
    };
    // The first maximum lies before the pulse's end plus half a damped period.
    let end = duration + PI / wd;
    let n = 2000;
    let h = end / n as f64;
    let best = (0..=n)
        .max_by(|&i, &j| x(i as f64 * h).total_cmp(&x(j as f64 * h)))
        .unwrap_or(0);
    let (mut a, mut b) = ((best as f64 - 1.0).max(0.0) * h, (best as f64 + 1.0) * h);
    let r = (5f64.sqrt() - 1.0) / 2.0;
    while b - a > 1e-12 * duration {
        let (u, w) = (b - r * (b - a), a + r * (b - a));
        if x(u) < x(w) {
            a = u;
        } else {
            b = w;
        }
    }
    omega * omega * x(0.5 * (a + b))
}

/// Natural frequencies of a fixed-free chain of n equal masses m joined by equal springs k
/// (wall - k - m - k - m ... - m): omega_j = 2 sqrt(k/m) sin((2j - 1) pi / (2 (2n + 1))),
/// j = 1..n (e.g. Meirovitch, Fundamentals of Vibrations, 2001, sec. 7.x; the
/// eigenvalues of the tridiagonal matrix with a free last row).
pub fn fixed_free_chain_frequencies(n: usize, k: f64, m: f64) -> Vec<f64> {
    (1..=n)
        .map(|j| {
            2.0 * (k / m).sqrt() * (((2 * j - 1) as f64) * PI / (2.0 * (2 * n + 1) as f64)).sin()
        })
        .collect()
}

/// Mode shape j (1-based) of that chain: phi_i = sin(i (2j - 1) pi / (2n + 1)), i = 1..n.
pub fn fixed_free_chain_mode(n: usize, j: usize) -> Vec<f64> {
    (1..=n)
        .map(|i| ((i * (2 * j - 1)) as f64 * PI / (2 * n + 1) as f64).sin())
        .collect()
}

/// Free-free two-mass oscillator: omega = sqrt(k (1/m1 + 1/m2)).
pub fn two_mass_frequency(k: f64, m1: f64, m2: f64) -> f64 {
    (k * (1.0 / m1 + 1.0 / m2)).sqrt()
}

/// Complete elliptic integral of the first kind K(m), parameter m = k^2, by the
/// arithmetic-geometric mean (Abramowitz & Stegun 17.6): K = pi / (2 AGM(1, sqrt(1 - m))).
pub fn elliptic_k(m: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - m).sqrt());
    // The mean converges quadratically; a and b can end one rounding apart and stay
    // there, so stop at a few ulps (and after a bounded number of steps).
    for _ in 0..64 {
        if (a - b).abs() <= 4.0 * f64::EPSILON * a {
            break;
        }
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    PI / (2.0 * a)
}

/// Exact period of a simple pendulum of length l under gravity g released from rest at
/// amplitude theta0: T = 4 sqrt(l / g) K(sin^2(theta0 / 2)).
pub fn pendulum_period(l: f64, g: f64, theta0: f64) -> f64 {
    4.0 * (l / g).sqrt() * elliptic_k((0.5 * theta0).sin().powi(2))
}

/// Force of a three-parameter solid (seed 004, eq. (31): k1 parallel to c, in series
/// with k2) stretched at a constant rate to R over `ramp`, then held, at time t, from
/// rest. The junction obeys tau r1' + r1 = k2 r2 / (k1 + k2), tau = c / (k1 + k2), so
/// during the ramp (r2 = R t / ramp) r1 = a (R / ramp) (t - tau (1 - exp(-t / tau))),
/// a = k2 / (k1 + k2), and after it r1 relaxes to a R with time constant tau;
/// f = k2 (r2 - r1). As ramp -> 0 this is Fluegge's relaxation
/// f = k2 R [k1 + k2 exp(-t / tau)] / (k1 + k2).
pub fn three_parameter_ramp_force(k1: f64, k2: f64, c: f64, r: f64, ramp: f64, t: f64) -> f64 {
    let tau = c / (k1 + k2);
    let a = k2 / (k1 + k2);
    // x - (1 - exp(-x)), by its series where the subtraction would cancel.
    let lag = |x: f64| {
        if x < 1e-2 {
            x * x * (0.5 - x / 6.0 + x * x / 24.0 - x * x * x / 120.0 + x.powi(4) / 720.0)
        } else {
            x - (1.0 - (-x).exp())
        }
    };
    let during = |t: f64| a * r / ramp * tau * lag(t / tau);
    let (r2, r1) = if t <= ramp {
        (r * t / ramp, during(t))
    } else {
        let r1_end = during(ramp);
        (r, a * r + (r1_end - a * r) * (-(t - ramp) / tau).exp())
    };
    k2 * (r2 - r1)
}

/// A mass m hanging on a three-parameter solid (seed 004, eq. (31)) from a fixed point,
/// loaded by a constant force F from rest at its free length at t = 0: elongation x and
/// junction r1 at time t. The linear system m x'' = F - k2 (x - r1),
/// c r1' = k2 x - (k1 + k2) r1 has state y = (x, x', r1), y' = A y + b; its solution is
/// y = y_eq + exp(A t) (y(0) - y_eq), y_eq = (F / k1 + F / k2, 0, F / k1) (the creep
/// limit of eq. (31)), exp(A t) by nalgebra's Pade scaling and squaring (round-off).
pub fn three_parameter_hanging_mass(
    m: f64,
    k1: f64,
    k2: f64,
    c: f64,
    f: f64,
    t: f64,
) -> (f64, f64) {
    let a = nalgebra::Matrix3::new(
        0.0,
        1.0,
        0.0,
        -k2 / m,
        0.0,
        k2 / m,
        k2 / c,
        0.0,
        -(k1 + k2) / c,
    );
    let y_eq = nalgebra::Vector3::new(f / k1 + f / k2, 0.0, f / k1);
    let y = y_eq + (a * t).exp() * (-y_eq);
    (y[0], y[2])
}

/// Tension of Enderle's linear muscle (seed 001, eqs. (3)-(4)) held isometric
/// (x1 = v1 = 0) under an active-state tension F from t = 0, the node at rest at 0:
/// x2 = F / K (1 - exp(-t / tau)), T = B2 x2' + K_SE x2
///    = F / K [K_SE + (B2 / tau - K_SE) exp(-t / tau)],
/// K = K_SE + K_LT, tau = (B1 + B2) / K.
pub fn enderle_isometric_tension(k_se: f64, k_lt: f64, b1: f64, b2: f64, f: f64, t: f64) -> f64 {
    let k = k_se + k_lt;
    let tau = (b1 + b2) / k;
    f / k * (k_se + (b2 / tau - k_se) * (-t / tau).exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hanging_three_parameter_mass_satisfies_its_equations() {
        let (m, k1, k2, c, f) = (1.0, 2.0e4, 5.0e4, 300.0, 9.81);
        // Initial conditions, and the creep limit of eq. (31) at large t.
        assert_eq!(
            three_parameter_hanging_mass(m, k1, k2, c, f, 0.0),
            (0.0, 0.0)
        );
        let (x, r1) = three_parameter_hanging_mass(m, k1, k2, c, f, 5.0);
        assert!((x - f * (1.0 / k1 + 1.0 / k2)).abs() < 1e-12 * x);
        assert!((r1 - f / k1).abs() < 1e-12 * r1);
        // The two equations by central differences (h = 1e-5: truncation ~1e-10 of x).
        let h = 1e-5;
        for t in [0.003, 0.02, 0.07] {
            let at = |t| three_parameter_hanging_mass(m, k1, k2, c, f, t);
            let ((xm, rm), (x0, r0), (xp, rp)) = (at(t - h), at(t), at(t + h));
            let acc = (xp - 2.0 * x0 + xm) / (h * h);
            assert!((m * acc - (f - k2 * (x0 - r0))).abs() < 1e-5 * f, "t {t}");
            let r1_rate = (rp - rm) / (2.0 * h);
            assert!(
                (c * r1_rate - (k2 * x0 - (k1 + k2) * r0)).abs() < 1e-6 * f,
                "t {t}"
            );
        }
    }

    #[test]
    fn three_parameter_ramp_tends_to_the_step_relaxation() {
        let (k1, k2, c, r): (f64, f64, f64, f64) = (2.0e4, 5.0e4, 300.0, 1e-3);
        let tau = c / (k1 + k2);
        for t in [0.5 * tau, 2.0 * tau] {
            let step = k2 * r * (k1 + k2 * (-t / tau).exp()) / (k1 + k2);
            // The ramp shifts the response by about half its length: 1e-6 tau.
            let ramp = three_parameter_ramp_force(k1, k2, c, r, 1e-6 * tau, t);
            assert!((ramp - step).abs() < 2e-6 * step, "{ramp} vs {step}");
        }
        // During a slow ramp the force is nearly the static k1 k2 / (k1 + k2) r2.
        let slow = three_parameter_ramp_force(k1, k2, c, r, 1e4 * tau, 5e3 * tau);
        assert!((slow - k1 * k2 / (k1 + k2) * 0.5 * r).abs() < 1e-3 * slow);
    }

    #[test]
    fn isometric_muscle_tension_starts_at_the_viscous_share_and_ends_at_k_se_share() {
        let (kse, klt, b1, b2, f) = (125.0, 32.0, 2.0, 0.5, 5.0);
        // At t = 0 the node cannot move: T = B2 x2' = F B2 / (B1 + B2).
        let t0 = enderle_isometric_tension(kse, klt, b1, b2, f, 0.0);
        assert!((t0 - f * b2 / (b1 + b2)).abs() < 1e-14);
        // Held: T = K_SE F / (K_SE + K_LT).
        let t1 = enderle_isometric_tension(kse, klt, b1, b2, f, 10.0);
        assert!((t1 - kse * f / (kse + klt)).abs() < 1e-12);
    }

    #[test]
    fn dri_step_value_of_the_data_readme() {
        assert!((dri_step(1.0, 0.224) - 1.4857).abs() < 1e-4);
    }

    #[test]
    fn small_amplitude_pendulum_tends_to_two_pi_sqrt_l_over_g() {
        let t = pendulum_period(1.0, 9.81, 1e-4);
        assert!((t - 2.0 * PI * (1.0f64 / 9.81).sqrt()).abs() < 1e-8);
        // Tabulated: T / T0 = 1.017408797595956 at 30 degrees (A&S; Nelson & Olsson 1986).
        let ratio = pendulum_period(1.0, 9.81, PI / 6.0) / (2.0 * PI * (1.0f64 / 9.81).sqrt());
        assert!((ratio - 1.017408797595956).abs() < 1e-12, "{ratio}");
        // K(1/2) = 1.854074677301372 (A&S table 17.1), and at 90 degrees
        // T / T0 = 2 K(1/2) / pi = 1.180340599016096.
        assert!((elliptic_k(0.5) - 1.854074677301372).abs() < 1e-14);
        let ratio = pendulum_period(1.0, 9.81, PI / 2.0) / (2.0 * PI * (1.0f64 / 9.81).sqrt());
        assert!((ratio - 1.180340599016096).abs() < 1e-13, "{ratio}");
    }

    #[test]
    fn chain_frequencies_are_eigenvalues() {
        // n = 1: omega = sqrt(k/m).
        assert!((fixed_free_chain_frequencies(1, 4.0, 1.0)[0] - 2.0).abs() < 1e-14);
        // n = 2, k = m = 1: omega^2 = (3 -+ sqrt 5) / 2.
        let w = fixed_free_chain_frequencies(2, 1.0, 1.0);
        assert!((w[0] * w[0] - (3.0 - 5f64.sqrt()) / 2.0).abs() < 1e-14);
        assert!((w[1] * w[1] - (3.0 + 5f64.sqrt()) / 2.0).abs() < 1e-14);
    }

    #[test]
    fn dri_half_sine_gives_the_published_values() {
        // shared/data/README.md: RK4 at dt = 1 us.
        for (a, d, want) in [
            (10.0, 0.1, 13.372),
            (20.0, 0.05, 20.885),
            (15.0, 0.2, 17.656),
        ] {
            let got = dri_half_sine(a, d, 52.9, 0.224);
            assert!(
                (got - want).abs() < 5e-4,
                "{a} g {d} s: {got} against {want}"
            );
        }
        // A long half-sine tends to the quasi-static response A.
        let slow = dri_half_sine(10.0, 20.0, 52.9, 0.224);
        assert!((slow - 10.0).abs() < 1e-2, "{slow}");
    }
}
