//! ARX identification by least squares (SVD of the column-scaled regressor matrix, never the
//! normal equations), an optional instrumental-variable refinement, free-run simulation, the
//! fit measure, and the poles and zeros of the result.
//!
//! The model is `A(q^-1) y(k) = B(q^-1) u(k) + e(k)` with `A = 1 + a1 q^-1 + ... + a_na q^-na`
//! and `B = b_d q^-d + ... + b_(d+nb-1) q^-(d+nb-1)`: `na` poles, `nb` numerator coefficients
//! and an input delay of `d >= 1` samples (`b1 .. b(d-1)` are zero), as MATLAB's
//! `arx(data, [na nb nk])` with `nk = d`.

use nalgebra::{Complex, DMatrix, DVector};

/// Smallest singular value, relative to the largest, of the column-scaled regressor matrix
/// below which the data are taken as not determining the model.
pub const SINGULAR_RCOND: f64 = 1e-10;

/// The structure of an ARX model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Structure {
    /// Number of poles (`a1 .. a_na`).
    pub na: usize,
    /// Number of numerator coefficients.
    pub nb: usize,
    /// Input delay in samples, at least 1 (`b1 .. b(d-1)` are zero).
    pub delay: usize,
}

impl Structure {
    /// Number of estimated coefficients.
    pub fn parameters(&self) -> usize {
        self.na + self.nb
    }

    /// The longest lag in the model (`max(na, d + nb - 1)`): the state dimension of its
    /// canonical realisation, and the number of samples the regression needs before its
    /// first equation.
    pub fn order(&self) -> usize {
        self.na.max(self.delay + self.nb - 1)
    }
}

/// An estimated model.
#[derive(Debug, Clone, PartialEq)]
pub struct ArxEstimate {
    /// The structure it was estimated with.
    pub structure: Structure,
    /// `a1 .. a_na`.
    pub a: Vec<f64>,
    /// `b1 .. b_(d+nb-1)`, with zeros for the delay.
    pub b: Vec<f64>,
    /// Standard errors of `a`, from the residual variance (as for white equation errors).
    pub a_std: Vec<f64>,
    /// Standard errors of `b` (zero for the delay's coefficients).
    pub b_std: Vec<f64>,
}

impl ArxEstimate {
    /// Static gain `B(1) / A(1)`.
    pub fn dc_gain(&self) -> f64 {
        self.b.iter().sum::<f64>() / (1.0 + self.a.iter().sum::<f64>())
    }

    /// Poles: the roots of `z^na A(z^-1)`.
    pub fn poles(&self) -> Vec<Complex<f64>> {
        let mut c = vec![1.0];
        c.extend_from_slice(&self.a);
        roots(&c)
    }

    /// Zeros: the roots of `b_d z^(nb-1) + ... + b_(d+nb-1)` (the delay's zeros at infinity
    /// are not listed).
    pub fn zeros(&self) -> Vec<Complex<f64>> {
        roots(&self.b[self.structure.delay - 1..])
    }

    /// Free-run simulation of the model over `u`, from the measured `y` over the first
    /// `order()` samples (the initial conditions); every later output uses only past
    /// simulated outputs and the inputs.
    pub fn simulate(&self, u: &[f64], y_initial: &[f64]) -> Vec<f64> {
        let m = self.structure.order().min(u.len());
        let mut ys = Vec::with_capacity(u.len());
        ys.extend_from_slice(&y_initial[..m]);
        for k in m..u.len() {
            let mut v = 0.0;
            for (i, a) in self.a.iter().enumerate() {
                v -= a * ys[k - 1 - i];
            }
            for (j, b) in self.b.iter().enumerate() {
                v += b * u[k - 1 - j];
            }
            ys.push(v);
        }
        ys
    }
}

