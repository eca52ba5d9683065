//! The logger an imported FMU calls (`fmi2CallbackLogger`, FMI 2.0.5 §2.1.5).
//!
//! The callback is printf-style and variadic, which stable Rust cannot define. The C shim
//! `csrc/logger.c` (compiled by build.rs with `cc`) is the function the FMU gets: it
//! formats the message with `vsnprintf` — so both FMUs that log `"%s", text` and FMUs that
//! pass the text itself as the format work, and a `%` in an argument cannot hurt the
//! host — and passes the finished text to [`log_sink`], a plain `extern "C"` Rust function
//! whose pointer is the first field of the per-instance [`LogEnv`] (the
//! `componentEnvironment`). The sink keeps the last messages of each instance, so an
//! error can quote what the FMU said, and prints warnings and errors to stderr.

use curvebridge_fmi2::types::{fmi2ComponentEnvironment, fmi2Status, fmi2String};
use std::collections::VecDeque;
use std::ffi::CStr;
use std::os::raw::{c_char, c_int, c_void};
use std::sync::Mutex;

unsafe extern "C" {
    /// The variadic logger of csrc/logger.c.
    pub fn curvebridge_fmi2_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        ...
    );
}

type SinkFn = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// How many messages of one instance are kept for error reports.
const KEEP: usize = 16;

/// The component environment of one FMU instance. `#[repr(C)]` with the sink first: the C
/// shim reads only that field.
#[repr(C)]
pub struct LogEnv {
    sink: SinkFn,
    /// Print informational (fmi2OK) messages too, not only warnings and errors.
    pub verbose: bool,
    messages: Mutex<VecDeque<String>>,
}

impl LogEnv {
    /// A boxed environment (its address is handed to the FMU and must not move).
    pub fn new(verbose: bool) -> Box<Self> {
        Box::new(LogEnv {
            sink: log_sink,
            verbose,
            messages: Mutex::new(VecDeque::new()),
        })
    }

    /// The messages logged since the last call, oldest first, joined with "; ".
    pub fn take_messages(&self) -> String {
        let mut m = self.messages.lock().unwrap_or_else(|p| p.into_inner());
        let text: Vec<String> = m.drain(..).collect();
        text.join("; ")
    }

    /// Keep one message, and print it when it is a warning or worse (`notable`) or the
    /// log is verbose (also the FMI 3.0 importer's logger, which has no format string).
    pub fn record(
        &self,
        instance: &str,
        status: &str,
        notable: bool,
        category: &str,
        message: &str,
    ) {
        let line = if category.is_empty() {
            format!("{status}: {message}")
        } else {
            format!("{status} [{category}]: {message}")
        };
        if notable || self.verbose {
            if instance.is_empty() {
                eprintln!("fmu: {line}");
            } else {
                eprintln!("fmu '{instance}': {line}");
            }
        }
        self.push(line);
    }

    fn push(&self, line: String) {
        let mut m = self.messages.lock().unwrap_or_else(|p| p.into_inner());
        if m.len() == KEEP {
            m.pop_front();
        }
        m.push_back(line);
    }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid for the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

fn status_name(status: c_int) -> &'static str {
    match status {
        0 => "fmi2OK",
        1 => "fmi2Warning",
        2 => "fmi2Discard",
        3 => "fmi2Error",
        4 => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "unknown status",
    }
}

/// Receives one formatted message from the C shim.
unsafe extern "C" fn log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // Never unwind into the FMU.
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env is the LogEnv this crate passed to fmi2Instantiate, alive until
        // after fmi2FreeInstance.
        let env = unsafe { &*(env as *const LogEnv) };
        let (instance, category, message) = (text(instance), text(category), text(message));
        env.record(
            &instance,
            status_name(status),
            status >= 1,
            &category,
            &message,
        );
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use curvebridge_fmi2::types::fmi2CallbackLogger;

    /// The C shim formats printf-style arguments and passes a "%s" message through intact.
    #[test]
    fn shim_formats_and_keeps_messages() {
        let env = LogEnv::new(false);
        let ptr = &*env as *const LogEnv as *mut c_void;
        // The shim has the header's logger type.
        let _typed: fmi2CallbackLogger = Some(curvebridge_fmi2_logger);
        let f = curvebridge_fmi2_logger;
        unsafe {
            f(
                ptr,
                c"inst".as_ptr(),
                fmi2Status::fmi2OK,
                c"logAll".as_ptr(),
                c"step %d at t = %g".as_ptr(),
                7 as c_int,
                0.5f64,
            );
            f(
                ptr,
                c"inst".as_ptr(),
                fmi2Status::fmi2OK,
                std::ptr::null(),
                c"%s".as_ptr(),
                c"100% done".as_ptr(),
            );
        }
        assert_eq!(
            env.take_messages(),
            "fmi2OK [logAll]: step 7 at t = 0.5; fmi2OK: 100% done"
        );
        assert_eq!(env.take_messages(), "");
    }
}
