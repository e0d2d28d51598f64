//! Time histories: the result CSV and measured-data readers (a fixture of our own and
//! the real NBDL head-rotation file, copied into tests/reference with its provenance),
//! the corridor of mean +- k SD against its closed form, peaks, and the SVG picture
//! holding every series, the corridor and the peak label.

mod plot_common;
use hsm::plot::PlotError;
use hsm::plot::canvas::{self, Canvas};
use hsm::plot::corridor::{between, interpolate, mean_sd};
use hsm::plot::history::{Corner, History, Peaks, RUN_COLOURS};
use hsm::plot::series::{Series, Table, read_measured, run_channel};
use plot_common::temp_dir;
use std::path::Path;

fn reference(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/reference")
        .join(name)
}

/// A run folder with springs.csv: S301.force = 100 sin(2 pi t) over t = 0..1 step 0.01
/// (peak +100 at t = 0.25 exactly) and S301.length = 0.4.
fn run_folder(name: &str, amplitude: f64) -> std::path::PathBuf {
    let d = temp_dir(name);
    let mut s = String::from("t [s],S301.length [m],S301.force [N]\n");
    for k in 0..=100 {
        let t = k as f64 * 0.01;
        s.push_str(&format!(
            "{t:e},4e-1,{:e}\n",
            amplitude * (2.0 * std::f64::consts::PI * t).sin()
        ));
    }
    std::fs::write(d.join("springs.csv"), s).unwrap();
    std::fs::write(d.join("bodies.csv"), "t [s],B1.x [m]\n0e0,0e0\n").unwrap();
    d
}

#[test]
fn a_run_channel_is_found_in_its_folder_with_its_units() {
    let d = run_folder("channel", 100.0);
    let (s, unit, tunit) = run_channel(&d, "S301.force").unwrap();
    assert_eq!((unit.as_str(), tunit.as_str()), ("N", "s"));
    assert_eq!(s.t.len(), 101);
    let (t, y) = s.peak(Some(true)).unwrap();
    assert_eq!(t, 0.25);
    assert_eq!(y, 100.0);
    let (t, y) = s.peak(Some(false)).unwrap();
    assert_eq!((t, y), (0.75, -100.0));
    let e = run_channel(&d, "S302.force").unwrap_err();
    assert!(
        e.to_string()
            .contains("no channel S302.force in bodies.csv, springs.csv"),
        "{e}"
    );
}

#[test]
fn a_malformed_result_csv_names_the_line_and_the_column() {
    let d = temp_dir("bad-csv");
    let p = d.join("springs.csv");
    std::fs::write(&p, "t [s],S301.force [N]\n0e0,1e0\n1e-2,1.5e+-3\n").unwrap();
    let e = Table::read(&p).unwrap_err();
    assert_eq!(e.line(), Some(3));
    assert!(
        e.to_string().contains(
            "springs.csv:3: expected a number for S301.force (column 2), found '1.5e+-3'"
        ),
        "{e}"
    );
    std::fs::write(&p, "t [s],S301.force [N]\n0e0\n").unwrap();
    let e = Table::read(&p).unwrap_err();
    assert!(
        e.to_string()
            .contains(":2: expected 2 fields as in the header, found 1"),
        "{e}"
    );
}

#[test]
fn measured_pairs_may_end_early_and_faults_are_located() {
    let d = temp_dir("measured");
    let p = d.join("m.csv");
    std::fs::write(&p, "A,,B,\n0,1,0,3\n1,2,1,4\n2,5,,\n").unwrap();
    let m = read_measured(&p).unwrap();
    assert_eq!(m.len(), 2);
    assert_eq!(
        (m[0].label.as_str(), m[0].t.clone(), m[0].y.clone()),
        ("A", vec![0.0, 1.0, 2.0], vec![1.0, 2.0, 5.0])
    );
    assert_eq!((m[1].label.as_str(), m[1].y.clone()), ("B", vec![3.0, 4.0]));
    std::fs::write(&p, "A,,B,\n0,1,0,3\n1,2,1,\n").unwrap();
    let e = read_measured(&p).unwrap_err();
    assert_eq!(e.line(), Some(3));
    assert!(
        e.to_string()
            .contains("expected both a time and a value for B (columns 3 and 4)"),
        "{e}"
    );
    std::fs::write(&p, "A,,B\n").unwrap();
    let e = read_measured(&p).unwrap_err();
    assert!(
        e.to_string()
            .contains(":1: expected (time, value) column pairs, found 3 columns"),
        "{e}"
    );
    assert!(matches!(
        read_measured(&d.join("none.csv")),
        Err(PlotError::Io { .. })
    ));
}

