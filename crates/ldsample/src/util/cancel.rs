//! Interruption: while a long call runs, SIGINT (Ctrl-C) sets a flag instead of waiting for
//! the call to end; hot loops read the flag (one relaxed atomic load) and skip the rest of
//! their work, and `with_workers` turns the interrupted call into `Error::Interrupted`. The
//! previous handler (Python's) is restored when the call ends, so the flag never outlives it.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);
/// Nesting depth of interruptible calls (the handler is installed by the outermost).
static DEPTH: AtomicUsize = AtomicUsize::new(0);

/// Whether the running call was asked to stop.
#[inline(always)]
pub(crate) fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}

#[cfg(unix)]
mod handler {
    use std::sync::Mutex;

    static PREVIOUS: Mutex<Option<libc::sigaction>> = Mutex::new(None);

    extern "C" fn on_sigint(_: libc::c_int) {
        super::REQUESTED.store(true, std::sync::atomic::Ordering::Relaxed);
    }

    pub fn install() {
        // SAFETY: a plain sigaction with an async-signal-safe handler (one atomic store); the
        // old action is kept to be restored.
        unsafe {
            let mut new: libc::sigaction = std::mem::zeroed();
            new.sa_sigaction = on_sigint as extern "C" fn(libc::c_int) as usize;
            libc::sigemptyset(&mut new.sa_mask);
            let mut old: libc::sigaction = std::mem::zeroed();
            if libc::sigaction(libc::SIGINT, &new, &mut old) == 0 {
                *PREVIOUS.lock().unwrap_or_else(|e| e.into_inner()) = Some(old);
            }
        }
    }

    pub fn restore() {
        if let Some(old) = PREVIOUS.lock().unwrap_or_else(|e| e.into_inner()).take() {
            // SAFETY: reinstates the action that was in place before `install`.
            unsafe {
                libc::sigaction(libc::SIGINT, &old, std::ptr::null_mut());
            }
        }
    }
}

#[cfg(not(unix))]
mod handler {
    pub fn install() {}
    pub fn restore() {}
}

/// Runs `f` with Ctrl-C turned into the flag; returns f's value and whether it was interrupted.
/// Only the main thread's outermost call installs the handler.
pub(crate) fn interruptible<R>(f: impl FnOnce() -> R) -> (R, bool) {
    if DEPTH.fetch_add(1, Ordering::SeqCst) == 0 {
        REQUESTED.store(false, Ordering::SeqCst);
        crate::util::progress::reset();
        handler::install();
    }
    let r = f();
    let was = requested();
    if DEPTH.fetch_sub(1, Ordering::SeqCst) == 1 {
        handler::restore();
        REQUESTED.store(false, Ordering::SeqCst);
    }
    (r, was)
}

#[cfg(test)]
pub(crate) fn request_for_test() {
    REQUESTED.store(true, Ordering::SeqCst);
}