/// Why a model could not be estimated from the data.
#[derive(Debug, Clone, PartialEq)]
pub enum IdentError {
    /// Fewer samples than the regression needs.
    TooFewSamples {
        /// Samples given.
        given: usize,
        /// Samples needed.
        needed: usize,
    },
    /// A signal is constant over the estimation data.
    Constant {
        /// `"u"` or `"y"`.
        signal: &'static str,
        /// Its value.
        value: f64,
    },
    /// The regressors are linearly dependent (not persistently exciting data).
    Singular {
        /// Smallest over largest singular value of the scaled regressor matrix.
        rcond: f64,
    },
    /// The refinement's simulated instruments are not finite (unstable first estimate).
    UnstableInstruments,
}

impl std::fmt::Display for IdentError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IdentError::TooFewSamples { given, needed } => {
                write!(f, "{given} samples are too few: at least {needed} are needed")
            }
            IdentError::Constant { signal, value } => write!(
                f,
                "{signal} is constant ({value}): the data contain no excitation to identify a model from"
            ),
            IdentError::Singular { rcond } => write!(
                f,
                "the data do not determine the model (regressor matrix is singular, reciprocal \
                 condition {rcond:.1e}): the input does not excite this order; use a richer \
                 excitation (e.g. `pfc prbs`) or a lower order"
            ),
            IdentError::UnstableInstruments => write!(
                f,
                "an intermediate model is unstable, so its simulated output cannot serve as \
                 instruments"
            ),
        }
    }
}

/// The regression `Y = Phi theta` of structure `s` over the samples `u`, `y` (rows `k =
/// order .. len`), with `x` the signal whose lags fill the a-columns (`y` itself for least
/// squares, a simulated output for instruments).
fn regressors(s: Structure, u: &[f64], x: &[f64]) -> DMatrix<f64> {
    let m = s.order();
    let rows = u.len() - m;
    DMatrix::from_fn(rows, s.parameters(), |r, c| {
        let k = r + m;
        if c < s.na {
            -x[k - 1 - c]
        } else {
            u[k - s.delay - (c - s.na)]
        }
    })
}

fn column_norms(phi: &DMatrix<f64>) -> DVector<f64> {
    DVector::from_iterator(
        phi.ncols(),
        phi.column_iter().map(|c| {
            let n = c.norm();
            if n > 0.0 {
                n
            } else {
                1.0
            }
        }),
    )
}

/// Samples a structure needs: `order()` start-up samples, then at least one equation more
/// than there are coefficients.
pub fn samples_needed(s: Structure) -> usize {
    s.order() + s.parameters() + 1
}

fn check_data(s: Structure, u: &[f64], y: &[f64]) -> Result<(), IdentError> {
    let needed = samples_needed(s);
    if u.len() < needed {
        return Err(IdentError::TooFewSamples {
            given: u.len(),
            needed,
        });
    }
    for (signal, v) in [("u", u), ("y", y)] {
        if v.iter().all(|&x| x == v[0]) {
            return Err(IdentError::Constant {
                signal,
                value: v[0],
            });
        }
    }
    Ok(())
}

fn split(s: Structure, theta: &DVector<f64>, std: &DVector<f64>) -> ArxEstimate {
    let mut b = vec![0.0; s.delay - 1];
    let mut b_std = vec![0.0; s.delay - 1];
    b.extend(theta.iter().skip(s.na));
    b_std.extend(std.iter().skip(s.na));
    ArxEstimate {
        structure: s,
        a: theta.iter().take(s.na).copied().collect(),
        b,
        a_std: std.iter().take(s.na).copied().collect(),
        b_std,
    }
}

