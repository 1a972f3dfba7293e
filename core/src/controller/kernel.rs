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
//! this module compare them over long runs for every order, observer and option. (One
//! exception, with the same bits: for the full-order observer without offset-free control
//! the fixed path leaves out the structural zeros and ones of `M`, and sums in full when
//! that could change a bit, `Observer::next_state_sparse`.)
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
    /// Whether the path runs the hold logic when it is on (only offset-free can it be on):
    /// false for the paths of controllers whose logic is off.
    const HOLD: bool;
    /// `x^(k)` from the running state `z(k)` and the measurement `y(k)`.
    fn estimate(c: &PfcController, z: &[f64; MAX_STATES], y: f64) -> Self::Estimate;
    /// `d^(k)`: the entry of `x^(k)` after the model's states offset-free, else 0.
    fn disturbance(c: &PfcController, x: &Self::Estimate) -> f64;
    /// The law's control `(r - (r - y) alpha^n1 - P x^) / H`, before `d^` is cancelled.
    fn control(c: &PfcController, r: f64, y: f64, x: &Self::Estimate) -> f64;
    /// `z(k+1)` for the applied input `u(k)`.
    fn next_state(c: &PfcController, z: &[f64; MAX_STATES], y: f64, u: f64) -> Self::Next;
    /// Whether `unconstrained` or a computed entry of `next` is not finite: whether a sum of
    /// `v * 0` over them, 0 for finite values and NaN otherwise, is NaN (summed without an
    /// early exit, branch-free).
    fn overflowed(c: &PfcController, unconstrained: f64, next: &Self::Next) -> bool;
    /// `z(k+1)` for the applied input `u(k)`, or `None` when the update overflowed
    /// ([`Kernel::overflowed`]).
    #[inline(always)]
    fn advance(
        c: &PfcController,
        z: &[f64; MAX_STATES],
        y: f64,
        u: f64,
        unconstrained: f64,
    ) -> Option<Self::Next>
    where
        Self: Sized,
    {
        full_sum_advance::<Self>(c, z, y, u, unconstrained)
    }
    /// Stores `z(k+1)` and the model's states of `x^(k)` (the entries past them stay zero:
    /// [`PfcController::restore`] and the updates keep them so).
    fn store(order: usize, state: &mut DynamicState, x: &Self::Estimate, next: &Self::Next);
}

/// The update for any order, observer and option: loops of run-time length.
pub(super) struct Generic;

