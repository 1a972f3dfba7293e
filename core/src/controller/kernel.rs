//! The arithmetic of one update, in two forms that compute the same values bit for bit.
//!
//! For a model of order `n` whose observer has dimension `d`, one update is
//!
//! ```text
//! x^(k)  = z(k)                          full order      (d = n, n + 1 offset-free)
//!        = [y(k); z(k) + K y(k)]         reduced order   (d = n - 1, n offset-free)
//! d^(k)  = x^_(n+1)(k)                   offset-free, else 0
//! u*(k)  = (r - (r - y(k)) alpha^n1 - P x^(k)) / H - d^(k)
//! z(k+1) = M z(k) + g_y y(k) + g_u u(k)  with the applied (clipped, held) u(k)
//! ```
//!
//! ([`crate::observer`] and [`crate::law`] derive it). [`Generic`] runs it with loops of
//! run-time length over the fixed-size arrays of the design, for every order, observer and
//! option. [`Fixed`] runs it with `n` and `d` known at compile time: every loop unrolled,
//! only the used entries computed and stored, no branch on the observer kind or on
//! offset-free control. Both execute the same floating-point operations in the same order
//! (no fused multiply-add, no reassociation), so they agree bit for bit; the unit tests of
//! this module compare them over long runs for every order, observer and option.
//!
//! The controller chooses its path once, at design time ([`UpdatePath`]).

use super::{DynamicState, PfcController};
use crate::observer::ObserverKind;
use crate::{MAX_ORDER, MAX_STATES};

/// One update's arithmetic, as [`PfcController::update`] runs it between the input checks
/// and the hold logic.
pub(super) trait Kernel {
    /// The estimate `x^(k)` (the model's states, then `d^` offset-free).
    type Estimate;
    /// The observer's next running state `z(k+1)`.
    type Next;
    /// `x^(k)` from the running state `z(k)` and the measurement `y(k)`.
    fn estimate(c: &PfcController, z: &[f64; MAX_STATES], y: f64) -> Self::Estimate;
    /// `d^(k)`: the entry of `x^(k)` after the model's states offset-free, else 0.
    fn disturbance(c: &PfcController, x: &Self::Estimate) -> f64;
    /// The law's control `(r - (r - y) alpha^n1 - P x^) / H`, before `d^` is cancelled.
    fn control(c: &PfcController, r: f64, y: f64, x: &Self::Estimate) -> f64;
    /// `z(k+1)` for the applied input `u(k)`.
    fn next_state(c: &PfcController, z: &[f64; MAX_STATES], y: f64, u: f64) -> Self::Next;
    /// 0 when `unconstrained` and every computed entry of `next` are finite, NaN otherwise
    /// (`v * 0` is 0 for a finite `v`; summed without an early exit, branch-free).
    fn overflow(c: &PfcController, unconstrained: f64, next: &Self::Next) -> f64;
    /// Stores `z(k+1)` and the model's states of `x^(k)` (the entries past them stay zero:
    /// [`PfcController::restore`] and the updates keep them so).
    fn store(order: usize, state: &mut DynamicState, x: &Self::Estimate, next: &Self::Next);
}

/// The update for any order, observer and option: loops of run-time length.
pub(super) struct Generic;

impl Kernel for Generic {
    type Estimate = [f64; MAX_STATES];
    type Next = [f64; MAX_STATES];

    #[inline(always)]
    fn estimate(c: &PfcController, z: &[f64; MAX_STATES], y: f64) -> Self::Estimate {
        c.observer.estimate(z, y)
    }

