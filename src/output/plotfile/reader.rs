//! The plot file reader: versions 1, 2 and 3, every fault located (file, line, what was
//! expected).

use super::*;
use crate::elements::family::MAX_POINTS;
use std::io::{BufRead, BufReader};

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

/// What a frame is read against.
struct Header<'a> {
    version: u32,
    bodies: &'a [PlotBody],
    nodes: &'a [PlotNode],
    springs: &'a [PlotSpring],
    families: &'a [PlotFamily],
    sections: &'a [PlotSection],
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
                if !READABLE_VERSIONS.contains(&v) {
                    return Err(self.err(format!(
                        "unsupported format version {v}: this reader reads versions 1, 2 and 3"
                    )));
                }
                v
            }
            _ => {
                return Err(self.err(format!(
                    "expected '{FORMAT_NAME} <version>' (is this an hsm plot file?)"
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
                SPRING.header,
                &format!("'{} <id> <end> <end>' ({} of {n})", SPRING.header, k + 1),
            )?;
            let f = self.fields(&rest, SPRING.header, &["id", "end", "end"])?;
            let id = self.integer(f[0], "the spring id")?;
            let mut ends = [PlotEnd::Body(0); 2];
            for (e, s) in ends.iter_mut().zip(&f[1..]) {
                *e = self.end(s, &format!("spring {id}"), &bodies, &nodes)?;
            }
            springs.push(PlotSpring { id, ends });
        }

        let families = if version >= 2 {
            self.families(&bodies, &nodes)?
        } else {
            vec![]
        };

        let sections = if version >= 3 {
            self.sections(&bodies, &nodes)?
        } else {
            vec![]
        };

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
                    let index = frames.len() + 1;
                    if !time.is_finite() {
                        return Err(self.err(format!(
                            "frame {index} (step {step}) has the time {time}, not a finite number"
                        )));
                    }
                    if let Some(last) = frames.last().map(|f: &PlotFrame| f.time)
                        && time < last
                    {
                        return Err(self.err(format!(
                            "frame {index} (step {step}) at t = {time:e} comes after frame {} at t = {last:e}: frames must be in time order",
                            index - 1
                        )));
                    }
                    let header = Header {
                        version,
                        bodies: &bodies,
                        nodes: &nodes,
                        springs: &springs,
                        families: &families,
                        sections: &sections,
                    };
                    frames.push(self.frame(start, step, time, &header)?);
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
            families,
            sections,
            plots,
            frames,
            termination,
        })
    }

    /// An element end `B<id>` or `N<id>` naming a listed body or node; `owner` names
    /// the spring or element in messages.
    fn end(
        &self,
        s: &str,
        owner: &str,
        bodies: &[PlotBody],
        nodes: &[PlotNode],
    ) -> Result<PlotEnd, PlotFileError> {
        let bad = || {
            self.err(format!(
                "expected an end 'B<body id>' or 'N<node id>' for {owner}, found '{}'",
                shorten(s)
            ))
        };
        let (kind, id) = s.split_at_checked(1).ok_or_else(bad)?;
        let id: u32 = id.parse().map_err(|_| bad())?;
        match kind {
            "B" if bodies.iter().any(|b| b.id == id) => Ok(PlotEnd::Body(id)),
            "N" if nodes.iter().any(|n| n.id == id) => Ok(PlotEnd::Node(id)),
            "B" | "N" => {
                Err(self.err(format!("{owner} names {s}, which the header does not list")))
            }
            _ => Err(bad()),
        }
    }

    /// The `families` block of a version-2 header.
    fn families(
        &mut self,
        bodies: &[PlotBody],
        nodes: &[PlotNode],
    ) -> Result<Vec<PlotFamily>, PlotFileError> {
        let n = self.count("families")?;
        let mut families = Vec::with_capacity(n.min(FAMILIES.len()));
        for k in 0..n {
            let rest = self.expect(
                "family",
                &format!(
                    "'family <name> <prefix> <elements> <channels>' ({} of {n})",
                    k + 1
                ),
            )?;
            let f = self.fields(&rest, "family", &["name", "prefix", "elements", "channels"])?;
            let (name, prefix) = (f[0].to_string(), f[1].to_string());
            let Some(kind) =
                FamilyKind::of_name(f[0]).filter(|k| k.prefix() == f[1] && k.is_element_family())
            else {
                let known: Vec<String> = FAMILIES.iter().map(|(n, p)| format!("{n} {p}")).collect();
                return Err(self.err(format!(
                    "expected a family name and prefix ({}), found '{} {}'",
                    known.join(", "),
                    shorten(f[0]),
                    shorten(f[1])
                )));
            };
            if families.iter().any(|x: &PlotFamily| x.name == name) {
                return Err(self.err(format!("family {name} is listed twice")));
            }
            let ne: usize = self.integer(f[2], &format!("the number of {name} elements"))?;
            let nc: usize = self.integer(f[3], &format!("the number of {name} channels"))?;
            let mut channels = Vec::with_capacity(nc.min(1 << 8));
            for c in 0..nc {
                let rest = self.expect(
                    "channel",
                    &format!(
                        "'channel <name> <quantity>' ({} of {nc} of family {name})",
                        c + 1
                    ),
                )?;
                let g = self.fields(&rest, "channel", &["name", "quantity"])?;
                let quantity = quantity_of_word(g[1]).ok_or_else(|| {
                    self.err(format!(
                        "expected a quantity (length, angle, force, moment, velocity, angular_velocity, energy, dimensionless) for channel {}, found '{}'",
                        shorten(g[0]),
                        shorten(g[1])
                    ))
                })?;
                channels.push(PlotChannel {
                    name: g[0].to_string(),
                    quantity,
                });
            }
            let mut elements = Vec::with_capacity(ne.min(1 << 16));
            for e in 0..ne {
                let record = kind.info().plot.header;
                let rest = self.expect(
                    record,
                    &format!(
                        "'{record} <id> <end> <end> [<end> ...]' ({} of {ne} of family {name})",
                        e + 1
                    ),
                )?;
                let g: Vec<&str> = rest.split_ascii_whitespace().collect();
                if g.len() < 3 || g.len() > 1 + MAX_POINTS {
                    return Err(self.err(format!(
                        "expected an id and 2 to {MAX_POINTS} ends after '{record}', found {} fields",
                        g.len()
                    )));
                }
                let id = self.integer(g[0], &format!("the {name} element id"))?;
                let owner = format!("{name} element {id}");
                let ends = g[1..]
                    .iter()
                    .map(|s| self.end(s, &owner, bodies, nodes))
                    .collect::<Result<Vec<_>, _>>()?;
                elements.push(PlotElement { id, ends });
            }
            families.push(PlotFamily {
                kind,
                name,
                prefix,
                channels,
                elements,
            });
        }
        Ok(families)
    }

    /// The `sections` block of a version-3 header.
    fn sections(
        &mut self,
        bodies: &[PlotBody],
        nodes: &[PlotNode],
    ) -> Result<Vec<PlotSection>, PlotFileError> {
        let n = self.count("sections")?;
        let mut sections = Vec::with_capacity(n.min(1 << 12));
        for k in 0..n {
            let rest = self.expect(
                "section",
                &format!("'section <id> <end> <axes> <title>' ({} of {n})", k + 1),
            )?;
            let mut parts = rest.splitn(4, ' ');
            let (Some(id), Some(end), Some(axes)) = (parts.next(), parts.next(), parts.next())
            else {
                return Err(self.err(format!(
                    "expected 'section <id> <end> <axes> <title>', found 'section {}'",
                    shorten(&rest)
                )));
            };
            let id: u32 = self.integer(id, "the cross section id")?;
            let point = self.end(end, &format!("cross section {id}"), bodies, nodes)?;
            let body_axes = match axes {
                "body" => true,
                "global" => false,
                _ => {
                    return Err(self.err(format!(
                        "expected the axes of cross section {id} as 'global' or 'body', found '{}'",
                        shorten(axes)
                    )));
                }
            };
            if sections.iter().any(|x: &PlotSection| x.id == id) {
                return Err(self.err(format!("cross section {id} is listed twice")));
            }
            sections.push(PlotSection {
                id,
                point,
                body_axes,
                title: parts.next().unwrap_or("").to_string(),
            });
        }
        Ok(sections)
    }

    fn frame(
        &mut self,
        start: usize,
        step: u64,
        time: f64,
        h: &Header,
    ) -> Result<PlotFrame, PlotFileError> {
        let ctx = |what: String| format!("{what} in the frame that starts at line {start}");
        let v2 = h.version >= 2;
        let mut frame = PlotFrame {
            step,
            time,
            bodies: Vec::with_capacity(h.bodies.len()),
            nodes: Vec::with_capacity(h.nodes.len()),
            spring_forces: Vec::with_capacity(h.springs.len()),
            body_velocities: Vec::with_capacity(if v2 { h.bodies.len() } else { 0 }),
            node_velocities: Vec::with_capacity(if v2 { h.nodes.len() } else { 0 }),
            element_values: Vec::with_capacity(h.families.len()),
            section_loads: Vec::with_capacity(h.sections.len()),
        };
        for b in h.bodies {
            let (pattern, names): (&str, &[&str]) = if v2 {
                (
                    "<x> <y> <z> <qw> <qx> <qy> <qz> <vx> <vy> <vz> <wx> <wy> <wz>",
                    &[
                        "id", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy",
                        "wz",
                    ],
                )
            } else {
                (
                    "<x> <y> <z> <qw> <qx> <qy> <qz>",
                    &["id", "x", "y", "z", "qw", "qx", "qy", "qz"],
                )
            };
            let rest = self.expect("b", &ctx(format!("'b {} {pattern}'", b.id)))?;
            let f = self.fields(&rest, "b", names)?;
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
            if v2 {
                frame.body_velocities.push(BodyVelocity {
                    velocity: self.vec3(&f[8..11], &format!("{what} velocity"))?,
                    angular_velocity: self.vec3(&f[11..14], &format!("{what} angular velocity"))?,
                });
            }
        }
        for n in h.nodes {
            let (pattern, names): (&str, &[&str]) = if v2 {
                (
                    "<x> <y> <z> <vx> <vy> <vz>",
                    &["id", "x", "y", "z", "vx", "vy", "vz"],
                )
            } else {
                ("<x> <y> <z>", &["id", "x", "y", "z"])
            };
            let rest = self.expect("n", &ctx(format!("'n {} {pattern}'", n.id)))?;
            let f = self.fields(&rest, "n", names)?;
            self.check_id(f[0], n.id, "node")?;
            let what = format!("node {}", n.id);
            frame.nodes.push(self.vec3(&f[1..4], &what)?);
            if v2 {
                frame
                    .node_velocities
                    .push(self.vec3(&f[4..7], &format!("{what} velocity"))?);
            }
        }
        for s in h.springs {
            let word = SPRING.frame;
            let rest = self.expect(word, &ctx(format!("'{word} {} <force>'", s.id)))?;
            let f = self.fields(&rest, word, &["id", "force"])?;
            self.check_id(f[0], s.id, "spring")?;
            frame
                .spring_forces
                .push(self.number(f[1], &format!("spring {} force", s.id))?);
        }
        for fam in h.families {
            let nc = fam.channels.len();
            let mut values = Vec::with_capacity(nc * fam.elements.len());
            let mut names = vec!["id"];
            names.extend(fam.channels.iter().map(|c| c.name.as_str()));
            for e in &fam.elements {
                let label = format!("{}{}", fam.prefix, e.id);
                let word = fam.kind.info().plot.frame;
                let rest = self.expect(
                    word,
                    &ctx(format!("'{word} {label}' and its {nc} channel values")),
                )?;
                let f = self.fields(&rest, word, &names)?;
                if f[0] != label {
                    return Err(self.err(format!(
                        "expected element {label} (header order), found element {}",
                        shorten(f[0])
                    )));
                }
                for (v, c) in f[1..].iter().zip(&fam.channels) {
                    values.push(self.number(v, &format!("{label}.{}", c.name))?);
                }
            }
            frame.element_values.push(values);
        }
        for x in h.sections {
            let label = format!("XS{}", x.id);
            let rest = self.expect(
                "x",
                &ctx(format!("'x {label} <fx> <fy> <fz> <mx> <my> <mz>'")),
            )?;
            let f = self.fields(&rest, "x", &["id", "fx", "fy", "fz", "mx", "my", "mz"])?;
            if f[0] != label {
                return Err(self.err(format!(
                    "expected cross section {label} (header order), found {}",
                    shorten(f[0])
                )));
            }
            let mut load = [0.0; 6];
            for (k, (v, name)) in f[1..]
                .iter()
                .zip(["fx", "fy", "fz", "mx", "my", "mz"])
                .enumerate()
            {
                load[k] = self.number(v, &format!("{label}.{name}"))?;
            }
            frame.section_loads.push(load);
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
/// Text of the file echoed in a message: 40 characters at most, control characters
/// escaped (a plot file must not drive the terminal).
fn shorten(s: &str) -> String {
    crate::limits::printable(s, 40)
}
