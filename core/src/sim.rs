//! A plain ARX plant and a closed-loop runner, for tests, demos and tuning.
//!
//! The plant is the difference equation `y(k) = -sum a_i y(k-i) + sum b_i u(k-i)` written
//! directly from the coefficients, independently of the controller's state-space model.

use crate::controller::PfcController;
use crate::error::InputError;
use crate::MAX_ORDER;

/// An ARX plant started at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArxPlant {
    a: [f64; MAX_ORDER],
    b: [f64; MAX_ORDER],
    /// `y(k-1) .. y(k-8)`.
    y_past: [f64; MAX_ORDER],
    /// `u(k-1) .. u(k-8)`.
    u_past: [f64; MAX_ORDER],
}

impl ArxPlant {
    /// A plant with coefficients `a[1..]`, `b[1..]` (extra entries past 8 are ignored).
    pub fn new(a: &[f64], b: &[f64]) -> Self {
        let mut plant = ArxPlant {
            a: [0.0; MAX_ORDER],
            b: [0.0; MAX_ORDER],
            y_past: [0.0; MAX_ORDER],
            u_past: [0.0; MAX_ORDER],
        };
        let (na, nb) = (a.len().min(MAX_ORDER), b.len().min(MAX_ORDER));
        plant.a[..na].copy_from_slice(&a[..na]);
        plant.b[..nb].copy_from_slice(&b[..nb]);
        plant
    }

    /// The output `y(k)`, which depends on inputs up to `u(k-1)` only.
    pub fn output(&self) -> f64 {
        let mut y = 0.0;
        for i in 0..MAX_ORDER {
            y += self.b[i] * self.u_past[i] - self.a[i] * self.y_past[i];
        }
        y
    }

    /// The output and input histories `(y(k-1..k-8), u(k-1..k-8))`: the plant's state.
    pub fn history(&self) -> ([f64; MAX_ORDER], [f64; MAX_ORDER]) {
        (self.y_past, self.u_past)
    }

    /// Restores histories taken with [`ArxPlant::history`].
    pub fn set_history(&mut self, y_past: [f64; MAX_ORDER], u_past: [f64; MAX_ORDER]) {
        self.y_past = y_past;
        self.u_past = u_past;
    }

    /// Applies `u(k)` and moves to sample `k + 1`.
    pub fn advance(&mut self, u: f64) {
        let y = self.output();
        self.y_past.copy_within(..MAX_ORDER - 1, 1);
        self.u_past.copy_within(..MAX_ORDER - 1, 1);
        self.y_past[0] = y;
        self.u_past[0] = u;
    }

    /// Puts the plant at rest at `position`: the output history is `position` and the input
    /// history the input that holds it there (`position / dc_gain`). For a model without a
    /// finite, non-zero static gain the input history is left as it is.
    pub fn hold_at(&mut self, position: f64) {
        let num: f64 = self.b.iter().sum();
        let den: f64 = 1.0 + self.a.iter().sum::<f64>();
        self.y_past = [position; MAX_ORDER];
        if num != 0.0 && den.is_finite() {
            self.u_past = [position * den / num; MAX_ORDER];
        }
    }

    /// The output one sample ahead if `u` were applied now, without changing the plant.
    pub fn peek(&self, u: f64) -> f64 {
        let mut next = *self;
        next.advance(u);
        next.output()
    }
}

/// A sampled plant: its measured output now, and one sample forward with an input.
pub trait Plant {
    /// The measured output `y(k)` (depends on inputs up to `u(k-1)`).
    fn output(&self) -> f64;
    /// Applies `u(k)` and moves to sample `k + 1`.
    fn advance(&mut self, u: f64);
}

impl Plant for ArxPlant {
    fn output(&self) -> f64 {
        ArxPlant::output(self)
    }
    fn advance(&mut self, u: f64) {
        ArxPlant::advance(self, u)
    }
}

/// Runs `controller` against `plant` for `samples` samples (k = 0 .. samples-1) with the
/// setpoint `setpoint(k)`, calling `record(k, y(k), u(k))` at every sample.
pub fn run_closed_loop(
    controller: &mut PfcController,
    plant: &mut impl Plant,
    samples: usize,
    mut setpoint: impl FnMut(usize) -> f64,
    mut record: impl FnMut(usize, f64, f64),
) -> Result<(), InputError> {
    for k in 0..samples {
        let y = plant.output();
        let u = controller.update(setpoint(k), y)?;
        record(k, y, u);
        plant.advance(u);
    }
    Ok(())
}
