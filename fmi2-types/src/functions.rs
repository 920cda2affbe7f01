//! `fmi2CallbackFunctions` and the C signatures of the 34 FMI 2.0
//! Co-Simulation entry points (`fmi2FunctionTypes.h`), as Rust function
//! pointer types. The exporter checks its `extern "C"` functions against
//! them at compile time; the importer loads symbols as them.
//!
//! Statuses and `fmi2Boolean`s are `c_int` (see [`crate::Status`]).

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: an FMU instance.
pub type Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer given back to its callbacks.
pub type ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`.
pub type FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type ValueReference = c_uint;

/// `fmi2CallbackLogger`: variadic; the message is a printf format.
pub type CallbackLogger = unsafe extern "C" fn(
    env: ComponentEnvironment,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);
/// `fmi2CallbackAllocateMemory` (calloc semantics).
pub type CallbackAllocateMemory = unsafe extern "C" fn(n: usize, size: usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`.
pub type CallbackFreeMemory = unsafe extern "C" fn(p: *mut c_void);
/// `fmi2StepFinished`.
pub type StepFinished = unsafe extern "C" fn(env: ComponentEnvironment, status: c_int);

/// `fmi2CallbackFunctions`; a NULL function pointer is `None`.
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<CallbackLogger>,
    pub allocate_memory: Option<CallbackAllocateMemory>,
    pub free_memory: Option<CallbackFreeMemory>,
    pub step_finished: Option<StepFinished>,
    pub component_environment: ComponentEnvironment,
}

type Status = c_int;
type Vr = *const ValueReference;

pub type GetTypesPlatformFn = unsafe extern "C" fn() -> *const c_char;
pub type GetVersionFn = unsafe extern "C" fn() -> *const c_char;
pub type SetDebugLoggingFn = unsafe extern "C" fn(
    c: Component,
    logging_on: c_int,
    n_categories: usize,
    categories: *const *const c_char,
) -> Status;
pub type InstantiateFn = unsafe extern "C" fn(
    instance_name: *const c_char,
    fmu_type: c_int,
    fmu_guid: *const c_char,
    fmu_resource_location: *const c_char,
    functions: *const CallbackFunctions,
    visible: c_int,
    logging_on: c_int,
) -> Component;
pub type FreeInstanceFn = unsafe extern "C" fn(c: Component);
pub type SetupExperimentFn = unsafe extern "C" fn(
    c: Component,
    tolerance_defined: c_int,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: c_int,
    stop_time: f64,
) -> Status;
pub type EnterInitializationModeFn = unsafe extern "C" fn(c: Component) -> Status;
pub type ExitInitializationModeFn = unsafe extern "C" fn(c: Component) -> Status;
pub type TerminateFn = unsafe extern "C" fn(c: Component) -> Status;
pub type ResetFn = unsafe extern "C" fn(c: Component) -> Status;
pub type GetRealFn = unsafe extern "C" fn(Component, Vr, usize, *mut f64) -> Status;
pub type GetIntegerFn = unsafe extern "C" fn(Component, Vr, usize, *mut c_int) -> Status;
pub type GetBooleanFn = unsafe extern "C" fn(Component, Vr, usize, *mut c_int) -> Status;
pub type GetStringFn = unsafe extern "C" fn(Component, Vr, usize, *mut *const c_char) -> Status;
pub type SetRealFn = unsafe extern "C" fn(Component, Vr, usize, *const f64) -> Status;
pub type SetIntegerFn = unsafe extern "C" fn(Component, Vr, usize, *const c_int) -> Status;
pub type SetBooleanFn = unsafe extern "C" fn(Component, Vr, usize, *const c_int) -> Status;
pub type SetStringFn = unsafe extern "C" fn(Component, Vr, usize, *const *const c_char) -> Status;
pub type GetFmuStateFn = unsafe extern "C" fn(c: Component, state: *mut FmuState) -> Status;
pub type SetFmuStateFn = unsafe extern "C" fn(c: Component, state: FmuState) -> Status;
pub type FreeFmuStateFn = unsafe extern "C" fn(c: Component, state: *mut FmuState) -> Status;
pub type SerializedFmuStateSizeFn =
    unsafe extern "C" fn(c: Component, state: FmuState, size: *mut usize) -> Status;
pub type SerializeFmuStateFn = unsafe extern "C" fn(
    c: Component,
    state: FmuState,
    serialized: *mut c_char,
    size: usize,
) -> Status;
pub type DeSerializeFmuStateFn = unsafe extern "C" fn(
    c: Component,
    serialized: *const c_char,
    size: usize,
    state: *mut FmuState,
) -> Status;
pub type GetDirectionalDerivativeFn = unsafe extern "C" fn(
    c: Component,
    unknowns: Vr,
    n_unknowns: usize,
    knowns: Vr,
    n_knowns: usize,
    dv_known: *const f64,
    dv_unknown: *mut f64,
) -> Status;
pub type SetRealInputDerivativesFn =
    unsafe extern "C" fn(Component, Vr, usize, order: *const c_int, value: *const f64) -> Status;
pub type GetRealOutputDerivativesFn =
    unsafe extern "C" fn(Component, Vr, usize, order: *const c_int, value: *mut f64) -> Status;
pub type DoStepFn = unsafe extern "C" fn(
    c: Component,
    current_communication_point: f64,
    communication_step_size: f64,
    no_set_fmu_state_prior_to_current_point: c_int,
) -> Status;
pub type CancelStepFn = unsafe extern "C" fn(c: Component) -> Status;
pub type GetStatusFn = unsafe extern "C" fn(Component, kind: c_int, value: *mut c_int) -> Status;
pub type GetRealStatusFn = unsafe extern "C" fn(Component, kind: c_int, value: *mut f64) -> Status;
pub type GetIntegerStatusFn =
    unsafe extern "C" fn(Component, kind: c_int, value: *mut c_int) -> Status;
pub type GetBooleanStatusFn =
    unsafe extern "C" fn(Component, kind: c_int, value: *mut c_int) -> Status;
pub type GetStringStatusFn =
    unsafe extern "C" fn(Component, kind: c_int, value: *mut *const c_char) -> Status;
