//! The listing `<deck_stem>.lst`: printer output in the manner of the old program.
//! Sections (see docs/output-format.md): banner; 1 deck as interpreted; 2 model
//! summary; 3 time histories (at each state with `due.print`); 4 peak values;
//! 5 energy balance; 6 termination. Sections 4-6 are written by `finish`.
//!
//! Peaks are tracked over every state passed to `record` (whatever is due) and the
//! state passed to `finish`, in memory fixed at `begin`.

use super::ResultSink;
use super::channels::{
    BODY_CHANNELS, BODY_PEAK_CHANNELS, Dim, ENERGY_CHANNELS, NODE_CHANNELS, REACTION_CHANNELS,
    SPRING_CHANNELS, UnitLabels, body_value, energy_value, largest_energy, node_value,
    reaction_value, relative_error, spring_value,
};
use super::check_state;
use super::num::Sci;
use crate::model::{
    DOF_NAMES, Extrapolation, Model, MotionKind, SpringAction, SpringLaw, TimeFunction, Vec3,
};
use crate::state::{Due, State, Summary, Termination};
use std::fmt::Write as _;
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;

/// Maximum and minimum of one channel and the time of each.
/// Before any finite value is seen, `max` is -inf, `min` +inf and both times NaN.
/// NaN samples are ignored; on ties the first time is kept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub max: f64,
    pub t_max: f64,
    pub min: f64,
    pub t_min: f64,
}

impl Default for Peak {
    fn default() -> Self {
        Peak {
            max: f64::NEG_INFINITY,
            t_max: f64::NAN,
            min: f64::INFINITY,
            t_min: f64::NAN,
        }
    }
}

impl Peak {
    pub fn update(&mut self, v: f64, t: f64) {
        if v > self.max {
            self.max = v;
            self.t_max = t;
        }
        if v < self.min {
            self.min = v;
            self.t_min = t;
        }
    }

    /// True once a value other than NaN has been seen.
    pub fn seen(&self) -> bool {
        self.max >= self.min
    }
}

/// What `begin` keeps of the model, and the fixed-size peak trackers.
struct Ctx {
    labels: UnitLabels,
    body_ids: Vec<u32>,
    initial: Vec<Vec3>,
    constrained: Vec<bool>,
    node_ids: Vec<u32>,
    spring_ids: Vec<u32>,
    /// `BODY_PEAK_CHANNELS.len()` per body.
    body_peaks: Vec<Peak>,
    /// `REACTION_CHANNELS.len()` per body (used for constrained bodies only).
    reaction_peaks: Vec<Peak>,
    /// `SPRING_CHANNELS.len()` per spring.
    spring_peaks: Vec<Peak>,
    energy_peaks: [Peak; ENERGY_CHANNELS.len()],
    /// Table headers built once, so printing a state allocates nothing.
    hdr_disp: String,
    hdr_vel: String,
    hdr_acc: String,
    hdr_react: String,
    hdr_node: String,
    hdr_spring: String,
    hdr_energy: String,
    last_printed_step: Option<u64>,
    states: u64,
}

/// The listing writer.
pub struct Listing<W: Write = BufWriter<File>> {
    out: W,
    ctx: Option<Ctx>,
    /// Step changes during the run: count, smallest and largest step, last change time.
    step_changes: (u64, f64, f64, f64),
}

impl Listing<BufWriter<File>> {
    pub fn create(path: &Path) -> io::Result<Self> {
        let f = File::create(path)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display())))?;
        Ok(Listing::new(BufWriter::new(f)))
    }
}

const RULE: &str =
    " ------------------------------------------------------------------------------------------";
const ID_W: usize = 10;
const COL_W: usize = 13;

/// Column titles of the listing's state tables where the channel name is too wide
/// for a 13-character column.
fn short(name: &str) -> &str {
    match name {
        "damping_force" => "damp force",
        "external_work" => "ext work",
        "reaction_work" => "reac work",
        "balance_error" => "bal error",
        "relative_error" => "rel error",
        n => n,
    }
}

/// Two header lines: names, then `[unit]`, right-aligned in 13-character columns.
fn table_header(first: &str, cols: &[(&str, Dim)], labels: &UnitLabels) -> String {
    let mut s = String::new();
    let _ = write!(s, "{first:>ID_W$}");
    for (name, _) in cols {
        let name = short(name);
        let _ = write!(s, "{name:>COL_W$}");
    }
    s.push('\n');
    let _ = write!(s, "{:>ID_W$}", "");
    for (_, dim) in cols {
        let u = format!("[{}]", labels.of(*dim));
        let _ = write!(s, "{u:>COL_W$}");
    }
    s.push('\n');
    s
}

