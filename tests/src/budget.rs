//! A time budget for one piece of work, so that a test of something that used to hang fails
//! instead of hanging the suite.

use std::sync::mpsc;
use std::time::Duration;

/// Run `work` on its own thread and wait at most `seconds` for it: `Some(result)` if it finished
/// (a panic inside is re-raised here), `None` if it is still running (the thread is left to
/// finish or to be ended with the test process).
pub fn within<T: Send + 'static>(
    seconds: f64,
    work: impl FnOnce() -> T + Send + 'static,
) -> Option<T> {
    let (tx, rx) = mpsc::channel();
    let handle = std::thread::spawn(move || {
        let out = work();
        let _ = tx.send(());
        out
    });
    match rx.recv_timeout(Duration::from_secs_f64(seconds)) {
        Ok(()) => Some(
            handle
                .join()
                .unwrap_or_else(|e| std::panic::resume_unwind(e)),
        ),
        Err(mpsc::RecvTimeoutError::Disconnected) => Some(
            handle
                .join()
                .unwrap_or_else(|e| std::panic::resume_unwind(e)),
        ),
        Err(mpsc::RecvTimeoutError::Timeout) => None,
    }
}
