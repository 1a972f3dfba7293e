//! Excitation for identification: a pseudo-random binary sequence from a 16-bit linear
//! feedback shift register, and an optional simulated log of a plant driven by it.

use crate::closed_loop::{AnyPlant, PlantKind};
use pfc_core::sim::Plant;
use pfc_core::PfcConfig;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A PRBS: a maximal-length 16-bit Galois LFSR (taps 16, 14, 13, 11; period 65535 bits),
/// each bit held for `hold` samples, mapped to `offset ± amplitude`.
#[derive(Debug, Clone)]
pub struct Prbs {
    state: u16,
    hold: usize,
    left: usize,
    level: f64,
    offset: f64,
    amplitude: f64,
}

impl Prbs {
    /// A sequence from `seed` (any value; it is mapped to a non-zero register state).
    pub fn new(seed: u64, amplitude: f64, offset: f64, hold: usize) -> Self {
        Prbs {
            state: (seed % 65535) as u16 + 1,
            hold: hold.max(1),
            left: 0,
            level: 0.0,
            offset,
            amplitude,
        }
    }

    fn bit(&mut self) -> bool {
        let out = self.state & 1 == 1;
        self.state >>= 1;
        if out {
            self.state ^= 0xB400;
        }
        out
    }
}

impl Iterator for Prbs {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        if self.left == 0 {
            self.level = if self.bit() { 1.0 } else { -1.0 };
            self.left = self.hold;
        }
        self.left -= 1;
        Some(self.offset + self.amplitude * self.level)
    }
}

/// White Gaussian noise of standard deviation `sigma` (Box-Muller over ChaCha8).
#[derive(Debug, Clone)]
pub struct Noise {
    rng: ChaCha8Rng,
    sigma: f64,
}

impl Noise {
    /// Noise from `seed`.
    pub fn new(seed: u64, sigma: f64) -> Self {
        Noise {
            rng: ChaCha8Rng::seed_from_u64(seed),
            sigma,
        }
    }

    /// The next sample.
    pub fn sample(&mut self) -> f64 {
        let u1: f64 = 1.0 - self.rng.random::<f64>(); // (0, 1]
        let u2: f64 = self.rng.random();
        self.sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// Runs `plant` (around the model of `config`) open loop with the inputs `u` and returns
/// the measured outputs, with measurement noise of `noise_sigma` mm from `seed`.
pub fn simulate_open_loop(
    kind: PlantKind,
    config: &PfcConfig,
    u: &[f64],
    noise_sigma: f64,
    seed: u64,
) -> Vec<f64> {
    let mut plant = AnyPlant::new(kind, config);
    let mut noise = Noise::new(seed, noise_sigma);
    u.iter()
        .map(|&uk| {
            let y = plant.output()
                + if noise_sigma > 0.0 {
                    noise.sample()
                } else {
                    0.0
                };
            plant.advance(uk);
            y
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lfsr_has_maximal_period() {
        let mut p = Prbs::new(7, 1.0, 0.0, 1);
        let start = p.state;
        let mut n = 0;
        loop {
            p.bit();
            n += 1;
            if p.state == start {
                break;
            }
        }
        assert_eq!(n, 65535);
    }

    #[test]
    fn levels_are_held() {
        let v: Vec<f64> = Prbs::new(1, 2.0, 10.0, 4).take(40).collect();
        assert!(v.iter().all(|&x| x == 8.0 || x == 12.0));
        for chunk in v.chunks(4) {
            assert!(chunk.iter().all(|&x| x == chunk[0]));
        }
    }
}
