//! The bodies of the FMI 2.0 common and co-simulation functions, generic over the model.
//! `codegen::exports` writes, for one model type, the `#[no_mangle] unsafe extern "C"`
//! wrappers that call them.
//!
//! Each body converts its C arguments with [`crate::boundary`] and [`crate::ffi`] (NULL
//! pointers become fmi2Error) and delegates to [`Instance`] inside the panic boundary:
//!
//! - [`lifecycle`]: instantiate, free, debug logging, set-up, initialisation, terminate, reset;
//! - [`values`]: fmi2Get* and fmi2Set*;
//! - [`fmu_state`]: FMU states and their serialization;
//! - [`step`]: fmi2DoStep, the status queries and the functions not provided.
//!
//! # Safety
//!
//! Every function here is `unsafe`: it dereferences the pointers it is given. Each
//! pointer argument must be NULL or valid as the FMI 2.0 standard says for the function of
//! that name (a component returned by fmi2Instantiate of this model and not freed, arrays of
//! the given length, NUL-terminated strings, FMU states of that component).
#![allow(clippy::missing_safety_doc)]

pub mod fmu_state;
pub mod lifecycle;
pub mod step;
pub mod values;

pub use fmu_state::*;
pub use lifecycle::*;
pub use step::*;
pub use values::*;

use crate::instance::Instance;
use crate::state::Call;
use crate::{Model, Status};

/// Refuses a call whose pointer argument is NULL.
#[cold]
#[inline(never)]
fn null_argument<M: Model>(instance: &Instance<M>, call: Call, what: &str) -> Status {
    instance.refuse(call, format_args!("argument {what} is NULL"))
}

/// Refuses `call` when the state machine forbids it now, before any argument is looked at,
/// so that an illegal call is reported as one even when its arguments are wrong too (the
/// instance methods check the state again; this only decides which refusal is reported).
///
/// On the hot path of fmi2Get*/fmi2Set*: inlined, the refusal out of line.
#[inline(always)]
fn illegal<M: Model>(instance: &Instance<M>, call: Call) -> Option<Status> {
    if crate::state::allowed(call, instance.fmu_state().phase) {
        None
    } else {
        refuse_illegal(instance, call)
    }
}

/// The refusal of [`illegal`], with its message.
#[cold]
#[inline(never)]
fn refuse_illegal<M: Model>(instance: &Instance<M>, call: Call) -> Option<Status> {
    instance.check_call(call).err()
}
