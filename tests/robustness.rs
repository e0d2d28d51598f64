//! Issue 18, case by case: hostile decks, signals, full disks, concurrent runs and
//! hostile plot files, each as a user's mistake would run, through the binaries. Each
//! test is named after its case and asserts what the limits of docs/robustness.md
//! promise: an input error with its id and numbers (exit 2, nothing written), or a run
//! that ends with its files complete and its listing closed with the reason; and never
//! a hang (every process runs under a deadline).

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn hsm() -> Command {
    Command::new(env!("CARGO_BIN_EXE_hsm"))
}

fn hsm_plot() -> Command {
    Command::new(env!("CARGO_BIN_EXE_hsm-plot"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hsm-robust-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn dri_step() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/dri_step.hsm"))
        .unwrap()
}

/// The DRI step deck's *CONTROL card 1 and its node 2 card, as shipped.
const CONTROL: &str = "       0.3      1E-5                          1E-4";
const NODE2: &str = "         2        0.        0.       0.1        1.    110111";
const SPRING_LAW: &str = "   2798.41                       23.6992";

/// The DRI step deck with `edits` (from, to) made, written as `name`.hsm in its own
/// scratch folder.
fn edited(name: &str, edits: &[(&str, &str)]) -> PathBuf {
    let mut text = dri_step();
    for (from, to) in edits {
        assert!(text.contains(from), "no `{from}`");
        text = text.replacen(from, to, 1);
    }
    let path = scratch(name).join(format!("{name}.hsm"));
    std::fs::write(&path, text).unwrap();
    path
}

/// Runs `cmd` to its end, killed and failed after `limit`: no case may hang.
fn within(mut cmd: Command, limit: Duration) -> Output {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = out.read_to_end(&mut v);
        v
    });
    let err_reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = err.read_to_end(&mut v);
        v
    });
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return Output {
                status,
                stdout: reader.join().unwrap(),
                stderr: err_reader.join().unwrap(),
            };
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{cmd:?} still running after {limit:?}: a hang");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

const DEADLINE: Duration = Duration::from_secs(30);

/// `hsm check`, `hsm info` and `hsm run` on `deck` all stop with exit 2 and error `id`,
/// and the run writes nothing. Returns check's stderr.
fn input_error_everywhere(deck: &Path, id: &str) -> String {
    let mut first = String::new();
    for sub in ["check", "info"] {
        let mut c = hsm();
        c.arg(sub).arg(deck);
        let o = within(c, DEADLINE);
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert_eq!(o.status.code(), Some(2), "hsm {sub}: {err}");
        assert!(err.contains(&format!("error[{id}]")), "hsm {sub}: {err}");
        if first.is_empty() {
            first = err;
        }
    }
    let out = deck.with_extension("out");
    let mut c = hsm();
    c.args(["run", "-q"]).arg(deck).arg("-o").arg(&out);
    let o = within(c, DEADLINE);
    assert_eq!(o.status.code(), Some(2));
    assert!(!out.exists(), "an input error wrote {}", out.display());
    first
}

#[test]
fn dtout_1e_300_is_an_input_error() {
    let d = edited(
        "dtout",
        &[(
            CONTROL,
            "       0.3      1E-5                        1E-300",
        )],
    );
    let e = input_error_everywhere(&d, "E146");
    // TEND / limit = 0.3 / 1e7 is the least DTOUT.
    assert!(e.contains("DTOUT of at least 3.0000e-8"), "{e}");
}

#[test]
fn dtprint_1e_300_is_an_input_error() {
    let d = edited(
        "dtprint",
        &[(
            CONTROL,
            "       0.3      1E-5              1E-300      1E-4",
        )],
    );
    let e = input_error_everywhere(&d, "E146");
    assert!(e.contains("field DTPRINT"), "{e}");
}

