//! GroundMotion: plays back a ground-motion record from the FMU's resources as the horizontal
//! displacement of the two towers, the right one delayed by span / wave speed (section 6.4), and,
//! when `record.verticalNumber` names one, a second record as their vertical displacement with
//! the same delay.
//!
//! Its outputs feed MaglevBridge's inputs of the same names in a system model (MaglevBridge with
//! `ground.rightFromLag = false`). Displacement at time t: scale x record(t - timeShift), linear
//! between samples, the first value before the record and the last after it; the first output
//! derivatives are the slopes of those segments (maxOutputDerivativeOrder = 1). Without a
//! vertical record (the default) the vertical outputs and their derivatives are 0.

use crate::records::{read_peer, DisplacementRecord};
use fmu_model::{
    decode_state, encode_state, si, Capabilities, Checkpoint, DefaultExperiment, Experiment, Initial, Model,
    ModelError, ModelInfo, Progress, StepError, StepInfo, Table, VarType, Variable,
};
use maglev_bridge::parameter_ranges as ranges;
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

/// The records the FMU ships in resources/, by `record.number` and `record.verticalNumber`.
pub const RECORDS: [&str; 5] = [
    "TAP017-E.AT2",
    "IELC180.AT2",
    "IELC180.DT2",
    "RSN6_IMPVALL.I_I-ELC180.AT2",
    "RSN6_IMPVALL.I_I-ELC-UP.AT2",
];

/// The record number of the vertical component shipped: El Centro 1940, UP (NGA-West2).
pub const EL_CENTRO_UP: i32 = 5;
/// The record number of the horizontal component of the same station, event and processing.
pub const EL_CENTRO_180: i32 = 4;

/// Version of the state bytes: 2 since the settings hold the vertical record.
const STATE_VERSION: u32 = 2;

/// Largest |record.scale| accepted.
pub const MAX_SCALE: f64 = 100.0;

/// The parameters of a playback.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Settings {
    record: i32,
    scale: f64,
    time_shift: f64,
    span: f64,
    wave_speed: f64,
    /// The record played as the vertical displacement; 0: none.
    vertical_record: i32,
    vertical_scale: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            record: 1,
            scale: 1.0,
            time_shift: 0.0,
            span: 80.0,
            wave_speed: 1000.0,
            vertical_record: 0,
            vertical_scale: 1.0,
        }
    }
}

type RealSetting = (fn(&Settings) -> f64, fn(&mut Settings, f64));

/// The direction of a tower motion: each has its own record and scale.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Component {
    Horizontal,
    Vertical,
}

impl Component {
    /// Index of its record in `GroundMotion::records`.
    fn index(self) -> usize {
        self as usize
    }

    /// Its record number (0, for the vertical one only: no record).
    fn number(self, s: &Settings) -> i32 {
        match self {
            Component::Horizontal => s.record,
            Component::Vertical => s.vertical_record,
        }
    }

    fn number_mut(self, s: &mut Settings) -> &mut i32 {
        match self {
            Component::Horizontal => &mut s.record,
            Component::Vertical => &mut s.vertical_record,
        }
    }

    fn scale(self, s: &Settings) -> f64 {
        match self {
            Component::Horizontal => s.scale,
            Component::Vertical => s.vertical_scale,
        }
    }
}

/// What a value reference reads or writes.
#[derive(Clone, Copy, Debug)]
enum Access {
    /// The record number of a component.
    Record(Component),
    Setting(RealSetting),
    Duration,
    PeakDisplacement,
    /// Tower displacement of a component: left, right or their separation.
    Tower(Component, fn((f64, f64)) -> f64),
}

/// The variable table, built once per process.
fn table() -> &'static Table<Access> {
    static TABLE: OnceLock<Table<Access>> = OnceLock::new();
    TABLE.get_or_init(build_table)
}

