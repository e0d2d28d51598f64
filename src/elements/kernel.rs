//! The loop every element family shares, written once: `KernelFamily<K>` stores a
//! family's elements (each a `Kernel`: what one element computes), their committed
//! internal states and their last results, and implements `ElementFamily` by running
//! the kernel over them: evaluate (on rayon's pool when asked, the damper power summed
//! in element order), commit, energy, actuator work, stiffening, outputs and tangents.
//! A family is then its kernel, its constructor and its registry entry.

use super::family::{Channel, ElementFamily, Kinematics, Tangent, for_each_element};
use super::registry::FamilyKind;
use crate::model::Vec3;

/// One element of a family: its data, and what it computes from the points' motion.
pub trait Kernel: Send + Sync + 'static {
    /// The family's row of the registry (its name and channel prefix).
    const KIND: FamilyKind;
    /// Output channels of each element, in `output` order.
    const CHANNELS: &'static [Channel];
    /// Whether the elements' own actuators work on the model (`actuator_work`).
    const ACTUATED: bool = false;
    /// Data every element of the family reads (a surface's patches); `()` for most.
    type Shared: Send + Sync;
    /// Internal state committed once per step; `()` for an element without one.
    type State: Copy + Default + Send + Sync;
    /// The result of one evaluation: loads, outputs and the trial state.
    type Out: Copy + Default + Send + Sync;
    /// The stiffnesses whose growth `stiffening` watches (`[f64; 0]` for an element
    /// whose stiffness does not change with its state).
    type Measures: Copy + Default + Send + Sync + AsRef<[f64]>;

    /// User id.
    fn id(&self) -> u32;
    /// Its points (indices of the solver's point set).
    fn points(&self) -> &[usize];
    /// Evaluates the element at `k` from its committed state into `out`; returns the
    /// power its dampers dissipate (>= 0).
    fn evaluate(
        &self,
        shared: &Self::Shared,
        k: &Kinematics,
        state: &Self::State,
        out: &mut Self::Out,
    ) -> f64;
    /// The force and couple at its p-th point from `out`.
    fn point_loads(out: &Self::Out, p: usize) -> (Vec3, Vec3);
    /// The state `commit` accepts from `out`.
    fn trial(out: &Self::Out) -> Self::State;
    /// Energy stored in the element at `out`.
    fn energy(out: &Self::Out) -> f64;
    /// Work its actuators have done so far, at `out` (read when `ACTUATED`).
    fn actuator_work(_out: &Self::Out) -> f64 {
        0.0
    }
    /// Its current `Measures`, from `out`.
    fn measures(&self, _out: &Self::Out) -> Self::Measures {
        Self::Measures::default()
    }
    /// How much one measure has grown since the reference (`family::stiffening_ratio`).
    fn growth(now: f64, then: f64) -> f64 {
        super::family::stiffening_ratio(now, then)
    }
    /// Channel values from `out`, in `CHANNELS` order.
    fn output(&self, out: &Self::Out, values: &mut [f64]);
    /// Its tangent at `k` from its committed state (`ElementFamily::tangent_into`).
    fn tangent_into(
        &self,
        shared: &Self::Shared,
        k: &Kinematics,
        state: &Self::State,
        t: &mut Tangent,
    );
    /// The tangent of the critical-step estimate (`ElementFamily::step_tangent_into`).
    fn step_tangent_into(
        &self,
        shared: &Self::Shared,
        k: &Kinematics,
        state: &Self::State,
        t: &mut Tangent,
    ) {
        self.tangent_into(shared, k, state, t)
    }
}

/// A family of elements of kernel `K`.
pub struct KernelFamily<K: Kernel> {
    elements: Vec<K>,
    shared: K::Shared,
    committed: Vec<K::State>,
    outs: Vec<K::Out>,
    /// Each element's measures when `mark_stiffness` was last called.
    reference: Vec<K::Measures>,
}

