//! An `fmi3Instance`: the FMI 3 state of the instance around the FMI 2 instance of
//! `fmi2_slave` that holds the model (an `fmi2Component` made by
//! [`fmi2_slave::ffi::into_component`], never handed to a master). Every call checks the FMI 3
//! state table, then drives the FMI 2 instance (its methods directly, or an fmi2* body on
//! the component), whose state follows:
//!
//! | FMI 3 state                        | FMI 2 instance's state |
//! |------------------------------------|------------------------|
//! | Instantiated, ConfigurationMode    | instantiated           |
//! | InitializationMode                 | initializationMode     |
//! | EventMode, StepMode, Reconfiguration | stepComplete         |
//! | Terminated                         | terminated             |
#![allow(unsafe_code)]

use crate::state::{allowed, allowed_outside_configuration, Call, Fmi3State};
use crate::{Fmi3Model, Fmi3Table, Type};
use fmi2_slave::binding::fmi2Component;
use fmi2_slave::state::Call as Fmi2Call;
use fmi2_slave::{ffi, Instance, Status, VariableTable};
use std::ffi::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::NonNull;

/// What an `fmi3Instance` points to.
pub struct Handle<M: Fmi3Model> {
    magic: u64,
    /// The FMI 3 state, changed only by [`Handle::set_state`].
    state: Fmi3State,
    /// `eventModeUsed` of fmi3InstantiateCoSimulation.
    pub event_mode_used: bool,
    /// The FMI 2 component of the model's instance (owned: freed with the handle), used
    /// only through [`Handle::fmi2`].
    inner: NonNull<c_void>,
    /// The instance inside `inner`, found (with the component's checks) when the handle is
    /// made and again after every use of `inner`, so that a call on the instance does not
    /// look for it again: the component is on the heap and lives as long as the handle.
    instance: NonNull<Instance<M>>,
    /// Whether every value reference that the FMI 2 instance's fast path of fmi2SetReal may
    /// store ([`Instance::fast_real_input_vrs`]) is [`Fmi3Table::is_direct`] for Float64:
    /// then an FMI 3 value reference that is not (an array, `time`) is declined by that fast
    /// path itself, with nothing changed, and fmi3SetFloat64's fast path need not test
    /// [`Fmi3Table::is_direct`] at all. Where it does not hold, [`Handle::set_state`] keeps
    /// that fast path closed: every fmi3SetFloat64 takes the full path. Found once, when
    /// the handle is made (the table and the instance's access table never change).
    pub inputs_direct: bool,
    /// Scratch space for the FMI 2 value references of an array access.
    pub vrs: Vec<u32>,
    /// Scratch space for converted values (booleans, enumerations).
    pub ints: Vec<i32>,
    _model: std::marker::PhantomData<M>,
}

impl<M: Fmi3Model> Handle<M> {
    /// Marks a live FMI 3 instance of this model: a hash of "fmi3:" and its model
    /// identifier, so an FMI 2 component of the same model is not taken for one.
    const MAGIC: u64 = {
        let id = <M::Table as VariableTable>::MODEL_IDENTIFIER.as_bytes();
        let mut h = fmi2_slave::serialize::fnv1a(b"fmi3:");
        let mut i = 0;
        while i < id.len() {
            h = (h ^ id[i] as u64).wrapping_mul(0x0000_0100_0000_01b3);
            i += 1;
        }
        h
    };

    /// The FMI 3 state.
    #[inline(always)]
    pub fn state(&self) -> Fmi3State {
        self.state
    }

