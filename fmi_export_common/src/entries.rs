//! The C entry glue both layers write alike, as macros that each layer expands with its own
//! names and C types: finding the live instance behind the importer's pointer and running a
//! call on it ([`instance_entries!`]), and the six FMU-state functions ([`state_entries!`]),
//! which forward to [`crate::state_copy`]. What differs between the standards (the state
//! machine, `call`/`fail`, the statuses) stays in each layer: the macros name the layer's
//! `Instance`, `Api`, `api`, `CallResult` and `INSTANCE_MAGIC`, which must be in scope.

/// Defines `instance(c)` (the live `Instance<M>` behind an instance pointer, or `None`),
/// `with(c, api, body)` (runs `body` as function `api` on it; an invalid pointer gives
/// `$error`, a panic outside the instance's own guard `$fatal`) and the FreeInstance function.
#[macro_export]
macro_rules! instance_entries {
    (instance: $c_instance:ty, status: $status:ty, error: $error:expr, fatal: $fatal:expr, free: $free:ident $(,)?) => {
        #[doc = concat!(stringify!($free), ": frees the instance; NULL and unknown pointers are ignored.")]
        pub unsafe fn $free<M: Model>(c: $c_instance) {
            $crate::contain_unwind((), || {
                // SAFETY: a live instance was allocated by `Box` in the instantiation function.
                if let Some(inst) = unsafe { instance::<M>(c) } {
                    unsafe { $crate::live::free(inst) };
                }
            });
        }


        /// The instance behind `c`, if it is a live instance of model `M`.
        unsafe fn instance<'a, M: Model>(c: $c_instance) -> Option<&'a mut Instance<M>> {
            // SAFETY: the importer passes a pointer from the instantiation function (FMI contract).
            unsafe { $crate::live::live(c, $crate::live::LiveTag::new::<M>(INSTANCE_MAGIC)) }
        }

        #[doc = concat!("Runs `body` on the instance `c` as function `api`; an invalid `c` gives ", stringify!($error), ".")]
        fn with<M: Model>(
            c: $c_instance,
            api: Api,
            body: impl FnOnce(&mut Instance<M>) -> CallResult,
        ) -> $status {
            // The instance-level call catches model panics; this outer guard covers the rest.
            $crate::contain_unwind($fatal, || {
                // SAFETY: see `instance`.
                match unsafe { instance::<M>(c) } {
                    Some(inst) => inst.call(api, body),
                    None => $error,
                }
            })
        }
    };
}

/// Defines the six FMU-state functions (Get, Set, Free, SerializedSize, Serialize, Deserialize)
/// under the layer's names, forwarding to [`crate::state_copy`] inside `with`.
#[macro_export]
macro_rules! state_entries {
    (
        instance: $c_instance:ty, state: $state:ty, byte: $byte:ty, status: $status:ty, ok: $ok:expr,
        get: $get:ident, set: $set:ident, free: $free:ident,
        size: $size:ident, serialize: $serialize:ident, deserialize: $deserialize:ident $(,)?
    ) => {
        #[doc = concat!(stringify!($get), ": a copy of model and layer state (new, or overwriting `*state`).")]
        pub unsafe fn $get<M: Model>(c: $c_instance, state: *mut $state) -> $status {
            with::<M>(c, api::$get, |inst| {
                // SAFETY: FMI contract.
                unsafe { $crate::state_copy::get_state(inst, state) }?;
                Ok($ok)
            })
        }

        #[doc = concat!(stringify!($set), ": restores model and layer state from a copy.")]
        pub unsafe fn $set<M: Model>(c: $c_instance, state: $state) -> $status {
            with::<M>(c, api::$set, |inst| {
                // SAFETY: FMI contract.
                unsafe { $crate::state_copy::set_state(inst, state) }?;
                Ok($ok)
            })
        }

        #[doc = concat!(stringify!($free), ": frees a copy and sets `*state` to NULL; `*state == NULL` is a no-op.")]
        pub unsafe fn $free<M: Model>(c: $c_instance, state: *mut $state) -> $status {
            with::<M>(c, api::$free, |_inst| {
                // SAFETY: FMI contract.
                unsafe { $crate::state_copy::free_state_copy::<Instance<M>>(state) }?;
                Ok($ok)
            })
        }

        #[doc = concat!(stringify!($size), ".")]
        pub unsafe fn $size<M: Model>(c: $c_instance, state: $state, size: *mut usize) -> $status {
            with::<M>(c, api::$size, |inst| {
                // SAFETY: FMI contract.
                unsafe { $crate::state_copy::serialized_size(inst, state, size) }?;
                Ok($ok)
            })
        }

        #[doc = concat!(stringify!($serialize), ": `size` must equal ", stringify!($size), ".")]
        pub unsafe fn $serialize<M: Model>(
            c: $c_instance,
            state: $state,
            buffer: *mut $byte,
            size: usize,
        ) -> $status {
            with::<M>(c, api::$serialize, |inst| {
                // SAFETY: FMI contract.
                unsafe { $crate::state_copy::serialize_state(inst, state, buffer.cast(), size) }?;
                Ok($ok)
            })
        }

        #[doc = concat!(stringify!($deserialize), ": refuses bytes from another model, build or format, and corrupt bytes.")]
        pub unsafe fn $deserialize<M: Model>(
            c: $c_instance,
            buffer: *const $byte,
            size: usize,
            state: *mut $state,
        ) -> $status {
            with::<M>(c, api::$deserialize, |inst| {
                // SAFETY: FMI contract.
                unsafe { $crate::state_copy::deserialize_state(inst, buffer.cast(), size, state) }?;
                Ok($ok)
            })
        }
    };
}

