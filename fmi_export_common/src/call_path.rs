//! The call path of an instance, written once for both layers: [`instance_methods!`] expands,
//! inside the layer's `impl<M: Model> Instance<M>`, the functions that run a call (`call`,
//! `fail`) and the value accessors, with the layer's statuses and the states its own state
//! machine moves to. The tables (which function in which state) stay in each layer.

/// A C boolean as a layer passes it: FMI 2.0's `int`, FMI 3.0's `bool`, or a byte that C's
/// `bool` is read as.
pub trait CBoolean: Copy {
    /// The C value of `b`.
    fn from_bool(b: bool) -> Self;
    /// Whether the C value is true (anything but 0).
    fn is_true(self) -> bool;
}

impl CBoolean for std::ffi::c_int {
    fn from_bool(b: bool) -> Self {
        Self::from(b)
    }
    fn is_true(self) -> bool {
        self != 0
    }
}

impl CBoolean for bool {
    fn from_bool(b: bool) -> Self {
        b
    }
    fn is_true(self) -> bool {
        self
    }
}

impl CBoolean for u8 {
    fn from_bool(b: bool) -> Self {
        Self::from(b)
    }
    fn is_true(self) -> bool {
        self != 0
    }
}

/// Expands, in `impl<M: Model> Instance<M>`, `call` and `fail` (the state check, panic
/// containment, the log of every failure and the move to `error_state` or `fatal_state`), and
/// `variable`, `check_set`, `get_real`, `get_integer`, `get_boolean`, `set_real`,
/// `set_integer`, `set_boolean`, `set_debug_logging`, `exit_initialization` (to
/// `stepping_state`), `terminate`, `reset` and `get_output_derivatives`. The layer supplies
/// `Phase` (with `ALL`, `name`, `setting_phase`), `LayerState::initial`, `var_type_name`,
/// `Api`, `CallResult`, `Failure`, `self.log` and `self.layer_variable(vr)` (the value of a
/// variable the layer answers itself, such as FMI 3.0's `time`, which no setter may change).
#[macro_export]
macro_rules! instance_methods {
    (
        status: $status:ty, ok: $ok:expr, error: $error:expr, fatal: $fatal:expr,
        error_state: $error_state:expr, fatal_state: $fatal_state:expr, stepping_state: $stepping:expr,
        boolean: $boolean:ty $(,)?
    ) => {
        /// Runs `body` as function `api`: checks the state, catches panics, logs failures and
        /// moves to the error (or fatal) state on an error (fatal) status.
        pub(crate) fn call(&mut self, api: Api, body: impl FnOnce(&mut Self) -> CallResult) -> $status {
            if self.logger.enabled(LogCategory::Calls) {
                self.log(
                    LogCategory::Calls,
                    $ok,
                    &format!("{} (state {})", api.name, self.layer.phase.name()),
                );
            }
            let phase = self.layer.phase;
            let states = Phase::ALL.map(|p| (p as u8, p.name()));
            let result = api
                .check_state((phase as u8, phase.name()), &states)
                .and_then(|()| fmu_model::call::contain_panic(|| body(self)));
            match result {
                Ok(status) => status,
                Err(failure) => self.fail(api, failure),
            }
        }

        fn fail(&mut self, api: Api, failure: Failure) -> $status {
            let (category, status) = if failure.fatal || self.layer.phase == $fatal_state {
                self.layer.phase = $fatal_state;
                (LogCategory::Fatal, $fatal)
            } else {
                self.layer.phase = $error_state;
                (LogCategory::Error, $error)
            };
            self.log(category, status, &format!("{}: {}", api.name, failure.message));
            status
        }

        /// The variable `vr`, which must have base type `t`.
        pub(crate) fn variable(&self, vr: u32, t: VarType) -> Result<&Variable, Failure> {
            fmu_model::call::typed_variable(&self.iface, vr, t, var_type_name)
        }

        /// Checks that `vr` may be set to `value` now (type, causality rules, bounds); a
        /// variable the layer answers itself is never set.
        fn check_set(&self, vr: u32, t: VarType, value: Option<f64>) -> Result<(), Failure> {
            let phase = self.layer.phase;
            let v = self.variable(vr, t)?;
            let allowed =
                self.layer_variable(vr).is_none() && fmu_model::call::settable(v, phase.setting_phase());
            fmu_model::call::check_set(v, allowed, phase.name(), value)
        }

        pub(crate) fn get_real(&self, vrs: &[u32], out: &mut [f64]) -> CallResult {
            let read = |vr| self.layer_variable(vr).map_or_else(|| self.model.get_real(vr), Ok);
            fmu_model::call::get_all(&self.iface, var_type_name, VarType::Real, vrs, out, read)?;
            Ok($ok)
        }

        pub(crate) fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> CallResult {
            let read = |vr| self.model.get_integer(vr);
            fmu_model::call::get_all(&self.iface, var_type_name, VarType::Integer, vrs, out, read)?;
            Ok($ok)
        }

        pub(crate) fn get_boolean(&self, vrs: &[u32], out: &mut [$boolean]) -> CallResult {
            let read =
                |vr| Ok(<$boolean as $crate::call_path::CBoolean>::from_bool(self.model.get_boolean(vr)?));
            fmu_model::call::get_all(&self.iface, var_type_name, VarType::Boolean, vrs, out, read)?;
            Ok($ok)
        }

        pub(crate) fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
            let check = |inst: &Self, vr, x| inst.check_set(vr, VarType::Real, Some(x));
            fmu_model::call::set_all(self, vrs, values, check, |inst, vr, x| inst.model.set_real(vr, x))?;
            Ok($ok)
        }

        pub(crate) fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
            let check = |inst: &Self, vr, x| inst.check_set(vr, VarType::Integer, Some(f64::from(x)));
            fmu_model::call::set_all(self, vrs, values, check, |inst, vr, x| inst.model.set_integer(vr, x))?;
            Ok($ok)
        }

        pub(crate) fn set_boolean(&mut self, vrs: &[u32], values: &[$boolean]) -> CallResult {
            let check = |inst: &Self, vr, _| inst.check_set(vr, VarType::Boolean, None);
            let set = |inst: &mut Self, vr, x: $boolean| {
                inst.model.set_boolean(vr, $crate::call_path::CBoolean::is_true(x))
            };
            fmu_model::call::set_all(self, vrs, values, check, set)?;
            Ok($ok)
        }

        pub(crate) fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> CallResult {
            self.logger.switches.switch(on, categories)?;
            Ok($ok)
        }

        pub(crate) fn exit_initialization(&mut self) -> CallResult {
            self.model.exit_initialization()?;
            self.layer.phase = $stepping;
            Ok($ok)
        }

        pub(crate) fn terminate(&mut self) -> CallResult {
            self.model.terminate()?;
            self.layer.phase = Phase::Terminated;
            Ok($ok)
        }

        pub(crate) fn reset(&mut self) -> CallResult {
            self.model = M::instantiate(self.resource_dir.as_deref())?;
            self.layer = LayerState::initial();
            Ok($ok)
        }

        pub(crate) fn get_output_derivatives(
            &self,
            vrs: &[u32],
            orders: &[i32],
            out: &mut [f64],
        ) -> CallResult {
            let read = |vr, order| self.model.get_real_output_derivative(vr, order);
            fmu_model::call::output_derivatives(&self.iface, var_type_name, vrs, orders, out, read)?;
            Ok($ok)
        }
    };
}

