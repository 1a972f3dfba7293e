//! After initialization, the FMI cycle SetReal + DoStep + GetReal allocates nothing.

mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator, only counting.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn fmi_cycle_allocates_nothing_after_initialization() {
    let fmu = support::Running::new();
    let inputs = [support::vr("setpoint"), support::vr("position")];
    let u = support::vr("u");
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let mut y = 0.0;
    for k in 0..10_000 {
        let u_k = fmu.cycle(&inputs, u, 100.0, y, k as f64 * 0.01, 0.01);
        assert!(u_k.is_finite());
        y += 1e-3 * u_k;
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "allocations during 10 000 FMI cycles");
    // The counter works: the same window around one Box counts it.
    let probe = Box::new([0u8; 64]);
    std::hint::black_box(&probe);
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > after);
}
