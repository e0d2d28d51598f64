//! No tracked file names a path of the machine it was written on: decks, docs and tools
//! name the shared folder as ../shared and everything else relative to the repository
//! (issue 13: ten files named the shared folder by an absolute path).

use std::path::Path;
use std::process::Command;

/// The roots of absolute paths outside a repository that a file might name, built here
/// so that this file does not hold them itself.
fn roots() -> Vec<String> {
    let mut r: Vec<String> = ["work", "home", "tmp", "Users", "mnt", "root", "opt", "srv"]
        .iter()
        .map(|d| format!("/{d}/"))
        .collect();
    for drive in ['C', 'D'] {
        r.push(format!("{drive}:\\"));
        r.push(format!("{drive}:/"));
    }
    r
}

/// Where `text` names one of `roots` as the start of a path: at the start of the text
/// or after a character that cannot be part of a longer path or address (blank, quote,
/// bracket, `=`, `:` before a slash root). `a/tmp/b`, `../work/x`, `https://x.org/home/`
/// and `/dev/null` are not.
fn absolute_paths(text: &str, roots: &[String]) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    for (n, line) in text.lines().enumerate() {
        for root in roots {
            let mut from = 0;
            while let Some(k) = line[from..].find(root.as_str()) {
                let at = from + k;
                let before = line[..at].chars().next_back();
                let starts_path = match before {
                    None => true,
                    Some(c) => {
                        c.is_whitespace()
                            || "'\"`([{<=,;|".contains(c)
                            || (c == ':' && root.starts_with('/'))
                    }
                };
                // `//host/tmp/` in an address: the character before is a letter or a
                // dot, so it never starts a path here.
                if starts_path {
                    found.push((n + 1, line.trim().to_string()));
                }
                from = at + root.len();
            }
        }
    }
    found
}

#[test]
fn the_checker_finds_absolute_paths_and_leaves_relative_ones_and_addresses() {
    let r = roots();
    let work = format!("/{}/shared/peers/ref_n8.csv", "work");
    for bad in [
        format!("$ {work}"),
        format!("see `{work}`"),
        format!("path = \"{work}\""),
        format!("{}{}", "C:", "\\data\\x.csv"),
        format!("--out=/{}/x", "tmp"),
    ] {
        assert_eq!(absolute_paths(&bad, &r).len(), 1, "not found in {bad}");
    }
    for good in [
        "$ ../shared/peers/ref_n8.csv".to_string(),
        "https://example.org/home/index.html".to_string(),
        "output to /dev/null".to_string(),
        format!("a/{}/b", "tmp"),
        "tests/decks/malformed/e101_bad_real.hsm".to_string(),
    ] {
        assert!(absolute_paths(&good, &r).is_empty(), "flagged {good}");
    }
}

#[test]
fn no_tracked_file_names_an_absolute_path_outside_the_repository() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // The repository is a git repository (a clean clone, CI): git is required here.
    let o = Command::new("git")
        .args(["ls-files", "-z"])
        .current_dir(root)
        .output()
        .expect("git ls-files: git is needed to list the tracked files");
    assert!(o.status.success(), "git ls-files failed");
    let files: Vec<String> = String::from_utf8_lossy(&o.stdout)
        .split('\0')
        .filter(|f| !f.is_empty())
        .map(str::to_string)
        .collect();
    assert!(files.len() > 100, "only {} tracked files", files.len());
    let r = roots();
    let mut bad = Vec::new();
    for f in &files {
        // Binary files (images, fonts) are not read as text; a file deleted in the
        // work tree but still tracked is skipped.
        let Ok(bytes) = std::fs::read(root.join(f)) else {
            continue;
        };
        let Ok(text) = String::from_utf8(bytes) else {
            continue;
        };
        for (line, what) in absolute_paths(&text, &r) {
            bad.push(format!("{f}:{line}: {what}"));
        }
    }
    assert!(
        bad.is_empty(),
        "absolute paths of a machine in tracked files (name them relative to the repository, the shared folder as ../shared):\n{}",
        bad.join("\n")
    );
}
