//! The checksum of the layer's serialized FMU states, to forge well-formed but altered states.

/// FNV-1a-64, the checksum the layer appends to a serialized state.
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Replaces the trailing 8-byte checksum of serialized state bytes with the right one.
pub fn fix_checksum(bytes: &mut [u8]) {
    let n = bytes.len() - 8;
    let sum = fnv1a64(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
}

/// Where the layer's own fields start in serialized state bytes: after the magic (8 bytes), the
/// format version (2) and the model identifier and build identity (u32 length + text each).
/// The first field is the state machine's state (one byte), the next the FMU's time (f64).
pub fn layer_fields_at(bytes: &[u8]) -> usize {
    let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let build_id = 10 + 4 + u32_at(10);
    build_id + 4 + u32_at(build_id)
}

/// A change of a layer's fields and the word its refusal must contain.
pub type Forgery<L> = (fn(&mut L), &'static str);

/// Asserts that `accepts(good)` holds and that every forgery of `good` is refused, with a
/// message (the `Err` of `accepts`) that contains the forgery's word: a layer's unit test of
/// its serialized header, where `accepts` writes the fields with a valid checksum and parses
/// them back.
#[track_caller]
pub fn assert_forgeries_refused<L: Copy>(
    good: L,
    forgeries: &[Forgery<L>],
    accepts: impl Fn(L) -> Result<(), String>,
) {
    assert_eq!(accepts(good), Ok(()), "the unforged fields");
    for (forge, needle) in forgeries {
        let mut layer = good;
        forge(&mut layer);
        let refusal = accepts(layer).expect_err(needle);
        assert!(refusal.contains(needle), "{refusal} should mention {needle}");
    }
}

/// Defines `accepts(layer) -> Result<(), String>` in a layer's FMU-state unit tests: whether the
/// layer's `parse` accepts the fields `layer` that its `serialize` wrote (valid checksum) for a
/// model without variables and the build identity `$build_id`. `LayerState`, `Snapshot`,
/// `SNAPSHOT_MAGIC`, `Interface`, `serialize` and `parse` must be in scope.
#[macro_export]
macro_rules! header_acceptance {
    ($build_id:literal) => {
        /// Whether `parse` accepts the fields `layer` written with a valid checksum.
        fn accepts(layer: LayerState) -> Result<(), String> {
            let iface = Interface::of::<$crate::EmptyModel>().unwrap();
            let copy = Snapshot::new(SNAPSHOT_MAGIC, $crate::EmptyModel, layer);
            let bytes = serialize(&iface, $build_id, &copy).unwrap();
            parse(&iface, $build_id, &bytes).map(|_| ()).map_err(|f| f.message)
        }
    };
}