/// Least squares on `phi theta = target` through the SVD of the column-scaled `phi`:
/// returns theta and its standard errors.
fn solve_scaled(
    phi: &DMatrix<f64>,
    target: &DVector<f64>,
) -> Result<(DVector<f64>, DVector<f64>), IdentError> {
    let scale = column_norms(phi);
    let mut scaled = phi.clone();
    for (mut col, s) in scaled.column_iter_mut().zip(scale.iter()) {
        col /= *s;
    }
    let svd = scaled.svd(true, true);
    let (max, min) = svd
        .singular_values
        .iter()
        .fold((0.0f64, f64::INFINITY), |(mx, mn), &v| {
            (mx.max(v), mn.min(v))
        });
    let rcond = if max > 0.0 { min / max } else { 0.0 };
    if rcond.is_nan() || rcond < SINGULAR_RCOND {
        return Err(IdentError::Singular { rcond });
    }
    let theta_scaled = svd
        .solve(target, 0.0)
        .map_err(|_| IdentError::Singular { rcond })?;
    let theta = theta_scaled.component_div(&scale);
    let residual = target - phi * &theta;
    let dof = (phi.nrows() - phi.ncols()).max(1) as f64;
    let sigma2 = residual.norm_squared() / dof;
    // cov(theta_scaled) = sigma^2 V S^-2 V^T
    let v_t = svd.v_t.as_ref().ok_or(IdentError::Singular { rcond })?;
    let std = DVector::from_fn(phi.ncols(), |i, _| {
        let var: f64 = (0..v_t.nrows())
            .map(|j| (v_t[(j, i)] / svd.singular_values[j]).powi(2))
            .sum();
        (sigma2 * var).sqrt() / scale[i]
    });
    Ok((theta, std))
}

/// Least-squares ARX estimate from `u`, `y` (equal lengths).
pub fn least_squares(s: Structure, u: &[f64], y: &[f64]) -> Result<ArxEstimate, IdentError> {
    check_data(s, u, y)?;
    let phi = regressors(s, u, y);
    let target = DVector::from_column_slice(&y[s.order()..]);
    let (theta, std) = solve_scaled(&phi, &target)?;
    Ok(split(s, &theta, &std))
}

/// Filters `s` by `1 / A(q^-1)` from a zero initial state:
/// `w(k) = s(k) - a1 w(k-1) - ... - a_na w(k-na)`.
fn filter_inverse_a(a: &[f64], s: &[f64]) -> Vec<f64> {
    let mut w: Vec<f64> = Vec::with_capacity(s.len());
    for k in 0..s.len() {
        let mut v = s[k];
        for (i, ai) in a.iter().enumerate() {
            if k > i {
                v -= ai * w[k - 1 - i];
            }
        }
        w.push(v);
    }
    w
}

/// One IV solve of `phi theta = target` with instrument matrix `z`. The IV equations
/// `Z^T Phi theta = Z^T Y` are solved without forming them: with the thin QR factorisation
/// of the column-scaled `Z = Q R` they are equivalent to `(Q^T Phi) theta = Q^T Y`, a square
/// system whose condition is that of the data, not its square.
fn iv_solve(
    s: Structure,
    phi: &DMatrix<f64>,
    z: DMatrix<f64>,
    target: &DVector<f64>,
) -> Result<ArxEstimate, IdentError> {
    let scale = column_norms(&z);
    let mut z_scaled = z;
    for (mut col, sc) in z_scaled.column_iter_mut().zip(scale.iter()) {
        col /= *sc;
    }
    let q = z_scaled.qr().q();
    let m = q.transpose() * phi;
    let c = q.transpose() * target;
    let (theta, _) = solve_scaled(&m, &c)?;
    let residual = target - phi * &theta;
    let dof = (phi.nrows() - phi.ncols()).max(1) as f64;
    let sigma2 = residual.norm_squared() / dof;
    let std = iv_standard_errors(&m, sigma2);
    Ok(split(s, &theta, &std))
}

fn bounded(x: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite() && v.abs() < 1e12)
}

/// Basic instrumental-variable refinement of `initial`: the instruments are the lags of the
/// *simulated* output of the current model and the lags of `u`; being uncorrelated with the
/// measurement noise, they make the estimate consistent where least squares is biased.
/// Repeated `iterations` times, each from the previous estimate.
pub fn instrumental_variables(
    initial: &ArxEstimate,
    u: &[f64],
    y: &[f64],
    iterations: usize,
) -> Result<ArxEstimate, IdentError> {
    let s = initial.structure;
    check_data(s, u, y)?;
    let phi = regressors(s, u, y);
    let target = DVector::from_column_slice(&y[s.order()..]);
    let mut current = initial.clone();
    for _ in 0..iterations {
        let x = current.simulate(u, y);
        if !bounded(&x) {
            return Err(IdentError::UnstableInstruments);
        }
        current = iv_solve(s, &phi, regressors(s, u, &x), &target)?;
    }
    Ok(current)
}

