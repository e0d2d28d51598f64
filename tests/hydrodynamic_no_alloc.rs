//! The time loop allocates nothing with hydrodynamic elements: a counting global
//! allocator sees no allocation during steps of a column of vertebra-like bodies with a
//! hexahedral nucleus (four secondary nodes on each end plate) and a cylindrical column
//! (compression only, tabulated) between each pair, serial or on rayon's pool, nor in
//! `tangent_into` (the critical-step re-estimates).

use hsm::builder::ModelBuilder;
use hsm::elements::family::{KinematicsBuffers, Tangent};
use hsm::elements::hydrodynamic::{HydrodynamicFamily, initial_volume};
use hsm::model::*;
use hsm::solver::CentralDifference;

mod alloc_counter;
use alloc_counter::*;

const SPACING: f64 = 0.015;

fn column(n: usize) -> Model {
    let mut mb = ModelBuilder::new("nuclei", 1.0, Some(2e-6));
    for i in 0..=n {
        mb.body(
            Vec3::new(0.0, 0.0, SPACING * i as f64),
            0.25,
            Mat3::identity() * 2e-4,
        );
    }
    mb.model.bodies[0].fixed = [true; 6];
    mb.model.bodies[n].velocity = Vec3::new(0.05, 0.0, -0.2);
    mb.model.bodies[n].angular_velocity = Vec3::new(0.0, 2.0, 1.0);
    let curve = mb.curve(&[0.0, 0.01, 0.02], &[0.0, 1.0, 3.0], Extrapolation::Linear);
    let s = 0.01;
    for i in 0..n {
        let z = SPACING * i as f64;
        let corner = |c: usize, dz: f64| {
            let (x, y) = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)][c];
            Vec3::new(0.5 * s * x, 0.5 * s * y, z + dz)
        };
        let lower: Vec<NodeRef> = (0..4).map(|c| mb.node(i, corner(c, 0.005))).collect();
        let upper: Vec<NodeRef> = (0..4).map(|c| mb.node(i + 1, corner(c, 0.01))).collect();
        let nodes: [NodeRef; 8] =
            std::array::from_fn(|c| if c < 4 { lower[c] } else { upper[c - 4] });
        let shape = FluidShape::Hexahedron { nodes };
        let hex = Hydrodynamic {
            id: 2 * i as u32 + 1,
            shape,
            response: BulkResponse::Linear { bulk_modulus: 1e7 },
            viscosity: 10.0,
            compression_only: false,
            reference_volume: initial_volume(mb.model(), &shape),
        };
        let shape = FluidShape::Cylinder {
            nodes: [NodeRef::Primary(i), NodeRef::Primary(i + 1)],
            normals: [Vec3::z(); 2],
            area: 2e-4,
        };
        let cylinder = Hydrodynamic {
            id: 2 * i as u32 + 2,
            shape,
            response: BulkResponse::Tabulated { curve, scale: 1e8 },
            viscosity: 5.0,
            compression_only: true,
            reference_volume: initial_volume(mb.model(), &shape),
        };
        mb.elements().hydrodynamics.extend([hex, cylinder]);
    }
    mb.build()
}

#[test]
fn stepping_hydrodynamic_elements_allocates_nothing() {
    let model = column(6);
    let mut s = CentralDifference::new(&model, 2e-6);
    assert_eq!(s.families().len(), 1);
    let mut state = s.new_state();
    s.step();
    let before = mine();
    for _ in 0..2000 {
        s.step();
    }
    s.fill_state(&mut state);
    let _ = s.energies();
    let serial = mine() - before;
    assert_eq!(serial, 0, "serial steps allocated {serial} times");
    let values = &state.elements[0].values;
    assert!(values.iter().all(|v| v.is_finite()));
    // The top nucleus was squeezed: some pressure is not zero.
    assert!(values.chunks(5).any(|c| c[3] != 0.0));

    // Parallel element loops, more than one task (256 elements).
    let model = column(200);
    let mut s = CentralDifference::new(&model, 2e-6);
    s.set_parallel(true);
    let pool = two_thread_pool();
    let n = parallel_allocations(&pool, 200, 1000, || s.step());
    assert_eq!(n, 0, "parallel steps allocated {n} times");
    assert!(s.first_non_finite_body().is_none());
}

#[test]
fn tangent_into_allocates_nothing() {
    use hsm::elements::family::ElementFamily;
    let model = column(2);
    let point_of = |n: NodeRef| match n {
        NodeRef::Primary(b) => b,
        NodeRef::Secondary(i) => model.bodies.len() + i,
    };
    let mut f = HydrodynamicFamily::new(&model, &point_of);
    let mut pos: Vec<Vec3> = model.bodies.iter().map(|b| b.position).collect();
    pos.extend(model.secondary_nodes.iter().map(|n| n.position));
    let mut k = KinematicsBuffers::at_rest(&pos);
    k.curves = model.curves.clone();
    for (p, v) in k.vel.iter_mut().enumerate() {
        *v = Vec3::new(0.01 * p as f64, -0.02, 0.03);
    }
    f.evaluate(&k.view());
    let mut hex = Tangent::zeros(8);
    let mut cylinder = Tangent::zeros(2);
    let before = mine();
    for i in 0..f.len() {
        let t = if f.points(i).len() == 8 {
            &mut hex
        } else {
            &mut cylinder
        };
        f.tangent_into(i, &k.view(), t);
    }
    let n = mine() - before;
    assert_eq!(n, 0, "tangent_into allocated {n} times");
    assert!(hex.stiffness.iter().any(|&x| x != 0.0));
}
