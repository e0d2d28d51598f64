//! Plot file: exact round trip and located reader errors.

mod output_common;
use hsm::output::plotfile::{PlotEnd, PlotWriter, parse_plot_file};
use hsm::output::{PlotFileError, ResultSink, read_plot_file};
use hsm::state::{Due, Termination};
use output_common::*;
use std::path::Path;

fn write(states: &[(u64, Due)], termination: &Termination) -> String {
    let mut w = PlotWriter::new(Vec::new());
    w.begin(&model(), &summary()).unwrap();
    for &(k, due) in states {
        w.record(&state(k), due).unwrap();
    }
    w.finish(&state(0), termination).unwrap();
    String::from_utf8(w.into_inner()).unwrap()
}

fn parse(text: &str) -> Result<hsm::output::PlotFile, PlotFileError> {
    parse_plot_file(text.as_bytes(), Path::new("run.hsp"))
}

fn error_at(text: &str) -> (usize, String) {
    match parse(text).unwrap_err() {
        e @ PlotFileError::Format { .. } => (e.line().unwrap(), e.to_string()),
        e => panic!("expected a format error, got {e}"),
    }
}

#[test]
fn round_trip_is_exact() {
    let no_plot = Due {
        csv: true,
        print: true,
        plot: false,
    };
    let dir = temp_dir("plot-roundtrip");
    let path = dir.join("two_body.hsp");
    let m = model();
    let mut w = PlotWriter::create(&path).unwrap();
    w.begin(&m, &summary()).unwrap();
    let ks = [0u64, 1, 2, 3, 17, 25, 99];
    for &k in &ks {
        w.record(&state(k), ALL).unwrap();
        w.record(&state(k + 1000), no_plot).unwrap(); // never in the file
    }
    w.finish(&state(99), &Termination::Normal).unwrap();
    drop(w);

    let p = read_plot_file(&path).unwrap();
    assert_eq!(p.version, 1);
    assert_eq!(p.title, m.title);
    assert_eq!(p.source, m.source);
    assert_eq!(p.units, m.units);
    assert_eq!(p.bodies.len(), 2);
    assert_eq!(
        (p.bodies[1].id, p.bodies[1].position),
        (102, m.bodies[1].position)
    );
    assert_eq!(p.nodes.len(), 1);
    assert_eq!(
        (p.nodes[0].id, p.nodes[0].body, p.nodes[0].position),
        (201, 102, m.secondary_nodes[0].position)
    );
    assert_eq!(p.springs.len(), 1);
    assert_eq!(p.springs[0].id, 301);
    assert_eq!(p.springs[0].ends, [PlotEnd::Body(101), PlotEnd::Node(201)]);
    assert_eq!(p.plots, m.plots);
    assert_eq!(p.termination, Some(Termination::Normal));
    assert_eq!(p.frames.len(), ks.len());
    for (f, &k) in p.frames.iter().zip(&ks) {
        let s = state(k);
        assert_eq!(f.step, s.step);
        assert_eq!(f.time, s.time);
        for (pose, b) in f.bodies.iter().zip(&s.bodies) {
            assert_eq!(pose.position, b.position);
            assert_eq!(pose.rotation, *b.rotation.quaternion()); // bit-exact, not approximately
        }
        assert_eq!(f.nodes, vec![s.nodes[0].position]);
        assert_eq!(f.spring_forces, vec![s.springs[0].force]);
    }
}

#[test]
fn failure_message_is_the_last_record() {
    let text = write(
        &[(0, ALL)],
        &Termination::Failed("t = 0.1: spring 301 inverted\nstep 1e-5".into()),
    );
    assert!(
        text.ends_with("end failed t = 0.1: spring 301 inverted step 1e-5\n"),
        "{text}"
    );
    let p = parse(&text).unwrap();
    assert_eq!(
        p.termination,
        Some(Termination::Failed(
            "t = 0.1: spring 301 inverted step 1e-5".into()
        ))
    );
    assert_eq!(p.frames.len(), 1);
}

