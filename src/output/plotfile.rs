//! The plot file `<deck_stem>.hsp` for `hsm-plot`: a versioned, line-oriented text
//! format, documented completely in docs/plot-file.md, and its reader.
//!
//! Numbers are written with `{:e}` (shortest round-trip exponent form), so a value
//! read back with [`read_plot_file`] equals the value written, bit for bit.

use super::ResultSink;
use super::check_state;
use crate::model::{Model, NodeRef, PlotRequest, Units, Vec3};
use crate::state::{Due, State, Summary, Termination};
use nalgebra::Quaternion;
use std::fs::File;
use std::io::{self, BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

/// First word of the file.
pub const FORMAT_NAME: &str = "hsm-plot-file";
/// The version this writer writes and this reader reads.
pub const FORMAT_VERSION: u32 = 1;

/// Header view of one body: user id and centre of gravity at t = 0
/// (the initial orientation is the identity by definition).
#[derive(Debug, Clone, PartialEq)]
pub struct PlotBody {
    pub id: u32,
    pub position: Vec3,
}

/// Header view of one secondary node: user id, user id of its body, position at t = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotNode {
    pub id: u32,
    pub body: u32,
    pub position: Vec3,
}

/// A spring end: a body's centre of gravity (`B<id>`) or a secondary node (`N<id>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotEnd {
    Body(u32),
    Node(u32),
}

#[derive(Debug, Clone, PartialEq)]
pub struct PlotSpring {
    pub id: u32,
    pub ends: [PlotEnd; 2],
}

/// Pose of one body in a frame: CG position and rotation from t = 0
/// (as written: not re-normalised, so it compares exactly with what was written).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPose {
    pub position: Vec3,
    pub rotation: Quaternion<f64>,
}

/// One frame: the model at one instant with `due.plot` set.
/// The vectors are in header order (`PlotFile::bodies`, `nodes`, `springs`).
#[derive(Debug, Clone, PartialEq)]
pub struct PlotFrame {
    pub step: u64,
    pub time: f64,
    pub bodies: Vec<BodyPose>,
    pub nodes: Vec<Vec3>,
    pub spring_forces: Vec<f64>,
}

/// A whole plot file as read back.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotFile {
    pub version: u32,
    pub title: String,
    pub source: String,
    pub units: Units,
    pub bodies: Vec<PlotBody>,
    pub nodes: Vec<PlotNode>,
    pub springs: Vec<PlotSpring>,
    pub plots: Vec<PlotRequest>,
    pub frames: Vec<PlotFrame>,
    /// `None` when the file has no `end` record (the run was killed before `finish`).
    pub termination: Option<Termination>,
}

#[derive(Debug, thiserror::Error)]
pub enum PlotFileError {
    #[error("{}: {source}", file.display())]
    Io { file: PathBuf, source: io::Error },
    #[error("{}:{line}: {message}", file.display())]
    Format {
        file: PathBuf,
        line: usize,
        message: String,
    },
}

impl PlotFileError {
    /// Line of a format error (1-based), None for an I/O error.
    pub fn line(&self) -> Option<usize> {
        match self {
            PlotFileError::Io { .. } => None,
            PlotFileError::Format { line, .. } => Some(*line),
        }
    }
}

// ---------------------------------------------------------------- writer

/// Writes the plot file as the run goes.
pub struct PlotWriter<W: Write = BufWriter<File>> {
    out: W,
    /// Body, node and spring counts of the model, set by `begin`.
    counts: Option<(usize, usize, usize)>,
    ids: Ids,
}

#[derive(Default)]
struct Ids {
    bodies: Vec<u32>,
    nodes: Vec<u32>,
    springs: Vec<u32>,
}

impl PlotWriter<BufWriter<File>> {
    pub fn create(path: &Path) -> io::Result<Self> {
        let f = File::create(path)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display())))?;
        Ok(PlotWriter::new(BufWriter::new(f)))
    }
}

