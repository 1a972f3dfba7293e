//! Every raw-pointer operation of the C API lives here: turning C handles into references,
//! C arrays into slices, reading the C configuration struct, and the panic boundary. The FMU's
//! own pointer handling is in `fmi2_slave::ffi`. The rest of the crate is safe Rust.
#![allow(unsafe_code)]

use std::panic::{catch_unwind, AssertUnwindSafe};

/// Runs `f` inside a panic boundary, returning `on_panic` if it panics (for the functions
/// that do not return a status).
pub(crate) fn guard<T>(on_panic: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(on_panic)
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

/// Writes `value` through an out-pointer; false when it is NULL.
pub(crate) fn write<T>(ptr: *mut T, value: T) -> bool {
    if ptr.is_null() || !ptr.is_aligned() {
        return false;
    }
    // SAFETY: FMI out-pointers point to writable storage of the right type.
    unsafe { ptr.write(value) };
    true
}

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
