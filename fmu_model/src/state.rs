//! Versioned byte format for model states (serde + bincode, little endian, no pointers).

use bincode::Options;
use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::model::ModelError;

const MAGIC: [u8; 4] = *b"FMST";

fn options() -> impl Options {
    bincode::DefaultOptions::new().with_little_endian().with_fixint_encoding().reject_trailing_bytes()
}

/// Encodes `value` behind a magic and the model's own state `version`.
pub fn encode_state<T: Serialize>(version: u32, value: &T) -> Result<Vec<u8>, ModelError> {
    let mut bytes = Vec::with_capacity(64);
    bytes.extend_from_slice(&MAGIC);
    bytes.extend_from_slice(&version.to_le_bytes());
    options()
        .serialize_into(&mut bytes, value)
        .map_err(|e| ModelError::new(format!("cannot serialize model state: {e}")))?;
    Ok(bytes)
}

/// Decodes bytes written by [`encode_state`] with the same `version`; refuses a wrong magic,
/// another version, truncated input and trailing bytes.
pub fn decode_state<T: DeserializeOwned>(version: u32, bytes: &[u8]) -> Result<T, ModelError> {
    let (head, body) =
        bytes.split_at_checked(8).ok_or_else(|| ModelError::new("model state is truncated (no header)"))?;
    if head[..4] != MAGIC {
        return Err(ModelError::new("model state has a wrong magic"));
    }
    let found = u32::from_le_bytes([head[4], head[5], head[6], head[7]]);
    if found != version {
        return Err(ModelError::new(format!(
            "model state has version {found}, this build reads version {version}"
        )));
    }
    options()
        .with_limit(body.len() as u64)
        .deserialize(body)
        .map_err(|e| ModelError::new(format!("cannot deserialize model state: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Serialize, Deserialize, PartialEq)]
    struct S {
        x: f64,
        v: Vec<f64>,
        n: i32,
        b: bool,
    }

    #[test]
    fn round_trip_is_exact_and_corruption_is_refused() {
        let s = S { x: 0.1 + 0.2, v: vec![f64::MIN_POSITIVE, -0.0, f64::INFINITY, 1e300], n: -7, b: true };
        let bytes = encode_state(3, &s).unwrap();
        let back: S = decode_state(3, &bytes).unwrap();
        assert_eq!(back.x.to_bits(), s.x.to_bits());
        assert_eq!(back, s);
        assert!(decode_state::<S>(4, &bytes).is_err());
        for cut in 0..bytes.len() {
            assert!(decode_state::<S>(3, &bytes[..cut]).is_err(), "truncated at {cut}");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode_state::<S>(3, &longer).is_err());
        let mut bad = bytes.clone();
        bad[0] ^= 1;
        assert!(decode_state::<S>(3, &bad).is_err());
        // A corrupted length prefix must fail without trying to allocate it.
        let mut huge = bytes;
        huge[16..24].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(decode_state::<S>(3, &huge).is_err());
    }
}
