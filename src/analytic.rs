//! Closed-form solutions the tests compare against, each with its source.

use std::f64::consts::PI;

/// Dynamic Response Index of a step of `a_g` g (shared/data/README.md; the DRI model of
/// Stech & Payne, AMRL-TR-66-157, 1969): DRI = A (1 + exp(-pi zeta / sqrt(1 - zeta^2))).
pub fn dri_step(a_g: f64, zeta: f64) -> f64 {
    a_g * (1.0 + (-PI * zeta / (1.0 - zeta * zeta).sqrt()).exp())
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
    while (a - b).abs() > 1e-16 * a {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    PI / (2.0 * a)
}

/// Exact period of a simple pendulum of length l under gravity g released from rest at
/// amplitude theta0: T = 4 sqrt(l / g) K(sin^2(theta0 / 2)).
pub fn pendulum_period(l: f64, g: f64, theta0: f64) -> f64 {
    4.0 * (l / g).sqrt() * elliptic_k((0.5 * theta0).sin().powi(2))
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
