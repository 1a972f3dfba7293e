//! After initialization, the FMI cycle SetReal + DoStep + GetReal allocates nothing.
//!
//! The counting allocator (`core/tests/common/counting_alloc.rs`) counts only on the thread
//! that runs the cycle, so the test harness's own allocations cannot be counted.

mod support;

#[path = "../core/tests/common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations_during;

#[test]
fn fmi_cycle_allocates_nothing_after_initialization() {
    let fmu = support::Running::new();
    let inputs = [support::vr("setpoint"), support::vr("position")];
    let u = support::vr("u");
    let (all_finite, allocations) = allocations_during(|| {
        let mut y = 0.0;
        let mut all_finite = true;
        for k in 0..10_000 {
            let u_k = fmu.cycle(&inputs, u, 100.0, y, k as f64 * 0.01, 0.01);
            all_finite &= u_k.is_finite();
            y += 1e-3 * u_k;
        }
        all_finite
    });
    // The counter works: a window around one Box counts it.
    let (_, probe) = allocations_during(|| std::hint::black_box(Box::new([0u8; 64])));
    assert!(all_finite, "every u is finite");
    assert_eq!(allocations, 0, "allocations during 10 000 FMI cycles");
    assert_eq!(probe, 1, "the probe allocation is counted");
}
