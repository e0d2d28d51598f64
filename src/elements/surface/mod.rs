//! Elastic surfaces (deck name "surface", channels "SF<id>.<name>"): each contact pair
//! (a node that may touch a rigid patch) is one two-point element [contact node, patch
//! anchor], the anchor being the patch's first node. The force F on the node
//! (`contact_law`) acts as -F on the anchor with the couple (p - a) x (-F) of its arm,
//! so forces and moments balance exactly. Stateless: friction is regularised by
//! velocity.
//!
//! Energy: the penetration law's integral while a node penetrates the patch; the damper
//! and friction dissipate (N - law(d)) d' - f_t . v_t, which `evaluate` returns. The
//! only state is each pair's dissipated energy (an output channel: the trapezoid of
//! that power over each step, committed once per step).
//!
//! Tangent: exact (dual numbers through the same kernel) while a pair carries force,
//! zero while it carries none (open, beside the patch, or clipped). A contact that
//! closes raises `stiffening` to infinity (its stiffness from zero), so the run
//! re-estimates the critical step within `StepPolicy::stiffening_every` steps (solver::step_policy)
//! (docs/theory.md, section 17).

pub mod contact_law;
pub mod patch;

use super::beam::dual::{Dual, Real};
use super::family::{
    Channel, EndTangent, Kinematics, Matrix12, Quantity, Tangent, axial_tangent, channel,
};
use super::kernel::{Kernel, KernelFamily};
use super::registry::FamilyKind;
use crate::model::{Curve, Model, NodeRef, PenetrationLaw, Vec3};
use contact_law::{ContactForce, ContactLaw, PairMotion, Regime, contact_force, law_energy};
use nalgebra::{SVector, Vector3};
use patch::Patch;

/// Steps over which the critical-step estimate resolves a contact's half period
/// pi / omega (omega = sqrt(k / m) of the contact spring): with DT blank the run takes
/// 0.9 of that, about 11 steps per impact. (At the stability limit a contact would be
/// crossed in about 1.5 steps, and a dropped ball bounce four times too high.)
pub const CONTACT_STEPS: f64 = 10.0;

/// One contact pair as the loop reads it.
#[derive(Debug, Clone, Copy)]
pub struct Pair {
    id: u32,
    /// [contact node, patch anchor].
    points: [usize; 2],
    patch: usize,
    law: ContactLaw,
}

/// Energy a pair has dissipated and its power, at the last committed state.
#[derive(Debug, Clone, Copy, Default)]
pub struct Dissipation {
    energy: f64,
    power: f64,
}

#[derive(Debug, Clone, Copy)]
pub struct PairOut {
    contact: ContactForce<f64>,
    /// Couple on the anchor.
    couple: Vec3,
    energy: f64,
    /// Dissipated power and energy (trapezoid over the step from the committed state).
    trial: Dissipation,
}

impl Default for PairOut {
    fn default() -> Self {
        let zeros = Vec3::zeros();
        PairOut {
            contact: ContactForce {
                regime: Regime::Open,
                gap: 0.0,
                rate: 0.0,
                elastic: 0.0,
                slope: 0.0,
                normal: 0.0,
                slip: zeros,
                friction: zeros,
                force: zeros,
            },
            couple: zeros,
            energy: 0.0,
            trial: Dissipation::default(),
        }
    }
}

const CHANNELS: [Channel; 8] = [
    channel("gap", Quantity::Length),
    channel("penetration", Quantity::Length),
    channel("penetration_rate", Quantity::Velocity),
    channel("normal_force", Quantity::Force),
    channel("friction_force", Quantity::Force),
    channel("slip_velocity", Quantity::Velocity),
    channel("energy", Quantity::Energy),
    channel("dissipated", Quantity::Energy),
];

/// The contact pairs of a model; the family's shared data are the patches.
pub type SurfaceFamily = KernelFamily<Pair>;

