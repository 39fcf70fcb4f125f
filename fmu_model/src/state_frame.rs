//! The frame around a serialized FMU state, the same in every FMI layer (little endian): an
//! 8-byte magic naming the layer, a format version (u16), the model identifier and the build's
//! GUID or instantiation token (u32 length + UTF-8 each), the layer's own fields, the model's
//! bytes (u64 length + bytes), and an FNV-1a-64 checksum of everything before it. Bytes of
//! another layer (magic), another format version, another model or build, truncated or altered
//! bytes are refused. The layer fields and what makes them consistent are each layer's.

use crate::call::{error, Failure};
use crate::{Experiment, Progress};

fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Who wrote a serialized state: the layer (magic, format version) and the model build.
#[derive(Debug, Clone, Copy)]
pub struct FrameId<'a> {
    /// Names the layer, e.g. `b"FMI2RSST"`.
    pub magic: &'a [u8; 8],
    /// Version of the layer's field layout.
    pub format_version: u16,
    /// How messages name this layer, e.g. `"this FMI 3.0 layer"`.
    pub layer: &'a str,
    /// The model identifier.
    pub model_identifier: &'a str,
    /// How messages name the build identity: `"GUID"` or `"instantiation token"`.
    pub build_id_name: &'a str,
    /// The build's GUID or instantiation token.
    pub build_id: &'a str,
}

/// The clock fields every layer keeps: time, the experiment and the first step's size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// The FMU's time.
    pub time: f64,
    /// Start, stop and tolerance.
    pub experiment: Experiment,
    /// The first communication step's size, where the FMU needs a fixed one.
    pub first_step: Option<f64>,
}

impl Clock {
    /// Why these fields (and `also_finite`, more times of the layer's) are none that a
    /// sequence of calls gives, if they are not: the checksum guards against damage, not
    /// against a header written by hand.
    pub fn inconsistency(&self, also_finite: &[f64]) -> Option<&'static str> {
        let e = &self.experiment;
        let times = [Some(self.time), Some(e.start_time), e.stop_time, e.tolerance, self.first_step];
        if times.iter().flatten().chain(also_finite).any(|x| !x.is_finite()) {
            return Some("a time, tolerance or step that is not finite");
        }
        if e.stop_time.is_some_and(|stop| stop < e.start_time)
            || e.tolerance.is_some_and(|tol| tol <= 0.0)
            || self.first_step.is_some_and(|h| h <= 0.0)
            || self.time < e.start_time
        {
            return Some("times that no sequence of calls gives");
        }
        None
    }
}

/// What a layer's state machine says the model has come to: a restored state's layer fields
/// and model bytes must tell the same story.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// Before initialization ended (Instantiated, Initialization Mode).
    Initializing,
    /// Stepping: the model's clock is the layer's.
    Stepping,
    /// A state reached through an error or fmi*Terminate, from either of the others.
    Either,
}

/// How far the model's own time may lie from the layer's: round-off of importers that compute
/// their communication points differently from the FMU's sums (a few ulps per step), which the
/// layer's checks accept at a step's start.
const CLOCK_AGREEMENT: f64 = 1e-9;

/// Checks that a restored model agrees with the layer fields beside it: a model that has not
/// ended initialization belongs to a layer state before Step Mode, an initialized one to a
/// later state, and its own clock reads the layer's time (a model checks its own fields, such
/// as its internal grid index against its time, when it restores its bytes).
pub fn check_progress(
    stage: Stage,
    stage_name: &str,
    layer_time: f64,
    progress: Progress,
) -> Result<(), Failure> {
    let corrupt = |what: String| Err(error(format!("serialized FMU state is corrupt ({what})")));
    match (stage, progress) {
        (_, Progress::Untracked) | (Stage::Initializing | Stage::Either, Progress::Initializing) => Ok(()),
        (Stage::Stepping, Progress::Initializing) => {
            corrupt(format!("the layer is in {stage_name}, but the model was never initialized"))
        }
        (Stage::Initializing, Progress::Running(_)) => {
            corrupt(format!("the layer is in {stage_name}, but the model has ended initialization"))
        }
        (Stage::Stepping | Stage::Either, Progress::Running(model_time)) => {
            if (model_time - layer_time).abs() <= CLOCK_AGREEMENT * layer_time.abs().max(1.0) {
                Ok(())
            } else {
                corrupt(format!("the layer's time {layer_time} is not the model's time {model_time}"))
            }
        }
    }
}

/// Writes a serialized state: the header on creation, then the layer's fields, then
/// [`FrameWriter::finish`] with the model's bytes.
pub struct FrameWriter {
    out: Vec<u8>,
}

