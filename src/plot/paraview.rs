//! Export of a plot file for ParaView: one VTK XML unstructured grid (`.vtu`) per
//! frame and a `.pvd` collection that indexes them by time, so a run can be animated
//! and probed in ParaView (and read by meshio, VTK, PyVista).
//!
//! Points: body centres (header order), then secondary nodes, then the points of the
//! bone outlines. Cells: a vertex per body and per node, a line per spring and per
//! two-point element (a hexahedron or polygon for the others), a line per segment of
//! an outline (VTK_LINE, which VTK and meshio both read; meshio dropped the polylines,
//! "cells that meshio cannot handle (type 4)"). Point data: `displacement` (from the
//! point's t = 0 place), `velocity` (a body's CG velocity, a node's velocity,
//! v + w x (p - c) at an outline point) and `angular_velocity` (of the point's body),
//! when the file has velocities (version 2), and `body` (the user id of the point's
//! body). Cell data: `kind` (0 body, 1 node, 2 spring, 3 outline, 10 + f for the f-th
//! element family of the header), `id` (user id; the body's for an outline), `force`
//! (spring force, element main force; 0 on other cells) and one array
//! `<prefix>.<channel>` per channel of each family (0 on cells of other kinds).
//!
//! Encodings (VTK file formats, "XML File Formats", appended data): ASCII; appended raw
//! binary (each array a UInt64 byte count then its little-endian values); or appended
//! raw binary compressed with zlib (`compressor="vtkZLibDataCompressor"`: each array
//! a UInt64 header of block count, block size, last block size and compressed block
//! sizes, then the zlib streams, blocks of 32768 bytes). The values are written
//! directly (no crate writes VTK XML's appended blocks; vtkio's writer builds the
//! whole model in memory first and has no zlib block layout of VTK's).

use super::error::PlotError;
use super::outline::Outlines;
use super::scene::{EndIndex, Scene};
use crate::model::Vec3;
use crate::output::plotfile::{PlotEnd, PlotFile, PlotFrame};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

pub const KIND_BODY: i32 = 0;
pub const KIND_NODE: i32 = 1;
pub const KIND_SPRING: i32 = 2;
pub const KIND_OUTLINE: i32 = 3;
/// Kind of the f-th element family: `KIND_FAMILY + f`.
pub const KIND_FAMILY: i32 = 10;

const VTK_VERTEX: u8 = 1;
const VTK_LINE: u8 = 3;
const VTK_POLYGON: u8 = 7;
const VTK_HEXAHEDRON: u8 = 12;

/// Uncompressed size of a zlib block (VTK's default).
pub const BLOCK: usize = 32768;

/// How the arrays of a VTU file are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Encoding {
    /// Numbers as text (large: 13 MB for 101 frames of the neck).
    Ascii,
    /// Appended raw little-endian binary.
    Binary,
    /// Appended raw binary, zlib-compressed in blocks.
    #[default]
    Compressed,
}

impl Encoding {
    pub fn parse(s: &str) -> Result<Encoding, String> {
        match s {
            "ascii" => Ok(Encoding::Ascii),
            "binary" => Ok(Encoding::Binary),
            "compressed" => Ok(Encoding::Compressed),
            _ => Err(format!("expected ascii, binary or compressed, found '{s}'")),
        }
    }
}

/// Writes `<dir>/<stem>.pvd` and `<dir>/<stem>_<frame>.vtu` for every frame; returns
/// the path of the .pvd file.
pub fn export(
    plot: &PlotFile,
    outlines: &Outlines,
    dir: &Path,
    stem: &str,
    encoding: Encoding,
) -> Result<PathBuf, PlotError> {
    std::fs::create_dir_all(dir).map_err(|e| PlotError::io(dir, e))?;
    let mut pvd = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    let digits = plot.frames.len().max(1).to_string().len().max(4);
    for (k, frame) in plot.frames.iter().enumerate() {
        let name = format!("{stem}_{k:0digits$}.vtu");
        let path = dir.join(&name);
        let grid = grid(plot, frame, outlines);
        let bytes = match encoding {
            Encoding::Ascii => ascii(&grid).into_bytes(),
            Encoding::Binary => appended(&grid, false),
            Encoding::Compressed => appended(&grid, true),
        };
        std::fs::write(&path, bytes).map_err(|e| PlotError::io(&path, e))?;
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

/// The VTU text of one frame, ASCII.
pub fn vtu(plot: &PlotFile, frame: &PlotFrame, outlines: &Outlines) -> String {
    ascii(&grid(plot, frame, outlines))
}

/// A data array of a grid.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    Float64 { components: usize, v: Vec<f64> },
    Int64(Vec<i64>),
    UInt8(Vec<u8>),
}

impl Values {
    fn vectors(v: &[Vec3]) -> Values {
        Values::Float64 {
            components: 3,
            v: v.iter().flat_map(|p| [p.x, p.y, p.z]).collect(),
        }
    }
    fn scalars(v: impl Iterator<Item = f64>) -> Values {
        Values::Float64 {
            components: 1,
            v: v.collect(),
        }
    }
    fn type_name(&self) -> &'static str {
        match self {
            Values::Float64 { .. } => "Float64",
            Values::Int64(_) => "Int64",
            Values::UInt8(_) => "UInt8",
        }
    }
    fn components(&self) -> usize {
        match self {
            Values::Float64 { components, .. } => *components,
            _ => 1,
        }
    }
    /// Little-endian bytes.
    fn bytes(&self) -> Vec<u8> {
        match self {
            Values::Float64 { v, .. } => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::Int64(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::UInt8(v) => v.clone(),
        }
    }
    /// The ASCII form (VTK's ASCII reader has no NaN or infinity: those are 0).
    fn text(&self) -> String {
        let num = |x: &f64| {
            if x.is_finite() {
                format!("{x:e}")
            } else {
                "0".into()
            }
        };
        match self {
            Values::Float64 { components, v } => v
                .chunks(*components)
                .map(|c| c.iter().map(num).collect::<Vec<_>>().join(" "))
                .collect::<Vec<_>>()
                .join("\n          "),
            Values::Int64(v) => v
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" "),
            Values::UInt8(v) => v
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" "),
        }
    }
}

