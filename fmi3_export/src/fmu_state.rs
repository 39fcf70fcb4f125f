//! FMU state copies (`fmi3GetFMUState` & co.) and their serialized form.
//!
//! Serialized in the frame of [`fmu_model::state_frame`] with magic `"FMI3RSST"` (so the FMI
//! 2.0 build's bytes are refused) and the instantiation token; the layer fields are the state
//! (u8), the clock and the terminate request (u8).

use fmi_export_common::state_copy::StateCopy;
use fmu_model::state_frame::{Clock, FrameId, FrameReader, FrameWriter, Stage};
use fmu_model::{Interface, Model};

use crate::instance::{error, Failure, Instance, LayerState, Phase};

/// Marks live FMU state copies (`"FMI3STAT"`); cleared when freed.
const SNAPSHOT_MAGIC: u64 = u64::from_be_bytes(*b"FMI3STAT");
const FILE_MAGIC: &[u8; 8] = b"FMI3RSST";
const FORMAT_VERSION: u16 = 1;

/// An FMU state copy: the model (cloned) and the layer state.
pub(crate) type Snapshot<M> = StateCopy<M, LayerState>;

fmi_export_common::state_host!(copy_magic: SNAPSHOT_MAGIC, state_name: "FMUState", build_id: token);

/// What the state machine's state says of the model's progress.
fn stage(phase: Phase) -> Stage {
    match phase {
        Phase::Instantiated | Phase::InitializationMode => Stage::Initializing,
        Phase::StepMode => Stage::Stepping,
        Phase::Terminated | Phase::Fatal => Stage::Either,
    }
}

fn frame_id<'a>(iface: &'a Interface, token: &'a str) -> FrameId<'a> {
    FrameId {
        magic: FILE_MAGIC,
        format_version: FORMAT_VERSION,
        layer: "this FMI 3.0 layer",
        model_identifier: &iface.info().model_identifier,
        build_id_name: "instantiation token",
        build_id: token,
    }
}

/// Serializes a snapshot of a model with interface `iface`.
pub(crate) fn serialize<M: Model>(
    iface: &Interface,
    token: &str,
    snap: &Snapshot<M>,
) -> Result<Vec<u8>, Failure> {
    let payload = snap.model.state_bytes()?;
    let l = &snap.layer;
    let mut w = FrameWriter::new(&frame_id(iface, token), payload.len());
    w.state_and_clock(
        l.phase as u8,
        &Clock { time: l.time, experiment: l.experiment, first_step: l.first_step },
    );
    w.flag(l.terminate_requested);
    Ok(w.finish(&payload))
}

/// Parses serialized bytes into a layer state and the model's payload, checking that they were
/// written by this model build.
pub(crate) fn parse<'a>(
    iface: &Interface,
    own_token: &str,
    bytes: &'a [u8],
) -> Result<(LayerState, &'a [u8]), Failure> {
    let mut r = FrameReader::open(&frame_id(iface, own_token), bytes)?;
    let (state, clock) = r.state_and_clock(&Phase::ALL.map(|p| p as u8))?;
    let phase = Phase::ALL[state];
    let terminate_requested = r.flag()?;
    let payload = r.payload()?;
    // The checksum guards against damage, not against a header written by hand: check it like
    // the payload, so that a restored instance is one the layer could have reached itself.
    let corrupt = |what: &str| Err(error(format!("serialized FMU state is corrupt ({what})")));
    if phase == Phase::Fatal {
        return corrupt("an instance in a fatal state has no FMU state");
    }
    if let Some(what) = clock.inconsistency(&[]) {
        return corrupt(what);
    }
    if terminate_requested && !matches!(phase, Phase::StepMode | Phase::Terminated) {
        return corrupt("terminate request outside Step Mode or Terminated");
    }
    let layer = LayerState {
        phase,
        time: clock.time,
        experiment: clock.experiment,
        first_step: clock.first_step,
        terminate_requested,
    };
    Ok((layer, payload))
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_test_harness::{assert_forgeries_refused, Forgery};

    // A model with no variables: the header is all that is tested here.
    fmi_test_harness::header_acceptance!("{token}");

    #[test]
    fn forged_headers_with_a_valid_checksum_are_refused() {
        let mut good = LayerState::initial();
        good.phase = Phase::StepMode;
        good.time = 2.5;
        let iface = Interface::of::<fmi_test_harness::EmptyModel>().unwrap();
        let copy = Snapshot::new(SNAPSHOT_MAGIC, fmi_test_harness::EmptyModel, good);
        let bytes = serialize(&iface, "{token}", &copy).unwrap();
        assert!(parse(&iface, "{other}", &bytes).unwrap_err().message.contains("token"));
        let forgeries: [Forgery<LayerState>; 6] = [
            (|l| l.phase = Phase::Fatal, "fatal"),
            (|l| l.time = f64::NAN, "not finite"),
            (|l| l.time = -1.0, "no sequence"),
            (|l| l.experiment.tolerance = Some(0.0), "no sequence"),
            (|l| l.first_step = Some(f64::INFINITY), "not finite"),
            (
                |l| {
                    l.phase = Phase::Instantiated;
                    l.terminate_requested = true
                },
                "terminate request",
            ),
        ];
        assert_forgeries_refused(good, &forgeries, accepts);
    }
}