impl FrameWriter {
    /// A frame for `id`, with room for `payload_len` bytes of the model.
    pub fn new(id: &FrameId, payload_len: usize) -> Self {
        let mut w = Self { out: Vec::with_capacity(128 + payload_len) };
        w.out.extend_from_slice(id.magic);
        w.out.extend_from_slice(&id.format_version.to_le_bytes());
        w.str(id.model_identifier);
        w.str(id.build_id);
        w
    }

    fn str(&mut self, s: &str) {
        self.out.extend_from_slice(&(s.len() as u32).to_le_bytes());
        self.out.extend_from_slice(s.as_bytes());
    }

    /// Appends a byte.
    pub fn u8(&mut self, x: u8) {
        self.out.push(x);
    }

    /// Appends a flag as one byte, 0 or 1.
    pub fn flag(&mut self, x: bool) {
        self.out.push(u8::from(x));
    }

    /// Appends an i32.
    pub fn i32(&mut self, x: i32) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }

    /// Appends an f64.
    pub fn f64(&mut self, x: f64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }

    /// Appends an optional f64 as a presence byte and the value (0 when absent).
    pub fn opt(&mut self, x: Option<f64>) {
        self.flag(x.is_some());
        self.f64(x.unwrap_or(0.0));
    }

    /// Appends the clock: time, start, stop, tolerance, first step.
    pub fn clock(&mut self, c: &Clock) {
        self.f64(c.time);
        self.f64(c.experiment.start_time);
        self.opt(c.experiment.stop_time);
        self.opt(c.experiment.tolerance);
        self.opt(c.first_step);
    }

    /// Appends the state machine's state (one byte) and the clock, the first fields of every
    /// layer.
    pub fn state_and_clock(&mut self, state: u8, clock: &Clock) {
        self.u8(state);
        self.clock(clock);
    }

    /// Appends the model's bytes and the checksum.
    pub fn finish(mut self, payload: &[u8]) -> Vec<u8> {
        self.out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        self.out.extend_from_slice(payload);
        let sum = fnv1a64(&self.out);
        self.out.extend_from_slice(&sum.to_le_bytes());
        self.out
    }
}

/// Reads a serialized state whose header [`FrameReader::open`] has checked: the layer's
/// fields in the order written, then [`FrameReader::payload`].
pub struct FrameReader<'a> {
    bytes: &'a [u8],
}

impl<'a> FrameReader<'a> {
    /// Checks magic, format version, checksum, model and build of `bytes` against `id`.
    pub fn open(id: &FrameId, bytes: &'a [u8]) -> Result<Self, Failure> {
        if bytes.len() < id.magic.len() + 2 + 8 {
            return Err(error(format!("serialized FMU state is truncated ({} bytes)", bytes.len())));
        }
        if &bytes[..8] != id.magic {
            return Err(error(format!(
                "the bytes are not a serialized FMU state of {} (bad magic)",
                id.layer
            )));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Self { bytes: &body[8..] };
        let version = u16::from_le_bytes(r.array()?);
        if version != id.format_version {
            return Err(error(format!(
                "serialized FMU state has format version {version}, this build reads {}",
                id.format_version
            )));
        }
        if fnv1a64(body).to_le_bytes() != sum {
            return Err(error("serialized FMU state is corrupt or truncated (checksum mismatch)"));
        }
        let model = r.str()?;
        if model != id.model_identifier {
            return Err(error(format!(
                "serialized FMU state belongs to model \"{model}\", not \"{}\"",
                id.model_identifier
            )));
        }
        let build = r.str()?;
        if build != id.build_id {
            return Err(error(format!(
                "serialized FMU state was written by a build with {name} {build}, this build has {}",
                id.build_id,
                name = id.build_id_name
            )));
        }
        Ok(r)
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], Failure> {
        if n > self.bytes.len() {
            return Err(error("serialized FMU state is truncated"));
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], Failure> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }

    fn str(&mut self) -> Result<&'a str, Failure> {
        let n = u32::from_le_bytes(self.array()?) as usize;
        std::str::from_utf8(self.take(n)?).map_err(|_| error("serialized FMU state is corrupt (bad text)"))
    }

    /// Reads the state machine's state (one byte, one of `codes`: its index there) and the
    /// clock, the first fields of every layer.
    pub fn state_and_clock(&mut self, codes: &[u8]) -> Result<(usize, Clock), Failure> {
        let code = self.u8()?;
        let state = codes
            .iter()
            .position(|c| *c == code)
            .ok_or_else(|| error("serialized FMU state is corrupt (bad state)"))?;
        Ok((state, self.clock()?))
    }

