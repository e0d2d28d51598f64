//! Critical time step of the central-difference scheme.
//!
//! Per element (the "from each spring and the masses and inertias it joins"):
//! a spring of stiffness k (a curve's largest slope) along u between points with
//! arms r_1, r_2 from their bodies' centres sees the compliance
//!   C = sum over ends of (sum over free translations of u_d^2) / m + w_f^T (I_ff)^-1 w_f,
//! w = r x u restricted to the free rotations (zero for an end on a fully constrained
//! body), so omega_e^2 = k C, zeta_e = c C / (2 omega_e), and
//!   dt_e = (2 / omega_e) (sqrt(1 + zeta_e^2) - zeta_e)             (Belytschko, Liu & Moran,
//! Nonlinear Finite Elements, 2000, sec. 6.3).
//! Several springs on one body stiffen it beyond any single element, so the step the
//! run uses comes from the whole model: the largest eigenvalue of M^-1 K of the
//! linearised model at t = 0 (axial springs, free degrees of freedom), found by power
//! iteration with the Rayleigh quotient, and the largest element damping ratio.

use crate::elements::spring::SpringGroup;
use crate::model::{Mat3, Model, Vec3};
use crate::solver::dof::{DofMode, dof_modes};
use crate::solver::points::PointSet;
use crate::state::TimeStepEstimate;
use nalgebra::{DMatrix, DVector};

fn critical_step(omega: f64, zeta: f64) -> f64 {
    if omega <= 0.0 {
        f64::INFINITY
    } else {
        2.0 / omega * ((1.0 + zeta * zeta).sqrt() - zeta)
    }
}

/// Inverse mass and inverse world inertia restricted to free degrees of freedom (zero elsewhere).
struct Mobility {
    inv_mass: Vec<Vec3>,
    inv_inertia: Vec<Mat3>,
}

fn mobility(model: &Model) -> Mobility {
    let modes = dof_modes(model);
    let mut inv_mass = Vec::new();
    let mut inv_inertia = Vec::new();
    for (b, body) in model.bodies.iter().enumerate() {
        let free: Vec<bool> = modes[b].iter().map(DofMode::is_free).collect();
        let im = if body.mass > 0.0 {
            1.0 / body.mass
        } else {
            0.0
        };
        inv_mass.push(Vec3::from_fn(|d, _| if free[d] { im } else { 0.0 }));
        let idx: Vec<usize> = (0..3).filter(|&d| free[d + 3]).collect();
        let mut inv = Mat3::zeros();
        if !idx.is_empty() {
            let block =
                DMatrix::from_fn(idx.len(), idx.len(), |i, j| body.inertia[(idx[i], idx[j])]);
            if let Some(bi) = block.try_inverse() {
                for (i, &di) in idx.iter().enumerate() {
                    for (j, &dj) in idx.iter().enumerate() {
                        inv[(di, dj)] = bi[(i, j)];
                    }
                }
            }
        }
        inv_inertia.push(inv);
    }
    Mobility {
        inv_mass,
        inv_inertia,
    }
}

/// The estimate for `model`; `used` is the deck's step, or `dt_fraction` times the smaller of
/// the system and element estimates (the system one, once the power iteration has converged).
pub fn estimate(model: &Model) -> TimeStepEstimate {
    let mob = mobility(model);
    let points = PointSet::new(model, &vec![Mat3::identity(); model.bodies.len()]);
    let springs = SpringGroup::new(model, |n| points.index(n));
    let arm = |p: usize| points.pos[p] - model.bodies[points.body[p] as usize].position;

    // Unit direction of each spring at t = 0 (the reader refuses zero lengths).
    let dirs: Vec<Vec3> = springs
        .params
        .iter()
        .map(|p| &p.ends)
        .map(|e| {
            (points.pos[e[1] as usize] - points.pos[e[0] as usize])
                .try_normalize(0.0)
                .unwrap_or_else(Vec3::x)
        })
        .collect();
    let stiff: Vec<f64> = (0..springs.len())
        .map(|i| springs.max_stiffness(i, &model.curves))
        .collect();

    let mut element = f64::INFINITY;
    let mut limiting = None;
    let mut zeta_max: f64 = 0.0;
    for (i, e) in springs.params.iter().map(|p| &p.ends).enumerate() {
        let u = dirs[i];
        // Both ends on one rigid body: the spring cannot deform and limits nothing.
        if points.body[e[0] as usize] == points.body[e[1] as usize] {
            continue;
        }
        let mut c = 0.0;
        for &p in e {
            let b = points.body[p as usize] as usize;
            let w = arm(p as usize).cross(&u);
            c += u.component_mul(&u).dot(&mob.inv_mass[b]) + w.dot(&(mob.inv_inertia[b] * w));
        }
        let omega = (stiff[i] * c).sqrt();
        let zeta = if omega > 0.0 {
            springs.params[i].damping * c / (2.0 * omega)
        } else {
            0.0
        };
        zeta_max = zeta_max.max(zeta);
        let dt = critical_step(omega, zeta);
        if dt < element {
            element = dt;
            limiting = Some(i);
        }
    }

    let system = critical_step(
        largest_eigenvalue(model, &mob, &points, &springs, &dirs, &stiff).sqrt(),
        zeta_max,
    );
    let (used, from_deck) = match model.solution.dt {
        Some(dt) => (dt, true),
        None => (model.solution.dt_fraction * system.min(element), false),
    };
    TimeStepEstimate {
        system,
        element,
        limiting_spring: limiting,
        used,
        from_deck,
    }
}

