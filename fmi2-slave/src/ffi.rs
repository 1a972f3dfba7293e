//! Every raw-pointer operation of the crate lives here: turning C handles into references,
//! C arrays into slices, C strings into `&str`, calling the master's logger, and the panic
//! boundary. The rest of the crate is safe Rust.
#![allow(unsafe_code)]

use crate::instance::{Instance, Snapshot};
use crate::{Model, Status};
use fmi::fmi2::binding as fmi2;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The master's logger function and its environment pointer.
#[derive(Debug, Clone, Copy)]
pub struct LoggerCallback {
    function: fmi2::fmi2CallbackLogger,
    environment: fmi2::fmi2ComponentEnvironment,
}

impl LoggerCallback {
    /// A logger that drops every message (for tests of the safe layer).
    pub fn none() -> Self {
        LoggerCallback {
            function: None,
            environment: std::ptr::null_mut(),
        }
    }

    /// Calls the master's logger. The message is passed as the argument of a `"%s"` format,
    /// so a `%` in it is printed as it is.
    pub fn call(&self, instance: &CStr, status: Status, category: &CStr, message: &CStr) {
        if let Some(f) = self.function {
            // SAFETY: the master gave us this function and environment in fmi2Instantiate;
            // every string is a valid NUL-terminated C string that outlives the call.
            unsafe {
                f(
                    self.environment,
                    instance.as_ptr(),
                    status.to_fmi2(),
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    }
}

/// Marks a live instance; checked before a component pointer is used, so a stale or foreign
/// pointer is usually caught (a NULL one always is).
const MAGIC: u64 = 0x5046_435f_464d_5532; // "PFC_FMU2"

/// What an `fmi2Component` points to.
struct Component<M: Model> {
    magic: u64,
    instance: Instance<M>,
}

/// Moves `instance` to the heap and returns it as an `fmi2Component`.
pub(crate) fn into_component<M: Model>(instance: Instance<M>) -> fmi2::fmi2Component {
    Box::into_raw(Box::new(Component {
        magic: MAGIC,
        instance,
    }))
    .cast()
}

/// Frees a component made by [`into_component`] and every FMU state it still owns.
pub(crate) fn free_component<M: Model>(c: fmi2::fmi2Component) {
    let Some(component) = component_mut::<M>(c) else {
        return;
    };
    for address in component.instance.take_snapshots() {
        // SAFETY: registered addresses come from `Box::into_raw` in `into_snapshot` and are
        // removed from the registry when freed, so each is freed exactly once.
        drop(unsafe { Box::from_raw(address as *mut Snapshot<M>) });
    }
    component.magic = 0;
    // SAFETY: `c` came from `Box::into_raw` in `into_component` (checked by the magic).
    drop(unsafe { Box::from_raw(c.cast::<Component<M>>()) });
}

fn component_mut<'a, M: Model>(c: fmi2::fmi2Component) -> Option<&'a mut Component<M>> {
    let ptr = c.cast::<Component<M>>();
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: a non-NULL component pointer is one we handed out (FMI forbids anything
    // else); the magic guards against most stale pointers.
    let component = unsafe { &mut *ptr };
    (component.magic == MAGIC).then_some(component)
}

/// The instance behind `c`, or `None` for NULL or a pointer that is not a live instance.
pub(crate) fn instance_mut<'a, M: Model>(c: fmi2::fmi2Component) -> Option<&'a mut Instance<M>> {
    component_mut(c).map(|comp| &mut comp.instance)
}

/// Runs `f` on the instance behind `c` inside the panic boundary: NULL gives fmi2Error, a
/// panic gives fmi2Fatal and leaves the instance in the fatal state.
#[inline]
pub(crate) fn with_instance<M: Model>(
    c: fmi2::fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2::fmi2Status {
    let Some(instance) = instance_mut::<M>(c) else {
        return Status::Error.to_fmi2();
    };
    match catch_unwind(AssertUnwindSafe(|| {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip(function);
        f(instance)
    })) {
        Ok(status) => status.to_fmi2(),
        Err(_) => {
            if let Some(instance) = instance_mut::<M>(c) {
                instance.set_fatal(function);
            }
            Status::Fatal.to_fmi2()
        }
    }
}

/// Runs `f` inside a panic boundary, returning `on_panic` if it panics (for the functions
/// that do not return a status).
pub(crate) fn guard<T>(on_panic: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(on_panic)
}

/// A C array of `n` elements as a slice; `None` when `ptr` is NULL and `n > 0`.
pub(crate) fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: FMI requires `ptr` to point to `n` elements; NULL was excluded above.
    Some(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A writable C array of `n` elements as a slice; `None` when `ptr` is NULL and `n > 0`.
pub(crate) fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: FMI requires `ptr` to point to `n` writable elements; NULL was excluded.
    Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A C string as UTF-8; `None` for NULL or invalid UTF-8.
pub(crate) fn c_str<'a>(ptr: *const std::ffi::c_char) -> Option<&'a str> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: FMI strings are NUL-terminated and live for the duration of the call.
    unsafe { CStr::from_ptr(ptr) }.to_str().ok()
}

/// The logger in a callback-functions struct; `None` when the struct or its logger is NULL.
pub(crate) fn logger_from(functions: *const fmi2::fmi2CallbackFunctions) -> Option<LoggerCallback> {
    if functions.is_null() {
        return None;
    }
    // SAFETY: a non-NULL pointer to the master's callback struct, read once here.
    let f = unsafe { &*functions };
    f.logger.map(|_| LoggerCallback {
        function: f.logger,
        environment: f.componentEnvironment,
    })
}

/// Moves a snapshot to the heap, registers it with `instance` and returns it as an
/// `fmi2FMUstate`.
pub(crate) fn into_snapshot<M: Model>(
    instance: &mut Instance<M>,
    snapshot: Snapshot<M>,
) -> fmi2::fmi2FMUstate {
    let ptr = Box::into_raw(Box::new(snapshot));
    instance.register_snapshot(ptr as usize);
    ptr.cast()
}

/// The snapshot behind `state`, only if `instance` handed it out and has not freed it.
pub(crate) fn snapshot_mut<'a, M: Model>(
    instance: &Instance<M>,
    state: fmi2::fmi2FMUstate,
) -> Option<&'a mut Snapshot<M>> {
    let address = state as usize;
    if state.is_null() || !instance.owns_snapshot(address) {
        return None;
    }
    // SAFETY: registered addresses point to live boxed snapshots of this instance.
    Some(unsafe { &mut *(state.cast::<Snapshot<M>>()) })
}

/// Frees a snapshot of `instance`; false if it is not one of its live snapshots.
pub(crate) fn free_snapshot<M: Model>(
    instance: &mut Instance<M>,
    state: fmi2::fmi2FMUstate,
) -> bool {
    if state.is_null() || !instance.unregister_snapshot(state as usize) {
        return false;
    }
    // SAFETY: the address was registered, so it came from `into_snapshot`; it was just
    // removed from the registry, so it is freed once.
    drop(unsafe { Box::from_raw(state.cast::<Snapshot<M>>()) });
    true
}

/// Writes `value` through an out-pointer; false when it is NULL.
pub(crate) fn write<T>(ptr: *mut T, value: T) -> bool {
    if ptr.is_null() || !ptr.is_aligned() {
        return false;
    }
    // SAFETY: FMI out-pointers point to writable storage of the right type.
    unsafe { ptr.write(value) };
    true
}