#[test]
fn tend_1e30_is_an_input_error() {
    let d = edited(
        "tend",
        &[(
            CONTROL,
            "      1E30      1E-5                          1E-4",
        )],
    );
    let e = input_error_everywhere(&d, "E145");
    // 1e30 / 1e-5 = 1e35 steps, the floor 1e30 / 1e8 = 1e22.
    assert!(e.contains("needs 1.0000e35 steps"), "{e}");
    assert!(e.contains("floor is TEND / 100000000 = 1.0000e22"), "{e}");
}

#[test]
fn dt_1e_300_is_an_input_error() {
    let d = edited(
        "dt",
        &[(
            CONTROL,
            "       0.3    1E-300                          1E-4",
        )],
    );
    let e = input_error_everywhere(&d, "E145");
    assert!(e.contains("needs 3.0000e299 steps"), "{e}");
}

#[test]
fn mass_1e_20_with_dt_blank_is_an_input_error() {
    // k = 2798.41 on m = 1e-20: omega = sqrt(k / m) = 5.3e11 rad/s, a critical step of
    // order 2 / omega = 4e-12 s (less with the damper), far below 0.3 / 1e8 = 3e-9.
    let d = edited(
        "mass20",
        &[
            (
                CONTROL,
                "       0.3                                    1E-4",
            ),
            (
                NODE2,
                "         2        0.        0.       0.1     1E-20    110111",
            ),
        ],
    );
    input_error_everywhere(&d, "E145");
}

#[test]
fn mass_1e_300_with_dt_blank_is_an_input_error() {
    let d = edited(
        "mass300",
        &[
            (
                CONTROL,
                "       0.3                                    1E-4",
            ),
            (
                NODE2,
                "         2        0.        0.       0.1    1E-300    110111",
            ),
        ],
    );
    let e = input_error_everywhere(&d, "E145");
    assert!(!e.contains("0.000000E+00"), "{e}");
}

#[test]
fn stiffness_1e300_with_dt_blank_is_an_input_error() {
    let d = edited(
        "k300",
        &[
            (
                CONTROL,
                "       0.3                                    1E-4",
            ),
            (SPRING_LAW, "     1E300                       23.6992"),
        ],
    );
    // omega = sqrt(1e300 / 1 kg) = 1e150: a step of order 1e-150.
    let e = input_error_everywhere(&d, "E145");
    assert!(e.contains("e-150"), "{e}");
}

#[test]
fn coordinates_1e300_are_an_input_error() {
    let d = edited(
        "coord",
        &[(
            NODE2,
            "         2     1E300        0.       0.1        1.    110111",
        )],
    );
    let e = input_error_everywhere(&d, "E147");
    assert!(e.contains(":24:16"), "{e}");
}

#[test]
fn static_nsteps_2_63_minus_1_is_an_input_error() {
    // The largest integer a field holds, asked for as load steps.
    let d = edited(
        "nsteps",
        &[(
            "        0.        0.        0.   9.80665\n",
            "        0.        0.        0.   9.80665\nSTATIC,9223372036854775807\n",
        )],
    );
    input_error_everywhere(&d, "E148");
}

#[test]
fn threads_100000_is_refused_at_once() {
    let d = edited("threads", &[]);
    let mut c = hsm();
    c.args(["run", "-q", "--threads", "100000"])
        .arg(&d)
        .arg("-o")
        .arg(d.with_extension("out"));
    let o = within(c, Duration::from_secs(10));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("above the limit of 1024"), "{err}");
}