fn build_table() -> Table<Access> {
    let mut t = Table::default();
    let defaults = Settings::default();
    let records = RECORDS.iter().enumerate().map(|(i, r)| format!("{} = {r}", i + 1)).collect::<Vec<_>>();
    t.push(
        Variable::parameter(0, "record.number", defaults.record)
            .min(1)
            .max(RECORDS.len() as i32)
            .describe(format!("Record in resources/: {}", records.join(", "))),
        Access::Record(Component::Horizontal),
    );
    let mut setting = |name: &str, unit, (min, max): (f64, f64), description: &str, field: RealSetting| {
        let v = Variable::parameter(0, name, (field.0)(&defaults))
            .unit(unit)
            .min(min)
            .max(max)
            .describe(description);
        t.push(v, Access::Setting(field));
    };
    setting(
        "record.scale",
        si::ONE,
        (-MAX_SCALE, MAX_SCALE),
        "Scale factor on the record",
        (|s| s.scale, |s, v| s.scale = v),
    );
    setting(
        "record.timeShift",
        si::S,
        (ranges::ENTRY_TIME.min, ranges::ENTRY_TIME.max),
        "Simulation time at which the record starts",
        (|s| s.time_shift, |s, v| s.time_shift = v),
    );
    setting(
        ranges::SPAN.name,
        si::M,
        (ranges::SPAN.min, ranges::SPAN.max),
        "Distance between the towers",
        (|s| s.span, |s, v| s.span = v),
    );
    setting(
        ranges::WAVE_SPEED.name,
        si::M_PER_S,
        (ranges::WAVE_SPEED.min, ranges::WAVE_SPEED.max),
        "Apparent wave speed: the right tower lags by span / waveSpeed",
        (|s| s.wave_speed, |s, v| s.wave_speed = v),
    );
    let calculated = |name: &str, unit, description: &str| {
        Variable::calculated_parameter(0, name, VarType::Real)
            .initial(Initial::Calculated)
            .unit(unit)
            .describe(description)
    };
    t.push(calculated("record.duration", si::S, "Length of the record"), Access::Duration);
    t.push(
        calculated("record.peakDisplacement", si::M, "Largest |displacement| of the scaled record"),
        Access::PeakDisplacement,
    );
    let output = |name: &str, description: &str| {
        Variable::output(0, name, VarType::Real)
            .initial(Initial::Calculated)
            .depends_on(&[])
            .unit(si::M)
            .describe(description)
    };
    t.push(
        output("ground.displacementLeft", "Horizontal displacement of the left tower"),
        Access::Tower(Component::Horizontal, |(l, _)| l),
    );
    t.push(
        output("ground.displacementRight", "Horizontal displacement of the right tower (delayed)"),
        Access::Tower(Component::Horizontal, |(_, r)| r),
    );
    t.push(
        output("ground.separation", "Tower separation right - left"),
        Access::Tower(Component::Horizontal, |(l, r)| r - l),
    );
    // The vertical motion comes after every older variable, so that their value references stay.
    t.push(
        Variable::parameter(0, "record.verticalNumber", defaults.vertical_record)
            .min(0)
            .max(RECORDS.len() as i32)
            .describe(format!(
                "Record in resources/ played as the vertical displacement (numbers as record.number; \
                 {EL_CENTRO_UP} is a vertical component); 0: none, the vertical outputs are 0"
            )),
        Access::Record(Component::Vertical),
    );
    let scale = Variable::parameter(0, "record.verticalScale", defaults.vertical_scale)
        .unit(si::ONE)
        .min(-MAX_SCALE)
        .max(MAX_SCALE)
        .describe("Scale factor on the vertical record");
    t.push(scale, Access::Setting((|s| s.vertical_scale, |s, v| s.vertical_scale = v)));
    t.push(
        output(
            "ground.verticalDisplacementLeft",
            "Vertical displacement of the left tower (upward positive)",
        ),
        Access::Tower(Component::Vertical, |(l, _)| l),
    );
    t.push(
        output(
            "ground.verticalDisplacementRight",
            "Vertical displacement of the right tower (upward positive, delayed)",
        ),
        Access::Tower(Component::Vertical, |(_, r)| r),
    );
    t
}

/// The GroundMotion FMU model.
#[derive(Clone, Debug)]
pub struct GroundMotion {
    resources: Option<PathBuf>,
    settings: Settings,
    /// The records of `settings.record` and `settings.vertical_record` (by
    /// `Component::index`), each read once per choice of record (also in initialization mode,
    /// where the calculated parameters need the first).
    records: [OnceCell<Arc<DisplacementRecord>>; 2],
    /// Set by fmi2ExitInitializationMode: the parameters are fixed from then on.
    initialized: bool,
    time: f64,
}

