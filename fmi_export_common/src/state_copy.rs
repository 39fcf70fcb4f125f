//! FMU state copies and the six functions on them (Get, Set, Free, SerializedSize, Serialize,
//! Deserialize FMU state), which FMI 2.0 and FMI 3.0 define alike: the copy holds the model
//! cloned, the layer's own state beside it, and the serialized form once asked for. Each layer
//! says through [`StateHost`] what its instance keeps and how it writes and reads the bytes.

use std::ffi::c_void;

use fmu_model::call::{error, Failure};
use fmu_model::{Interface, Model};

use crate::live::{free_state, live_state, store_state, LiveTag, Tagged};
use crate::pointers::{out, slice, slice_mut};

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
unsafe impl<M, L> Tagged for StateCopy<M, L> {}

/// Copies `bytes` into the importer's buffer of `size` bytes (SerializeFMUState), which must
/// be the serialized size it was told.
///
/// # Safety
/// As [`slice_mut`] for `buffer` and `size`.
unsafe fn write_serialized(bytes: &[u8], buffer: *mut u8, size: usize) -> Result<(), Failure> {
    if size != bytes.len() {
        return Err(error(format!("size {size} does not match the serialized size {}", bytes.len())));
    }
    // SAFETY: FMI contract: `size` writable bytes.
    let dst = unsafe { slice_mut(buffer, size, "serializedState")? };
    dst.copy_from_slice(bytes);
    Ok(())
}

/// An instance as the FMU state functions see it.
pub trait StateHost {
    /// The model.
    type Model: Model;
    /// The layer's own state, kept in a copy beside the model.
    type Layer: Copy;
    /// Marks the layer's live copies (cleared when freed).
    const COPY_MAGIC: u64;
    /// How the standard spells the FMU state in argument and capability names: `FMUstate`
    /// (FMI 2.0) or `FMUState` (FMI 3.0).
    const STATE_NAME: &'static str;

    /// The model's interface (with its capabilities), the model and the layer state now: what
    /// a copy is taken from and put back into.
    fn parts(&mut self) -> (&Interface, &mut Self::Model, &mut Self::Layer);
    /// The serialized form of `copy`.
    fn serialize(&self, copy: &StateCopy<Self::Model, Self::Layer>) -> Result<Vec<u8>, Failure>;
    /// The layer state and the model's bytes in serialized `bytes`, if this build wrote them.
    fn parse<'a>(&self, bytes: &'a [u8]) -> Result<(Self::Layer, &'a [u8]), Failure>;
    /// Refuses a restored `model` that does not belong beside `layer` (state machine and clock,
    /// see [`fmu_model::state_frame::check_progress`]): each part may be consistent on its own.
    fn check_restored(layer: &Self::Layer, model: &Self::Model) -> Result<(), Failure>;
}

type CopyOf<H> = StateCopy<<H as StateHost>::Model, <H as StateHost>::Layer>;

fn tag<H: StateHost>() -> LiveTag {
    LiveTag::new::<H::Model>(H::COPY_MAGIC)
}

/// Refuses the function unless the FMU declares capability `can<what><STATE_NAME>`.
fn require<H: StateHost>(ok: bool, what: &str) -> Result<(), Failure> {
    if ok {
        Ok(())
    } else {
        Err(error(format!("not supported by this FMU (can{what}{}=false)", H::STATE_NAME)))
    }
}

fn can_get_and_set<H: StateHost>(host: &mut H) -> bool {
    host.parts().0.info().capabilities.can_get_and_set_fmu_state
}

fn can_serialize<H: StateHost>(host: &mut H) -> bool {
    host.parts().0.info().capabilities.can_serialize_fmu_state
}

/// The live copy behind `state`.
unsafe fn copy_behind<'a, H: StateHost>(state: *mut c_void) -> Result<&'a mut CopyOf<H>, Failure> {
    // SAFETY: the importer passes a copy from this layer or NULL (FMI contract).
    unsafe { live_state(state, tag::<H>(), H::STATE_NAME) }
}

/// The serialized bytes of a copy (written once).
fn serialized<'a, H: StateHost>(host: &mut H, copy: &'a mut CopyOf<H>) -> Result<&'a [u8], Failure> {
    require::<H>(can_serialize(host), "Serialize")?;
    copy.serialized(|copy| host.serialize(copy))
}

/// GetFMUState: a copy of model and layer state, new or overwriting the copy in `*slot`.
///
/// # Safety
/// `slot` and `*slot` as the standard's GetFMUState prescribes.
pub unsafe fn get_state<H: StateHost>(host: &mut H, slot: *mut *mut c_void) -> Result<(), Failure> {
    require::<H>(can_get_and_set(host), "GetAndSet")?;
    let (_, model, layer) = host.parts();
    let copy = StateCopy::new(H::COPY_MAGIC, model.clone(), *layer);
    // SAFETY: FMI contract.
    unsafe { store_state(slot, copy, tag::<H>(), H::STATE_NAME) }
}

