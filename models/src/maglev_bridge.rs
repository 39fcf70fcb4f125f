//! MaglevBridge: the coupled model as an FMU model (any FMI layer exports it).
//!
//! This file is the variable table and the adapter between FMI values and the physics; the
//! table is the one source of truth for modelDescription.xml, value references and checks.
//! Value references are the positions in the table, so the table's order is the interface.
//!
//! - Parameters are the fields of [`Parameters`], in SI; their start values are the default
//!   scenario (MG-1 at the first resonant speed, entering at 0.5 s so that the default
//!   experiment shows a whole crossing; a record-driven study sets its own entry time).
//! - Inputs: the two towers' horizontal displacements and, last in the table, their vertical
//!   ones, with first-order input derivatives where the standard has them (FMI 2.0
//!   canInterpolateInputs). A derivative holds for the next step only.
//! - Outputs after each step: per vehicle slot, beam stations, cable, crossing maxima, solver.
//!   No output depends directly on an input at the same communication point.
//! - A step that closes a gap or does not converge is discarded (fmi2Discard) at the last
//!   accepted internal step.

use fmu_model::{
    decode_state, encode_state, si, Capabilities, Checkpoint, DefaultExperiment, Experiment, Initial, Model,
    ModelError, ModelInfo, Progress, StepError, StepInfo, Table, UnitDefinition, VarType, Variable,
};
use maglev_bridge::ground_motion::TowerInputs;
use maglev_bridge::parameter_ranges::{self as ranges, ParameterRange};
use maglev_bridge::parameters::{LoadModel, Parameters, MAX_MASSES};
use maglev_bridge::simulation::{DynamicState, MassOutput, Simulation, SolverError, STATIONS};
use maglev_bridge::{parameters, LinearInput, Snapshot, SuspendedBeam};
use serde::{Deserialize, Serialize};
use std::cell::{Cell, OnceCell};
use std::path::Path;
use std::sync::Arc;

/// Vehicle slots of the standard build: the paper's 4 cars of 2 masses.
pub const DEFAULT_SLOTS: usize = 8;

/// Largest slot count a build accepts.
pub const MAX_SLOTS: usize = MAX_MASSES;

/// Slot count from a build-time setting: a decimal number in [2, MAX_SLOTS], else the default.
pub const fn parse_slots(setting: Option<&str>) -> usize {
    let Some(text) = setting else { return DEFAULT_SLOTS };
    let bytes = text.as_bytes();
    let mut value = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        let digit = bytes[i];
        assert!(digit.is_ascii_digit(), "MAGLEV_BRIDGE_SLOTS must be a decimal number");
        value = value * 10 + (digit - b'0') as usize;
        assert!(value <= MAX_SLOTS, "MAGLEV_BRIDGE_SLOTS is too large");
        i += 1;
    }
    assert!(value >= 2 && !bytes.is_empty(), "MAGLEV_BRIDGE_SLOTS must be at least 2");
    value
}

/// The interface (model info and variable table) of a build with `slots` vehicle slots.
pub fn interface(slots: usize) -> Result<fmu_model::Interface, fmu_model::TableError> {
    fmu_model::Interface::new(MaglevBridge::<DEFAULT_SLOTS>::info(), build_table(slots).variables())
}

/// Number of natural frequencies published as calculated parameters.
pub const PUBLISHED_FREQUENCIES: usize = 6;

/// Entry time of the default scenario (s): half a second after the start, so that the FMU's
/// default experiment (to the last mass's exit plus a second) shows a whole crossing on its
/// own. A study driven by a record sets its own entry time (the demo: 42.5 s, when the TAP017
/// EW record's ground velocity peaks).
pub const SCENARIO_ENTRY_TIME: f64 = 0.5;

/// Version of the serialised state layout; bump it when [`SavedState`] changes (2: the
/// simulation's fixed grid and input pieces; 3: the crossing's constraint force and comfort
/// exceedance time, control.gapBrakingAcceleration removed, on one branch, and the filters of the
/// reported quantities and `solver.exactBeam` on another; 4: both; 5: the predictive
/// constraint layer's parameters and its count of plans that failed; 6: the first-order hold of
/// inputs given without their derivative, and since when the tower inputs rest; 7: the predictive
/// layer's ride target; 8: the towers' vertical inputs and motion; 9: the predictive layer's
/// tuning and its estimate of the towers' motion; 10: the last communication interval and
/// whether the inputs have had rates, for the lag of held inputs).
const STATE_VERSION: u32 = 10;

/// The default scenario's parameters: MG-1 at v_res,1, wave speed 1000 m/s, wave passage.
pub fn scenario() -> Parameters {
    let mut p = Parameters::mg1();
    p.train.entry_time = SCENARIO_ENTRY_TIME;
    p
}

type RealField = (fn(&Parameters) -> f64, fn(&mut Parameters, f64));
type IntegerField = (fn(&Parameters) -> i32, fn(&mut Parameters, i32));
type BooleanField = (fn(&Parameters) -> bool, fn(&mut Parameters, bool));

/// What a value reference reads or writes.
#[derive(Clone, Copy, Debug)]
enum Access {
    RealParameter(RealField),
    IntegerParameter(IntegerField),
    BooleanParameter(BooleanField),
    Calculated(fn(&Derived) -> f64),
    Input(usize),
    Mass(usize, fn(&MassOutput) -> f64),
    MassRule(usize),
    Station(usize, fn(&Simulation, usize) -> f64),
    Real(fn(&Simulation) -> f64),
    Integer(fn(&Simulation) -> i32),
}

/// Quantities computed from the parameters alone.
#[derive(Clone, Debug, PartialEq)]
struct Derived {
    frequencies: Vec<f64>,
    cable_tension: f64,
    resonant_speeds: [f64; 2],
    crossing_window: (f64, f64),
    internal_step: f64,
    deck_band: f64,
}

