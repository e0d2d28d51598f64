//! A request to stop a run, set by a signal handler (SIGINT, SIGTERM; `hsm run`
//! installs it) and read by the driver once per step: the run then ends at a step
//! boundary, every result file complete to its last whole row and the listing closed
//! with the reason. One relaxed atomic load per step costs nothing measurable.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

fn flag() -> &'static Arc<AtomicUsize> {
    static FLAG: OnceLock<Arc<AtomicUsize>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicUsize::new(0)))
}

/// The flag a signal handler stores its signal number into (0: no request).
pub fn stop_flag() -> Arc<AtomicUsize> {
    flag().clone()
}

/// The signal number of a stop request, if one came.
pub fn requested() -> Option<i32> {
    match flag().load(Ordering::Relaxed) {
        0 => None,
        n => Some(n as i32),
    }
}

/// Asks the running integration to stop as a signal `signal` would.
pub fn request(signal: i32) {
    flag().store(signal.max(1) as usize, Ordering::Relaxed);
}

/// Withdraws a stop request (tests, and programs that run again after one).
pub fn clear() {
    flag().store(0, Ordering::Relaxed);
}

/// A signal's name for messages.
pub fn signal_name(signal: i32) -> String {
    match signal {
        2 => "SIGINT (interrupt, Ctrl-C)".into(),
        15 => "SIGTERM (terminate)".into(),
        1 => "SIGHUP (hang-up)".into(),
        n => format!("signal {n}"),
    }
}
