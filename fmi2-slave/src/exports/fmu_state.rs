//! The FMU-state exports: get, set and free a state, and its serialization.
#![allow(non_snake_case)]

use super::{illegal, null_argument};
use crate::boundary;
use crate::fmu_state::Snapshot;
use crate::state::Call;
use crate::{ffi, serialize, Model, Status};
use fmi::fmi2::binding::*;

/// `fmi2GetFMUstate`: a new state when `*state` is NULL, else overwrites that state (which
/// must be one this instance handed out).
pub unsafe fn fmi2GetFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2GetFMUstate", |inst| {
        if let Some(refused) = illegal(inst, Call::GetFmuState) {
            return refused;
        }
        let Some(slot) = boundary::slice_mut(state, 1) else {
            return null_argument(inst, Call::GetFmuState, "FMUstate");
        };
        let existing = slot[0];
        let into = if existing.is_null() {
            None
        } else {
            match ffi::snapshot_mut(inst, existing) {
                Some(s) => Some(s),
                None => {
                    return inst.refuse(
                        Call::GetFmuState,
                        format_args!("*FMUstate is not a state of this instance"),
                    )
                }
            }
        };
        match inst.get_fmu_state(into) {
            Ok(Some(snapshot)) => {
                slot[0] = ffi::into_snapshot(inst, snapshot);
                Status::Ok
            }
            Ok(None) => Status::Ok,
            Err(s) => s,
        }
    })
}

/// `fmi2SetFMUstate`: restores a state of this instance; anything else is refused.
pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SetFMUstate", |inst| {
        if let Some(refused) = illegal(inst, Call::SetFmuState) {
            return refused;
        }
        match ffi::snapshot_mut(inst, state) {
            Some(snapshot) => {
                let snapshot: Snapshot<M> = snapshot.clone();
                inst.set_fmu_state(&snapshot)
            }
            None => inst.refuse(
                Call::SetFmuState,
                format_args!("FMUstate is not a state of this instance"),
            ),
        }
    })
}

/// `fmi2FreeFMUstate`: frees a state of this instance and sets `*state` to NULL; a NULL
/// `*state` is a no-op.
pub unsafe fn fmi2FreeFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2FreeFMUstate", |inst| {
        if let Err(s) = inst.check_call(Call::FreeFmuState) {
            return s;
        }
        let Some(slot) = boundary::slice_mut(state, 1) else {
            return null_argument(inst, Call::FreeFmuState, "FMUstate");
        };
        if slot[0].is_null() {
            return Status::Ok;
        }
        if ffi::free_snapshot(inst, slot[0]) {
            slot[0] = std::ptr::null_mut();
            Status::Ok
        } else {
            inst.refuse(
                Call::FreeFmuState,
                format_args!("*FMUstate is not a state of this instance"),
            )
        }
    })
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        if let Err(s) = inst.check_call(Call::SerializedFmuStateSize) {
            return s;
        }
        let Some(snapshot) = ffi::snapshot_mut(inst, state) else {
            return inst.refuse(
                Call::SerializedFmuStateSize,
                format_args!("FMUstate is not a state of this instance"),
            );
        };
        if boundary::write(size, serialize::encode(&snapshot.0).len()) {
            Status::Ok
        } else {
            null_argument(inst, Call::SerializedFmuStateSize, "size")
        }
    })
}

/// `fmi2SerializeFMUstate`: `size` must be at least fmi2SerializedFMUstateSize.
pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SerializeFMUstate", |inst| {
        if let Err(s) = inst.check_call(Call::SerializeFmuState) {
            return s;
        }
        let Some(snapshot) = ffi::snapshot_mut(inst, state) else {
            return inst.refuse(
                Call::SerializeFmuState,
                format_args!("FMUstate is not a state of this instance"),
            );
        };
        let encoded = serialize::encode(&snapshot.0);
        if size < encoded.len() {
            return inst.refuse(
                Call::SerializeFmuState,
                format_args!(
                    "buffer of {size} bytes is smaller than the state's {} bytes",
                    encoded.len()
                ),
            );
        }
        let Some(out) = boundary::slice_mut(bytes.cast::<u8>(), encoded.len()) else {
            return null_argument(inst, Call::SerializeFmuState, "serializedState");
        };
        out.copy_from_slice(&encoded);
        Status::Ok
    })
}

/// `fmi2DeSerializeFMUstate`: checks the bytes completely before making a new state.
pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        if let Err(s) = inst.check_call(Call::DeSerializeFmuState) {
            return s;
        }
        let (Some(input), Some(slot)) = (
            boundary::slice(bytes.cast::<u8>(), size),
            boundary::slice_mut(state, 1),
        ) else {
            return null_argument(
                inst,
                Call::DeSerializeFmuState,
                "serializedState or FMUstate",
            );
        };
        match serialize::decode::<M>(input) {
            Ok(sim) => {
                let existing = slot[0];
                if !existing.is_null() {
                    if let Some(s) = ffi::snapshot_mut(inst, existing) {
                        s.0 = sim;
                        return Status::Ok;
                    }
                }
                slot[0] = ffi::into_snapshot(inst, Snapshot(sim));
                Status::Ok
            }
            Err(msg) => inst.refuse(Call::DeSerializeFmuState, format_args!("{msg}")),
        }
    })
}
