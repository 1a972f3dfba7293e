//! The bodies of the FMI 3.0 functions, generic over the model; [`crate::export_fmi3!`]
//! writes the `#[no_mangle] unsafe extern "C"` wrappers that call them.
//!
//! Each body checks the instance handle and the FMI 3 state table
//! ([`crate::handle::with_handle`]), converts what FMI 3 does differently (arrays and
//! `nValues`, `fmi3Boolean`, enumerations as Int64, the independent variable `time`, the
//! out-arguments of fmi3DoStep) and has the FMI 2 instance do the rest as it does for FMI 2:
//! the calls of every co-simulation cycle (the get and set functions, fmi3DoStep) call the
//! [`Instance`] methods that the fmi2* bodies call (`get_reals`, `set_reals`, `get`, `set`,
//! `do_step`: the instance's own FMI 2 state check and work) inside one panic boundary, an
//! access to scalars only without translating its value references; the other calls go
//! through the FMI 2 body of `fmi2_slave::exports` ([`Handle::fmi2`]). fmi3GetFloat64,
//! fmi3SetFloat64 and fmi3DoStep have a fast path ([`handle::try_with_handle`]) for a legal
//! scalar access or step, and a full path (`with_handle`) for everything else.
//!
//! By job: [`lifecycle`] (instantiation, the mode changes, terminate, reset), [`values`]
//! (get and set, arrays and `nValues`), [`fmu_state`], [`step`] (`fmi3DoStep`); here the
//! accessors of types the FMU has no variable of and the functions that do not apply.
//! `export_fmi3!`'s wrappers are in `exports_macro.rs`.
//!
//! # Safety
//!
//! Every function here is `unsafe`: it dereferences the pointers it is given. Each pointer
//! argument must be NULL or valid as the FMI 3.0 standard says for the function of that
//! name.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::handle::{self, Handle};
use crate::state::{fmi3_name, fmi3_name_int64, Call, Fmi3State};
use crate::{Fmi3Model, Fmi3Table, Type, Variable};
use fmi::fmi3::binding::*;
use fmi2_slave::binding::{fmi2Boolean, fmi2FMUstate};
use fmi2_slave::exports as e2;
use fmi2_slave::state::Call as Fmi2Call;
use fmi2_slave::{boundary, resources, Causality, Instance, Kind, Status, Value};
use std::ffi::c_char;

/// The FMI 2 status as the safe layer's.
fn st(status: fmi2_slave::binding::fmi2Status) -> Status {
    Status::from_fmi2(status)
}

pub mod fmu_state;
pub mod lifecycle;
pub mod step;
pub mod values;

pub use fmu_state::*;
pub use lifecycle::*;
pub use step::*;
pub use values::*;

/// A typed accessor of a type this FMU has no variable of: legal in the states of its
/// family; an empty list is fine, any value reference is refused as unknown or of another
/// type.
pub unsafe fn no_variables_of_type<M: Fmi3Model>(
    instance: fmi3Instance,
    function: &'static str,
    call: Call,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, Some(call), |h| {
        let Some(vrs) = boundary::slice(vr, nvr) else {
            return h.refuse(function, format_args!("argument valueReferences is NULL"));
        };
        match vrs.first() {
            None => Status::Ok,
            Some(&vr) => match <M::Fmi3Table as Fmi3Table>::lookup(vr) {
                Some(v) => values::wrong_type(h, function, v),
                None => h.refuse(function, format_args!("unknown value reference {vr}")),
            },
        }
    })
}

/// A function that does not apply to this FMU: fmi3Error with `reason` logged (NULL or a
/// foreign instance: fmi3Error without a message).
pub unsafe fn not_applicable<M: Fmi3Model>(
    instance: fmi3Instance,
    function: &'static str,
    reason: &'static str,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, None, |h| {
        h.refuse(function, format_args!("{reason}"))
    })
}

/// The `#[no_mangle] unsafe extern "C"` fmi3* functions of an FMU for the model type
/// `$model` (an [`Fmi3Model`]), each calling its body in [`crate::exports`]: every function
/// of `fmi3Functions.h`, with the official prototype (checked against the FMI 3.0 header's
/// types at compile time).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::__export_fmi3_body!($model);
    };
}

include!("exports_macro.rs");
