//! The variable exports: fmi2Get* and fmi2Set* for every base type.
#![allow(non_snake_case)]

use super::{illegal, null_argument};
use crate::boundary;
use crate::state::Call;
use crate::variables::Kind;
use crate::{ffi, Model, Value};
use fmi::fmi2::binding::*;

fn integer_of(v: Value) -> Option<fmi2Integer> {
    match v {
        Value::Integer(x) => Some(x),
        _ => None,
    }
}

fn boolean_of(v: Value) -> Option<fmi2Boolean> {
    match v {
        Value::Boolean(x) => Some(fmi2Boolean::from(x)),
        _ => None,
    }
}

fn is_boolean(k: Kind) -> bool {
    k == Kind::Boolean
}

/// Shared body of the fmi2Get* exports (inlined into each, so `call` is a constant).
#[inline(always)]
fn get<M: Model, T>(
    call: Call,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    accepts: impl Fn(Kind) -> bool + Copy,
    convert: impl Fn(Value) -> Option<T> + Copy,
) -> fmi2Status {
    ffi::with_instance::<M>(c, call.name(), |inst| {
        if let Some(refused) = illegal(inst, call) {
            return refused;
        }
        match (boundary::slice(vr, nvr), boundary::slice_mut(value, nvr)) {
            (Some(vrs), Some(out)) => inst.get(call, vrs, out, accepts, convert),
            _ => null_argument(inst, call, "vr or value"),
        }
    })
}

/// Shared body of the fmi2Set* exports (inlined into each, so `call` is a constant).
#[inline(always)]
fn set<M: Model, T: Copy>(
    call: Call,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    accepts: impl Fn(Kind) -> bool + Copy,
    wrap: impl Fn(T) -> Value + Copy,
) -> fmi2Status {
    ffi::with_instance::<M>(c, call.name(), |inst| {
        if let Some(refused) = illegal(inst, call) {
            return refused;
        }
        match (boundary::slice(vr, nvr), boundary::slice(value, nvr)) {
            (Some(vrs), Some(values)) => inst.set(call, vrs, values, accepts, wrap),
            _ => null_argument(inst, call, "vr or value"),
        }
    })
}

/// `fmi2GetReal`.
#[inline(always)]
pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    if nvr != 1 {
        return get_many_reals::<M>(c, vr, nvr, value);
    }
    let fast = ffi::try_with_instance_and_slices::<M, _, _>(
        c,
        vr,
        value,
        1,
        "fmi2GetReal",
        |inst, vrs, out| inst.try_get_real(Call::GetReal, *vrs.first()?, out.first_mut()?),
    );
    match fast {
        Some(status) => status,
        None => get_reals::<M>(c, vr, nvr, value),
    }
}

/// fmi2GetReal of any number of values but one: the fast path's loop, else the full path.
/// Out of line, so that a call that reads one value keeps none of its registers.
/// `extern "C"`, so that the call of it cannot unwind (a panic inside is caught by the
/// panic boundary within): the export's call of it is then a jump, without a stack frame.
#[inline(never)]
extern "C" fn get_many_reals<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let fast = ffi::try_with_instance::<M>(c, "fmi2GetReal", |inst| {
        let (vrs, out) = boundary::slices_mut(vr, value, nvr)?;
        inst.try_get_reals(Call::GetReal, vrs, out)
    });
    match fast {
        Some(status) => status,
        None => get_reals::<M>(c, vr, nvr, value),
    }
}

/// The full path of fmi2GetReal: every check, log and refusal.
/// `extern "C"`, so that the call of it cannot unwind (a panic inside is caught by the
/// panic boundary within): the export's call of it is then a jump, without a stack frame.
#[inline(never)]
extern "C" fn get_reals<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let call = Call::GetReal;
    ffi::with_instance::<M>(c, call.name(), |inst| {
        if let Some(refused) = illegal(inst, call) {
            return refused;
        }
        match (boundary::slice(vr, nvr), boundary::slice_mut(value, nvr)) {
            (Some(vrs), Some(out)) => inst.get_reals_in_legal_state(call, vrs, out),
            _ => null_argument(inst, call, "vr or value"),
        }
    })
}

/// `fmi2GetInteger` (integers and enumerations).
pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get::<M, _>(
        Call::GetInteger,
        c,
        vr,
        nvr,
        value,
        Kind::is_integer,
        integer_of,
    )
}

/// `fmi2GetBoolean`.
pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get::<M, _>(Call::GetBoolean, c, vr, nvr, value, is_boolean, boolean_of)
}

/// `fmi2GetString`: codegen refuses models with String variables, so any value
/// reference is refused.
pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let value_ok = boundary::slice_mut(value, nvr).is_some();
    strings::<M>(Call::GetString, c, vr, nvr, value_ok)
}

/// `fmi2SetReal`: inputs, and parameters where FMI allows; non-finite values are refused.
#[inline(always)]
pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // The value array as writable for the shared pointer test: only read.
    let fast = ffi::try_with_instance_and_slices::<M, _, _>(
        c,
        vr,
        value.cast_mut(),
        nvr,
        "fmi2SetReal",
        |inst, vrs, values| inst.try_set_reals(Call::SetReal, vrs, values),
    );
    match fast {
        Some(status) => status,
        None => set_reals::<M>(c, vr, nvr, value),
    }
}

/// The full path of fmi2SetReal: every check, log and refusal.
/// `extern "C"`, so that the call of it cannot unwind (a panic inside is caught by the
/// panic boundary within): the export's call of it is then a jump, without a stack frame.
#[inline(never)]
extern "C" fn set_reals<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    let call = Call::SetReal;
    ffi::with_instance::<M>(c, call.name(), |inst| {
        if let Some(refused) = illegal(inst, call) {
            return refused;
        }
        match (boundary::slice(vr, nvr), boundary::slice(value, nvr)) {
            (Some(vrs), Some(values)) => inst.set_reals_in_legal_state(call, vrs, values),
            _ => null_argument(inst, call, "vr or value"),
        }
    })
}

/// `fmi2SetInteger` (integers and enumerations).
pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set::<M, _>(
        Call::SetInteger,
        c,
        vr,
        nvr,
        value,
        Kind::is_integer,
        Value::Integer,
    )
}

/// `fmi2SetBoolean`.
pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set::<M, _>(Call::SetBoolean, c, vr, nvr, value, is_boolean, |b| {
        Value::Boolean(b != 0)
    })
}

/// `fmi2SetString`: codegen refuses models with String variables, so any value
/// reference is refused.
pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let value_ok = boundary::slice(value, nvr).is_some();
    strings::<M>(Call::SetString, c, vr, nvr, value_ok)
}

/// Shared body of fmi2GetString and fmi2SetString (`value_ok`: the value array is not
/// NULL, or empty).
fn strings<M: Model>(
    call: Call,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value_ok: bool,
) -> fmi2Status {
    ffi::with_instance::<M>(c, call.name(), |inst| {
        if let Some(refused) = illegal(inst, call) {
            return refused;
        }
        match boundary::slice(vr, nvr) {
            Some(vrs) if value_ok => inst.refuse_strings(call, vrs),
            _ => null_argument(inst, call, "vr or value"),
        }
    })
}
