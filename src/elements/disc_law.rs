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
//! of X, so a symmetric motion is odd in X. Linear damping c per degree of freedom adds
//! c dX/dt.
//!
//! This is the element's law; the disc's frame, its card group, its place in the time
//! loop and its output channels come with the element families of issue 3.

/// Y = a X + b X^2 for X >= 0.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CurveFit {
    pub a: f64,
    pub b: f64,
}

impl CurveFit {
    fn eval(&self, x: f64) -> f64 {
        self.a * x + self.b * x * x
    }

    fn slope(&self, x: f64) -> f64 {
        self.a + 2.0 * self.b * x
    }
}

/// The law of one degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DofLaw {
    pub positive: CurveFit,
    pub negative: CurveFit,
    pub damping: f64,
}

impl DofLaw {
    /// A law the same both ways (lateral flexion, lateral shear, axial rotation).
    pub fn symmetric(fit: CurveFit, damping: f64) -> Self {
        DofLaw {
            positive: fit,
            negative: fit,
            damping,
        }
    }

    /// Generalised force (tension, shear force or moment) at displacement x and rate v.
    pub fn force(&self, x: f64, v: f64) -> f64 {
        let elastic = if x >= 0.0 {
            self.positive.eval(x)
        } else {
            -self.negative.eval(-x)
        };
        elastic + self.damping * v
    }

    /// d(force)/dx and d(force)/dv.
    pub fn tangent(&self, x: f64) -> (f64, f64) {
        let k = if x >= 0.0 {
            self.positive.slope(x)
        } else {
            self.negative.slope(-x)
        };
        (k, self.damping)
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
    /// Generalised forces (three forces, three moments, disc frame) resisting the
    /// relative displacement q at rate q_rate.
    pub fn forces(&self, q: &[f64; 6], q_rate: &[f64; 6]) -> [f64; 6] {
        std::array::from_fn(|d| self.dofs[d].force(q[d], q_rate[d]))
    }

    /// Diagonal tangent stiffness and damping (the degrees of freedom are independent).
    pub fn tangent(&self, q: &[f64; 6]) -> ([f64; 6], [f64; 6]) {
        let t: [(f64, f64); 6] = std::array::from_fn(|d| self.dofs[d].tangent(q[d]));
        (
            std::array::from_fn(|d| t[d].0),
            std::array::from_fn(|d| t[d].1),
        )
    }
}
