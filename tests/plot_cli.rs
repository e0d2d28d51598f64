//! The hsm-plot program end to end on a shipped deck: `hsm run decks/dri_step.hsm`, then
//! every hsm-plot command on its results, each output checked (PNG size, SVG series,
//! GIF frames, ParaView files); and the clear errors for a missing or malformed plot
//! file (file, line, what was expected) with exit status 2.

use std::path::{Path, PathBuf};
use std::process::Command;

fn temp(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("hsm-plot-cli-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn plot(args: &[&str]) -> (bool, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_hsm-plot"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn run_dri(dir: &Path) -> PathBuf {
    let deck = Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/dri_step.hsm");
    let out = dir.join("dri_step.out");
    let o = Command::new(env!("CARGO_BIN_EXE_hsm"))
        .args([
            "run",
            deck.to_str().unwrap(),
            "-q",
            "-o",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

#[test]
fn every_command_works_on_a_shipped_deck() {
    let dir = temp("dri");
    let out = run_dri(&dir);
    let hsp = out.join("dri_step.hsp");
    let hsp = hsp.to_str().unwrap();

    let (ok, so, se) = plot(&[
        "config",
        hsp,
        "--time",
        "0.1",
        "--views",
        "side,front",
        "--size",
        "800x500",
    ]);
    assert!(ok, "{se}");
    // The nearest frame to t = 0.1 is at 0.102 (frames every 6 ms): the name says so.
    let png = out.join("dri_step_config_t0.102.png");
    assert!(so.contains(&format!("wrote {}", png.display())), "{so}");
    assert_eq!(
        image::open(&png).unwrap().to_rgb8().dimensions(),
        (800, 500)
    );

    let (ok, _, se) = plot(&["sheet", hsp, "--count", "3", "--dpi", "150"]);
    assert!(ok, "{se}");
    let sheet = image::open(out.join("dri_step_sheet.png"))
        .unwrap()
        .to_rgb8();
    // Default size 3 x 300 + 60 by 380 + 60 pixels at 100 dpi, scaled by 1.5.
    assert_eq!(sheet.dimensions(), (1440, 660));

    let (ok, so, se) = plot(&["animate", hsp, "--every", "0.1", "--fps", "4"]);
    assert!(ok, "{se}");
    // 51 frames every 6 ms; every 0.1 s is every 17th: t = 0, 0.102, 0.204.
    assert!(so.contains("3 pictures at 4 per second"), "{so}");

    let svg = dir.join("a.svg");
    let (ok, _, se) = plot(&[
        "history",
        "B1.az",
        "--run",
        out.to_str().unwrap(),
        "--label",
        "10 g step",
        "--scale",
        "0.10197162",
        "--ylabel",
        "seat acceleration [g]",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{se}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("\n10 g step\n") && text.contains("seat acceleration [g]"),
        "the SVG lacks the series label"
    );

    let (ok, so, se) = plot(&["requests", hsp]);
    assert!(ok, "{se}");
    assert!(
        so.contains("wrote") || se.contains("asks for no plots"),
        "{so}{se}"
    );

    let (ok, so, se) = plot(&["paraview", hsp]);
    assert!(ok, "{se}");
    let pv = out.join("dri_step_paraview");
    assert!(so.contains("51 frames"), "{so}");
    assert!(pv.join("dri_step.pvd").is_file() && pv.join("dri_step_0050.vtu").is_file());
    assert_eq!(std::fs::read_dir(&pv).unwrap().count(), 52);
}

#[test]
fn a_missing_plot_file_is_named() {
    let (ok, _, se) = plot(&["config", "/nonexistent/run.hsp"]);
    assert!(!ok);
    assert!(se.starts_with("hsm-plot: /nonexistent/run.hsp: "), "{se}");
}

#[test]
fn a_malformed_plot_file_names_the_line_and_what_was_expected() {
    let dir = temp("bad");
    let out = run_dri(&dir);
    let hsp = out.join("dri_step.hsp");
    let text = std::fs::read_to_string(&hsp).unwrap();
    let n = text.lines().position(|l| l.starts_with("frame ")).unwrap() + 2;
    let bad: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == n {
                format!("{}\n", &l[..l.len() / 2])
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let path = dir.join("bad.hsp");
    std::fs::write(&path, bad).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_hsm-plot"))
        .args(["sheet", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let se = String::from_utf8_lossy(&o.stderr);
    assert!(
        se.contains(&format!("bad.hsp:{n}: expected 14 fields after 'b'")),
        "{se}"
    );
}

#[test]
fn a_missing_channel_and_a_bad_size_are_explained() {
    let dir = temp("chan");
    let out = run_dri(&dir);
    let (ok, _, se) = plot(&["history", "B99.az", "--run", out.to_str().unwrap()]);
    assert!(!ok);
    assert!(se.contains("no channel B99.az in bodies.csv"), "{se}");
    let hsp = out.join("dri_step.hsp");
    // A folder that cannot be created: its parent is a file.
    let blocked = out.join("dri_step.lst").join("sub").join("a.png");
    let (ok, _, se) = plot(&[
        "config",
        hsp.to_str().unwrap(),
        "-o",
        blocked.to_str().unwrap(),
    ]);
    assert!(!ok);
    assert!(
        se.contains("a.png: cannot create the folder") && se.contains("dri_step.lst/sub"),
        "{se}"
    );
    let (ok, _, se) = plot(&["config", "x.hsp", "--size", "800by600"]);
    assert!(!ok);
    assert!(se.contains("expected WIDTHxHEIGHT"), "{se}");
}

/// decks/dri_step.hsm with one *PLOT request (B2.az), written as `dir/plotted.hsm` and run
/// with `hsm run -q -o out` from `dir`; the run's output, checked to have succeeded.
fn run_plotted_dri_step(dir: &Path, out: &str) -> std::process::Output {
    let deck =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("decks/dri_step.hsm"))
            .unwrap()
            .replace(
                "*END",
                "*PLOT\nB2.az                         occupant acceleration\n*END",
            );
    std::fs::write(dir.join("plotted.hsm"), deck).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_hsm"))
        .args(["run", "plotted.hsm", "-q", "-o", out])
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

/// Regression (issue 18: "hsm-plot: : No such file or directory"): `hsm-plot requests
/// RUN.hsp` run in the results folder, the plot file named without a folder, reads the
/// CSV files beside it and draws each *PLOT request.
#[test]
fn requests_with_the_plot_file_named_without_a_folder_reads_the_run_beside_it() {
    let dir = temp("requests-bare");
    run_plotted_dri_step(&dir, ".");
    let o = Command::new(env!("CARGO_BIN_EXE_hsm-plot"))
        .args(["requests", "plotted.hsp"])
        .current_dir(&dir)
        .output()
        .unwrap();
    let (so, se) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert!(o.status.success(), "{se}");
    assert!(so.contains("wrote ./B2.az.png"), "{so}");
    let png = image::open(dir.join("B2.az.png")).unwrap();
    assert_eq!((png.width(), png.height()), (1000, 640));
}

/// Issue 17: `hsm-plot requests RUN.hsp -o img/requests` failed when the folder did not
/// exist; every command now creates it (as `hsm run -o` and `paraview -o` do). `-q`
/// prints no summary line; a run whose deck cannot be found warns that its outlines
/// may be missing, on stderr.
#[test]
fn output_folders_are_created_quiet_is_quiet_and_a_lost_deck_is_a_warning() {
    let dir = temp("folders");
    let o = run_plotted_dri_step(&dir, "run");
    assert!(o.stdout.is_empty(), "hsm run -q prints no summary");
    let hsp = dir.join("run/plotted.hsp");
    let hsp = hsp.to_str().unwrap();
    let img = dir.join("img/requests");
    let (ok, so, se) = plot(&["requests", hsp, "-o", img.to_str().unwrap()]);
    assert!(ok, "{se}");
    assert!(so.contains("B2.az.png"), "{so}");
    assert!(image::open(img.join("B2.az.png")).is_ok());
    let deep = dir.join("a/b/c/config.png");
    let (ok, so, se) = plot(&["-q", "config", hsp, "-o", deep.to_str().unwrap()]);
    assert!(ok, "{se}");
    assert!(so.is_empty(), "-q: {so}");
    assert!(deep.is_file());
    // The deck (plotted.hsm, relative to where the run started) is found from here
    // only by its name beside the run's folder: no warning.
    assert!(!se.contains("warning"), "{se}");
    // Moved away from its deck, the plot file cannot know about outlines: a warning.
    let lost = temp("folders-lost");
    std::fs::copy(dir.join("run/plotted.hsp"), lost.join("plotted.hsp")).unwrap();
    let (ok, _, se) = plot(&[
        "config",
        lost.join("plotted.hsp").to_str().unwrap(),
        "-o",
        lost.join("c.png").to_str().unwrap(),
    ]);
    assert!(ok, "{se}");
    assert!(
        se.contains("hsm-plot: warning:")
            && se.contains("plotted.hsm it was run from is not found"),
        "{se}"
    );
}
