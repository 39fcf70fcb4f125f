//! A model with no variables, for the layers' tests of what does not depend on a model (the
//! header of a serialized FMU state, for instance).

use std::path::Path;

use fmi2_export::fmu_model::{Model, ModelError, ModelInfo, StepError, StepInfo, Variable};

/// A model with no variables and no state: every step succeeds, every value reference is unknown.
#[derive(Debug, Clone, Copy, Default)]
pub struct EmptyModel;

impl Model for EmptyModel {
    fn info() -> ModelInfo {
        ModelInfo::new("Empty", "Empty")
    }
    fn variables() -> Vec<Variable> {
        Vec::new()
    }
    fn instantiate(_: Option<&Path>) -> Result<Self, ModelError> {
        Ok(EmptyModel)
    }
    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        Err(ModelError::unknown_vr(vr))
    }
    fn set_real(&mut self, vr: u32, _: f64) -> Result<(), ModelError> {
        Err(ModelError::unknown_vr(vr))
    }
    fn do_step(&mut self, _: f64, _: f64) -> Result<StepInfo, StepError> {
        Ok(StepInfo::default())
    }
    fn state_bytes(&self) -> Result<Vec<u8>, ModelError> {
        Ok(Vec::new())
    }
    fn restore_state(&mut self, _: &[u8]) -> Result<(), ModelError> {
        Ok(())
    }
}
