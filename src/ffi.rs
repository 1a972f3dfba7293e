//! Every raw-pointer operation of the crate lives here: turning C handles into references,
//! C arrays into slices, C strings into `&str`, calling the master's logger, and the panic
//! boundary. The rest of the crate is safe Rust.
#![allow(unsafe_code)]

use crate::fmi2::instance::{Instance, Snapshot};
use crate::fmi2::Status;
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
struct Component {
    magic: u64,
    instance: Instance,
}

/// Moves `instance` to the heap and returns it as an `fmi2Component`.
pub(crate) fn into_component(instance: Instance) -> fmi2::fmi2Component {
    Box::into_raw(Box::new(Component {
        magic: MAGIC,
        instance,
    }))
    .cast()
}

/// Frees a component made by [`into_component`] and every FMU state it still owns.
pub(crate) fn free_component(c: fmi2::fmi2Component) {
    let Some(component) = component_mut(c) else {
        return;
    };
    for address in component.instance.take_snapshots() {
        // SAFETY: registered addresses come from `Box::into_raw` in `into_snapshot` and are
        // removed from the registry when freed, so each is freed exactly once.
        drop(unsafe { Box::from_raw(address as *mut Snapshot) });
    }
    component.magic = 0;
    // SAFETY: `c` came from `Box::into_raw` in `into_component` (checked by the magic).
    drop(unsafe { Box::from_raw(c.cast::<Component>()) });
}

