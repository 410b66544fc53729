//! Failures of the C ABI as Rust errors: a kind (from the status code) and the C++ message.
use std::ffi::CStr;
use std::fmt;
use std::os::raw::c_int;

use subtask_sys as sys;

/// What kind of failure a status code names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// A NULL pointer, a wrong size, an unknown name, a gain out of range.
    Argument,
    /// An input held NaN or an infinity.
    NotFinite,
    /// A file that could not be read or parsed (URDF, config).
    File,
    /// A peer sent nothing within the deadline.
    Timeout,
    /// A stop was requested.
    Stopped,
    /// Anything else.
    Failed,
}

/// A failed call: its kind and the C++ message ("subtask_model_load: ...").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    pub kind: ErrorKind,
    pub message: String,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

impl Error {
    pub(crate) fn argument(message: String) -> Error {
        Error { kind: ErrorKind::Argument, message }
    }
}

/// Ok for SUBTASK_OK; otherwise the calling thread's last error.
pub(crate) fn check(code: c_int) -> Result<(), Error> {
    let kind = match code {
        sys::SUBTASK_OK => return Ok(()),
        sys::SUBTASK_E_ARGUMENT => ErrorKind::Argument,
        sys::SUBTASK_E_NOT_FINITE => ErrorKind::NotFinite,
        sys::SUBTASK_E_FILE => ErrorKind::File,
        sys::SUBTASK_E_TIMEOUT => ErrorKind::Timeout,
        sys::SUBTASK_E_STOPPED => ErrorKind::Stopped,
        _ => ErrorKind::Failed,
    };
    // SAFETY: subtask_last_error() returns a NUL-terminated string that lives until this
    // thread's next failing call; it is copied at once.
    let message = unsafe { CStr::from_ptr(sys::subtask_last_error()) }.to_string_lossy().into_owned();
    Err(Error { kind, message })
}

/// What a callback of a node kit returns to C: 0 for `Ok`, else 1 after printing
/// "`who` `what`: message" (`who`: "controller_node: the law's", say); a panic is caught here,
/// as it must not unwind into C, and reported the same way.
pub(crate) fn callback_code(who: &str, what: &str, r: std::thread::Result<Result<(), String>>) -> c_int {
    match r {
        Ok(Ok(())) => 0,
        Ok(Err(message)) => {
            eprintln!("{} {}: {}", who, what, message);
            1
        }
        Err(_) => {
            eprintln!("{} {} panicked", who, what);
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::callback_code;
    use std::panic::catch_unwind;

    #[test]
    fn a_callbacks_error_or_panic_is_a_failure_for_c() {
        assert_eq!(callback_code("test:", "ok", Ok(Ok(()))), 0);
        assert_eq!(callback_code("test:", "err", Ok(Err("refused".to_string()))), 1);
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let panicked = catch_unwind(|| -> Result<(), String> { panic!("in a callback") });
        std::panic::set_hook(hook);
        assert_eq!(callback_code("test:", "panic", panicked), 1);
    }
}