impl Derived {
    fn of(p: &Parameters) -> Self {
        let beam = SuspendedBeam::new(&p.bridge);
        let mut frequencies: Vec<f64> = beam.natural_modes().iter().map(|m| m.frequency).collect();
        frequencies.resize(PUBLISHED_FREQUENCIES.max(frequencies.len()), 0.0);
        let spacing = p.train.intra_car_spacing + p.train.inter_car_spacing;
        let resonant_speeds = [frequencies[0] * spacing, frequencies[1] * spacing];
        let deck_band = maglev_bridge::filters::deck_band(&frequencies);
        Derived {
            frequencies,
            cable_tension: beam.dead_tension(),
            resonant_speeds,
            crossing_window: p.crossing_window(),
            internal_step: maglev_bridge::time_grid::internal_step(p, &beam),
            deck_band,
        }
    }
}

/// Builds the table for `slots` vehicle slots.
struct TableBuilder {
    table: Table<Access>,
}

impl TableBuilder {
    fn push(&mut self, variable: Variable, access: Access) {
        self.table.push(variable, access);
    }

    fn next_vr(&self) -> u32 {
        self.table.next_vr()
    }

    /// A real parameter: its name and range are the physics' declaration of it.
    fn real(&mut self, range: ParameterRange, unit: UnitDefinition, description: &str, field: RealField) {
        let start = (field.0)(&scenario());
        let mut v = Variable::parameter(self.next_vr(), range.name, start)
            .unit(unit)
            .min(range.min)
            .max(range.max)
            .describe(description);
        if let Some(smallest) = range.smallest_positive {
            v = v.zero_or_at_least(smallest);
        }
        self.push(v, Access::RealParameter(field));
    }

    fn integer(&mut self, name: &str, min: i32, max: i32, description: &str, field: IntegerField) {
        let start = (field.0)(&scenario());
        let v = Variable::parameter(self.next_vr(), name, start).min(min).max(max).describe(description);
        self.push(v, Access::IntegerParameter(field));
    }

    fn boolean(&mut self, name: &str, description: &str, field: BooleanField) {
        let start = (field.0)(&scenario());
        let v = Variable::parameter(self.next_vr(), name, start).describe(description);
        self.push(v, Access::BooleanParameter(field));
    }

    fn calculated(&mut self, name: &str, unit: UnitDefinition, description: &str, get: fn(&Derived) -> f64) {
        let v = Variable::calculated_parameter(self.next_vr(), name, VarType::Real)
            .initial(Initial::Calculated)
            .unit(unit)
            .describe(description);
        self.push(v, Access::Calculated(get));
    }

    fn output(
        &mut self,
        name: &str,
        var_type: VarType,
        unit: Option<UnitDefinition>,
        description: &str,
        access: Access,
    ) {
        let mut v = Variable::output(self.next_vr(), name, var_type)
            .initial(Initial::Calculated)
            .depends_on(&[])
            .describe(description);
        if let Some(unit) = unit {
            v = v.unit(unit);
        }
        self.push(v, access);
    }
}

fn build_table(slots: usize) -> Table<Access> {
    let mut t = TableBuilder { table: Table::default() };
    bridge_parameters(&mut t);
    train_parameters(&mut t, slots);
    vehicle_parameters(&mut t);
    controller_parameters(&mut t);
    track_parameters(&mut t);
    ground_parameters(&mut t);
    solver_parameters(&mut t);
    calculated_parameters(&mut t);
    inputs(&mut t);
    vehicle_outputs(&mut t, slots);
    beam_outputs(&mut t);
    crossing_maxima(&mut t);
    solver_outputs(&mut t);
    converged_quantities(&mut t, slots);
    vertical_inputs(&mut t);
    t.table
}

/// The accuracy settings and the quantities engineers report (issue 14), at the end of the
/// table so that the earlier value references stay.
fn converged_quantities(t: &mut TableBuilder, slots: usize) {
    t.boolean(
        "solver.exactBeam",
        "Integrate the beam's modes exactly over each step (false: Newmark's rule, as the masses)",
        (|p| p.solver.exact_beam, |p, v| p.solver.exact_beam = v),
    );
    t.calculated(
        "solver.internalStep",
        si::S,
        "Internal step in use: solver.timeStep, or the automatic step when that is 0",
        |d| d.internal_step,
    );
    t.calculated(
        "bridge.deckBand",
        si::HZ,
        "Top of the EN 1990 A2.4.4.2.1 band of the deck acceleration, max(30 Hz, 1.5 f1, f3)",
        |d| d.deck_band,
    );
    t.output(
        "bridge.maxDeckAcceleration",
        VarType::Real,
        Some(si::M_PER_S2),
        "Largest |deck acceleration| in the EN 1990 A2.4.4.2.1 band over the stations and the crossing",
        Access::Real(|s| s.max_deck_acceleration()),
    );
    for j in 0..STATIONS {
        t.output(
            &format!("bridge.maxDeckAcceleration[{}]", j + 1),
            VarType::Real,
            Some(si::M_PER_S2),
            &format!("Largest |acceleration| in the EN 1990 band at x/L = {}/20 over the crossing", j + 1),
            Access::Station(j, |s, j| s.state().maxima.max_deck_acceleration[j]),
        );
    }
    for k in 0..slots {
        t.output(
            &format!("vehicle[{}].comfortRms", k + 1),
            VarType::Real,
            Some(si::M_PER_S2),
            "ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step",
            Access::Station(k, |s, k| if k < s.mass_count() { s.comfort_rms(k) } else { 0.0 }),
        );
        t.output(
            &format!("vehicle[{}].maxComfortRms", k + 1),
            VarType::Real,
            Some(si::M_PER_S2),
            "Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)",
            Access::Station(k, |s, k| if k < s.mass_count() { s.max_comfort_rms(k) } else { 0.0 }),
        );
    }
    t.output(
        "train.maxComfortRms",
        VarType::Real,
        Some(si::M_PER_S2),
        "Largest ISO 2631-1 W_k running r.m.s. of any mass over the crossing (MTVV)",
        Access::Real(|s| s.state().maxima.max_comfort_rms),
    );
}

