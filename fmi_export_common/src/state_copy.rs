//! FMU state copies (GetFMUState & co.), the same object in every FMI layer: the model cloned,
//! the layer's own state beside it, and the serialized form once asked for.

use fmu_model::call::{error, Failure};

use crate::live::{LiveTag, Tagged};
use crate::pointers::slice_mut;

/// An FMU state copy of model `M` with the layer state `L`. `repr(C)` keeps the tag first.
#[repr(C)]
pub struct StateCopy<M, L> {
    tag: LiveTag,
    /// The model as it was when copied.
    pub model: M,
    /// The layer's state as it was when copied.
    pub layer: L,
    /// Serialized form, computed on first request (the copy never changes afterwards).
    bytes: Option<Vec<u8>>,
}

impl<M: 'static, L> StateCopy<M, L> {
    /// A copy tagged as kind `magic` (the layer's mark for its state copies).
    pub fn new(magic: u64, model: M, layer: L) -> Self {
        Self { tag: LiveTag::new::<M>(magic), model, layer, bytes: None }
    }

    /// The same copy, known to serialize to `bytes` (it was deserialized from them).
    pub fn with_bytes(self, bytes: Vec<u8>) -> Self {
        Self { bytes: Some(bytes), ..self }
    }

    /// The serialized form, written by `serialize` on the first request only.
    pub fn serialized(
        &mut self,
        serialize: impl FnOnce(&Self) -> Result<Vec<u8>, Failure>,
    ) -> Result<&[u8], Failure> {
        if self.bytes.is_none() {
            self.bytes = Some(serialize(self)?);
        }
        Ok(self.bytes.as_deref().unwrap_or_default())
    }
}

// SAFETY: `repr(C)` with the tag as first field.
unsafe impl<M, L> Tagged for StateCopy<M, L> {
    fn tag_mut(&mut self) -> &mut LiveTag {
        &mut self.tag
    }
}

/// Copies `bytes` into the importer's buffer of `size` bytes (SerializeFMUState), which must
/// be the serialized size it was told.
///
/// # Safety
/// As [`slice_mut`] for `buffer` and `size`.
pub unsafe fn write_serialized(bytes: &[u8], buffer: *mut u8, size: usize) -> Result<(), Failure> {
    if size != bytes.len() {
        return Err(error(format!("size {size} does not match the serialized size {}", bytes.len())));
    }
    // SAFETY: FMI contract: `size` writable bytes.
    let dst = unsafe { slice_mut(buffer, size, "serializedState")? };
    dst.copy_from_slice(bytes);
    Ok(())
}