impl SurfaceFamily {
    pub fn new(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Self {
        let e = &model.elements;
        let patches: Vec<Patch> = e
            .surfaces
            .iter()
            .map(|s| {
                let v: Vec<Vec3> = s.patch.iter().map(|&n| model.initial_position(n)).collect();
                Patch::new(s.shape, &v, s.reversed)
            })
            .collect();
        let pairs = e
            .contacts
            .iter()
            .map(|c| {
                let s = &e.surfaces[c.surface];
                Pair {
                    id: c.id,
                    points: [point_of(c.node), point_of(s.patch[0])],
                    patch: c.surface,
                    law: ContactLaw {
                        law: s.law,
                        damping: s.damping,
                        friction: s.friction,
                        stick_velocity: s.stick_velocity,
                    },
                }
            })
            .collect();
        // No dissipation yet; reference stiffnesses zero, so a pair that carries force
        // at the first look calls for a new estimate.
        KernelFamily::of(pairs, patches)
    }
}

/// The pair's motion at `k` as plain numbers.
fn motion(k: &Kinematics, pair: &Pair, patch: &Patch) -> (PairMotion<f64>, bool) {
    let [node, anchor] = pair.points;
    let b = k.point_body[anchor] as usize;
    let turn = &k.turn[b];
    let n = patch.current_normal(turn);
    let m = PairMotion::new(
        k.pos[node],
        k.vel[node],
        k.pos[anchor],
        k.vel[anchor],
        k.omega[b],
        n,
    );
    let covered = patch.covers(&(turn.transpose() * m.r));
    (m, covered)
}

/// One pair's evaluation; returns its dissipated power.
fn evaluate_pair(
    k: &Kinematics,
    pair: &Pair,
    patch: &Patch,
    committed: &Dissipation,
    out: &mut PairOut,
) -> f64 {
    let (m, covered) = motion(k, pair, patch);
    let c = contact_force(&pair.law, k.curves, &m, covered);
    let energy = if c.regime == Regime::Open {
        0.0
    } else {
        law_energy(&pair.law.law, k.curves, -c.gap)
    };
    let power = (c.normal - c.elastic) * c.rate - c.friction.dot(&c.slip);
    *out = PairOut {
        contact: c,
        couple: -m.r.cross(&c.force),
        energy,
        trial: Dissipation {
            energy: committed.energy + 0.5 * (committed.power + power) * k.dt,
            power,
        },
    };
    power
}

/// Loads [f_node, 0, -f, -(r x f)] of a pair's force f at arm r, as a 12-vector.
fn loads_vector<R: Real>(r: &Vector3<R>, f: &Vector3<R>) -> SVector<R, 12> {
    let mut v = SVector::<R, 12>::from_element(R::zero());
    let couple = -r.cross(f);
    for d in 0..3 {
        v[d] = f[d];
        v[6 + d] = -f[d];
        v[9 + d] = couple[d];
    }
    v
}

/// Exact tangent of a pair that carries force: the kernel on duals, one column per
/// seeded direction of [x_p, theta_p, x_a, theta_a] and of their rates.
fn exact_tangent(
    law: &ContactLaw,
    curves: &[Curve],
    m: &PairMotion<f64>,
    p: &Vec3,
    a: &Vec3,
    v: [&Vec3; 3],
) -> EndTangent {
    let constant = |x: &Vec3| x.map(|c| Dual::new(c, 0.0));
    let [v_p, v_a, omega] = v;
    let mut stiffness = Matrix12::zeros();
    let mut damping = Matrix12::zeros();
    for velocity in [false, true] {
        for col in 0..12 {
            let (block, c) = (col / 3, col % 3);
            // The node's body rotation does not move the node or its velocity.
            if block == 1 {
                continue;
            }
            let (mut dp, mut da) = (constant(p), constant(a));
            let (mut dvp, mut dva, mut dw) = (constant(v_p), constant(v_a), constant(omega));
            let mut dn = constant(&m.n);
            match (velocity, block) {
                (false, 0) => dp[c].eps = 1.0,
                (false, 2) => da[c].eps = 1.0,
                (false, _) => {
                    // R -> exp(theta) R turns the normal: dn = e_c x n.
                    let turned = Vec3::ith(c, 1.0).cross(&m.n);
                    for d in 0..3 {
                        dn[d].eps = turned[d];
                    }
                }
                (true, 0) => dvp[c].eps = 1.0,
                (true, 2) => dva[c].eps = 1.0,
                (true, _) => dw[c].eps = 1.0,
            }
            let dm = PairMotion::new(dp, dvp, da, dva, dw, dn);
            let f = contact_force(law, curves, &dm, true);
            let column = -loads_vector(&dm.r, &f.force).map(|z| z.eps);
            let target = if velocity {
                &mut damping
            } else {
                &mut stiffness
            };
            target.set_column(col, &column);
        }
    }
    EndTangent { stiffness, damping }
}

/// A pair's normal stiffness and friction damping at its last evaluation (zero when it
/// carries no force), for `stiffening`.
fn measures(pair: &Pair, out: &PairOut) -> [f64; 2] {
    let c = &out.contact;
    match c.regime {
        Regime::Stick | Regime::Slip => {
            let speed = c.slip.norm().max(pair.law.stick_velocity);
            [c.slope.max(0.0), pair.law.friction * c.normal / speed]
        }
        _ => [0.0, 0.0],
    }
}

impl Kernel for Pair {
    const KIND: FamilyKind = FamilyKind::Surface;
    const CHANNELS: &'static [Channel] = &CHANNELS;
    type Shared = Vec<Patch>;
    type State = Dissipation;
    type Out = PairOut;
    /// Normal stiffness and friction damping (zero while the pair carries no force).
    type Measures = [f64; 2];

