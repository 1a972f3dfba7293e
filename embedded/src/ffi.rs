//! Every raw-pointer operation of the microcontroller C API: out-pointers, C arrays, the
//! controller storage and reading the C configuration struct. The rest of the crate is safe
//! Rust.

use crate::{PfcConfig, PfcController};
use core::mem::{align_of, size_of};
use pfc_capi_common::DesignError;

/// Writes `value` through an out-pointer; false (nothing written) when it is NULL or
/// misaligned.
pub(crate) fn write<T>(ptr: *mut T, value: T) -> bool {
    if ptr.is_null() || !ptr.is_aligned() {
        return false;
    }
    // SAFETY: the C API requires out-pointers to point to writable storage of the type.
    unsafe { ptr.write(value) };
    true
}

/// A writable C array of `N` elements; `None` when `ptr` is NULL or misaligned.
pub(crate) fn array_mut<'a, T, const N: usize>(ptr: *mut T) -> Option<&'a mut [T; N]> {
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: the C API requires `ptr` to point to `N` writable elements.
    Some(unsafe { &mut *ptr.cast::<[T; N]>() })
}

/// The live controller behind `ptr`; `None` for NULL, a misaligned pointer or storage that
/// holds no initialised controller (its marker is checked).
pub(crate) fn controller_mut<'a>(ptr: *mut PfcController) -> Option<&'a mut PfcController> {
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: the C API requires a pointer returned by `pfc_controller_init` (or, for the
    // marker check to refuse it, storage of PFC_CONTROLLER_STORAGE_SIZE readable bytes).
    let controller = unsafe { &mut *ptr };
    controller.is_live().then_some(controller)
}

/// Read-only [`controller_mut`], for `const` controller arguments.
pub(crate) fn controller_ref<'a>(ptr: *const PfcController) -> Option<&'a PfcController> {
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: as in `controller_mut`; only shared access is taken.
    let controller = unsafe { &*ptr };
    controller.is_live().then_some(controller)
}

/// Why [`place_controller`] refused the storage.
pub(crate) enum StorageError {
    /// The pointer is NULL.
    Null,
    /// Fewer than `size_of::<PfcController>()` bytes, or not aligned for it.
    Unusable,
}

/// Moves `controller` into the caller's `size` bytes at `storage` and returns the pointer
/// to it; the storage is untouched on error.
pub(crate) fn place_controller(
    storage: *mut core::ffi::c_void,
    size: usize,
    controller: PfcController,
) -> Result<*mut PfcController, StorageError> {
    if storage.is_null() {
        return Err(StorageError::Null);
    }
    let ptr = storage.cast::<PfcController>();
    if size < size_of::<PfcController>() || !ptr.is_aligned() {
        return Err(StorageError::Unusable);
    }
    // SAFETY: `storage` is `size` writable bytes owned by the caller (the C API's
    // contract), large and aligned enough for a `PfcController` (checked above). Whatever it
    // held is overwritten without being dropped: `PfcController` has no drop glue.
    unsafe { ptr.write(controller) };
    Ok(ptr)
}

// A controller is plain data: overwriting storage that holds one leaks nothing.
const _: () = assert!(!core::mem::needs_drop::<PfcController>());
const _: () = assert!(align_of::<PfcController>() <= crate::PFC_CONTROLLER_STORAGE_ALIGN);

/// Reads the C configuration at `cfg` (NULL refused), checks it and designs the controller:
/// [`pfc_capi_common::design`].
pub(crate) fn design(cfg: *const PfcConfig) -> Result<pfc_core::PfcController, DesignError> {
    // SAFETY: the C API requires `cfg` to be NULL or to point to a readable `PfcConfig`;
    // `design` reads its enum and bool fields as integers before the struct.
    unsafe { pfc_capi_common::design(cfg) }
}

/// The firmware's panic hook (see the header), then an endless wait for the watchdog.
#[cfg(target_os = "none")]
#[panic_handler]
fn panic(_info: &core::panic::PanicInfo<'_>) -> ! {
    extern "C" {
        fn pfc_panic();
    }
    // SAFETY: `pfc_panic` is the firmware's `void pfc_panic(void)`, declared in the header.
    unsafe { pfc_panic() };
    loop {
        core::hint::spin_loop();
    }
}
