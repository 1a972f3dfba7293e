//! Observer pole placement by Ackermann's formula on the dual system.
//!
//! For a pair (A, c) of order `m`, the gain `L` that gives `A - L c` the characteristic
//! polynomial `(z - p)^m` is `L = phi(A) O^-1 e_m`, where `phi(z) = (z - p)^m`,
//! `O = [c; c A; ...; c A^(m-1)]` is the observability matrix and `e_m` the last unit vector.

use crate::error::ConfigError;
use crate::model::{Mat, Vector};
use crate::MAX_STATES;

/// Smallest singular-value ratio of the observability matrix still taken as full rank.
const RANK_TOLERANCE: f64 = 1e-12;
/// Largest relative residual `|(A - L c - p I)^m|` accepted after placement: all poles at
/// `p` make that matrix exactly zero, so anything larger means the placement is unreliable.
const PLACEMENT_TOLERANCE: f64 = 1e-6;
/// Iteration bound of the SVD of the observability matrix (it converges in a few dozen).
const SVD_MAX_ITERATIONS: usize = 10_000;

/// Places every eigenvalue of `A - L c` at `pole`, for the top-left `m x m` block of `a` and
/// the first `m` entries of `c`. Returns `L` (zero past `m`).
///
/// Errors: [`ConfigError::Unobservable`] when the observability matrix is rank deficient,
/// [`ConfigError::IllConditionedPlacement`] when the placed poles miss `pole`.
pub fn place_observer_poles(
    a: &Mat,
    c: &Vector,
    m: usize,
    pole: f64,
) -> Result<Vector, ConfigError> {
    debug_assert!(m <= MAX_STATES);
    if m == 0 {
        return Ok(Vector::zeros());
    }
    let a = block(a, m);
    let c = head(c, m);

    // Observability matrix, rows c A^i. The unused block is padded with a diagonal of the
    // same scale, so the padded matrix is invertible exactly when the block is and its
    // singular values measure the block's conditioning.
    let mut obs = Mat::zeros();
    let mut row = c.transpose();
    for i in 0..m {
        obs.set_row(i, &row);
        row *= a;
    }
    let scale = obs.amax();
    if scale == 0.0 {
        return Err(ConfigError::Unobservable);
    }
    for i in m..MAX_STATES {
        obs[(i, i)] = scale;
    }
    // Coefficients near the limits of f64 overflow c A^i: such a matrix has no meaningful
    // rank, and nalgebra's SVD never converges on a non-finite one (it looped forever in
    // fmi2ExitInitializationMode). The iteration bound makes the SVD end for any input.
    if !obs.iter().all(|v| v.is_finite()) {
        return Err(ConfigError::IllConditionedPlacement);
    }
    // Unordered: ordering panics on a NaN singular value, which the SVD of a finite matrix
    // near the limits of f64 can still produce.
    let sv = nalgebra::SVD::try_new_unordered(obs, false, false, f64::EPSILON, SVD_MAX_ITERATIONS)
        .ok_or(ConfigError::IllConditionedPlacement)?
        .singular_values;
    if !sv.iter().all(|v| v.is_finite()) {
        return Err(ConfigError::IllConditionedPlacement);
    }
    if sv.min() <= RANK_TOLERANCE * sv.max() {
        return Err(ConfigError::Unobservable);
    }
    let obs_inv = obs.try_inverse().ok_or(ConfigError::Unobservable)?;

    let phi = pole_polynomial(&a, m, pole);
    let mut e_m = Vector::zeros();
    e_m[m - 1] = 1.0;
    let gain = head(&(phi * obs_inv * e_m), m);

    // Check: (A - L c - p I)^m must vanish.
    let closed = a - gain * c.transpose();
    let residual = pole_polynomial(&closed, m, pole).amax();
    let size = closed.amax() + pole.abs() + 1.0;
    // The same power with and without `std` (see `law::powi`).
    let bound = PLACEMENT_TOLERANCE * crate::law::powi(size, m);
    if !gain.iter().all(|g| g.is_finite()) || residual > bound {
        return Err(ConfigError::IllConditionedPlacement);
    }
    Ok(gain)
}

/// `(M - p I)^m` restricted to the top-left `m x m` block.
fn pole_polynomial(mat: &Mat, m: usize, pole: f64) -> Mat {
    let mut shifted = *mat;
    for i in 0..m {
        shifted[(i, i)] -= pole;
    }
    let shifted = block(&shifted, m);
    let mut result = block(&Mat::identity(), m);
    for _ in 0..m {
        result = shifted * result;
    }
    result
}

/// The top-left `m x m` block of `mat`, zero elsewhere.
pub(crate) fn block(mat: &Mat, m: usize) -> Mat {
    Mat::from_fn(|i, j| if i < m && j < m { mat[(i, j)] } else { 0.0 })
}

/// The first `m` entries of `v`, zero elsewhere.
pub(crate) fn head(v: &Vector, m: usize) -> Vector {
    Vector::from_fn(|i, _| if i < m { v[i] } else { 0.0 })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn places_every_pole_of_a_diagonal_pair() {
        let mut a = Mat::zeros();
        a[(0, 0)] = 0.9;
        a[(1, 1)] = 0.5;
        let mut c = Vector::zeros();
        c[0] = 1.0;
        c[1] = 1.0;
        let l = place_observer_poles(&a, &c, 2, 0.2).unwrap();
        let closed = block(&(a - l * c.transpose()), 2);
        // trace = 2p, det = p^2
        let tr = closed[(0, 0)] + closed[(1, 1)];
        let det = closed[(0, 0)] * closed[(1, 1)] - closed[(0, 1)] * closed[(1, 0)];
        assert!((tr - 0.4).abs() < 1e-12, "trace {tr}");
        assert!((det - 0.04).abs() < 1e-12, "det {det}");
    }

    #[test]
    fn unobservable_pair_is_an_error() {
        // Two equal modes seen through the same output: the difference is invisible.
        let mut a = Mat::zeros();
        a[(0, 0)] = 0.5;
        a[(1, 1)] = 0.5;
        let mut c = Vector::zeros();
        c[0] = 1.0;
        c[1] = 1.0;
        assert_eq!(
            place_observer_poles(&a, &c, 2, 0.0),
            Err(ConfigError::Unobservable)
        );
    }

    #[test]
    fn zero_output_row_is_unobservable() {
        let a = Mat::identity();
        let c = Vector::zeros();
        assert_eq!(
            place_observer_poles(&a, &c, 3, 0.1),
            Err(ConfigError::Unobservable)
        );
    }
}