/// Largest eigenvalue of M^-1 K (6 degrees of freedom per body, constrained ones removed).
fn largest_eigenvalue(
    model: &Model,
    mob: &Mobility,
    points: &PointSet,
    springs: &SpringGroup,
    dirs: &[Vec3],
    stiff: &[f64],
) -> f64 {
    let nb = model.bodies.len();
    if springs.is_empty() || nb == 0 {
        return 0.0;
    }
    let arm = |p: usize| points.pos[p] - model.bodies[points.body[p] as usize].position;
    // Generalised force K x of the linearised axial springs.
    let apply_k = |x: &DVector<f64>| {
        let mut f = DVector::zeros(6 * nb);
        for (i, e) in springs.params.iter().map(|p| &p.ends).enumerate() {
            let u = dirs[i];
            let mut stretch = 0.0;
            for (&p, sign) in e.iter().zip([-1.0, 1.0]) {
                let b = points.body[p as usize] as usize;
                let t = Vec3::new(x[6 * b], x[6 * b + 1], x[6 * b + 2]);
                let r = Vec3::new(x[6 * b + 3], x[6 * b + 4], x[6 * b + 5]);
                stretch += sign * u.dot(&(t + r.cross(&arm(p as usize))));
            }
            let fk = stiff[i] * stretch;
            for (&p, sign) in e.iter().zip([-1.0, 1.0]) {
                let b = points.body[p as usize] as usize;
                let fp = sign * fk * u;
                let m = arm(p as usize).cross(&fp);
                for d in 0..3 {
                    f[6 * b + d] += fp[d];
                    f[6 * b + 3 + d] += m[d];
                }
            }
        }
        f
    };
    let apply_minv = |f: &DVector<f64>| {
        let mut y = DVector::zeros(6 * nb);
        for b in 0..nb {
            let ft = Vec3::new(f[6 * b], f[6 * b + 1], f[6 * b + 2]);
            let fr = Vec3::new(f[6 * b + 3], f[6 * b + 4], f[6 * b + 5]);
            let t = ft.component_mul(&mob.inv_mass[b]);
            let r = mob.inv_inertia[b] * fr;
            for d in 0..3 {
                y[6 * b + d] = t[d];
                y[6 * b + 3 + d] = r[d];
            }
        }
        y
    };
    // Deterministic start with every mode represented, projected on the free dofs.
    let mut x = apply_minv(&DVector::from_fn(6 * nb, |i, _| {
        1.0 + 0.5 * ((i as f64) * 1.618).sin()
    }));
    let mut lambda = 0.0;
    for _ in 0..500 {
        let kx = apply_k(&x);
        let y = apply_minv(&kx);
        // Rayleigh quotient in the mass inner product: x.Kx / x.Mx, with Mx recovered as K-free form.
        let mx_dot = mass_dot(model, mob, &x);
        if mx_dot <= 0.0 {
            return 0.0;
        }
        let next = x.dot(&kx) / mx_dot;
        let norm = y.norm();
        if norm == 0.0 {
            return 0.0;
        }
        x = y / norm;
        if (next - lambda).abs() <= 1e-10 * next {
            return next;
        }
        lambda = next;
    }
    lambda
}

/// x^T M x over the free degrees of freedom.
fn mass_dot(model: &Model, mob: &Mobility, x: &DVector<f64>) -> f64 {
    let mut s = 0.0;
    for (b, body) in model.bodies.iter().enumerate() {
        let t = Vec3::new(x[6 * b], x[6 * b + 1], x[6 * b + 2]);
        let r = Vec3::new(x[6 * b + 3], x[6 * b + 4], x[6 * b + 5]);
        for d in 0..3 {
            if mob.inv_mass[b][d] > 0.0 {
                s += body.mass * t[d] * t[d];
            }
        }
        // Free rotational components only (x is zero on constrained ones after M^-1).
        s += r.dot(&(body.inertia * r));
    }
    s
}
