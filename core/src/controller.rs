//! The configured controller: PFC law + observer + input limits.

use crate::error::{ConfigError, InputError};
use crate::hold::{HoldConfig, HoldState};
use crate::horizon::automatic_horizon;
use crate::law::PfcLaw;
use crate::model::{ArxModel, StateSpace};
use crate::observer::Observer;
pub use crate::params::PfcConfig;
use crate::params::{check_alpha, check_limits};
use crate::{MAX_ORDER, MAX_STATES};
use kernel::{Fixed, Generic, Kernel, UpdatePath};

mod kernel;

/// `x.clamp(lo, hi)` without its panic for `lo > hi` (the limits are validated `lo < hi`), so
/// the update path has no panic at all (`make embedded` checks it on the built library).
///
/// Written as `max(lo, min(hi, x))` with the comparisons the other way round (`hi < x`,
/// `lo > t`), which is the same value bit for bit (a bound equal to `x` leaves `x`, also a
/// zero of the other sign; NaN passes through both) and is one instruction for each bound
/// on x86 (`minsd`, `maxsd` return their second operand when the comparison fails). On a
/// microcontroller, two comparisons as before.
#[inline]
fn clip(x: f64, lo: f64, hi: f64) -> f64 {
    let below_hi = if hi < x { hi } else { x };
    if lo > below_hi {
        lo
    } else {
        below_hi
    }
}

/// `v - v`: 0 for a finite `v`, NaN for an infinite or NaN one, so one unordered comparison
/// tests two values at once.
#[inline(always)]
#[allow(clippy::eq_op, reason = "v - v is NaN exactly when v is not finite")]
pub(crate) fn zero_if_finite(v: f64) -> f64 {
    v - v
}

/// Whether the offset-free paths of controllers whose hold logic is off have its code (and
/// test it at run time): only on a microcontroller (no operating system; firmware is built
/// for size), where two more copies of the update would cost about 3.5 KB of flash.
/// Elsewhere they leave it out, which lets them keep their values in registers.
const HOLD_CODE_WHEN_OFF: bool = cfg!(target_os = "none");

fn design_law(ss: &StateSpace, alpha: f64, n1: usize) -> Result<PfcLaw, ConfigError> {
    if n1 == 0 {
        automatic_horizon(ss, alpha)
    } else {
        PfcLaw::design(ss, alpha, n1)
    }
}

/// The running state of a controller: everything that changes from one update to the next.
/// Copy it out and back in to save and restore a controller (FMU state, rollback).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicState {
    /// The observer's internal state (`x^` or `eta`, with the disturbance last when
    /// offset-free).
    pub observer: [f64; MAX_STATES],
    /// The estimate `x^(k)` used by the last update (zero before the first).
    pub x_hat: [f64; MAX_ORDER],
    /// The disturbance estimate `d^(k)` used by the last update (0 unless offset-free).
    pub disturbance: f64,
    /// The last applied (clipped) input, 0 before the first update.
    pub u: f64,
    /// The offset-free hold logic's state ([`crate::hold`]).
    pub hold: HoldState,
}

impl DynamicState {
    /// The state of a controller at rest: every estimate zero, u = 0.
    pub const AT_REST: DynamicState = DynamicState {
        observer: [0.0; MAX_STATES],
        x_hat: [0.0; MAX_ORDER],
        disturbance: 0.0,
        u: 0.0,
        hold: HoldState::AT_REST,
    };
}

/// A configured PFC controller with observer. One [`PfcController::update`] per sample.
///
/// Configuration (the law's `P`, `H`, `alpha^n1` and the observer gains) happens once, in
/// [`PfcController::new`]; an update allocates nothing and costs a few dozen multiply-adds.
#[derive(Debug, Clone, PartialEq)]
pub struct PfcController {
    config: PfcConfig,
    model: ArxModel,
    ss: StateSpace,
    law: PfcLaw,
    observer: Observer,
    hold: HoldConfig,
    /// The arithmetic the updates run, chosen for the order and the options.
    path: UpdatePath,
    /// Everything the updates change: the observer's running state and what the last
    /// update computed.
    state: DynamicState,
}

impl PfcController {
    /// Validates `config` and designs the law and the observer.
    pub fn new(config: &PfcConfig) -> Result<Self, ConfigError> {
        let model = config.validate()?;
        let ss = model.state_space();
        let law = design_law(&ss, config.alpha, config.coincidence_horizon)?;
        let observed = if config.offset_free {
            ss.with_input_disturbance()
        } else {
            ss
        };
        let observer = Observer::design(&observed, config.observer, config.observer_pole)?;
        // Read here, not where `select` takes it: there it cost this function 16 bytes more
        // stack on the microcontroller build (the deepest path of its initialisation).
        let canonical = observer.has_canonical_shape();
        let hold = if config.offset_free {
            let gain = config.b.iter().sum::<f64>() / (1.0 + config.a.iter().sum::<f64>());
            HoldConfig::new(config.hold_band, gain)
        } else {
            HoldConfig::OFF
        };
        Ok(PfcController {
            config: *config,
            model,
            ss,
            law,
            observer,
            hold,
            path: UpdatePath::select(
                ss.order,
                config.observer,
                config.offset_free,
                hold.is_on(),
                canonical,
            ),
            state: DynamicState::AT_REST,
        })
    }