impl Kernel for Generic {
    type Estimate = [f64; MAX_STATES];
    type Next = [f64; MAX_STATES];
    const HOLD: bool = true;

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
    fn overflowed(c: &PfcController, unconstrained: f64, next: &Self::Next) -> bool {
        // Only the entries the observer computes: the others are 0 and would add nothing.
        let (_, dim) = c.observer.used_entries();
        next.iter()
            .take(dim)
            .fold(unconstrained * 0.0, |acc, v| acc + v * 0.0)
            .is_nan()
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
/// all known at compile time. Offset-free, the hold logic runs when it is on, unless `HOLD`
/// is false: then the path is for a controller whose logic is off, and has no code of it.
pub(super) struct Fixed<const N: usize, const O: usize, const D: usize, const HOLD: bool = true>;

/// [`Kernel::advance`] by the full sum: `z(k+1)` ([`Kernel::next_state`]), or `None` when
/// the update overflowed ([`Kernel::overflowed`]).
#[inline(always)]
fn full_sum_advance<K: Kernel>(
    c: &PfcController,
    z: &[f64; MAX_STATES],
    y: f64,
    u: f64,
    unconstrained: f64,
) -> Option<K::Next> {
    let next = K::next_state(c, z, y, u);
    if K::overflowed(c, unconstrained, &next) {
        None
    } else {
        Some(next)
    }
}

impl<const N: usize, const O: usize, const D: usize, const HOLD: bool> Kernel
    for Fixed<N, O, D, HOLD>
{
    type Estimate = [f64; O];
    type Next = [f64; D];
    const HOLD: bool = O > N && HOLD;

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
    fn overflowed(_: &PfcController, unconstrained: f64, next: &Self::Next) -> bool {
        if cfg!(target_os = "none") {
            // On a microcontroller, where every operation on doubles is a library call, one
            // sum in order, as the generic path's.
            return next
                .iter()
                .fold(unconstrained * 0.0, |acc, v| acc + v * 0.0)
                .is_nan();
        }
        // Two running sums, of the even and the odd entries of `next`, `unconstrained` with
        // the even ones for an even `D`, else with the odd ones: pairs of entries, as `next`
        // holds them, make vector operations. The verdict does not depend on the order of
        // the sum (zeros sum to zero, a NaN anywhere makes it NaN), so it is the generic
        // path's. (The empty sum starts at 0, or at -0, which adding leaves out; these
        // choices gave the fewest instructions on the paper's paths,
        // `bench/update_instructions.sh`.)
        let mut sums = if D % 2 == 0 {
            [unconstrained * 0.0, 0.0]
        } else {
            [-0.0, unconstrained * 0.0]
        };
        for (i, v) in next.iter().enumerate() {
            sums[i % 2] += v * 0.0;
        }
        sums[0].is_nan() | sums[1].is_nan()
    }

    #[inline(always)]
    fn advance(
        c: &PfcController,
        z: &[f64; MAX_STATES],
        y: f64,
        u: f64,
        unconstrained: f64,
    ) -> Option<Self::Next> {
        // The full-order observer without offset-free control (`D = O = N`): first the sum
        // over the non-zero terms of M, which is the full sum's and passes the overflow
        // test when its entries and the control are finite and non-zero (see
        // `Observer::next_state_sparse`; the controller takes this path only for an
        // observer of the canonical shape). For the reduced-order observer of the paper's
        // model it would leave out one term against the test, and offset-free the
        // disturbance's column is full: there the full sum gave fewer instructions per FMI
        // cycle (`tests/c/instructions.sh`).
        if D == N && O == N {
            if let Some(next) = c.observer.next_state_sparse::<D>(z, y, u, unconstrained) {
                return Some(next);
            }
        }
        full_sum_advance::<Self>(c, z, y, u, unconstrained)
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
/// offset-free, with and without the hold logic), [`Generic`] for every other.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum UpdatePath {
    /// Any order, observer and option.
    Generic,
    /// `n = 3`, reduced-order observer (`d = 2`).
    Reduced3,
    /// `n = 3`, full-order observer (`d = 3`).
    Full3,
    /// `n = 3`, reduced-order observer, offset-free (`d = 3`), the hold logic off.
    Reduced3OffsetFree,
    /// `n = 3`, full-order observer, offset-free (`d = 4`), the hold logic off.
    Full3OffsetFree,
    /// `n = 3`, reduced-order observer, offset-free, the hold logic on.
    Reduced3Hold,
    /// `n = 3`, full-order observer, offset-free, the hold logic on.
    Full3Hold,
}

impl UpdatePath {
    /// The path for a model of `order` with observer `kind`, offset-free or not, the hold
    /// logic on (`hold`) or off.
    ///
    /// `canonical` says whether the observer's recursion has the canonical shape
    /// ([`crate::observer::Observer::has_canonical_shape`]), which only the sum over the
    /// non-zero terms of [`UpdatePath::Full3`] relies on: without it, that configuration
    /// takes the generic path. The other fixed paths sum in full and do not depend on it.
    pub(super) fn select(
        order: usize,
        kind: ObserverKind,
        offset_free: bool,
        hold: bool,
        canonical: bool,
    ) -> Self {
        match (order, kind, offset_free, hold) {
            (3, ObserverKind::ReducedOrder, false, _) => UpdatePath::Reduced3,
            (3, ObserverKind::FullOrder, false, _) if canonical => UpdatePath::Full3,
            (3, ObserverKind::ReducedOrder, true, false) => UpdatePath::Reduced3OffsetFree,
            (3, ObserverKind::FullOrder, true, false) => UpdatePath::Full3OffsetFree,
            (3, ObserverKind::ReducedOrder, true, true) => UpdatePath::Reduced3Hold,
            (3, ObserverKind::FullOrder, true, true) => UpdatePath::Full3Hold,
            _ => UpdatePath::Generic,
        }
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    //! The fixed paths against the generic one, for every order the crate supports (also
    //! those the controller does not specialise: the kernels are checked before a
    //! configuration is given one), both observers, offset-free on and off, the hold logic
    //! on and off: closed loops on an actuator with friction, dead band, delay and encoder
    //! quantization, setpoint steps, measurement noise and now and then inputs that make
    //! the update overflow. u, the refusals and the whole running state must agree bit for
    //! bit at every sample.

    use super::*;
    use crate::actuator::{ActuatorEffects, ActuatorPlant};
    use crate::error::InputError;
    use crate::hold::HoldMode;
    use crate::lcg::Lcg;
    use crate::model::ArxModel;
    use crate::observer::Observer;
    use crate::sim::Plant;
    use crate::PfcConfig;

    /// `update_with::<Fixed<..>>` for the controller's own order, observer and option.
    fn fixed_update(c: &mut PfcController, r: f64, y: f64) -> Result<f64, InputError> {
        macro_rules! orders {
            ($($n:literal),*) => {
                match (c.ss.order, c.config.observer, c.config.offset_free) {
                    $(
                        ($n, ObserverKind::FullOrder, false) => {
                            c.update_with::<Fixed<$n, $n, $n>>(r, y)
                        }
                        ($n, ObserverKind::ReducedOrder, false) => {
                            c.update_with::<Fixed<$n, $n, { $n - 1 }>>(r, y)
                        }
                        ($n, ObserverKind::FullOrder, true) => {
                            c.update_with::<Fixed<$n, { $n + 1 }, { $n + 1 }>>(r, y)
                        }
                        ($n, ObserverKind::ReducedOrder, true) => {
                            c.update_with::<Fixed<$n, { $n + 1 }, $n>>(r, y)
                        }
                    )*
                    (order, ..) => panic!("order {order} has no fixed path"),
                }
            };
        }
        orders!(1, 2, 3, 4, 5, 6, 7, 8)
    }

    /// A stable ARX model of order `n`: poles at the first `n` of a fixed list, a positive
    /// numerator scaled to the paper model's static gain (about 0.6 mm per unit of u, which
    /// the actuator effects of the runs are made for).
    fn model(n: usize) -> ([f64; MAX_ORDER], [f64; MAX_ORDER]) {
        const POLES: [f64; MAX_ORDER] = [0.95, 0.6, -0.3, 0.4, 0.2, -0.1, 0.5, 0.3];
        // Coefficients of prod (1 - p z^-1), highest power of z^-1 last.
        let mut poly = [0.0; MAX_ORDER + 1];
        poly[0] = 1.0;
        for (i, p) in POLES.iter().take(n).enumerate() {
            for j in (1..=i + 1).rev() {
                poly[j] -= p * poly[j - 1];
            }
        }
        let mut a = [0.0; MAX_ORDER];
        a.copy_from_slice(&poly[1..]);
        let mut b = [0.0; MAX_ORDER];
        for (i, b) in b.iter_mut().take(n).enumerate() {
            *b = 1.0 / (i + 1) as f64;
        }
        let scale = 0.6 * poly.iter().sum::<f64>() / b.iter().sum::<f64>();
        for b in &mut b {
            *b *= scale;
        }
        (a, b)
    }

    /// Bit patterns of the fields of a running state (the reals, then the hold state's
    /// counters and flag), for exact comparison (`==` would call 0.0 and -0.0 equal).
    fn bits(s: &DynamicState) -> Vec<u64> {
        let h = s.hold.fields();
        s.observer
            .iter()
            .chain(&s.x_hat)
            .chain(&[s.disturbance, s.u])
            .chain(&h.reals)
            .map(|v| v.to_bits())
            .chain([h.mode, h.phase, h.still, u32::from(h.started)].map(u64::from))
            .collect()
    }

    fn result_bits(r: Result<f64, InputError>) -> Result<u64, InputError> {
        r.map(f64::to_bits)
    }

    fn configs() -> Vec<PfcConfig> {
        let mut out = Vec::new();
        for n in 1..=MAX_ORDER {
            let (a, b) = model(n);
            for observer in [ObserverKind::ReducedOrder, ObserverKind::FullOrder] {
                for (offset_free, hold_band) in [(false, 0.0), (true, 0.0), (true, 0.01)] {
                    out.push(PfcConfig {
                        a,
                        b,
                        alpha: 0.9,
                        coincidence_horizon: 4,
                        observer,
                        observer_pole: 0.4,
                        offset_free,
                        hold_band,
                        ..PfcConfig::paper()
                    });
                }
            }
        }
        // The paper's model and settings, as the FMU runs them by default.
        for observer in [ObserverKind::ReducedOrder, ObserverKind::FullOrder] {
            for (offset_free, hold_band) in [(false, 0.0), (true, 0.0), (true, 0.01)] {
                out.push(PfcConfig {
                    observer,
                    offset_free,
                    hold_band,
                    ..PfcConfig::paper()
                });
            }
        }
        out
    }

    #[test]
    fn offset_free_controllers_without_the_hold_logic_take_the_paths_without_it() {
        for (observer, off, on) in [
            (
                ObserverKind::ReducedOrder,
                UpdatePath::Reduced3OffsetFree,
                UpdatePath::Reduced3Hold,
            ),
            (
                ObserverKind::FullOrder,
                UpdatePath::Full3OffsetFree,
                UpdatePath::Full3Hold,
            ),
        ] {
            for (hold_band, want) in [(0.0, off), (0.01, on)] {
                let config = PfcConfig {
                    observer,
                    offset_free: true,
                    hold_band,
                    ..PfcConfig::paper()
                };
                let c = PfcController::new(&config).expect("a valid configuration");
                assert_eq!(c.path, want, "{config:?}");
                assert_eq!(c.hold.is_on(), hold_band > 0.0, "{config:?}");
            }
        }
    }

    #[test]
    fn every_observer_of_the_canonical_realisation_has_the_canonical_shape() {
        let mut plain = 0;
        for config in configs() {
            let c = PfcController::new(&config).expect("a valid configuration");
            // Without a disturbance column: the observers of the plain law, the only ones
            // whose shape a path (the sparse sum of `Full3`) relies on.
            if !config.offset_free {
                assert!(c.observer.has_canonical_shape(), "{config:?}");
                plain += 1;
            }
        }
        assert_eq!(plain, 2 * (MAX_ORDER + 1));
        // A recursion with an entry where the shape has a structural zero or one has not.
        let config = PfcConfig::paper();
        let ss = ArxModel::paper().state_space();
        let mut perturbed = ss;
        perturbed.a[(2, 2)] = 1e-3;
        let observer = Observer::design(&perturbed, config.observer, config.observer_pole)
            .expect("a valid design");
        assert!(!observer.has_canonical_shape());
        let mut perturbed = ss;
        perturbed.a[(1, 2)] = 0.5;
        let observer =
            Observer::design(&perturbed, ObserverKind::FullOrder, 0.5).expect("a valid design");
        assert!(!observer.has_canonical_shape());
    }

    /// Only the path of the sparse sum (`Full3`, either hold setting, since the hold logic
    /// is never on without offset-free control) depends on the shape: without it, that
    /// configuration takes the generic path, every other its fixed path all the same.
    #[test]
    fn only_the_sparse_sum_path_depends_on_the_canonical_shape() {
        use ObserverKind::{FullOrder, ReducedOrder};
        for (kind, offset_free, hold, path, without) in [
            (
                ReducedOrder,
                false,
                false,
                UpdatePath::Reduced3,
                UpdatePath::Reduced3,
            ),
            (
                ReducedOrder,
                false,
                true,
                UpdatePath::Reduced3,
                UpdatePath::Reduced3,
            ),
            (
                FullOrder,
                false,
                false,
                UpdatePath::Full3,
                UpdatePath::Generic,
            ),
            (
                FullOrder,
                false,
                true,
                UpdatePath::Full3,
                UpdatePath::Generic,
            ),
            (
                ReducedOrder,
                true,
                false,
                UpdatePath::Reduced3OffsetFree,
                UpdatePath::Reduced3OffsetFree,
            ),
            (
                FullOrder,
                true,
                false,
                UpdatePath::Full3OffsetFree,
                UpdatePath::Full3OffsetFree,
            ),
            (
                ReducedOrder,
                true,
                true,
                UpdatePath::Reduced3Hold,
                UpdatePath::Reduced3Hold,
            ),
            (
                FullOrder,
                true,
                true,
                UpdatePath::Full3Hold,
                UpdatePath::Full3Hold,
            ),
        ] {
            let case = (kind, offset_free, hold);
            assert_eq!(
                UpdatePath::select(3, kind, offset_free, hold, true),
                path,
                "{case:?}"
            );
            assert_eq!(
                UpdatePath::select(3, kind, offset_free, hold, false),
                without,
                "{case:?}"
            );
            for order in (1..=MAX_ORDER).filter(|&n| n != 3) {
                for canonical in [false, true] {
                    assert_eq!(
                        UpdatePath::select(order, kind, offset_free, hold, canonical),
                        UpdatePath::Generic,
                        "{order} {case:?}"
                    );
                }
            }
        }
    }

    /// The sparse recursion of the fixed paths leaves out terms `0 * z_j`, which matter only
    /// for the sign of a zero: running states and inputs made of zeros of both signs, tiny
    /// values whose products underflow, and values that overflow, every combination, for
    /// every configuration, against the general path bit for bit.
    #[test]
    fn the_fixed_paths_keep_the_signs_of_zeros() {
        const VALUES: [f64; 6] = [0.0, -0.0, 5e-324, -5e-324, 1.0, -1e308];
        let mut zero_results = 0;
        for (case, config) in configs().iter().enumerate() {
            let mut generic = PfcController::new(config).expect("a valid configuration");
            generic.path = UpdatePath::Generic;
            let mut fixed = generic.clone();
            let (_, dim) = generic.observer.used_entries();
            let mut state = DynamicState::AT_REST;
            // Every combination of VALUES over the first min(dim, 3) entries, the others
            // cycling through them, and y and r from them.
            let combinations = VALUES.len().pow(dim.min(3) as u32 + 2);
            for code in 0..combinations {
                let mut rest = code;
                let mut pick = || {
                    let v = VALUES[rest % VALUES.len()];
                    rest /= VALUES.len();
                    v
                };
                let (r, y) = (pick(), pick());
                for (i, z) in state.observer.iter_mut().take(dim).enumerate() {
                    *z = if i < 3 {
                        pick()
                    } else {
                        VALUES[(code + i) % VALUES.len()]
                    };
                }
                generic.restore(&state);
                fixed.restore(&state);
                let want = result_bits(generic.update_with::<Generic>(r, y));
                let context = || format!("case {case} ({config:?}), state {code}");
                assert_eq!(
                    result_bits(fixed_update(&mut fixed, r, y)),
                    want,
                    "{}",
                    context()
                );
                assert_eq!(bits(&fixed.state), bits(&generic.state), "{}", context());
                let stored = &generic.state.observer[..dim];
                zero_results += stored.iter().filter(|v| **v == 0.0).count();
            }
        }
        // Zeros of the recursion were produced, so the signs were compared.
        assert!(zero_results > 0);
    }

    #[test]
    fn the_fixed_paths_match_the_generic_one_bit_for_bit() {
        const SAMPLES: usize = 20_000;
        let (mut cases, mut hold_cases, mut pulsed, mut held) = (0, 0, 0, 0);
        for (case, config) in configs().iter().enumerate() {
            let generic = PfcController::new(config).expect("a valid configuration");
            let (mut fixed, mut chosen) = (generic.clone(), generic.clone());
            let mut generic = generic;
            generic.path = UpdatePath::Generic;
            let order = generic.ss.order;
            assert_eq!(
                chosen.path != UpdatePath::Generic,
                order == 3,
                "case {case}: the paper's order takes a fixed path, the others the generic one"
            );
            let mut plant = ActuatorPlant::new(&config.a, &config.b, ActuatorEffects::REALISTIC);
            let mut rng = Lcg(0x5eed ^ case as u64);
            let (mut setpoint, mut refused) = (50.0, 0);
            let mut modes = [0usize; 4];
            for k in 0..SAMPLES {
                if k % 400 == 0 {
                    setpoint = 150.0 * rng.next_uniform();
                }
                let mut y = plant.output();
                // Measurement noise in every other setpoint segment.
                if (k / 400) % 2 == 1 && rng.next_uniform() < 0.2 {
                    y += 0.02 * (rng.next_uniform() - 0.5);
                }
                let r = setpoint;
                // Now and then inputs near the limits of f64: refused, nothing changes.
                let (r, y) = if k % 997 == 500 {
                    (1e308, -1e308)
                } else {
                    (r, y)
                };
                let want = result_bits(generic.update_with::<Generic>(r, y));
                let context = || format!("case {case} (order {order}, {config:?}), sample {k}");
                assert_eq!(
                    result_bits(fixed_update(&mut fixed, r, y)),
                    want,
                    "{}",
                    context()
                );
                assert_eq!(result_bits(chosen.update(r, y)), want, "{}", context());
                let state = bits(&generic.state);
                assert_eq!(bits(&fixed.state), state, "{}", context());
                assert_eq!(bits(&chosen.state), state, "{}", context());
                assert_eq!(fixed.state, generic.state, "{}", context());
                assert_eq!(chosen.state, generic.state, "{}", context());
                match want {
                    Ok(u) => plant.advance(f64::from_bits(u)),
                    Err(_) => refused += 1,
                }
                modes[generic.state.hold.mode.code() as usize] += 1;
            }
            assert!(
                refused > 0,
                "case {case}: the overflow refusal was exercised"
            );
            if config.hold_band > 0.0 {
                hold_cases += 1;
                pulsed += usize::from(modes[HoldMode::Pulse.code() as usize] > 0);
                held += usize::from(modes[HoldMode::Hold.code() as usize] > 0);
            }
            cases += 1;
        }
        assert_eq!(cases, MAX_ORDER * 2 * 3 + 6);
        // The hold logic's other modes are run through too, not only tracking.
        assert!(
            pulsed * 4 >= hold_cases * 3 && held > 0,
            "of {hold_cases} runs with the hold logic {pulsed} pulsed and {held} held"
        );
    }
}
