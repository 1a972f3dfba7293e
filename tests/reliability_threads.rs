//! Threads: 8 threads, each stepping 8 instances of the PneumaticPFC exports in turn for
//! 10^5 steps (in closed loop with a simulated plant), give results bitwise identical to
//! the same 64 runs done one after another on one thread. The glue has no global state, so
//! instances must not see each other; this shows it through the C ABI.
//! (`cargo test --release --test reliability_threads`; a debug build runs 10^4 steps.)

mod support;

use fmi::fmi2::binding as fmi2;
use pneumatic_pfc::fmi2::exports::*;
use std::sync::{Arc, Barrier};

const THREADS: usize = 8;
const INSTANCES_PER_THREAD: usize = 8;

fn steps() -> usize {
    if cfg!(debug_assertions) {
        10_000
    } else {
        100_000
    }
}

/// One closed-loop run: an instance with its own parameters and plant.
struct Run {
    c: fmi2::fmi2Component,
    _callbacks: Box<fmi2::fmi2CallbackFunctions>,
    /// The plant: y(k+1) = 0.95 y(k) + gain u(k), with an input disturbance.
    y: f64,
    gain: f64,
    disturbance: f64,
    /// Setpoint switching period, samples.
    period: usize,
    /// FNV-1a over the bits of every output read.
    digest: u64,
}

const SETPOINT: u32 = 1;
const POSITION: u32 = 2;
use support::OUTPUTS;

impl Run {
    /// Instance `id` of 64: observer, offset-free control and alpha vary with it.
    fn new(id: usize) -> Self {
        let callbacks = support::callbacks();
        let c = support::instantiate(&format!("run {id}"), &callbacks);
        assert!(!c.is_null());
        let ok = fmi2::fmi2Status_fmi2OK;
        let observer = [1 + (id % 2) as i32];
        let offset_free = [((id / 2) % 2) as i32];
        let alpha = [0.85 + 0.002 * id as f64];
        assert_eq!(
            unsafe { fmi2SetInteger(c, [16].as_ptr(), 1, observer.as_ptr()) },
            ok
        );
        assert_eq!(
            unsafe { fmi2SetBoolean(c, [37].as_ptr(), 1, offset_free.as_ptr()) },
            ok
        );
        assert_eq!(
            unsafe { fmi2SetReal(c, [13].as_ptr(), 1, alpha.as_ptr()) },
            ok
        );
        assert_eq!(unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) }, ok);
        assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, ok);
        assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, ok);
        Run {
            c,
            _callbacks: callbacks,
            y: 0.0,
            gain: 2e-4 * (1.0 + 0.01 * id as f64),
            disturbance: 5.0 * (id % 3) as f64,
            period: 400 + 17 * id,
            digest: 0xcbf2_9ce4_8422_2325,
        }
    }

    /// Step `k`: inputs, fmi2DoStep from t = k Ts, outputs into the digest, plant update.
    fn step(&mut self, k: usize) {
        let ts = 0.01;
        let setpoint = if (k / self.period) % 2 == 0 {
            100.0
        } else {
            20.0
        };
        let values = [setpoint, self.y];
        let ok = fmi2::fmi2Status_fmi2OK;
        assert_eq!(
            unsafe { fmi2SetReal(self.c, [SETPOINT, POSITION].as_ptr(), 2, values.as_ptr()) },
            ok
        );
        assert_eq!(unsafe { fmi2DoStep(self.c, k as f64 * ts, ts, 1) }, ok);
        let mut out = [0.0; OUTPUTS.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, OUTPUTS.as_ptr(), out.len(), out.as_mut_ptr()) },
            ok
        );
        for v in out {
            for b in v.to_bits().to_le_bytes() {
                self.digest = (self.digest ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        let u = out[0];
        self.y = 0.95 * self.y + self.gain * (u - self.disturbance) * 20.0;
    }
}

impl Drop for Run {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// The digests of the instances `ids`, stepped in turn, `steps` steps each.
fn run_interleaved(ids: &[usize], steps: usize) -> Vec<u64> {
    let mut runs: Vec<Run> = ids.iter().map(|&id| Run::new(id)).collect();
    for k in 0..steps {
        for r in &mut runs {
            r.step(k);
        }
    }
    runs.iter().map(|r| r.digest).collect()
}

#[test]
fn instances_stepped_on_8_threads_give_bitwise_the_results_of_one_thread() {
    let steps = steps();
    let started = std::time::Instant::now();
    let barrier = Arc::new(Barrier::new(THREADS));
    let handles: Vec<_> = (0..THREADS)
        .map(|t| {
            let barrier = Arc::clone(&barrier);
            std::thread::spawn(move || {
                let ids: Vec<usize> = (0..INSTANCES_PER_THREAD)
                    .map(|i| t * INSTANCES_PER_THREAD + i)
                    .collect();
                barrier.wait();
                run_interleaved(&ids, steps)
            })
        })
        .collect();
    let concurrent: Vec<u64> = handles
        .into_iter()
        .flat_map(|h| h.join().expect("a thread panicked"))
        .collect();
    let threaded = started.elapsed();
    let started = std::time::Instant::now();
    let sequential: Vec<u64> = (0..THREADS * INSTANCES_PER_THREAD)
        .flat_map(|id| run_interleaved(&[id], steps))
        .collect();
    println!(
        "threads: {} instances x {steps} steps on {THREADS} threads in {:.1} s, one after \
         another in {:.1} s: {} digests equal",
        THREADS * INSTANCES_PER_THREAD,
        threaded.as_secs_f64(),
        started.elapsed().as_secs_f64(),
        concurrent.len()
    );
    assert_eq!(concurrent, sequential);
    // The runs differ from each other, so equal digests mean something.
    let distinct: std::collections::BTreeSet<_> = sequential.iter().collect();
    assert_eq!(distinct.len(), sequential.len());
}