#[test]
fn the_nbdl_head_rotation_file_reads_with_its_published_peak() {
    // decks/README.md: PID 1635 head rotation about y peaks at 87.6 deg at 164 ms.
    let m = read_measured(&reference("NBDL_15gFrontal_HeadYRotDisp.csv")).unwrap();
    let labels: Vec<&str> = m.iter().map(|s| s.label.as_str()).collect();
    assert_eq!(labels, ["PID 1635", "PID 1636", "PID 1637", "PID 1638"]);
    assert!(
        m.iter()
            .all(|s| s.t.len() == 599 && s.t[0] == 0.0 && s.t[598] == 299.0)
    );
    let (t, y) = m[0].peak(Some(true)).unwrap();
    assert_eq!((t, y), (164.0, 87.62031567));
    // Scaled to model time (s, shifted by the deck's 40 ms start) and radians.
    let s = m[0].clone().scaled(1e-3, -0.040, 1f64.to_radians());
    let (t, y) = s.peak(Some(true)).unwrap();
    assert!((t - 0.124).abs() < 1e-15 && (y - 87.62031567f64.to_radians()).abs() < 1e-15);
    // Corridor of the four: mean +- 1 SD at 164 ms, the sample SD (n - 1), computed
    // independently from the four values 87.62031567, 85.15757117, 80.42843483, 92.35850474.
    let band = mean_sd(&m, 1.0).unwrap();
    let i = band.t.iter().position(|&t| t == 164.0).unwrap();
    println!("corridor at 164 ms: {} .. {}", band.lower[i], band.upper[i]);
    assert!((band.lower[i] - 81.41808351424302).abs() < 1e-11);
    assert!((band.upper[i] - 91.36432969075699).abs() < 1e-11);
    assert_eq!(band.t.len(), 599);
}

#[test]
fn corridors_match_their_closed_forms() {
    let line = |label: &str, a: f64, b: f64| Series {
        label: label.into(),
        t: (0..=10).map(|k| k as f64 * 0.1).collect(),
        y: (0..=10).map(|k| a + b * k as f64 * 0.1).collect(),
    };
    // y = 1 and y = 3: mean 2, sample SD sqrt(2).
    let band = mean_sd(&[line("a", 1.0, 0.0), line("b", 3.0, 0.0)], 2.0).unwrap();
    assert!(
        band.lower
            .iter()
            .all(|y| (y - (2.0 - 2.0 * 2f64.sqrt())).abs() < 1e-15)
    );
    assert!(
        band.upper
            .iter()
            .all(|y| (y - (2.0 + 2.0 * 2f64.sqrt())).abs() < 1e-15)
    );
    assert_eq!(band.t.len(), 11);
    // Between two crossing lines: the lower bound is the smaller one at each time.
    let b = between(&line("up", 0.0, 1.0), &line("down", 1.0, -1.0), "x");
    for (k, t) in b.t.iter().enumerate() {
        assert!((b.lower[k] - t.min(1.0 - t)).abs() < 1e-15);
        assert!((b.upper[k] - t.max(1.0 - t)).abs() < 1e-15);
    }
    // Linear interpolation, and nothing outside the span.
    let l = line("l", 1.0, 2.0);
    assert!((interpolate(&l, 0.55).unwrap() - 2.1).abs() < 1e-15);
    assert_eq!(interpolate(&l, 1.01), None);
}