    /// One control update at sample `k`: takes the setpoint `r(k)` and the measured
    /// position `y(k)` (mm), returns the applied input `u(k)`, clipped to the limits, and
    /// advances the observer with that applied input.
    ///
    /// Non-finite inputs are refused and leave the controller unchanged, and so is an update
    /// whose unconstrained control or state estimate would not be finite
    /// ([`InputError::StateOverflow`]: inputs or parameters near the limits of f64, such as
    /// a setpoint of 1e308 mm and a position of -1e308 mm), so the controller's state and
    /// outputs stay finite and meaningful whatever it is fed.
    #[inline]
    pub fn update(&mut self, setpoint: f64, position: f64) -> Result<f64, InputError> {
        if cfg!(target_os = "none") {
            // On a microcontroller, where an operation on doubles is a library call, the
            // tests of the bits.
            if !setpoint.is_finite() {
                return Err(InputError::SetpointNotFinite);
            }
            if !position.is_finite() {
                return Err(InputError::PositionNotFinite);
            }
        } else if zero_if_finite(setpoint).is_nan() | zero_if_finite(position).is_nan() {
            // One test for both inputs (one unordered comparison), which says which of them
            // it refused only when it refuses.
            return Err(if setpoint.is_finite() {
                InputError::PositionNotFinite
            } else {
                InputError::SetpointNotFinite
            });
        }
        self.run_path(setpoint, position)
    }

    /// [`PfcController::update`] without its tests of the inputs, for a caller that has
    /// already refused non-finite ones (as the FMUs do when an input is set): the same
    /// applied input, bit for bit, and the same state for finite inputs.
    ///
    /// A non-finite input is nevertheless safe here: it makes the unconstrained control
    /// non-finite (`r` and `y` both enter it through `r - (r - y) alpha^n1`, and no
    /// operation on the way turns a non-finite value finite), so the update's overflow
    /// verdict refuses it with [`InputError::StateOverflow`] and the controller is left
    /// unchanged, as for any overflowing update. Only the error differs from
    /// [`PfcController::update`]'s, which names the input
    /// ([`InputError::SetpointNotFinite`], [`InputError::PositionNotFinite`]); a caller that
    /// needs that distinction calls [`PfcController::update`].
    #[inline]
    pub fn update_validated(&mut self, setpoint: f64, position: f64) -> Result<f64, InputError> {
        self.run_path(setpoint, position)
    }

    /// The update on the path chosen at design time, after (or without) the input checks.
    #[inline(always)]
    fn run_path(&mut self, setpoint: f64, position: f64) -> Result<f64, InputError> {
        match self.path {
            UpdatePath::Reduced3 => self.update_with::<Fixed<3, 3, 2>>(setpoint, position),
            UpdatePath::Full3 => self.update_with::<Fixed<3, 3, 3>>(setpoint, position),
            UpdatePath::Reduced3OffsetFree => {
                self.update_with::<Fixed<3, 4, 3, HOLD_CODE_WHEN_OFF>>(setpoint, position)
            }
            UpdatePath::Full3OffsetFree => {
                self.update_with::<Fixed<3, 4, 4, HOLD_CODE_WHEN_OFF>>(setpoint, position)
            }
            UpdatePath::Reduced3Hold => self.update_with::<Fixed<3, 4, 3>>(setpoint, position),
            UpdatePath::Full3Hold => self.update_with::<Fixed<3, 4, 4>>(setpoint, position),
            UpdatePath::Generic => self.update_with::<Generic>(setpoint, position),
        }
    }

    /// The update after the input checks, with the arithmetic of `K` ([`kernel`]). Inlined
    /// into [`PfcController::update`], one copy per path, except on a microcontroller (no
    /// operating system; firmware is built for size): there each path is a function of its
    /// own, so an update needs the stack of the one path it runs, not a frame for all of
    /// them together.
    #[cfg_attr(not(target_os = "none"), inline(always))]
    #[cfg_attr(target_os = "none", inline(never))]
    fn update_with<K: Kernel>(&mut self, setpoint: f64, position: f64) -> Result<f64, InputError> {
        let z = &self.state.observer;
        let estimate = K::estimate(self, z, position);
        // With offset-free control the entry after the model's states is d^; the law then
        // cancels it (the prediction with u held is P x + H (u + d)).
        let disturbance = K::disturbance(self, &estimate);
        let unconstrained = K::control(self, setpoint, position, &estimate) - disturbance;
        // Not finite only when the arithmetic overflowed (inputs or parameters near the
        // limits of f64): the update is refused below. `clip` passes NaN through.
        let mut u = clip(unconstrained, self.config.u_min, self.config.u_max);
        // The hold logic (offset-free only; see `crate::hold`), kept only if the update is.
        // Off, its state is neither read nor written. (Without offset-free control it is
        // always off; the path of a controller whose logic is off knows it at compile time,
        // `K::HOLD` false.) Except on a microcontroller (built for size), the rest of the
        // update is written out for either case, so that the path without the logic keeps
        // its values in registers instead of saving them around the logic's call.
        let mut hold = None;
        if K::HOLD && self.hold.is_on() {
            // (The logic is given a copy of its parameters: a reference into the controller
            // would let the compiler keep none of the controller's fields in registers.)
            let config = self.hold;
            let mut next = self.state.hold;
            // Clipped again: a pulse, or a frozen input restored from a saved state, never
            // takes the applied input past the limits.
            u = clip(
                next.apply(&config, setpoint, position, u, self.state.u),
                self.config.u_min,
                self.config.u_max,
            );
            if !cfg!(target_os = "none") {
                let hold = Some(next);
                return self.finish::<K>(position, &estimate, disturbance, unconstrained, u, hold);
            }
            hold = Some(next);
        }
        self.finish::<K>(position, &estimate, disturbance, unconstrained, u, hold)
    }

