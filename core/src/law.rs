//! The PFC law with one coincidence point (paper eq. 9-15).
//!
//! With the input held constant over the horizon, the `n1`-step prediction is
//! `y(k+n1) = P x(k) + H u(k)` with `P = C A^n1` and `H = sum_{i<n1} C A^i B`. The reference
//! trajectory is `w(k+n1) = r - (r - y(k)) alpha^n1`. Forcing the prediction onto it gives
//!
//! ```text
//! u(k) = [ r - (r - y(k)) alpha^n1 - P x^(k) ] / H
//! ```
//!
//! `P`, `1/H` and `alpha^n1` are computed once here; one update is `n + 3` multiply-adds.

use crate::error::ConfigError;
use crate::model::{Mat, StateSpace, Vector};
use crate::{MAX_ORDER, MAX_STATES};

/// Longest explicit coincidence horizon accepted (samples).
pub const MAX_COINCIDENCE_HORIZON: usize = 1000;
/// The allowed coincidence horizons, as error messages state them.
pub const COINCIDENCE_HORIZON_RANGE: &str = "0 (automatic) or 1 <= n1 <= 1000";

/// `x^n` by binary exponentiation, the algorithm of compiler-rt's `__powidf2`, which
/// `f64::powi` calls: the same value, bit for bit, with `std` and without it (there
/// `ComplexField::powi` is libm's `pow`, which differs in the last bit for `0.9^8`), so a
/// microcontroller build computes the same law as the host.
pub(crate) fn powi(mut x: f64, mut n: usize) -> f64 {
    let mut r = 1.0;
    loop {
        if n & 1 == 1 {
            r *= x;
        }
        n >>= 1;
        if n == 0 {
            return r;
        }
        x *= x;
    }
}

/// The precomputed PFC law for one model, `alpha` and `n1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PfcLaw {
    p: [f64; MAX_ORDER],
    inv_h: f64,
    alpha: f64,
    alpha_pow: f64,
    n1: usize,
    order: usize,
}

impl PfcLaw {
    /// Designs the law for `ss`, reference pole `alpha` (checked by the caller) and
    /// coincidence horizon `n1 >= 1`.
    pub fn design(ss: &StateSpace, alpha: f64, n1: usize) -> Result<Self, ConfigError> {
        if !(1..=MAX_COINCIDENCE_HORIZON).contains(&n1) {
            return Err(ConfigError::OutOfRange {
                parameter: "coincidence_horizon",
                value: n1 as f64,
                allowed: COINCIDENCE_HORIZON_RANGE,
            });
        }
        // row = C A^i, accumulated for i = 0 .. n1-1; afterwards row = C A^n1 = P.
        let mut row = ss.c().transpose();
        let mut h = 0.0;
        let mut h_scale = 0.0;
        for _ in 0..n1 {
            let term = (row * ss.b)[0];
            h += term;
            h_scale += term.abs();
            row *= ss.a;
        }
        if !h.is_finite() || !row.iter().all(|v| v.is_finite()) {
            return Err(ConfigError::OutOfRange {
                parameter: "coincidence_horizon",
                value: n1 as f64,
                allowed: "an n1 whose prediction stays finite for this model",
            });
        }
        if h == 0.0 || h.abs() <= 1e-12 * h_scale {
            return Err(ConfigError::ZeroPredictionGain {
                coincidence_horizon: n1,
            });
        }
        let mut p = [0.0; MAX_ORDER];
        p.copy_from_slice(&row.as_slice()[..MAX_ORDER]);
        Ok(PfcLaw {
            p,
            inv_h: 1.0 / h,
            alpha,
            alpha_pow: powi(alpha, n1),
            n1,
            order: ss.order,
        })
    }

    /// The unconstrained control for setpoint `r`, measured position `y` and estimate `x_hat`
    /// (its first `n` entries are the model's states; any further entry is ignored).
    #[inline]
    pub fn control(&self, r: f64, y: f64, x_hat: &[f64; MAX_STATES]) -> f64 {
        let mut px = 0.0;
        for (p, x) in self.p.iter().zip(x_hat).take(self.order) {
            px += p * x;
        }
        (r - (r - y) * self.alpha_pow - px) * self.inv_h
    }

    /// [`PfcLaw::control`] for a model of order `N` fixed at compile time (the law's
    /// order), with an estimate of `O >= N` entries: the same operations in the same order.
    #[inline(always)]
    pub(crate) fn control_fixed<const N: usize, const O: usize>(
        &self,
        r: f64,
        y: f64,
        x_hat: &[f64; O],
    ) -> f64 {
        const { assert!(N <= O && N <= MAX_ORDER) };
        let mut px = 0.0;
        for (p, x) in self.p.iter().zip(x_hat).take(N) {
            px += p * x;
        }
        (r - (r - y) * self.alpha_pow - px) * self.inv_h
    }

    /// The coincidence horizon `n1` in force.
    pub fn coincidence_horizon(&self) -> usize {
        self.n1
    }

    /// The reference-trajectory pole.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// The state matrix of the nominal unconstrained closed loop with exact state,
    /// `A - B (P - alpha^n1 C) / H`.
    pub fn closed_loop_matrix(&self, ss: &StateSpace) -> Mat {
        let mut k = Vector::from_fn(|i, _| if i < MAX_ORDER { self.p[i] } else { 0.0 });
        k[0] -= self.alpha_pow;
        ss.a - ss.b * (k * self.inv_h).transpose()
    }
}

#[cfg(all(test, feature = "std"))]
mod powi_tests {
    #[test]
    fn powi_is_the_bits_of_std_powi() {
        for alpha in [0.5, 0.9, 0.95, 0.97, 0.99, 0.999, 1.0, 0.123_456_789] {
            for n in 0..=super::MAX_COINCIDENCE_HORIZON {
                let std = f64::powi(alpha, n as i32);
                assert_eq!(
                    super::powi(alpha, n).to_bits(),
                    std.to_bits(),
                    "{alpha}^{n}"
                );
            }
        }
    }
}
