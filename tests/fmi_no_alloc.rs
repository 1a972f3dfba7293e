//! After initialization, the FMI cycle SetReal + DoStep + GetReal allocates nothing.
//!
//! The counting allocator counts only on the thread that runs the cycle (a thread-local
//! flag), so the test harness's own allocations on its other threads cannot be counted.

mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Const-initialised and without destructor: reading it never allocates.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNTING.with(Cell::get) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

// SAFETY: forwards to the system allocator, only counting.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        count();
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
    let mut y = 0.0;
    let mut all_finite = true;
    COUNTING.with(|c| c.set(true));
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for k in 0..10_000 {
        let u_k = fmu.cycle(&inputs, u, 100.0, y, k as f64 * 0.01, 0.01);
        all_finite &= u_k.is_finite();
        y += 1e-3 * u_k;
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    // The counter works: the same window around one Box counts it.
    let probe = Box::new([0u8; 64]);
    std::hint::black_box(&probe);
    let with_probe = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(false));
    assert!(all_finite, "every u is finite");
    assert_eq!(after - before, 0, "allocations during 10 000 FMI cycles");
    assert_eq!(with_probe - after, 1, "the probe allocation is counted");
}