    /// The end of [`PfcController::update_with`] for the applied input `u`: advances the
    /// observer, refuses an update that overflowed, else stores the running state (with the
    /// hold logic's next state `hold` when it ran).
    #[inline(always)]
    fn finish<K: Kernel>(
        &mut self,
        position: f64,
        estimate: &K::Estimate,
        disturbance: f64,
        unconstrained: f64,
        u: f64,
        hold: Option<HoldState>,
    ) -> Result<f64, InputError> {
        // The estimate needs no test of its own: a non-finite entry of it makes `P x^` (a
        // non-finite product is never finite again in a sum), or the disturbance, and so the
        // unconstrained control non-finite.
        let Some(next) = K::advance(self, &self.state.observer, position, u, unconstrained) else {
            return Err(InputError::StateOverflow);
        };
        let state = &mut self.state;
        K::store(self.ss.order, state, estimate, &next);
        state.disturbance = disturbance;
        state.u = u;
        if let Some(hold) = hold {
            state.hold = hold;
        }
        Ok(u)
    }

    /// Returns to the state just after [`PfcController::new`]: estimate zero, u = 0.
    pub fn reset(&mut self) {
        self.restore(&DynamicState::AT_REST);
    }

    /// Changes the reference pole online. The coincidence horizon in force is kept, also
    /// when it was chosen automatically: the law changes smoothly and the horizon stays what
    /// initialisation reported (make a new controller to search again). On error nothing
    /// changes.
    pub fn set_alpha(&mut self, alpha: f64) -> Result<(), ConfigError> {
        check_alpha(alpha)?;
        self.law = PfcLaw::design(&self.ss, alpha, self.law.coincidence_horizon())?;
        self.config.alpha = alpha;
        Ok(())
    }

    /// Changes the input limits online. On error nothing changes.
    pub fn set_input_limits(&mut self, u_min: f64, u_max: f64) -> Result<(), ConfigError> {
        check_limits(u_min, u_max)?;
        self.config.u_min = u_min;
        self.config.u_max = u_max;
        Ok(())
    }

    /// The configuration in force (alpha and limits as last set).
    pub fn config(&self) -> &PfcConfig {
        &self.config
    }

    /// The validated model.
    pub fn model(&self) -> &ArxModel {
        &self.model
    }

    /// The designed law.
    pub fn law(&self) -> &PfcLaw {
        &self.law
    }

    /// The coincidence horizon in force (the automatic choice when configured with 0).
    pub fn coincidence_horizon(&self) -> usize {
        self.law.coincidence_horizon()
    }

    /// The state estimate `x^(k)` used by the last update (zero past the order).
    pub fn state_estimate(&self) -> &[f64; MAX_ORDER] {
        &self.state.x_hat
    }

    /// The position estimate `y^(k) = C x^(k)` of the last update, mm. For the reduced-order
    /// observer this is the measurement itself.
    pub fn position_estimate(&self) -> f64 {
        self.state.x_hat[0]
    }

    /// The last applied input.
    pub fn last_input(&self) -> f64 {
        self.state.u
    }

    /// The input-disturbance estimate `d^` of the last update (0 unless offset-free), in
    /// units of u.
    pub fn disturbance_estimate(&self) -> f64 {
        self.state.disturbance
    }

    /// A copy of the running state.
    pub fn dynamic_state(&self) -> DynamicState {
        self.state
    }

    /// Restores a running state taken with [`PfcController::dynamic_state`] (from a
    /// controller of the same configuration; observer entries past its dimension and
    /// estimate entries past the model's order are ignored).
    pub fn restore(&mut self, state: &DynamicState) {
        // The estimate past the model's states is zero, as every update leaves it.
        let mut x_hat = [0.0; MAX_ORDER];
        for (mine, given) in x_hat.iter_mut().zip(&state.x_hat).take(self.ss.order) {
            *mine = *given;
        }
        self.state = DynamicState {
            observer: self.observer.running_state(&state.observer),
            x_hat,
            ..*state
        };
    }
}
