//! Test-only fault injection (feature `fault-injection`, off by default, never in a
//! packaged FMU): makes the next call of a named export panic *inside* its panic boundary,
//! so that tests can show what a panic does there (fmi2Fatal, the instance unusable, the
//! process alive).
//!
//! The trigger is per thread, so tests running in parallel do not disturb each other, and
//! one-shot: [`arm`] it, make the call, and the call after it runs normally again.

use std::cell::Cell;

thread_local! {
    static ARMED: Cell<Option<&'static str>> = const { Cell::new(None) };
}

/// Makes the next call of `function` (an export name, e.g. `"fmi2DoStep"`) on this thread
/// panic inside its panic boundary.
pub fn arm(function: &'static str) {
    ARMED.with(|a| a.set(Some(function)));
}

/// Cancels an [`arm`] that has not fired yet.
pub fn disarm() {
    ARMED.with(|a| a.set(None));
}

/// Called by the glue at the start of `function`'s body, inside the panic boundary: panics
/// if `function` was armed on this thread.
pub fn trip(function: &str) {
    if ARMED.with(|a| a.get()) == Some(function) {
        disarm();
        panic!("fault injection: deliberate panic in {function}");
    }
}