fn section(w: &mut impl Write, n: u32, title: &str) -> io::Result<()> {
    writeln!(w)?;
    writeln!(w, "{RULE}")?;
    writeln!(w, "  {n}  {title}")?;
    writeln!(w, "{RULE}")
}

fn item(w: &mut impl Write, label: &str, value: impl std::fmt::Display) -> io::Result<()> {
    let dots = 40usize.saturating_sub(label.len() + 1);
    writeln!(w, "     {label} {:.<dots$} {value}", "")
}

fn u(labels: &UnitLabels, d: Dim) -> String {
    format!("[{}]", labels.of(d))
}

fn action_name(a: SpringAction) -> &'static str {
    match a {
        SpringAction::Both => "both",
        SpringAction::TensionOnly => "tension",
        SpringAction::CompressionOnly => "compression",
    }
}

fn kind_name(k: MotionKind) -> &'static str {
    match k {
        MotionKind::Acceleration => "acceleration",
        MotionKind::Velocity => "velocity",
        MotionKind::Displacement => "displacement",
    }
}

impl<W: Write> Listing<W> {
    pub fn new(out: W) -> Self {
        Listing {
            out,
            ctx: None,
            step_changes: (0, 0.0, 0.0, 0.0),
        }
    }

    pub fn into_inner(self) -> W {
        self.out
    }

    /// Peak of a channel named as in the CSV files (`B101.dx`, `B101.fx`,
    /// `S7.force`, `E.kinetic`); None for an unknown name or before `begin`.
    pub fn peak(&self, channel: &str) -> Option<Peak> {
        let c = self.ctx.as_ref()?;
        let (item, q) = channel.split_once('.')?;
        if item == "E" {
            let i = ENERGY_CHANNELS.iter().position(|(n, _)| *n == q)?;
            return Some(c.energy_peaks[i]);
        }
        let (kind, id) = item.split_at_checked(1)?;
        let id: u32 = id.parse().ok()?;
        match kind {
            "B" => {
                let b = c.body_ids.iter().position(|&x| x == id)?;
                if let Some(k) = BODY_PEAK_CHANNELS
                    .iter()
                    .position(|&i| BODY_CHANNELS[i].0 == q)
                {
                    return Some(c.body_peaks[b * BODY_PEAK_CHANNELS.len() + k]);
                }
                let k = REACTION_CHANNELS.iter().position(|(n, _)| *n == q)?;
                c.constrained[b].then(|| c.reaction_peaks[b * REACTION_CHANNELS.len() + k])
            }
            "S" => {
                let s = c.spring_ids.iter().position(|&x| x == id)?;
                let k = SPRING_CHANNELS.iter().position(|(n, _)| *n == q)?;
                Some(c.spring_peaks[s * SPRING_CHANNELS.len() + k])
            }
            _ => None,
        }
    }

