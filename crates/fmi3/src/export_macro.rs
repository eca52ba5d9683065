//! `export_fmu3!`: the `#[no_mangle]` FMI 3.0 functions of an FMU crate.

/// Emit the 75 `fmi3*` functions of an FMI 3.0 co-simulation FMU for a [`Constructor`].
/// Invoke once, in the FMU's `cdylib` crate (it may sit beside an FMI 2.0 `export_fmu!`
/// of the same constructor in another crate). Each function's type is checked at compile
/// time against the function types of [`types`].
#[macro_export]
macro_rules! export_fmu3 {
    ($construct:path) => {
        const __CURVEBRIDGE_FMI3_CONSTRUCT: $crate::Constructor = $construct;
        /// The exported FMI 3.0 functions (also callable from Rust, e.g. in tests).
        pub use __curvebridge_fmi3_exports::*;
        #[doc(hidden)]
        pub mod __curvebridge_fmi3_exports {
            use ::std::os::raw::c_char;
            use $crate::export as x;
            use $crate::instance::mask;
            use $crate::types::*;

            use super::__CURVEBRIDGE_FMI3_CONSTRUCT as CONSTRUCT;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                x::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> fmi3Status {
                unsafe { x::set_debug_logging(c, on, n, cats) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _log: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                msg: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                unsafe { x::instantiate_other("fmi3InstantiateModelExchange", name, env, msg) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                res: fmi3String,
                _visible: fmi3Boolean,
                log: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required: *const fmi3ValueReference,
                _n_required: usize,
                env: fmi3InstanceEnvironment,
                msg: fmi3LogMessageCallback,
                _update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                unsafe {
                    x::instantiate_co_simulation(
                        CONSTRUCT,
                        name,
                        token,
                        res,
                        log,
                        event_mode_used,
                        env,
                        msg,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _log: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                msg: fmi3LogMessageCallback,
                _clock: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                unsafe { x::instantiate_other("fmi3InstantiateScheduledExecution", name, env, msg) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { x::free_instance(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                _tol_def: fmi3Boolean,
                _tol: fmi3Float64,
                start: fmi3Float64,
                stop_def: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                unsafe { x::enter_initialization_mode(c, start, stop_def, stop) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { x::exit_initialization_mode(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                unsafe { x::terminate(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                unsafe { x::reset(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *mut fmi3Float64,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::get_float64(c, vr, n, v, nv) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *const fmi3Float64,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::set_float64(c, vr, n, v, nv) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *mut fmi3Int32,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::get_int32(c, vr, n, v, nv) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *const fmi3Int32,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::set_int32(c, vr, n, v, nv) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *mut fmi3Boolean,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::get_boolean(c, vr, n, v, nv) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *const fmi3Boolean,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::set_boolean(c, vr, n, v, nv) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *mut fmi3String,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::get_string(c, vr, n, v, nv) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                v: *const fmi3String,
                nv: usize,
            ) -> fmi3Status {
                unsafe { x::set_string(c, vr, n, v, nv) }
            }
            $crate::__fmi3_absent_types! {
                fmi3GetFloat32 fmi3SetFloat32 fmi3Float32;
                fmi3GetInt8 fmi3SetInt8 fmi3Int8;
                fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8;
                fmi3GetInt16 fmi3SetInt16 fmi3Int16;
                fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16;
                fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32;
                fmi3GetInt64 fmi3SetInt64 fmi3Int64;
                fmi3GetUInt64 fmi3SetUInt64 fmi3UInt64;
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _sizes: *mut usize,
                _v: *mut fmi3Binary,
                _nv: usize,
            ) -> fmi3Status {
                unsafe { x::no_such_type(c, "fmi3GetBinary", mask::GET, vr, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _sizes: *const usize,
                _v: *const fmi3Binary,
                _nv: usize,
            ) -> fmi3Status {
                unsafe { x::no_such_type(c, "fmi3SetBinary", mask::SET, vr, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _v: *mut fmi3Clock,
            ) -> fmi3Status {
                unsafe { x::no_such_type(c, "fmi3GetClock", mask::GET, vr, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _v: *const fmi3Clock,
            ) -> fmi3Status {
                unsafe { x::no_such_type(c, "fmi3SetClock", mask::SET, vr, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                _vr: fmi3ValueReference,
                _n: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    x::unsupported(c, "fmi3GetNumberOfVariableDependencies", x::NO_PER_ELEMENT)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                _dependent: fmi3ValueReference,
                _ed: *mut usize,
                _independents: *mut fmi3ValueReference,
                _ei: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3GetVariableDependencies", x::NO_PER_ELEMENT) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { x::get_fmu_state(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
            ) -> fmi3Status {
                unsafe { x::set_fmu_state(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { x::free_fmu_state(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                s: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                unsafe { x::serialized_fmu_state_size(c, s, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
                b: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                unsafe { x::serialize_fmu_state(c, s, b, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                b: *const fmi3Byte,
                size: usize,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { x::deserialize_fmu_state(c, b, size, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                _u: *const fmi3ValueReference,
                _nu: usize,
                _k: *const fmi3ValueReference,
                _nk: usize,
                _seed: *const fmi3Float64,
                _ns: usize,
                _sens: *mut fmi3Float64,
                _nsens: usize,
            ) -> fmi3Status {
                unsafe {
                    x::unsupported(
                        c,
                        "fmi3GetDirectionalDerivative",
                        "providesDirectionalDerivatives is false",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                _u: *const fmi3ValueReference,
                _nu: usize,
                _k: *const fmi3ValueReference,
                _nk: usize,
                _seed: *const fmi3Float64,
                _ns: usize,
                _sens: *mut fmi3Float64,
                _nsens: usize,
            ) -> fmi3Status {
                unsafe {
                    x::unsupported(
                        c,
                        "fmi3GetAdjointDerivative",
                        "providesAdjointDerivatives is false",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3EnterConfigurationMode", x::NO_STRUCTURAL) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3ExitConfigurationMode", x::NO_STRUCTURAL) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3EnterEventMode", x::NO_EVENTS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3EvaluateDiscreteStates", x::NO_EVENTS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3EnterStepMode", x::NO_EVENTS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _i: *mut fmi3Float64,
                _q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3GetIntervalDecimal", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _r: *mut fmi3UInt64,
                _q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3GetIntervalFraction", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _s: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3GetShiftDecimal", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _r: *mut fmi3UInt64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3GetShiftFraction", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _i: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3SetIntervalDecimal", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *const fmi3UInt64,
                _r: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3SetIntervalFraction", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _s: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3SetShiftDecimal", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *const fmi3UInt64,
                _r: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3SetShiftFraction", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                _a: *mut fmi3Boolean,
                _b: *mut fmi3Boolean,
                _cd: *mut fmi3Boolean,
                _d: *mut fmi3Boolean,
                _e: *mut fmi3Boolean,
                _t: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3UpdateDiscreteStates", x::NO_EVENTS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _o: *const fmi3Int32,
                _v: *mut fmi3Float64,
                _nv: usize,
            ) -> fmi3Status {
                unsafe {
                    x::unsupported(
                        c,
                        "fmi3GetOutputDerivatives",
                        "maxOutputDerivativeOrder is 0",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3EnterContinuousTimeMode", x::NO_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                _no_prior: fmi3Boolean,
                _enter: *mut fmi3Boolean,
                _term: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3CompletedIntegratorStep", x::NO_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, _t: fmi3Float64) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3SetTime", x::NO_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance,
                _x: *const fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3SetContinuousStates", x::NO_ME) }
            }
            $crate::__fmi3_me_arrays! {
                fmi3GetContinuousStateDerivatives,
                fmi3GetEventIndicators,
                fmi3GetContinuousStates,
                fmi3GetNominalsOfContinuousStates,
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3GetNumberOfEventIndicators", x::NO_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3GetNumberOfContinuousStates", x::NO_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance,
                _clock: fmi3ValueReference,
                _t: fmi3Float64,
            ) -> fmi3Status {
                unsafe { x::unsupported(c, "fmi3ActivateModelPartition", x::NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                tc: fmi3Float64,
                h: fmi3Float64,
                _no_prior: fmi3Boolean,
                event: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                early: *mut fmi3Boolean,
                last: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { x::do_step(c, tc, h, event, terminate, early, last) }
            }

            // Compile-time signature check against the function types of `types.rs`.
            $crate::__fmi3_check_types! {
                fmi3GetVersion: fmi3GetVersionTYPE,
                fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
                fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
                fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
                fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
                fmi3FreeInstance: fmi3FreeInstanceTYPE,
                fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
                fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
                fmi3EnterEventMode: fmi3EnterEventModeTYPE,
                fmi3Terminate: fmi3TerminateTYPE,
                fmi3Reset: fmi3ResetTYPE,
                fmi3GetFloat32: fmi3GetFloat32TYPE,
                fmi3GetFloat64: fmi3GetFloat64TYPE,
                fmi3GetInt8: fmi3GetInt8TYPE,
                fmi3GetUInt8: fmi3GetUInt8TYPE,
                fmi3GetInt16: fmi3GetInt16TYPE,
                fmi3GetUInt16: fmi3GetUInt16TYPE,
                fmi3GetInt32: fmi3GetInt32TYPE,
                fmi3GetUInt32: fmi3GetUInt32TYPE,
                fmi3GetInt64: fmi3GetInt64TYPE,
                fmi3GetUInt64: fmi3GetUInt64TYPE,
                fmi3GetBoolean: fmi3GetBooleanTYPE,
                fmi3GetString: fmi3GetStringTYPE,
                fmi3GetBinary: fmi3GetBinaryTYPE,
                fmi3GetClock: fmi3GetClockTYPE,
                fmi3SetFloat32: fmi3SetFloat32TYPE,
                fmi3SetFloat64: fmi3SetFloat64TYPE,
                fmi3SetInt8: fmi3SetInt8TYPE,
                fmi3SetUInt8: fmi3SetUInt8TYPE,
                fmi3SetInt16: fmi3SetInt16TYPE,
                fmi3SetUInt16: fmi3SetUInt16TYPE,
                fmi3SetInt32: fmi3SetInt32TYPE,
                fmi3SetUInt32: fmi3SetUInt32TYPE,
                fmi3SetInt64: fmi3SetInt64TYPE,
                fmi3SetUInt64: fmi3SetUInt64TYPE,
                fmi3SetBoolean: fmi3SetBooleanTYPE,
                fmi3SetString: fmi3SetStringTYPE,
                fmi3SetBinary: fmi3SetBinaryTYPE,
                fmi3SetClock: fmi3SetClockTYPE,
                fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
                fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
                fmi3GetFMUState: fmi3GetFMUStateTYPE,
                fmi3SetFMUState: fmi3SetFMUStateTYPE,
                fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
                fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
                fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
                fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
                fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
                fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
                fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
                fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
                fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
                fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
                fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
                fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
                fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
                fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
                fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
                fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
                fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
                fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
                fmi3EnterStepMode: fmi3EnterStepModeTYPE,
                fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
                fmi3DoStep: fmi3DoStepTYPE,
                fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
                fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
                fmi3SetTime: fmi3SetTimeTYPE,
                fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
                fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
                fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
                fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
                fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
                fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
                fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
                fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
            }
        }
    };
}
