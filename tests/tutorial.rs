//! docs/tutorial.md: every ```sh block of the tutorial is run as written, in a copy of
//! decks/tutorial/, with hsm and hsm-plot on the PATH. What the text claims is checked:
//! the deck checks clean, the run ends, the pictures are written, the run's T1
//! acceleration rates 1 against the closed-form half-sine 10 sin(pi t / 100 ms) g
//! (the prescribed pulse is applied exactly), the head's does not, and the ISO-MME
//! folder holds the head's resultant acceleration.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The ```sh blocks of a markdown text, one command a line.
fn sh_commands(md: &str) -> Vec<String> {
    let mut out = vec![];
    let mut inside = false;
    for line in md.lines() {
        match (inside, line.trim()) {
            (false, "```sh") => inside = true,
            (true, "```") => inside = false,
            (true, l) if !l.is_empty() => out.push(l.to_string()),
            _ => {}
        }
    }
    out
}

fn bin_dir() -> PathBuf {
    Path::new(env!("CARGO_BIN_EXE_hsm"))
        .parent()
        .unwrap()
        .to_path_buf()
}

#[test]
fn every_command_of_the_tutorial_runs_as_written() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let md = std::fs::read_to_string(root.join("docs/tutorial.md")).unwrap();
    let cmds = sh_commands(&md);
    assert!(cmds.len() >= 7, "{cmds:?}");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("hsm-tutorial");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(root.join("decks/tutorial")).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
    }
    // Both binaries are built for integration tests; hsm-plot's path is checked here.
    assert!(Path::new(env!("CARGO_BIN_EXE_hsm-plot")).is_file());
    let path = format!(
        "{}:{}",
        bin_dir().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut outputs = vec![];
    for c in &cmds {
        let o = Command::new("sh")
            .args(["-c", c])
            .current_dir(&dir)
            .env("PATH", &path)
            .output()
            .unwrap();
        let text = format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(o.status.success(), "`{c}` failed:\n{text}");
        outputs.push((c.clone(), text));
    }
    let out_of = |start: &str| {
        outputs
            .iter()
            .find(|(c, _)| c.starts_with(start))
            .map(|(_, t)| t.clone())
            .unwrap_or_else(|| panic!("no command `{start}` in the tutorial"))
    };
    assert!(out_of("hsm check").contains("0 errors, 0 warnings"));
    for img in ["img/head_rotation.png", "img/config.png"] {
        assert!(
            std::fs::metadata(dir.join(img)).unwrap().len() > 1000,
            "{img}"
        );
    }
    let rating = |text: &str| -> f64 {
        let row = text
            .lines()
            .find(|l| l.starts_with("T1 x acceleration"))
            .unwrap_or_else(|| panic!("{text}"));
        row.split_whitespace().nth(7).unwrap().parse().unwrap()
    };
    let t1 = rating(&out_of("hsm rate head_neck.out --channel B1.ax"));
    assert!(t1 >= 0.999, "T1 rated {t1}");
    let head = rating(&out_of("hsm rate head_neck.out --channel B3.ax"));
    assert!(head < 0.5, "head rated {head}");
    let chn = std::fs::read_to_string(dir.join("iso/head_neck/Channel/head_neck.chn")).unwrap();
    for code in ["11HEAD000000ACX0", "11HEAD000000ACR0", "11THSP010000ACX0"] {
        assert!(chn.contains(code), "{code} not in\n{chn}");
    }
}
