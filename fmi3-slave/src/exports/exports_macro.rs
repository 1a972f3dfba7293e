// The fmi3* wrappers of `export_fmi3!`, one per function of fmi3Functions.h (written from
// the FMI 3.0 header's function types; `const _` below checks each prototype against them).

/// The body of [`export_fmi3!`] (hidden: use that macro).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_body {
    ($model:ty) => {
        /// `fmi3GetVersion`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetVersion`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3GetVersion::<$model>() }
        }

        /// `fmi3SetDebugLogging`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetDebugLogging`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetDebugLogging(instance: $crate::binding::fmi3Instance, logging_on: $crate::binding::fmi3Boolean, n_categories: usize, categories: *const $crate::binding::fmi3String) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SetDebugLogging::<$model>(instance, logging_on, n_categories, categories) }
        }

        /// `fmi3InstantiateModelExchange`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3InstantiateModelExchange`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(instance_name: $crate::binding::fmi3String, instantiation_token: $crate::binding::fmi3String, resource_path: $crate::binding::fmi3String, visible: $crate::binding::fmi3Boolean, logging_on: $crate::binding::fmi3Boolean, instance_environment: $crate::binding::fmi3InstanceEnvironment, log_message: $crate::binding::fmi3LogMessageCallback) -> $crate::binding::fmi3Instance {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3InstantiateModelExchange::<$model>(instance_name, instantiation_token, resource_path, visible, logging_on, instance_environment, log_message) }
        }

        /// `fmi3InstantiateCoSimulation`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3InstantiateCoSimulation`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(instance_name: $crate::binding::fmi3String, instantiation_token: $crate::binding::fmi3String, resource_path: $crate::binding::fmi3String, visible: $crate::binding::fmi3Boolean, logging_on: $crate::binding::fmi3Boolean, event_mode_used: $crate::binding::fmi3Boolean, early_return_allowed: $crate::binding::fmi3Boolean, required_intermediate_variables: *const $crate::binding::fmi3ValueReference, n_required_intermediate_variables: usize, instance_environment: $crate::binding::fmi3InstanceEnvironment, log_message: $crate::binding::fmi3LogMessageCallback, intermediate_update: $crate::binding::fmi3IntermediateUpdateCallback) -> $crate::binding::fmi3Instance {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3InstantiateCoSimulation::<$model>(instance_name, instantiation_token, resource_path, visible, logging_on, event_mode_used, early_return_allowed, required_intermediate_variables, n_required_intermediate_variables, instance_environment, log_message, intermediate_update) }
        }

        /// `fmi3InstantiateScheduledExecution`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3InstantiateScheduledExecution`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(instance_name: $crate::binding::fmi3String, instantiation_token: $crate::binding::fmi3String, resource_path: $crate::binding::fmi3String, visible: $crate::binding::fmi3Boolean, logging_on: $crate::binding::fmi3Boolean, instance_environment: $crate::binding::fmi3InstanceEnvironment, log_message: $crate::binding::fmi3LogMessageCallback, clock_update: $crate::binding::fmi3ClockUpdateCallback, lock_preemption: $crate::binding::fmi3LockPreemptionCallback, unlock_preemption: $crate::binding::fmi3UnlockPreemptionCallback) -> $crate::binding::fmi3Instance {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3InstantiateScheduledExecution::<$model>(instance_name, instantiation_token, resource_path, visible, logging_on, instance_environment, log_message, clock_update, lock_preemption, unlock_preemption) }
        }

        /// `fmi3FreeInstance`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3FreeInstance`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3FreeInstance(instance: $crate::binding::fmi3Instance) {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3FreeInstance::<$model>(instance) }
        }

        /// `fmi3EnterInitializationMode`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3EnterInitializationMode`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(instance: $crate::binding::fmi3Instance, tolerance_defined: $crate::binding::fmi3Boolean, tolerance: $crate::binding::fmi3Float64, start_time: $crate::binding::fmi3Float64, stop_time_defined: $crate::binding::fmi3Boolean, stop_time: $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3EnterInitializationMode::<$model>(instance, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time) }
        }

        /// `fmi3ExitInitializationMode`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3ExitInitializationMode`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3ExitInitializationMode::<$model>(instance) }
        }

        /// `fmi3EnterEventMode`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3EnterEventMode`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterEventMode(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3EnterEventMode::<$model>(instance) }
        }

        /// `fmi3Terminate`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3Terminate`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3Terminate(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3Terminate::<$model>(instance) }
        }

        /// `fmi3Reset`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3Reset`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3Reset(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3Reset::<$model>(instance) }
        }

        /// `fmi3GetFloat32`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetFloat32`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetFloat32(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Float32, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetFloat32", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetFloat64`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetFloat64`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetFloat64(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Float64, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3GetFloat64::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3GetInt8`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetInt8`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetInt8(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Int8, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetInt8", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetUInt8`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetUInt8`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetUInt8(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3UInt8, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetUInt8", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetInt16`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetInt16`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetInt16(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Int16, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetInt16", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetUInt16`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetUInt16`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetUInt16(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3UInt16, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetUInt16", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetInt32`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetInt32`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetInt32(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Int32, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3GetInt32::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3GetUInt32`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetUInt32`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetUInt32(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3UInt32, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetUInt32", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetInt64`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetInt64`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetInt64(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Int64, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3GetInt64::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3GetUInt64`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetUInt64`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetUInt64(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3UInt64, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetUInt64", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetBoolean`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetBoolean`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetBoolean(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Boolean, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3GetBoolean::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3GetString`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetString`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetString(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3String, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetString", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetBinary`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetBinary`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetBinary(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, value_sizes: *mut usize, values: *mut $crate::binding::fmi3Binary, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3GetBinary", $crate::state::Call::GetValues, value_references, n_value_references) }
        }

        /// `fmi3GetClock`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetClock`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetClock(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *mut $crate::binding::fmi3Clock) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetClock", "this FMU has no clocks") }
        }

        /// `fmi3SetFloat32`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetFloat32`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetFloat32(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Float32, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetFloat32", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetFloat64`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetFloat64`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetFloat64(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Float64, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SetFloat64::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3SetInt8`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetInt8`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetInt8(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Int8, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetInt8", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetUInt8`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetUInt8`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetUInt8(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3UInt8, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetUInt8", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetInt16`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetInt16`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetInt16(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Int16, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetInt16", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetUInt16`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetUInt16`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetUInt16(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3UInt16, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetUInt16", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetInt32`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetInt32`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetInt32(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Int32, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SetInt32::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3SetUInt32`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetUInt32`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetUInt32(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3UInt32, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetUInt32", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetInt64`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetInt64`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetInt64(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Int64, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SetInt64::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3SetUInt64`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetUInt64`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetUInt64(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3UInt64, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetUInt64", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetBoolean`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetBoolean`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetBoolean(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Boolean, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SetBoolean::<$model>(instance, value_references, n_value_references, values, n_values) }
        }

        /// `fmi3SetString`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetString`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetString(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3String, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetString", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetBinary`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetBinary`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetBinary(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, value_sizes: *const usize, values: *const $crate::binding::fmi3Binary, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::no_variables_of_type::<$model>(instance, "fmi3SetBinary", $crate::state::Call::SetValues, value_references, n_value_references) }
        }

        /// `fmi3SetClock`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetClock`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetClock(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, values: *const $crate::binding::fmi3Clock) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3SetClock", "this FMU has no clocks") }
        }

        /// `fmi3GetNumberOfVariableDependencies`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetNumberOfVariableDependencies`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(instance: $crate::binding::fmi3Instance, value_reference: $crate::binding::fmi3ValueReference, n_dependencies: *mut usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies is false: the dependencies are in modelDescription.xml") }
        }

        /// `fmi3GetVariableDependencies`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetVariableDependencies`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetVariableDependencies(instance: $crate::binding::fmi3Instance, dependent: $crate::binding::fmi3ValueReference, element_indices_of_dependent: *mut usize, independents: *mut $crate::binding::fmi3ValueReference, element_indices_of_independents: *mut usize, dependency_kinds: *mut $crate::binding::fmi3DependencyKind, n_dependencies: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetVariableDependencies", "providesPerElementDependencies is false: the dependencies are in modelDescription.xml") }
        }

        /// `fmi3GetFMUState`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetFMUState`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetFMUState(instance: $crate::binding::fmi3Instance, f_m_u_state: *mut $crate::binding::fmi3FMUState) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3GetFMUState::<$model>(instance, f_m_u_state) }
        }

        /// `fmi3SetFMUState`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetFMUState`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetFMUState(instance: $crate::binding::fmi3Instance, f_m_u_state: $crate::binding::fmi3FMUState) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SetFMUState::<$model>(instance, f_m_u_state) }
        }

        /// `fmi3FreeFMUState`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3FreeFMUState`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3FreeFMUState(instance: $crate::binding::fmi3Instance, f_m_u_state: *mut $crate::binding::fmi3FMUState) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3FreeFMUState::<$model>(instance, f_m_u_state) }
        }

        /// `fmi3SerializedFMUStateSize`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SerializedFMUStateSize`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(instance: $crate::binding::fmi3Instance, f_m_u_state: $crate::binding::fmi3FMUState, size: *mut usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SerializedFMUStateSize::<$model>(instance, f_m_u_state, size) }
        }

        /// `fmi3SerializeFMUState`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SerializeFMUState`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SerializeFMUState(instance: $crate::binding::fmi3Instance, f_m_u_state: $crate::binding::fmi3FMUState, serialized_state: *mut $crate::binding::fmi3Byte, size: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3SerializeFMUState::<$model>(instance, f_m_u_state, serialized_state, size) }
        }

        /// `fmi3DeserializeFMUState`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3DeserializeFMUState`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(instance: $crate::binding::fmi3Instance, serialized_state: *const $crate::binding::fmi3Byte, size: usize, f_m_u_state: *mut $crate::binding::fmi3FMUState) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3DeserializeFMUState::<$model>(instance, serialized_state, size, f_m_u_state) }
        }

        /// `fmi3GetDirectionalDerivative`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetDirectionalDerivative`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetDirectionalDerivative(instance: $crate::binding::fmi3Instance, unknowns: *const $crate::binding::fmi3ValueReference, n_unknowns: usize, knowns: *const $crate::binding::fmi3ValueReference, n_knowns: usize, seed: *const $crate::binding::fmi3Float64, n_seed: usize, sensitivity: *mut $crate::binding::fmi3Float64, n_sensitivity: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false") }
        }

        /// `fmi3GetAdjointDerivative`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetAdjointDerivative`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetAdjointDerivative(instance: $crate::binding::fmi3Instance, unknowns: *const $crate::binding::fmi3ValueReference, n_unknowns: usize, knowns: *const $crate::binding::fmi3ValueReference, n_knowns: usize, seed: *const $crate::binding::fmi3Float64, n_seed: usize, sensitivity: *mut $crate::binding::fmi3Float64, n_sensitivity: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false") }
        }

        /// `fmi3EnterConfigurationMode`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3EnterConfigurationMode`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3EnterConfigurationMode::<$model>(instance) }
        }

        /// `fmi3ExitConfigurationMode`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3ExitConfigurationMode`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3ExitConfigurationMode::<$model>(instance) }
        }

        /// `fmi3GetIntervalDecimal`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetIntervalDecimal`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetIntervalDecimal(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, intervals: *mut $crate::binding::fmi3Float64, qualifiers: *mut $crate::binding::fmi3IntervalQualifier) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetIntervalDecimal", "this FMU has no clocks") }
        }

        /// `fmi3GetIntervalFraction`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetIntervalFraction`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetIntervalFraction(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, counters: *mut $crate::binding::fmi3UInt64, resolutions: *mut $crate::binding::fmi3UInt64, qualifiers: *mut $crate::binding::fmi3IntervalQualifier) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetIntervalFraction", "this FMU has no clocks") }
        }

        /// `fmi3GetShiftDecimal`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetShiftDecimal`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetShiftDecimal(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, shifts: *mut $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetShiftDecimal", "this FMU has no clocks") }
        }

        /// `fmi3GetShiftFraction`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetShiftFraction`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetShiftFraction(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, counters: *mut $crate::binding::fmi3UInt64, resolutions: *mut $crate::binding::fmi3UInt64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetShiftFraction", "this FMU has no clocks") }
        }

        /// `fmi3SetIntervalDecimal`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetIntervalDecimal`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetIntervalDecimal(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, intervals: *const $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3SetIntervalDecimal", "this FMU has no clocks") }
        }

        /// `fmi3SetIntervalFraction`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetIntervalFraction`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetIntervalFraction(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, counters: *const $crate::binding::fmi3UInt64, resolutions: *const $crate::binding::fmi3UInt64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3SetIntervalFraction", "this FMU has no clocks") }
        }

        /// `fmi3SetShiftDecimal`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetShiftDecimal`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetShiftDecimal(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, shifts: *const $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3SetShiftDecimal", "this FMU has no clocks") }
        }

        /// `fmi3SetShiftFraction`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetShiftFraction`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetShiftFraction(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, counters: *const $crate::binding::fmi3UInt64, resolutions: *const $crate::binding::fmi3UInt64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3SetShiftFraction", "this FMU has no clocks") }
        }

        /// `fmi3EvaluateDiscreteStates`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3EvaluateDiscreteStates`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates is false: this FMU has no clocks") }
        }

        /// `fmi3UpdateDiscreteStates`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3UpdateDiscreteStates`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(instance: $crate::binding::fmi3Instance, discrete_states_need_update: *mut $crate::binding::fmi3Boolean, terminate_simulation: *mut $crate::binding::fmi3Boolean, nominals_of_continuous_states_changed: *mut $crate::binding::fmi3Boolean, values_of_continuous_states_changed: *mut $crate::binding::fmi3Boolean, next_event_time_defined: *mut $crate::binding::fmi3Boolean, next_event_time: *mut $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3UpdateDiscreteStates::<$model>(instance, discrete_states_need_update, terminate_simulation, nominals_of_continuous_states_changed, values_of_continuous_states_changed, next_event_time_defined, next_event_time) }
        }

        /// `fmi3EnterContinuousTimeMode`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3EnterContinuousTimeMode`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3EnterContinuousTimeMode", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3CompletedIntegratorStep`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3CompletedIntegratorStep`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(instance: $crate::binding::fmi3Instance, no_set_f_m_u_state_prior_to_current_point: $crate::binding::fmi3Boolean, enter_event_mode: *mut $crate::binding::fmi3Boolean, terminate_simulation: *mut $crate::binding::fmi3Boolean) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3CompletedIntegratorStep", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3SetTime`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetTime`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(instance: $crate::binding::fmi3Instance, time: $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3SetTime", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3SetContinuousStates`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3SetContinuousStates`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetContinuousStates(instance: $crate::binding::fmi3Instance, continuous_states: *const $crate::binding::fmi3Float64, n_continuous_states: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3SetContinuousStates", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3GetContinuousStateDerivatives`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetContinuousStateDerivatives`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(instance: $crate::binding::fmi3Instance, derivatives: *mut $crate::binding::fmi3Float64, n_continuous_states: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetContinuousStateDerivatives", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3GetEventIndicators`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetEventIndicators`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetEventIndicators(instance: $crate::binding::fmi3Instance, event_indicators: *mut $crate::binding::fmi3Float64, n_event_indicators: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetEventIndicators", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3GetContinuousStates`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetContinuousStates`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStates(instance: $crate::binding::fmi3Instance, continuous_states: *mut $crate::binding::fmi3Float64, n_continuous_states: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetContinuousStates", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3GetNominalsOfContinuousStates`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetNominalsOfContinuousStates`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(instance: $crate::binding::fmi3Instance, nominals: *mut $crate::binding::fmi3Float64, n_continuous_states: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetNominalsOfContinuousStates", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3GetNumberOfEventIndicators`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetNumberOfEventIndicators`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(instance: $crate::binding::fmi3Instance, n_event_indicators: *mut usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetNumberOfEventIndicators", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3GetNumberOfContinuousStates`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetNumberOfContinuousStates`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(instance: $crate::binding::fmi3Instance, n_continuous_states: *mut usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetNumberOfContinuousStates", "this FMU implements FMI for Co-Simulation only (no Model Exchange)") }
        }

        /// `fmi3EnterStepMode`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3EnterStepMode`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterStepMode(instance: $crate::binding::fmi3Instance) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3EnterStepMode::<$model>(instance) }
        }

        /// `fmi3GetOutputDerivatives`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3GetOutputDerivatives`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetOutputDerivatives(instance: $crate::binding::fmi3Instance, value_references: *const $crate::binding::fmi3ValueReference, n_value_references: usize, orders: *const $crate::binding::fmi3Int32, values: *mut $crate::binding::fmi3Float64, n_values: usize) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0") }
        }

        /// `fmi3DoStep`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3DoStep`.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3DoStep(instance: $crate::binding::fmi3Instance, current_communication_point: $crate::binding::fmi3Float64, communication_step_size: $crate::binding::fmi3Float64, no_set_f_m_u_state_prior_to_current_point: $crate::binding::fmi3Boolean, event_handling_needed: *mut $crate::binding::fmi3Boolean, terminate_simulation: *mut $crate::binding::fmi3Boolean, early_return: *mut $crate::binding::fmi3Boolean, last_successful_time: *mut $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::fmi3DoStep::<$model>(instance, current_communication_point, communication_step_size, no_set_f_m_u_state_prior_to_current_point, event_handling_needed, terminate_simulation, early_return, last_successful_time) }
        }

        /// `fmi3ActivateModelPartition`: see `fmi3_slave::exports`.
        ///
        /// # Safety
        ///
        /// Every pointer argument is NULL or valid as the FMI 3.0 standard says for `fmi3ActivateModelPartition`.
        #[allow(unused_variables)]
        #[no_mangle]
        pub unsafe extern "C" fn fmi3ActivateModelPartition(instance: $crate::binding::fmi3Instance, clock_reference: $crate::binding::fmi3ValueReference, activation_time: $crate::binding::fmi3Float64) -> $crate::binding::fmi3Status {
            // SAFETY: the caller's contract is the FMI one, as the generic body requires.
            unsafe { $crate::exports::not_applicable::<$model>(instance, "fmi3ActivateModelPartition", "this FMU implements FMI for Co-Simulation only (no Scheduled Execution)") }
        }

        // Every export has the official prototype: a mismatch is a type error here.
        const _: () = {
            let _: $crate::binding::fmi3GetVersionTYPE = Some(fmi3GetVersion);
            let _: $crate::binding::fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
            let _: $crate::binding::fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
            let _: $crate::binding::fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
            let _: $crate::binding::fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);
            let _: $crate::binding::fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
            let _: $crate::binding::fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
            let _: $crate::binding::fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
            let _: $crate::binding::fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
            let _: $crate::binding::fmi3TerminateTYPE = Some(fmi3Terminate);
            let _: $crate::binding::fmi3ResetTYPE = Some(fmi3Reset);
            let _: $crate::binding::fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
            let _: $crate::binding::fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
            let _: $crate::binding::fmi3GetInt8TYPE = Some(fmi3GetInt8);
            let _: $crate::binding::fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
            let _: $crate::binding::fmi3GetInt16TYPE = Some(fmi3GetInt16);
            let _: $crate::binding::fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
            let _: $crate::binding::fmi3GetInt32TYPE = Some(fmi3GetInt32);
            let _: $crate::binding::fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
            let _: $crate::binding::fmi3GetInt64TYPE = Some(fmi3GetInt64);
            let _: $crate::binding::fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
            let _: $crate::binding::fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
            let _: $crate::binding::fmi3GetStringTYPE = Some(fmi3GetString);
            let _: $crate::binding::fmi3GetBinaryTYPE = Some(fmi3GetBinary);
            let _: $crate::binding::fmi3GetClockTYPE = Some(fmi3GetClock);
            let _: $crate::binding::fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
            let _: $crate::binding::fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
            let _: $crate::binding::fmi3SetInt8TYPE = Some(fmi3SetInt8);
            let _: $crate::binding::fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
            let _: $crate::binding::fmi3SetInt16TYPE = Some(fmi3SetInt16);
            let _: $crate::binding::fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
            let _: $crate::binding::fmi3SetInt32TYPE = Some(fmi3SetInt32);
            let _: $crate::binding::fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
            let _: $crate::binding::fmi3SetInt64TYPE = Some(fmi3SetInt64);
            let _: $crate::binding::fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
            let _: $crate::binding::fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
            let _: $crate::binding::fmi3SetStringTYPE = Some(fmi3SetString);
            let _: $crate::binding::fmi3SetBinaryTYPE = Some(fmi3SetBinary);
            let _: $crate::binding::fmi3SetClockTYPE = Some(fmi3SetClock);
            let _: $crate::binding::fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
            let _: $crate::binding::fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
            let _: $crate::binding::fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
            let _: $crate::binding::fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
            let _: $crate::binding::fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
            let _: $crate::binding::fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
            let _: $crate::binding::fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
            let _: $crate::binding::fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
            let _: $crate::binding::fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
            let _: $crate::binding::fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
            let _: $crate::binding::fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
            let _: $crate::binding::fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
            let _: $crate::binding::fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
            let _: $crate::binding::fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
            let _: $crate::binding::fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
            let _: $crate::binding::fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
            let _: $crate::binding::fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
            let _: $crate::binding::fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
            let _: $crate::binding::fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
            let _: $crate::binding::fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
            let _: $crate::binding::fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
            let _: $crate::binding::fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
            let _: $crate::binding::fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
            let _: $crate::binding::fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);
            let _: $crate::binding::fmi3SetTimeTYPE = Some(fmi3SetTime);
            let _: $crate::binding::fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
            let _: $crate::binding::fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
            let _: $crate::binding::fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
            let _: $crate::binding::fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
            let _: $crate::binding::fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
            let _: $crate::binding::fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
            let _: $crate::binding::fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
            let _: $crate::binding::fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
            let _: $crate::binding::fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
            let _: $crate::binding::fmi3DoStepTYPE = Some(fmi3DoStep);
            let _: $crate::binding::fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
        };
    };
}