/// The bridge's parameters (Table 1).
fn bridge_parameters(t: &mut TableBuilder) {
    t.real(ranges::SPAN, si::M, "Span L between the towers", (|p| p.bridge.span, |p, v| p.bridge.span = v));
    t.real(
        ranges::BENDING_STIFFNESS,
        si::N_M2,
        "Flexural rigidity EI of the girder",
        (|p| p.bridge.bending_stiffness, |p, v| p.bridge.bending_stiffness = v),
    );
    t.real(
        ranges::MASS_PER_LENGTH,
        si::KG_PER_M,
        "Mass m of beam and cable per length (its weight is the cable's dead load)",
        (|p| p.bridge.mass_per_length, |p, v| p.bridge.mass_per_length = v),
    );
    t.real(
        ranges::DAMPING,
        si::N_S_PER_M2,
        "Viscous damping c per length",
        (|p| p.bridge.damping, |p, v| p.bridge.damping = v),
    );
    t.real(
        ranges::CABLE_AXIAL_STIFFNESS,
        si::N,
        "Cable axial stiffness Ec Ac",
        (|p| p.bridge.cable_axial_stiffness, |p, v| p.bridge.cable_axial_stiffness = v),
    );
    t.real(
        ranges::CABLE_SAG,
        si::M,
        "Cable sag y0 at mid-span (less than the span)",
        (|p| p.bridge.cable_sag, |p, v| p.bridge.cable_sag = v),
    );
    t.boolean(
        "bridge.cable",
        "Suspension cable present; false leaves a plain simply supported beam",
        (|p| p.bridge.cable, |p, v| p.bridge.cable = v),
    );
    t.integer(
        "bridge.modes",
        1,
        parameters::MAX_MODES as i32,
        "Number N of Galerkin sine modes",
        (|p| p.bridge.modes as i32, |p, v| p.bridge.modes = v as usize),
    );
}

/// The train's parameters (Table 2, section 6).
fn train_parameters(t: &mut TableBuilder, slots: usize) {
    t.integer(
        "train.cars",
        1,
        slots as i32,
        "Number of cars (cars x massesPerCar <= vehicle slots)",
        (|p| p.train.cars as i32, |p, v| p.train.cars = v as usize),
    );
    t.integer(
        "train.massesPerCar",
        1,
        2,
        "Lumped masses per car: 2 (the paper) or 1",
        (|p| p.train.masses_per_car as i32, |p, v| p.train.masses_per_car = v as usize),
    );
    t.real(
        ranges::INTRA_CAR_SPACING,
        si::M,
        "Spacing d1 of the two masses of a car",
        (|p| p.train.intra_car_spacing, |p, v| p.train.intra_car_spacing = v),
    );
    t.real(
        ranges::INTER_CAR_SPACING,
        si::M,
        "Spacing d2 between the rear mass of a car and the front mass of the next",
        (|p| p.train.inter_car_spacing, |p, v| p.train.inter_car_spacing = v),
    );
    t.real(ranges::SPEED, si::M_PER_S, "Running speed v", (|p| p.train.speed, |p, v| p.train.speed = v));
    t.real(
        ranges::ENTRY_TIME,
        si::S,
        "Time t_g at which the first mass enters the bridge",
        (|p| p.train.entry_time, |p, v| p.train.entry_time = v),
    );
    t.boolean(
        "train.movingForces",
        "Replace the maglev masses by constant moving forces M g (verification)",
        (
            |p| p.train.load_model == LoadModel::MovingForce,
            |p, v| p.train.load_model = if v { LoadModel::MovingForce } else { LoadModel::Maglev },
        ),
    );
}

/// A vehicle mass's parameters (Table 2).
fn vehicle_parameters(t: &mut TableBuilder) {
    t.real(
        ranges::VEHICLE_MASS,
        si::KG,
        "Lumped mass M = Mv + mw",
        (|p| p.vehicle.mass, |p, v| p.vehicle.mass = v),
    );
    t.real(
        ranges::NOMINAL_GAP,
        si::M,
        "Nominal levitation gap h0",
        (|p| p.vehicle.nominal_gap, |p, v| p.vehicle.nominal_gap = v),
    );
    t.real(
        ranges::NOMINAL_CURRENT,
        si::A,
        "Nominal control current i0",
        (|p| p.vehicle.nominal_current, |p, v| p.vehicle.nominal_current = v),
    );
    t.real(
        ranges::RESISTANCE,
        si::OHM,
        "Circuit resistance R0",
        (|p| p.vehicle.resistance, |p, v| p.vehicle.resistance = v),
    );
    t.real(
        ranges::INDUCTANCE_FACTOR,
        si::ONE,
        "Factor in Gamma0 = 2 p0 (h0/i0)^2 x factor (1e-3: p0 in kN, docs/INTERPRETATION.md)",
        (|p| p.vehicle.inductance_factor, |p, v| p.vehicle.inductance_factor = v),
    );
}