/// Declares a layer's state machine: `enum Phase` with one bit per state, its name in the
/// standard (`name`), every state (`ALL`) and a `u8` constant of each state's bit for the
/// function table ([`api_table!`]).
#[macro_export]
macro_rules! state_machine {
    ($(#[$doc:meta])* $($state:ident = $bit:literal, $name:literal, $constant:ident;)*) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub(crate) enum Phase {
            $($state = $bit,)*
        }

        impl Phase {
            /// Every state.
            pub(crate) const ALL: [Phase; [$($bit),*].len()] = [$(Phase::$state),*];

            /// Name as in the standard's state machine.
            pub(crate) fn name(self) -> &'static str {
                match self {
                    $(Phase::$state => $name,)*
                }
            }
        }

        $(const $constant: u8 = Phase::$state as u8;)*
    };
}

/// Declares a layer's function table: module `api` with one `Function` per FMI function and
/// the states (bits of `Phase`) it may be called in.
#[macro_export]
macro_rules! api_table {
    ($(#[$doc:meta])* $($name:ident: $mask:expr;)*) => {
        $(#[$doc])*
        #[allow(non_upper_case_globals)]
        pub(crate) mod api {
            use super::*;
            $(pub(crate) const $name: Api = Api::new(stringify!($name), $mask);)*
        }
    };
}
