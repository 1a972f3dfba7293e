//! `fmi3DoStep`.

use super::*;

/// `fmi3DoStep`: every sample in `[t, t + h)`, by the FMI 2 instance's own step (its state
/// check and sampling, as for fmi2DoStep); no event handling is ever
/// needed, the FMU never asks to terminate and never returns early; `lastSuccessfulTime`
/// is the communication point after the call (unchanged by a refused step).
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
    const NAME: &str = "fmi3DoStep";
    handle::with_handle::<M>(instance, NAME, Some(Call::DoStep), |h| {
        // Whether any is NULL, as the least address (three compares, where testing each
        // pointer becomes a dozen vector instructions).
        let least = (event_handling_needed as usize)
            .min(terminate_simulation as usize)
            .min(early_return as usize)
            .min(last_successful_time as usize);
        if least == 0 {
            return h.refuse(NAME, format_args!("an output argument is NULL"));
        }
        let inner = h.instance_for("Instance::do_step");
        let status = inner.do_step(t, h_step);
        // SAFETY: the flags are not NULL (tested above), and a boolean needs no alignment;
        // the FMI contract makes them writable.
        unsafe {
            event_handling_needed.write(false);
            terminate_simulation.write(false);
            early_return.write(false);
        }
        boundary::write(last_successful_time, inner.fmu_state().time);
        status
    })
}