#[test]
fn deck_cut_inside_its_last_number_is_an_error() {
    let text = dri_step();
    // The deck up to its last *PRESCRIBED MOTION card, whose TSF field is `0.001`, cut
    // inside that number to `0.0` and without a line end, as a copy that stopped there.
    let whole = text[..text.find("*OUTPUT").unwrap()].trim_end();
    let at = whole.rfind("0.001").unwrap() + 3;
    let path = scratch("cut").join("cut.hsm");
    std::fs::write(&path, &whole[..at]).unwrap();
    let e = input_error_everywhere(&path, "E143");
    assert!(e.contains("cut.hsm:40:"), "{e}");
    // The same card whole, with its line end, reads.
    std::fs::write(&path, format!("{whole}\n")).unwrap();
    let mut c = hsm();
    c.arg("check").arg(&path);
    let o = within(c, DEADLINE);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn escape_bytes_in_a_deck_are_printed_escaped() {
    // ESC [ 2 J clears a VT100 screen; ESC ] 0 ; ... BEL sets a terminal's title.
    let d = edited(
        "esc",
        &[(
            SPRING_LAW,
            "   27\u{1b}[2J8.41\u{1b}]0;x\u{7}               23.6992",
        )],
    );
    let mut c = hsm();
    c.arg("check").arg(&d);
    let o = within(c, DEADLINE);
    assert_eq!(o.status.code(), Some(2));
    assert!(!o.stderr.contains(&0x1b) && !o.stderr.contains(&0x07));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("27\\x1b[2J8.41"), "{err}");
}

#[test]
fn ten_mb_line_gives_a_few_lines_of_diagnostics() {
    let long = format!("{SPRING_LAW}{}", "x".repeat(10_000_000));
    let d = edited("long", &[(SPRING_LAW, &long)]);
    let mut c = hsm();
    c.arg("check").arg(&d);
    let o = within(c, DEADLINE);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("error[E142]: line of 10000040 bytes"), "{err}");
    assert!(
        o.stderr.len() < 4000,
        "{} bytes of diagnostics",
        o.stderr.len()
    );
    let _ = std::fs::remove_dir_all(d.parent().unwrap());
}

#[test]
fn ten_mb_field_past_column_80_is_cut_in_its_message() {
    // Under the line limit but far past column 80: E104 echoes the text, cut.
    let long = format!("{SPRING_LAW}{}", "y".repeat(90_000));
    let d = edited("long80", &[(SPRING_LAW, &long)]);
    let mut c = hsm();
    c.arg("check").arg(&d);
    let o = within(c, DEADLINE);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("error[E104]"), "{err}");
    assert!(
        o.stderr.len() < 4000,
        "{} bytes of diagnostics",
        o.stderr.len()
    );
    let _ = std::fs::remove_dir_all(d.parent().unwrap());
}

#[test]
fn utf16_deck_is_named_as_such() {
    let path = scratch("utf16").join("u16.hsm");
    let mut bytes = vec![0xFF, 0xFE];
    for u in dri_step().encode_utf16() {
        bytes.extend_from_slice(&u.to_le_bytes());
    }
    std::fs::write(&path, bytes).unwrap();
    let e = input_error_everywhere(&path, "E144");
    assert!(e.contains("UTF-16 (little-endian)"), "{e}");
    assert!(e.contains("1 error, 0 warnings"), "{e}");
}

#[test]
fn utf8_bom_and_cr_line_ends_read_as_the_plain_deck() {
    let dir = scratch("bom");
    let info = |path: &Path| {
        let mut c = hsm();
        c.arg("info").arg(path);
        let o = within(c, DEADLINE);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        o.stdout
    };
    let plain = dir.join("plain.hsm");
    std::fs::write(&plain, dri_step()).unwrap();
    let bom = dir.join("bom.hsm");
    std::fs::write(&bom, format!("\u{feff}{}", dri_step())).unwrap();
    let cr = dir.join("cr.hsm");
    std::fs::write(&cr, dri_step().replace('\n', "\r")).unwrap();
    let want = info(&plain);
    assert_eq!(info(&bom), want);
    assert_eq!(info(&cr), want);
}

/// Rows of a CSV file that do not have the header's field count.
fn ragged_rows(path: &Path) -> Vec<usize> {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.ends_with('\n'), "{} ends inside a row", path.display());
    let mut lines = text.lines();
    let n = lines.next().unwrap().split(',').count();
    lines
        .enumerate()
        .filter(|(_, l)| l.split(',').count() != n)
        .map(|(i, _)| i + 2)
        .collect()
}

