//! FMU state copies (`fmi2GetFMUstate` & co.) and their serialized form.
//!
//! Serialized in the frame of [`fmu_model::state_frame`] with magic `"FMI2RSST"` and the GUID;
//! the layer fields are the state (u8), the clock, the last step status (i32), the last
//! successful time (f64) and the terminated flag (u8).

use fmi_export_common::state_copy::StateCopy;
use fmu_model::state_frame::{Clock, FrameId, FrameReader, FrameWriter, Stage};
use fmu_model::{Interface, Model};

use crate::ffi::fmi2Status;
use crate::instance::{error, Failure, Instance, LayerState, Phase};

/// Marks live FMU state copies (`"FMI2STAT"`); cleared when freed.
const SNAPSHOT_MAGIC: u64 = u64::from_be_bytes(*b"FMI2STAT");
const FILE_MAGIC: &[u8; 8] = b"FMI2RSST";
const FORMAT_VERSION: u16 = 1;
/// The statuses a layer can record for the last fmi2DoStep.
const STEP_STATUSES: [fmi2Status; 3] = [crate::ffi::fmi2OK, crate::ffi::fmi2Discard, crate::ffi::fmi2Error];

/// An FMU state copy: the model (cloned) and the layer state.
pub(crate) type Snapshot<M> = StateCopy<M, LayerState>;

fmi_export_common::state_host!(copy_magic: SNAPSHOT_MAGIC, state_name: "FMUstate", build_id: guid);

/// What the state machine's state says of the model's progress.
fn stage(phase: Phase) -> Stage {
    match phase {
        Phase::Instantiated | Phase::InitializationMode => Stage::Initializing,
        Phase::StepComplete | Phase::StepFailed => Stage::Stepping,
        Phase::Terminated | Phase::Error | Phase::Fatal => Stage::Either,
    }
}

fn frame_id<'a>(iface: &'a Interface, guid: &'a str) -> FrameId<'a> {
    FrameId {
        magic: FILE_MAGIC,
        format_version: FORMAT_VERSION,
        layer: "this layer",
        model_identifier: &iface.info().model_identifier,
        build_id_name: "GUID",
        build_id: guid,
    }
}

/// Serializes a snapshot of a model with interface `iface`.
pub(crate) fn serialize<M: Model>(
    iface: &Interface,
    guid: &str,
    snap: &Snapshot<M>,
) -> Result<Vec<u8>, Failure> {
    let payload = snap.model.state_bytes()?;
    let l = &snap.layer;
    let mut w = FrameWriter::new(&frame_id(iface, guid), payload.len());
    w.state_and_clock(
        l.phase as u8,
        &Clock { time: l.time, experiment: l.experiment, first_step: l.first_step },
    );
    w.i32(l.last_step_status.0);
    w.f64(l.last_successful_time);
    w.flag(l.terminated);
    Ok(w.finish(&payload))
}

/// Parses serialized bytes into a layer state and the model's payload, checking that they were
/// written by this model build.
pub(crate) fn parse<'a>(
    iface: &Interface,
    own_guid: &str,
    bytes: &'a [u8],
) -> Result<(LayerState, &'a [u8]), Failure> {
    let mut r = FrameReader::open(&frame_id(iface, own_guid), bytes)?;
    let (state, clock) = r.state_and_clock(&Phase::ALL.map(|p| p as u8))?;
    let phase = Phase::ALL[state];
    let last_step_status = fmi2Status(r.i32()?);
    let last_successful_time = r.f64()?;
    let terminated = r.flag()?;
    let payload = r.payload()?;
    // The checksum guards against damage, not against a header written by hand: check it like
    // the payload, so that a restored instance is one the layer could have reached itself.
    let corrupt = |what: &str| Err(error(format!("serialized FMU state is corrupt ({what})")));
    if phase == Phase::Fatal {
        return corrupt("an instance in state fatal has no FMU state");
    }
    if !STEP_STATUSES.contains(&last_step_status) {
        return corrupt(&format!(
            "last step status {} is not fmi2OK, fmi2Discard or fmi2Error",
            last_step_status.0
        ));
    }
    if let Some(what) = clock.inconsistency(&[last_successful_time]) {
        return corrupt(what);
    }
    if last_successful_time != clock.time {
        return corrupt("times that no sequence of calls gives");
    }
    if terminated && phase != Phase::StepFailed && phase != Phase::Terminated && phase != Phase::Error {
        return corrupt("terminated flag outside a failed or terminated state");
    }
    let layer = LayerState {
        phase,
        time: clock.time,
        experiment: clock.experiment,
        first_step: clock.first_step,
        last_step_status,
        last_successful_time,
        terminated,
    };
    Ok((layer, payload))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::fmi2Discard;
    use fmi_test_harness::{assert_forgeries_refused, Forgery};

    // A model with no variables: the header is all that is tested here.
    fmi_test_harness::header_acceptance!("{guid}");

    #[test]
    fn forged_headers_with_a_valid_checksum_are_refused() {
        let mut good = LayerState::initial();
        good.phase = Phase::StepComplete;
        good.time = 2.5;
        good.last_successful_time = 2.5;
        let forgeries: [Forgery<LayerState>; 8] = [
            (|l| l.phase = Phase::Fatal, "fatal"),
            (|l| l.last_step_status = fmi2Status(99), "status"),
            (|l| l.time = f64::NAN, "not finite"),
            (|l| l.last_successful_time = 2.0, "no sequence"),
            (|l| l.experiment.stop_time = Some(-1.0), "no sequence"),
            (|l| l.experiment.tolerance = Some(0.0), "no sequence"),
            (|l| l.first_step = Some(f64::INFINITY), "not finite"),
            (|l| l.terminated = true, "terminated"),
        ];
        assert_forgeries_refused(good, &forgeries, accepts);
        // A discarded step that asked to terminate is a state the layer reaches itself.
        let mut ended = good;
        ended.phase = Phase::StepFailed;
        ended.last_step_status = fmi2Discard;
        ended.terminated = true;
        assert_eq!(accepts(ended), Ok(()));
    }
}
