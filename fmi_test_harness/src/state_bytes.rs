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
