//! Bone outlines (seed 000's sketching method): each bone is drawn as a list of
//! polylines given in body coordinates, carried by its body's pose. The file format is
//! documented in docs/plotting.md; in short:
//!
//! ```text
//! hsm-outlines 1
//! $ comment (also #), blank lines ignored
//! include bones/head.outline      shapes from another file (path relative to this one)
//! scale 0.001                     multiplies the points of the shapes that follow
//! shape head                      starts a shape
//! line                            starts a polyline of the shape
//! 0.08 0 -0.02                    a point: x y z in body coordinates
//! body 10 head                    draws shape head on body 10
//! body 7 vertebra 0 0 0.001       ... offset by (dx, dy, dz) in body coordinates
//! ```
//!
//! Body coordinates have their origin at the body's centre of gravity and the global
//! axes of t = 0 (a body's orientation at t = 0 is the identity), in the deck's length
//! unit. A point p0 of body b is drawn at c + R p0, c and R the body's frame pose.

use super::error::PlotError;
use crate::model::Vec3;
use std::path::{Path, PathBuf};

pub const HEADER: &str = "hsm-outlines 1";
/// Extension of a deck's outline file, found next to the deck.
pub const EXTENSION: &str = "outlines";

#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    pub name: String,
    pub polylines: Vec<Vec<Vec3>>,
}

/// A shape drawn on a body.
#[derive(Debug, Clone, PartialEq)]
pub struct Attachment {
    pub body: u32,
    pub shape: usize,
    pub offset: Vec3,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outlines {
    pub shapes: Vec<Shape>,
    pub attachments: Vec<Attachment>,
}

impl Outlines {
    /// The polylines of body `id` in its body coordinates (offsets applied).
    pub fn of_body(&self, id: u32) -> Vec<Vec<Vec3>> {
        self.attachments
            .iter()
            .filter(|a| a.body == id)
            .flat_map(|a| {
                self.shapes[a.shape]
                    .polylines
                    .iter()
                    .map(move |l| l.iter().map(|p| p + a.offset).collect())
            })
            .collect()
    }

