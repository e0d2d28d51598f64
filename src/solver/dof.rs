//! How each degree of freedom of a body moves: free, fixed, or prescribed by a
//! curve as acceleration, velocity or displacement. Prescribed kinematics are
//! sampled so that the central-difference update reproduces them to second order.

use crate::model::{Curve, Model, MotionKind, TimeFunction};

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DofMode {
    Free,
    Fixed,
    Prescribed {
        kind: MotionKind,
        function: TimeFunction,
    },
}

impl DofMode {
    pub fn is_free(&self) -> bool {
        matches!(self, DofMode::Free)
    }
}

/// Modes of the six degrees of freedom of every body (X Y Z RX RY RZ, global axes).
pub fn dof_modes(model: &Model) -> Vec<[DofMode; 6]> {
    let mut modes: Vec<[DofMode; 6]> = model
        .bodies
        .iter()
        .map(|b| {
            std::array::from_fn(|d| {
                if b.fixed[d] {
                    DofMode::Fixed
                } else {
                    DofMode::Free
                }
            })
        })
        .collect();
    for p in &model.prescribed {
        modes[p.body][p.dof] = DofMode::Prescribed {
            kind: p.kind,
            function: p.function,
        };
    }
    modes
}

/// Prescribed kinematics of one constrained degree of freedom.
pub struct Constrained<'a> {
    pub mode: DofMode,
    pub curves: &'a [Curve],
    pub dt: f64,
}

impl Constrained<'_> {
    fn f(&self, function: &TimeFunction, t: f64) -> f64 {
        function.eval(self.curves, t)
    }

    /// Velocity over the step from t to t + dt (the half-step velocity of central difference),
    /// given the current velocity `v` and acceleration `a` of the degree of freedom.
    pub fn half_step_velocity(&self, t: f64, v: f64, a: f64) -> f64 {
        let h = 0.5 * self.dt;
        match self.mode {
            DofMode::Free => v + h * a,
            DofMode::Fixed => 0.0,
            DofMode::Prescribed { kind, function } => match kind {
                MotionKind::Acceleration => v + h * self.f(&function, t),
                MotionKind::Velocity => self.f(&function, t + h),
                // The step advances exactly by the prescribed increment.
                MotionKind::Displacement => {
                    (self.f(&function, t + self.dt) - self.f(&function, t)) / self.dt
                }
            },
        }
    }

    /// Velocity and acceleration at time t (a constrained degree of freedom only).
    pub fn velocity_acceleration(&self, t: f64, v_half: f64) -> (f64, f64) {
        let h = 0.5 * self.dt;
        let dt = self.dt;
        match self.mode {
            DofMode::Free | DofMode::Fixed => (0.0, 0.0),
            DofMode::Prescribed { kind, function } => match kind {
                MotionKind::Acceleration => {
                    let a = self.f(&function, t);
                    (v_half + h * a, a)
                }
                MotionKind::Velocity => {
                    let v = self.f(&function, t);
                    (
                        v,
                        (self.f(&function, t + h) - self.f(&function, t - h)) / dt,
                    )
                }
                MotionKind::Displacement => {
                    let (dm, d0, dp) = (
                        self.f(&function, t - dt),
                        self.f(&function, t),
                        self.f(&function, t + dt),
                    );
                    ((dp - dm) / (2.0 * dt), (dp - 2.0 * d0 + dm) / (dt * dt))
                }
            },
        }
    }

    /// Prescribed displacement at time t, if the mode prescribes the position itself.
    pub fn displacement(&self, t: f64) -> Option<f64> {
        match self.mode {
            DofMode::Prescribed {
                kind: MotionKind::Displacement,
                function,
            } => Some(self.f(&function, t)),
            DofMode::Fixed => Some(0.0),
            _ => None,
        }
    }

    /// Initial velocity and acceleration at t = 0 of a constrained degree of freedom.
    pub fn initial(&self, v0: f64) -> (f64, f64) {
        match self.mode {
            DofMode::Prescribed {
                kind: MotionKind::Acceleration,
                function,
            } => (v0, self.f(&function, 0.0)),
            _ => self.velocity_acceleration(0.0, 0.0),
        }
    }
}
