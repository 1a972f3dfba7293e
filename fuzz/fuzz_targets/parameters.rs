//! Any parameter values (read as raw f64 and i32 bits, so NaN, infinities, subnormals and
//! 1e308 all occur) and any inputs: fmi2SetReal/Integer/Boolean refuse or accept each,
//! fmi2ExitInitializationMode refuses the set or designs a controller whose outputs stay
//! finite over 50 steps of any inputs; nothing returns fmi2Fatal (a panic) or hangs.
#![no_main]

#[path = "common.rs"]
mod common;

use common::Bytes;
use libfuzzer_sys::fuzz_target;
use pneumatic_pfc::fmi2::exports::*;

use common::pfc;

use common::support::OUTPUTS;

fn refused_or_ok(s: u32) {
    assert!(s == common::OK || s == common::ERROR, "status {s}");
}

fuzz_target!(|data: &[u8]| {
    let mut d = Bytes(data);
    let f = pfc::Fmu::new();
    let vr = common::support::vr;
    // Which Real parameters to set: a bit each.
    let mask = d.u64();
    let reals = common::support::parameters(fmi2_slave::Kind::Real);
    assert!(reals.len() <= 40, "one mask bit each, below bit 40");
    for (i, &vr) in reals.iter().enumerate() {
        if mask & (1 << i) != 0 {
            refused_or_ok(unsafe { fmi2SetReal(f.c, &vr, 1, &d.f64()) });
        }
    }
    if mask & (1 << 40) != 0 {
        let n1 = (d.u64() as i32) % 1100;
        refused_or_ok(unsafe { fmi2SetInteger(f.c, &vr("coincidence_horizon"), 1, &n1) });
    }
    refused_or_ok(unsafe { fmi2SetInteger(f.c, &vr("observer"), 1, &(1 + i32::from(d.u8() & 1))) });
    refused_or_ok(unsafe { fmi2SetBoolean(f.c, &vr("offset_free"), 1, &i32::from(d.u8() & 1)) });
    let status = f.init();
    refused_or_ok(status);
    if status != common::OK {
        return;
    }
    // Steps of 0.01 s, or of 100 samples when the sample period is shorter: a step costs
    // one update per sample (a period of 1e-12 s makes a 0.01 s step 10^10 updates long,
    // which is what the master asked for, not a hang).
    let mut ts = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(f.c, &vr("sample_period"), 1, &mut ts) },
        common::OK
    );
    let h = (100.0 * ts).min(0.01);
    let vrs = [vr("setpoint"), vr("position")];
    let mut out = [0.0; OUTPUTS.len()];
    let mut t = 0.0;
    for _ in 0..50 {
        if d.is_empty() {
            break;
        }
        let inputs = [d.f64(), d.f64()];
        refused_or_ok(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, inputs.as_ptr()) });
        let s = unsafe { fmi2DoStep(f.c, t, h, 1) };
        refused_or_ok(s);
        if s == common::OK {
            t += h;
        }
        assert_eq!(
            unsafe { fmi2GetReal(f.c, OUTPUTS.as_ptr(), OUTPUTS.len(), out.as_mut_ptr()) },
            common::OK
        );
        assert!(out.iter().all(|v| v.is_finite()), "outputs {out:?}");
    }
    // Its own state round-trips.
    assert!(f.restore(&f.blob()));
});
