//! `hsm import-iso CHANNEL --curve ID`: an ISO-MME channel (a measured pulse) as a
//! deck's `*CURVE` group on stdout, in the deck's units (docs/exchange.md, ISO-MME).

use hsm::exchange::iso_mme::{self, IsoChannel};
use hsm::yardsticks::units;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub struct ImportIsoArgs {
    /// The channel file (TEST/Channel/TEST.001), or TEST.mme:CODE.
    channel: String,
    /// The curve's id (LCID) in the deck.
    #[arg(long, value_name = "ID")]
    curve: u32,
    /// The deck's time unit: the curve's abscissa is written in it.
    #[arg(long, value_name = "LABEL", default_value = "s")]
    time_unit: String,
    /// The unit of the curve's values in the deck (default: the channel's own).
    #[arg(long, value_name = "LABEL")]
    unit: Option<String>,
}

fn read(spec: &str) -> Result<IsoChannel, String> {
    let path = PathBuf::from(spec);
    if path.is_file() {
        return iso_mme::read::read_channel(&path);
    }
    match spec.rsplit_once(':') {
        Some((f, code)) if PathBuf::from(f).is_file() => {
            iso_mme::read::read_test_channel(&PathBuf::from(f), code)
        }
        _ => Err(format!(
            "{spec}: no such file (give a channel file or TEST.mme:CODE)"
        )),
    }
}

/// The factor from one unit label to another of the same dimension.
fn convert(from: &str, to: &str, what: &str) -> Result<f64, String> {
    let f = units::parse(from).ok_or_else(|| {
        format!("{what}: the unit '{from}' is not one hsm recognises; give --unit")
    })?;
    let t = units::parse(to)
        .ok_or_else(|| format!("{what}: the unit '{to}' is not one hsm recognises"))?;
    if f.dimension != t.dimension {
        return Err(format!(
            "{what}: '{from}' is {}, '{to}' is {}",
            f.dimension.name(),
            t.dimension.name()
        ));
    }
    Ok(f.si / t.si)
}

/// The `*CURVE` group: definition card, then two (time, value) pairs a card, free
/// format, every number the shortest decimal that reads back exactly.
pub fn curve_cards(
    c: &IsoChannel,
    id: u32,
    time_scale: f64,
    value_scale: f64,
    title: &str,
) -> String {
    let mut out = format!(
        "*CURVE\n$     LCID      NPTS    EXTRAP TITLE\n{id}, {}, 0, {title}\n",
        c.values.len()
    );
    let pts: Vec<(f64, f64)> = c
        .times()
        .iter()
        .zip(&c.values)
        .map(|(t, v)| (t * time_scale, v * value_scale))
        .collect();
    for pair in pts.chunks(2) {
        let cells: Vec<String> = pair.iter().map(|(t, v)| format!("{t:e}, {v:e}")).collect();
        out.push_str(&cells.join(", "));
        out.push('\n');
    }
    out
}

fn import(a: &ImportIsoArgs) -> Result<String, String> {
    let c = read(&a.channel)?;
    if let Some(k) = c.values.iter().position(|v| !v.is_finite()) {
        return Err(format!(
            "{}: sample {} is NOVALUE: a curve needs every point",
            a.channel,
            k + 1
        ));
    }
    let iso_unit = c.unit.as_deref().map(iso_mme::hsm_unit_label);
    let value_scale = match (&iso_unit, &a.unit) {
        (Some(from), Some(to)) => convert(from, to, &a.channel)?,
        (_, None) if iso_unit.is_none() => {
            return Err(format!(
                "{}: the channel states no unit (NOVALUE): give --unit with the unit of its values",
                a.channel
            ));
        }
        _ => 1.0,
    };
    let time_scale = convert("s", &a.time_unit, "--time-unit")?;
    let unit = a.unit.clone().or(iso_unit).unwrap_or_default();
    let title = format!("ISO {} in {unit} vs {}", c.code, a.time_unit);
    Ok(curve_cards(&c, a.curve, time_scale, value_scale, &title))
}

pub fn run(a: ImportIsoArgs) -> ExitCode {
    match import(&a) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("hsm import-iso: {e}");
            ExitCode::from(2)
        }
    }
}
