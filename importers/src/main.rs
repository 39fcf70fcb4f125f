//! Runs one co-simulation scenario of an FMI 2.0 Co-Simulation FMU through one of two
//! independent Rust importers and writes the outputs at every communication point as CSV.
//!
//! ```text
//! importers --importer fmi|fmi-rs --fmu X.fmu --output out.csv --stop 6 --step 0.005
//!           [--start 0] [--grid product|ns] [--input in.csv] [--set name=value]...
//!           [--outputs a,b,c]
//! importers --validate X.fmu...     (fmi-rs's model-description checks; exit 1 on problems)
//! ```
//!
//! The calling sequence is the one fmpy's `simulate_fmu` uses, so that the importers can be
//! compared value for value: instantiate, `--set` start values, setupExperiment(start, stop),
//! enter/exit initialization mode, record the outputs at the start time, then for
//! k = 0, 1, ...: set the inputs of row k of `--input`, doStep(t_k, t_{k+1} - t_k), record the
//! outputs at t_{k+1}, with t_k = start + k step (computed, not accumulated: `--grid product`,
//! the default, as fmpy) or (start_ns + k step_ns) / 1e9 (`--grid ns`, as OSP libcosim, whose
//! time points are integer nanoseconds).
//!
//! `--input` is a CSV with a header row of quoted or plain names, time first, then input
//! variables; row k must be at t_k (checked to 1e-9 step). Inputs are values at the
//! communication points, held over the step: no input derivatives are set.
//! `--set name=value` sets a parameter (Real, Integer or Boolean `true`/`false`/`1`/`0`, typed
//! from the model description) before initialization. Without `--outputs` every output is
//! written. Numbers are written with Rust's shortest round-trip formatting (no precision lost).

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match importers::main(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("importers: {message}");
            ExitCode::FAILURE
        }
    }
}