/// The controller's parameters (eqs. (11)-(34), Table 3).
fn controller_parameters(t: &mut TableBuilder) {
    t.real(
        ranges::LQR_STATE_WEIGHT,
        si::N_PER_M,
        "LQR state weight k_b",
        (|p| p.control.lqr_state_weight, |p, v| p.control.lqr_state_weight = v),
    );
    t.real(
        ranges::LQR_CONTROL_WEIGHT,
        si::M_PER_N,
        "LQR control weight R",
        (|p| p.control.lqr_control_weight, |p, v| p.control.lqr_control_weight = v),
    );
    t.real(ranges::KP, si::V_M_PER_A, "PID proportional gain", (|p| p.control.kp, |p, v| p.control.kp = v));
    t.real(ranges::KI, si::V_M_PER_A_S, "PID integral gain", (|p| p.control.ki, |p, v| p.control.ki = v));
    t.real(ranges::KD, si::V_S_M_PER_A, "PID derivative gain", (|p| p.control.kd, |p, v| p.control.kd = v));
    t.boolean(
        "control.constraints",
        "Constraint rule base (eqs 26-34) active",
        (|p| p.control.constraints, |p, v| p.control.constraints = v),
    );
    t.real(
        ranges::MAX_ACCELERATION,
        si::M_PER_S2,
        "Acceleration limit a_max of rules 3 and 4",
        (|p| p.control.max_acceleration, |p, v| p.control.max_acceleration = v),
    );
    t.real(
        ranges::GAP_BAND,
        si::M,
        "Half-width dh of the gap band [h0 - dh, h0 + dh] (less than h0)",
        (|p| p.control.gap_band, |p, v| p.control.gap_band = v),
    );
    t.real(
        ranges::PREVIEW_HORIZON,
        si::S,
        "Preview horizon of the predictive constraint layer (0: the reactive rule base)",
        (|p| p.control.preview_horizon, |p, v| p.control.preview_horizon = v),
    );
    t.real(
        ranges::MAX_JERK,
        si::M_PER_S3,
        "Largest rate of change of a mass's acceleration under the predictive layer (the plan's safety wins)",
        (|p| p.control.max_jerk, |p, v| p.control.max_jerk = v),
    );
    t.real(
        ranges::RIDE_FREQUENCY,
        si::HZ,
        "Natural frequency of the predictive layer's ride target: rest at the height the band ahead admits with the least excursion (0: the LQR's comfort target)",
        (|p| p.control.ride_frequency, |p, v| p.control.ride_frequency = v),
    );
    t.real(
        ranges::INPUT_NOISE,
        si::M,
        "Standard deviation of the noise on each tower-input sample that the predictive layer's estimator of the towers' motion assumes",
        (|p| p.control.preview.input_noise, |p, v| p.control.preview.input_noise = v),
    );
}

/// The guide rail's irregularity (section 6).
fn track_parameters(t: &mut TableBuilder) {
    t.boolean(
        "track.irregularity",
        "Guide-rail irregularity from the FRA class-6 PSD applied",
        (|p| p.track.irregularity, |p, v| p.track.irregularity = v),
    );
    t.integer(
        "track.seed",
        0,
        i32::MAX,
        "Seed of the irregularity's random phases",
        (|p| p.track.seed.min(i32::MAX as u64) as i32, |p, v| p.track.seed = v as u64),
    );
    t.real(
        ranges::ROUGHNESS,
        si::M2_RAD_PER_M,
        "PSD coefficient A_v",
        (|p| p.track.roughness, |p, v| p.track.roughness = v),
    );
    t.real(
        ranges::LOW_CORNER,
        si::RAD_PER_M,
        "PSD corner omega_r",
        (|p| p.track.low_corner, |p, v| p.track.low_corner = v),
    );
    t.real(
        ranges::HIGH_CORNER,
        si::RAD_PER_M,
        "PSD corner omega_c",
        (|p| p.track.high_corner, |p, v| p.track.high_corner = v),
    );
    t.real(
        ranges::MIN_WAVELENGTH_RANGE,
        si::M,
        "Shortest generated wavelength",
        (|p| p.track.min_wavelength, |p, v| p.track.min_wavelength = v),
    );
    t.real(
        ranges::MAX_WAVELENGTH_RANGE,
        si::M,
        "Longest generated wavelength (more than minWavelength)",
        (|p| p.track.max_wavelength, |p, v| p.track.max_wavelength = v),
    );
}

/// The ground motion's parameters (section 6.4).
fn ground_parameters(t: &mut TableBuilder) {
    t.real(
        ranges::WAVE_SPEED,
        si::M_PER_S,
        "Apparent seismic wave speed c along the span",
        (|p| p.ground.wave_speed, |p, v| p.ground.wave_speed = v),
    );
    t.boolean(
        "ground.rightFromLag",
        "Right tower = left tower delayed by span / waveSpeed (else its own input)",
        (|p| p.ground.right_from_lag, |p, v| p.ground.right_from_lag = v),
    );
    t.boolean(
        "ground.extrapolateHeldInputs",
        "An input set without its derivative continues over the step at the rate of its last two values (first-order hold); else it is held",
        (|p| p.ground.extrapolate_held_inputs, |p, v| p.ground.extrapolate_held_inputs = v),
    );
}

/// The solver's parameters (section 5).
fn solver_parameters(t: &mut TableBuilder) {
    t.real(
        ranges::TIME_STEP,
        si::S,
        "Internal time step; 0: automatic (solver.internalStep gives the step used), else at least 1e-6 s",
        (|p| p.solver.time_step, |p, v| p.solver.time_step = v),
    );
    t.real(
        ranges::TOLERANCE,
        si::N,
        "Tolerance on the RMS unbalanced force of eq. 40",
        (|p| p.solver.tolerance, |p, v| p.solver.tolerance = v),
    );
    t.integer(
        "solver.maxIterations",
        1,
        parameters::MAX_ITERATIONS as i32,
        "Iteration cap per internal step",
        (|p| p.solver.max_iterations as i32, |p, v| p.solver.max_iterations = v as usize),
    );
    t.real(
        ranges::NEWMARK_GAMMA,
        si::ONE,
        "Newmark gamma (0.5: average acceleration)",
        (|p| p.solver.newmark_gamma, |p, v| p.solver.newmark_gamma = v),
    );
    t.real(
        ranges::NEWMARK_BETA,
        si::ONE,
        "Newmark beta (0.25: average acceleration; at least gamma / 2)",
        (|p| p.solver.newmark_beta, |p, v| p.solver.newmark_beta = v),
    );
}

