//! The pressure of an enclosed fluid from its volume V and rate V' = dV/dt.
//!
//! With the reference volume V0 (the fluid's volume at zero pressure) and the
//! compressive volume strain c = (V0 - V) / V0:
//!   elastic  p_e = K c (linear, bulk modulus K) or p_e = scale * curve(c) (tabulated,
//!            the curve's abscissa the compressive strain, its ordinate a pressure);
//!   viscous  p_v = -C V' / V0 (C a bulk viscosity: pressure times time);
//!   total    p = p_e + p_v.
//! Compression only: the fluid cannot pull, p_e = 0 for c < 0 and p = max(p, 0).
//! The stored energy is E = -int_{V0}^{V} p_e dV = V0 int_0^c p_e(c') dc' (K V0 c^2 / 2
//! for the linear law, scale V0 times the curve's exact integral for the tabulated).
//! The power dissipated is what the fluid takes, -p V', less the rate of E, -p_e V':
//! D = -(p - p_e) V' = C V'^2 / V0 >= 0, or p_e V' >= 0 while the clip holds p at 0.

use crate::model::{BulkResponse, Curve};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BulkLaw {
    pub response: BulkResponse,
    /// Bulk viscosity C.
    pub viscosity: f64,
    pub compression_only: bool,
    /// Reference volume V0 (> 0).
    pub reference_volume: f64,
}

/// The law's state at one (V, V').
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pressure {
    /// Compressive volume strain c.
    pub compression: f64,
    pub elastic: f64,
    /// Total pressure p (positive in compression).
    pub total: f64,
    /// dp/dV and dp/dV' at fixed V' and V.
    pub d_volume: f64,
    pub d_rate: f64,
    /// Slope of the elastic law dp_e/dc (the stiffness the time step sees).
    pub slope: f64,
    pub energy: f64,
    pub dissipation: f64,
}

impl BulkLaw {
    /// p_e, dp_e/dc and E at compressive strain c.
    fn elastic(&self, curves: &[Curve], c: f64) -> (f64, f64, f64) {
        if self.compression_only && c < 0.0 {
            return (0.0, 0.0, 0.0);
        }
        let v0 = self.reference_volume;
        match self.response {
            BulkResponse::Linear { bulk_modulus: k } => (k * c, k, 0.5 * k * v0 * c * c),
            BulkResponse::Tabulated { curve, scale } => {
                let f = &curves[curve];
                (
                    scale * f.eval(c),
                    scale * f.slope(c),
                    scale * v0 * f.integral_from_zero(c),
                )
            }
        }
    }

    pub fn pressure(&self, curves: &[Curve], volume: f64, rate: f64) -> Pressure {
        let v0 = self.reference_volume;
        let c = (v0 - volume) / v0;
        let (elastic, slope, energy) = self.elastic(curves, c);
        let mut total = elastic - self.viscosity * rate / v0;
        let (mut d_volume, mut d_rate) = (-slope / v0, -self.viscosity / v0);
        if self.compression_only && total < 0.0 {
            total = 0.0;
            d_volume = 0.0;
            d_rate = 0.0;
        }
        Pressure {
            compression: c,
            elastic,
            total,
            d_volume,
            d_rate,
            slope,
            energy,
            dissipation: -(total - elastic) * rate,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Extrapolation;
    use approx::assert_relative_eq;

    fn linear(compression_only: bool) -> BulkLaw {
        BulkLaw {
            response: BulkResponse::Linear {
                bulk_modulus: 2.0e9,
            },
            viscosity: 1.0e4,
            compression_only,
            reference_volume: 1e-6,
        }
    }

    /// p = K c - C V'/V0, E = K V0 c^2 / 2, D = C V'^2 / V0 (the module's closed forms).
    #[test]
    fn linear_law_pressure_energy_and_dissipation() {
        let p = linear(false).pressure(&[], 0.99e-6, -2e-6);
        assert_relative_eq!(p.compression, 0.01, max_relative = 1e-12);
        assert_relative_eq!(p.elastic, 2.0e7, max_relative = 1e-12);
        assert_relative_eq!(p.total, 2.0e7 + 2.0e4, max_relative = 1e-12);
        assert_relative_eq!(p.energy, 0.5 * 2.0e9 * 1e-6 * 1e-4, max_relative = 1e-12);
        assert_relative_eq!(p.dissipation, 1e4 * 4e-12 / 1e-6, max_relative = 1e-12);
    }

    /// Expanded beyond V0 a compression-only fluid carries nothing; compressed but
    /// expanding fast the clip holds p at 0 and dissipates p_e V'.
    #[test]
    fn compression_only_fluid_never_pulls() {
        let law = linear(true);
        let p = law.pressure(&[], 1.01e-6, 0.0);
        assert_eq!((p.total, p.energy, p.d_volume), (0.0, 0.0, 0.0));
        // c = 1e-3: p_e = 2e6; V' = 1 m^3/s: p_v = -1e10, clipped.
        let p = law.pressure(&[], 0.999e-6, 1.0);
        assert_eq!(p.total, 0.0);
        assert_relative_eq!(p.dissipation, 2.0e6, max_relative = 1e-9);
    }

    /// Tabulated: a two-piece curve, energy V0 scale times its integral.
    #[test]
    fn tabulated_law_integrates_the_curve() {
        let curve = Curve {
            id: 1,
            x: vec![0.0, 0.01, 0.02],
            y: vec![0.0, 1.0, 3.0],
            extrapolation: Extrapolation::Linear,
            shape: None,
        };
        let law = BulkLaw {
            response: BulkResponse::Tabulated {
                curve: 0,
                scale: 1e6,
            },
            viscosity: 0.0,
            compression_only: false,
            reference_volume: 2.0,
        };
        let p = law.pressure(&[curve], 2.0 * (1.0 - 0.015), 0.0);
        assert_relative_eq!(p.elastic, 2.0e6, max_relative = 1e-12);
        assert_relative_eq!(p.slope, 2e8, max_relative = 1e-12);
        // int_0^0.015 = 0.005 + 0.005 * (1 + 2) / 2.
        assert_relative_eq!(p.energy, 1e6 * 2.0 * 0.0125, max_relative = 1e-12);
    }
}
