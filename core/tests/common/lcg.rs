//! The deterministic randomness of the workspace's tests and examples: a 64-bit linear
//! congruential generator with Knuth's MMIX constants, so that every run, on every machine,
//! draws the same sequence. The core's unit tests (`core/src/lib.rs`), its integration
//! tests, the FMI 2 glue's unit tests and the microcontroller library's `u_checksum` example
//! include this file with `#[path]`; `examples/embedded/actuator.c` draws the same sequence
//! in C.
#![allow(dead_code)]

/// The generator: its state is the last value drawn (the seed before the first draw).
#[derive(Debug, Clone)]
pub struct Lcg(pub u64);

impl Lcg {
    /// The multiplier of the recursion `x(k+1) = A x(k) + C` (mod 2^64).
    pub const A: u64 = 6_364_136_223_846_793_005;
    /// The increment of the recursion.
    pub const C: u64 = 1_442_695_040_888_963_407;

    /// The next state, all 64 bits.
    pub fn next_bits(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(Self::A).wrapping_add(Self::C);
        self.0
    }

    /// Uniform in [0, 1): the top 53 bits of the next state, divided by 2^53 (exact).
    pub fn next_uniform(&mut self) -> f64 {
        (self.next_bits() >> 11) as f64 / (1u64 << 53) as f64
    }
}