/// A DRI run long enough to be stopped (TEND 300 s: 3e7 steps), started into `out`.
fn long_run(name: &str) -> (std::process::Child, PathBuf) {
    let d = edited(
        name,
        &[(
            CONTROL,
            "      300.      1E-5                          1E-3",
        )],
    );
    let out = d.with_extension("out");
    let child = hsm()
        .args(["run", "-q"])
        .arg(&d)
        .arg("-o")
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Until it has written rows.
    let start = Instant::now();
    while std::fs::metadata(out.join("energies.csv")).map_or(0, |m| m.len()) < 20_000 {
        assert!(start.elapsed() < DEADLINE, "the run wrote nothing");
        std::thread::sleep(Duration::from_millis(20));
    }
    (child, out)
}

fn signalled_run_ends_whole(signal: &str, status: i32, name: &str) {
    let (mut child, out) = long_run(name);
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args([signal, &pid])
            .status()
            .unwrap()
            .success()
    );
    let start = Instant::now();
    let code = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code();
        }
        assert!(start.elapsed() < DEADLINE, "the run did not stop");
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    assert_eq!(code, Some(status), "{err}");
    for f in ["bodies.csv", "nodes.csv", "springs.csv", "energies.csv"] {
        assert_eq!(ragged_rows(&out.join(f)), Vec::<usize>::new(), "{f}");
    }
    let listing = std::fs::read_to_string(out.join(format!("{name}.lst"))).unwrap();
    assert!(
        listing.contains(&format!("INTERRUPTED by SIG{}", &signal[1..])),
        "{}",
        &listing[listing.len().saturating_sub(800)..]
    );
    assert!(listing.contains("TERMINATION"));
    assert!(!out.join("hsm.lock").exists(), "the lock outlived the run");
}

#[test]
fn sigint_ends_the_run_at_a_step_boundary_with_exit_130() {
    signalled_run_ends_whole("-INT", 130, "sigint");
}

#[test]
fn sigterm_ends_the_run_at_a_step_boundary_with_exit_143() {
    signalled_run_ends_whole("-TERM", 143, "sigterm");
}

#[test]
fn second_run_on_the_same_folder_is_refused_naming_the_first() {
    let (mut first, out) = long_run("locked");
    let d = out.with_extension("hsm");
    let mut c = hsm();
    c.args(["run", "-q"]).arg(&d).arg("-o").arg(&out);
    let o = within(c, DEADLINE);
    let _ = first.kill();
    let _ = first.wait();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!("process {}", first.id())) && err.contains("locked.hsm"),
        "{err}"
    );
}

#[test]
fn stale_lock_of_a_dead_run_is_taken_over() {
    let d = edited("stale", &[]);
    let out = d.with_extension("out");
    std::fs::create_dir_all(&out).unwrap();
    // A process id above Linux's largest (pid_max is at most 2^22).
    std::fs::write(out.join("hsm.lock"), "pid 4294967294\ndeck gone.hsm\n").unwrap();
    let mut c = hsm();
    c.args(["run", "-q"]).arg(&d).arg("-o").arg(&out);
    let o = within(c, DEADLINE);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!out.join("hsm.lock").exists());
}

#[test]
fn file_size_limit_names_the_file_and_closes_the_listing() {
    // ulimit -f 64: no file may grow past 64 KiB; bodies.csv (two bodies, 3001 rows of
    // some 600 bytes) passes it first, the listing stays under it.
    let d = edited("fsize", &[]);
    let out = d.with_extension("out");
    let mut c = Command::new("bash");
    c.arg("-c").arg(format!(
        "ulimit -f 64 && exec {} run -q {} -o {}",
        env!("CARGO_BIN_EXE_hsm"),
        d.display(),
        out.display()
    ));
    let o = within(c, DEADLINE);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("bodies.csv") && err.contains("File too large"),
        "{err}"
    );
    let listing = std::fs::read_to_string(out.join("fsize.lst")).unwrap();
    assert!(listing.contains("writing results failed"), "{listing}");
    assert!(listing.contains("bodies.csv"));
}