/// Free text goes to the end of its line: line breaks become spaces.
fn text(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

fn end_label(model: &Model, node: NodeRef) -> String {
    match node {
        NodeRef::Primary(b) => format!("B{}", model.bodies[b].id),
        NodeRef::Secondary(n) => format!("N{}", model.secondary_nodes[n].id),
    }
}

impl<W: Write> PlotWriter<W> {
    pub fn new(out: W) -> Self {
        PlotWriter {
            out,
            counts: None,
            ids: Ids::default(),
        }
    }

    pub fn into_inner(self) -> W {
        self.out
    }
}

impl<W: Write> ResultSink for PlotWriter<W> {
    fn begin(&mut self, model: &Model, _summary: &Summary) -> io::Result<()> {
        let w = &mut self.out;
        writeln!(w, "{FORMAT_NAME} {FORMAT_VERSION}")?;
        writeln!(w, "title {}", text(&model.title))?;
        writeln!(w, "source {}", text(&model.source))?;
        writeln!(w, "unit length {}", text(&model.units.length))?;
        writeln!(w, "unit mass {}", text(&model.units.mass))?;
        writeln!(w, "unit time {}", text(&model.units.time))?;
        writeln!(w, "unit force {}", text(&model.units.force))?;
        writeln!(w, "bodies {}", model.bodies.len())?;
        for b in &model.bodies {
            let p = b.position;
            writeln!(w, "body {} {:e} {:e} {:e}", b.id, p.x, p.y, p.z)?;
        }
        writeln!(w, "nodes {}", model.secondary_nodes.len())?;
        for n in &model.secondary_nodes {
            let p = n.position;
            let body = model.bodies[n.body].id;
            writeln!(w, "node {} {body} {:e} {:e} {:e}", n.id, p.x, p.y, p.z)?;
        }
        writeln!(w, "springs {}", model.springs.len())?;
        for s in &model.springs {
            let a = end_label(model, s.nodes[0]);
            let b = end_label(model, s.nodes[1]);
            writeln!(w, "spring {} {a} {b}", s.id)?;
        }
        writeln!(w, "plots {}", model.plots.len())?;
        for p in &model.plots {
            let channel: String = p
                .channel
                .chars()
                .map(|c| if c.is_whitespace() { '_' } else { c })
                .collect();
            let channel = if channel.is_empty() {
                "_".to_string()
            } else {
                channel
            };
            writeln!(w, "plot {channel} {}", text(&p.title))?;
        }
        writeln!(w, "end-header")?;
        self.counts = Some((
            model.bodies.len(),
            model.secondary_nodes.len(),
            model.springs.len(),
        ));
        self.ids = Ids {
            bodies: model.bodies.iter().map(|b| b.id).collect(),
            nodes: model.secondary_nodes.iter().map(|n| n.id).collect(),
            springs: model.springs.iter().map(|s| s.id).collect(),
        };
        Ok(())
    }

    fn record(&mut self, state: &State, due: Due) -> io::Result<()> {
        if !due.plot {
            return Ok(());
        }
        let (nb, nn, ns) = self.counts.ok_or_else(super::not_begun)?;
        check_state(state, nb, nn, ns)?;
        let w = &mut self.out;
        writeln!(w, "frame {} {:e}", state.step, state.time)?;
        for (b, id) in state.bodies.iter().zip(&self.ids.bodies) {
            let p = b.position;
            let q = b.rotation.quaternion();
            writeln!(
                w,
                "b {id} {:e} {:e} {:e} {:e} {:e} {:e} {:e}",
                p.x, p.y, p.z, q.w, q.i, q.j, q.k
            )?;
        }
        for (n, id) in state.nodes.iter().zip(&self.ids.nodes) {
            let p = n.position;
            writeln!(w, "n {id} {:e} {:e} {:e}", p.x, p.y, p.z)?;
        }
        for (s, id) in state.springs.iter().zip(&self.ids.springs) {
            writeln!(w, "s {id} {:e}", s.force)?;
        }
        writeln!(w, "end-frame")
    }

    fn finish(&mut self, _state: &State, termination: &Termination) -> io::Result<()> {
        if self.counts.is_some() {
            match termination {
                Termination::Normal => writeln!(self.out, "end normal")?,
                Termination::Failed(m) => writeln!(self.out, "end failed {}", text(m))?,
            }
        }
        self.out.flush()
    }
}

// ---------------------------------------------------------------- reader

/// Reads a plot file written by [`PlotWriter`].
pub fn read_plot_file(path: &Path) -> Result<PlotFile, PlotFileError> {
    let f = File::open(path).map_err(|source| PlotFileError::Io {
        file: path.to_path_buf(),
        source,
    })?;
    parse_plot_file(BufReader::new(f), path)
}

/// Reads a plot file from any buffered reader; `file` names it in errors.
pub fn parse_plot_file<R: BufRead>(reader: R, file: &Path) -> Result<PlotFile, PlotFileError> {
    let mut p = Parser {
        r: reader,
        file: file.to_path_buf(),
        line: 0,
    };
    p.file_body()
}

struct Parser<R> {
    r: R,
    file: PathBuf,
    /// Number of the line last read (1-based); at end of file, last line + 1.
    line: usize,
}

fn split_keyword(line: &str) -> (&str, &str) {
    line.split_once(' ').unwrap_or((line, ""))
}

impl<R: BufRead> Parser<R> {
    fn err(&self, message: impl Into<String>) -> PlotFileError {
        PlotFileError::Format {
            file: self.file.clone(),
            line: self.line,
            message: message.into(),
        }
    }

    /// The next line without its line ending, or None at end of file.
    fn next(&mut self) -> Result<Option<String>, PlotFileError> {
        let mut s = String::new();
        self.line += 1;
        match self.r.read_line(&mut s) {
            Ok(0) => Ok(None),
            Ok(_) => {
                if s.ends_with('\n') {
                    s.pop();
                    if s.ends_with('\r') {
                        s.pop();
                    }
                }
                Ok(Some(s))
            }
            Err(e) if e.kind() == io::ErrorKind::InvalidData => {
                Err(self.err("line is not valid UTF-8"))
            }
            Err(source) => Err(PlotFileError::Io {
                file: self.file.clone(),
                source,
            }),
        }
    }

    /// The next line, which must be a `keyword` record; returns the rest of the line.
    fn expect(&mut self, keyword: &str, what: &str) -> Result<String, PlotFileError> {
        match self.next()? {
            None => Err(self.err(format!("expected {what}, found end of file"))),
            Some(line) => {
                let (k, rest) = split_keyword(&line);
                if k != keyword {
                    return Err(self.err(format!("expected {what}, found '{}'", shorten(&line))));
                }
                Ok(rest.to_string())
            }
        }
    }

    /// Splits `rest` into exactly `names.len()` fields.
    fn fields<'a>(
        &self,
        rest: &'a str,
        keyword: &str,
        names: &[&str],
    ) -> Result<Vec<&'a str>, PlotFileError> {
        let f: Vec<&str> = rest.split_ascii_whitespace().collect();
        if f.len() != names.len() {
            return Err(self.err(format!(
                "expected {} fields after '{keyword}' ({}), found {}",
                names.len(),
                names.join(" "),
                f.len()
            )));
        }
        Ok(f)
    }

    fn number(&self, s: &str, what: &str) -> Result<f64, PlotFileError> {
        s.parse::<f64>().map_err(|_| {
            self.err(format!(
                "expected a number for {what}, found '{}'",
                shorten(s)
            ))
        })
    }

    fn integer<T: std::str::FromStr>(&self, s: &str, what: &str) -> Result<T, PlotFileError> {
        s.parse::<T>().map_err(|_| {
            self.err(format!(
                "expected a non-negative integer for {what}, found '{}'",
                shorten(s)
            ))
        })
    }

    fn vec3(&self, f: &[&str], what: &str) -> Result<Vec3, PlotFileError> {
        Ok(Vec3::new(
            self.number(f[0], &format!("{what} x"))?,
            self.number(f[1], &format!("{what} y"))?,
            self.number(f[2], &format!("{what} z"))?,
        ))
    }

    fn count(&mut self, keyword: &str) -> Result<usize, PlotFileError> {
        let rest = self.expect(keyword, &format!("'{keyword} <count>'"))?;
        let f = self.fields(&rest, keyword, &["count"])?;
        self.integer(f[0], &format!("the number of {keyword}"))
    }

    fn file_body(&mut self) -> Result<PlotFile, PlotFileError> {
        let first = self.next()?;
        let version = match first.as_deref().map(split_keyword) {
            Some((FORMAT_NAME, v)) => {
                let v: u32 = self.integer(v.trim(), "the format version")?;
                if v != FORMAT_VERSION {
                    return Err(self.err(format!(
                        "unsupported format version {v}: this reader reads version {FORMAT_VERSION}"
                    )));
                }
                v
            }
            _ => {
                return Err(self.err(format!(
                    "expected '{FORMAT_NAME} {FORMAT_VERSION}' (is this an hsm plot file?)"
                )));
            }
        };
        let title = self.expect("title", "'title <text>'")?;
        let source = self.expect("source", "'source <text>'")?;
        let mut labels = Vec::with_capacity(4);
        for dim in ["length", "mass", "time", "force"] {
            let rest = self.expect("unit", &format!("'unit {dim} <label>'"))?;
            let (d, label) = rest.split_once(' ').unwrap_or((&rest, ""));
            if d != dim {
                return Err(self.err(format!(
                    "expected 'unit {dim} <label>', found 'unit {}'",
                    shorten(&rest)
                )));
            }
            labels.push(label.to_string());
        }
        let units = Units {
            length: labels[0].clone(),
            mass: labels[1].clone(),
            time: labels[2].clone(),
            force: labels[3].clone(),
        };

        let n = self.count("bodies")?;
        let mut bodies = Vec::with_capacity(n.min(1 << 16));
        for k in 0..n {
            let rest = self.expect(
                "body",
                &format!("'body <id> <x> <y> <z>' ({} of {n})", k + 1),
            )?;
            let f = self.fields(&rest, "body", &["id", "x", "y", "z"])?;
            let id = self.integer(f[0], "the body id")?;
            let position = self.vec3(&f[1..], &format!("body {id}"))?;
            bodies.push(PlotBody { id, position });
        }

        let n = self.count("nodes")?;
        let mut nodes = Vec::with_capacity(n.min(1 << 16));
        for k in 0..n {
            let rest = self.expect(
                "node",
                &format!("'node <id> <body> <x> <y> <z>' ({} of {n})", k + 1),
            )?;
            let f = self.fields(&rest, "node", &["id", "body", "x", "y", "z"])?;
            let id = self.integer(f[0], "the node id")?;
            let body: u32 = self.integer(f[1], &format!("the body of node {id}"))?;
            if !bodies.iter().any(|b| b.id == body) {
                return Err(self.err(format!(
                    "node {id} is on body {body}, which the header does not list"
                )));
            }
            let position = self.vec3(&f[2..], &format!("node {id}"))?;
            nodes.push(PlotNode { id, body, position });
        }

        let n = self.count("springs")?;
        let mut springs = Vec::with_capacity(n.min(1 << 16));
        for k in 0..n {
            let rest = self.expect(
                "spring",
                &format!("'spring <id> <end> <end>' ({} of {n})", k + 1),
            )?;
            let f = self.fields(&rest, "spring", &["id", "end", "end"])?;
            let id = self.integer(f[0], "the spring id")?;
            let mut ends = [PlotEnd::Body(0); 2];
            for (e, s) in ends.iter_mut().zip(&f[1..]) {
                *e = self.end(s, id, &bodies, &nodes)?;
            }
            springs.push(PlotSpring { id, ends });
        }

        let n = self.count("plots")?;
        let mut plots = Vec::with_capacity(n.min(1 << 16));
        for k in 0..n {
            let rest = self.expect(
                "plot",
                &format!("'plot <channel> <title>' ({} of {n})", k + 1),
            )?;
            let (channel, title) = rest.split_once(' ').unwrap_or((&rest, ""));
            plots.push(PlotRequest {
                channel: channel.to_string(),
                title: title.to_string(),
            });
        }
        self.expect("end-header", "'end-header'")?;

        let mut frames = Vec::new();
        let termination = loop {
            let Some(line) = self.next()? else { break None };
            let (k, rest) = split_keyword(&line);
            match k {
                "frame" => {
                    let start = self.line;
                    let f = self.fields(rest, "frame", &["step", "time"])?;
                    let step = self.integer(f[0], "the frame's step")?;
                    let time = self.number(f[1], "the frame's time")?;
                    frames.push(self.frame(start, step, time, &bodies, &nodes, &springs)?);
                }
                "end" => {
                    let (kind, message) = rest.split_once(' ').unwrap_or((rest, ""));
                    let t = match kind {
                        "normal" => Termination::Normal,
                        "failed" => Termination::Failed(message.to_string()),
                        _ => {
                            return Err(self.err(format!(
                                "expected 'end normal' or 'end failed <message>', found 'end {}'",
                                shorten(rest)
                            )));
                        }
                    };
                    if let Some(extra) = self.next()? {
                        return Err(self.err(format!(
                            "expected end of file after the 'end' record, found '{}'",
                            shorten(&extra)
                        )));
                    }
                    break Some(t);
                }
                _ => {
                    return Err(self.err(format!(
                        "expected 'frame <step> <time>' or 'end ...', found '{}'",
                        shorten(&line)
                    )));
                }
            }
        };
        Ok(PlotFile {
            version,
            title,
            source,
            units,
            bodies,
            nodes,
            springs,
            plots,
            frames,
            termination,
        })
    }

    fn end(
        &self,
        s: &str,
        spring: u32,
        bodies: &[PlotBody],
        nodes: &[PlotNode],
    ) -> Result<PlotEnd, PlotFileError> {
        let bad = || {
            self.err(format!(
                "expected a spring end 'B<body id>' or 'N<node id>' for spring {spring}, found '{}'",
                shorten(s)
            ))
        };
        let (kind, id) = s.split_at_checked(1).ok_or_else(bad)?;
        let id: u32 = id.parse().map_err(|_| bad())?;
        match kind {
            "B" if bodies.iter().any(|b| b.id == id) => Ok(PlotEnd::Body(id)),
            "N" if nodes.iter().any(|n| n.id == id) => Ok(PlotEnd::Node(id)),
            "B" | "N" => Err(self.err(format!(
                "spring {spring} names {s}, which the header does not list"
            ))),
            _ => Err(bad()),
        }
    }

    fn frame(
        &mut self,
        start: usize,
        step: u64,
        time: f64,
        bodies: &[PlotBody],
        nodes: &[PlotNode],
        springs: &[PlotSpring],
    ) -> Result<PlotFrame, PlotFileError> {
        let ctx = |what: String| format!("{what} in the frame that starts at line {start}");
        let mut frame = PlotFrame {
            step,
            time,
            bodies: Vec::with_capacity(bodies.len()),
            nodes: Vec::with_capacity(nodes.len()),
            spring_forces: Vec::with_capacity(springs.len()),
        };
        for b in bodies {
            let rest = self.expect(
                "b",
                &ctx(format!("'b {} <x> <y> <z> <qw> <qx> <qy> <qz>'", b.id)),
            )?;
            let f = self.fields(&rest, "b", &["id", "x", "y", "z", "qw", "qx", "qy", "qz"])?;
            self.check_id(f[0], b.id, "body")?;
            let what = format!("body {}", b.id);
            let position = self.vec3(&f[1..4], &what)?;
            let w = self.number(f[4], &format!("{what} qw"))?;
            let x = self.number(f[5], &format!("{what} qx"))?;
            let y = self.number(f[6], &format!("{what} qy"))?;
            let z = self.number(f[7], &format!("{what} qz"))?;
            frame.bodies.push(BodyPose {
                position,
                rotation: Quaternion::new(w, x, y, z),
            });
        }
        for n in nodes {
            let rest = self.expect("n", &ctx(format!("'n {} <x> <y> <z>'", n.id)))?;
            let f = self.fields(&rest, "n", &["id", "x", "y", "z"])?;
            self.check_id(f[0], n.id, "node")?;
            frame
                .nodes
                .push(self.vec3(&f[1..], &format!("node {}", n.id))?);
        }
        for s in springs {
            let rest = self.expect("s", &ctx(format!("'s {} <force>'", s.id)))?;
            let f = self.fields(&rest, "s", &["id", "force"])?;
            self.check_id(f[0], s.id, "spring")?;
            frame
                .spring_forces
                .push(self.number(f[1], &format!("spring {} force", s.id))?);
        }
        self.expect("end-frame", &ctx("'end-frame'".to_string()))?;
        Ok(frame)
    }

    fn check_id(&self, s: &str, expected: u32, what: &str) -> Result<(), PlotFileError> {
        let id: u32 = self.integer(s, &format!("the {what} id"))?;
        if id != expected {
            return Err(self.err(format!(
                "expected {what} {expected} (header order), found {what} {id}"
            )));
        }
        Ok(())
    }
}

/// Quotes at most 40 characters of a bad input in a message.
fn shorten(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().count() > 40 {
        out.push_str("...");
    }
    out
}
