//! Export of a plot file for ParaView: one VTK XML unstructured grid (`.vtu`, ASCII)
//! per frame and a `.pvd` collection that indexes them by time, so a run can be
//! animated and probed in ParaView.
//!
//! Points: body centres (header order), then secondary nodes, then the points of the
//! bone outlines. Cells: a vertex per body and per node, a line per spring and per
//! element, a polyline per outline. Point data: `velocity` (a body's CG velocity, a
//! node's velocity, v + w x (p - c) at an outline point) and `angular_velocity` (of
//! the point's body), when the file has velocities (version 2), and `body` (the user id
//! of the point's body). Cell data: `kind` (0 body, 1 node, 2 spring, 3 outline, 10 + f
//! for the f-th element family of the header), `id` (user id; the body's for an
//! outline), `force` (spring force, element main force; 0 on other cells) and one array
//! `<prefix>.<channel>` per channel of each family (0 on cells of other kinds).

use super::error::PlotError;
use super::outline::Outlines;
use super::scene::{EndIndex, Scene};
use crate::model::Vec3;
use crate::output::plotfile::{PlotEnd, PlotFile, PlotFrame};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub const KIND_BODY: i32 = 0;
pub const KIND_NODE: i32 = 1;
pub const KIND_SPRING: i32 = 2;
pub const KIND_OUTLINE: i32 = 3;
/// Kind of the f-th element family: `KIND_FAMILY + f`.
pub const KIND_FAMILY: i32 = 10;

const VTK_VERTEX: u8 = 1;
const VTK_LINE: u8 = 3;
const VTK_POLY_LINE: u8 = 4;
const VTK_POLYGON: u8 = 7;
const VTK_HEXAHEDRON: u8 = 12;

/// Writes `<dir>/<stem>.pvd` and `<dir>/<stem>_<frame>.vtu` for every frame; returns
/// the path of the .pvd file.
pub fn export(
    plot: &PlotFile,
    outlines: &Outlines,
    dir: &Path,
    stem: &str,
) -> Result<PathBuf, PlotError> {
    std::fs::create_dir_all(dir).map_err(|e| PlotError::io(dir, e))?;
    let mut pvd = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    let digits = plot.frames.len().max(1).to_string().len().max(4);
    for (k, frame) in plot.frames.iter().enumerate() {
        let name = format!("{stem}_{k:0digits$}.vtu");
        let path = dir.join(&name);
        std::fs::write(&path, vtu(plot, frame, outlines)).map_err(|e| PlotError::io(&path, e))?;
        let _ = writeln!(
            pvd,
            "    <DataSet timestep=\"{:e}\" group=\"\" part=\"0\" file=\"{name}\"/>",
            frame.time
        );
    }
    pvd.push_str("  </Collection>\n</VTKFile>\n");
    let path = dir.join(format!("{stem}.pvd"));
    std::fs::write(&path, pvd).map_err(|e| PlotError::io(&path, e))?;
    Ok(path)
}

struct Cell {
    points: Vec<usize>,
    vtk: u8,
    kind: i32,
    id: u32,
    force: f64,
    /// (family, element) for element cells.
    element: Option<(usize, usize)>,
}