    #[inline(always)]
    fn disturbance(c: &PfcController, x: &Self::Estimate) -> f64 {
        // (`order < MAX_STATES` always; the `min` lets the compiler see it: no bounds
        // check.)
        if c.config.offset_free {
            x[c.ss.order.min(MAX_STATES - 1)]
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn control(c: &PfcController, r: f64, y: f64, x: &Self::Estimate) -> f64 {
        c.law.control(r, y, x)
    }

    #[inline(always)]
    fn next_state(c: &PfcController, z: &[f64; MAX_STATES], y: f64, u: f64) -> Self::Next {
        c.observer.next_state(z, y, u)
    }

    #[inline(always)]
    fn overflow(c: &PfcController, unconstrained: f64, next: &Self::Next) -> f64 {
        // Only the entries the observer computes: the others are 0 and would add nothing.
        let (_, dim) = c.observer.used_entries();
        next.iter()
            .take(dim)
            .fold(unconstrained * 0.0, |acc, v| acc + v * 0.0)
    }

    #[inline(always)]
    fn store(order: usize, state: &mut DynamicState, x: &Self::Estimate, next: &Self::Next) {
        // Fixed-length copies (a copy of run-time length becomes a memcpy call on the hot
        // path; a zip, not `copy_from_slice`, whose length check is a panic path the update
        // must not have). `x` is zero past the observed order; offset-free its entry
        // `order` is `d^`, not a model state.
        state.observer = *next;
        for (i, (s, e)) in state.x_hat.iter_mut().zip(x).enumerate() {
            *s = if i < order { *e } else { 0.0 };
        }
    }
}

/// The update for a model of order `N` with an estimate of `O` entries (`N`, or `N + 1`
/// offset-free) and an observer of dimension `D` (`O` full order, `O - 1` reduced order),
/// all known at compile time.
pub(super) struct Fixed<const N: usize, const O: usize, const D: usize>;

impl<const N: usize, const O: usize, const D: usize> Kernel for Fixed<N, O, D> {
    type Estimate = [f64; O];
    type Next = [f64; D];

    #[inline(always)]
    fn estimate(c: &PfcController, z: &[f64; MAX_STATES], y: f64) -> Self::Estimate {
        const { assert!(N >= 1 && N <= MAX_ORDER && (O == N || O == N + 1)) };
        c.observer.estimate_fixed::<O, D>(z, y)
    }

    #[inline(always)]
    fn disturbance(_: &PfcController, x: &Self::Estimate) -> f64 {
        // Present only offset-free (`O = N + 1`).
        x.get(N).copied().unwrap_or(0.0)
    }

    #[inline(always)]
    fn control(c: &PfcController, r: f64, y: f64, x: &Self::Estimate) -> f64 {
        c.law.control_fixed::<N, O>(r, y, x)
    }

    #[inline(always)]
    fn next_state(c: &PfcController, z: &[f64; MAX_STATES], y: f64, u: f64) -> Self::Next {
        c.observer.next_state_fixed::<D>(z, y, u)
    }

    #[inline(always)]
    fn overflow(_: &PfcController, unconstrained: f64, next: &Self::Next) -> f64 {
        next.iter()
            .fold(unconstrained * 0.0, |acc, v| acc + v * 0.0)
    }

    #[inline(always)]
    fn store(_: usize, state: &mut DynamicState, x: &Self::Estimate, next: &Self::Next) {
        for (s, v) in state.observer.iter_mut().zip(next) {
            *s = *v;
        }
        for (s, e) in state.x_hat.iter_mut().zip(x).take(N) {
            *s = *e;
        }
    }
}

/// Which arithmetic a controller's updates run: a [`Fixed`] path for the specialised
/// configurations (the paper's third-order model with either observer, plain or
/// offset-free), [`Generic`] for every other.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum UpdatePath {
    /// Any order, observer and option.
    Generic,
    /// `n = 3`, reduced-order observer (`d = 2`).
    Reduced3,
    /// `n = 3`, full-order observer (`d = 3`).
    Full3,
    /// `n = 3`, reduced-order observer, offset-free (`d = 3`).
    Reduced3OffsetFree,
    /// `n = 3`, full-order observer, offset-free (`d = 4`).
    Full3OffsetFree,
}

impl UpdatePath {
    /// The path for a model of `order` with observer `kind`, offset-free or not.
    pub(super) fn select(order: usize, kind: ObserverKind, offset_free: bool) -> Self {
        match (order, kind, offset_free) {
            (3, ObserverKind::ReducedOrder, false) => UpdatePath::Reduced3,
            (3, ObserverKind::FullOrder, false) => UpdatePath::Full3,
            (3, ObserverKind::ReducedOrder, true) => UpdatePath::Reduced3OffsetFree,
            (3, ObserverKind::FullOrder, true) => UpdatePath::Full3OffsetFree,
            _ => UpdatePath::Generic,
        }
    }
}
