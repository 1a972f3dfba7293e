//! Helpers shared by the `pfc` integration tests: running the binary, and test data made
//! independently of the tool (own shift register, own noise generator; the plants are the
//! core's).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The paper's model (docs/paper-errata.md §1).
pub const PAPER_A: [f64; 3] = [-1.932, 1.092, -0.1577];
/// The paper's numerator.
pub const PAPER_B: [f64; 3] = [0.001269, 0.0004517, -0.0003498];

/// Runs `pfc` with `args` in `dir`.
pub fn pfc(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pfc"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("pfc runs")
}

/// Stdout of a run that must succeed.
pub fn pfc_ok(dir: &Path, args: &[&str]) -> String {
    let out = pfc(dir, args);
    assert!(
        out.status.success(),
        "pfc {args:?} failed ({:?}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

/// Asserts that a run failed with exit status 2 and a message containing every one of
/// `needles`; returns the message.
pub fn assert_input_error(dir: &Path, args: &[&str], needles: &[&str]) -> String {
    let out = pfc(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(
        out.status.code(),
        Some(2),
        "pfc {args:?}: expected exit status 2, got {:?}; stderr:\n{err}",
        out.status
    );
    for n in needles {
        assert!(
            err.contains(n),
            "pfc {args:?}: message does not contain {n:?}:\n{err}"
        );
    }
    err
}

/// A 15-bit maximal-length Fibonacci LFSR (x^15 + x^14 + 1): `n` samples of `offset ±
/// amplitude`, each bit held `hold` samples.
pub fn prbs(seed: u16, n: usize, amplitude: f64, offset: f64, hold: usize) -> Vec<f64> {
    let mut state: u16 = (seed & 0x7fff).max(1);
    let mut level = 0.0;
    (0..n)
        .map(|k| {
            if k % hold == 0 {
                let bit = ((state >> 14) ^ (state >> 13)) & 1;
                state = ((state << 1) | bit) & 0x7fff;
                level = if bit == 1 { 1.0 } else { -1.0 };
            }
            offset + amplitude * level
        })
        .collect()
}

/// White Gaussian noise: splitmix64 and Box-Muller.
pub struct Gaussian(u64);

impl Gaussian {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Gaussian(seed)
    }

    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// One sample of standard deviation `sigma`.
    pub fn sample(&mut self, sigma: f64) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// Writes a `time,u,y` log sampled every `ts` seconds.
pub fn write_log(path: &Path, ts: f64, u: &[f64], y: &[f64]) {
    let mut s = String::from("time,u,y\n");
    for k in 0..u.len() {
        s.push_str(&format!("{:?},{:?},{:?}\n", k as f64 * ts, u[k], y[k]));
    }
    std::fs::write(path, s).expect("log written");
}

/// Writes a parameter file with the paper's model and `extra` lines; returns its path.
pub fn write_params(dir: &Path, name: &str, extra: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(
        &path,
        format!(
            "sample_period = 0.01\na = [-1.932, 1.092, -0.1577]\nb = [0.001269, 0.0004517, -0.0003498]\n{extra}"
        ),
    )
    .expect("params written");
    path
}

/// Reads a parameter file written by `pfc` with the toml crate (independently of the tool's
/// parser).
pub fn read_toml(path: &Path) -> toml::Table {
    let text = std::fs::read_to_string(path).expect("parameter file");
    text.parse::<toml::Table>().expect("valid TOML")
}

/// An array of floats from a TOML table.
pub fn floats(t: &toml::Table, key: &str) -> Vec<f64> {
    t[key]
        .as_array()
        .unwrap_or_else(|| panic!("{key} is an array"))
        .iter()
        .map(|v| {
            v.as_float()
                .or_else(|| v.as_integer().map(|i| i as f64))
                .unwrap()
        })
        .collect()
}

/// A float from a TOML table.
pub fn float(t: &toml::Table, key: &str) -> f64 {
    let v = &t[key];
    v.as_float()
        .or_else(|| v.as_integer().map(|i| i as f64))
        .unwrap_or_else(|| panic!("{key} is a number"))
}