/// Refined (prefiltered) instrumental variables, in the manner of Young's SRIV and the
/// last stage of MATLAB's `iv4`: each iteration filters `u`, `y` and the simulated output of
/// the current model by `1 / A^(q^-1)` before forming the regressors and the instruments.
/// For white measurement noise the equation error `A e` then becomes nearly white again,
/// which makes the estimate efficient as well as consistent. Iterates until the
/// coefficients change by less than 1e-10 (relative), at most `max_iterations` times.
///
/// The filters start from rest, so the log should start with the actuator at rest.
pub fn refined_instrumental_variables(
    initial: &ArxEstimate,
    u: &[f64],
    y: &[f64],
    max_iterations: usize,
) -> Result<ArxEstimate, IdentError> {
    let s = initial.structure;
    check_data(s, u, y)?;
    let mut current = initial.clone();
    for _ in 0..max_iterations {
        if current.poles().iter().any(|p| p.norm() >= 1.0) {
            return Err(IdentError::UnstableInstruments);
        }
        let x = current.simulate(u, y);
        if !bounded(&x) {
            return Err(IdentError::UnstableInstruments);
        }
        let (uf, yf, xf) = (
            filter_inverse_a(&current.a, u),
            filter_inverse_a(&current.a, y),
            filter_inverse_a(&current.a, &x),
        );
        let phi = regressors(s, &uf, &yf);
        let target = DVector::from_column_slice(&yf[s.order()..]);
        let next = iv_solve(s, &phi, regressors(s, &uf, &xf), &target)?;
        let change = next
            .a
            .iter()
            .chain(&next.b)
            .zip(current.a.iter().chain(&current.b))
            .map(|(n, c)| (n - c).abs() / n.abs().max(1e-300))
            .fold(0.0, f64::max);
        current = next;
        if change < 1e-10 {
            break;
        }
    }
    Ok(current)
}

/// Standard errors of the IV estimate, `sigma^2 (M^T M)^-1` with `M = Q^T Phi`, through the
/// SVD of `M` (zeros when `M` is singular).
fn iv_standard_errors(m: &DMatrix<f64>, sigma2: f64) -> DVector<f64> {
    let svd = m.clone().svd(false, true);
    let Some(v_t) = svd.v_t.as_ref() else {
        return DVector::zeros(m.ncols());
    };
    DVector::from_fn(m.ncols(), |i, _| {
        let var: f64 = (0..v_t.nrows())
            .map(|j| (v_t[(j, i)] / svd.singular_values[j]).powi(2))
            .sum();
        (sigma2 * var).sqrt()
    })
}