impl GroundMotion {
    fn load(&self, number: i32) -> Result<Arc<DisplacementRecord>, ModelError> {
        let name = RECORDS[(number - 1) as usize];
        let folder =
            self.resources.as_ref().ok_or_else(|| ModelError::new("no resources folder was given"))?;
        let path = folder.join(name);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| ModelError::new(format!("cannot read {}: {e}", path.display())))?;
        let record = read_peer(&text).map_err(|e| ModelError::new(format!("{}: {e}", path.display())))?;
        Ok(Arc::new(record))
    }

    /// The record of a component, or None where its number is 0 (no vertical record).
    fn component_record(&self, component: Component) -> Result<Option<Arc<DisplacementRecord>>, ModelError> {
        let number = component.number(&self.settings);
        if number == 0 {
            return Ok(None);
        }
        let cell = &self.records[component.index()];
        if let Some(record) = cell.get() {
            return Ok(Some(record.clone()));
        }
        let record = self.load(number)?;
        Ok(Some(cell.get_or_init(|| record).clone()))
    }

    /// The horizontal record (its number is at least 1).
    fn record(&self) -> Result<Arc<DisplacementRecord>, ModelError> {
        self.component_record(Component::Horizontal)?
            .ok_or_else(|| ModelError::new("record.number 0 names no record"))
    }

    /// Left and right tower displacement (or their rates) of a component at the current time:
    /// (0, 0) without a record.
    fn towers(&self, component: Component, rate: bool) -> Result<(f64, f64), ModelError> {
        let Some(record) = self.component_record(component)? else {
            return Ok((0.0, 0.0));
        };
        let s = &self.settings;
        let scale = component.scale(s);
        let at =
            |t: f64| scale * if rate { record.rate(t - s.time_shift) } else { record.at(t - s.time_shift) };
        Ok((at(self.time), at(self.time - s.span / s.wave_speed)))
    }

    /// Reads both records now, so that a missing or malformed file fails initialization (or the
    /// restore of a state) rather than a later step.
    fn load_records(&self) -> Result<(), ModelError> {
        self.record()?;
        self.component_record(Component::Vertical)?;
        Ok(())
    }

    fn settings_to_change(&mut self) -> Result<&mut Settings, ModelError> {
        if self.initialized {
            return Err(ModelError::new("parameters are fixed after initialization"));
        }
        Ok(&mut self.settings)
    }
}

/// Checks settings read from a state as the layer checks values set one by one: with the table.
fn check_settings(settings: &Settings) -> Result<(), ModelError> {
    for (variable, access) in table().iter() {
        let value = match access {
            Access::Record(component) => f64::from(component.number(settings)),
            Access::Setting((get, _)) => get(settings),
            _ => continue,
        };
        variable.check_value(value).map_err(ModelError::new)?;
    }
    Ok(())
}

impl Model for GroundMotion {
    fn info() -> ModelInfo {
        let mut info = ModelInfo::new("GroundMotion", "GroundMotion");
        info.description = Some(
            "Plays back a PEER ground-motion record from resources/ as the horizontal displacement of two \
             towers, the right one delayed by span / wave speed, and optionally a second one as their \
             vertical displacement"
                .into(),
        );
        info.version = Some(env!("CARGO_PKG_VERSION").into());
        info.generation_tool = concat!("maglev_bridge ", env!("CARGO_PKG_VERSION")).into();
        info.default_experiment = Some(DefaultExperiment {
            start: Some(0.0),
            stop: Some(60.0),
            step: Some(0.005),
            tolerance: None,
        });
        info.capabilities = Capabilities {
            max_output_derivative_order: 1,
            can_interpolate_inputs: false,
            ..Capabilities::default()
        };
        info
    }

    fn variables() -> Vec<Variable> {
        table().variables()
    }

    fn instantiate(resource_dir: Option<&Path>) -> Result<Self, ModelError> {
        Ok(GroundMotion {
            resources: resource_dir.map(Path::to_path_buf),
            settings: Settings::default(),
            records: Default::default(),
            initialized: false,
            time: 0.0,
        })
    }

    fn needs_resources() -> bool {
        true
    }

