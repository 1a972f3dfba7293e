//! Capturing the FMU's log messages in tests: the fmi crate's C logger (the callbacks of
//! `support::callbacks`) forwards them to the `log` crate, and this logger keeps them per
//! thread. Included with `#[path]` by the tests that read messages.

use std::cell::RefCell;

struct Capture;

thread_local! {
    static LOG: RefCell<Vec<(log::Level, String)>> = const { RefCell::new(Vec::new()) };
}

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata<'_>) -> bool {
        true
    }
    fn log(&self, record: &log::Record<'_>) {
        LOG.with(|l| {
            l.borrow_mut()
                .push((record.level(), record.args().to_string()))
        });
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

/// Installs the capturing logger (once per process; later calls do nothing).
pub fn install_capture() {
    let _ = log::set_logger(&CAPTURE);
    log::set_max_level(log::LevelFilter::Trace);
}

/// The messages logged on this thread since the last call, with their level.
pub fn take_log() -> Vec<(log::Level, String)> {
    LOG.with(|l| l.borrow_mut().drain(..).collect())
}
