//! The co-simulation exports: fmi2DoStep, the status queries, and the functions this glue
//! does not provide (refused after the state-machine check).
#![allow(non_snake_case)]

use super::null_argument;
use crate::boundary;
use crate::state::Call;
use crate::{ffi, Model, Status};
use fmi::fmi2::binding::*;

/// Refuses a function this FMU does not provide (after the state-machine check).
fn unsupported<M: Model>(c: fmi2Component, call: Call, why: &'static str) -> fmi2Status {
    ffi::with_instance::<M>(c, call.name(), |inst| match inst.check_call(call) {
        Err(s) => s,
        Ok(()) => inst.refuse(call, format_args!("not supported: {why}")),
    })
}

/// `fmi2GetDirectionalDerivative`: not provided (providesDirectionalDerivative = false).
pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _v_unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetDirectionalDerivative,
        "providesDirectionalDerivative is false",
    )
}

/// `fmi2SetRealInputDerivatives`: not provided (canInterpolateInputs = false).
pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::SetRealInputDerivatives,
        "canInterpolateInputs is false",
    )
}

/// `fmi2GetRealOutputDerivatives`: not provided (maxOutputDerivativeOrder = 0).
pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetRealOutputDerivatives,
        "maxOutputDerivativeOrder is 0",
    )
}

/// `fmi2DoStep`: every sample of the model in `[t, t + h)`.
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2DoStep", |inst| inst.do_step(t, h))
}

/// `fmi2CancelStep`: steps are never asynchronous, so there is nothing to cancel.
pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(c, Call::CancelStep, "steps are never asynchronous")
}

/// `fmi2GetStatus`: no asynchronous step exists, so no status kind is available.
pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    unsupported::<M>(c, Call::GetStatus, "fmi2DoStep never returns fmi2Pending")
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current communication point.
pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2GetRealStatus", |inst| {
        let time = match inst.last_successful_time(Call::GetRealStatus) {
            Ok(t) => t,
            Err(s) => return s,
        };
        if kind != fmi2StatusKind_fmi2LastSuccessfulTime {
            return inst.refuse(
                Call::GetRealStatus,
                format_args!("fmi2GetRealStatus supports fmi2LastSuccessfulTime only"),
            );
        }
        if boundary::write(value, time) {
            Status::Ok
        } else {
            null_argument(inst, Call::GetRealStatus, "value")
        }
    })
}

/// `fmi2GetIntegerStatus`: no integer status kind exists in FMI 2.0.
pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetIntegerStatus,
        "FMI 2.0 defines no integer status",
    )
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (a sampled model never asks to
/// stop).
pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2GetBooleanStatus", |inst| {
        if let Err(s) = inst.last_successful_time(Call::GetBooleanStatus) {
            return s;
        }
        if kind != fmi2StatusKind_fmi2Terminated {
            return inst.refuse(
                Call::GetBooleanStatus,
                format_args!("fmi2GetBooleanStatus supports fmi2Terminated only"),
            );
        }
        if boundary::write(value, fmi2False as fmi2Boolean) {
            Status::Ok
        } else {
            null_argument(inst, Call::GetBooleanStatus, "value")
        }
    })
}

/// `fmi2GetStringStatus`: fmi2PendingStatus never applies (no asynchronous step).
pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetStringStatus,
        "fmi2DoStep never returns fmi2Pending",
    )
}