fn component_mut<'a>(c: fmi2::fmi2Component) -> Option<&'a mut Component> {
    let ptr = c.cast::<Component>();
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: a non-NULL component pointer is one we handed out (FMI forbids anything
    // else); the magic guards against most stale pointers.
    let component = unsafe { &mut *ptr };
    (component.magic == MAGIC).then_some(component)
}

/// The instance behind `c`, or `None` for NULL or a pointer that is not a live instance.
pub(crate) fn instance_mut<'a>(c: fmi2::fmi2Component) -> Option<&'a mut Instance> {
    component_mut(c).map(|comp| &mut comp.instance)
}

/// Runs `f` on the instance behind `c` inside the panic boundary: NULL gives fmi2Error, a
/// panic gives fmi2Fatal and leaves the instance in the fatal state.
#[inline]
pub(crate) fn with_instance(
    c: fmi2::fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> fmi2::fmi2Status {
    let Some(instance) = instance_mut(c) else {
        return Status::Error.to_fmi2();
    };
    match catch_unwind(AssertUnwindSafe(|| f(instance))) {
        Ok(status) => status.to_fmi2(),
        Err(_) => {
            if let Some(instance) = instance_mut(c) {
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
pub(crate) fn into_snapshot(instance: &mut Instance, snapshot: Snapshot) -> fmi2::fmi2FMUstate {
    let ptr = Box::into_raw(Box::new(snapshot));
    instance.register_snapshot(ptr as usize);
    ptr.cast()
}

/// The snapshot behind `state`, only if `instance` handed it out and has not freed it.
pub(crate) fn snapshot_mut<'a>(
    instance: &Instance,
    state: fmi2::fmi2FMUstate,
) -> Option<&'a mut Snapshot> {
    let address = state as usize;
    if state.is_null() || !instance.owns_snapshot(address) {
        return None;
    }
    // SAFETY: registered addresses point to live boxed snapshots of this instance.
    Some(unsafe { &mut *(state.cast::<Snapshot>()) })
}

/// Frees a snapshot of `instance`; false if it is not one of its live snapshots.
pub(crate) fn free_snapshot(instance: &mut Instance, state: fmi2::fmi2FMUstate) -> bool {
    if state.is_null() || !instance.unregister_snapshot(state as usize) {
        return false;
    }
    // SAFETY: the address was registered, so it came from `into_snapshot`; it was just
    // removed from the registry, so it is freed once.
    drop(unsafe { Box::from_raw(state.cast::<Snapshot>()) });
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

// ---- C API (`crate::capi`) ----------------------------------------------------------------

/// A heap object handed to C as an opaque pointer by [`into_handle`]. The marker lets
/// [`handle_mut`] refuse most pointers that are not live handles (NULL always).
pub(crate) trait Handle {
    /// True while the object has not been freed.
    fn is_live(&self) -> bool;
    /// Clears the marker just before the object is freed.
    fn retire(&mut self);
}

/// Moves `value` to the heap and returns it as an owning pointer for C; [`free_handle`]
/// takes it back.
pub(crate) fn into_handle<T: Handle>(value: T) -> *mut T {
    Box::into_raw(Box::new(value))
}

/// The live handle behind `ptr`; `None` for NULL, a misaligned pointer or a dead marker.
pub(crate) fn handle_mut<'a, T: Handle>(ptr: *mut T) -> Option<&'a mut T> {
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: the C API requires a pointer returned by `into_handle` and not yet freed;
    // the marker guards against most stale or foreign pointers.
    let handle = unsafe { &mut *ptr };
    handle.is_live().then_some(handle)
}

/// Read-only [`handle_mut`], for `const` handle arguments.
pub(crate) fn handle_ref<'a, T: Handle>(ptr: *const T) -> Option<&'a T> {
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: as in `handle_mut`; only shared access is taken.
    let handle = unsafe { &*ptr };
    handle.is_live().then_some(handle)
}

/// Frees a handle made by [`into_handle`]; false (and nothing done) for NULL or a pointer
/// that is not a live handle.
pub(crate) fn free_handle<T: Handle>(ptr: *mut T) -> bool {
    let Some(handle) = handle_mut(ptr) else {
        return false;
    };
    handle.retire();
    // SAFETY: `ptr` came from `Box::into_raw` in `into_handle` (checked by the marker,
    // which is cleared now, so a second free of the same pointer is usually refused).
    drop(unsafe { Box::from_raw(ptr) });
    true
}

/// Why [`read_config`] refused a configuration pointer.
pub(crate) enum ConfigReadError {
    /// The pointer is NULL (or misaligned).
    Null,
    /// `observer` holds this value, which is no `PfcObserverKind`.
    Observer(std::ffi::c_int),
    /// `offset_free` holds this byte, which is neither 0 nor 1.
    OffsetFree(u8),
}

/// Copies a `PfcConfig` out of C memory. C may store any `int` in the `observer` enum field
/// and any byte in the `bool` field (through `memset` or a cast) while a Rust enum or `bool`
/// may only hold its declared values, so those fields are read as integers and checked
/// before the struct is read as a Rust value.
pub(crate) fn read_config(
    ptr: *const crate::capi::PfcConfig,
) -> Result<crate::capi::PfcConfig, ConfigReadError> {
    use crate::capi::PfcObserverKind;
    const _: () =
        assert!(std::mem::size_of::<PfcObserverKind>() == std::mem::size_of::<std::ffi::c_int>());
    if ptr.is_null() || !ptr.is_aligned() {
        return Err(ConfigReadError::Null);
    }
    // SAFETY: `ptr` points to a readable `PfcConfig` (the C API's contract); the field is
    // read through a raw pointer as the C `int` it is in C, without making a reference.
    let observer = unsafe {
        std::ptr::addr_of!((*ptr).observer)
            .cast::<std::ffi::c_int>()
            .read()
    };
    let known = [
        PfcObserverKind::PfcObserverFullOrder,
        PfcObserverKind::PfcObserverReducedOrder,
    ];
    if !known.iter().any(|&k| k as std::ffi::c_int == observer) {
        return Err(ConfigReadError::Observer(observer));
    }
    // SAFETY: as above; a `bool` is one byte.
    let offset_free = unsafe { std::ptr::addr_of!((*ptr).offset_free).cast::<u8>().read() };
    if offset_free > 1 {
        return Err(ConfigReadError::OffsetFree(offset_free));
    }
    // SAFETY: as above, and every field now holds a valid value of its Rust type.
    Ok(unsafe { ptr.read() })
}