/// Defines functions of the instance alone, each forwarding to a method of the same call:
/// `$name => $method` gives `$name(c)`, which runs `inst.$method()` inside `with`.
#[macro_export]
macro_rules! forward_entries {
    (instance: $c_instance:ty, status: $status:ty; $($(#[$doc:meta])* $name:ident => $method:ident;)*) => {$(
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(c: $c_instance) -> $status {
            with::<M>(c, api::$name, |inst| inst.$method())
        }
    )*};
}

/// Defines functions this FMU does not offer: each refuses with its reason, as an error of
/// function `$name` (after the state check, so that the importer hears the reason).
#[macro_export]
macro_rules! refused_entries {
    (instance: $c_instance:ty, status: $status:ty; $($name:ident($($arg:ident: $t:ty),*) => $why:expr;)*) => {$(
        #[doc = concat!(stringify!($name), ": refused, ", $why, ".")]
        pub unsafe fn $name<M: Model>(c: $c_instance, $(_: $t),*) -> $status {
            with::<M>(c, api::$name, |_| Err(fmu_model::call::error($why)))
        }
    )*};
}

/// Defines the typed Get and Set functions of the variables an FMU has: `get $name($t as $u)
/// => $method` reads into the importer's array of `$t` (viewed as `$u`, e.g. C `bool` as bytes,
/// so that no value from C is undefined behaviour) with `inst.$method(vrs, out)`, `set` the
/// same the other way. With `values: counted` the functions take FMI 3.0's `nValues` after
/// the array, which must equal the number of value references (every variable is a scalar);
/// `labels` name the two arrays in messages.
#[macro_export]
macro_rules! value_entries {
    (
        instance: $c_instance:ty, status: $status:ty, value_reference: $vr_type:ty,
        labels: ($vr_label:literal, $values_label:literal), values: $counted:ident;
        $($(#[$doc:meta])* $direction:ident $name:ident($t:ty as $u:ty) => $method:ident;)*
    ) => {$(
        $crate::value_entries!(@$counted $direction $c_instance, $status, $vr_type, $vr_label, $values_label,
            [$(#[$doc])*] $name, $t, $u, $method);
    )*};
    (@uncounted get $c:ty, $status:ty, $vrt:ty, $vl:literal, $xl:literal, [$(#[$doc:meta])*] $name:ident, $t:ty, $u:ty, $method:ident) => {
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(c: $c, vr: *const $vrt, nvr: usize, value: *mut $t) -> $status {
            with::<M>(c, api::$name, |inst| {
                // SAFETY: FMI contract: `nvr` elements each.
                let (vrs, out) = unsafe {
                    ($crate::pointers::slice(vr, nvr, $vl)?, $crate::pointers::slice_mut(value.cast::<$u>(), nvr, $xl)?)
                };
                inst.$method(vrs, out)
            })
        }
    };
    (@uncounted set $c:ty, $status:ty, $vrt:ty, $vl:literal, $xl:literal, [$(#[$doc:meta])*] $name:ident, $t:ty, $u:ty, $method:ident) => {
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(c: $c, vr: *const $vrt, nvr: usize, value: *const $t) -> $status {
            with::<M>(c, api::$name, |inst| {
                // SAFETY: FMI contract: `nvr` elements each.
                let (vrs, values) = unsafe {
                    ($crate::pointers::slice(vr, nvr, $vl)?, $crate::pointers::slice(value.cast::<$u>(), nvr, $xl)?)
                };
                inst.$method(vrs, values)
            })
        }
    };
    (@counted get $c:ty, $status:ty, $vrt:ty, $vl:literal, $xl:literal, [$(#[$doc:meta])*] $name:ident, $t:ty, $u:ty, $method:ident) => {
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(c: $c, vr: *const $vrt, nvr: usize, values: *mut $t, n_values: usize) -> $status {
            with::<M>(c, api::$name, |inst| {
                check_counts(nvr, n_values)?;
                // SAFETY: FMI contract: `nvr` elements each.
                let (vrs, out) = unsafe {
                    ($crate::pointers::slice(vr, nvr, $vl)?, $crate::pointers::slice_mut(values.cast::<$u>(), nvr, $xl)?)
                };
                inst.$method(vrs, out)
            })
        }
    };
    (@counted set $c:ty, $status:ty, $vrt:ty, $vl:literal, $xl:literal, [$(#[$doc:meta])*] $name:ident, $t:ty, $u:ty, $method:ident) => {
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(c: $c, vr: *const $vrt, nvr: usize, values: *const $t, n_values: usize) -> $status {
            with::<M>(c, api::$name, |inst| {
                check_counts(nvr, n_values)?;
                // SAFETY: FMI contract: `nvr` elements each.
                let (vrs, values) = unsafe {
                    ($crate::pointers::slice(vr, nvr, $vl)?, $crate::pointers::slice(values.cast::<$u>(), nvr, $xl)?)
                };
                inst.$method(vrs, values)
            })
        }
    };
}

/// Defines SetDebugLogging under the layer's name: all categories (`nCategories` = 0) or the
/// named ones switched on or off.
#[macro_export]
macro_rules! debug_logging_entry {
    (instance: $c_instance:ty, status: $status:ty, boolean: $boolean:ty, string: $string:ty, name: $name:ident $(,)?) => {
        #[doc = concat!(stringify!($name), ": switches all (nCategories = 0) or the named categories.")]
        pub unsafe fn $name<M: Model>(
            c: $c_instance,
            on: $boolean,
            n: usize,
            categories: *const $string,
        ) -> $status {
            with::<M>(c, api::$name, |inst| {
                // SAFETY: FMI contract; each entry is NULL or a C string.
                let names = unsafe { $crate::text::c_str_list(categories.cast(), n, "categories") }?;
                inst.set_debug_logging($crate::call_path::CBoolean::is_true(on), &names)
            })
        }
    };
}