    fn progress(&self) -> Progress {
        if self.initialized {
            Progress::Running(self.time)
        } else {
            Progress::Initializing
        }
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match table().entry(vr)?.1 {
            Access::Setting((get, _)) => Ok(get(&self.settings)),
            Access::Duration => Ok(self.record().map(|r| r.dt * (r.values.len() - 1) as f64)?),
            Access::PeakDisplacement => {
                Ok(self.record()?.values.iter().fold(0.0f64, |m, v| m.max(v.abs()))
                    * self.settings.scale.abs())
            }
            Access::Tower(component, pick) => Ok(pick(self.towers(*component, false)?)),
            Access::Record(_) => Err(ModelError::new(format!("value reference {vr} is not a Real"))),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        // The layer has checked the value against the table (finite, within min and max).
        match table().entry(vr)?.1 {
            Access::Setting((_, set)) => set(self.settings_to_change()?, value),
            _ => return Err(ModelError::new(format!("value reference {vr} cannot be set"))),
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        match table().entry(vr)?.1 {
            Access::Record(component) => Ok(component.number(&self.settings)),
            _ => Err(ModelError::unknown_vr(vr)),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        let Access::Record(component) = table().entry(vr)?.1 else {
            return Err(ModelError::new(format!("value reference {vr} cannot be set")));
        };
        let number = component.number_mut(self.settings_to_change()?);
        if *number != value {
            *number = value;
            self.records[component.index()] = OnceCell::new();
        }
        Ok(())
    }

    fn get_real_output_derivative(&self, vr: u32, order: u32) -> Result<f64, ModelError> {
        if order != 1 {
            return Err(ModelError::new(format!(
                "output derivatives of order {order} are not provided (only 1)"
            )));
        }
        match table().entry(vr)?.1 {
            Access::Tower(component, pick) => Ok(pick(self.towers(*component, true)?)),
            _ => Err(ModelError::new(format!("value reference {vr} has no derivative"))),
        }
    }

    fn enter_initialization(&mut self, experiment: &Experiment) -> Result<(), ModelError> {
        self.time = experiment.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.load_records()?;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step: f64) -> Result<StepInfo, StepError> {
        self.time = current_time + step;
        Ok(StepInfo::default())
    }

    /// A step moves the clock only (the record, read once, is not copied).
    fn checkpoint(&self) -> Checkpoint {
        Box::new(self.time)
    }

    fn roll_back(&mut self, checkpoint: Checkpoint) -> Result<(), ModelError> {
        self.time =
            *checkpoint.downcast::<f64>().map_err(|_| ModelError::new("not a checkpoint of this model"))?;
        Ok(())
    }

    fn state_bytes(&self) -> Result<Vec<u8>, ModelError> {
        encode_state(STATE_VERSION, &(&self.settings, self.time, self.initialized))
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let (settings, time, initialized): (Settings, f64, bool) = decode_state(STATE_VERSION, bytes)?;
        // A state is checked like values set one by one: its checksum guards against damage, not
        // against a state written by hand.
        check_settings(&settings)?;
        if !time.is_finite() {
            return Err(ModelError::new(format!("time {time} in the state is not finite")));
        }
        let kept = |component: Component| {
            let same = component.number(&settings) == component.number(&self.settings);
            if same {
                self.records[component.index()].clone()
            } else {
                OnceCell::new()
            }
        };
        let records = [kept(Component::Horizontal), kept(Component::Vertical)];
        let restored =
            GroundMotion { resources: self.resources.clone(), settings, records, initialized, time };
        if initialized {
            restored.load_records()?;
        }
        *self = restored;
        Ok(())
    }
}

/// The interface of the GroundMotion FMU (it has no slots).
pub fn interface(_slots: usize) -> Result<fmu_model::Interface, fmu_model::TableError> {
    fmu_model::Interface::of::<GroundMotion>()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../data")
    }

    #[test]
    fn a_state_with_values_outside_the_ranges_is_refused() {
        let mut model = GroundMotion::instantiate(Some(&data())).unwrap();
        model.exit_initialization().unwrap();
        let good = model.state_bytes().unwrap();
        let spoilt = [
            Settings { record: 0, ..Settings::default() },
            Settings { record: RECORDS.len() as i32 + 1, ..Settings::default() },
            Settings { vertical_record: -1, ..Settings::default() },
            Settings { vertical_record: RECORDS.len() as i32 + 1, ..Settings::default() },
            Settings { vertical_scale: 2.0 * MAX_SCALE, ..Settings::default() },
            Settings { scale: f64::NAN, ..Settings::default() },
            Settings { span: -80.0, ..Settings::default() },
            Settings { wave_speed: 0.0, ..Settings::default() },
        ];
        for settings in spoilt {
            for loaded in [false, true] {
                // Before this check record.number = 0 indexed RECORDS[-1] and panicked.
                let bytes = encode_state(STATE_VERSION, &(&settings, 0.0, loaded)).unwrap();
                let error = model.restore_state(&bytes).unwrap_err();
                assert!(
                    error.to_string().contains("its allowed range")
                        || error.to_string().contains("not finite"),
                    "{error}"
                );
            }
        }
        let bytes = encode_state(STATE_VERSION, &(&Settings::default(), f64::INFINITY, true)).unwrap();
        assert!(model.restore_state(&bytes).is_err());
        // The refusals left the model as it was.
        assert_eq!(model.state_bytes().unwrap(), good);
        model.restore_state(&good).unwrap();
    }
}