    /// Changes the FMI 3 state to `state`, and with it which calls the FMI 2 instance's fast
    /// paths may take ([`Instance::limit_fast_paths`]): those whose FMI 3 call is legal in
    /// `state` outside the configuration modes ([`allowed_outside_configuration`]), and
    /// fmi3SetFloat64's only where [`Handle::inputs_direct`] holds. So the
    /// bit of the FMI 2 instance that its fast path tests (legal in the FMI 2 state,
    /// `logCalls` off) also covers the FMI 3 state, and the FMI 3 fast paths
    /// ([`try_with_handle`]) test that bit alone.
    pub fn set_state(&mut self, state: Fmi3State) {
        self.state = state;
        let inputs_direct = self.inputs_direct;
        self.instance()
            .limit_fast_paths(|call| match fast_call_of_fmi2(call) {
                // fmi3SetFloat64's fast path hands any scalar access to the FMI 2 fast path,
                // which must then decline every value reference that is not direct.
                Some(Call::SetValues) => {
                    inputs_direct && allowed_outside_configuration(Call::SetValues, state)
                }
                Some(call) => allowed_outside_configuration(call, state),
                None => false,
            });
    }

    /// Runs `f`, an fmi2* export body, on the FMI 2 component that holds the instance.
    pub fn fmi2<R>(&mut self, f: impl FnOnce(fmi2Component) -> R) -> R {
        let result = f(self.inner.as_ptr());
        // `f` made its own reference to the instance from the component pointer: the
        // instance pointer is derived anew, so that it stays the one derived last.
        self.instance = find_instance(self.inner);
        result
    }

    /// The FMI 2 instance behind this handle.
    #[inline(always)]
    pub fn instance(&mut self) -> &mut Instance<M> {
        // SAFETY: `instance` points to the instance in the component `inner`, which this
        // handle owns and frees only with itself (`free_instance`), and was derived from
        // `inner` after its last use (`fmi2`, `with_handle`); `&mut self` makes this the
        // only reference to the instance.
        unsafe { self.instance.as_mut() }
    }

    /// The FMI 2 instance, for `work` that a body does on it directly (an [`Instance`]
    /// method, which checks and advances the instance's own FMI 2 state as its fmi2*
    /// export would). With the test-only feature `fault-injection`, `work` is a trip point
    /// (`"Instance::get"`, `"Instance::set"`, `"Instance::do_step"`): arming it makes this
    /// panic, as a panic in the model's work would, inside the body's panic boundary.
    #[inline(always)]
    pub fn instance_for(&mut self, work: &'static str) -> &mut Instance<M> {
        #[cfg(feature = "fault-injection")]
        fmi2_slave::fault::trip(work);
        #[cfg(not(feature = "fault-injection"))]
        let _ = work;
        self.instance()
    }

    /// Logs `message` as an error of `call` and returns fmi3Error's status.
    pub fn refuse(&mut self, call: &str, message: std::fmt::Arguments<'_>) -> Status {
        self.instance().log_error(format_args!("{call}: {message}"));
        Status::Error
    }
}

/// Moves a new handle around `instance` to the heap and returns it as an `fmi3Instance`.
pub fn into_instance<M: Fmi3Model>(
    mut instance: Instance<M>,
    event_mode_used: bool,
) -> *mut c_void {
    // The FMI 2 fast path of a Real read declines every value reference that is not a
    // direct Float64 here (an array's, `time`): fmi3GetFloat64's fast path need not test it.
    instance.keep_fast_real_reads(|vr| <M::Fmi3Table as Fmi3Table>::is_direct(vr, Type::Float64));
    let inputs_direct = instance
        .fast_real_input_vrs()
        .all(|vr| <M::Fmi3Table as Fmi3Table>::is_direct(vr, Type::Float64));
    let inner = NonNull::new(ffi::into_component(instance)).expect("a box is never NULL");
    let mut handle = Box::new(Handle::<M> {
        magic: Handle::<M>::MAGIC,
        state: Fmi3State::Instantiated,
        event_mode_used,
        inner,
        instance: find_instance(inner),
        inputs_direct,
        vrs: Vec::new(),
        ints: Vec::new(),
        _model: std::marker::PhantomData,
    });
    handle.set_state(Fmi3State::Instantiated);
    Box::into_raw(handle).cast()
}