    /// Reads an outline file (and the files it includes).
    pub fn read(path: &Path) -> Result<Outlines, PlotError> {
        let mut out = Outlines::default();
        read_into(path, &mut out, 0)?;
        Ok(out)
    }
}

/// The outline file of a run: `<deck stem>.outlines` next to the deck named by the
/// plot file's `source`, the deck's path taken as it is (relative to the working
/// directory) and then relative to the plot file's folder and its parents; then the
/// file name alone in the plot file's folder and its parents (a run written with
/// `-o` elsewhere, or plotted from another directory than it ran in).
pub fn find_for(plot_file: &Path, source: &str) -> Option<PathBuf> {
    search(plot_file, source).found
}

/// What the search for a run's outline file found, and whether it found the deck
/// itself (when it did not, the run may have outlines that cannot be drawn).
pub struct Search {
    pub found: Option<PathBuf>,
    pub deck_found: bool,
}

/// `find_for`, also telling whether the deck named by `source` was found.
pub fn search(plot_file: &Path, source: &str) -> Search {
    if source.is_empty() {
        return Search {
            found: None,
            deck_found: false,
        };
    }
    let deck = Path::new(source);
    let mut decks = vec![deck.to_path_buf()];
    let mut dirs = vec![];
    let mut dir = plot_file.parent();
    while let Some(d) = dir {
        dirs.push(if d.as_os_str().is_empty() {
            Path::new(".")
        } else {
            d
        });
        dir = d.parent();
    }
    if deck.is_relative() {
        decks.extend(dirs.iter().map(|d| d.join(deck)));
    }
    if let Some(name) = deck.file_name() {
        decks.extend(dirs.iter().map(|d| d.join(name)));
    }
    let found = decks
        .iter()
        .map(|d| d.with_extension(EXTENSION))
        .find(|p| p.is_file());
    Search {
        deck_found: found.is_some() || decks.iter().any(|d| d.is_file()),
        found,
    }
}

fn read_into(path: &Path, out: &mut Outlines, depth: usize) -> Result<(), PlotError> {
    let text = std::fs::read_to_string(path).map_err(|e| PlotError::io(path, e))?;
    let err = |line: usize, m: String| PlotError::format(path, line, m);
    let mut scale = 1.0;
    let mut header = false;
    // Index of the shape being read, and whether a `line` has started in it.
    let mut current: Option<usize> = None;
    for (k, raw) in text.lines().enumerate() {
        let n = k + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('$') || line.starts_with('#') {
            continue;
        }
        if !header {
            if line != HEADER {
                return Err(err(
                    n,
                    format!("expected '{HEADER}' (is this an hsm outline file?)"),
                ));
            }
            header = true;
            continue;
        }
        let (key, rest) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
        let rest = rest.trim();
        match key {
            "include" => {
                if depth > 8 {
                    return Err(err(n, "includes nested more than 8 deep".into()));
                }
                if rest.is_empty() {
                    return Err(err(n, "expected 'include <file>'".into()));
                }
                let inc = path.parent().unwrap_or(Path::new(".")).join(rest);
                read_into(&inc, out, depth + 1)?;
                current = None;
            }
            "scale" => {
                scale = rest
                    .parse::<f64>()
                    .ok()
                    .filter(|s| s.is_finite() && *s > 0.0)
                    .ok_or_else(|| {
                        err(
                            n,
                            format!("expected 'scale <positive number>', found '{line}'"),
                        )
                    })?;
            }
            "shape" => {
                if rest.is_empty() || rest.contains(char::is_whitespace) {
                    return Err(err(n, "expected 'shape <name>' (one word)".into()));
                }
                if out.shapes.iter().any(|s| s.name == rest) {
                    return Err(err(n, format!("shape {rest} is defined twice")));
                }
                out.shapes.push(Shape {
                    name: rest.to_string(),
                    polylines: vec![],
                });
                current = Some(out.shapes.len() - 1);
            }
            "line" => match current {
                Some(s) => out.shapes[s].polylines.push(vec![]),
                None => {
                    return Err(err(
                        n,
                        "'line' outside a shape: expected 'shape <name>' first".into(),
                    ));
                }
            },
            "body" => {
                let f: Vec<&str> = rest.split_whitespace().collect();
                if f.len() != 2 && f.len() != 5 {
                    return Err(err(
                        n,
                        format!("expected 'body <id> <shape> [<dx> <dy> <dz>]', found '{line}'"),
                    ));
                }
                let body = f[0]
                    .parse::<u32>()
                    .map_err(|_| err(n, format!("expected a body id, found '{}'", f[0])))?;
                let shape = out
                    .shapes
                    .iter()
                    .position(|s| s.name == f[1])
                    .ok_or_else(|| err(n, format!("shape {} is not defined above", f[1])))?;
                let offset = if f.len() == 5 {
                    point(&f[2..], scale).ok_or_else(|| {
                        err(
                            n,
                            format!(
                                "expected three numbers dx dy dz, found '{}'",
                                f[2..].join(" ")
                            ),
                        )
                    })?
                } else {
                    Vec3::zeros()
                };
                out.attachments.push(Attachment {
                    body,
                    shape,
                    offset,
                });
                current = None;
            }
            _ => {
                let f: Vec<&str> = line.split_whitespace().collect();
                let p = (f.len() == 3).then(|| point(&f, scale)).flatten();
                match (p, current) {
                    (Some(p), Some(s)) => match out.shapes[s].polylines.last_mut() {
                        Some(l) => l.push(p),
                        None => {
                            return Err(err(
                                n,
                                "a point before 'line': expected 'line' first".into(),
                            ));
                        }
                    },
                    (Some(_), None) => {
                        return Err(err(
                            n,
                            "a point outside a shape: expected 'shape <name>' and 'line' first"
                                .into(),
                        ));
                    }
                    (None, _) => {
                        return Err(err(
                            n,
                            format!(
                                "expected a point 'x y z' or one of include, scale, shape, line, body; found '{}'",
                                shorten(line)
                            ),
                        ));
                    }
                }
            }
        }
    }
    if !header {
        return Err(err(
            text.lines().count() + 1,
            format!("expected '{HEADER}', found end of file"),
        ));
    }
    Ok(())
}

fn point(f: &[&str], scale: f64) -> Option<Vec3> {
    let v: Vec<f64> = f
        .iter()
        .map(|s| s.parse::<f64>().ok())
        .collect::<Option<_>>()?;
    v.iter()
        .all(|x| x.is_finite())
        .then(|| Vec3::new(v[0], v[1], v[2]) * scale)
}

fn shorten(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().count() > 40 {
        out.push_str("...");
    }
    out
}
