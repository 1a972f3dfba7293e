//! `fmi3DoStep`.

use super::*;

/// `fmi3DoStep`: every sample in `[t, t + h)`, by the FMI 2 instance's own step (its state
/// check and sampling, as for fmi2DoStep); no event handling is ever
/// needed, the FMU never asks to terminate and never returns early; `lastSuccessfulTime`
/// is the communication point after the call (unchanged by a refused step).
///
/// A legal call with its out-arguments is the whole step on the fast path of
/// [`handle::try_with_handle`]; the full path refuses the others.
#[inline(always)]
pub unsafe fn fmi3DoStep<M: Fmi3Model>(
    instance: fmi3Instance,
    t: fmi3Float64,
    h_step: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let out = Out {
        event_handling_needed,
        terminate_simulation,
        early_return,
        last_successful_time,
    };
    let fast = handle::try_with_handle::<M>(instance, DO_STEP, Call::DoStep, |h| {
        step(h, t, h_step, out, true)
    });
    match fast {
        Some(status) => status,
        None => step_full::<M>(instance, t, h_step, out),
    }
}

const DO_STEP: &str = "fmi3DoStep";

/// The out-arguments of fmi3DoStep.
#[derive(Clone, Copy)]
struct Out {
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
}

/// The step of a legal call, and its out-arguments written; `None` (nothing done) when one
/// of them is NULL. `fast_path_open`: the caller (the fast path of [`handle::try_with_handle`])
/// has found the FMI 2 instance's fast path of fmi2DoStep open
/// ([`Instance::do_step_fast_path_open`]).
#[inline(always)]
fn step<M: Fmi3Model>(
    h: &mut Handle<M>,
    t: f64,
    h_step: f64,
    out: Out,
    fast_path_open: bool,
) -> Option<Status> {
    // Whether any is NULL, as the least address (three compares, where testing each
    // pointer becomes a dozen vector instructions).
    let least = (out.event_handling_needed as usize)
        .min(out.terminate_simulation as usize)
        .min(out.early_return as usize)
        .min(out.last_successful_time as usize);
    if least == 0 {
        return None;
    }
    let inner = h.instance_for("Instance::do_step");
    // The flags are false whatever the step does, so they are written before it: their
    // pointers need not outlive the step.
    // SAFETY: the flags are not NULL (tested above), and a boolean needs no alignment;
    // the FMI contract makes them writable.
    unsafe {
        out.event_handling_needed.write(false);
        out.terminate_simulation.write(false);
        out.early_return.write(false);
    }
    let status = if fast_path_open {
        inner.do_step_fast_path_open(t, h_step)
    } else {
        inner.do_step(t, h_step)
    };
    // Not NULL (tested above): written if aligned, as `boundary::write` would.
    if out.last_successful_time.is_aligned() {
        // SAFETY: not NULL and aligned; the FMI contract makes it writable.
        unsafe { out.last_successful_time.write(inner.fmu_state().time) };
    }
    Some(status)
}

/// The full path of fmi3DoStep: the state check's and the NULL out-arguments' refusals
/// (and, should it come here legal with its out-arguments, the step).
#[inline(never)]
fn step_full<M: Fmi3Model>(instance: fmi3Instance, t: f64, h_step: f64, out: Out) -> fmi3Status {
    handle::with_handle::<M>(instance, DO_STEP, Some(Call::DoStep), |h| {
        match step(h, t, h_step, out, false) {
            Some(status) => status,
            None => h.refuse(DO_STEP, format_args!("an output argument is NULL")),
        }
    })
}
