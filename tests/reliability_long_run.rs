//! Long run: 10^7 steps of Ts = 0.01 s (27.8 hours of simulated time) through the C ABI of
//! the PneumaticPFC exports, in closed loop with a simulated plant:
//!
//! - the controller did exactly 10^7 updates, at the right instants: its input `u` equals,
//!   bit for bit and at every step, that of a `pfc_core::PfcController` updated once per
//!   step with the same inputs (one update more or less, or one late, would change it);
//! - no drift: fmi2GetRealStatus(fmi2LastSuccessfulTime) is exactly `start + 10^7 Ts`, and
//!   the next sample instant is exactly there too (a half step from it updates the
//!   controller once, the next half step does not);
//! - the outputs stay finite, and memory does not grow: no allocation in 10^7 cycles (a
//!   counting global allocator, on the thread of the cycles), and the resident set size is the same before and after.
//!
//! Release only (about 10 s): `cargo test --release --test reliability_long_run`; a debug
//! build runs 10^5 steps.

mod support;

use fmi::fmi2::binding as fmi2;
use pfc_core::{PfcConfig, PfcController};
use pneumatic_pfc::fmi2::exports::*;

#[path = "../core/tests/common/counting_alloc.rs"]
mod counting_alloc;

/// Resident set size, pages (Linux).
fn rss_pages() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    statm.split_whitespace().nth(1)?.parse().ok()
}

const OK: fmi2::fmi2Status = fmi2::fmi2Status_fmi2OK;
const TS: f64 = 0.01;
/// An hour in: the sample instants are `START + k Ts`, not `k Ts`.
const START: f64 = 3600.0;

/// The master's communication point `k`: `START + k Ts`, computed afresh each time.
fn point(k: u64) -> f64 {
    START + k as f64 * TS
}

