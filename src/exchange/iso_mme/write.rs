//! Writing an ISO-MME test folder: `<dir>/<test>.mme`, `<dir>/Channel/<test>.chn` and
//! `<dir>/Channel/<test>.NNN`, one per channel (docs/exchange.md, ISO-MME).

use super::{IsoChannel, NO_VALUE, header_line};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What the test header `.mme` says of the test.
#[derive(Debug, Clone, PartialEq)]
pub struct TestHeader {
    /// "Test number": also the stem of every file of the folder.
    pub number: String,
    /// "Test type".
    pub test_type: String,
    /// "Comments" lines (one field each).
    pub comments: Vec<String>,
}

fn or_novalue(s: &str) -> &str {
    if s.trim().is_empty() { NO_VALUE } else { s }
}

/// The `.mme` text.
pub fn mme_text(h: &TestHeader) -> String {
    let mut out = String::new();
    for (name, value) in [
        ("Data format", "ISO-MME"),
        ("Version", "1.6"),
        ("Test number", h.number.as_str()),
        ("Test type", or_novalue(&h.test_type)),
        ("Laboratory name", "hsm (simulation)"),
        ("Number of test objects", "1"),
    ] {
        let _ = writeln!(out, "{}", header_line(name, value));
    }
    for c in &h.comments {
        let _ = writeln!(out, "{}", header_line("Comments", or_novalue(c)));
    }
    out
}

/// The `.chn` text: the channels, numbered from 001 in the order given.
pub fn chn_text(channels: &[IsoChannel]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}",
        header_line(
            "Instrumentation standard",
            "SAE J211 sign convention (simulation)"
        )
    );
    let _ = writeln!(
        out,
        "{}",
        header_line("Number of channels", &channels.len().to_string())
    );
    for (k, c) in channels.iter().enumerate() {
        let _ = writeln!(
            out,
            "{}",
            header_line(
                &format!("Name of channel {:03}", k + 1),
                &format!("{} / {}", c.code, c.name)
            )
        );
    }
    out
}

/// A sample as written: the shortest decimal that reads back to the same f64.
fn sample(v: f64) -> String {
    if v.is_finite() {
        format!("{v:E}")
    } else {
        NO_VALUE.into()
    }
}

/// The largest (`max`) or smallest sample and its time, NaNs skipped, the first on
/// a tie.
fn extreme(c: &IsoChannel, max: bool) -> Option<(f64, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (k, &v) in c.values.iter().enumerate() {
        let better = match best {
            None => true,
            Some((_, b)) => (max && v > b) || (!max && v < b),
        };
        if !v.is_nan() && better {
            best = Some((k, v));
        }
    }
    best.map(|(k, v)| (v, c.first + k as f64 * c.interval))
}

/// The text of one channel file: header, then the samples.
pub fn channel_text(c: &IsoChannel, test_object: char) -> String {
    let mut out = String::new();
    let code = c.code.as_str();
    let dimension = code.get(12..14).unwrap_or(NO_VALUE);
    let direction = code.get(14..15).unwrap_or(NO_VALUE);
    let max = extreme(c, true);
    let min = extreme(c, false);
    let opt = |x: Option<f64>| x.map_or(NO_VALUE.to_string(), sample);
    let fields: Vec<(&str, String)> = vec![
        ("Channel code", c.code.clone()),
        (
            "Laboratory channel code",
            or_novalue(&c.lab_code).to_string(),
        ),
        ("Customer channel code", NO_VALUE.into()),
        ("Reference channel", "implicit".into()),
        ("Test object number", test_object.to_string()),
        ("Name of the channel", or_novalue(&c.name).to_string()),
        ("Location", code.get(2..12).unwrap_or(NO_VALUE).to_string()),
        ("Direction", direction.to_string()),
        ("Channel frequency class", NO_VALUE.into()),
        ("Unit", c.unit.clone().unwrap_or_else(|| NO_VALUE.into())),
        (
            "Reference system",
            c.reference.clone().unwrap_or_else(|| NO_VALUE.into()),
        ),
        ("Sampling interval", sample(c.interval)),
        ("Time of first sample", sample(c.first)),
        ("Number of samples", c.values.len().to_string()),
        ("First global maximum value", opt(max.map(|m| m.0))),
        ("Time of maximum value", opt(max.map(|m| m.1))),
        ("First global minimum value", opt(min.map(|m| m.0))),
        ("Time of minimum value", opt(min.map(|m| m.1))),
        ("Dimension", dimension.to_string()),
        ("Data status", "ok".into()),
    ];
    for (name, value) in fields {
        let _ = writeln!(out, "{}", header_line(name, &value));
    }
    for &v in &c.values {
        let _ = writeln!(out, "{}", sample(v));
    }
    out
}

/// Writes the test folder `dir` (created); returns the `.mme` file's path.
pub fn write_test(
    dir: &Path,
    header: &TestHeader,
    channels: &[IsoChannel],
    test_object: char,
) -> Result<PathBuf, String> {
    if channels.len() > 999 {
        return Err(format!(
            "{} channels: an ISO-MME test folder numbers at most 999 (give --iso-mapped-only, or fewer output requests)",
            channels.len()
        ));
    }
    let io = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
    let chan_dir = dir.join("Channel");
    std::fs::create_dir_all(&chan_dir).map_err(|e| io(&chan_dir, e))?;
    // Channel files of an earlier export to the same folder would outlive a shorter
    // channel list: remove `<test>.NNN` first.
    let prefix = format!("{}.", header.number);
    for e in std::fs::read_dir(&chan_dir).map_err(|e| io(&chan_dir, e))? {
        let p = e.map_err(|e| io(&chan_dir, e))?.path();
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
        let stale = name
            .as_deref()
            .and_then(|n| n.strip_prefix(&prefix))
            .is_some_and(|x| x.len() == 3 && x.chars().all(|c| c.is_ascii_digit()));
        if stale {
            std::fs::remove_file(&p).map_err(|e| io(&p, e))?;
        }
    }
    let mme = dir.join(format!("{}.mme", header.number));
    std::fs::write(&mme, mme_text(header)).map_err(|e| io(&mme, e))?;
    let chn = chan_dir.join(format!("{}.chn", header.number));
    std::fs::write(&chn, chn_text(channels)).map_err(|e| io(&chn, e))?;
    for (k, c) in channels.iter().enumerate() {
        let f = chan_dir.join(format!("{}.{:03}", header.number, k + 1));
        std::fs::write(&f, channel_text(c, test_object)).map_err(|e| io(&f, e))?;
    }
    Ok(mme)
}
