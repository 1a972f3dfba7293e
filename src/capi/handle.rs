//! The controller handle: a boxed controller with a live marker and the poison flag, the
//! conversions between it and the C pointer, and `with_controller`, the one way an export
//! reaches the controller.
#![allow(unsafe_code)]

use super::types::PfcStatus;

/// The opaque controller handle. Created by `pfc_controller_new`, owned by the caller,
/// released by `pfc_controller_free`.
pub struct PfcController {
    magic: u64,
    controller: pfc_core::PfcController,
    poisoned: bool,
}

/// Marks a live controller ("PFC_CAPI").
const MAGIC: u64 = 0x5046_435f_4341_5049;

/// Moves `controller` to the heap and returns it as an owning pointer for C;
/// `free_handle` takes it back.
pub(crate) fn into_handle(controller: pfc_core::PfcController) -> *mut PfcController {
    Box::into_raw(Box::new(PfcController {
        magic: MAGIC,
        controller,
        poisoned: false,
    }))
}

/// The live handle behind `ptr`; `None` for NULL, a misaligned pointer or a dead marker.
fn handle_mut<'a>(ptr: *mut PfcController) -> Option<&'a mut PfcController> {
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: the C API requires a pointer returned by `into_handle` and not yet freed,
    // used by one thread at a time; the marker guards against most stale or foreign
    // pointers.
    let handle = unsafe { &mut *ptr };
    (handle.magic == MAGIC).then_some(handle)
}

/// Frees a handle made by `into_handle`; false (and nothing done) for NULL or a pointer
/// that is not a live handle.
pub(crate) fn free_handle(ptr: *mut PfcController) -> bool {
    let Some(handle) = handle_mut(ptr) else {
        return false;
    };
    handle.magic = 0;
    // SAFETY: `ptr` came from `Box::into_raw` in `into_handle` (checked by the marker,
    // which is cleared now, so a second free of the same pointer is usually refused).
    drop(unsafe { Box::from_raw(ptr) });
    true
}

/// Sets the poison flag if it is dropped while a panic unwinds through `with_controller`.
struct PoisonOnUnwind<'a>(&'a mut bool);

impl Drop for PoisonOnUnwind<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            *self.0 = true;
        }
    }
}

/// Runs `f` on the live controller behind `c`. NULL, a dead handle and an unusable
/// (poisoned) controller are refused; a panic in `f` poisons the controller on its way to
/// the export's panic boundary. The read-only exports take a `const` pointer in C and only
/// read the controller in `f`.
pub(crate) fn with_controller(
    c: *mut PfcController,
    f: impl FnOnce(&mut pfc_core::PfcController) -> PfcStatus,
) -> PfcStatus {
    if c.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    let Some(handle) = handle_mut(c) else {
        return PfcStatus::PfcErrorInvalidHandle;
    };
    if handle.poisoned {
        return PfcStatus::PfcErrorPanic;
    }
    let _poison = PoisonOnUnwind(&mut handle.poisoned);
    f(&mut handle.controller)
}