/// One frame as VTK's unstructured grid: the arrays in the order written.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub time: f64,
    pub points: usize,
    pub cells: usize,
    /// (name, values) of the point data; the first named `velocity` is the vectors.
    pub point_data: Vec<(String, Values)>,
    pub cell_data: Vec<(String, Values)>,
    pub coordinates: Values,
    pub connectivity: Values,
    pub offsets: Values,
    pub types: Values,
}

/// The grid of one frame.
pub fn grid(plot: &PlotFile, frame: &PlotFrame, outlines: &Outlines) -> Grid {
    let scene = Scene::of_frame(plot, frame, outlines);
    let rest = Scene::undeformed(plot, outlines);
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
    // Outlines: the scene lists them body by body in header order; a line cell per
    // segment.
    let mut lines = scene.outlines.iter();
    for (i, b) in plot.bodies.iter().enumerate() {
        for _ in outlines.of_body(b.id) {
            let Some(line) = lines.next() else { break };
            let first = points.len();
            points.extend(line);
            owner.extend(std::iter::repeat_n(i, line.len()));
            for k in first + 1..points.len() {
                cells.push(Cell {
                    points: vec![k - 1, k],
                    vtk: VTK_LINE,
                    kind: KIND_OUTLINE,
                    id: b.id,
                    force: 0.0,
                    element: None,
                });
            }
        }
    }
    // The same points at t = 0, in the same order.
    let mut start: Vec<Vec3> = rest.bodies.clone();
    start.extend(&rest.nodes);
    start.extend(rest.outlines.iter().flatten());
    let displacement: Vec<Vec3> = points.iter().zip(&start).map(|(p, p0)| p - p0).collect();

    let mut point_data = Vec::new();
    if !frame.body_velocities.is_empty() {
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
        point_data.push(("velocity".to_string(), Values::vectors(&v)));
        let w: Vec<Vec3> = owner
            .iter()
            .map(|&b| frame.body_velocities[b].angular_velocity)
            .collect();
        point_data.push(("angular_velocity".to_string(), Values::vectors(&w)));
    }
    point_data.push(("displacement".to_string(), Values::vectors(&displacement)));
    point_data.push((
        "body".to_string(),
        Values::Int64(owner.iter().map(|&b| plot.bodies[b].id as i64).collect()),
    ));

    let mut cell_data = vec![
        (
            "kind".to_string(),
            Values::Int64(cells.iter().map(|c| c.kind as i64).collect()),
        ),
        (
            "id".to_string(),
            Values::Int64(cells.iter().map(|c| c.id as i64).collect()),
        ),
        (
            "force".to_string(),
            Values::scalars(cells.iter().map(|c| c.force)),
        ),
    ];
    for (f, fam) in plot.families.iter().enumerate() {
        for (ch, c) in fam.channels.iter().enumerate() {
            cell_data.push((
                format!("{}.{}", fam.prefix, c.name),
                Values::scalars(cells.iter().map(|cell| match cell.element {
                    Some((g, i)) if g == f => frame.element(fam, f, i)[ch],
                    _ => 0.0,
                })),
            ));
        }
    }
    let mut end = 0i64;
    Grid {
        time: frame.time,
        points: points.len(),
        cells: cells.len(),
        point_data,
        cell_data,
        coordinates: Values::vectors(&points),
        connectivity: Values::Int64(
            cells
                .iter()
                .flat_map(|c| c.points.iter().map(|&p| p as i64))
                .collect(),
        ),
        offsets: Values::Int64(
            cells
                .iter()
                .map(|c| {
                    end += c.points.len() as i64;
                    end
                })
                .collect(),
        ),
        types: Values::UInt8(cells.iter().map(|c| c.vtk).collect()),
    }
}

