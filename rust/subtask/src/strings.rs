//! Rust strings as the C ABI takes them.

use std::ffi::CString;
use std::os::raw::c_char;

use crate::Error;

/// `s` as a C string; `ErrorKind::Argument` naming `what` if it holds a NUL byte.
pub(crate) fn c_string(s: &str, what: &str) -> Result<CString, Error> {
    CString::new(s).map_err(|_| Error::argument(format!("{} holds a NUL byte", what)))
}

/// A node's command line (the program's name first) as the kits' `argc` and `argv`.
pub(crate) struct Argv {
    strings: Vec<CString>, // what `pointers` point into
    pointers: Vec<*mut c_char>,
}

impl Argv {
    /// `None` (after saying so on stderr) if an argument holds a NUL byte.
    pub(crate) fn new(args: &[String], caller: &str) -> Option<Argv> {
        let strings: Result<Vec<CString>, _> = args.iter().map(|a| CString::new(a.as_str())).collect();
        let strings = match strings {
            Ok(s) => s,
            Err(_) => {
                eprintln!("{}: an argument holds a NUL byte", caller);
                return None;
            }
        };
        let mut pointers: Vec<*mut c_char> = strings.iter().map(|s| s.as_ptr() as *mut c_char).collect();
        pointers.push(std::ptr::null_mut());
        Some(Argv { strings, pointers })
    }

    pub(crate) fn argc(&self) -> i32 {
        self.strings.len() as i32
    }

    pub(crate) fn argv(&mut self) -> *mut *mut c_char {
        self.pointers.as_mut_ptr()
    }
}

/// Config overrides ("key.path=value", as the programs' --set) as the C ABI's array and count.
pub(crate) struct Overrides {
    _strings: Vec<CString>, // what `pointers` point into
    pointers: Vec<*const c_char>,
}

impl Overrides {
    pub(crate) fn new(sets: &[String]) -> Result<Overrides, Error> {
        let strings = sets.iter().map(|s| c_string(s, &format!("the override '{}'", s))).collect::<Result<Vec<_>, _>>()?;
        let pointers = strings.iter().map(|s| s.as_ptr()).collect();
        Ok(Overrides { _strings: strings, pointers })
    }

    pub(crate) fn as_ptr(&self) -> *const *const c_char {
        self.pointers.as_ptr()
    }

    pub(crate) fn count(&self) -> i32 {
        self.pointers.len() as i32
    }
}