/// The FMI 3 call with a fast path ([`try_with_handle`]) that reaches the FMI 2 instance's
/// fast path of `call` (fmi2GetReal, fmi2SetReal, fmi2DoStep); `None` for any other.
#[inline(always)]
const fn fast_call_of_fmi2(call: Fmi2Call) -> Option<Call> {
    match call {
        Fmi2Call::GetReal => Some(Call::GetValues),
        Fmi2Call::SetReal => Some(Call::SetValues),
        Fmi2Call::DoStep => Some(Call::DoStep),
        _ => None,
    }
}

/// The FMI 2 call whose fast path the fast path of `call` reaches (the inverse of
/// [`fast_call_of_fmi2`]); `None` for a call without a fast path.
#[inline(always)]
const fn fmi2_fast_call(call: Call) -> Option<Fmi2Call> {
    match call {
        Call::GetValues => Some(Fmi2Call::GetReal),
        Call::SetValues => Some(Fmi2Call::SetReal),
        Call::DoStep => Some(Fmi2Call::DoStep),
        _ => None,
    }
}

/// The instance in the component `inner`, checked as an fmi2* export checks it.
fn find_instance<M: Fmi3Model>(inner: NonNull<c_void>) -> NonNull<Instance<M>> {
    let instance = ffi::instance_mut::<M>(inner.as_ptr());
    NonNull::from(instance.expect("the inner instance lives as long as the handle"))
}

/// The handle behind `instance`, or `None` for NULL or a pointer that is not a live FMI 3
/// instance of this model.
pub fn handle_mut<'a, M: Fmi3Model>(instance: *mut c_void) -> Option<&'a mut Handle<M>> {
    let ptr = instance.cast::<Handle<M>>();
    // Not NULL and aligned, in one test.
    if !fmi2_slave::boundary::usable(ptr) {
        return None;
    }
    // SAFETY: just tested.
    unsafe { usable_handle_mut(ptr) }
}

/// [`handle_mut`] of a pointer known non-NULL and aligned: the handle if its marker is ours.
///
/// # Safety
///
/// `ptr` is non-NULL and aligned.
#[inline(always)]
unsafe fn usable_handle_mut<'a, M: Fmi3Model>(ptr: *mut Handle<M>) -> Option<&'a mut Handle<M>> {
    debug_assert!(fmi2_slave::boundary::usable(ptr));
    // SAFETY: non-NULL and aligned (the caller's contract); a non-NULL instance pointer is
    // one we handed out (FMI forbids anything else), and the magic guards against most
    // stale or foreign pointers.
    let handle = unsafe { &mut *ptr };
    (handle.magic == Handle::<M>::MAGIC).then_some(handle)
}

/// Frees a handle made by [`into_instance`], its FMI 2 instance and the FMU states it owns.
pub fn free_instance<M: Fmi3Model>(instance: *mut c_void) {
    let Some(handle) = handle_mut::<M>(instance) else {
        return;
    };
    ffi::free_component::<M>(handle.inner.as_ptr());
    handle.magic = 0;
    // SAFETY: `instance` came from `Box::into_raw` in `into_instance` (checked by the magic).
    drop(unsafe { Box::from_raw(instance.cast::<Handle<M>>()) });
}

/// Whether `call` is made by calls of the FMI 2 instance, which log it in `logCalls`
/// themselves (under its FMI 3 name); the others are logged by [`with_handle`].
fn reaches_the_fmi2_instance(call: Option<Call>) -> bool {
    !matches!(
        call,
        None | Some(
            Call::EnterConfigurationMode
                | Call::ExitConfigurationMode
                | Call::EnterEventMode
                | Call::UpdateDiscreteStates
                | Call::EnterStepMode
        )
    )
}

