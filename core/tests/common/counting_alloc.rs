//! A counting global allocator for the allocation tests and benchmarks of the workspace
//! (`core/tests/no_alloc.rs`, `tests/fmi_no_alloc.rs`, `tests/reliability_long_run.rs`,
//! `bench/rust/alloc_per_step.rs` include this file with `#[path]`; it installs the
//! binary's global allocator).
//!
//! It counts `alloc`, `alloc_zeroed` and `realloc` calls, and the bytes allocated minus
//! those freed, only while a counting window is open, and only on the thread that opened
//! it, so a test harness's own allocations (other threads, output capture, result
//! reporting) cannot interfere.
#![allow(dead_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `System`, counting allocations made inside a window (see the file's docs).
struct CountingAllocator;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Bytes allocated minus bytes freed inside the window (const, no destructor).
    static NET_BYTES: Cell<isize> = const { Cell::new(0) };
}

thread_local! {
    // Const-initialised and without destructor: reading it never allocates.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

/// Counts one call: an allocation (`alloc`, `alloc_zeroed`, `realloc`) or not (`dealloc`),
/// and the change of the bytes held.
fn count(allocation: bool, allocated: usize, freed: usize) {
    if COUNTING.with(Cell::get) {
        if allocation {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        NET_BYTES.with(|n| n.set(n.get() + allocated as isize - freed as isize));
    }
}

// SAFETY: every call is forwarded unchanged to `System`; counting touches only an atomic
// and a const thread-local cell, neither of which allocates.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(true, layout.size(), 0);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count(true, layout.size(), 0);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count(true, new_size, layout.size());
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        count(false, 0, layout.size());
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Runs `f` inside a counting window and returns its result with the number of
/// allocations it made on this thread.
pub fn allocations_during<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    let result = f();
    COUNTING.with(|c| c.set(false));
    (result, ALLOCATIONS.load(Ordering::SeqCst) - before)
}

/// Runs `f` inside a counting window and returns its result, the number of allocations it
/// made on this thread and the bytes it allocated minus those it freed there.
pub fn heap_during<T>(f: impl FnOnce() -> T) -> (T, usize, isize) {
    let net_before = NET_BYTES.with(Cell::get);
    let (result, allocations) = allocations_during(f);
    (result, allocations, NET_BYTES.with(Cell::get) - net_before)
}