    fn write_deck(&mut self, model: &Model, labels: &UnitLabels) -> io::Result<()> {
        let w = &mut self.out;
        let l = labels;
        section(w, 1, "DECK AS INTERPRETED")?;
        writeln!(w)?;
        writeln!(w, "  units (labels only: nothing is scaled)")?;
        item(w, "length", &model.units.length)?;
        item(w, "mass", &model.units.mass)?;
        item(w, "time", &model.units.time)?;
        item(w, "force", &model.units.force)?;

        let s = &model.solution;
        writeln!(w)?;
        writeln!(w, "  control and solution (defaults resolved)")?;
        match s.dt {
            Some(dt) => item(w, &format!("time step {}", u(l, Dim::Time)), Sci(dt))?,
            None => item(
                w,
                &format!("time step {}", u(l, Dim::Time)),
                format_args!(
                    "blank: {} x critical step estimate",
                    Sci(s.dt_fraction).to_string().trim()
                ),
            )?,
        }
        item(w, "fraction of critical step", Sci(s.dt_fraction))?;
        item(w, &format!("end time {}", u(l, Dim::Time)), Sci(s.end_time))?;
        item(
            w,
            &format!("print interval {}", u(l, Dim::Time)),
            Sci(s.print_interval),
        )?;
        item(
            w,
            &format!("csv output interval {}", u(l, Dim::Time)),
            Sci(s.output_interval),
        )?;
        item(
            w,
            &format!("plot interval {}", u(l, Dim::Time)),
            Sci(s.plot_interval),
        )?;
        item(
            w,
            &format!("gravity x y z {}", u(l, Dim::Acceleration)),
            format_args!(
                "{}{}{}",
                Sci(s.gravity.x),
                Sci(s.gravity.y),
                Sci(s.gravity.z)
            ),
        )?;
        item(
            w,
            &format!("standard gravity g {}", u(l, Dim::Acceleration)),
            Sci(s.g_unit),
        )?;
        item(w, "parallel threshold [elements]", s.parallel_threshold)?;

        writeln!(w)?;
        writeln!(w, "  primary nodes (rigid bodies): {}", model.bodies.len())?;
        writeln!(w)?;
        let cols = [
            ("mass", Dim::Mass),
            ("cg x", Dim::Length),
            ("cg y", Dim::Length),
            ("cg z", Dim::Length),
        ];
        write!(w, "{}", table_header("id", &cols, l))?;
        for b in &model.bodies {
            let p = b.position;
            writeln!(
                w,
                "{:>ID_W$}{}{}{}{}",
                b.id,
                Sci(b.mass),
                Sci(p.x),
                Sci(p.y),
                Sci(p.z)
            )?;
        }
        writeln!(w)?;
        writeln!(
            w,
            "  inertia about the cg, global axes (products of inertia Ixy = -I[x][y] of the tensor)"
        )?;
        let cols = [
            ("Ixx", Dim::Inertia),
            ("Iyy", Dim::Inertia),
            ("Izz", Dim::Inertia),
            ("Ixy", Dim::Inertia),
            ("Iyz", Dim::Inertia),
            ("Ixz", Dim::Inertia),
        ];
        write!(w, "{}", table_header("id", &cols, l))?;
        for b in &model.bodies {
            let i = &b.inertia;
            writeln!(
                w,
                "{:>ID_W$}{}{}{}{}{}{}",
                b.id,
                Sci(i[(0, 0)]),
                Sci(i[(1, 1)]),
                Sci(i[(2, 2)]),
                // 0 - x, not -x: a zero product of inertia prints as +0.
                Sci(0.0 - i[(0, 1)]),
                Sci(0.0 - i[(1, 2)]),
                Sci(0.0 - i[(0, 2)])
            )?;
        }
        writeln!(w)?;
        writeln!(w, "  fixed degrees of freedom and initial velocities")?;
        let cols = [
            ("vx", Dim::Velocity),
            ("vy", Dim::Velocity),
            ("vz", Dim::Velocity),
            ("wx", Dim::AngularVelocity),
            ("wy", Dim::AngularVelocity),
            ("wz", Dim::AngularVelocity),
        ];
        let hdr = table_header("id", &cols, l);
        let (h1, h2) = hdr.split_once('\n').unwrap_or((&hdr, ""));
        writeln!(w, "{:>ID_W$}  {:<18}{}", "id", "fixed", &h1[ID_W..])?;
        write!(w, "{:>ID_W$}  {:<18}{}", "", "", &h2[ID_W..])?;
        for b in &model.bodies {
            let mut fixed = String::new();
            for (k, name) in DOF_NAMES.iter().enumerate() {
                let _ = write!(fixed, "{:<3}", if b.fixed[k] { name } else { "-" });
            }
            let (v, om) = (b.velocity, b.angular_velocity);
            writeln!(
                w,
                "{:>ID_W$}  {fixed:<18}{}{}{}{}{}{}",
                b.id,
                Sci(v.x),
                Sci(v.y),
                Sci(v.z),
                Sci(om.x),
                Sci(om.y),
                Sci(om.z)
            )?;
        }

        writeln!(w)?;
        writeln!(w, "  secondary nodes: {}", model.secondary_nodes.len())?;
        if !model.secondary_nodes.is_empty() {
            writeln!(w)?;
            let cols = [("x", Dim::Length), ("y", Dim::Length), ("z", Dim::Length)];
            let hdr = table_header("id", &cols, l);
            let (h1, h2) = hdr.split_once('\n').unwrap_or((&hdr, ""));
            writeln!(w, "{:>ID_W$}{:>ID_W$}{}", "id", "body", &h1[ID_W..])?;
            write!(w, "{:>ID_W$}{:>ID_W$}{}", "", "", &h2[ID_W..])?;
            for n in &model.secondary_nodes {
                let p = n.position;
                writeln!(
                    w,
                    "{:>ID_W$}{:>ID_W$}{}{}{}",
                    n.id,
                    model.bodies[n.body].id,
                    Sci(p.x),
                    Sci(p.y),
                    Sci(p.z)
                )?;
            }
        }

        writeln!(w)?;
        writeln!(w, "  curves: {}", model.curves.len())?;
        for c in &model.curves {
            let ex = match c.extrapolation {
                Extrapolation::Hold => "hold end values",
                Extrapolation::Linear => "linear (end slopes)",
            };
            writeln!(w)?;
            writeln!(
                w,
                "     curve {}   points {}   extrapolation: {ex}",
                c.id,
                c.x.len()
            )?;
            writeln!(w, "{:>ID_W$}{:>COL_W$}{:>COL_W$}", "point", "x", "y")?;
            for (k, (x, y)) in c.x.iter().zip(&c.y).enumerate() {
                writeln!(w, "{:>ID_W$}{}{}", k + 1, Sci(*x), Sci(*y))?;
            }
        }

        writeln!(w)?;
        writeln!(
            w,
            "  springs: {}  (tension positive; node ids are user ids)",
            model.springs.len()
        )?;
        if !model.springs.is_empty() {
            writeln!(w)?;
            writeln!(
                w,
                "{:>ID_W$}{:>8}{:>8}  {:<12}{:<8}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}",
                "id",
                "node a",
                "node b",
                "action",
                "law",
                "k / curve",
                "scale",
                "damping",
                "free length",
                "slack"
            )?;
            writeln!(
                w,
                "{:>ID_W$}{:>8}{:>8}  {:<12}{:<8}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}",
                "",
                "",
                "",
                "",
                "",
                u(l, Dim::Stiffness),
                format!("[{}]", l.force),
                u(l, Dim::Damping),
                u(l, Dim::Length),
                u(l, Dim::Length)
            )?;
            for s in &model.springs {
                write!(
                    w,
                    "{:>ID_W$}{:>8}{:>8}  {:<12}",
                    s.id,
                    model.node_id(s.nodes[0]),
                    model.node_id(s.nodes[1]),
                    action_name(s.action)
                )?;
                match s.law {
                    SpringLaw::Linear { stiffness } => {
                        write!(w, "{:<8}{}{:>COL_W$}", "linear", Sci(stiffness), "-")?
                    }
                    SpringLaw::Tabulated { curve, scale } => write!(
                        w,
                        "{:<8}{:>COL_W$}{}",
                        "curve",
                        model.curves[curve].id,
                        Sci(scale)
                    )?,
                }
                writeln!(
                    w,
                    "{}{}{}",
                    Sci(s.damping),
                    Sci(s.free_length),
                    Sci(s.slack)
                )?;
            }
        }

        let tf_header = |w: &mut W, first: &str, second: &str| -> io::Result<()> {
            writeln!(
                w,
                "{:>ID_W$}{:>6}  {:<14}{:>8}{:>COL_W$}{:>COL_W$}{:>COL_W$}",
                first, "dof", second, "curve", "value scale", "time scale", "time start"
            )
        };
        let tf = |w: &mut W, f: &TimeFunction| -> io::Result<()> {
            writeln!(
                w,
                "{:>8}{}{}{}",
                model.curves[f.curve].id,
                Sci(f.value_scale),
                Sci(f.time_scale),
                Sci(f.time_start)
            )
        };
        writeln!(w)?;
        writeln!(
            w,
            "  prescribed motions: {}  (value = value scale * curve(time start + t / time scale))",
            model.prescribed.len()
        )?;
        if !model.prescribed.is_empty() {
            writeln!(w)?;
            tf_header(w, "body", "kind")?;
            for p in &model.prescribed {
                write!(
                    w,
                    "{:>ID_W$}{:>6}  {:<14}",
                    model.bodies[p.body].id,
                    DOF_NAMES[p.dof],
                    kind_name(p.kind)
                )?;
                tf(w, &p.function)?;
            }
        }
        writeln!(w)?;
        writeln!(
            w,
            "  applied loads: {}  (X Y Z: force, RX RY RZ: moment)",
            model.loads.len()
        )?;
        if !model.loads.is_empty() {
            writeln!(w)?;
            tf_header(w, "node", "")?;
            for a in &model.loads {
                write!(
                    w,
                    "{:>ID_W$}{:>6}  {:<14}",
                    model.node_id(a.node),
                    DOF_NAMES[a.dof],
                    ""
                )?;
                tf(w, &a.function)?;
            }
        }

        writeln!(w)?;
        writeln!(w, "  time-history (csv) requests")?;
        let list = |sel: &Option<Vec<usize>>, id: &dyn Fn(usize) -> u32| -> String {
            match sel {
                None => "all".to_string(),
                Some(v) if v.is_empty() => "none".to_string(),
                Some(v) => v
                    .iter()
                    .map(|&i| id(i).to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            }
        };
        item(
            w,
            "bodies",
            list(&model.outputs.bodies, &|i| model.bodies[i].id),
        )?;
        item(
            w,
            "secondary nodes",
            list(&model.outputs.secondary_nodes, &|i| {
                model.secondary_nodes[i].id
            }),
        )?;
        item(
            w,
            "springs",
            list(&model.outputs.springs, &|i| model.springs[i].id),
        )?;
        writeln!(w)?;
        writeln!(w, "  plot requests: {}", model.plots.len())?;
        for p in &model.plots {
            writeln!(w, "     {:<24} {}", p.channel, p.title)?;
        }
        Ok(())
    }

    fn write_summary(
        &mut self,
        model: &Model,
        summary: &Summary,
        labels: &UnitLabels,
    ) -> io::Result<()> {
        let w = &mut self.out;
        let l = labels;
        section(w, 2, "MODEL SUMMARY")?;
        writeln!(w)?;
        item(
            w,
            &format!("total mass {}", u(l, Dim::Mass)),
            Sci(summary.total_mass),
        )?;
        let c = summary.centre_of_gravity;
        item(
            w,
            &format!("centre of gravity x y z {}", u(l, Dim::Length)),
            format_args!("{}{}{}", Sci(c.x), Sci(c.y), Sci(c.z)),
        )?;
        item(w, "free bodies", summary.free_bodies)?;
        item(w, "constrained bodies", summary.constrained_bodies)?;
        let ts = &summary.time_step;
        writeln!(w)?;
        writeln!(w, "  critical time step {}", u(l, Dim::Time))?;
        if ts.system.is_finite() {
            item(w, "system estimate (2 / omega max)", Sci(ts.system))?;
        } else {
            item(w, "system estimate (2 / omega max)", "none (no element)")?;
        }
        match ts.limiting_spring {
            Some(s) => item(
                w,
                "smallest element estimate",
                format_args!(
                    "{}   limiting spring {}",
                    Sci(ts.element),
                    model.springs[s].id
                ),
            )?,
            None => item(w, "smallest element estimate", "none (no spring)")?,
        }
        let how = if ts.from_deck {
            "from the deck".to_string()
        } else {
            format!(
                "{} x system estimate",
                Sci(model.solution.dt_fraction).to_string().trim()
            )
        };
        item(w, "step used", format_args!("{}   {how}", Sci(ts.used)))?;
        item(w, "number of steps", summary.steps)?;
        Ok(())
    }

    fn print_state(&mut self, state: &State, heading: &str) -> io::Result<()> {
        let Some(c) = self.ctx.as_mut() else {
            return Err(super::not_begun());
        };
        let w = &mut self.out;
        writeln!(w)?;
        writeln!(
            w,
            " ==== {heading}  t ={} [{}]    step {:>10} ====",
            Sci(state.time),
            c.labels.time,
            state.step
        )?;
        writeln!(w)?;
        writeln!(w, "   body displacement from initial and planar rotation")?;
        write!(w, "{}", c.hdr_disp)?;
        for (k, b) in state.bodies.iter().enumerate() {
            write!(w, "{:>ID_W$}", c.body_ids[k])?;
            for i in [3, 4, 5, 12, 13, 14] {
                write!(w, "{}", Sci(body_value(i, b, &c.initial[k])))?;
            }
            writeln!(w)?;
        }
        writeln!(w)?;
        writeln!(w, "   body velocity")?;
        write!(w, "{}", c.hdr_vel)?;
        for (k, b) in state.bodies.iter().enumerate() {
            write!(w, "{:>ID_W$}", c.body_ids[k])?;
            for i in [6, 7, 8, 15, 16, 17] {
                write!(w, "{}", Sci(body_value(i, b, &c.initial[k])))?;
            }
            writeln!(w)?;
        }
        writeln!(w)?;
        writeln!(w, "   body acceleration")?;
        write!(w, "{}", c.hdr_acc)?;
        for (k, b) in state.bodies.iter().enumerate() {
            write!(w, "{:>ID_W$}", c.body_ids[k])?;
            for i in [9, 10, 11, 18, 19, 20] {
                write!(w, "{}", Sci(body_value(i, b, &c.initial[k])))?;
            }
            writeln!(w)?;
        }
        if c.constrained.iter().any(|&x| x) {
            writeln!(w)?;
            writeln!(
                w,
                "   reactions on constrained bodies (moment about the cg)"
            )?;
            write!(w, "{}", c.hdr_react)?;
            for (k, b) in state.bodies.iter().enumerate() {
                if !c.constrained[k] {
                    continue;
                }
                write!(w, "{:>ID_W$}", c.body_ids[k])?;
                for i in 0..REACTION_CHANNELS.len() {
                    write!(w, "{}", Sci(reaction_value(i, b)))?;
                }
                writeln!(w)?;
            }
        }
        if !state.nodes.is_empty() {
            writeln!(w)?;
            writeln!(w, "   secondary nodes")?;
            write!(w, "{}", c.hdr_node)?;
            for (k, n) in state.nodes.iter().enumerate() {
                write!(w, "{:>ID_W$}", c.node_ids[k])?;
                for i in 0..NODE_CHANNELS.len() {
                    write!(w, "{}", Sci(node_value(i, n)))?;
                }
                writeln!(w)?;
            }
        }
        if !state.springs.is_empty() {
            writeln!(w)?;
            writeln!(w, "   springs (tension positive)")?;
            write!(w, "{}", c.hdr_spring)?;
            for (k, s) in state.springs.iter().enumerate() {
                write!(w, "{:>ID_W$}", c.spring_ids[k])?;
                for i in 0..SPRING_CHANNELS.len() {
                    write!(w, "{}", Sci(spring_value(i, s)))?;
                }
                writeln!(w)?;
            }
        }
        writeln!(w)?;
        writeln!(w, "   energy balance")?;
        write!(w, "{}", c.hdr_energy)?;
        write!(w, "{:>ID_W$}", "")?;
        for i in 0..ENERGY_CHANNELS.len() {
            write!(w, "{}", Sci(energy_value(i, &state.energies)))?;
        }
        writeln!(w)?;
        c.last_printed_step = Some(state.step);
        Ok(())
    }

    fn track(&mut self, state: &State) {
        let Some(c) = self.ctx.as_mut() else { return };
        let t = state.time;
        c.states += 1;
        let nb = BODY_PEAK_CHANNELS.len();
        let nr = REACTION_CHANNELS.len();
        for (k, b) in state.bodies.iter().enumerate() {
            for (j, &i) in BODY_PEAK_CHANNELS.iter().enumerate() {
                c.body_peaks[k * nb + j].update(body_value(i, b, &c.initial[k]), t);
            }
            if c.constrained[k] {
                for i in 0..nr {
                    c.reaction_peaks[k * nr + i].update(reaction_value(i, b), t);
                }
            }
        }
        let ns = SPRING_CHANNELS.len();
        for (k, s) in state.springs.iter().enumerate() {
            for i in 0..ns {
                c.spring_peaks[k * ns + i].update(spring_value(i, s), t);
            }
        }
        for i in 0..ENERGY_CHANNELS.len() {
            c.energy_peaks[i].update(energy_value(i, &state.energies), t);
        }
    }

    fn write_peaks(&mut self) -> io::Result<()> {
        let Some(c) = self.ctx.as_ref() else {
            return Ok(());
        };
        let w = &mut self.out;
        section(w, 4, "PEAK VALUES")?;
        writeln!(w)?;
        writeln!(
            w,
            "  over the {} states recorded (every output time and the final state); NaN samples ignored",
            c.states
        )?;
        writeln!(w)?;
        let row = |w: &mut W, name: &str, unit: &str, p: &Peak| -> io::Result<()> {
            let unit = format!("[{unit}]");
            if p.seen() {
                writeln!(
                    w,
                    "  {name:<24}{unit:<14}{}{}{}{}",
                    Sci(p.max),
                    Sci(p.t_max),
                    Sci(p.min),
                    Sci(p.t_min)
                )
            } else {
                writeln!(w, "  {name:<24}{unit:<14}{:>COL_W$}", "no value")
            }
        };
        writeln!(
            w,
            "  {:<24}{:<14}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}",
            "channel", "unit", "max", "time of max", "min", "time of min"
        )?;
        let nb = BODY_PEAK_CHANNELS.len();
        let nr = REACTION_CHANNELS.len();
        for (k, id) in c.body_ids.iter().enumerate() {
            writeln!(w)?;
            for (j, &i) in BODY_PEAK_CHANNELS.iter().enumerate() {
                let (q, dim) = BODY_CHANNELS[i];
                row(
                    w,
                    &format!("B{id}.{q}"),
                    c.labels.of(dim),
                    &c.body_peaks[k * nb + j],
                )?;
            }
            if c.constrained[k] {
                for (i, (q, dim)) in REACTION_CHANNELS.iter().enumerate() {
                    row(
                        w,
                        &format!("B{id}.{q}"),
                        c.labels.of(*dim),
                        &c.reaction_peaks[k * nr + i],
                    )?;
                }
            }
        }
        let ns = SPRING_CHANNELS.len();
        for (k, id) in c.spring_ids.iter().enumerate() {
            writeln!(w)?;
            for (i, (q, dim)) in SPRING_CHANNELS.iter().enumerate() {
                row(
                    w,
                    &format!("S{id}.{q}"),
                    c.labels.of(*dim),
                    &c.spring_peaks[k * ns + i],
                )?;
            }
        }
        writeln!(w)?;
        for (i, (q, dim)) in ENERGY_CHANNELS.iter().enumerate() {
            row(w, &format!("E.{q}"), c.labels.of(*dim), &c.energy_peaks[i])?;
        }
        Ok(())
    }

    fn write_energy_table(&mut self, state: Option<&State>) -> io::Result<()> {
        let Some(c) = self.ctx.as_ref() else {
            return Ok(());
        };
        let w = &mut self.out;
        section(w, 5, "ENERGY BALANCE")?;
        writeln!(w)?;
        writeln!(
            w,
            "  balance error = kinetic + internal + damping - external work - reaction work - initial energy"
        )?;
        writeln!(
            w,
            "  relative error = balance error / largest of |kinetic|, |internal|, |damping|, |external work|, |reaction work|"
        )?;
        writeln!(w)?;
        writeln!(
            w,
            "  {:<24}{:<14}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}{:>COL_W$}",
            "quantity", "unit", "final", "max", "time of max", "min", "time of min"
        )?;
        for (i, (q, dim)) in ENERGY_CHANNELS.iter().enumerate() {
            let unit = format!("[{}]", c.labels.of(*dim));
            write!(w, "  {q:<24}{unit:<14}")?;
            match state {
                Some(s) => write!(w, "{}", Sci(energy_value(i, &s.energies)))?,
                None => write!(w, "{:>COL_W$}", "-")?,
            }
            let p = &c.energy_peaks[i];
            if p.seen() {
                writeln!(
                    w,
                    "{}{}{}{}",
                    Sci(p.max),
                    Sci(p.t_max),
                    Sci(p.min),
                    Sci(p.t_min)
                )?;
            } else {
                writeln!(w, "{:>COL_W$}", "no value")?;
            }
        }
        if let Some(s) = state {
            writeln!(w)?;
            item(
                w,
                &format!("largest energy term [{}]", c.labels.energy),
                Sci(largest_energy(&s.energies)),
            )?;
            item(
                w,
                "final relative error [-]",
                Sci(relative_error(&s.energies)),
            )?;
        }
        Ok(())
    }
}

impl<W: Write> ResultSink for Listing<W> {
    fn begin(&mut self, model: &Model, summary: &Summary) -> io::Result<()> {
        let labels = UnitLabels::new(&model.units);
        {
            let w = &mut self.out;
            writeln!(
                w,
                " =========================================================================================="
            )?;
            writeln!(w)?;
            writeln!(w, "     H S M     head-spine model")?;
            writeln!(
                w,
                "               rigid bodies joined by springs, explicit central-difference integration"
            )?;
            writeln!(
                w,
                "               a re-creation of the US Air Force head-spine crash code"
            )?;
            writeln!(w, "               hsm {}", env!("CARGO_PKG_VERSION"))?;
            writeln!(w)?;
            writeln!(
                w,
                " =========================================================================================="
            )?;
            writeln!(w)?;
            writeln!(w, "  deck  : {}", model.source)?;
            writeln!(w, "  title : {}", model.title)?;
        }
        self.write_deck(model, &labels)?;
        self.write_summary(model, summary, &labels)?;
        section(&mut self.out, 3, "TIME HISTORIES")?;

        let disp: Vec<_> = [3, 4, 5, 12, 13, 14]
            .iter()
            .map(|&i| BODY_CHANNELS[i])
            .collect();
        let vel: Vec<_> = [6, 7, 8, 15, 16, 17]
            .iter()
            .map(|&i| BODY_CHANNELS[i])
            .collect();
        let acc: Vec<_> = [9, 10, 11, 18, 19, 20]
            .iter()
            .map(|&i| BODY_CHANNELS[i])
            .collect();
        let nb = model.bodies.len();
        self.ctx = Some(Ctx {
            hdr_disp: table_header("body", &disp, &labels),
            hdr_vel: table_header("body", &vel, &labels),
            hdr_acc: table_header("body", &acc, &labels),
            hdr_react: table_header("body", &REACTION_CHANNELS, &labels),
            hdr_node: table_header("node", &NODE_CHANNELS, &labels),
            hdr_spring: table_header("spring", &SPRING_CHANNELS, &labels),
            hdr_energy: table_header("", &ENERGY_CHANNELS, &labels),
            labels,
            body_ids: model.bodies.iter().map(|b| b.id).collect(),
            initial: model.bodies.iter().map(|b| b.position).collect(),
            constrained: (0..nb).map(|b| model.is_constrained(b)).collect(),
            node_ids: model.secondary_nodes.iter().map(|n| n.id).collect(),
            spring_ids: model.springs.iter().map(|s| s.id).collect(),
            body_peaks: vec![Peak::default(); nb * BODY_PEAK_CHANNELS.len()],
            reaction_peaks: vec![Peak::default(); nb * REACTION_CHANNELS.len()],
            spring_peaks: vec![Peak::default(); model.springs.len() * SPRING_CHANNELS.len()],
            energy_peaks: [Peak::default(); ENERGY_CHANNELS.len()],
            last_printed_step: None,
            states: 0,
        });
        Ok(())
    }

