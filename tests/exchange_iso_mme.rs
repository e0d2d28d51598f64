//! ISO-MME (ISO/TS 13499) test folders (src/exchange/iso_mme/): the layout of the
//! published sample files (a header line is a field name padded to 28 characters, a
//! colon and the value; the channel list's `Name of channel NNN : CODE / name`;
//! ISO/TS 13499 RED A, and the sample test of the pyisomme project,
//! github.com/jonaskeller14/pyisomme, data/tests/ascii), channel codes (RED B), SI
//! values from the run's unit labels and SAE J211 axes (x forward, y right, z down:
//! the deck's y and z change sign). Closed forms: the DRI step deck's seat is driven at
//! 10 g = 98.0665 m/s^2 up, which J211 writes as -98.0665 along Z; 1 mm/ms^2 is
//! 1000 m/s^2; a curve rated against itself rates 1.

use hsm::exchange::iso_mme::codes::Occupant;
use hsm::exchange::iso_mme::from_run::{ExportOptions, channels_of_tables};
use hsm::exchange::iso_mme::read::{read_channel, read_test_channel, test_channels};
use hsm::exchange::iso_mme::write::channel_text;
use hsm::exchange::iso_mme::{IsoChannel, NAME_WIDTH};
use hsm::plot::series::Table;
use std::path::{Path, PathBuf};
use std::process::Command;

