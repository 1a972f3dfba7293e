//! State observers for the canonical ARX realisation: the full-order prediction observer
//! (paper eq. 18) and the reduced-order observer.
//!
//! Both are stored as one linear recursion `z(k+1) = M z(k) + g_y y(k) + g_u u(k)` over plain
//! arrays, so one update costs `d^2 + 2d` multiply-adds for an observer of dimension `d`.
//!
//! **Reduced-order observer.** The paper's printed eq. 28 drops the term that carries
//! `y(k+1)` and does not estimate the state. This module implements the standard form
//! (Ogata), written with `eta = xb^ - K y` so that no future measurement is needed:
//!
//! ```text
//! F = Abb - K Aab
//! eta(k+1) = F eta(k) + (F K + Aba - K Aaa) y(k) + (Bb - K Ba) u(k)
//! xb^(k)   = eta(k) + K y(k),      x^(k) = [y(k); xb^(k)]
//! ```
//!
//! so the reduced-order estimate uses the current measurement, while the full-order
//! estimate `x^(k)` is predicted from measurements up to `k - 1`.

use crate::error::ConfigError;
use crate::model::{Mat, StateSpace, Vector};
use crate::placement::place_observer_poles;
use crate::MAX_STATES;

/// Which observer estimates the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ObserverKind {
    /// Full-order prediction observer `x^(k+1) = A x^ + B u + L (y - C x^)` (paper eq. 18).
    FullOrder,
    /// Reduced-order observer of the `n - 1` unmeasured states (corrected paper eq. 28).
    #[default]
    ReducedOrder,
}

/// A designed observer: its recursion and gains. The running state `z` it advances lives in
/// the controller's [`crate::DynamicState`] (`observer`), so a controller's state is one
/// value, copied out and back in as a whole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observer {
    kind: ObserverKind,
    /// Model order `n`.
    order: usize,
    /// Observer dimension `d` (`n` or `n - 1`).
    dim: usize,
    /// Recursion matrix `M` (row-major, `d x d` block used).
    m: [[f64; MAX_STATES]; MAX_STATES],
    /// Measurement input vector `g_y`.
    g_y: [f64; MAX_STATES],
    /// Control input vector `g_u`.
    g_u: [f64; MAX_STATES],
    /// Reduced order only: `K`, so that `xb^ = eta + K y`.
    k: [f64; MAX_STATES],
    /// [`Observer::has_canonical_shape`], found at design time (where `M` is built, so no
    /// caller keeps a copy of the observer to read it).
    canonical: bool,
}

impl Observer {
    /// Designs the observer of `kind` for `ss` with every pole at `pole` (0 <= pole < 1,
    /// checked by the caller).
    pub fn design(ss: &StateSpace, kind: ObserverKind, pole: f64) -> Result<Self, ConfigError> {
        let n = ss.order;
        let mut obs = Observer {
            kind,
            order: n,
            dim: 0,
            m: [[0.0; MAX_STATES]; MAX_STATES],
            g_y: [0.0; MAX_STATES],
            g_u: [0.0; MAX_STATES],
            k: [0.0; MAX_STATES],
            canonical: false,
        };
        match kind {
            ObserverKind::FullOrder => {
                let l = place_observer_poles(&ss.a, &ss.c(), n, pole)?;
                let m = ss.a - l * ss.c().transpose();
                obs.dim = n;
                obs.fill(&m, &l, &ss.b);
            }
            ObserverKind::ReducedOrder => {
                let d = n - 1;
                // Partition x = [xa; xb] with xa = y.
                let aaa = ss.a[(0, 0)];
                let aab = Vector::from_fn(|j, _| if j < d { ss.a[(0, j + 1)] } else { 0.0 });
                let aba = Vector::from_fn(|i, _| if i < d { ss.a[(i + 1, 0)] } else { 0.0 });
                let abb = Mat::from_fn(|i, j| {
                    if i < d && j < d {
                        ss.a[(i + 1, j + 1)]
                    } else {
                        0.0
                    }
                });
                let ba = ss.b[0];
                let bb = Vector::from_fn(|i, _| if i < d { ss.b[i + 1] } else { 0.0 });

                let k = place_observer_poles(&abb, &aab, d, pole)?;
                let f = abb - k * aab.transpose();
                let g_y = f * k + aba - k * aaa;
                let g_u = bb - k * ba;
                obs.dim = d;
                obs.fill(&f, &g_y, &g_u);
                obs.k = to_array(&k);
            }
        }
        obs.canonical = obs.find_canonical_shape();
        Ok(obs)
    }