/// The calculated parameters.
fn calculated_parameters(t: &mut TableBuilder) {
    const FREQUENCY: [fn(&Derived) -> f64; PUBLISHED_FREQUENCIES] = [
        |d| d.frequencies[0],
        |d| d.frequencies[1],
        |d| d.frequencies[2],
        |d| d.frequencies[3],
        |d| d.frequencies[4],
        |d| d.frequencies[5],
    ];
    for (j, get) in FREQUENCY.into_iter().enumerate() {
        let name = format!("bridge.frequency[{}]", j + 1);
        t.calculated(
            &name,
            si::HZ,
            "Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)",
            get,
        );
    }
    t.calculated(
        "bridge.cableTension",
        si::N,
        "Dead-load horizontal cable tension T (eq. 2), 0 without cable",
        |d| d.cable_tension,
    );
    t.calculated("train.resonantSpeed[1]", si::M_PER_S, "Resonant speed f1 (d1 + d2)", |d| {
        d.resonant_speeds[0]
    });
    t.calculated("train.resonantSpeed[2]", si::M_PER_S, "Resonant speed f2 (d1 + d2)", |d| {
        d.resonant_speeds[1]
    });
    t.calculated(
        "train.crossingStart",
        si::S,
        "Start of the crossing window of the maxima: the first mass enters the span",
        |d| d.crossing_window.0,
    );
    t.calculated(
        "train.crossingEnd",
        si::S,
        "End of the crossing window of the maxima: the last mass leaves the span",
        |d| d.crossing_window.1,
    );
}

/// The towers' displacements.
fn inputs(t: &mut TableBuilder) {
    for (i, side) in ["Left", "Right"].into_iter().enumerate() {
        let v = Variable::input(t.next_vr(), format!("ground.displacement{side}"), 0.0).unit(si::M).describe(
            format!(
                "Horizontal displacement of the {} tower (positive toward the right tower)",
                side.to_lowercase()
            ),
        );
        t.push(v, Access::Input(i));
    }
}

/// The towers' vertical displacements, after every other variable so that the value
/// references of the earlier ones stay as they were.
fn vertical_inputs(t: &mut TableBuilder) {
    for (i, side) in ["Left", "Right"].into_iter().enumerate() {
        let name = format!("ground.verticalDisplacement{side}");
        let v = Variable::input(t.next_vr(), name, 0.0).unit(si::M).describe(format!(
            "Vertical displacement of the {} tower (upward); the deck's end and the cable's follow it",
            side.to_lowercase()
        ));
        t.push(v, Access::Input(2 + i));
    }
}

/// The outputs of each vehicle slot.
fn vehicle_outputs(t: &mut TableBuilder, slots: usize) {
    type MassRead = (&'static str, UnitDefinition, &'static str, fn(&MassOutput) -> f64);
    const MASS_OUTPUTS: [MassRead; 11] = [
        ("gap", si::M, "Levitation gap h = h0 + y - u + r", |m| m.gap),
        ("acceleration", si::M_PER_S2, "Vertical acceleration", |m| m.acceleration),
        ("displacement", si::M, "Vertical displacement y (upward)", |m| m.displacement),
        ("velocity", si::M_PER_S, "Vertical velocity", |m| m.velocity),
        ("position", si::M, "Position x along the bridge (negative before entry)", |m| m.position),
        ("levitationForce", si::N, "Levitation force G = K0 (i/h)^2", |m| m.levitation_force),
        ("actuatorForce", si::N, "Actuator force f = LQR force + constraint force", |m| m.actuator_force),
        (
            "constraintForce",
            si::N,
            "Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)",
            |m| m.constraint_force,
        ),
        ("controlEffort", si::ONE, "Control effort (G - p0 + f) / p0", |m| m.control_effort),
        ("current", si::A, "Control current i", |m| m.current),
        ("voltage", si::V, "Control voltage V", |m| m.voltage),
    ];
    for k in 0..slots {
        for (name, unit, description, read) in MASS_OUTPUTS {
            let full = format!("vehicle[{}].{name}", k + 1);
            t.output(&full, VarType::Real, Some(unit), description, Access::Mass(k, read));
        }
        t.output(
            &format!("vehicle[{}].rule", k + 1),
            VarType::Integer,
            None,
            "Active rule of eq. 27 (1 = free)",
            Access::MassRule(k),
        );
    }
}

/// The beam's outputs at mid-span, the stations and the cable.
fn beam_outputs(t: &mut TableBuilder) {
    t.output(
        "bridge.midspanDeflection",
        VarType::Real,
        Some(si::M),
        "Deflection u(L/2), upward from the state at rest: with the towers' vertical motion",
        Access::Real(|s| s.deflection_at(s.beam().span / 2.0)),
    );
    t.output(
        "bridge.midspanAcceleration",
        VarType::Real,
        Some(si::M_PER_S2),
        "Acceleration at mid-span",
        Access::Real(|s| s.acceleration_at(s.beam().span / 2.0)),
    );
    for j in 0..STATIONS {
        let x = format!("at x/L = {}/20", j + 1);
        t.output(
            &format!("bridge.deflection[{}]", j + 1),
            VarType::Real,
            Some(si::M),
            &format!("Deflection {x}, upward from the state at rest: with the towers' vertical motion"),
            Access::Station(j, |s, j| s.station_deflection(j)),
        );
    }
    for j in 0..STATIONS {
        let x = format!("at x/L = {}/20", j + 1);
        t.output(
            &format!("bridge.acceleration[{}]", j + 1),
            VarType::Real,
            Some(si::M_PER_S2),
            &format!("Acceleration {x}"),
            Access::Station(j, |s, j| s.station_acceleration(j)),
        );
    }
    for j in 0..STATIONS {
        let x = format!("at x/L = {}/20", j + 1);
        t.output(
            &format!("bridge.maxAcceleration[{}]", j + 1),
            VarType::Real,
            Some(si::M_PER_S2),
            &format!("Largest |acceleration| {x} over the crossing"),
            Access::Station(j, |s, j| s.state().maxima.max_beam_acceleration[j]),
        );
    }
    t.output(
        "bridge.cableTensionIncrement",
        VarType::Real,
        Some(si::N),
        "Cable tension increment Delta T (eq. 5)",
        Access::Real(|s| s.cable_tension_increment()),
    );
}

