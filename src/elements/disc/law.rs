//! The force law of the curve-fit intervertebral disc (seed 000): the disc acts on the
//! relative displacement of two vertebrae's geometric centres, measured in the disc's
//! frame as three translations (x anterior, y lateral, z axial) and three rotations
//! (about x: lateral flexion, about y: flexion/extension, about z: axial rotation).
//! Each degree of freedom is independent and the effects are summed (the seed's small
//! relative displacements). Each has its own curve fitted to experiment,
//!   Y = a X + b X^2   (force or moment Y, displacement or rotation X),
//! one fit for positive and one for negative X: the seed's nine motions are flexion and
//! extension, anterior and posterior shear, tension and compression (two fits each),
//! and lateral flexion, lateral shear and axial rotation (one fit each, symmetric by the
//! vertebrae's lateral symmetry). A fit is applied to |X| and the result takes the sign
//! of X, so a symmetric motion is odd in X. Instead of a fit, a degree of freedom may
//! follow a tabulated curve over both signs, Y = scale * curve(X). Linear damping c per
//! degree of freedom adds c dX/dt.
//!
//! The elastic energy of a degree of freedom is the integral of Y from 0 to X:
//! a X^2 / 2 + b |X|^3 / 3 with the fit of X's side, or scale times the exact integral
//! of the piecewise-linear curve.
//!
//! This is the element's law; `disc::DiscFamily` applies it to the relative motion of
//! `relative_motion`.

use crate::model::{Curve, DiscDof, DiscResponse};

/// Y = a X + b X^2 for X >= 0.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CurveFit {
    pub a: f64,
    pub b: f64,
}

impl CurveFit {
    #[inline]
    fn eval(&self, x: f64) -> f64 {
        self.a * x + self.b * x * x
    }

    #[inline]
    fn slope(&self, x: f64) -> f64 {
        self.a + 2.0 * self.b * x
    }

    /// Integral of the fit from 0 to x >= 0.
    #[inline]
    fn energy(&self, x: f64) -> f64 {
        x * x * (0.5 * self.a + self.b * x / 3.0)
    }
}

/// The elastic response of one degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Elastic {
    /// The seed's fits, one for X >= 0 and one for X < 0 (applied to |X|).
    Fit {
        positive: CurveFit,
        negative: CurveFit,
    },
    /// Y = scale * curve(X), `curve` an index into the model's curves.
    Tabulated { curve: usize, scale: f64 },
}

impl Elastic {
    /// Y, dY/dX and the energy (integral of Y from 0) at X.
    #[inline]
    pub fn eval(&self, curves: &[Curve], x: f64) -> (f64, f64, f64) {
        match *self {
            Elastic::Fit { positive, negative } => {
                if x >= 0.0 {
                    (positive.eval(x), positive.slope(x), positive.energy(x))
                } else {
                    (-negative.eval(-x), negative.slope(-x), negative.energy(-x))
                }
            }
            Elastic::Tabulated { curve, scale } => {
                let c = &curves[curve];
                (
                    scale * c.eval(x),
                    scale * c.slope(x),
                    scale * c.integral_from_zero(x),
                )
            }
        }
    }
}

/// The law of one degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DofLaw {
    pub elastic: Elastic,
    pub damping: f64,
}

impl Default for DofLaw {
    /// A free degree of freedom.
    fn default() -> Self {
        DofLaw::fit(CurveFit::default(), CurveFit::default(), 0.0)
    }
}

impl From<&DiscDof> for DofLaw {
    fn from(d: &DiscDof) -> Self {
        let elastic = match d.response {
            DiscResponse::Fit { positive, negative } => Elastic::Fit {
                positive: CurveFit {
                    a: positive[0],
                    b: positive[1],
                },
                negative: CurveFit {
                    a: negative[0],
                    b: negative[1],
                },
            },
            DiscResponse::Tabulated { curve, scale } => Elastic::Tabulated { curve, scale },
        };
        DofLaw {
            elastic,
            damping: d.damping,
        }
    }
}

impl DofLaw {
    /// Separate fits for positive and negative X (flexion/extension, anterior/posterior
    /// shear, tension/compression).
    pub fn fit(positive: CurveFit, negative: CurveFit, damping: f64) -> Self {
        DofLaw {
            elastic: Elastic::Fit { positive, negative },
            damping,
        }
    }

    /// A law the same both ways (lateral flexion, lateral shear, axial rotation).
    pub fn symmetric(fit: CurveFit, damping: f64) -> Self {
        DofLaw::fit(fit, fit, damping)
    }

    /// Y = scale * curve(X) over both signs of X.
    pub fn tabulated(curve: usize, scale: f64, damping: f64) -> Self {
        DofLaw {
            elastic: Elastic::Tabulated { curve, scale },
            damping,
        }
    }

    /// Generalised force (tension, shear force or moment) at displacement x and rate v.
    pub fn force(&self, curves: &[Curve], x: f64, v: f64) -> f64 {
        self.elastic.eval(curves, x).0 + self.damping * v
    }

    /// d(force)/dx and d(force)/dv.
    pub fn tangent(&self, curves: &[Curve], x: f64) -> (f64, f64) {
        (self.elastic.eval(curves, x).1, self.damping)
    }

    /// Elastic energy at displacement x.
    pub fn energy(&self, curves: &[Curve], x: f64) -> f64 {
        self.elastic.eval(curves, x).2
    }
}

/// Indices of the six relative degrees of freedom, in the disc's frame.
pub const SHEAR_X: usize = 0;
pub const SHEAR_Y: usize = 1;
pub const AXIAL: usize = 2;
pub const LATERAL_FLEXION: usize = 3;
pub const FLEXION: usize = 4;
pub const AXIAL_ROTATION: usize = 5;

/// The disc's law: one `DofLaw` per relative degree of freedom, effects summed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DiscLaw {
    pub dofs: [DofLaw; 6],
}

impl DiscLaw {
    /// The law of a model's disc.
    pub fn of(dofs: &[DiscDof; 6]) -> Self {
        DiscLaw {
            dofs: std::array::from_fn(|d| DofLaw::from(&dofs[d])),
        }
    }

    /// Generalised forces (three forces, three moments, disc frame) resisting the
    /// relative displacement q at rate q_rate.
    pub fn forces(&self, curves: &[Curve], q: &[f64; 6], q_rate: &[f64; 6]) -> [f64; 6] {
        std::array::from_fn(|d| self.dofs[d].force(curves, q[d], q_rate[d]))
    }

    /// Diagonal tangent stiffness and damping (the degrees of freedom are independent).
    pub fn tangent(&self, curves: &[Curve], q: &[f64; 6]) -> ([f64; 6], [f64; 6]) {
        let t: [(f64, f64); 6] = std::array::from_fn(|d| self.dofs[d].tangent(curves, q[d]));
        (
            std::array::from_fn(|d| t[d].0),
            std::array::from_fn(|d| t[d].1),
        )
    }

    /// Elastic energy, summed over the degrees of freedom.
    pub fn energy(&self, curves: &[Curve], q: &[f64; 6]) -> f64 {
        (0..6).map(|d| self.dofs[d].energy(curves, q[d])).sum()
    }
}
