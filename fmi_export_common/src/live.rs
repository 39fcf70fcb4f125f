//! Objects the layer hands to C as opaque pointers (instances, FMU state copies): a tag at
//! their start lets the layer recognise, best effort, a pointer that is foreign, of another
//! model, or already freed, before anything else is read through it.

use std::any::TypeId;
use std::ffi::c_void;

use fmu_model::call::{error, Failure};

/// The start of every object handed out: what kind of object (`magic`, e.g. `"FMI2INST"`) for
/// which model type.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LiveTag {
    magic: u64,
    type_id: TypeId,
}

impl LiveTag {
    /// The tag of a live object of kind `magic` for model type `M`.
    pub fn new<M: 'static>(magic: u64) -> Self {
        Self { magic, type_id: TypeId::of::<M>() }
    }
}

/// An object that starts with its [`LiveTag`].
///
/// # Safety
/// The type is `#[repr(C)]` and its first field is a [`LiveTag`], so that the tag can be read
/// through a pointer before the type of the object behind it is known.
pub unsafe trait Tagged {}

/// Hands `object` to C: a pointer that [`live`] recognises until [`free`].
pub fn into_pointer<T: Tagged>(object: T) -> *mut c_void {
    Box::into_raw(Box::new(object)).cast()
}

/// The object behind `p`, if it is a live one with tag `expected`.
///
/// # Safety
/// `p` is NULL or a pointer the importer got from this layer (the FMI contract); only the tag
/// is read before it is confirmed, and a freed object is recognised only as long as its memory
/// was not reused.
pub unsafe fn live<'a, T: Tagged>(p: *mut c_void, expected: LiveTag) -> Option<&'a mut T> {
    let p = p.cast::<T>();
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: non-null and aligned for `T`, hence for the tag at its start (`Tagged`).
    unsafe {
        if p.cast::<LiveTag>().read() != expected {
            return None;
        }
        Some(&mut *p)
    }
}

/// The FMU state copy behind `p`: as [`live`], with errors that name the argument `what`.
///
/// # Safety
/// As [`live`].
pub unsafe fn live_state<'a, T: Tagged>(
    p: *mut c_void,
    expected: LiveTag,
    what: &str,
) -> Result<&'a mut T, Failure> {
    if p.is_null() {
        return Err(error(format!("{what} is NULL")));
    }
    // SAFETY: as `live`.
    unsafe { live(p, expected) }
        .ok_or_else(|| error(format!("{what} is not a live FMU state of this model (freed or foreign)")))
}

/// Frees an object from [`into_pointer`], clearing its tag first so that a stale pointer to it
/// is refused for as long as the memory is not reused.
///
/// # Safety
/// `object` came from [`into_pointer`] (found by [`live`]) and is not used afterwards.
pub unsafe fn free<T: Tagged>(object: &mut T) {
    let p: *mut T = object;
    // SAFETY: the tag is the first field (`Tagged`); the object was allocated by `Box` in
    // `into_pointer`, and the caller gives up the reference.
    unsafe {
        (*p.cast::<LiveTag>()).magic = 0;
        drop(Box::from_raw(p));
    }
}

/// Stores the FMU state copy `value` in `*slot` (GetFMUState, DeserializeFMUState): a new
/// object if `*slot` is NULL, else overwriting the live copy there, as the standards ask.
///
/// # Safety
/// `slot` as [`crate::pointers::out`]; `*slot` as [`live`].
pub unsafe fn store_state<T: Tagged>(
    slot: *mut *mut c_void,
    value: T,
    expected: LiveTag,
    what: &str,
) -> Result<(), Failure> {
    // SAFETY: `slot` is checked by `out`; an existing copy is validated by `live_state`.
    unsafe {
        let slot = crate::pointers::out(slot, what)?;
        if slot.is_null() {
            *slot = into_pointer(value);
        } else {
            *live_state::<T>(*slot, expected, what)? = value;
        }
    }
    Ok(())
}

/// Frees the FMU state copy in `*slot` and sets `*slot` to NULL (FreeFMUState); a NULL copy
/// is nothing to free.
///
/// # Safety
/// `slot` as [`crate::pointers::out`]; `*slot` as [`live`].
pub unsafe fn free_state<T: Tagged>(
    slot: *mut *mut c_void,
    expected: LiveTag,
    what: &str,
) -> Result<(), Failure> {
    // SAFETY: as `store_state`; the copy was allocated by `into_pointer`.
    unsafe {
        let slot = crate::pointers::out(slot, what)?;
        if slot.is_null() {
            return Ok(());
        }
        free(live_state::<T>(*slot, expected, what)?);
        *slot = std::ptr::null_mut();
    }
    Ok(())
}