    fn id(&self) -> u32 {
        self.id
    }

    fn points(&self) -> &[usize] {
        &self.points
    }

    fn evaluate(
        &self,
        patches: &Vec<Patch>,
        k: &Kinematics,
        committed: &Dissipation,
        out: &mut PairOut,
    ) -> f64 {
        evaluate_pair(k, self, &patches[self.patch], committed, out)
    }

    fn point_loads(o: &PairOut, p: usize) -> (Vec3, Vec3) {
        if p == 0 {
            (o.contact.force, Vec3::zeros())
        } else {
            (-o.contact.force, o.couple)
        }
    }

    fn trial(o: &PairOut) -> Dissipation {
        o.trial
    }

    fn energy(o: &PairOut) -> f64 {
        o.energy
    }

    fn measures(&self, o: &PairOut) -> [f64; 2] {
        measures(self, o)
    }

    /// Any positive stiffness over a reference that is not positive is infinite growth.
    fn growth(now: f64, then: f64) -> f64 {
        if now > 0.0 {
            if then > 0.0 {
                now / then
            } else {
                f64::INFINITY
            }
        } else {
            1.0
        }
    }

    fn output(&self, o: &PairOut, out: &mut [f64]) {
        let c = &o.contact;
        let penetration = if c.regime == Regime::Open {
            0.0
        } else {
            -c.gap
        };
        out.copy_from_slice(&[
            c.gap,
            penetration,
            c.rate,
            c.normal,
            c.friction.norm(),
            c.slip.norm(),
            o.energy,
            o.trial.energy,
        ]);
    }

    fn step_tangent_into(
        &self,
        patches: &Vec<Patch>,
        k: &Kinematics,
        _: &Dissipation,
        t: &mut Tangent,
    ) {
        // Open or closed, the pair's normal spring k n n^T and damper c n n^T between
        // the node and the patch (taken at its anchor), made CONTACT_STEPS^2 (2/pi)^2
        // stiffer: a step of 2 / omega of that is the contact's half period pi / omega
        // over CONTACT_STEPS, so a contact is resolved however quickly it closes.
        let patch = &patches[self.patch];
        let [_, anchor] = self.points;
        let n = patch.current_normal(&k.turn[k.point_body[anchor] as usize]);
        let stiffness = match self.law.law {
            PenetrationLaw::Linear { stiffness } => stiffness,
            PenetrationLaw::Tabulated { curve, scale } => {
                scale.abs() * k.curves[curve].max_abs_slope()
            }
        };
        let r = 2.0 * CONTACT_STEPS / std::f64::consts::PI;
        let tangent = axial_tangent(
            0.0,
            r * r * stiffness,
            r * self.law.damping,
            1.0,
            &n,
            &Vec3::zeros(),
        );
        tangent.write_into(t);
    }

    fn tangent_into(&self, patches: &Vec<Patch>, k: &Kinematics, _: &Dissipation, t: &mut Tangent) {
        let patch = &patches[self.patch];
        let (m, covered) = motion(k, self, patch);
        let c = contact_force(&self.law, k.curves, &m, covered);
        match c.regime {
            Regime::Stick | Regime::Slip => {
                let [node, anchor] = self.points;
                let b = k.point_body[anchor] as usize;
                let v = [&k.vel[node], &k.vel[anchor], &k.omega[b]];
                exact_tangent(&self.law, k.curves, &m, &k.pos[node], &k.pos[anchor], v)
                    .write_into(t);
            }
            Regime::Open | Regime::Clipped => {
                t.stiffness.fill(0.0);
                t.damping.fill(0.0);
            }
        }
    }
}