/// The arrays of a grid in file order, each with where it goes: (section, name,
/// values); sections 0 point data, 1 cell data, 2 points, 3 cells.
fn arrays(g: &Grid) -> Vec<(usize, &str, &Values)> {
    let mut out: Vec<(usize, &str, &Values)> = Vec::new();
    out.extend(g.point_data.iter().map(|(n, v)| (0, n.as_str(), v)));
    out.extend(g.cell_data.iter().map(|(n, v)| (1, n.as_str(), v)));
    out.push((2, "points", &g.coordinates));
    out.push((3, "connectivity", &g.connectivity));
    out.push((3, "offsets", &g.offsets));
    out.push((3, "types", &g.types));
    out
}

/// The XML of a grid; `array(values)` gives each DataArray's attributes after its
/// name and type, and its content.
fn xml(g: &Grid, compressed: bool, mut array: impl FnMut(&Values) -> (String, String)) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(
        s,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"{}>",
        if compressed {
            " compressor=\"vtkZLibDataCompressor\""
        } else {
            ""
        }
    );
    let _ = writeln!(s, "  <UnstructuredGrid>");
    let _ = writeln!(s, "    <FieldData>");
    let _ = writeln!(
        s,
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{:e}</DataArray>",
        g.time
    );
    let _ = writeln!(s, "    </FieldData>");
    let _ = writeln!(
        s,
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        g.points, g.cells
    );
    let sections = [
        (
            if g.point_data.iter().any(|(n, _)| n == "velocity") {
                "PointData Vectors=\"velocity\""
            } else {
                "PointData"
            },
            "PointData",
        ),
        ("CellData Scalars=\"force\"", "CellData"),
        ("Points", "Points"),
        ("Cells", "Cells"),
    ];
    let all = arrays(g);
    for (k, (open, close)) in sections.iter().enumerate() {
        let _ = writeln!(s, "      <{open}>");
        for (_, name, v) in all.iter().filter(|a| a.0 == k) {
            let comps = if v.components() > 1 {
                format!(" NumberOfComponents=\"{}\"", v.components())
            } else {
                String::new()
            };
            let (attrs, content) = array(v);
            let _ = write!(
                s,
                "        <DataArray type=\"{}\" Name=\"{name}\"{comps} {attrs}",
                v.type_name()
            );
            if content.is_empty() {
                let _ = writeln!(s, "/>");
            } else {
                let _ = writeln!(s, ">\n          {content}\n        </DataArray>");
            }
        }
        let _ = writeln!(s, "      </{close}>");
    }
    let _ = writeln!(s, "    </Piece>");
    let _ = writeln!(s, "  </UnstructuredGrid>");
    s
}

/// The ASCII VTU text of a grid.
pub fn ascii(g: &Grid) -> String {
    let mut s = xml(g, false, |v| ("format=\"ascii\"".into(), v.text()));
    s.push_str("</VTKFile>\n");
    s
}

/// The VTU of a grid with its arrays appended as raw binary, zlib-compressed in
/// blocks when `compress`.
pub fn appended(g: &Grid, compress: bool) -> Vec<u8> {
    let mut data: Vec<u8> = Vec::new();
    let s = xml(g, compress, |v| {
        let offset = data.len();
        let raw = v.bytes();
        if compress {
            let blocks: Vec<&[u8]> = if raw.is_empty() {
                vec![]
            } else {
                raw.chunks(BLOCK).collect()
            };
            let zipped: Vec<Vec<u8>> = blocks.iter().map(|b| zlib(b)).collect();
            let last = blocks.last().map_or(0, |b| b.len());
            let header = [blocks.len(), BLOCK, last]
                .into_iter()
                .chain(zipped.iter().map(|z| z.len()));
            for h in header {
                data.extend((h as u64).to_le_bytes());
            }
            for z in &zipped {
                data.extend(z);
            }
        } else {
            data.extend((raw.len() as u64).to_le_bytes());
            data.extend(&raw);
        }
        (
            format!("format=\"appended\" offset=\"{offset}\""),
            String::new(),
        )
    });
    let mut out = s.into_bytes();
    out.extend(b"  <AppendedData encoding=\"raw\">\n   _");
    out.extend(&data);
    out.extend(b"\n  </AppendedData>\n</VTKFile>\n");
    out
}

fn zlib(bytes: &[u8]) -> Vec<u8> {
    let mut e = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    // Writing to a Vec cannot fail.
    let _ = e.write_all(bytes);
    e.finish().unwrap_or_default()
}