fn temp_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("hsm-iso-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn hsm(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hsm"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs decks/dri_step.hsm into `dir/run` and exports it to `dir/iso/dri` with the
/// occupant mass B2 mapped to the head.
fn dri_step_iso(dir: &Path) -> (PathBuf, PathBuf) {
    let deck = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/dri_step.hsm");
    let run = dir.join("run");
    let o = hsm(&[
        "run",
        deck.to_str().unwrap(),
        "-q",
        "-o",
        run.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let iso = dir.join("iso/dri");
    let o = hsm(&[
        "export",
        run.to_str().unwrap(),
        "--iso-mme",
        iso.to_str().unwrap(),
        "--iso-map",
        "B2=HEAD0000",
        "--iso-occupant",
        "VH",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("dri.mme"));
    (run, iso.join("dri.mme"))
}

/// The channel whose laboratory channel code (the hsm name) is `name`.
fn by_lab_code(mme: &Path, name: &str) -> IsoChannel {
    test_channels(mme)
        .unwrap()
        .iter()
        .map(|(_, f)| read_channel(f).unwrap())
        .find(|c| c.lab_code == name)
        .unwrap_or_else(|| panic!("no channel {name}"))
}

#[test]
fn dri_step_run_round_trips_through_iso_mme() {
    let dir = temp_dir("round-trip");
    let (run, mme) = dri_step_iso(&dir);
    let bodies = Table::read(&run.join("bodies.csv")).unwrap();
    let (az, unit) = bodies.channel("B2.az").unwrap();
    assert_eq!(unit, "m/s^2");
    // The mapped head channel, by its code: Z changes sign (J211 z is down), the
    // samples read back exactly (shortest round-trip decimals).
    let head = read_test_channel(&mme, "11HEAD0000VHACZ0").unwrap();
    assert_eq!(head.lab_code, "B2.az");
    assert_eq!(head.unit.as_deref(), Some("m/(s*s)"));
    assert_eq!(head.values.len(), az.y.len());
    for (i, y) in head.values.iter().zip(&az.y) {
        assert_eq!(*i, -*y);
    }
    let dt = az.t[1] - az.t[0];
    assert!(
        (head.interval - dt).abs() < 1e-12 * dt.max(1.0),
        "{}",
        head.interval
    );
    assert_eq!(head.first, az.t[0]);
    // Resultant of the mapped body: |az| (ax = ay = 0: the other DOFs are fixed).
    let r = read_test_channel(&mme, "11HEAD0000VHACR0").unwrap();
    for (r, y) in r.values.iter().zip(&az.y) {
        assert!((r - y.abs()).abs() <= 1e-12 * y.abs().max(1.0));
    }
    // The seat, unmapped (generic location 00000000): driven at 10 g up.
    let seat = by_lab_code(&mme, "B1.az");
    assert_eq!(seat.code, "1100000000VHACZ0");
    let mid = seat.values[seat.values.len() / 2];
    assert!((mid + 10.0 * 9.80665).abs() < 1e-9, "{mid}");
    // The channel list counts the files written.
    let chn = std::fs::read_to_string(mme.parent().unwrap().join("Channel/dri.chn")).unwrap();
    let n = test_channels(&mme).unwrap().len();
    assert!(
        chn.contains(&format!("Number of channels          :{n}\n")),
        "{chn}"
    );
    assert!(
        mme.parent()
            .unwrap()
            .join(format!("Channel/dri.{n:03}"))
            .is_file()
    );
    assert!(
        !mme.parent()
            .unwrap()
            .join(format!("Channel/dri.{:03}", n + 1))
            .exists()
    );
    // Exported again to the same folder with fewer channels: no stale channel files.
    let o = hsm(&[
        "export",
        run.to_str().unwrap(),
        "--iso-mme",
        mme.parent().unwrap().to_str().unwrap(),
        "--iso-map",
        "B2=HEAD0000",
        "--iso-mapped-only",
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let files = std::fs::read_dir(mme.parent().unwrap().join("Channel"))
        .unwrap()
        .count();
    let listed = test_channels(&mme).unwrap().len();
    assert!(listed < n);
    assert_eq!(files, listed + 1, "channel files and the .chn");
}

#[test]
fn written_channel_header_follows_the_published_layout() {
    let c = IsoChannel {
        code: "11NECKUP00VHFOZ0".into(),
        name: "hsm XS1.fz".into(),
        lab_code: "XS1.fz".into(),
        unit: Some("N".into()),
        reference: Some("local".into()),
        interval: 1e-4,
        first: -0.01,
        values: vec![0.0, 2.5, -1.25, f64::NAN],
    };
    let text = channel_text(&c, '1');
    let lines: Vec<&str> = text.lines().collect();
    let header = &lines[..lines.len() - 4];
    for l in header {
        assert_eq!(l.find(':'), Some(NAME_WIDTH), "{l}");
    }
    let names: Vec<&str> = header.iter().map(|l| l[..NAME_WIDTH].trim_end()).collect();
    // The fields of the published sample channel file, in its order (ISO/TS 13499).
    let order = [
        "Channel code",
        "Laboratory channel code",
        "Customer channel code",
        "Reference channel",
        "Test object number",
        "Name of the channel",
        "Location",
        "Direction",
        "Channel frequency class",
        "Unit",
        "Reference system",
        "Sampling interval",
        "Time of first sample",
        "Number of samples",
        "First global maximum value",
        "Time of maximum value",
        "First global minimum value",
        "Time of minimum value",
        "Dimension",
        "Data status",
    ];
    assert_eq!(names, order);
    assert_eq!(header[13], "Number of samples           :4");
    assert_eq!(header[14], "First global maximum value  :2.5E0");
    assert_eq!(header[15], "Time of maximum value       :-9.9E-3");
    assert_eq!(
        &lines[lines.len() - 4..],
        ["0E0", "2.5E0", "-1.25E0", "NOVALUE"]
    );
    // And it reads back.
    let dir = temp_dir("layout");
    let f = dir.join("t.001");
    std::fs::write(&f, &text).unwrap();
    let back = read_channel(&f).unwrap();
    assert_eq!(back.values[..3], c.values[..3]);
    assert!(back.values[3].is_nan());
    assert_eq!((back.interval, back.first), (1e-4, -0.01));
}

/// A test folder typed from the published layout (not written by hsm): CRLF line
/// ends, fields hsm does not use, a lower-case extension for the channel list, a
/// channel named in the list by code and name.
#[test]
fn a_test_folder_in_the_published_layout_is_read() {
    let dir = temp_dir("fixture");
    std::fs::create_dir_all(dir.join("Channel")).unwrap();
    let mme = dir.join("T1.mme");
    std::fs::write(
        &mme,
        "Data format                 :ISO-MME\r\nVersion                     :1.6\r\nTest number                 :T1\r\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("Channel/T1.chn"),
        "Instrumentation standard    :SAEJ211\r\nNumber of channels          :2\r\nName of channel 001         :11HEAD0000H3ACXA / Head acceleration X\r\nName of channel 002         :10SLED000000ACXD / Sled acceleration X\r\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("Channel/T1.002"),
        "Channel code                :10SLED000000ACXD\r\nTransducer type             :NOVALUE\r\nPre-filter type             :2000\r\nUnit                        :g\r\nSampling interval           :0.0005\r\nTime of first sample        :-0.001\r\nNumber of samples           :4\r\n0\r\n-1.5\r\n-3.0E+0\r\n-1.5\r\n",
    )
    .unwrap();
    let c = read_test_channel(&mme, "10SLED000000ACXD").unwrap();
    assert_eq!(c.values, [0.0, -1.5, -3.0, -1.5]);
    assert_eq!(c.unit.as_deref(), Some("g"));
    assert_eq!(c.times(), [-0.001, -0.0005, 0.0, 0.0005]);
    // hsm-plot's measured reader takes the channel file too, named by its code.
    let m = hsm::plot::series::read_measured(&dir.join("Channel/T1.002")).unwrap();
    assert_eq!(m.len(), 1);
    assert_eq!(m[0].label, "10SLED000000ACXD");
    assert_eq!(m[0].t, [-0.001, -0.0005, 0.0, 0.0005]);
    assert_eq!(m[0].y, [0.0, -1.5, -3.0, -1.5]);
    // A missing channel names the codes there are; a channel file missing.
    let e = read_test_channel(&mme, "11HEAD0000H3ACZA").unwrap_err();
    assert!(e.contains("11HEAD0000H3ACXA, 10SLED000000ACXD"), "{e}");
    let e = read_test_channel(&mme, "11HEAD0000H3ACXA").unwrap_err();
    assert!(e.contains("T1.001"), "{e}");
    // A sample count that disagrees is an error at its line.
    let f = dir.join("Channel/T1.002");
    let text = std::fs::read_to_string(&f)
        .unwrap()
        .replace(":4\r\n", ":5\r\n");
    std::fs::write(&f, text).unwrap();
    let e = read_channel(&f).unwrap_err();
    assert!(e.contains("T1.002:7:") && e.contains("says 5"), "{e}");
}

fn table(dir: &Path, name: &str, text: &str) -> Table {
    let f = dir.join(name);
    std::fs::write(&f, text).unwrap();
    Table::read(&f).unwrap()
}

#[test]
fn units_come_from_the_labels_and_unknown_ones_are_refused() {
    let dir = temp_dir("units");
    let opt = ExportOptions {
        occupant: Occupant::default(),
        map: vec![("B1".into(), "HEAD0000".into())],
        mapped_only: true,
    };
    // 1 mm/ms^2 = 1e-3 m / 1e-6 s^2 = 1000 m/s^2; 1 ms = 1e-3 s; 1 kN*mm = 1 N*m.
    let t = table(
        &dir,
        "mm.csv",
        "t [ms],B1.ax [mm/ms^2],B1.ay [mm/ms^2],B1.mx [kN*mm]\n0,1,2,3\n0.5,-1,4,5\n",
    );
    let run = channels_of_tables(&[t], &opt).unwrap();
    let ax = &run.channels[0];
    assert_eq!(ax.code, "11HEAD000000ACX0");
    assert_eq!(ax.values, [1000.0, -1000.0]);
    assert_eq!(run.channels[1].values, [-2000.0, -4000.0]);
    assert_eq!(run.channels[2].values, [3.0, 5.0]);
    assert_eq!(run.channels[2].unit.as_deref(), Some("Nm"));
    assert!((ax.interval - 5e-4).abs() < 1e-18);
    // A deck without *UNITS: the labels are letters; the export asks for units.
    let t = table(&dir, "bare.csv", "t [T],B1.ax [L/T^2]\n0,1\n1,2\n");
    let e = channels_of_tables(&[t], &opt).unwrap_err();
    assert!(e.contains("bare.csv") && e.contains("*UNITS"), "{e}");
    // Sampling that changes interval cannot be one ISO-MME channel.
    let t = table(
        &dir,
        "uneven.csv",
        "t [s],B1.ax [m/s^2]\n0,1\n0.1,2\n0.3,3\n",
    );
    let e = channels_of_tables(&[t], &opt).unwrap_err();
    assert!(e.contains("row 3") && e.contains("interval"), "{e}");
    // A mapped item that is not in the run.
    let t = table(&dir, "ok.csv", "t [s],B2.ax [m/s^2]\n0,1\n0.1,2\n");
    let e = channels_of_tables(&[t], &opt).unwrap_err();
    assert!(e.contains("B1"), "{e}");
}

#[test]
fn import_iso_prints_the_channel_as_curve_cards_in_deck_units() {
    let dir = temp_dir("import");
    let f = dir.join("P.001");
    std::fs::write(
        &f,
        "Channel code                :10SLED000000ACX0\nUnit                        :m/(s*s)\nSampling interval           :0.001\nTime of first sample        :0\nNumber of samples           :3\n0\n9.80665\n19.6133\n",
    )
    .unwrap();
    let o = hsm(&[
        "import-iso",
        f.to_str().unwrap(),
        "--curve",
        "4",
        "--time-unit",
        "ms",
        "--unit",
        "g",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "*CURVE");
    assert!(lines[2].starts_with("4, 3, 0, "), "{text}");
    let nums: Vec<f64> = lines[3..]
        .iter()
        .flat_map(|l| l.split(',').map(|x| x.trim().parse::<f64>().unwrap()))
        .collect();
    let want = [0.0, 0.0, 1.0, 1.0, 2.0, 2.0];
    for (n, w) in nums.iter().zip(want) {
        assert!((n - w).abs() < 1e-12, "{nums:?}");
    }
    assert_eq!(nums.len(), 6);
    // The cards read as a deck's curve: the deck reader checks them.
    let deck = dir.join("curve.hsm");
    std::fs::write(
        &deck,
        format!("*TITLE\nimported pulse\n*UNITS\nm         kg        ms        N\n*CONTROL\n       2.0      1E-3\n        0.        0.        0.\n*PRIMARY NODE\n         1        0.        0.        0.        1.    111111\n        1.        1.        1.\n{text}"),
    )
    .unwrap();
    let o = hsm(&["check", deck.to_str().unwrap()]);
    assert!(
        o.status.success(),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn rating_a_run_channel_against_its_own_iso_channel_rates_one() {
    let dir = temp_dir("rate");
    let (run, mme) = dri_step_iso(&dir);
    // The spring's force is a scalar (no change of axes) in N either way: the ISO
    // channel file is the run's curve, and a curve rated against itself rates 1.
    let file = test_channels(&mme)
        .unwrap()
        .into_iter()
        .find(|(_, f)| read_channel(f).unwrap().lab_code == "S1.force")
        .unwrap()
        .1;
    let o = hsm(&[
        "rate",
        run.to_str().unwrap(),
        "--channel",
        "S1.force",
        "--measured",
        file.to_str().unwrap(),
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{out}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let row = out
        .lines()
        .find(|l| l.starts_with("1100000000VHFO00"))
        .unwrap();
    let rating: f64 = row.split_whitespace().nth(5).unwrap().parse().unwrap();
    assert_eq!(rating, 1.0, "{out}");
}

/// An independent reader: the pyisomme Python package (PyPI), when it is installed.
#[test]
fn pyisomme_reads_the_exported_test_folder() {
    let probe = Command::new("python3")
        .args(["-c", "import pyisomme"])
        .output();
    if !probe.is_ok_and(|o| o.status.success()) {
        eprintln!("skipped: the pyisomme Python package is not installed (pip install pyisomme)");
        return;
    }
    let dir = temp_dir("pyisomme");
    let (run, mme) = dri_step_iso(&dir);
    let script = format!(
        "import pyisomme\nm = pyisomme.Isomme().read(r'{}')\nc = m.get_channel('11HEAD0000VHACZ0')\nprint(len(c.data), float(c.data.index[1] - c.data.index[0]), float(c.data.values[len(c.data) // 2].item()), c.unit)\n",
        mme.display()
    );
    let o = Command::new("python3")
        .args(["-c", &script])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    let f: Vec<&str> = out.split_whitespace().collect();
    let az = Table::read(&run.join("bodies.csv"))
        .unwrap()
        .channel("B2.az")
        .unwrap()
        .0;
    assert_eq!(f[0].parse::<usize>().unwrap(), az.y.len(), "{out}");
    let dt = az.t[1] - az.t[0];
    assert!(
        (f[1].parse::<f64>().unwrap() - dt).abs() < 1e-9 * dt,
        "{out}"
    );
    let mid: f64 = f[2].parse().unwrap();
    assert!(
        (mid + az.y[az.y.len() / 2]).abs() <= 1e-12 * mid.abs().max(1.0),
        "{out}"
    );
}