/// The crossing maxima, first entry to last exit.
fn crossing_maxima(t: &mut TableBuilder) {
    t.output(
        "train.maxAcceleration",
        VarType::Real,
        Some(si::M_PER_S2),
        "Largest |acceleration| of any mass over the crossing",
        Access::Real(|s| s.state().maxima.max_acceleration),
    );
    t.output(
        "train.minGap",
        VarType::Real,
        Some(si::M),
        "Smallest gap of any mass over the crossing",
        Access::Real(|s| s.state().maxima.min_gap),
    );
    t.output(
        "train.maxGap",
        VarType::Real,
        Some(si::M),
        "Largest gap of any mass over the crossing",
        Access::Real(|s| s.state().maxima.max_gap),
    );
    t.output(
        "train.maxControlEffort",
        VarType::Real,
        Some(si::ONE),
        "Largest |G - p0 + f| / p0 over the crossing (= a_v,max / g: the mass row makes G - p0 + f = M y'')",
        Access::Real(|s| s.state().maxima.max_control_effort),
    );
    t.output(
        "train.maxConstraintForce",
        VarType::Real,
        Some(si::N),
        "Largest |F_c| of any mass over the crossing: what the rule base spends to hold the limits",
        Access::Real(|s| s.state().maxima.max_constraint_force),
    );
    t.output(
        "train.comfortExceedanceTime",
        VarType::Real,
        Some(si::S),
        "Time with |acceleration| > a_max over the crossing, summed over the masses (rule base on or off)",
        Access::Real(|s| s.state().maxima.exceedance_time),
    );
    t.output(
        "train.previewFallbacks",
        VarType::Integer,
        None,
        "Mass-steps in which the predictive layer's plan left the band ahead (no ride within its bounds kept it; the backstop held the band)",
        Access::Integer(|s| s.state().preview_fallbacks.min(i32::MAX as u64) as i32),
    );
    t.output(
        "train.maxActuatorEffort",
        VarType::Real,
        Some(si::ONE),
        "Largest |f| / p0 over the crossing (Fig. 16 Delta F)",
        Access::Real(|s| s.state().maxima.max_actuator_effort),
    );
    t.output(
        "train.maxLevitationEffort",
        VarType::Real,
        Some(si::ONE),
        "Largest |G - p0| / p0 over the crossing (Fig. 16 Delta G)",
        Access::Real(|s| s.state().maxima.max_levitation_effort),
    );
    t.output(
        "train.accelerationExceedances",
        VarType::Integer,
        None,
        "Mass-steps beyond a_max under the rule base (rule 4: the gap wins)",
        Access::Integer(|s| s.state().exceedances.iter().sum::<u64>().min(i32::MAX as u64) as i32),
    );
    t.output(
        "bridge.maxMidspanAcceleration",
        VarType::Real,
        Some(si::M_PER_S2),
        "Largest |acceleration| at mid-span over the crossing",
        Access::Real(|s| s.state().maxima.max_beam_acceleration[STATIONS / 2]),
    );
}

/// The solver's figures.
fn solver_outputs(t: &mut TableBuilder) {
    t.output(
        "solver.iterations",
        VarType::Integer,
        None,
        "Iterations of the last internal step",
        Access::Integer(|s| s.state().report.iterations as i32),
    );
    t.output(
        "solver.maxStepIterations",
        VarType::Integer,
        None,
        "Most iterations of any internal step of the last communication step",
        Access::Integer(|s| s.state().report.max_iterations as i32),
    );
    t.output(
        "solver.residual",
        VarType::Real,
        Some(si::N),
        "RMS unbalanced force of the last internal step (eq. 40)",
        Access::Real(|s| s.state().report.residual),
    );
}

/// Everything an FMU state holds: parameters, inputs and the simulation's dynamic state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct SavedState {
    slots: usize,
    parameters: Parameters,
    start_time: f64,
    inputs: [TowerInput; INPUTS],
    simulation: Option<DynamicState>,
}

/// The inputs: the towers' horizontal displacements, left and right, then their vertical ones.
const INPUTS: usize = 4;

/// One tower's input as the importer sets it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct TowerInput {
    /// The displacement set (m).
    value: f64,
    /// Its derivative, when set for the coming step (m/s).
    rate: Option<f64>,
    /// The time and value at the start of the last step taken (s, m): the first-order hold's
    /// earlier point (`ground.extrapolateHeldInputs`).
    last: Option<(f64, f64)>,
}

impl TowerInput {
    /// The input over a step from `now`: linear at the derivative set; without one held, or
    /// with `extrapolate` at the rate from the last value to this one.
    fn over_step(&self, now: f64, extrapolate: bool) -> LinearInput {
        let rate = match (self.rate, self.last) {
            (Some(rate), _) => rate,
            (None, Some((then, value))) if extrapolate && now > then => (self.value - value) / (now - then),
            _ => 0.0,
        };
        LinearInput { value: self.value, rate }
    }
}

/// The FMU model with `SLOTS` vehicle slots.
#[derive(Clone, Debug)]
pub struct MaglevBridge<const SLOTS: usize> {
    table: Arc<Table<Access>>,
    parameters: Parameters,
    start_time: f64,
    /// Horizontal left, right, vertical left, right.
    inputs: [TowerInput; INPUTS],
    /// The running simulation, from fmi2ExitInitializationMode on.
    simulation: Option<Simulation>,
    /// In initialization mode: the simulation of the current parameters and start time, built
    /// on the first read of an output and kept until one of them changes (then reused by
    /// fmi2ExitInitializationMode).
    prepared: OnceCell<Result<Simulation, ModelError>>,
    /// The calculated parameters of the current parameters, computed on first read.
    derived: OnceCell<Derived>,
    /// How many times a simulation or the calculated parameters were computed.
    builds: Cell<u64>,
}

impl<const SLOTS: usize> MaglevBridge<SLOTS> {
    /// The running simulation (after initialization).
    pub fn simulation(&self) -> Option<&Simulation> {
        self.simulation.as_ref()
    }