    fn fill(&mut self, m: &Mat, g_y: &Vector, g_u: &Vector) {
        for i in 0..self.dim {
            for j in 0..self.dim {
                self.m[i][j] = m[(i, j)];
            }
        }
        self.g_y = to_array(g_y);
        self.g_u = to_array(g_u);
    }

    /// The state estimate `x^(k)` from the running state `z` and the measurement `y(k)`
    /// (entries past the order are 0).
    #[inline]
    pub fn estimate(&self, z: &[f64; MAX_STATES], y: f64) -> [f64; MAX_STATES] {
        let mut x = [0.0; MAX_STATES];
        // Iterators over the fixed-length arrays, not indices of run-time value: the update
        // path has no bounds check, so it provably cannot panic (`make embedded` checks it).
        match self.kind {
            ObserverKind::FullOrder => {
                for (x, z) in x.iter_mut().zip(z).take(self.order) {
                    *x = *z;
                }
            }
            ObserverKind::ReducedOrder => {
                x[0] = y;
                let unmeasured = x.iter_mut().skip(1).zip(z).zip(&self.k);
                for ((x, z), k) in unmeasured.take(self.dim) {
                    *x = z + k * y;
                }
            }
        }
        x
    }

    /// The running state after `z` for one sample with measurement `y(k)` and applied input
    /// `u(k)` (zero past the observer's dimension).
    #[inline]
    pub fn next_state(&self, z: &[f64; MAX_STATES], y: f64, u: f64) -> [f64; MAX_STATES] {
        let mut next = [0.0; MAX_STATES];
        for (i, out) in next.iter_mut().enumerate().take(self.dim) {
            let row = &self.m[i];
            let mut acc = self.g_y[i] * y + self.g_u[i] * u;
            for (m, z) in row.iter().zip(z).take(self.dim) {
                acc += m * z;
            }
            *out = acc;
        }
        next
    }

    /// [`Observer::estimate`] with the dimensions fixed at compile time: the `O` entries of
    /// `x^(k)` (the observed order: `n`, or `n + 1` offset-free) from the `D` entries of `z`
    /// (`D = O` full order, `D = O - 1` reduced order). The same operations as the general
    /// function, for the controller's fixed-order update path.
    #[inline(always)]
    pub(crate) fn estimate_fixed<const O: usize, const D: usize>(
        &self,
        z: &[f64; MAX_STATES],
        y: f64,
    ) -> [f64; O] {
        const { assert!(O <= MAX_STATES && (D == O || D + 1 == O)) };
        if D == O {
            // Full order: x^(k) = z(k).
            let mut x = [0.0; O];
            for (x, z) in x.iter_mut().zip(z) {
                *x = *z;
            }
            x
        } else {
            // Reduced order: x^(k) = [y(k); eta(k) + K y(k)].
            let mut x = [y; O];
            for ((x, z), k) in x.iter_mut().skip(1).zip(z).zip(&self.k) {
                *x = z + k * y;
            }
            x
        }
    }

    /// [`Observer::next_state`] for an observer of dimension `D` fixed at compile time:
    /// `z(k+1) = M z(k) + g_y y(k) + g_u u(k)`, its `D` entries only, each summed in the
    /// general function's order.
    #[inline(always)]
    pub(crate) fn next_state_fixed<const D: usize>(
        &self,
        z: &[f64; MAX_STATES],
        y: f64,
        u: f64,
    ) -> [f64; D] {
        const { assert!(D <= MAX_STATES) };
        let mut next = [0.0; D];
        let gains = self.g_y.iter().zip(&self.g_u);
        for ((out, row), (g_y, g_u)) in next.iter_mut().zip(&self.m).zip(gains) {
            let mut acc = g_y * y + g_u * u;
            for (m, z) in row.iter().zip(z).take(D) {
                acc += m * z;
            }
            *out = acc;
        }
        next
    }

