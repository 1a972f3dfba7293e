//! FMU states: get, set, free, serialize, deserialize.

use super::*;

/// `fmi3GetFMUState`: a new state when `*FMUState` is NULL, else overwrites that state.
pub unsafe fn fmi3GetFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3GetFMUState", Some(Call::GetFmuState), |h| {
        // SAFETY: fmi3FMUState is fmi2FMUstate (an opaque pointer).
        st(unsafe { h.fmi2(|c| e2::fmi2GetFMUstate::<M>(c, state.cast::<fmi2FMUstate>())) })
    })
}

/// `fmi3SetFMUState`: restores a state of this instance (and the FMI 3 state it was taken
/// in; EventMode restores as StepMode).
pub unsafe fn fmi3SetFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3SetFMUState", Some(Call::SetFmuState), |h| {
        // SAFETY: as fmi2SetFMUstate.
        let status = st(unsafe { h.fmi2(|c| e2::fmi2SetFMUstate::<M>(c, state)) });
        if status == Status::Ok {
            let state = Fmi3State::of_fmi2(h.instance().fmu_state().phase);
            h.set_state(state);
        }
        status
    })
}

/// `fmi3FreeFMUState`.
pub unsafe fn fmi3FreeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3FreeFMUState",
        Some(Call::FreeFmuState),
        |h| {
            // SAFETY: as fmi2FreeFMUstate.
            st(unsafe { h.fmi2(|c| e2::fmi2FreeFMUstate::<M>(c, state)) })
        },
    )
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn fmi3SerializedFMUStateSize<M: Fmi3Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3SerializedFMUStateSize",
        Some(Call::SerializedFmuStateSize),
        // SAFETY: as fmi2SerializedFMUstateSize.
        |h| st(unsafe { h.fmi2(|c| e2::fmi2SerializedFMUstateSize::<M>(c, state, size)) }),
    )
}

/// `fmi3SerializeFMUState`: the versioned, checksummed bytes of `fmi2_slave::serialize`
/// (the same format as the FMI 2 FMU's, which they restore in too).
pub unsafe fn fmi3SerializeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3SerializeFMUState",
        Some(Call::SerializeFmuState),
        // SAFETY: as fmi2SerializeFMUstate.
        |h| st(unsafe { h.fmi2(|c| e2::fmi2SerializeFMUstate::<M>(c, state, bytes.cast(), size)) }),
    )
}

/// `fmi3DeserializeFMUState`: checks the bytes completely before making a state.
pub unsafe fn fmi3DeserializeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3DeserializeFMUState",
        Some(Call::DeserializeFmuState),
        // SAFETY: as fmi2DeSerializeFMUstate.
        |h| {
            st(unsafe {
                h.fmi2(|c| e2::fmi2DeSerializeFMUstate::<M>(c, bytes.cast(), size, state))
            })
        },
    )
}
