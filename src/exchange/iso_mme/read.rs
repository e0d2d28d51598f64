//! Reading ISO-MME: a channel file (`<test>.001`), or a channel of a test named by its
//! code through the test's `.mme` and `Channel/<test>.chn`. Every fault names the file
//! and line and what was expected.

use super::{IsoChannel, NO_VALUE};
use std::path::{Path, PathBuf};

/// `name :value` of a header line, or `None` for a sample line.
fn field(line: &str) -> Option<(&str, &str)> {
    let (name, value) = line.split_once(':')?;
    let name = name.trim();
    // A sample is a number (or NOVALUE): no header name looks like one.
    if name.is_empty() || name.parse::<f64>().is_ok() {
        return None;
    }
    Some((name, value.trim()))
}

fn read_text(path: &Path) -> Result<String, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    // ISO-MME files are ASCII; older ones ISO 8859-1: a byte that is not UTF-8 is
    // read as Latin-1 (every byte is a character there).
    Ok(match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&b| b as char).collect(),
    })
}

/// Whether `path` looks like an ISO-MME channel file: its extension is three digits,
/// or its first line is the `Channel code` field.
pub fn is_channel_file(path: &Path) -> bool {
    let digits = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.len() == 3 && e.chars().all(|c| c.is_ascii_digit()));
    digits || first_field_is(path, "Channel code")
}

/// Whether `path` is an ISO-MME test header (`.mme`).
pub fn is_test_header(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("mme"))
}

fn first_field_is(path: &Path, name: &str) -> bool {
    use std::io::BufRead;
    let Ok(f) = std::fs::File::open(path) else {
        return false;
    };
    let mut first = String::new();
    if std::io::BufReader::new(f).read_line(&mut first).is_err() {
        return false;
    }
    field(first.trim_start_matches('\u{feff}')).is_some_and(|(n, _)| n == name)
}

/// Reads one channel file.
pub fn read_channel(path: &Path) -> Result<IsoChannel, String> {
    let text = read_text(path)?;
    let text = text.trim_start_matches('\u{feff}');
    let at = |line: usize, what: String| format!("{}:{line}: {what}", path.display());
    let mut header: Vec<(String, String, usize)> = vec![];
    let mut values = vec![];
    let mut data_line = None;
    for (k, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        if data_line.is_none()
            && let Some((n, v)) = field(line)
        {
            header.push((n.to_string(), v.to_string(), k + 1));
            continue;
        }
        data_line.get_or_insert(k + 1);
        if line == NO_VALUE {
            values.push(f64::NAN);
            continue;
        }
        values.push(line.parse::<f64>().map_err(|_| {
            at(
                k + 1,
                format!("expected a sample (a number or NOVALUE), found '{line}'"),
            )
        })?);
    }
    let get = |name: &str| {
        header
            .iter()
            .find(|(n, _, _)| n.eq_ignore_ascii_case(name))
            .map(|(_, v, l)| (v.as_str(), *l))
    };
    let missing = |name: &str| {
        format!(
            "{}: no '{name}' field in the channel header (ISO/TS 13499 requires it)",
            path.display()
        )
    };
    let text_of = |name: &str| {
        get(name)
            .map(|(v, _)| v.to_string())
            .filter(|v| v != NO_VALUE && !v.is_empty())
    };
    let number = |name: &str| -> Result<f64, String> {
        let (v, l) = get(name).ok_or_else(|| missing(name))?;
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| at(l, format!("{name}: expected a number, found '{v}'")))
    };
    let code = text_of("Channel code").ok_or_else(|| missing("Channel code"))?;
    let interval = number("Sampling interval")?;
    if interval <= 0.0 {
        return Err(at(
            get("Sampling interval").map_or(0, |g| g.1),
            format!("Sampling interval: expected a positive number, found {interval}"),
        ));
    }
    let first = number("Time of first sample")?;
    if let Some((v, l)) = get("Number of samples") {
        let n: usize = v.parse().map_err(|_| {
            at(
                l,
                format!("Number of samples: expected a count, found '{v}'"),
            )
        })?;
        if n != values.len() {
            return Err(at(
                l,
                format!(
                    "Number of samples says {n}, the file holds {} samples",
                    values.len()
                ),
            ));
        }
    }
    Ok(IsoChannel {
        name: text_of("Name of the channel").unwrap_or_default(),
        lab_code: text_of("Laboratory channel code").unwrap_or_default(),
        unit: text_of("Unit"),
        reference: text_of("Reference system"),
        code,
        interval,
        first,
        values,
    })
}

/// The channel files a test header `.mme` lists, in the channel list's order, with
/// their codes: `Channel/<stem>.chn`'s `Name of channel NNN : CODE / name` lines.
pub fn test_channels(mme: &Path) -> Result<Vec<(String, PathBuf)>, String> {
    let stem = mme
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let dir = mme.parent().unwrap_or(Path::new(".")).join("Channel");
    let chn = ["chn", "CHN"]
        .iter()
        .map(|e| dir.join(format!("{stem}.{e}")))
        .find(|p| p.is_file())
        .ok_or_else(|| {
            format!(
                "{}: no channel list {} next to it (an ISO-MME test keeps it in Channel/)",
                mme.display(),
                dir.join(format!("{stem}.chn")).display()
            )
        })?;
    let text = read_text(&chn)?;
    let mut out = vec![];
    for (k, line) in text.lines().enumerate() {
        let Some((name, value)) = field(line.trim()) else {
            continue;
        };
        let Some(num) = name.strip_prefix("Name of channel ") else {
            continue;
        };
        let num = num.trim();
        if num.is_empty() || !num.chars().all(|c| c.is_ascii_digit()) {
            return Err(format!(
                "{}:{}: expected 'Name of channel NNN', found '{name}'",
                chn.display(),
                k + 1
            ));
        }
        let code = value
            .split(['/', ' '])
            .next()
            .unwrap_or("")
            .trim()
            .to_string();
        out.push((code, dir.join(format!("{stem}.{num:0>3}"))));
    }
    Ok(out)
}

/// The channel of the test `mme` whose code is `code` (the first, if several are).
pub fn read_test_channel(mme: &Path, code: &str) -> Result<IsoChannel, String> {
    let list = test_channels(mme)?;
    match list.iter().find(|(c, _)| c == code) {
        Some((_, f)) => read_channel(f),
        None => Err(format!(
            "{}: no channel {code} (channels: {})",
            mme.display(),
            list.iter()
                .map(|(c, _)| c.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}