/// Runs `f` on the handle behind `instance` inside the panic boundary, after checking
/// `call` (if any) against the FMI 3 state table: NULL or a foreign pointer gives fmi3Error,
/// an illegal call fmi3Error with a message, a panic fmi3Fatal (and the fatal state). A
/// fatal status of the FMI 2 instance makes the FMI 3 state fatal too.
#[inline(always)]
pub fn with_handle<M: Fmi3Model>(
    instance: *mut c_void,
    function: &str,
    call: Option<Call>,
    f: impl FnOnce(&mut Handle<M>) -> Status,
) -> fmi::fmi3::binding::fmi3Status {
    let Some(handle) = handle_mut::<M>(instance) else {
        return Status::Error.to_fmi3();
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        #[cfg(feature = "fault-injection")]
        fmi2_slave::fault::trip(function);
        if !reaches_the_fmi2_instance(call) {
            handle.instance().log_other_call(function);
        }
        if let Some(call) = call {
            if !allowed(call, handle.state) {
                let state = handle.state.name();
                return handle.refuse(
                    function,
                    format_args!("illegal call sequence: not allowed in state {state}"),
                );
            }
        }
        f(handle)
    }));
    let status = match result {
        Ok(status) => status,
        Err(_) => return panicked::<M>(instance, function),
    };
    if status == Status::Fatal {
        if let Some(handle) = handle_mut::<M>(instance) {
            handle.set_state(Fmi3State::Fatal);
        }
    }
    status.to_fmi3()
}

/// The fast path of a call that reaches the FMI 2 instance (fmi3GetFloat64, fmi3SetFloat64,
/// fmi3DoStep), inside the same panic boundary as [`with_handle`]: `f` runs on the handle
/// behind `instance` once `call` is found legal in its FMI 3 state, that state not a
/// configuration mode (see [`allowed_outside_configuration`]), and returns `None` when
/// the call must take its full path (through `with_handle`), which then does everything
/// again, so `f` must have changed nothing then; `None` also for NULL, a foreign pointer, an
/// illegal call or a configuration mode, for the full path to refuse. A panic gives
/// fmi3Fatal and the fatal state, as in `with_handle`, and so does a fatal status of the
/// FMI 2 instance.
///
/// The one state test is the FMI 2 instance's bit of the call's FMI 2 fast path
/// ([`Instance::fast_path_open_for`]), which [`Handle::set_state`] makes cover the FMI 3
/// state: open only where the FMI 3 call is legal outside the configuration modes, the FMI 2
/// call legal in the FMI 2 state and `logCalls` off (a test,
/// `the_fmi2_bits_cover_the_fmi3_state`, checks this in every state).
///
/// Such a call is logged in `logCalls` by the FMI 2 instance, so nothing is logged here.
/// With `f` inlined, the boundary costs nothing on the way through; the full path is called
/// after it, outside it.
#[inline(always)]
pub fn try_with_handle<M: Fmi3Model>(
    instance: *mut c_void,
    function: &str,
    call: Call,
    f: impl FnOnce(&mut Handle<M>) -> Option<Status>,
) -> Option<fmi::fmi3::binding::fmi3Status> {
    let ptr = instance.cast::<Handle<M>>();
    if !fmi2_slave::boundary::usable(ptr) {
        return None;
    }
    // SAFETY: non-NULL and aligned, just tested.
    unsafe { try_with_usable_handle(ptr.cast(), function, call, f) }
}

/// [`try_with_handle`] of an `instance` that the caller has found non-NULL and aligned for a
/// handle, in one test with its own pointer arguments (fmi3DoStep's out-arguments): the
/// handle's marker, then as `try_with_handle`.
///
/// # Safety
///
/// `instance` is non-NULL and aligned for a `Handle<M>`.
#[inline(always)]
pub unsafe fn try_with_usable_handle<M: Fmi3Model>(
    instance: *mut c_void,
    function: &str,
    call: Call,
    f: impl FnOnce(&mut Handle<M>) -> Option<Status>,
) -> Option<fmi::fmi3::binding::fmi3Status> {
    if !reaches_the_fmi2_instance(Some(call)) {
        // A call logged by `with_handle` itself: no fast path (decided at compile time).
        return None;
    }
    // SAFETY: non-NULL and aligned, the caller's contract.
    let handle = unsafe { usable_handle_mut::<M>(instance.cast()) }?;
    try_on_handle(handle, instance, function, call, f)
}

