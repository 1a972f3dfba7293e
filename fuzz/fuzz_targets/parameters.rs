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

mod pfc {
    use super::common;
    crate::fmu_driver!(
        pneumatic_pfc::fmi2::exports,
        pneumatic_pfc::fmi2::variables::GUID
    );
}

use common::support::OUTPUTS;
/// Real parameters: alpha, observer_pole, u_min, u_max, sample_period, a[1..8], b[1..8].
const REAL_PARAMETERS: [u32; 21] = [
    13, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36,
];

fn refused_or_ok(s: u32) {
    assert!(s == common::OK || s == common::ERROR, "status {s}");
}

fuzz_target!(|data: &[u8]| {
    let mut d = Bytes(data);
    let f = pfc::Fmu::new();
    // Which parameters to set: a bit each.
    let mask = d.u64();
    for (i, &vr) in REAL_PARAMETERS.iter().enumerate() {
        if mask & (1 << i) != 0 {
            refused_or_ok(unsafe { fmi2SetReal(f.c, &vr, 1, &d.f64()) });
        }
    }
    if mask & (1 << 40) != 0 {
        let n1 = (d.u64() as i32) % 1100;
        refused_or_ok(unsafe { fmi2SetInteger(f.c, &14, 1, &n1) });
    }
    refused_or_ok(unsafe { fmi2SetInteger(f.c, &16, 1, &(1 + i32::from(d.u8() & 1))) });
    refused_or_ok(unsafe { fmi2SetBoolean(f.c, &37, 1, &i32::from(d.u8() & 1)) });
    let status = f.init();
    refused_or_ok(status);
    if status != common::OK {
        return;
    }
    // Steps of 0.01 s, or of 100 samples when the sample period is shorter: a step costs
    // one update per sample (a period of 1e-12 s makes a 0.01 s step 10^10 updates long,
    // which is what the master asked for, not a hang).
    let mut ts = 0.0;
    assert_eq!(unsafe { fmi2GetReal(f.c, &20, 1, &mut ts) }, common::OK);
    let h = (100.0 * ts).min(0.01);
    let vrs = [1u32, 2];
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