/// The VTU text of one frame.
pub fn vtu(plot: &PlotFile, frame: &PlotFrame, outlines: &Outlines) -> String {
    let scene = Scene::of_frame(plot, frame, outlines);
    let nb = plot.bodies.len();
    let index = EndIndex::of(plot);
    let point_of = |e: PlotEnd| match e {
        PlotEnd::Body(id) => index.body(id),
        PlotEnd::Node(id) => nb + index.node(id),
    };

    // Points and the body each belongs to.
    let mut points: Vec<Vec3> = scene.bodies.clone();
    points.extend(&scene.nodes);
    let mut owner: Vec<usize> = (0..nb).collect();
    owner.extend(plot.nodes.iter().map(|n| index.body(n.body)));
    let mut cells = Vec::new();
    for (i, b) in plot.bodies.iter().enumerate() {
        cells.push(Cell {
            points: vec![i],
            vtk: VTK_VERTEX,
            kind: KIND_BODY,
            id: b.id,
            force: 0.0,
            element: None,
        });
    }
    for (i, n) in plot.nodes.iter().enumerate() {
        cells.push(Cell {
            points: vec![nb + i],
            vtk: VTK_VERTEX,
            kind: KIND_NODE,
            id: n.id,
            force: 0.0,
            element: None,
        });
    }
    for (i, s) in plot.springs.iter().enumerate() {
        cells.push(Cell {
            points: vec![point_of(s.ends[0]), point_of(s.ends[1])],
            vtk: VTK_LINE,
            kind: KIND_SPRING,
            id: s.id,
            force: frame.spring_forces[i],
            element: None,
        });
    }
    for (f, fam) in plot.families.iter().enumerate() {
        let main = fam.main_force();
        for (i, e) in fam.elements.iter().enumerate() {
            cells.push(Cell {
                points: e.ends.iter().map(|&p| point_of(p)).collect(),
                vtk: match e.ends.len() {
                    2 => VTK_LINE,
                    // The hexahedron's point order is VTK's.
                    8 => VTK_HEXAHEDRON,
                    _ => VTK_POLYGON,
                },
                kind: KIND_FAMILY + f as i32,
                id: e.id,
                force: main.map_or(0.0, |c| frame.element(fam, f, i)[c]),
                element: Some((f, i)),
            });
        }
    }
    // Outlines: the scene lists them body by body in header order.
    let mut lines = scene.outlines.iter();
    for (i, b) in plot.bodies.iter().enumerate() {
        for _ in outlines.of_body(b.id) {
            let Some(line) = lines.next() else { break };
            let first = points.len();
            points.extend(line);
            owner.extend(std::iter::repeat_n(i, line.len()));
            cells.push(Cell {
                points: (first..points.len()).collect(),
                vtk: VTK_POLY_LINE,
                kind: KIND_OUTLINE,
                id: b.id,
                force: 0.0,
                element: None,
            });
        }
    }

    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(
        s,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">"
    );
    let _ = writeln!(s, "  <UnstructuredGrid>");
    let _ = writeln!(s, "    <FieldData>");
    let _ = writeln!(
        s,
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{:e}</DataArray>",
        frame.time
    );
    let _ = writeln!(s, "    </FieldData>");
    let _ = writeln!(
        s,
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        points.len(),
        cells.len()
    );

    // Point data.
    let has_velocity = !frame.body_velocities.is_empty();
    let _ = writeln!(
        s,
        "      <PointData{}>",
        if has_velocity {
            " Vectors=\"velocity\""
        } else {
            ""
        }
    );
    if has_velocity {
        let mut v = Vec::with_capacity(points.len());
        for (k, p) in points.iter().enumerate() {
            let b = owner[k];
            let bv = &frame.body_velocities[b];
            v.push(if k < nb {
                bv.velocity
            } else if k < nb + plot.nodes.len() {
                frame.node_velocities[k - nb]
            } else {
                bv.velocity + bv.angular_velocity.cross(&(p - frame.bodies[b].position))
            });
        }
        vectors(&mut s, "velocity", &v);
        let w: Vec<Vec3> = owner
            .iter()
            .map(|&b| frame.body_velocities[b].angular_velocity)
            .collect();
        vectors(&mut s, "angular_velocity", &w);
    }
    integers(
        &mut s,
        "body",
        owner.iter().map(|&b| plot.bodies[b].id as i64),
    );
    let _ = writeln!(s, "      </PointData>");

    // Cell data.
    let _ = writeln!(s, "      <CellData Scalars=\"force\">");
    integers(&mut s, "kind", cells.iter().map(|c| c.kind as i64));
    integers(&mut s, "id", cells.iter().map(|c| c.id as i64));
    floats(&mut s, "force", cells.iter().map(|c| c.force));
    for (f, fam) in plot.families.iter().enumerate() {
        for (ch, c) in fam.channels.iter().enumerate() {
            let name = format!("{}.{}", fam.prefix, c.name);
            floats(
                &mut s,
                &name,
                cells.iter().map(|cell| match cell.element {
                    Some((g, i)) if g == f => frame.element(fam, f, i)[ch],
                    _ => 0.0,
                }),
            );
        }
    }
    let _ = writeln!(s, "      </CellData>");

    let _ = writeln!(s, "      <Points>");
    vectors(&mut s, "points", &points);
    let _ = writeln!(s, "      </Points>");
    let _ = writeln!(s, "      <Cells>");
    integers(
        &mut s,
        "connectivity",
        cells
            .iter()
            .flat_map(|c| c.points.iter().map(|&p| p as i64)),
    );
    let mut end = 0i64;
    integers(
        &mut s,
        "offsets",
        cells.iter().map(|c| {
            end += c.points.len() as i64;
            end
        }),
    );
    let _ = writeln!(
        s,
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">"
    );
    let _ = writeln!(
        s,
        "          {}",
        cells
            .iter()
            .map(|c| c.vtk.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    );
    let _ = writeln!(s, "        </DataArray>");
    let _ = writeln!(s, "      </Cells>");
    let _ = writeln!(s, "    </Piece>");
    let _ = writeln!(s, "  </UnstructuredGrid>");
    let _ = writeln!(s, "</VTKFile>");
    s
}

/// A number as VTK's ASCII reader takes it (it has no NaN or infinity: those are 0).
fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:e}")
    } else {
        "0".into()
    }
}

fn vectors(s: &mut String, name: &str, v: &[Vec3]) {
    let _ = writeln!(
        s,
        "        <DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"3\" format=\"ascii\">"
    );
    for p in v {
        let _ = writeln!(s, "          {} {} {}", num(p.x), num(p.y), num(p.z));
    }
    let _ = writeln!(s, "        </DataArray>");
}

fn floats(s: &mut String, name: &str, v: impl Iterator<Item = f64>) {
    let _ = writeln!(
        s,
        "        <DataArray type=\"Float64\" Name=\"{name}\" format=\"ascii\">"
    );
    let _ = writeln!(s, "          {}", v.map(num).collect::<Vec<_>>().join(" "));
    let _ = writeln!(s, "        </DataArray>");
}

fn integers(s: &mut String, name: &str, v: impl Iterator<Item = i64>) {
    let _ = writeln!(
        s,
        "        <DataArray type=\"Int64\" Name=\"{name}\" format=\"ascii\">"
    );
    let _ = writeln!(
        s,
        "          {}",
        v.map(|x| x.to_string()).collect::<Vec<_>>().join(" ")
    );
    let _ = writeln!(s, "        </DataArray>");
}
