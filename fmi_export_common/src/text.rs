//! C strings in both directions.

use std::ffi::{c_char, CStr, CString};

use fmu_model::call::Failure;

use crate::pointers::slice;

/// The text at `p`; `None` for NULL or text that is not UTF-8.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string that outlives `'a` (the FMI contract).
pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    // SAFETY: FMI contract: NULL or a NUL-terminated string.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_str().ok()).flatten()
}

/// `n` strings at `p` (like the categories of SetDebugLogging), each read by [`c_str`].
///
/// # Safety
/// As [`slice`] for the array, and each entry as [`c_str`].
pub unsafe fn c_str_list<'a>(
    p: *const *const c_char,
    n: usize,
    what: &str,
) -> Result<Vec<Option<&'a str>>, Failure> {
    // SAFETY: FMI contract; each entry is NULL or a C string.
    let pointers = unsafe { slice(p, n, what) }?;
    Ok(pointers.iter().map(|&s| unsafe { c_str(s) }).collect())
}

/// A C string for a message: interior NULs are shown as `\0` rather than cutting it short.
pub fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

/// A C string for a log message of FMI 2.0 or FMI 3.0, whose importers read `#...#` as a
/// reference to a variable: every literal `#` is written `##` (FMI 2.0 section 2.1.5, FMI 3.0
/// section 2.3.1). The layers write no variable references, so every `#` is literal (an
/// instance name, a path, a model's text).
pub fn c_message(s: &str) -> CString {
    c_text(&s.replace('#', "##"))
}