/// The DRI step deck run once; its plot file's text.
fn plot_file() -> String {
    let d = edited("plot", &[]);
    let out = d.with_extension("out");
    let mut c = hsm();
    c.args(["run", "-q"]).arg(&d).arg("-o").arg(&out);
    assert_eq!(within(c, DEADLINE).status.code(), Some(0));
    std::fs::read_to_string(out.join("plot.hsp")).unwrap()
}

/// `text` with its `k`-th frame line (1-based) changed by `f`.
fn edit_frame(text: &str, k: usize, f: impl Fn(&str) -> String) -> String {
    let mut n = 0;
    text.lines()
        .map(|l| {
            if l.starts_with("frame ") {
                n += 1;
                if n == k {
                    return f(l);
                }
            }
            l.to_string()
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

#[test]
fn coordinate_1_7e308_in_a_frame_is_an_error_not_a_hang() {
    let text = plot_file();
    // Body 2's z in the third frame.
    let mut n = 0;
    let big: String = text
        .lines()
        .map(|l| {
            if l.starts_with("frame ") {
                n += 1;
            }
            if n == 3 && l.starts_with("b 2 ") {
                let mut p: Vec<&str> = l.split(' ').collect();
                p[4] = "1.7E308";
                return p.join(" ") + "\n";
            }
            format!("{l}\n")
        })
        .collect();
    let dir = scratch("big_plot");
    let hsp = dir.join("big.hsp");
    std::fs::write(&hsp, big).unwrap();
    for args in [
        vec!["config", "--time", "0.012", "-o", "c.png"],
        vec!["sheet", "-o", "s.png"],
        vec!["animate", "-o", "a.gif"],
    ] {
        let mut c = hsm_plot();
        c.arg(args[0]).arg(&hsp).args(&args[1..]).current_dir(&dir);
        let o = within(c, DEADLINE);
        let err = String::from_utf8_lossy(&o.stderr);
        // Either drawn (the frame not shown) or refused with the reason; never a hang.
        assert!(
            o.status.success() || err.contains("cannot be drawn"),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn ten_mb_title_line_animates_in_seconds() {
    let text = plot_file();
    let title = format!("title {}", "T".repeat(10_000_000));
    let long = text.replacen(text.lines().nth(1).unwrap(), &title, 1);
    let dir = scratch("long_title");
    let hsp = dir.join("t.hsp");
    std::fs::write(&hsp, long).unwrap();
    let mut c = hsm_plot();
    c.arg("animate")
        .arg(&hsp)
        .args(["-o", "t.gif"])
        .current_dir(&dir);
    let o = within(c, DEADLINE);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.stderr.len() + o.stdout.len() < 4000);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_file_frames_out_of_order_or_nan_times_name_the_file_and_frame() {
    let text = plot_file();
    let dir = scratch("frames");
    let swap = edit_frame(&text, 4, |l| {
        let p: Vec<&str> = l.split(' ').collect();
        format!("frame {} 1e-3", p[1])
    });
    let nan = edit_frame(&text, 4, |l| {
        let p: Vec<&str> = l.split(' ').collect();
        format!("frame {} NaN", p[1])
    });
    for (name, body, want) in [
        (
            "order.hsp",
            swap,
            "frame 4 (step 1800) at t = 1e-3 comes after frame 3",
        ),
        ("nan.hsp", nan, "frame 4 (step 1800) has the time NaN"),
    ] {
        std::fs::write(dir.join(name), body).unwrap();
        let mut c = hsm_plot();
        c.arg("config")
            .arg(name)
            .args(["-o", "x.png"])
            .current_dir(&dir);
        let o = within(c, DEADLINE);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success());
        assert!(
            err.contains(&format!("{name}:")) && err.contains(want),
            "{err}"
        );
    }
}