#[test]
fn the_svg_holds_every_series_the_corridor_and_the_peak() {
    let a = run_channel(&run_folder("svg-a", 100.0), "S301.force")
        .unwrap()
        .0;
    let b = run_channel(&run_folder("svg-b", 60.0), "S301.force")
        .unwrap()
        .0;
    let d = temp_dir("svg");
    let mpath = d.join("measured.csv");
    let mut m = String::from("subject 1,,subject 2,\n");
    for k in 0..=50 {
        let t = k as f64 * 20.0; // ms
        let w = 2.0 * std::f64::consts::PI * t / 1000.0;
        m.push_str(&format!("{t},{},{t},{}\n", 90.0 * w.sin(), 110.0 * w.sin()));
    }
    std::fs::write(&mpath, m).unwrap();
    let measured: Vec<Series> = read_measured(&mpath)
        .unwrap()
        .into_iter()
        .map(|s| s.scaled(1e-3, 0.0, 1.0))
        .collect();
    let band = mean_sd(&measured, 1.0).unwrap();
    let h = History {
        title: "Spring 301 force".into(),
        x_label: "t [s]".into(),
        y_label: "S301.force [N]".into(),
        runs: vec![
            Series {
                label: "run A".into(),
                ..a
            },
            Series {
                label: "run B".into(),
                ..b
            },
        ],
        measured,
        band: Some(band),
        peaks: Peaks::Max,
        x_range: None,
        legend: Corner::UpperRight,
    };
    let path = d.join("force.svg");
    canvas::save(&h, &path, &Canvas::default()).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    for text in [
        "Spring 301 force",
        "S301.force [N]",
        "\nrun A\n",
        "\nrun B\n",
        "\nsubject 1\n",
        "\nsubject 2\n",
        "corridor: mean ± 1 SD of 2 subjects",
        // Peak of run A: +100 at t = 0.25 exactly (four significant digits).
        "100.0 at 0.25",
        "60.00 at 0.25",
    ] {
        assert!(svg.contains(text), "the SVG has no '{text}'");
    }
    // Run A is a polyline of 101 points in its colour (plus its legend sample).
    let colour = RUN_COLOURS[0];
    let stroke = format!(
        "stroke=\"#{:02X}{:02X}{:02X}\"",
        colour.0, colour.1, colour.2
    );
    let run_a = svg
        .lines()
        .filter(|l| l.contains("<polyline") && l.contains(&stroke))
        .map(|l| l.matches(',').count())
        .max()
        .unwrap();
    assert_eq!(run_a, 101, "points of run A's polyline");
    // The corridor is one filled polygon.
    assert_eq!(svg.matches("<polygon").count(), 1);
}

#[test]
fn a_picture_name_must_say_png_or_svg() {
    let h = History {
        title: String::new(),
        x_label: String::new(),
        y_label: String::new(),
        runs: vec![],
        measured: vec![],
        band: None,
        peaks: Peaks::None,
        x_range: None,
        legend: Corner::UpperRight,
    };
    let e = canvas::save(&h, Path::new("plot.jpg"), &Canvas::default()).unwrap_err();
    assert!(
        e.to_string()
            .contains("plot.jpg: the picture file must end in .png or .svg"),
        "{e}"
    );
}

#[test]
fn a_history_spec_brings_runs_and_measured_data_to_one_axis() {
    use hsm::plot::overlay::{CorridorSpec, HistorySpec, Scaling};
    let run = run_folder("spec", 100.0);
    let mut spec = HistorySpec::of_channel("S301.force", &run);
    // The run in ms; the measured file (ms, deg) shifted by -40 ms and scaled by 2.
    spec.run_scaling = Scaling {
        scale: 1.0,
        time_scale: 1000.0,
        shift: 0.0,
    };
    spec.measured = Some(reference("NBDL_15gFrontal_HeadYRotDisp.csv"));
    spec.subjects = vec!["PID 1636".into(), "PID 1635".into()];
    spec.measured_scaling = Scaling {
        scale: 2.0,
        time_scale: 1.0,
        shift: -40.0,
    };
    spec.corridor = CorridorSpec::parse_mean_sd("mean-sd:2").unwrap();
    let h = spec.build().unwrap();
    assert_eq!(h.runs[0].label, run.file_name().unwrap().to_string_lossy());
    assert_eq!(h.runs[0].peak(Some(true)).unwrap(), (250.0, 100.0));
    // s x 1000 is ms (docs/plotting.md, the default axis labels).
    assert_eq!(h.x_label, "t [ms]");
    let labels: Vec<&str> = h.measured.iter().map(|s| s.label.as_str()).collect();
    assert_eq!(labels, ["PID 1636", "PID 1635"], "in the order asked");
    // PID 1635's peak 87.62031567 deg at 164 ms, scaled by 2 and shifted to 124 ms.
    assert_eq!(
        h.measured[1].peak(Some(true)).unwrap(),
        (124.0, 2.0 * 87.62031567)
    );
    assert!(
        h.band
            .as_ref()
            .unwrap()
            .label
            .contains("mean ± 2 SD of 2 subjects")
    );
    // A subject the file does not have, and a corridor without subjects.
    spec.subjects = vec!["PID 9999".into()];
    let e = spec.build().unwrap_err();
    assert!(
        e.to_string().contains(
            "no subject 'PID 9999' (the file has PID 1635, PID 1636, PID 1637, PID 1638)"
        ),
        "{e}"
    );
    assert!(CorridorSpec::parse_mean_sd("mean-sd:-1").is_err());
    let mut lone = HistorySpec::of_channel("S301.force", &run);
    lone.corridor = CorridorSpec::MeanSd(1.0);
    assert!(
        lone.build()
            .unwrap_err()
            .to_string()
            .contains("at least two subjects")
    );
}
