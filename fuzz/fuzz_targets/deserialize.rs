//! Raw bytes into fmi2DeSerializeFMUstate of a running PneumaticPFC instance: refused, or a
//! state whose steps end and whose outputs stay finite.
#![no_main]

#[path = "common.rs"]
mod common;

use libfuzzer_sys::fuzz_target;

use common::pfc;

/// u, position_estimate, x_hat[1..8], disturbance_estimate.
use common::support::OUTPUTS;

fuzz_target!(|data: &[u8]| {
    let f = pfc::Fmu::running();
    if f.restore(data) {
        f.step_and_check(10, 0.01, &OUTPUTS);
    }
});