#[test]
fn a_file_without_end_record_reads_as_unterminated() {
    let text = write(&[(0, ALL), (1, ALL)], &Termination::Normal);
    let cut = text.strip_suffix("end normal\n").unwrap();
    let p = parse(cut).unwrap();
    assert_eq!(p.frames.len(), 2);
    assert_eq!(p.termination, None);
}

/// Line number (1-based) of the first line of `text` that starts with `prefix`.
fn line_of(text: &str, prefix: &str) -> usize {
    text.lines().position(|l| l.starts_with(prefix)).unwrap() + 1
}

#[test]
fn truncated_frame_names_the_line_and_what_was_expected() {
    let text = write(&[(0, ALL), (1, ALL)], &Termination::Normal);
    // Cut the file just after the second frame's first body line.
    let second = text.match_indices("frame ").nth(1).unwrap().0;
    let after_b = second + text[second..].find("\nb 101 ").unwrap() + 1;
    let end_of_b = after_b + text[after_b..].find('\n').unwrap() + 1;
    let cut = &text[..end_of_b];
    let lines = cut.lines().count();
    let (line, msg) = error_at(cut);
    assert_eq!(line, lines + 1, "{msg}");
    assert!(msg.starts_with("run.hsp:"), "{msg}");
    assert!(msg.contains("expected 'b 102"), "{msg}");
    assert!(msg.contains("found end of file"), "{msg}");
    let frame_line = cut
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("frame "))
        .nth(1)
        .unwrap()
        .0
        + 1;
    assert!(
        msg.contains(&format!("starts at line {frame_line}")),
        "{msg}"
    );
}

#[test]
fn bad_number_names_the_line_and_the_field() {
    let text = write(&[(0, ALL)], &Termination::Normal);
    let n = line_of(&text, "s 301 ");
    let bad: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == n {
                "s 301 1.5e+-3\n".to_string()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let (line, msg) = error_at(&bad);
    assert_eq!(line, n);
    assert!(
        msg.contains("expected a number for spring 301 force, found '1.5e+-3'"),
        "{msg}"
    );
}

#[test]
fn wrong_version_is_refused_on_line_1() {
    let text =
        write(&[(0, ALL)], &Termination::Normal).replacen("hsm-plot-file 1", "hsm-plot-file 2", 1);
    let (line, msg) = error_at(&text);
    assert_eq!(line, 1);
    assert!(msg.contains("unsupported format version 2"), "{msg}");
    let (line, msg) = error_at("t [s],B101.x [m]\n");
    assert_eq!(line, 1);
    assert!(msg.contains("expected 'hsm-plot-file 1'"), "{msg}");
}

#[test]
fn records_out_of_header_order_are_refused() {
    let text = write(&[(0, ALL)], &Termination::Normal);
    let n = line_of(&text, "b 102 ");
    let swapped = text.replacen("\nb 102 ", "\nb 103 ", 1);
    let (line, msg) = error_at(&swapped);
    assert_eq!(line, n);
    assert!(
        msg.contains("expected body 102 (header order), found body 103"),
        "{msg}"
    );
}

#[test]
fn wrong_field_count_and_trailing_garbage_are_located() {
    let text = write(&[(0, ALL)], &Termination::Normal);
    let n = line_of(&text, "body 102 ");
    let short = text.replacen("body 102 0e0 0e0 5e-1", "body 102 0e0 0e0", 1);
    let (line, msg) = error_at(&short);
    assert_eq!(line, n);
    assert!(
        msg.contains("expected 4 fields after 'body' (id x y z), found 3"),
        "{msg}"
    );

    let extra = format!("{text}frame 1 0e0\n");
    let (line, msg) = error_at(&extra);
    assert_eq!(line, text.lines().count() + 1);
    assert!(
        msg.contains("expected end of file after the 'end' record"),
        "{msg}"
    );
}

#[test]
fn missing_file_is_an_io_error_naming_it() {
    let e = read_plot_file(Path::new("/nonexistent/dir/x.hsp")).unwrap_err();
    assert!(matches!(e, PlotFileError::Io { .. }));
    assert!(e.to_string().starts_with("/nonexistent/dir/x.hsp: "), "{e}");
}