    /// [`Observer::next_state_fixed`] summed over the non-zero terms of `M` only, for an
    /// observer of the canonical shape without a disturbance column
    /// ([`Observer::has_canonical_shape`], checked at design time), when that gives the
    /// full sum's bits and the update has not overflowed: `Some(z(k+1))` when every entry
    /// of it and `unconstrained` (the law's control) are finite and non-zero, else `None`,
    /// and the caller sums in full and tests the overflow itself.
    ///
    /// The terms summed are column 0 (the gain on `y`) and the ones above the diagonal,
    /// where `1 * z_j` is `z_j` itself. Leaving out a term `0 * z_j` (a zero of the sign of
    /// `z_j` while `z_j` is finite) changes no sum but one that is a zero: adding a zero to
    /// a non-zero sum leaves it, to `+0` leaves `+0`, and only `-0 + +0` differs (`+0`)
    /// from `-0`. Followed through the sum, the two results differ only when the one without
    /// the zero terms is `-0`; a non-zero result is the full sum's. And a non-finite `z_j`
    /// makes a result non-finite here too (`z_0` is multiplied in every row, every other
    /// `z_j` added in row `j - 1`), so finite results vouch for `z`. One test covers all
    /// of it: the product of the entries and `unconstrained` is finite and non-zero only if
    /// each of them is (a product that overflows or underflows takes the full sum, which
    /// is then merely not needed).
    #[inline(always)]
    pub(crate) fn next_state_sparse<const D: usize>(
        &self,
        z: &[f64; MAX_STATES],
        y: f64,
        u: f64,
        unconstrained: f64,
    ) -> Option<[f64; D]> {
        const { assert!(D <= MAX_STATES) };
        let mut next = [0.0; D];
        let gains = self.g_y.iter().zip(&self.g_u);
        for (i, ((out, row), (g_y, g_u))) in next.iter_mut().zip(&self.m).zip(gains).enumerate() {
            let mut acc = g_y * y + g_u * u;
            // The column of `y` (the full observer's gain `L`).
            acc += row[0] * z[0];
            // The shift of the canonical form, `M[i][i+1] = 1`, in every row but the last.
            let shift = i + 1;
            if shift < D {
                if let Some(z) = z.get(shift) {
                    acc += *z;
                }
            }
            // Every other entry of M is a structural zero.
            *out = acc;
        }
        let product = next.iter().fold(unconstrained, |p, v| p * v);
        // Finite and non-zero: the magnitude's bits, less one, below those of infinity,
        // less one (0 wraps to the top; infinity and NaN are at or above it).
        let magnitude = product.to_bits() << 1;
        let infinity = f64::INFINITY.to_bits() << 1;
        if magnitude.wrapping_sub(1) < infinity - 1 {
            Some(next)
        } else {
            None
        }
    }

    /// Whether `M` has the shape of the canonical realisation without a disturbance column,
    /// which [`Observer::next_state_sparse`] relies on: entries in column 0, exactly 1 above
    /// the diagonal, `+0` everywhere else. Both observers of
    /// [`crate::model::ArxModel::state_space`] have it (the gains change only the column of
    /// `y`); a controller whose observer had not would take the general update where the
    /// sparse sum would be used.
    ///
    /// Read from the design (where it is found once): checked on the observer held in
    /// [`crate::PfcController::new`], it cost that function a third copy of the observer
    /// on the stack, on the deepest path of the controller's initialisation.
    pub(crate) fn has_canonical_shape(&self) -> bool {
        self.canonical
    }

    /// [`Observer::has_canonical_shape`] found from `M`, at design time.
    fn find_canonical_shape(&self) -> bool {
        let d = self.dim;
        self.m.iter().take(d).enumerate().all(|(i, row)| {
            row.iter().take(d).enumerate().all(|(j, m)| {
                if j == 0 {
                    true
                } else if j == i + 1 {
                    m.to_bits() == 1.0f64.to_bits()
                } else {
                    m.to_bits() == 0.0f64.to_bits()
                }
            })
        })
    }

    /// The number of entries of the state estimate and of the running state this observer
    /// computes (the model's order, plus one offset-free; and the observer's dimension):
    /// the entries past them are zero.
    #[inline]
    pub fn used_entries(&self) -> (usize, usize) {
        (self.order, self.dim)
    }

    /// `z` as a running state of this observer: the entries past its dimension zeroed.
    pub fn running_state(&self, z: &[f64; MAX_STATES]) -> [f64; MAX_STATES] {
        let mut out = [0.0; MAX_STATES];
        for (mine, given) in out.iter_mut().zip(z).take(self.dim) {
            *mine = *given;
        }
        out
    }
}

fn to_array(v: &Vector) -> [f64; MAX_STATES] {
    let mut out = [0.0; MAX_STATES];
    out.copy_from_slice(v.as_slice());
    out
}
