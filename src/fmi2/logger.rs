//! Logging through the importer's `fmi2CallbackLogger`, filtered by the categories of
//! `fmi2SetDebugLogging`.
//!
//! Policy: messages of status Error/Fatal are always passed on (an importer must learn why a call
//! failed); all others only when their category is enabled. `loggingOn = true` at instantiation
//! enables every category. The message is always passed as the argument of a "%s" format.

use std::ffi::CString;
use std::fmt;

use super::Status;
use super::ffi::{LoggerFn, fmi2CallbackLogger, fmi2ComponentEnvironment};

/// The log categories declared in `<LogCategories>` (the names the FMI 2.0 standard suggests).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// instantiation, initialization, parameter changes, state save/restore, one-off events
    Events,
    StatusWarning,
    StatusDiscard,
    StatusError,
    StatusFatal,
    /// enables every category
    All,
}

/// (category, name, description) of every category, in `<LogCategories>` order.
pub const CATEGORIES: [(Category, &str, &str); 6] = [
    (
        Category::Events,
        "logEvents",
        "Instantiation, initialization, parameter changes, FMU state handling and model events",
    ),
    (
        Category::StatusWarning,
        "logStatusWarning",
        "Calls that return fmi2Warning",
    ),
    (
        Category::StatusDiscard,
        "logStatusDiscard",
        "Calls that return fmi2Discard",
    ),
    (
        Category::StatusError,
        "logStatusError",
        "Calls that return fmi2Error (always logged)",
    ),
    (
        Category::StatusFatal,
        "logStatusFatal",
        "Calls that return fmi2Fatal (always logged)",
    ),
    (Category::All, "logAll", "Every message"),
];

impl Category {
    pub fn name(self) -> &'static str {
        CATEGORIES
            .iter()
            .find(|c| c.0 == self)
            .map(|c| c.1)
            .unwrap_or("logAll")
    }
    fn bit(self) -> u8 {
        1 << (self as u8)
    }
    /// The category that reports a call returning `status`.
    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Ok => Category::Events,
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
        }
    }
}

/// A Rust closure receiving (status, category, message).
type RustSink = Box<dyn Fn(Status, Category, &str) + Send>;

/// Where messages go.
enum Sink {
    /// nowhere (tests, packaging)
    Silent,
    /// the importer's C callback
    C {
        callback: LoggerFn,
        env: fmi2ComponentEnvironment,
    },
    /// a Rust closure (unit tests of models)
    Rust(RustSink),
}

/// The logger of one instance.
pub struct Logger {
    sink: Sink,
    instance_name: CString,
    /// bit per enabled [`Category`]
    enabled: u8,
}

// The environment pointer belongs to the importer, which may move an instance between threads
// (never use it from two threads at once, as FMI requires).
unsafe impl Send for Logger {}

impl Logger {
    /// A logger that drops every message.
    pub fn silent() -> Logger {
        Logger {
            sink: Sink::Silent,
            instance_name: CString::default(),
            enabled: 0,
        }
    }

    /// A logger that hands every enabled message to `f` (for unit tests of models).
    pub fn to_closure(
        f: impl Fn(Status, Category, &str) + Send + 'static,
        all_enabled: bool,
    ) -> Logger {
        Logger {
            sink: Sink::Rust(Box::new(f)),
            instance_name: CString::default(),
            enabled: if all_enabled { 0xff } else { 0 },
        }
    }

    /// The importer's logger. `callback` None gives a silent logger.
    pub(crate) fn from_callback(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        let sink = match callback {
            Some(callback) => Sink::C { callback, env },
            None => Sink::Silent,
        };
        Logger {
            sink,
            instance_name: c_string(instance_name),
            enabled: if logging_on { 0xff } else { 0 },
        }
    }

    /// Is `category` enabled (errors always are)?
    pub fn enabled(&self, category: Category) -> bool {
        matches!(category, Category::StatusError | Category::StatusFatal)
            || self.enabled & (category.bit() | Category::All.bit()) != 0
    }

    /// `fmi2SetDebugLogging`: no categories → all set to `on`; else the named ones. Returns the
    /// names that are not categories of this FMU.
    pub(crate) fn set_categories(&mut self, on: bool, names: &[&str]) -> Vec<String> {
        let mut unknown = Vec::new();
        let mut mask = 0u8;
        if names.is_empty() {
            mask = 0xff;
        }
        for n in names {
            match CATEGORIES.iter().find(|c| c.1 == *n) {
                Some(c) => {
                    mask |= if c.0 == Category::All {
                        0xff
                    } else {
                        c.0.bit()
                    }
                }
                None => unknown.push(n.to_string()),
            }
        }
        if on {
            self.enabled |= mask;
        } else {
            self.enabled &= !mask;
        }
        unknown
    }

    /// Logs `message` with `status` in `category` if the category is enabled.
    pub fn log(&self, status: Status, category: Category, message: fmt::Arguments<'_>) {
        if !self.enabled(category) {
            return;
        }
        match &self.sink {
            Sink::Silent => {}
            Sink::Rust(f) => f(status, category, &message.to_string()),
            Sink::C { callback, env } => {
                let text = c_string(&message.to_string());
                let cat = c_string(category.name());
                // SAFETY: the importer guarantees the callback and its environment stay valid while
                // the instance lives; every string argument is NUL-terminated and outlives the call.
                unsafe {
                    callback(
                        *env,
                        self.instance_name.as_ptr(),
                        status.to_c(),
                        cat.as_ptr(),
                        c"%s".as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
        }
    }

    /// An informational event (category logEvents).
    pub fn event(&self, message: fmt::Arguments<'_>) {
        self.log(Status::Ok, Category::Events, message);
    }
    /// A warning (category logStatusWarning).
    pub fn warning(&self, message: fmt::Arguments<'_>) {
        self.log(Status::Warning, Category::StatusWarning, message);
    }
    /// A discarded step (category logStatusDiscard).
    pub fn discard(&self, message: fmt::Arguments<'_>) {
        self.log(Status::Discard, Category::StatusDiscard, message);
    }
    /// An error (category logStatusError, always logged).
    pub fn error(&self, message: fmt::Arguments<'_>) {
        self.log(Status::Error, Category::StatusError, message);
    }
}

/// A C string of `s` with interior NULs replaced by spaces.
pub(crate) fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    #[test]
    fn categories_filter_messages() {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let s2 = seen.clone();
        let mut log = Logger::to_closure(
            move |st, c, m| s2.lock().unwrap().push((st, c, m.to_string())),
            false,
        );
        log.event(format_args!("hidden"));
        log.error(format_args!("shown {}", 1));
        assert!(log.set_categories(true, &["logEvents", "nope"]) == vec!["nope".to_string()]);
        log.event(format_args!("now shown"));
        log.warning(format_args!("still hidden"));
        log.set_categories(true, &[]);
        log.warning(format_args!("warning shown"));
        log.set_categories(false, &["logAll"]);
        log.warning(format_args!("hidden again"));
        let seen = seen.lock().unwrap();
        let texts: Vec<&str> = seen.iter().map(|x| x.2.as_str()).collect();
        assert_eq!(texts, ["shown 1", "now shown", "warning shown"]);
    }
}
