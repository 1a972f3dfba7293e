//! `pfc prbs`: a PRBS excitation signal, or a simulated log of it.

use super::args::PrbsArgs;
use crate::error::{write_output, Error, Result};
use crate::params::{load_params, model_order};
use pfc_core::PfcConfig;

/// `pfc prbs`.
pub fn prbs_command(a: &PrbsArgs) -> Result<()> {
    let config = match &a.params {
        Some(p) => load_params(p)?,
        None => PfcConfig::paper(),
    };
    let ts = a.sample_period.unwrap_or(config.sample_period);
    if !(ts.is_finite() && ts > 0.0) {
        return Err(Error::input(format!(
            "--sample-period {ts} is out of range: allowed is > 0 s"
        )));
    }
    if !(1..=10_000_000).contains(&a.samples) {
        return Err(Error::input(format!(
            "--samples {} is out of range: allowed is 1 to 10000000",
            a.samples
        )));
    }
    if a.hold == 0 {
        return Err(Error::input(
            "--hold 0 is out of range: allowed is at least 1 sample",
        ));
    }
    for (flag, v) in [("--amplitude", a.amplitude), ("--offset", a.offset)] {
        if !v.is_finite() {
            return Err(Error::input(format!("{flag} {v} is not a finite number")));
        }
    }
    if !(a.noise.is_finite() && a.noise >= 0.0) {
        return Err(Error::input(format!(
            "--noise {} is out of range: allowed is a standard deviation >= 0 mm",
            a.noise
        )));
    }
    let u: Vec<f64> = crate::prbs::Prbs::new(a.seed, a.amplitude, a.offset, a.hold)
        .take(a.samples)
        .collect();
    let mut s = String::new();
    match a.plant {
        None => {
            s.push_str("time,u\n");
            for (k, uk) in u.iter().enumerate() {
                s.push_str(&format!("{:?},{uk:?}\n", k as f64 * ts));
            }
        }
        Some(kind) => {
            let y = crate::prbs::simulate_open_loop(kind, &config, &u, a.noise, a.seed + 1);
            s.push_str("time,u,y\n");
            for k in 0..u.len() {
                s.push_str(&format!("{:?},{:?},{:?}\n", k as f64 * ts, u[k], y[k]));
            }
        }
    }
    write_output(&a.output, s.as_bytes())?;
    println!(
        "wrote {}: {} samples at {ts} s, PRBS {} ± {} held {} samples (seed {}){}",
        a.output.display(),
        a.samples,
        a.offset,
        a.amplitude,
        a.hold,
        a.seed,
        match a.plant {
            Some(k) => format!(
                ", y simulated on the {} plant of order {} with {} mm noise",
                k.name(),
                model_order(&config),
                a.noise
            ),
            None => String::new(),
        }
    );
    Ok(())
}