    fn record(&mut self, state: &State, due: Due) -> io::Result<()> {
        let c = self.ctx.as_ref().ok_or_else(super::not_begun)?;
        check_state(
            state,
            c.body_ids.len(),
            c.node_ids.len(),
            c.spring_ids.len(),
        )?;
        self.track(state);
        if due.print {
            self.print_state(state, "TIME")?;
        }
        Ok(())
    }

    fn finish(&mut self, state: &State, termination: &Termination) -> io::Result<()> {
        let Some(c) = self.ctx.as_ref() else {
            // Never begun: still say how the run ended.
            write_termination(&mut self.out, None, termination)?;
            return self.out.flush();
        };
        let usable = check_state(
            state,
            c.body_ids.len(),
            c.node_ids.len(),
            c.spring_ids.len(),
        )
        .is_ok();
        if usable {
            self.track(state);
            let printed = self.ctx.as_ref().and_then(|c| c.last_printed_step);
            if printed != Some(state.step) {
                self.print_state(state, "FINAL STATE")?;
            }
        }
        self.write_peaks()?;
        self.write_energy_table(usable.then_some(state))?;
        let time = self
            .ctx
            .as_ref()
            .map(|c| (state.time, c.labels.time.clone()));
        write_termination(&mut self.out, time, termination)?;
        let (n, smallest, largest, last) = self.step_changes;
        if n > 0 {
            let unit = self
                .ctx
                .as_ref()
                .map(|c| c.labels.time.clone())
                .unwrap_or_default();
            writeln!(
                self.out,
                "  the time step followed the critical estimate {n} time{}: between{} and{} [{unit}], last at t ={}",
                if n == 1 { "" } else { "s" },
                Sci(smallest),
                Sci(largest),
                Sci(last)
            )?;
        }
        self.out.flush()
    }

    fn time_step(&mut self, t: f64, dt: f64) -> io::Result<()> {
        let (n, lo, hi, _) = self.step_changes;
        self.step_changes = if n == 0 {
            (1, dt, dt, t)
        } else {
            (n + 1, lo.min(dt), hi.max(dt), t)
        };
        Ok(())
    }
}

fn write_termination(
    w: &mut impl Write,
    time: Option<(f64, String)>,
    termination: &Termination,
) -> io::Result<()> {
    section(w, 6, "TERMINATION")?;
    writeln!(w)?;
    if let Some((t, unit)) = time {
        writeln!(w, "  last state at t ={} [{unit}]", Sci(t))?;
    }
    match termination {
        Termination::Normal => writeln!(w, "  NORMAL TERMINATION: end time reached")?,
        Termination::Failed(m) => {
            writeln!(w, "  ERROR TERMINATION")?;
            for line in m.lines() {
                writeln!(w, "  {line}")?;
            }
        }
    }
    writeln!(w)
}
