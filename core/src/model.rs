//! The ARX plant model and its observable canonical state-space realisation.
//!
//! The model is `A(z^-1) y(k) = B(z^-1) u(k)` with
//! `A = 1 + a1 z^-1 + ... + an z^-n` and `B = b1 z^-1 + ... + bn z^-n`:
//! `b[i]` multiplies `u(k-i)`, and leading zeros in `b` are extra input delay.

use crate::error::ConfigError;
use crate::{MAX_ORDER, MAX_STATES};
use nalgebra::{SMatrix, SVector};

/// Square matrix of the largest state dimension. A system of order `n` occupies the
/// top-left `n x n` block; everything outside it is zero.
pub type Mat = SMatrix<f64, MAX_STATES, MAX_STATES>;
/// Column vector of the largest state dimension (entries past the order are zero).
pub type Vector = SVector<f64, MAX_STATES>;

/// Names of the ARX coefficients, used in error messages (`a[1]` .. `a[8]`).
pub(crate) const A_NAMES: [&str; MAX_ORDER] = [
    "a[1]", "a[2]", "a[3]", "a[4]", "a[5]", "a[6]", "a[7]", "a[8]",
];
/// Names of the ARX coefficients, used in error messages (`b[1]` .. `b[8]`).
pub(crate) const B_NAMES: [&str; MAX_ORDER] = [
    "b[1]", "b[2]", "b[3]", "b[4]", "b[5]", "b[6]", "b[7]", "b[8]",
];

/// The allowed values of an ARX coefficient, as error messages state them.
pub(crate) const COEFFICIENT_RANGE: &str = "a finite number (0 for an unused coefficient)";

/// A validated ARX model of order 1 to [`MAX_ORDER`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArxModel {
    a: [f64; MAX_ORDER],
    b: [f64; MAX_ORDER],
    order: usize,
}

impl ArxModel {
    /// The paper's third-order model of the Intelligent Pneumatic Actuator (Ts = 0.01 s,
    /// u = valve command, y = position in mm), taken from its transfer function (eq. 1-2);
    /// the paper's printed A and B matrices contain misprints and are not used.
    pub const PAPER_A: [f64; 3] = [-1.932, 1.092, -0.1577];
    /// Numerator coefficients `b[1..3]` of the paper's model.
    pub const PAPER_B: [f64; 3] = [0.001269, 0.0004517, -0.0003498];

    /// The paper's model.
    pub fn paper() -> Self {
        // The paper's coefficients are finite and non-zero: this cannot fail.
        match Self::new(&Self::PAPER_A, &Self::PAPER_B) {
            Ok(m) => m,
            Err(_) => unreachable!("the paper's model is valid"),
        }
    }

    /// Builds a model from `a[1..]` and `b[1..]` (index 0 of each slice is `a1`, `b1`).
    ///
    /// The order is the highest index with a non-zero coefficient in either array. Slices may
    /// be longer than [`MAX_ORDER`] as long as the extra entries are zero.
    pub fn new(a: &[f64], b: &[f64]) -> Result<Self, ConfigError> {
        let mut order = 0;
        for (names, coeffs) in [(&A_NAMES, a), (&B_NAMES, b)] {
            for (i, &c) in coeffs.iter().enumerate() {
                if !c.is_finite() {
                    return Err(ConfigError::NotFinite {
                        parameter: names.get(i).copied().unwrap_or("ARX coefficient"),
                        allowed: COEFFICIENT_RANGE,
                    });
                }
                if c != 0.0 {
                    order = order.max(i + 1);
                }
            }
        }
        if order == 0 {
            return Err(ConfigError::EmptyModel);
        }
        if order > MAX_ORDER {
            return Err(ConfigError::OrderTooHigh { order });
        }
        let mut model = ArxModel {
            a: [0.0; MAX_ORDER],
            b: [0.0; MAX_ORDER],
            order,
        };
        for (dst, src) in [(&mut model.a, a), (&mut model.b, b)] {
            let len = src.len().min(MAX_ORDER);
            dst[..len].copy_from_slice(&src[..len]);
        }
        Ok(model)
    }

    /// The model order `n`.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Denominator coefficients `a[1..=MAX_ORDER]` (zero past the order).
    pub fn a(&self) -> &[f64; MAX_ORDER] {
        &self.a
    }

    /// Numerator coefficients `b[1..=MAX_ORDER]` (zero past the order).
    pub fn b(&self) -> &[f64; MAX_ORDER] {
        &self.b
    }

    /// Static gain `B(1) / A(1)` (output units per input unit); infinite for a model with an
    /// integrator.
    pub fn dc_gain(&self) -> f64 {
        let num: f64 = self.b.iter().sum();
        let den: f64 = 1.0 + self.a.iter().sum::<f64>();
        num / den
    }

    /// The observable canonical realisation: `A_ss` has `-a` in its first column and an
    /// identity above the diagonal, `B_ss = b`, `C = [1 0 ... 0]`, so `x1 = y`.
    pub fn state_space(&self) -> StateSpace {
        let n = self.order;
        let mut a = Mat::zeros();
        let mut b = Vector::zeros();
        for i in 0..n {
            a[(i, 0)] = -self.a[i];
            if i + 1 < n {
                a[(i, i + 1)] = 1.0;
            }
            b[i] = self.b[i];
        }
        StateSpace { a, b, order: n }
    }
}

impl Default for ArxModel {
    fn default() -> Self {
        Self::paper()
    }
}

/// A state-space model `x(k+1) = A x(k) + B u(k)`, `y(k) = x1(k)`, in the top-left block
/// of fixed-size matrices (order at most [`MAX_STATES`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSpace {
    /// State matrix (order x order block used).
    pub a: Mat,
    /// Input vector.
    pub b: Vector,
    /// Model order `n`.
    pub order: usize,
}

impl StateSpace {
    /// The model augmented with a constant input disturbance `d`, which enters like `u`:
    /// `x(k+1) = A x + B (u + d)`, `d(k+1) = d`. The state is `[x; d]` (order `n + 1`) and
    /// the output is still `x1`. A dead band, friction or a gain error look like such a
    /// disturbance to the controller; estimating it makes the law offset-free.
    pub fn with_input_disturbance(&self) -> StateSpace {
        let n = self.order;
        debug_assert!(n < MAX_STATES);
        let mut a = self.a;
        for i in 0..n {
            a[(i, n)] = self.b[i];
        }
        a[(n, n)] = 1.0;
        StateSpace {
            a,
            b: self.b,
            order: n + 1,
        }
    }

    /// The output row `C = [1 0 ... 0]`.
    pub fn c(&self) -> Vector {
        let mut c = Vector::zeros();
        c[0] = 1.0;
        c
    }
}
