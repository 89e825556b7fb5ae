//! Stopping on Ctrl-C and `kill`: every twinsync process ends its session on SIGINT or SIGTERM
//! the same way, by a flag its loops read, so a summary and a recording are still written.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

static STOP: OnceLock<Arc<AtomicBool>> = OnceLock::new();

extern "C" fn on_signal(_: libc::c_int) {
    // a load of an initialised OnceLock and a store to an atomic: both async-signal-safe
    if let Some(stop) = STOP.get() {
        stop.store(true, Ordering::Relaxed);
    }
}

/// The process's stop flag, set by SIGINT and SIGTERM from now on (installing again is harmless:
/// the flag is one per process).
pub fn stop_on_signals() -> Arc<AtomicBool> {
    let stop = STOP.get_or_init(|| Arc::new(AtomicBool::new(false))).clone();
    // SAFETY: the handler is async-signal-safe (above) and the flag it sets exists before it runs.
    unsafe {
        libc::signal(libc::SIGINT, on_signal as *const () as libc::sighandler_t);
        libc::signal(libc::SIGTERM, on_signal as *const () as libc::sighandler_t);
    }
    stop
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sigterm_sets_the_flag_and_the_process_lives_on() {
        let stop = stop_on_signals();
        assert!(Arc::ptr_eq(&stop, &stop_on_signals()), "one flag per process");
        assert!(!stop.load(Ordering::Relaxed));
        // SAFETY: raise delivers SIGTERM to this thread; the handler above takes it.
        assert_eq!(unsafe { libc::raise(libc::SIGTERM) }, 0);
        assert!(stop.load(Ordering::Relaxed), "SIGTERM set the flag");
    }
}
