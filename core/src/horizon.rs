//! Automatic choice of the coincidence horizon `n1` (`coincidence_horizon = 0`).
//!
//! Rossiter's procedure searches `n1 = 1, 2, ...` and takes the `n1` whose closed loop is
//! closest to the target pole `alpha`. Taken literally it returns `n1 = 1` on the paper's
//! model, a law that reaches `alpha` exactly by cancelling the plant zero at -0.732: the input
//! then rings (7880, -3057, 4294, ... for a 100 mm step). This module applies the search with
//! a rule that rejects such laws.
//!
//! **The rule.** For each `n1` in `1..=MAX_SEARCHED_HORIZON`, the nominal unconstrained closed
//! loop `A - B (P - alpha^n1 C) / H` is computed and the candidate is *admissible* when
//!
//! 1. every closed-loop pole has modulus at most 1 (at most `alpha` for the dominant one's
//!    stability; `alpha = 1` keeps a pole at 1, which is the point of `alpha = 1`);
//! 2. no pole that is negative-real or complex has modulus above [`RINGING_POLE_LIMIT`]
//!    (such poles make u alternate or oscillate);
//! 3. the unconstrained input of a unit setpoint step, simulated on the model for
//!    [`SIGN_CHECK_SAMPLES`] samples, never changes sign.
//!
//! Among admissible candidates the one whose dominant (largest-modulus) pole is closest to
//! `alpha` wins; ties go to the shorter horizon. `H = 0` candidates are skipped. On the
//! paper's model this returns `n1 = 2` for every alpha in 0.90..=0.99 (dominant pole within
//! 0.001 of alpha, the other poles at about -0.06..-0.09 and 0.40).

use crate::error::ConfigError;
use crate::law::PfcLaw;
use crate::model::StateSpace;
use crate::placement::block;
use crate::{MAX_SEARCHED_HORIZON, MAX_STATES};
use nalgebra::Schur;

/// Largest modulus allowed for a negative-real or complex closed-loop pole.
pub const RINGING_POLE_LIMIT: f64 = 0.1;
/// Length of the simulated step used for the sign check (samples).
pub const SIGN_CHECK_SAMPLES: usize = 300;

/// Searches the coincidence horizon for `ss` and `alpha` by the rule in the module docs.
pub fn automatic_horizon(ss: &StateSpace, alpha: f64) -> Result<PfcLaw, ConfigError> {
    let mut best: Option<(f64, PfcLaw)> = None;
    for n1 in 1..=MAX_SEARCHED_HORIZON {
        let law = match PfcLaw::design(ss, alpha, n1) {
            Ok(law) => law,
            Err(ConfigError::ZeroPredictionGain { .. }) => continue,
            Err(e) => return Err(e),
        };
        let Some(dominant) = admissible_dominant_pole(ss, &law) else {
            continue;
        };
        let distance = (dominant - alpha).abs();
        if best.as_ref().is_none_or(|(d, _)| distance < *d) {
            best = Some((distance, law));
        }
    }
    best.map(|(_, law)| law)
        .ok_or(ConfigError::NoAdmissibleHorizon)
}

/// The dominant closed-loop pole modulus of `law` on `ss`, or `None` when the law breaks
/// rule 1, 2 or 3.
pub fn admissible_dominant_pole(ss: &StateSpace, law: &PfcLaw) -> Option<f64> {
    let n = ss.order;
    let closed = block(&law.closed_loop_matrix(ss), n);
    let schur = Schur::try_new(closed, f64::EPSILON, 10_000)?;
    let poles = schur.complex_eigenvalues();
    let mut dominant: f64 = 0.0;
    for pole in poles.iter() {
        // `Complex::norm` needs `std`; `ComplexField::modulus` is the same `hypot(re, im)`.
        let modulus = nalgebra::ComplexField::modulus(*pole);
        if !modulus.is_finite() || modulus > 1.0 + 1e-9 {
            return None;
        }
        let ringing = pole.re < 0.0 || pole.im.abs() > 1e-9 * (1.0 + modulus);
        if ringing && modulus > RINGING_POLE_LIMIT {
            return None;
        }
        dominant = dominant.max(modulus);
    }
    if input_changes_sign(ss, law) {
        return None;
    }
    Some(dominant)
}

/// Simulates the unconstrained law on the model for a unit step from rest and reports
/// whether the input changes sign.
fn input_changes_sign(ss: &StateSpace, law: &PfcLaw) -> bool {
    let n = ss.order;
    let mut x = [0.0; MAX_STATES];
    let mut first_sign = 0.0;
    let mut largest: f64 = 0.0;
    for _ in 0..SIGN_CHECK_SAMPLES {
        let u = law.control(1.0, x[0], &x);
        largest = largest.max(u.abs());
        if u.abs() > 1e-9 * largest {
            if first_sign == 0.0 {
                first_sign = u.signum();
            } else if u.signum() != first_sign {
                return true;
            }
        }
        let mut next = [0.0; MAX_STATES];
        for (i, out) in next.iter_mut().enumerate().take(n) {
            let mut acc = ss.b[i] * u;
            for (j, xj) in x.iter().enumerate().take(n) {
                acc += ss.a[(i, j)] * xj;
            }
            *out = acc;
        }
        x = next;
    }
    false
}