    fn entry(&self, vr: u32) -> Result<(&Variable, Access), ModelError> {
        self.table.entry(vr).map(|(variable, access)| (variable, *access))
    }

    /// How many times this instance computed a simulation or its calculated parameters from
    /// the parameters (each is computed once per change of parameters or start time).
    pub fn model_builds(&self) -> u64 {
        self.builds.get()
    }

    fn derived(&self) -> &Derived {
        self.derived.get_or_init(|| {
            self.builds.set(self.builds.get() + 1);
            Derived::of(&self.parameters)
        })
    }

    /// The simulation, or in initialization mode the one of the current parameters.
    fn with_simulation<T>(&self, read: impl Fn(&Simulation) -> T) -> Result<T, ModelError> {
        match &self.simulation {
            Some(sim) => Ok(read(sim)),
            None => self.prepared.get_or_init(|| self.build()).as_ref().map(read).map_err(Clone::clone),
        }
    }

    /// Forgets what was computed from the parameters and start time.
    fn invalidate(&mut self) {
        self.prepared = OnceCell::new();
        self.derived = OnceCell::new();
    }

    fn build(&self) -> Result<Simulation, ModelError> {
        self.builds.set(self.builds.get() + 1);
        if self.parameters.mass_count() > SLOTS {
            return Err(ModelError::new(format!(
                "train.cars x train.massesPerCar = {} masses exceed the {SLOTS} vehicle slots of this build",
                self.parameters.mass_count()
            )));
        }
        Simulation::starting_at(self.parameters.clone(), self.start_time)
            .map_err(|e| ModelError::new(e.to_string()))
    }

    fn parameter_change(&mut self) -> Result<&mut Parameters, ModelError> {
        if self.simulation.is_some() {
            return Err(ModelError::new("parameters are fixed after initialization"));
        }
        self.invalidate();
        Ok(&mut self.parameters)
    }
}

impl<const SLOTS: usize> Model for MaglevBridge<SLOTS> {
    fn info() -> ModelInfo {
        let mut info = ModelInfo::new("MaglevBridge", "MaglevBridge");
        info.description = Some(
            "EDS maglev masses with hybrid LQR+PID control and a constraint rule base crossing a suspension \
             bridge shaken by horizontal and vertical ground motion (Yau's model, with vertical support motion; see documentation/index.html)"
                .into(),
        );
        info.version = Some(env!("CARGO_PKG_VERSION").into());
        info.author = Some("maglev-bridge developers".into());
        info.license = Some("MIT OR Apache-2.0".into());
        info.generation_tool = concat!("maglev_bridge ", env!("CARGO_PKG_VERSION")).into();
        let p = scenario();
        let (_, crossing_end) = p.crossing_window();
        info.default_experiment = Some(DefaultExperiment {
            start: Some(0.0),
            stop: Some(libm::ceil((crossing_end + 1.0) * 10.0) / 10.0),
            step: Some(parameters::AUTOMATIC_BASE_STEP),
            tolerance: None,
        });
        info.capabilities = Capabilities {
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: true,
            max_output_derivative_order: 0,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            ..Capabilities::default()
        };
        info
    }

    fn variables() -> Vec<Variable> {
        build_table(SLOTS).variables()
    }

    fn instantiate(_resource_dir: Option<&Path>) -> Result<Self, ModelError> {
        Ok(MaglevBridge {
            table: Arc::new(build_table(SLOTS)),
            parameters: scenario(),
            start_time: 0.0,
            inputs: [TowerInput::default(); INPUTS],
            simulation: None,
            prepared: OnceCell::new(),
            derived: OnceCell::new(),
            builds: Cell::new(0),
        })
    }

