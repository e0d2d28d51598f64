//! `hsm filter` as a user meets it: the measured NBDL layout and hsm's table layout,
//! time units from the header or the flag, chosen columns, resampling, and located
//! errors with exit status 2. The filtered values are checked against the library's
//! `cfc_filter` (itself tested against SAE J211-1's closed forms in
//! tests/yardstick_filter.rs) and against two properties of a unit-DC-gain low-pass:
//! the record's sum (delta-V of an acceleration) is kept, its roughness is removed.

use hsm::plot::series::{Table, read_measured};
use hsm::yardsticks::filter::cfc_filter;
use hsm::yardsticks::resample;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn hsm() -> Command {
    Command::new(env!("CARGO_BIN_EXE_hsm"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hsm-filter-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn nbdl_t1z(dir: &Path) -> PathBuf {
    // A copy of ../shared/data/nbdl_15g_frontal's file (a clean clone has no ../shared).
    let src =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference/NBDL_15gFrontal_T1ZAccel.csv");
    let to = dir.join("T1ZAccel.csv");
    std::fs::copy(&src, &to).unwrap();
    to
}

fn filter(args: &[&str], input: &Path) -> Output {
    hsm().arg("filter").arg(input).args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A table CSV `t [<unit>],a [g],b [g]` with a sine plus spikes in a and a ramp in b.
fn write_table(path: &Path, unit: &str, step: f64, times: impl Fn(usize) -> f64) {
    let mut s = format!("t [{unit}],a [g],b [g]\n");
    for i in 0..2000 {
        let t = times(i);
        let a = (2.0 * std::f64::consts::PI * 20.0 * t * step).sin()
            + if i % 97 == 0 { 5.0 } else { 0.0 };
        s.push_str(&format!("{t:e},{a:e},{:e}\n", 0.25 * i as f64));
    }
    std::fs::write(path, s).unwrap();
}

#[test]
fn nbdl_t1_z_at_cfc_60_keeps_the_pair_layout_its_sum_and_loses_its_spikes() {
    // ../shared/data/README.md: T1 z is raw and spiky, to be filtered at CFC 60.
    // 0.5 ms step = 2000 Hz >= 600 Hz (10 x CFC).
    let dir = scratch("nbdl");
    let input = nbdl_t1z(&dir);
    let before = std::fs::read_to_string(&input).unwrap();
    let o = filter(&["--cfc", "60", "--time-unit", "ms"], &input);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = dir.join("T1ZAccel_cfc60.csv");
    assert!(out.is_file(), "default output beside the input");
    assert_eq!(std::fs::read_to_string(&input).unwrap(), before);
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(text.lines().next(), before.lines().next(), "header kept");
    let raw = read_measured(&input).unwrap();
    let got = read_measured(&out).unwrap();
    assert_eq!(got.len(), 4);
    for (r, g) in raw.iter().zip(&got) {
        assert_eq!((&r.label, &r.t), (&g.label, &g.t));
        assert_eq!(g.y, cfc_filter(&r.y, 5e-4, 60.0).unwrap(), "{}", r.label);
        // Unit DC gain: the record's sum (its delta-V) is kept to the end effects.
        let (sr, sg): (f64, f64) = (r.y.iter().sum(), g.y.iter().sum());
        let scale: f64 = r.y.iter().map(|v| v.abs()).sum();
        assert!((sr - sg).abs() < 1e-2 * scale, "{}: {sr} vs {sg}", r.label);
        // 0 <= gain <= 1 at every frequency, < 1 off DC: the record's energy and its
        // roughness (energy of second differences, weighted to high frequencies) fall.
        let energy = |y: &[f64]| -> f64 { y.iter().map(|v| v * v).sum() };
        let rough = |y: &[f64]| -> f64 {
            y.windows(3)
                .map(|w| (w[0] - 2.0 * w[1] + w[2]).powi(2))
                .sum()
        };
        assert!(energy(&g.y) < energy(&r.y), "{}", r.label);
        assert!(rough(&g.y) < rough(&r.y), "{}", r.label);
    }
}

#[test]
fn measured_pairs_without_a_time_unit_exit_2_asking_for_the_flag() {
    let dir = scratch("nounit");
    let input = nbdl_t1z(&dir);
    let o = filter(&["--cfc", "60"], &input);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("--time-unit") && e.contains("ms"), "{e}");
    assert!(e.contains(&format!("{}:1:", input.display())), "{e}");
    assert!(!dir.join("T1ZAccel_cfc60.csv").exists(), "nothing written");
}

#[test]
fn a_class_too_high_for_the_sampling_exits_2_naming_both_rates() {
    // CFC 600 needs 6000 Hz; the NBDL step gives 2000 Hz.
    let dir = scratch("coarse");
    let input = nbdl_t1z(&dir);
    let o = filter(&["--cfc", "600", "--time-unit", "ms"], &input);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("2000 Hz") && e.contains("6000 Hz"), "{e}");
    assert!(e.contains("column 2 (PID 1635)"), "{e}");
}

#[test]
fn a_table_takes_its_time_unit_from_the_header_and_filters_only_the_chosen_columns() {
    // t [ms] at 0.1 ms: 10 kHz. Column a filtered at CFC 60, b copied unchanged.
    let dir = scratch("table");
    let input = dir.join("run.csv");
    write_table(&input, "ms", 1e-3, |i| i as f64 * 0.1);
    let out = dir.join("out.csv");
    let o = hsm()
        .arg("filter")
        .arg(&input)
        .args(["--cfc", "60", "--columns", "a", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let (a, b) = (Table::read(&input).unwrap(), Table::read(&out).unwrap());
    assert_eq!(a.header, b.header);
    assert_eq!(a.columns[0], b.columns[0]);
    assert_eq!(a.columns[2], b.columns[2], "unchosen column unchanged");
    assert_eq!(b.columns[1], cfc_filter(&a.columns[1], 1e-4, 60.0).unwrap());
    // The same data labelled in seconds (t [s], step 1e-4 s) gives the same result.
    let input_s = dir.join("run_s.csv");
    write_table(&input_s, "s", 1.0, |i| i as f64 * 1e-4);
    let o = filter(&["--cfc", "60"], &input_s);
    assert!(o.status.success(), "{}", stderr(&o));
    let b = Table::read(&dir.join("run_s_cfc60.csv")).unwrap();
    let a = Table::read(&input_s).unwrap();
    assert_eq!(b.columns[1], cfc_filter(&a.columns[1], 1e-4, 60.0).unwrap());
}

#[test]
fn an_unknown_time_label_exits_2_asking_for_the_flag_and_the_flag_then_works() {
    let dir = scratch("label");
    let input = dir.join("run.csv");
    write_table(&input, "T", 1e-3, |i| i as f64 * 0.1);
    let o = filter(&["--cfc", "60"], &input);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains(":1: column 1") && e.contains("--time-unit"),
        "{e}"
    );
    let o = filter(&["--cfc", "60", "--time-unit", "0.001"], &input);
    assert!(o.status.success(), "{}", stderr(&o));
    // A flag that contradicts a recognised label is refused.
    let input = dir.join("ms.csv");
    write_table(&input, "ms", 1e-3, |i| i as f64 * 0.1);
    let o = filter(&["--cfc", "60", "--time-unit", "s"], &input);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn a_bad_number_and_a_backward_time_are_located_by_line_and_column() {
    let dir = scratch("bad");
    let input = dir.join("run.csv");
    write_table(&input, "ms", 1e-3, |i| i as f64 * 0.1);
    let text = std::fs::read_to_string(&input).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    lines[4] = "4e-1,abc,1e0".into();
    std::fs::write(&input, lines.join("\n")).unwrap();
    let o = filter(&["--cfc", "60"], &input);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains(&format!("{}:5:", input.display())), "{e}");
    assert!(e.contains("column 2"), "{e}");
    lines[4] = "1e-1,0e0,1e0".into(); // back to t = 0.1 ms after 0.3 ms
    std::fs::write(&input, lines.join("\n")).unwrap();
    let o = filter(&["--cfc", "60"], &input);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains(":5: column 1"), "{e}");
}

#[test]
fn non_uniform_times_are_resampled_to_the_median_step_and_the_command_says_so() {
    let dir = scratch("jitter");
    let input = dir.join("run.csv");
    write_table(&input, "ms", 1e-3, |i| {
        i as f64 * 0.1 + if i % 5 == 2 { 0.04 } else { 0.0 }
    });
    let o = filter(&["--cfc", "60", "--columns", "a"], &input);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("resampled linearly"), "{}", stderr(&o));
    let b = Table::read(&dir.join("run_cfc60.csv")).unwrap();
    for w in b.columns[0].windows(2) {
        assert!((w[1] - w[0] - 0.1).abs() < 1e-9, "{w:?}");
    }
    // The unfiltered column b goes onto the grid by linear interpolation.
    let a = Table::read(&input).unwrap();
    let (grid, b_on_grid) = resample::linear(&a.columns[0], &a.columns[2], 0.1);
    assert_eq!(b.columns[0].len(), grid.len());
    for (x, y) in b.columns[2].iter().zip(&b_on_grid) {
        // The median step is 0.1 to rounding (1e-15 ms): the grids agree to 1e-9.
        assert!((x - y).abs() < 1e-9, "{x} {y}");
    }
}

#[test]
fn the_input_is_never_overwritten_and_help_is_there() {
    let dir = scratch("same");
    let input = nbdl_t1z(&dir);
    let before = std::fs::read_to_string(&input).unwrap();
    let o = hsm()
        .arg("filter")
        .arg(&input)
        .args(["--cfc", "60", "--time-unit", "ms", "-o"])
        .arg(&input)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("overwrite the input"));
    assert_eq!(std::fs::read_to_string(&input).unwrap(), before);
    let h = hsm().args(["filter", "--help"]).output().unwrap();
    assert!(h.status.success());
    assert!(String::from_utf8_lossy(&h.stdout).contains("--cfc"));
}