impl<K: Kernel> KernelFamily<K> {
    /// A family of `elements` that read `shared`, their states at t = 0 the defaults
    /// and their reference measures zero.
    pub fn of(elements: Vec<K>, shared: K::Shared) -> Self {
        let n = elements.len();
        KernelFamily {
            elements,
            shared,
            committed: vec![K::State::default(); n],
            outs: vec![K::Out::default(); n],
            reference: vec![K::Measures::default(); n],
        }
    }

    /// With the states at t = 0 given, one per element.
    pub fn with_states(mut self, states: Vec<K::State>) -> Self {
        assert_eq!(states.len(), self.elements.len(), "one state per element");
        self.committed = states;
        self
    }

    /// With the reference measures at t = 0 given, one per element.
    pub fn with_reference(mut self, reference: Vec<K::Measures>) -> Self {
        assert_eq!(
            reference.len(),
            self.elements.len(),
            "one reference per element"
        );
        self.reference = reference;
        self
    }

    /// The elements, in deck order.
    pub fn elements(&self) -> &[K] {
        &self.elements
    }

    /// Element i's result of the last evaluation.
    pub fn out(&self, i: usize) -> &K::Out {
        &self.outs[i]
    }
}

impl<K: Kernel> ElementFamily for KernelFamily<K> {
    fn name(&self) -> &'static str {
        K::KIND.name()
    }

    fn prefix(&self) -> &'static str {
        K::KIND.prefix()
    }

    fn len(&self) -> usize {
        self.elements.len()
    }

    fn id(&self, i: usize) -> u32 {
        self.elements[i].id()
    }

    fn points(&self, i: usize) -> &[usize] {
        self.elements[i].points()
    }

    fn evaluate(&mut self, k: &Kinematics) -> f64 {
        let (shared, committed) = (&self.shared, &self.committed);
        for_each_element(k.parallel, &self.elements, &mut self.outs, |i, e, o| {
            e.evaluate(shared, k, &committed[i], o)
        })
    }

    fn point_loads(&self, i: usize, p: usize) -> (Vec3, Vec3) {
        K::point_loads(&self.outs[i], p)
    }

    fn commit(&mut self) {
        if size_of::<K::State>() == 0 {
            return;
        }
        for (c, o) in self.committed.iter_mut().zip(&self.outs) {
            *c = K::trial(o);
        }
    }

    fn energy(&self) -> f64 {
        self.outs.iter().map(K::energy).sum()
    }

    fn stiffening(&self) -> f64 {
        let mut ratio: f64 = 1.0;
        if size_of::<K::Measures>() == 0 {
            return ratio;
        }
        for ((e, o), then) in self.elements.iter().zip(&self.outs).zip(&self.reference) {
            for (&x, &x0) in e.measures(o).as_ref().iter().zip(then.as_ref()) {
                ratio = ratio.max(K::growth(x, x0));
            }
        }
        ratio
    }

    fn mark_stiffness(&mut self) {
        if size_of::<K::Measures>() == 0 {
            return;
        }
        for ((e, o), r) in self
            .elements
            .iter()
            .zip(&self.outs)
            .zip(&mut self.reference)
        {
            *r = e.measures(o);
        }
    }

    fn actuator_work(&self) -> f64 {
        if K::ACTUATED {
            self.outs.iter().map(K::actuator_work).sum()
        } else {
            0.0
        }
    }

    fn channels(&self) -> &'static [Channel] {
        K::CHANNELS
    }

    fn output(&self, i: usize, out: &mut [f64]) {
        self.elements[i].output(&self.outs[i], out)
    }

    fn tangent_into(&self, i: usize, k: &Kinematics, t: &mut Tangent) {
        self.elements[i].tangent_into(&self.shared, k, &self.committed[i], t)
    }

    fn step_tangent_into(&self, i: usize, k: &Kinematics, t: &mut Tangent) {
        self.elements[i].step_tangent_into(&self.shared, k, &self.committed[i], t)
    }
}