/// SetFMUState: puts the instance back to the copy `state`.
///
/// # Safety
/// `state` as the standard's SetFMUState prescribes.
pub unsafe fn set_state<H: StateHost>(host: &mut H, state: *mut c_void) -> Result<(), Failure> {
    require::<H>(can_get_and_set(host), "GetAndSet")?;
    // SAFETY: FMI contract.
    let copy = unsafe { copy_behind::<H>(state)? };
    let (_, model, layer) = host.parts();
    *model = copy.model.clone();
    *layer = copy.layer;
    Ok(())
}

/// FreeFMUState: frees the copy in `*slot` and sets `*slot` to NULL; NULL is a no-op.
///
/// # Safety
/// `slot` and `*slot` as the standard's FreeFMUState prescribes.
pub unsafe fn free_state_copy<H: StateHost>(slot: *mut *mut c_void) -> Result<(), Failure> {
    // SAFETY: FMI contract; the copy was allocated by `get_state` or `deserialize_state`.
    unsafe { free_state::<CopyOf<H>>(slot, tag::<H>(), H::STATE_NAME) }
}

/// SerializedFMUStateSize: the size of the copy `state` serialized, into `*size`.
///
/// # Safety
/// `state` and `size` as the standard's SerializedFMUStateSize prescribes.
pub unsafe fn serialized_size<H: StateHost>(
    host: &mut H,
    state: *mut c_void,
    size: *mut usize,
) -> Result<(), Failure> {
    // SAFETY: validated by `copy_behind` and `out`.
    let (copy, size) = unsafe { (copy_behind::<H>(state)?, out(size, "size")?) };
    *size = serialized(host, copy)?.len();
    Ok(())
}

/// SerializeFMUState: the copy `state` serialized into `buffer`, whose `size` must equal
/// SerializedFMUStateSize.
///
/// # Safety
/// `state`, `buffer` and `size` as the standard's SerializeFMUState prescribes.
pub unsafe fn serialize_state<H: StateHost>(
    host: &mut H,
    state: *mut c_void,
    buffer: *mut u8,
    size: usize,
) -> Result<(), Failure> {
    // SAFETY: validated by `copy_behind`.
    let copy = unsafe { copy_behind::<H>(state)? };
    let bytes = serialized(host, copy)?;
    // SAFETY: FMI contract: `size` writable bytes.
    unsafe { write_serialized(bytes, buffer, size) }
}

/// DeserializeFMUState: a copy from `size` serialized bytes at `buffer` (refused if another
/// model, build or format wrote them, or they are damaged), new or overwriting `*slot`.
///
/// # Safety
/// `buffer`, `size`, `slot` and `*slot` as the standard's DeserializeFMUState prescribes.
pub unsafe fn deserialize_state<H: StateHost>(
    host: &mut H,
    buffer: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> Result<(), Failure> {
    require::<H>(can_serialize(host), "Serialize")?;
    // SAFETY: FMI contract: `size` readable bytes.
    let bytes = unsafe { slice(buffer, size, "serializedState")? };
    let (layer, payload) = host.parse(bytes)?;
    let mut model = host.parts().1.clone();
    model.restore_state(payload)?;
    H::check_restored(&layer, &model)?;
    let copy = StateCopy::new(H::COPY_MAGIC, model, layer).with_bytes(bytes.to_vec());
    // SAFETY: FMI contract.
    unsafe { store_state(slot, copy, tag::<H>(), H::STATE_NAME) }
}

/// Implements [`StateHost`] for the layer's `Instance<M>` (with fields `iface`, `model`,
/// `layer` and the build identity `$build_id`), given its copy magic and the standard's
/// spelling of the FMU state; the layer's `serialize`, `parse` and `stage` functions, its
/// `LayerState` (with `phase` and `time`) and `Snapshot` must be in scope.
#[macro_export]
macro_rules! state_host {
    (copy_magic: $magic:expr, state_name: $name:literal, build_id: $build_id:ident $(,)?) => {
        impl<M: Model> $crate::state_copy::StateHost for Instance<M> {
            type Model = M;
            type Layer = LayerState;
            const COPY_MAGIC: u64 = $magic;
            const STATE_NAME: &'static str = $name;

            fn parts(&mut self) -> (&Interface, &mut M, &mut LayerState) {
                (&self.iface, &mut self.model, &mut self.layer)
            }
            fn serialize(&self, copy: &Snapshot<M>) -> Result<Vec<u8>, Failure> {
                serialize(&self.iface, &self.$build_id, copy)
            }
            fn parse<'a>(&self, bytes: &'a [u8]) -> Result<(LayerState, &'a [u8]), Failure> {
                parse(&self.iface, &self.$build_id, bytes)
            }
            fn check_restored(layer: &LayerState, model: &M) -> Result<(), Failure> {
                fmu_model::state_frame::check_progress(
                    stage(layer.phase),
                    layer.phase.name(),
                    layer.time,
                    model.progress(),
                )
            }
        }
    };
}
