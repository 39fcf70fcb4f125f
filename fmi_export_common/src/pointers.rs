//! Arrays and out-parameters from the importer: NULL, misaligned and oversized arguments are
//! errors, never undefined behaviour (as far as a pointer can be checked at all).

use fmu_model::call::{error, Failure};

/// `n` elements at `p` as a slice; NULL is allowed only for `n == 0`. `what` names the
/// argument in messages.
///
/// # Safety
/// If `p` is non-null, aligned and `n` is in range, `p` must point to `n` valid elements that
/// outlive `'a` (the FMI contract for array arguments).
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(error(format!("{what} is NULL but the count is {n}")));
    }
    if !p.is_aligned() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(error(format!("{what} is misaligned or the count {n} is too large")));
    }
    // SAFETY: non-null, aligned, size in range; the importer guarantees `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable variant of [`slice`].
///
/// # Safety
/// As [`slice`], and the elements must be writable and not aliased during `'a`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    // SAFETY: checked like `slice`; the importer guarantees `n` writable elements.
    unsafe {
        slice(p.cast_const(), n, what)?;
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// A writable out-parameter.
///
/// # Safety
/// As [`slice_mut`] with one element.
pub unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, Failure> {
    // SAFETY: as `slice_mut` with one element.
    Ok(&mut unsafe { slice_mut(p, 1, what) }?[0])
}
