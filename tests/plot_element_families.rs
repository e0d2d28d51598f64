//! Every element family reaches the pictures: a chain joined by one element of each of
//! the eight families (hsm::builder::element_chain, ElementKind::All) is run by the solver
//! into a version-2 plot file, which lists each family with every element's two ends;
//! the scene draws one line per element between the right points, and each frame holds
//! the channels the solver reported (none for a family the solver does not evaluate on
//! this branch, all of them once it does).

mod plot_common;
use hsm::builder::{ElementKind, element_chain};
use hsm::output::ResultSink;
use hsm::output::plotfile::{FAMILIES, PlotEnd, PlotWriter, parse_plot_file};
use hsm::plot::outline::Outlines;
use hsm::plot::scene::{LineKind, Scene, element_edges};
use std::path::Path;

/// Forwards to a plot writer into memory (the run needs a `&mut dyn ResultSink`).
struct Capture(PlotWriter<Vec<u8>>);

impl ResultSink for Capture {
    fn begin(&mut self, m: &hsm::model::Model, s: &hsm::state::Summary) -> std::io::Result<()> {
        self.0.begin(m, s)
    }
    fn record(&mut self, s: &hsm::state::State, d: hsm::state::Due) -> std::io::Result<()> {
        self.0.record(s, d)
    }
    fn finish(
        &mut self,
        s: &hsm::state::State,
        t: &hsm::state::Termination,
    ) -> std::io::Result<()> {
        self.0.finish(s, t)
    }
}

#[test]
fn a_chain_of_every_family_draws_a_line_per_element() {
    const N: usize = 3;
    let mut model = element_chain(N, ElementKind::All);
    model.solution.end_time = 2e-3;
    // The step is given: on a branch whose solver does not evaluate these families yet,
    // the model has no element to estimate a step from.
    model.solution.dt = Some(1e-5);
    model.solution.plot_interval = 1e-3;
    let mut sink = Capture(PlotWriter::new(Vec::new()));
    hsm::solver::run::run(&model, &mut sink, &mut |_, _| {}).unwrap();
    let text = String::from_utf8(sink.0.into_inner()).unwrap();
    let plot = parse_plot_file(text.as_bytes(), Path::new("chain.hsp")).unwrap();

    let names: Vec<&str> = plot.families.iter().map(|f| f.name.as_str()).collect();
    let expected: Vec<&str> = FAMILIES.iter().map(|f| f.0).collect();
    assert_eq!(names, expected);
    let e = &model.elements;
    let model_ends: [Vec<Vec<hsm::model::NodeRef>>; 9] = [
        e.beams.iter().map(|x| x.nodes.to_vec()).collect(),
        e.coupled_springs.iter().map(|x| x.nodes.to_vec()).collect(),
        e.discs.iter().map(|x| x.nodes.to_vec()).collect(),
        e.viscoelastic_links
            .iter()
            .map(|x| x.nodes.to_vec())
            .collect(),
        e.muscles.iter().map(|x| x.nodes.to_vec()).collect(),
        e.hydrodynamics.iter().map(|x| x.nodes().to_vec()).collect(),
        // A contact pair: its node and its patch's anchor.
        e.contacts
            .iter()
            .map(|c| vec![c.node, e.surfaces[c.surface].patch[0]])
            .collect(),
        e.joints.iter().map(|x| x.nodes.to_vec()).collect(),
        e.actuators.iter().map(|x| x.nodes.to_vec()).collect(),
    ];
    let label = |n: hsm::model::NodeRef| match n {
        hsm::model::NodeRef::Primary(b) => PlotEnd::Body(model.bodies[b].id),
        hsm::model::NodeRef::Secondary(s) => PlotEnd::Node(model.secondary_nodes[s].id),
    };
    for (fam, ends) in plot.families.iter().zip(&model_ends) {
        assert_eq!(fam.elements.len(), N, "{}", fam.name);
        for (el, e) in fam.elements.iter().zip(ends) {
            assert_eq!(
                el.ends,
                e.iter().map(|&n| label(n)).collect::<Vec<_>>(),
                "{} {}",
                fam.name,
                el.id
            );
        }
        for frame in &plot.frames {
            let f = plot
                .families
                .iter()
                .position(|x| x.name == fam.name)
                .unwrap();
            assert_eq!(frame.element_values[f].len(), N * fam.channels.len());
        }
    }
    assert_eq!(plot.frames.len(), 3, "t = 0, 1 ms, 2 ms");

    // The scene: the edges of each element (a line for two points, twelve for a
    // hexahedron), between the points the ends name.
    let last = plot.frames.last().unwrap();
    let scene = Scene::of_frame(&plot, last, &Outlines::default());
    for (k, fam) in plot.families.iter().enumerate() {
        let n = scene
            .segments
            .iter()
            .filter(|s| s.kind == LineKind::Element(fam.kind))
            .count();
        let edges = element_edges(fam.elements[0].ends.len()).len();
        assert_eq!(n, N * edges, "family {k}");
    }
    let point = |end: PlotEnd| match end {
        PlotEnd::Body(id) => {
            last.bodies[plot.bodies.iter().position(|b| b.id == id).unwrap()].position
        }
        PlotEnd::Node(id) => last.nodes[plot.nodes.iter().position(|n| n.id == id).unwrap()],
    };
    let lines = scene
        .segments
        .iter()
        .filter(|s| matches!(s.kind, LineKind::Element(_)));
    let edges = plot.families.iter().flat_map(|f| {
        f.elements.iter().flat_map(|e| {
            element_edges(e.ends.len())
                .into_iter()
                .map(|(a, b)| (e.ends[a], e.ends[b]))
        })
    });
    let mut n = 0;
    for (s, (a, b)) in lines.zip(edges) {
        assert_eq!((s.a, s.b), (point(a), point(b)));
        n += 1;
    }
    // Eight two-point families and the hexahedron's twelve edges.
    assert_eq!(n, 8 * N + 12 * N);
}