    /// Reads a byte.
    pub fn u8(&mut self) -> Result<u8, Failure> {
        Ok(self.array::<1>()?[0])
    }

    /// Reads a flag written by [`FrameWriter::flag`].
    pub fn flag(&mut self) -> Result<bool, Failure> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(error("serialized FMU state is corrupt (bad flag)")),
        }
    }

    /// Reads an i32.
    pub fn i32(&mut self) -> Result<i32, Failure> {
        Ok(i32::from_le_bytes(self.array()?))
    }

    /// Reads an f64.
    pub fn f64(&mut self) -> Result<f64, Failure> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    /// Reads an optional f64 written by [`FrameWriter::opt`].
    pub fn opt(&mut self) -> Result<Option<f64>, Failure> {
        let flag = self.u8()?;
        let x = self.f64()?;
        match flag {
            0 => Ok(None),
            1 => Ok(Some(x)),
            _ => Err(error("serialized FMU state is corrupt (bad option flag)")),
        }
    }

    /// Reads the clock written by [`FrameWriter::clock`].
    pub fn clock(&mut self) -> Result<Clock, Failure> {
        let time = self.f64()?;
        let start_time = self.f64()?;
        let stop_time = self.opt()?;
        let tolerance = self.opt()?;
        let first_step = self.opt()?;
        Ok(Clock { time, experiment: Experiment { start_time, stop_time, tolerance }, first_step })
    }

    /// Reads the model's bytes, which end the frame.
    pub fn payload(mut self) -> Result<&'a [u8], Failure> {
        let n = u64::from_le_bytes(self.array()?);
        let n = usize::try_from(n).map_err(|_| error("serialized FMU state is corrupt (payload size)"))?;
        let payload = self.take(n)?;
        if !self.bytes.is_empty() {
            return Err(error("serialized FMU state has trailing bytes"));
        }
        Ok(payload)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ID: FrameId = FrameId {
        magic: b"TESTRSST",
        format_version: 3,
        layer: "this test layer",
        model_identifier: "Model",
        build_id_name: "GUID",
        build_id: "{g}",
    };

    #[test]
    fn a_model_that_does_not_belong_beside_the_layer_fields_is_refused() {
        use Progress::{Initializing, Running, Untracked};
        let ok = |stage, progress| check_progress(stage, "S", 1.0, progress).is_ok();
        assert!(ok(Stage::Initializing, Initializing) && ok(Stage::Either, Initializing));
        assert!(ok(Stage::Stepping, Running(1.0)) && ok(Stage::Either, Running(1.0 + 1e-10)));
        assert!([Stage::Initializing, Stage::Stepping, Stage::Either].into_iter().all(|s| ok(s, Untracked)));
        for (stage, progress, needle) in [
            (Stage::Stepping, Initializing, "never initialized"),
            (Stage::Initializing, Running(1.0), "ended initialization"),
            (Stage::Stepping, Running(0.0), "not the model's time"),
            (Stage::Either, Running(1.0 + 1e-6), "not the model's time"),
            (Stage::Stepping, Running(f64::NAN), "not the model's time"),
        ] {
            let refusal = check_progress(stage, "S", 1.0, progress).unwrap_err();
            assert!(refusal.message.contains(needle), "{}", refusal.message);
        }
    }

    #[test]
    fn fields_and_payload_round_trip_and_other_writers_are_refused() {
        let clock = Clock { time: 1.5, experiment: Experiment::default(), first_step: Some(0.5) };
        let mut w = FrameWriter::new(&ID, 3);
        w.i32(-7);
        w.clock(&clock);
        let bytes = w.finish(b"abc");
        let mut r = FrameReader::open(&ID, &bytes).unwrap();
        assert_eq!((r.i32().unwrap(), r.clock().unwrap()), (-7, clock));
        assert_eq!(r.payload().unwrap(), b"abc");
        let other_build = FrameId { build_id: "{h}", ..ID };
        assert!(FrameReader::open(&other_build, &bytes).err().unwrap().message.contains("GUID {g}"));
        let other_layer = FrameId { magic: b"OTHERSST", ..ID };
        assert!(FrameReader::open(&other_layer, &bytes).err().unwrap().message.contains("bad magic"));
        let mut damaged = bytes.clone();
        damaged[12] ^= 1;
        assert!(FrameReader::open(&ID, &damaged).err().unwrap().message.contains("checksum"));
    }
}
