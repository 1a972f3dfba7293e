//! `fmi3DoStep`.

use super::*;

/// `fmi3DoStep`: every sample in `[t, t + h)`, by the FMI 2 instance's own step (its state
/// check and sampling, as for fmi2DoStep); no event handling is ever
/// needed, the FMU never asks to terminate and never returns early; `lastSuccessfulTime`
/// is the communication point after the call (unchanged by a refused step).
///
/// A legal call with its out-arguments, of a step the FMI 2 instance's fast step takes, is
/// the whole step on the fast path of [`handle::try_with_usable_handle`]; the full path does the
/// other steps and refuses the other calls.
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
    let fast = if fast_arguments::<M>(instance, out) {
        // SAFETY: `instance` is non-NULL and aligned for a handle (tested just now).
        unsafe {
            handle::try_with_usable_handle::<M>(instance, DO_STEP, Call::DoStep, |h| {
                step_fast(h, t, h_step, out)
            })
        }
    } else {
        None
    };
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

/// Whether one of the out-arguments is NULL, as the least address (three compares, where
/// testing each pointer becomes a dozen vector instructions).
#[inline(always)]
fn any_null(out: Out) -> bool {
    let least = (out.event_handling_needed as usize)
        .min(out.terminate_simulation as usize)
        .min(out.early_return as usize)
        .min(out.last_successful_time as usize);
    least == 0
}

/// The fast path's test of the pointer arguments, all in one: `instance` non-NULL and
/// aligned for a handle (as [`handle::handle_mut`] tests it), every out-argument non-NULL,
/// and `lastSuccessfulTime` aligned, so that the step's end writes it without a test.
/// One test of the low bits of both aligned pointers; one of the top bit of the addresses
/// less one, or-ed: NULL less one has every bit set, an address at most `isize::MAX` (on
/// 64-bit Linux, macOS and Windows every address a process can write) less one has not
/// the top bit. Any other case (a misaligned `lastSuccessfulTime` too, which a step leaves
/// unwritten, and an address above `isize::MAX`) is the full path's, which tests them one
/// by one: the same step, only slower.
#[inline(always)]
fn fast_arguments<M: Fmi3Model>(instance: fmi3Instance, out: Out) -> bool {
    let misaligned = (instance as usize & (align_of::<Handle<M>>() - 1))
        | (out.last_successful_time as usize & (align_of::<fmi3Float64>() - 1));
    let less_one = (instance as usize).wrapping_sub(1)
        | (out.event_handling_needed as usize).wrapping_sub(1)
        | (out.terminate_simulation as usize).wrapping_sub(1)
        | (out.early_return as usize).wrapping_sub(1)
        | (out.last_successful_time as usize).wrapping_sub(1);
    misaligned == 0 && less_one <= isize::MAX as usize
}

/// Writes the flags of a step: false, whatever the step does.
///
/// # Safety
///
/// No out-argument is NULL ([`any_null`] false), and each is writable (the FMI contract).
#[inline(always)]
unsafe fn write_flags(out: Out) {
    // SAFETY: not NULL (the caller's contract), and a boolean needs no alignment.
    unsafe {
        out.event_handling_needed.write(false);
        out.terminate_simulation.write(false);
        out.early_return.write(false);
    }
}

/// Writes `lastSuccessfulTime` of a step that has ended (refused or not), the
/// communication point after it, if it is aligned (as `boundary::write` would).
///
/// # Safety
///
/// As for [`write_flags`].
#[inline(always)]
unsafe fn write_time(out: Out, time: f64) {
    if out.last_successful_time.is_aligned() {
        // SAFETY: not NULL (the caller's contract) and aligned.
        unsafe { out.last_successful_time.write(time) };
    }
}

/// The fast path's step, once the caller (the fast path of
/// [`handle::try_with_usable_handle`], after [`fast_arguments`]) has found the FMI 2
/// instance's fast path of fmi2DoStep open: the FMI 2 instance's fast step
/// ([`Instance::fast_step_open`]) and the out-arguments written. `None`, with nothing done,
/// when the FMI 2 fast step declines the step: the full path ([`step_full`]) then decides
/// everything.
#[inline(always)]
fn step_fast<M: Fmi3Model>(h: &mut Handle<M>, t: f64, h_step: f64, out: Out) -> Option<Status> {
    let inner = h.instance_for("Instance::do_step");
    // Before the step, so that only one pointer lives through it; should the FMI 2 fast
    // step decline, the full path writes the same flags again.
    // SAFETY: not NULL (`fast_arguments`); the FMI contract makes them writable.
    unsafe { write_flags(out) };
    let status = inner.fast_step_open(t, h_step)?;
    // SAFETY: not NULL and aligned (`fast_arguments`); the FMI contract makes it writable.
    unsafe { out.last_successful_time.write(inner.fmu_state().time) };
    Some(status)
}

/// The step of a legal call on the full path, and its out-arguments written; `None`
/// (nothing done) when one of them is NULL.
#[inline(always)]
fn step<M: Fmi3Model>(h: &mut Handle<M>, t: f64, h_step: f64, out: Out) -> Option<Status> {
    if any_null(out) {
        return None;
    }
    let inner = h.instance_for("Instance::do_step");
    // SAFETY: not NULL (tested above); the FMI contract makes them writable.
    unsafe { write_flags(out) };
    let status = inner.do_step(t, h_step);
    // SAFETY: as above.
    unsafe { write_time(out, inner.fmu_state().time) };
    Some(status)
}

/// The full path of fmi3DoStep: the state check's and the NULL out-arguments' refusals
/// (and, should it come here legal with its out-arguments, the step).
#[inline(never)]
fn step_full<M: Fmi3Model>(instance: fmi3Instance, t: f64, h_step: f64, out: Out) -> fmi3Status {
    handle::with_handle::<M>(instance, DO_STEP, Some(Call::DoStep), |h| {
        match step(h, t, h_step, out) {
            Some(status) => status,
            None => h.refuse(DO_STEP, format_args!("an output argument is NULL")),
        }
    })
}
