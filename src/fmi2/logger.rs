//! The importer's logger: the copied callback, the debug-logging settings, and the FMI
//! rules for passing a message (`"%s"` as the format, `#` escaped).

use std::ffi::CString;

use super::errors::CallError;
use super::ffi::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use crate::vars::table::LOG_CATEGORIES;

/// Copied logger callback and the debug-logging settings.
pub struct Logger {
    pub callback: Fmi2CallbackLogger,
    pub env: Fmi2ComponentEnvironment,
    pub name: CString,
    pub debug: bool,
    pub categories: Vec<bool>,
}

impl Logger {
    /// fmi2SetDebugLogging: switch debug logging and the named categories (all of them for
    /// none or `logAll`) on or off. An unknown category changes nothing.
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), CallError> {
        let mut which = Vec::with_capacity(names.len());
        for name in names {
            match LOG_CATEGORIES.iter().position(|(c, _)| c == name) {
                Some(i) => which.push(i),
                None => {
                    return Err(CallError::UnknownCategory {
                        name: name.clone(),
                        known: LOG_CATEGORIES.iter().map(|c| c.0).collect(),
                    });
                }
            }
        }
        let all = LOG_CATEGORIES.iter().position(|(c, _)| *c == "logAll");
        self.debug = on;
        if which.is_empty() || which.iter().any(|i| Some(*i) == all) {
            self.categories.iter_mut().for_each(|c| *c = on);
        } else {
            for i in which {
                self.categories[i] = on;
            }
            self.debug = self.categories.iter().any(|c| *c);
        }
        Ok(())
    }

    /// Whether a message of this status and category would be passed on. Errors and fatals
    /// always go out; warnings and discards unless their category was switched off with
    /// fmi2SetDebugLogging (they say why a call did not fully succeed); the rest only with
    /// debug logging on and the category enabled.
    pub fn enabled(&self, status: Fmi2Status, category: &str) -> bool {
        let on = || {
            LOG_CATEGORIES
                .iter()
                .position(|(c, _)| *c == category)
                .is_some_and(|i| self.categories[i])
        };
        self.callback.is_some()
            && (status >= Fmi2Status::Error
                || (matches!(status, Fmi2Status::Warning | Fmi2Status::Discard) && on())
                || (self.debug && on()))
    }

    /// Log `message` under `category` if [`Self::enabled`]. `#` is FMI's escape: written `##`.
    pub fn log(&self, status: Fmi2Status, category: &str, message: &str) {
        let Some(cb) = self.callback else { return };
        if !self.enabled(status, category) {
            return;
        }
        let text = message.replace('#', "##").replace('\0', " ");
        let (Ok(msg), Ok(cat)) = (CString::new(text), CString::new(category)) else {
            return;
        };
        // SAFETY: the importer gave us this callback and promised it stays valid for the
        // instance's lifetime; "%s" consumes exactly the one string argument we pass.
        unsafe {
            cb(
                self.env,
                self.name.as_ptr(),
                status as i32,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }
}