#[test]
fn ten_million_steps_keep_exact_sample_instants_finite_outputs_and_flat_memory() {
    let n: u64 = if cfg!(debug_assertions) {
        100_000
    } else {
        10_000_000
    };
    let started = std::time::Instant::now();
    let fmu = support::Running::new();
    let c = fmu.c;
    // Support::Running set up at t = 0; this run starts at START: a fresh instance.
    assert_eq!(unsafe { fmi2Reset(c) }, OK);
    assert_eq!(unsafe { fmi2SetupExperiment(c, 0, 0.0, START, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, OK);
    let mut reference = PfcController::new(&PfcConfig::paper()).unwrap();

    let inputs = [support::vr("setpoint"), support::vr("position")];
    let u_vr = support::vr("u");
    let outputs: Vec<u32> = ["u", "position_estimate", "disturbance_estimate"]
        .iter()
        .map(|n| support::vr(n))
        .chain((1..=8).map(|i| support::vr(&format!("x_hat[{i}]"))))
        .collect();
    // The plant: the paper's ARX model (position in mm), written out from
    // docs/paper-errata.md §1, with its DC gain G = B(1)/A(1) = 0.596.
    let (a, b) = ([-1.932, 1.092, -0.1577], [0.001269, 0.0004517, -0.0003498]);
    let dc_gain = (b[0] + b[1] + b[2]) / (1.0 + a[0] + a[1] + a[2]);
    let mut settled_segments = 0u64;
    let (mut y, mut u_past) = ([0.0f64; 3], [0.0f64; 3]);

    let rss_before = rss_pages();
    let ((), allocations, net_bytes) = counting_alloc::heap_during(|| {
        for k in 0..n {
            // A setpoint that changes every 10 s, so the loop never settles for long.
            let setpoint = match (k / 1000) % 4 {
                0 => 100.0,
                1 => 20.0,
                2 => 60.0,
                _ => 0.0,
            };
            let position = y[0];
            let values = [setpoint, position];
            let mut u = f64::NAN;
            let t = point(k);
            let s1 = unsafe { fmi2SetReal(c, inputs.as_ptr(), 2, values.as_ptr()) };
            // The step ends exactly at the next point (Sterbenz: the difference is exact).
            let s2 = unsafe { fmi2DoStep(c, t, point(k + 1) - t, 1) };
            let s3 = unsafe { fmi2GetReal(c, &u_vr, 1, &mut u) };
            let expected = reference.update(setpoint, position).unwrap();
            if (s1, s2, s3) != (OK, OK, OK) || u.to_bits() != expected.to_bits() {
                panic!("step {k}: statuses {s1} {s2} {s3}, u = {u}, the reference's {expected}");
            }
            let next = -a[0] * y[0] - a[1] * y[1] - a[2] * y[2]
                + b[0] * u
                + b[1] * u_past[0]
                + b[2] * u_past[1];
            y = [next, y[0], y[1]];
            u_past = [u, u_past[0], u_past[1]];
            // Independently of the reference controller: 10 s after each setpoint change
            // the loop rests at the setpoint, where the plant holds it with u = r / G.
            if k % 1000 == 999 {
                if (position - setpoint).abs() > 1e-6 || (u - setpoint / dc_gain).abs() > 1e-6 {
                    panic!("step {k}: at rest y = {position}, u = {u}, for r = {setpoint}");
                }
                settled_segments += 1;
            }
            if k % 100_000 == 0 {
                let mut out = [0.0; 11];
                assert_eq!(
                    unsafe { fmi2GetReal(c, outputs.as_ptr(), 11, out.as_mut_ptr()) },
                    OK
                );
                assert!(out.iter().all(|v| v.is_finite()), "step {k}: {out:?}");
            }
        }
    });
    let rss_after = rss_pages();

    // Exactly START + n Ts, bit for bit.
    let mut t = f64::NAN;
    assert_eq!(
        unsafe { fmi2GetRealStatus(c, fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) },
        OK
    );
    assert_eq!(t.to_bits(), point(n).to_bits(), "{t} vs {}", point(n));
    // The next sample is due exactly at START + n Ts: [t, t + Ts/2) contains it...
    let values = [50.0, y[0]];
    assert_eq!(
        unsafe { fmi2SetReal(c, inputs.as_ptr(), 2, values.as_ptr()) },
        OK
    );
    let half = TS / 2.0;
    let mut u = f64::NAN;
    assert_eq!(unsafe { fmi2DoStep(c, t, half, 1) }, OK);
    assert_eq!(unsafe { fmi2GetReal(c, &u_vr, 1, &mut u) }, OK);
    let expected = reference.update(50.0, y[0]).unwrap();
    assert_eq!(
        u.to_bits(),
        expected.to_bits(),
        "sample n + 1 at START + n Ts"
    );
    // ... and [t + Ts/2, t + Ts) does not contain the one after.
    let mut u_later = f64::NAN;
    assert_eq!(unsafe { fmi2DoStep(c, t + half, half, 1) }, OK);
    assert_eq!(unsafe { fmi2GetReal(c, &u_vr, 1, &mut u_later) }, OK);
    assert_eq!(
        u_later.to_bits(),
        u.to_bits(),
        "no sample inside the period"
    );

    println!(
        "long run: {n} steps of {TS} s ({:.1} h simulated) in {:.1} s; LastSuccessfulTime = {t} \
         = {START} + {n} * {TS} exactly; {allocations} allocations, live heap {net_bytes:+} \
         bytes, RSS {rss_before:?} -> {rss_after:?} pages",
        n as f64 * TS / 3600.0,
        started.elapsed().as_secs_f64()
    );
    assert_eq!(allocations, 0, "allocations during {n} FMI cycles");
    assert_eq!(settled_segments, n / 1000);
    assert_eq!(
        net_bytes, 0,
        "bytes allocated minus bytes freed during the cycles"
    );
    if let (Some(before), Some(after)) = (rss_before, rss_after) {
        assert!(
            after <= before + 16,
            "RSS grew from {before} to {after} pages"
        );
    }
}
