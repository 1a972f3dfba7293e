//! Logging through the master's `fmi2CallbackLogger`, with the FMU's log categories.

use crate::ffi::LoggerCallback;
use crate::Status;
use std::ffi::CString;
use std::fmt;

/// The log categories declared in modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Warnings.
    Warning,
    /// Refused calls and values.
    Error,
    /// Internal failures.
    Fatal,
    /// Every FMI call.
    Calls,
}

impl Category {
    const ALL: [Category; 4] = [
        Category::Warning,
        Category::Error,
        Category::Fatal,
        Category::Calls,
    ];

    /// The category's name in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Category::Warning => "logStatusWarning",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
            Category::Calls => "logCalls",
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// The master's logger and which categories are on.
///
/// Rule: `logStatusError` and `logStatusFatal` are on from the start, whatever `loggingOn`
/// says, so a refused call is always explained; they go off only when the master names them
/// in fmi2SetDebugLogging. The other categories follow `loggingOn`.
#[derive(Debug)]
pub struct Logger {
    callback: LoggerCallback,
    instance_name: CString,
    enabled: [bool; 4],
}

impl Logger {
    /// A logger for `instance_name` with debug logging `logging_on`.
    pub fn new(callback: LoggerCallback, instance_name: &str, logging_on: bool) -> Self {
        let mut logger = Logger {
            callback,
            instance_name: to_c_string(instance_name),
            enabled: [false; 4],
        };
        logger.reset(logging_on);
        logger
    }

    /// Back to the settings of a new instance with `logging_on`.
    pub fn reset(&mut self, logging_on: bool) {
        for c in Category::ALL {
            self.enabled[c.index()] = logging_on || matches!(c, Category::Error | Category::Fatal);
        }
    }

    /// fmi2SetDebugLogging: no names switches every category; otherwise each name must be a
    /// declared category (`logAll` means all of them). Unknown names change nothing and
    /// are returned as the error.
    pub fn set_categories<'a>(&mut self, on: bool, names: &[&'a str]) -> Result<(), &'a str> {
        if names.is_empty() {
            self.enabled = [on; 4];
            return Ok(());
        }
        let mut enabled = self.enabled;
        for &name in names {
            if name == "logAll" {
                enabled = [on; 4];
                continue;
            }
            let category = Category::ALL
                .iter()
                .find(|c| c.name() == name)
                .ok_or(name)?;
            enabled[category.index()] = on;
        }
        self.enabled = enabled;
        Ok(())
    }

    /// Whether messages of `category` are delivered.
    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category.index()]
    }

    /// Sends `message` to the master if `category` is on. The text reaches the master as it
    /// is: it is passed as the argument of a `"%s"` format, never as the format itself.
    pub fn log(&self, status: Status, category: Category, message: fmt::Arguments<'_>) {
        if !self.is_enabled(category) {
            return;
        }
        let text = to_c_string(&message.to_string());
        let category = to_c_string(category.name());
        self.callback
            .call(&self.instance_name, status, &category, &text);
    }
}

/// A C string of `s`, with any interior NUL replaced so the message is not cut short.
fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{fffd}")).unwrap_or_default()
}
