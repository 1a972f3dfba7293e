//! The firmware example's closed loop (`examples/embedded/control.c`, `actuator.c`) written
//! in Rust over `pfc_core` directly, as the FMU and the host C API use it: the paper's
//! controller against `pfc_core::sim::ArxPlant` with the same setpoint profile and the same
//! deterministic measurement noise. Prints the u checksums in the firmware's format, which
//! `make embedded` compares with the emulated Cortex-M4's and the host C build's.
//!
//! `cargo run --release -p pneumatic-pfc-embedded --example u_checksum`

#[path = "../../core/tests/common/lcg.rs"]
mod lcg;

use lcg::Lcg;
use pfc_core::sim::ArxPlant;
use pfc_core::{ObserverKind, PfcConfig, PfcController};

/// Samples of one run (`RUN_SAMPLES` in `actuator.h`).
const RUN_SAMPLES: u32 = 2000;

/// `setpoint_mm` of `actuator.c`: 100, 20, 60 and 0 mm, 500 samples each.
fn setpoint_mm(k: u32) -> f64 {
    [100.0, 20.0, 60.0, 0.0][((k / 500) % 4) as usize]
}

/// `noise_mm` of `actuator.c`: uniform in [-0.025, 0.025) mm from a 64-bit LCG.
struct Noise(Lcg);

impl Noise {
    fn next_mm(&mut self) -> f64 {
        (self.0.next_uniform() - 0.5) * 0.05
    }
}

/// FNV-1a (64 bit) over the little-endian bytes of every u.
fn fnv1a(hash: u64, u: f64) -> u64 {
    u.to_bits()
        .to_le_bytes()
        .iter()
        .fold(hash, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x100000001b3))
}

fn run(observer: ObserverKind) -> u64 {
    let config = PfcConfig {
        observer,
        ..PfcConfig::paper()
    };
    let mut controller = PfcController::new(&config).expect("the paper's set-up is valid");
    let mut plant = ArxPlant::new(&config.a, &config.b);
    let mut noise = Noise(Lcg(0x9e3779b97f4a7c15));
    let mut checksum = 0xcbf29ce484222325;
    for k in 0..RUN_SAMPLES {
        let y = plant.output() + noise.next_mm();
        let u = controller
            .update(setpoint_mm(k), y)
            .expect("finite inputs are accepted");
        checksum = fnv1a(checksum, u);
        plant.advance(u);
    }
    checksum
}

fn main() {
    for (name, observer) in [
        ("reduced-order", ObserverKind::ReducedOrder),
        ("full-order", ObserverKind::FullOrder),
    ] {
        let checksum = run(observer);
        println!("{name}: samples {RUN_SAMPLES} faults 0 u checksum {checksum:016x}");
    }
}