    fn progress(&self) -> Progress {
        self.simulation.as_ref().map_or(Progress::Initializing, |s| Progress::Running(s.time()))
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match self.entry(vr)?.1 {
            Access::RealParameter((get, _)) => Ok(get(&self.parameters)),
            Access::Calculated(get) => Ok(get(self.derived())),
            Access::Input(i) => Ok(self.inputs[i].value),
            Access::Mass(k, read) => {
                self.with_simulation(|s| if k < s.mass_count() { read(&s.mass(k)) } else { 0.0 })
            }
            Access::Station(j, read) => self.with_simulation(|s| read(s, j)),
            Access::Real(read) => self.with_simulation(read),
            _ => Err(ModelError::new(format!("value reference {vr} is not a Real"))),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        // The layer has checked the value against the table (finite, within min and max).
        let (variable, access) = self.entry(vr)?;
        match access {
            Access::RealParameter((_, set)) => {
                set(self.parameter_change()?, value);
                Ok(())
            }
            Access::Input(i) => {
                self.inputs[i].value = value;
                Ok(())
            }
            _ => Err(ModelError::new(format!("{} cannot be set", variable.name))),
        }
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        match self.entry(vr)?.1 {
            Access::IntegerParameter((get, _)) => Ok(get(&self.parameters)),
            Access::MassRule(k) => {
                self.with_simulation(|s| if k < s.mass_count() { s.mass(k).rule as i32 } else { 0 })
            }
            Access::Integer(read) => self.with_simulation(read),
            _ => Err(ModelError::new(format!("value reference {vr} is not an Integer"))),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        let (variable, access) = self.entry(vr)?;
        match access {
            Access::IntegerParameter((_, set)) => {
                set(self.parameter_change()?, value);
                Ok(())
            }
            _ => Err(ModelError::new(format!("{} cannot be set", variable.name))),
        }
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        match self.entry(vr)?.1 {
            Access::BooleanParameter((get, _)) => Ok(get(&self.parameters)),
            _ => Err(ModelError::new(format!("value reference {vr} is not a Boolean"))),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        let (variable, access) = self.entry(vr)?;
        match access {
            Access::BooleanParameter((_, set)) => {
                set(self.parameter_change()?, value);
                Ok(())
            }
            _ => Err(ModelError::new(format!("{} cannot be set", variable.name))),
        }
    }

    fn set_real_input_derivative(&mut self, vr: u32, order: u32, value: f64) -> Result<(), ModelError> {
        let (variable, access) = self.entry(vr)?;
        let Access::Input(i) = access else {
            return Err(ModelError::new(format!("{} is not an input", variable.name)));
        };
        if order != 1 {
            return Err(ModelError::new(format!(
                "input derivatives of order {order} are not supported (only 1)"
            )));
        }
        if !value.is_finite() {
            return Err(ModelError::new(format!("derivative of {} = {value} is not finite", variable.name)));
        }
        self.inputs[i].rate = Some(value);
        Ok(())
    }

    fn enter_initialization(&mut self, experiment: &Experiment) -> Result<(), ModelError> {
        if !experiment.start_time.is_finite() {
            return Err(ModelError::new(format!("start time {} is not finite", experiment.start_time)));
        }
        if self.start_time != experiment.start_time {
            self.start_time = experiment.start_time;
            self.invalidate();
        }
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        let sim = match self.prepared.take() {
            Some(prepared) => prepared?,
            None => self.build()?,
        };
        self.simulation = Some(sim);
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step: f64) -> Result<StepInfo, StepError> {
        let sim = self.simulation.as_mut().ok_or_else(|| ModelError::new("the model is not initialized"))?;
        let extrapolate = self.parameters.ground.extrapolate_held_inputs;
        let [left, right, left_vertical, right_vertical] =
            self.inputs.map(|input| input.over_step(current_time, extrapolate));
        let towers = TowerInputs { left, right, left_vertical, right_vertical };
        // One clock: the simulation ends exactly where the layer says the FMU time is.
        let result = sim.advance_ground_to(current_time + step, towers);
        for input in &mut self.inputs {
            if result.is_ok() {
                input.last = Some((current_time, input.value));
            }
            // An input derivative holds for one step; the next step must set it again.
            input.rate = None;
        }
        match result {
            Ok(_) => Ok(StepInfo::default()),
            // Nothing was done, and no smaller step helps: an error, with the state kept.
            Err(error @ (SolverError::InvalidInput(_) | SolverError::TimeStalled { .. })) => {
                Err(StepError::Error(ModelError::new(error.to_string())))
            }
            // Too many internal steps for one call (state kept) is a discard at the start:
            // the importer may retry with shorter communication steps.
            Err(error) => {
                Err(StepError::Discard { message: error.to_string(), last_successful_time: sim.time() })
            }
        }
    }

    /// A step changes the simulation's dynamic state and the inputs' memory only: the rest
    /// (parameters, beam, profile) is fixed after initialization. A full clone would cost most
    /// of a 5 ms step, this copy about a seventh.
    fn checkpoint(&self) -> Checkpoint {
        Box::new((self.simulation.as_ref().map(|s| s.state().clone()), self.inputs))
    }

    /// Rebuilds the simulation from the copied state, as a restored FMU state is (bit for bit
    /// the outputs it had; costs a model build, only after a failed step).
    fn roll_back(&mut self, checkpoint: Checkpoint) -> Result<(), ModelError> {
        let (state, inputs) = *checkpoint
            .downcast::<(Option<DynamicState>, [TowerInput; INPUTS])>()
            .map_err(|_| ModelError::new("not a checkpoint of this model"))?;
        let simulation = match state {
            Some(state) => Some(
                Simulation::restore(Snapshot { parameters: self.parameters.clone(), state })
                    .map_err(|e| ModelError::new(format!("the step's start cannot be rebuilt: {e}")))?,
            ),
            None => None,
        };
        self.simulation = simulation;
        self.inputs = inputs;
        Ok(())
    }

    fn state_bytes(&self) -> Result<Vec<u8>, ModelError> {
        let saved = SavedState {
            slots: SLOTS,
            parameters: self.parameters.clone(),
            start_time: self.start_time,
            inputs: self.inputs,
            simulation: self.simulation.as_ref().map(|s| s.state().clone()),
        };
        encode_state(STATE_VERSION, &saved)
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let saved: SavedState = decode_state(STATE_VERSION, bytes)?;
        if saved.slots != SLOTS {
            return Err(ModelError::new(format!(
                "state of a {}-slot build, this build has {SLOTS}",
                saved.slots
            )));
        }
        let simulation = match saved.simulation {
            Some(state) => Some(
                Simulation::restore(Snapshot { parameters: saved.parameters.clone(), state })
                    .map_err(|e| ModelError::new(format!("inconsistent state: {e}")))?,
            ),
            None => None,
        };
        self.invalidate();
        self.parameters = saved.parameters;
        self.start_time = saved.start_time;
        self.inputs = saved.inputs;
        self.simulation = simulation;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type Bridge = MaglevBridge<DEFAULT_SLOTS>;

    fn vr(name: &str) -> u32 {
        Bridge::variables().iter().find(|v| v.name == name).unwrap().value_reference
    }

    #[test]
    fn initialization_reads_build_the_model_once_per_parameter_change() {
        let mut model = Bridge::instantiate(None).unwrap();
        model.enter_initialization(&Experiment::default()).unwrap();
        model.set_integer(vr("bridge.modes"), 64).unwrap();
        let (frequency, gap) = (vr("bridge.frequency[1]"), vr("vehicle[1].gap"));
        for _ in 0..5 {
            model.get_real(frequency).unwrap();
            model.get_real(gap).unwrap();
        }
        assert_eq!(model.model_builds(), 2, "one set of calculated parameters, one simulation");
        model.set_real(vr("train.speed"), 60.0).unwrap();
        for _ in 0..5 {
            model.get_real(frequency).unwrap();
            model.get_real(gap).unwrap();
        }
        assert_eq!(model.model_builds(), 4);
        model.exit_initialization().unwrap();
        model.get_real(frequency).unwrap();
        assert_eq!(model.model_builds(), 4, "exit reuses the simulation built for the reads");
    }
}