/// [`try_with_handle`] of a call with two arrays of `n` elements, `a` and `b` (writable; a
/// setter's values are only read): the pointers of the instance and of both arrays are
/// tested together ([`fmi2_slave::boundary::slices_mut_with`]), then the handle's marker;
/// `f` gets the arrays as slices. `None` also when any pointer is NULL or misaligned, for
/// the full path to decide.
#[inline(always)]
pub fn try_with_handle_and_slices<M: Fmi3Model, A, B>(
    instance: *mut c_void,
    a: *const A,
    b: *mut B,
    n: usize,
    function: &str,
    call: Call,
    f: impl FnOnce(&mut Handle<M>, &[A], &mut [B]) -> Option<Status>,
) -> Option<fmi::fmi3::binding::fmi3Status> {
    if !reaches_the_fmi2_instance(Some(call)) {
        // As in `try_with_handle`.
        return None;
    }
    let ptr = instance.cast::<Handle<M>>();
    let (a, b) = fmi2_slave::boundary::slices_mut_with(ptr, a, b, n)?;
    // SAFETY: `ptr` is non-NULL and aligned (tested with the arrays); a non-NULL instance
    // pointer is one we handed out (FMI forbids anything else), and the magic guards against
    // most stale or foreign pointers, as in `handle_mut`.
    let handle = unsafe { &mut *ptr };
    if handle.magic != Handle::<M>::MAGIC {
        return None;
    }
    try_on_handle(handle, instance, function, call, |h| f(h, a, b))
}

/// The body of [`try_with_handle`] once the handle behind `instance` is found.
#[inline(always)]
fn try_on_handle<M: Fmi3Model>(
    handle: &mut Handle<M>,
    instance: *mut c_void,
    function: &str,
    call: Call,
    f: impl FnOnce(&mut Handle<M>) -> Option<Status>,
) -> Option<fmi::fmi3::binding::fmi3Status> {
    // The FMI 2 instance's bit of the call covers the FMI 3 state too (see
    // `Handle::set_state`): legal there outside the configuration modes. The FMI 2 fast path
    // that `f` reaches tests the same bit, a load the compiler merges with this one.
    let fmi2_call = fmi2_fast_call(call)?;
    if !handle.instance().fast_path_open_for(fmi2_call) {
        return None;
    }
    debug_assert!(allowed_outside_configuration(call, handle.state));
    let result = catch_unwind(AssertUnwindSafe(|| {
        #[cfg(feature = "fault-injection")]
        fmi2_slave::fault::trip(function);
        f(&mut *handle)
    }));
    match result {
        Ok(Some(Status::Fatal)) => {
            handle.set_state(Fmi3State::Fatal);
            Some(Status::Fatal.to_fmi3())
        }
        Ok(Some(status)) => Some(status.to_fmi3()),
        Ok(None) => None,
        Err(payload) => {
            // The payload freed first: then nothing of the call lives through `panicked`
            // but `instance`, and the fast path keeps no more registers for this landing
            // pad than for the call itself.
            drop(payload);
            Some(panicked::<M>(instance, function))
        }
    }
}

/// After a panic in a call of `function` on `instance`: the FMI 2 instance, if the handle is
/// still recognisable, and the FMI 3 state are made fatal; fmi3Fatal.
#[cold]
#[inline(never)]
fn panicked<M: Fmi3Model>(instance: *mut c_void, function: &str) -> fmi::fmi3::binding::fmi3Status {
    if let Some(handle) = handle_mut::<M>(instance) {
        // The panic may have left the body inside `Handle::fmi2`.
        handle.instance = find_instance(handle.inner);
        handle.instance().set_fatal(function);
        handle.set_state(Fmi3State::Fatal);
    }
    Status::Fatal.to_fmi3()
}
