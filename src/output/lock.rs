//! The output folder's lock: `hsm.lock` in the folder, created exclusively when a run
//! starts and removed when it ends, holding the run's process id and deck. A second run
//! into the same folder finds it and stops before writing anything, naming the first;
//! a lock whose process no longer exists (a run killed with SIGKILL, a machine that
//! went down) is stale and is taken over.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// The lock file's name in an output folder.
pub const LOCK_FILE: &str = "hsm.lock";

/// A held lock; dropping it removes the file.
#[derive(Debug)]
pub struct FolderLock {
    path: PathBuf,
}

/// Why a folder could not be locked.
#[derive(Debug)]
pub enum LockError {
    /// Another live run holds it: its process id and deck, as its lock file says.
    Held {
        pid: u32,
        deck: String,
        path: PathBuf,
    },
    Io(io::Error),
}

impl std::fmt::Display for LockError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LockError::Held { pid, deck, path } => write!(
                f,
                "the output folder {} is in use by another run (process {pid}, deck {}; lock file {}): wait for it to end, or give this run another folder with -o",
                path.parent().unwrap_or(Path::new("")).display(),
                crate::limits::printable(deck, crate::limits::ECHO_CHARS),
                path.display()
            ),
            LockError::Io(e) => write!(f, "{e}"),
        }
    }
}

impl FolderLock {
    /// Locks `dir` (which must exist) for a run of `deck`.
    pub fn acquire(dir: &Path, deck: &str) -> Result<FolderLock, LockError> {
        let path = dir.join(LOCK_FILE);
        // Two tries: the second after removing a stale lock.
        for _ in 0..2 {
            match fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    let text = format!("pid {}\ndeck {deck}\n", std::process::id());
                    f.write_all(text.as_bytes())
                        .map_err(|e| LockError::Io(super::at_path(&path, e)))?;
                    return Ok(FolderLock { path });
                }
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {
                    let text = fs::read_to_string(&path).unwrap_or_default();
                    let (pid, deck) = parse(&text);
                    match pid {
                        Some(pid) if alive(pid) => {
                            return Err(LockError::Held { pid, deck, path });
                        }
                        // Stale (its process is gone) or unreadable (a run killed
                        // while writing it): taken over.
                        _ => {
                            let _ = fs::remove_file(&path);
                        }
                    }
                }
                Err(e) => return Err(LockError::Io(super::at_path(&path, e))),
            }
        }
        Err(LockError::Io(io::Error::other(format!(
            "{}: could not be created (another run keeps recreating it)",
            path.display()
        ))))
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
    }
}

fn parse(text: &str) -> (Option<u32>, String) {
    let mut pid = None;
    let mut deck = String::new();
    for line in text.lines() {
        if let Some(p) = line.strip_prefix("pid ") {
            pid = p.trim().parse().ok();
        } else if let Some(d) = line.strip_prefix("deck ") {
            deck = d.to_string();
        }
    }
    (pid, deck)
}

/// Whether process `pid` exists: /proc on Linux; elsewhere every lock is taken as live
/// (remove a stale one by hand).
fn alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    if Path::new("/proc/self").exists() {
        Path::new(&format!("/proc/{pid}")).exists()
    } else {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lock_is_exclusive_and_a_stale_one_is_taken_over() {
        let dir = std::env::temp_dir().join(format!("hsm_lock_{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let first = FolderLock::acquire(&dir, "a.hsm").unwrap();
        match FolderLock::acquire(&dir, "b.hsm") {
            Err(LockError::Held { pid, deck, .. }) => {
                assert_eq!((pid, deck.as_str()), (std::process::id(), "a.hsm"))
            }
            other => panic!("{other:?}"),
        }
        drop(first);
        assert!(!dir.join(LOCK_FILE).exists());
        // A lock left by a process that no longer exists (pid above Linux's pid_max).
        fs::write(dir.join(LOCK_FILE), "pid 4294967294\ndeck old.hsm\n").unwrap();
        let taken = FolderLock::acquire(&dir, "c.hsm").unwrap();
        assert!(
            fs::read_to_string(dir.join(LOCK_FILE))
                .unwrap()
                .contains("c.hsm")
        );
        drop(taken);
        let _ = fs::remove_dir_all(&dir);
    }
}