/// The fit in percent, as MATLAB's `compare`: `100 (1 - ||y - y_sim|| / ||y - mean(y)||)`.
/// 100 is a perfect fit; it can be negative.
pub fn nrmse_fit(y: &[f64], y_sim: &[f64]) -> f64 {
    let n = y.len().min(y_sim.len());
    if n == 0 {
        return f64::NAN;
    }
    let mean = y[..n].iter().sum::<f64>() / n as f64;
    let err: f64 = (0..n)
        .map(|k| (y[k] - y_sim[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    let spread: f64 = y[..n]
        .iter()
        .map(|v| (v - mean).powi(2))
        .sum::<f64>()
        .sqrt();
    100.0 * (1.0 - err / spread)
}

/// Fit of `model` over samples `from .. u.len()` of a record: free-run simulation started
/// from the measured outputs of the first `order()` samples of that range, compared over the
/// rest of it.
pub fn fit_over(model: &ArxEstimate, u: &[f64], y: &[f64], from: usize) -> f64 {
    // The simulation needs inputs before `from`; start it `order()` samples earlier when the
    // record has them, so every compared sample is simulated.
    let m = model.structure.order();
    let start = from.saturating_sub(m);
    let sim = model.simulate(&u[start..], &y[start..]);
    let skip = (from - start).max(m);
    if sim.len() <= skip {
        return f64::NAN;
    }
    nrmse_fit(&y[start + skip..], &sim[skip..])
}

/// Roots of the polynomial `c[0] z^(n) + c[1] z^(n-1) + ... + c[n]`, as the eigenvalues of
/// its companion matrix; leading zero coefficients are dropped. Sorted by decreasing
/// modulus.
pub fn roots(c: &[f64]) -> Vec<Complex<f64>> {
    let c: Vec<f64> = c.iter().copied().skip_while(|&v| v == 0.0).collect();
    if c.len() < 2 {
        return Vec::new();
    }
    let n = c.len() - 1;
    let companion = DMatrix::from_fn(n, n, |i, j| {
        if i == 0 {
            -c[j + 1] / c[0]
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    let mut r: Vec<Complex<f64>> = companion.complex_eigenvalues().iter().copied().collect();
    r.sort_by(|x, y| y.norm().total_cmp(&x.norm()).then(y.re.total_cmp(&x.re)));
    r
}

/// Formats a root as `0.9894` or `0.5 ± 0.3i` (a complex pair is printed once, from its
/// member with the positive imaginary part).
pub fn format_roots(r: &[Complex<f64>]) -> String {
    if r.is_empty() {
        return "none".to_string();
    }
    let mut parts = Vec::new();
    for z in r {
        let tiny = 1e-9 * z.norm().max(1e-300);
        if z.im.abs() <= tiny {
            parts.push(format!("{:.4}", z.re));
        } else if z.im > 0.0 {
            parts.push(format!(
                "{:.4} ± {:.4}i (|z| = {:.4})",
                z.re,
                z.im,
                z.norm()
            ));
        }
    }
    parts.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_the_paper_model_match_the_control_notes() {
        let p = roots(&[1.0, -1.932, 1.092, -0.1577]);
        let expected = [0.9894, 0.7218, 0.2208];
        for (z, e) in p.iter().zip(expected) {
            assert!((z.re - e).abs() < 5e-4 && z.im.abs() < 1e-12, "{p:?}");
        }
        let z = roots(&[0.001269, 0.0004517, -0.0003498]);
        assert!(
            (z[0].re + 0.732).abs() < 1e-3 && (z[1].re - 0.376).abs() < 1e-3,
            "{z:?}"
        );
    }

    #[test]
    fn complex_roots_are_found() {
        // z^2 + 1
        let r = roots(&[1.0, 0.0, 1.0]);
        assert_eq!(r.len(), 2);
        assert!(r
            .iter()
            .all(|z| (z.norm() - 1.0).abs() < 1e-12 && z.re.abs() < 1e-12));
    }

    #[test]
    fn exact_data_give_the_exact_model() {
        let s = Structure {
            na: 2,
            nb: 2,
            delay: 2,
        };
        let truth = ArxEstimate {
            structure: s,
            a: vec![-1.5, 0.7],
            b: vec![0.0, 1.0, 0.5],
            a_std: vec![],
            b_std: vec![],
        };
        let u: Vec<f64> = (0..300)
            .map(|k| if (k * 7919 % 13) < 6 { 1.0 } else { -1.0 })
            .collect();
        let y = truth.simulate(&u, &[0.0; 3]);
        let est = least_squares(s, &u, &y).unwrap();
        for (e, t) in est
            .a
            .iter()
            .chain(&est.b)
            .zip(truth.a.iter().chain(&truth.b))
        {
            assert!((e - t).abs() < 1e-10, "{est:?}");
        }
        assert!((fit_over(&est, &u, &y, 200) - 100.0).abs() < 1e-6);
    }
}
