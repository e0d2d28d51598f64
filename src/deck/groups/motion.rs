//! Time functions, *PRESCRIBED MOTION, *INITIAL VELOCITY and *LOAD.

use super::super::card::{Field, Section, split};
use super::super::diagnostic::Sink;
use super::fields::*;
use super::layouts::*;
use super::*;

pub(super) fn function(f: &[Field], lcid: usize, sink: &mut Sink) -> RawFunction {
    let curve = req_id(&f[lcid], "the id of a *CURVE", sink);
    let value_scale = opt_real(&f[lcid + 1], 1.0, sink).unwrap_or(1.0);
    let ts = opt_real(&f[lcid + 2], 1.0, sink);
    let time_scale = positive(
        &f[lcid + 2],
        ts,
        "model time per curve abscissa unit, > 0 (default 1)",
        sink,
    )
    .unwrap_or(1.0);
    let time_start = opt_real(&f[lcid + 3], 0.0, sink).unwrap_or(0.0);
    let g = code(
        &f[lcid + 4],
        &[0, 1],
        0,
        "0 (default) or 1: the curve is in g",
        sink,
    );
    RawFunction {
        curve,
        curve_loc: f[lcid].value_loc(),
        value_scale,
        time_scale,
        time_start,
        in_g: g == Some(1),
    }
}

pub(super) fn motion(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*PRESCRIBED MOTION";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "one card per motion: NODE DOF KIND LCID SF TSF TSTART G",
            sink,
        );
    }
    for card in &s.cards {
        let f = split(card, G, MOTION, false, sink);
        let node = req_id(&f[0], "the id of a primary node", sink);
        let dof = req_code(&f[1], &[1, 2, 3, 4, 5, 6], DOF_EXPECTED, sink).map(|d| d as usize - 1);
        let kind = req_code(
            &f[2],
            &[1, 2, 3],
            "1 acceleration, 2 velocity, 3 displacement",
            sink,
        );
        let function = function(&f, 3, sink);
        raw.motions.push(RawMotion {
            node,
            node_loc: f[0].value_loc(),
            dof,
            dof_loc: f[1].value_loc(),
            kind: kind.unwrap_or(1) as u8,
            function,
        });
    }
}

pub(super) fn velocity(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*INITIAL VELOCITY";
    if s.cards.is_empty() {
        no_cards(s, G, "one card per node: NODE VX VY VZ WX WY WZ", sink);
    }
    for card in &s.cards {
        let f = split(card, G, VELOCITY, false, sink);
        let node = req_id(&f[0], "the id of a primary node", sink);
        let mut v = [0.0; 6];
        for k in 0..6 {
            v[k] = opt_real(&f[k + 1], 0.0, sink).unwrap_or(0.0);
        }
        raw.velocities.push(RawVelocity {
            node,
            node_loc: f[0].value_loc(),
            v,
            v_locs: f[1..].iter().map(|x| x.value_loc()).collect(),
        });
    }
}

pub(super) fn load(s: &Section, raw: &mut Raw, sink: &mut Sink) {
    const G: &str = "*LOAD";
    if s.cards.is_empty() {
        no_cards(
            s,
            G,
            "one card per load: NODE DOF LCID SF TSF TSTART G",
            sink,
        );
    }
    for card in &s.cards {
        let f = split(card, G, LOAD, false, sink);
        let node = req_id(&f[0], "the id of a primary or secondary node", sink);
        let dof = req_code(
            &f[1],
            &[1, 2, 3, 4, 5, 6],
            "1 FX, 2 FY, 3 FZ, 4 MX, 5 MY, 6 MZ",
            sink,
        )
        .map(|d| d as usize - 1);
        let function = function(&f, 2, sink);
        raw.loads.push(RawLoad {
            node,
            node_loc: f[0].value_loc(),
            dof,
            function,
        });
    }
}
