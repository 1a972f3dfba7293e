//! A plain ARX plant and a closed-loop runner, for tests, demos and tuning.
//!
//! The plant is the difference equation `y(k) = -sum a_i y(k-i) + sum b_i u(k-i)` written
//! directly from the coefficients, independently of the controller's state-space model.

use crate::controller::{zero_if_finite, PfcController};
use crate::error::InputError;
use crate::MAX_ORDER;

/// The last eight outputs and inputs of an [`ArxPlant`], newest first. Each is kept
/// twice, eight entries apart, so that the eight from any start are contiguous: moving on
/// writes the newest of each (twice) where the oldest was, instead of shifting all eight.
#[derive(Debug, Clone, Copy)]
struct Histories {
    /// `y(k-1-i)` at `y[head + i]` (and eight entries further, or before), `i < 8`.
    y: [f64; 2 * MAX_ORDER],
    /// `u(k-1-i)` at `u[head + i]`, likewise.
    u: [f64; 2 * MAX_ORDER],
    /// Where the newest entries are, below 8.
    head: usize,
}

impl Histories {
    /// The histories `y(k-1..k-8)`, `u(k-1..k-8)`.
    fn new(y_past: &[f64; MAX_ORDER], u_past: &[f64; MAX_ORDER]) -> Self {
        let mut h = Histories {
            y: [0.0; 2 * MAX_ORDER],
            u: [0.0; 2 * MAX_ORDER],
            head: 0,
        };
        for (i, (y, u)) in y_past.iter().zip(u_past).enumerate() {
            h.y[i] = *y;
            h.y[i + MAX_ORDER] = *y;
            h.u[i] = *u;
            h.u[i + MAX_ORDER] = *u;
        }
        h
    }

    /// Where the newest entries are (the mask shows the compiler it is below 8: no bounds
    /// checks on `start + i` for `i < 8`).
    #[inline(always)]
    fn start(&self) -> usize {
        const { assert!(MAX_ORDER.is_power_of_two()) };
        self.head & (MAX_ORDER - 1)
    }

    /// `y(k-1-i)`, `i < 8`.
    #[inline(always)]
    fn y(&self, i: usize) -> f64 {
        self.y[self.start() + i]
    }

    /// `u(k-1-i)`, `i < 8`.
    #[inline(always)]
    fn u(&self, i: usize) -> f64 {
        self.u[self.start() + i]
    }

    /// `(y(k-1..k-8), u(k-1..k-8))`.
    fn get(&self) -> ([f64; MAX_ORDER], [f64; MAX_ORDER]) {
        (
            core::array::from_fn(|i| self.y(i)),
            core::array::from_fn(|i| self.u(i)),
        )
    }

    /// Moves on one sample: `y`, `u` become the newest entries, the oldest are dropped.
    #[inline(always)]
    fn push(&mut self, y: f64, u: f64) {
        let at = (self.start() + MAX_ORDER - 1) & (MAX_ORDER - 1);
        self.y[at] = y;
        self.y[at + MAX_ORDER] = y;
        self.u[at] = u;
        self.u[at + MAX_ORDER] = u;
        self.head = at;
    }
}

/// An ARX plant started at rest.
#[derive(Debug, Clone, Copy)]
pub struct ArxPlant {
    a: [f64; MAX_ORDER],
    b: [f64; MAX_ORDER],
    /// `y(k-1) .. y(k-8)` and `u(k-1) .. u(k-8)`.
    past: Histories,
    /// The output `y(k)` of these histories, computed when they change (the sample that
    /// moves the plant on needs it, and so does whoever reads it in between).
    y: f64,
    /// The terms of the difference equation that can be non-zero: one past the last
    /// non-zero coefficient, at least 1 ([`ArxPlant::next_output`] sums only these).
    terms: usize,
}

/// Plants are equal when their coefficients, histories and output are (wherever their
/// histories' newest entries are kept).
impl PartialEq for ArxPlant {
    fn eq(&self, other: &Self) -> bool {
        self.a == other.a
            && self.b == other.b
            && self.history() == other.history()
            && self.y == other.y
            && self.terms == other.terms
    }
}

impl ArxPlant {
    /// A plant with coefficients `a[1..]`, `b[1..]` (extra entries past 8 are ignored).
    pub fn new(a: &[f64], b: &[f64]) -> Self {
        let mut plant = ArxPlant {
            a: [0.0; MAX_ORDER],
            b: [0.0; MAX_ORDER],
            past: Histories::new(&[0.0; MAX_ORDER], &[0.0; MAX_ORDER]),
            y: 0.0,
            terms: MAX_ORDER,
        };
        let (na, nb) = (a.len().min(MAX_ORDER), b.len().min(MAX_ORDER));
        plant.a[..na].copy_from_slice(&a[..na]);
        plant.b[..nb].copy_from_slice(&b[..nb]);
        // (`!= 0.0` holds for a NaN coefficient too: its terms are summed.)
        let used = |i: &usize| plant.a[*i] != 0.0 || plant.b[*i] != 0.0;
        plant.terms = (0..MAX_ORDER).rev().find(used).map_or(1, |i| i + 1);
        plant.y = plant.difference_equation();
        plant
    }

    /// `y(k) = sum_i b_i u(k-i) - a_i y(k-i)` over the histories, summed from `i = 1` on
    /// (every `i` up to 8: the terms past the order are zero).
    fn difference_equation(&self) -> f64 {
        let mut y = 0.0;
        for i in 0..MAX_ORDER {
            y += self.b[i] * self.past.u(i) - self.a[i] * self.past.y(i);
        }
        y
    }

    /// `y(k+1)` if `u(k)` is applied now: the difference equation over the histories
    /// shifted by one sample (`u(k)`, `y(k)` first), the same operations in the same order
    /// as [`ArxPlant::advance`] followed by [`ArxPlant::output`], without moving the
    /// histories.
    ///
    /// While the output `y(k)` is finite only the first `terms` terms are summed, which
    /// gives the bits of the sum of all eight. The others have zero coefficients, so each
    /// is a zero (of either sign) while its history entries are finite, and adding a zero
    /// changes no sum that starts at +0 (in round-to-nearest such a sum is never -0).
    /// And those entries are finite whenever `y(k)` is: a finite output has only finite
    /// terms, and a finite term only finite entries (`0 * inf` is NaN). Outputs summed in
    /// full (after [`ArxPlant::new`], [`ArxPlant::set_history`], [`ArxPlant::hold_at`])
    /// thus vouch for every entry; `y(k)` itself for the entry that a shift moves past its
    /// terms; an output with a non-finite term is not finite, and no later one is until
    /// the histories are set anew, so the entries behind a finite `y(k)` are all finite.
    #[inline(always)]
    fn next_output(&self, u: f64) -> f64 {
        // (One subtraction and one comparison.)
        if zero_if_finite(self.y).is_nan() {
            return self.next_output_of::<MAX_ORDER>(u);
        }
        match self.terms {
            1 => self.next_output_of::<1>(u),
            2 => self.next_output_of::<2>(u),
            3 => self.next_output_of::<3>(u),
            4 => self.next_output_of::<4>(u),
            5 => self.next_output_of::<5>(u),
            6 => self.next_output_of::<6>(u),
            7 => self.next_output_of::<7>(u),
            _ => self.next_output_of::<MAX_ORDER>(u),
        }
    }

    /// [`ArxPlant::next_output`] summed over the first `N` terms.
    #[inline(always)]
    fn next_output_of<const N: usize>(&self, u: f64) -> f64 {
        const { assert!(N >= 1 && N <= MAX_ORDER) };
        let mut y = 0.0;
        y += self.b[0] * u - self.a[0] * self.y;
        for i in 1..N {
            y += self.b[i] * self.past.u(i - 1) - self.a[i] * self.past.y(i - 1);
        }
        y
    }

    /// The output `y(k)`, which depends on inputs up to `u(k-1)` only.
    #[inline]
    pub fn output(&self) -> f64 {
        self.y
    }

    /// The output and input histories `(y(k-1..k-8), u(k-1..k-8))`: the plant's state.
    pub fn history(&self) -> ([f64; MAX_ORDER], [f64; MAX_ORDER]) {
        self.past.get()
    }

    /// Restores histories taken with [`ArxPlant::history`].
    pub fn set_history(&mut self, y_past: [f64; MAX_ORDER], u_past: [f64; MAX_ORDER]) {
        self.past = Histories::new(&y_past, &u_past);
        self.y = self.difference_equation();
    }

    /// Applies `u(k)` and moves to sample `k + 1`.
    #[inline]
    pub fn advance(&mut self, u: f64) {
        self.advance_to(u);
    }

    /// [`ArxPlant::advance`], returning the new output `y(k+1)`.
    #[inline(always)]
    pub(crate) fn advance_to(&mut self, u: f64) -> f64 {
        let next = self.next_output(u);
        self.shift_in(u, next);
        next
    }

    /// Moves to sample `k + 1` with `u(k)` applied and `next`, its [`ArxPlant::peek`],
    /// as the output `y(k+1)`.
    #[inline(always)]
    pub(crate) fn shift_in(&mut self, u: f64, next: f64) {
        self.past.push(self.y, u);
        self.y = next;
    }

    /// Puts the plant at rest at `position`: the output history is `position` and the input
    /// history the input that holds it there (`position / dc_gain`). For a model without a
    /// finite, non-zero static gain the input history is left as it is.
    pub fn hold_at(&mut self, position: f64) {
        let num: f64 = self.b.iter().sum();
        let den: f64 = 1.0 + self.a.iter().sum::<f64>();
        let (_, mut u_past) = self.history();
        if num != 0.0 && den.is_finite() {
            u_past = [position * den / num; MAX_ORDER];
        }
        self.past = Histories::new(&[position; MAX_ORDER], &u_past);
        self.y = self.difference_equation();
    }

    /// The output one sample ahead if `u` were applied now, without changing the plant.
    #[inline]
    pub fn peek(&self, u: f64) -> f64 {
        self.next_output(u)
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

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    /// The plant as first written: the output recomputed from the histories whenever it is
    /// read, a copy of the whole plant to look one sample ahead.
    #[derive(Clone, Copy)]
    struct Reference {
        a: [f64; MAX_ORDER],
        b: [f64; MAX_ORDER],
        y_past: [f64; MAX_ORDER],
        u_past: [f64; MAX_ORDER],
    }

    impl Reference {
        fn output(&self) -> f64 {
            let mut y = 0.0;
            for i in 0..MAX_ORDER {
                y += self.b[i] * self.u_past[i] - self.a[i] * self.y_past[i];
            }
            y
        }

        fn advance(&mut self, u: f64) {
            let y = self.output();
            self.y_past.copy_within(..MAX_ORDER - 1, 1);
            self.u_past.copy_within(..MAX_ORDER - 1, 1);
            self.y_past[0] = y;
            self.u_past[0] = u;
        }

        fn peek(&self, u: f64) -> f64 {
            let mut next = *self;
            next.advance(u);
            next.output()
        }

        fn hold_at(&mut self, position: f64) {
            let num: f64 = self.b.iter().sum();
            let den: f64 = 1.0 + self.a.iter().sum::<f64>();
            self.y_past = [position; MAX_ORDER];
            if num != 0.0 && den.is_finite() {
                self.u_past = [position * den / num; MAX_ORDER];
            }
        }
    }

    /// The plant with its output kept up to date gives the bits of the plant that
    /// recomputes it, through every operation, for models of every order (and inputs of
    /// both signs and zeros, so signed zeros would show).
    #[test]
    fn the_kept_output_is_the_recomputed_one_bit_for_bit() {
        let mut rng = crate::lcg::Lcg(0x1234_5678);
        let mut next = || rng.next_uniform();
        for order in 1..=MAX_ORDER {
            let mut a = [0.0; MAX_ORDER];
            let mut b = [0.0; MAX_ORDER];
            for i in 0..order {
                a[i] = 0.6 * (next() - 0.5) / order as f64;
                b[i] = next() - 0.3;
            }
            let mut plant = ArxPlant::new(&a, &b);
            let mut reference = Reference {
                a,
                b,
                y_past: [0.0; MAX_ORDER],
                u_past: [0.0; MAX_ORDER],
            };
            for k in 0..5000 {
                let u = match k % 7 {
                    0 => 0.0,
                    1 => -0.0,
                    _ => 400.0 * (next() - 0.5),
                };
                assert_eq!(plant.peek(u).to_bits(), reference.peek(u).to_bits());
                match k % 101 {
                    50 => {
                        let position = 100.0 * next();
                        plant.hold_at(position);
                        reference.hold_at(position);
                    }
                    75 => {
                        let (y, u) = plant.history();
                        plant.set_history(y, u.map(|v| -v));
                        reference.u_past = reference.u_past.map(|v| -v);
                    }
                    _ => {
                        plant.advance(u);
                        reference.advance(u);
                    }
                }
                assert_eq!(plant.output().to_bits(), reference.output().to_bits());
                assert_eq!(plant.history(), (reference.y_past, reference.u_past));
            }
        }
    }

    /// Summing only the terms of the model's order gives the bits of the sum of all eight
    /// (NaN for NaN) also when the histories hold infinities and NaNs: inputs that overflow the plant,
    /// non-finite inputs, histories set with non-finite entries past the order and
    /// positions that are not finite, for models of every order with zeros past it.
    #[test]
    fn the_terms_of_the_order_give_the_full_sum_bit_for_bit_also_past_overflow() {
        let mut rng = crate::lcg::Lcg(0x9e37_79b9);
        let mut next = || rng.next_uniform();
        let odd = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            1e308,
            -1e308,
            0.0,
            -0.0,
        ];
        // The bits of every value, all NaNs as one: which NaN an operation on NaNs gives
        // (sign, payload) Rust leaves unspecified, and it changes with the compiler's choice
        // of operand order.
        let bit = |v: f64| {
            if v.is_nan() {
                f64::NAN.to_bits()
            } else {
                v.to_bits()
            }
        };
        let bits = |v: [f64; MAX_ORDER]| v.map(bit);
        let mut non_finite = 0;
        for order in 0..=MAX_ORDER {
            let mut a = [0.0; MAX_ORDER];
            let mut b = [0.0; MAX_ORDER];
            for i in 0..order {
                // Some coefficients inside the order zero, as real models have them.
                if next() < 0.8 {
                    a[i] = 1.2 * (next() - 0.5) / order as f64;
                }
                if next() < 0.8 {
                    b[i] = next() - 0.3;
                }
            }
            let mut plant = ArxPlant::new(&a, &b);
            let mut reference = Reference {
                a,
                b,
                y_past: [0.0; MAX_ORDER],
                u_past: [0.0; MAX_ORDER],
            };
            for k in 0..20_000 {
                let u = if next() < 0.01 {
                    odd[(next() * odd.len() as f64) as usize]
                } else {
                    400.0 * (next() - 0.5)
                };
                assert_eq!(bit(plant.peek(u)), bit(reference.peek(u)));
                match k % 211 {
                    100 => {
                        let position = if next() < 0.5 {
                            odd[(next() * odd.len() as f64) as usize]
                        } else {
                            100.0 * next()
                        };
                        plant.hold_at(position);
                        reference.hold_at(position);
                    }
                    150 | 190 => {
                        // A non-finite entry somewhere, also past the order; or at 190
                        // finite histories again, so the runs go on after the NaNs.
                        let (mut y, mut u) = plant.history();
                        if k % 211 == 150 {
                            let i = (next() * MAX_ORDER as f64) as usize;
                            let v = odd[(next() * 3.0) as usize];
                            if next() < 0.5 {
                                y[i] = v;
                            } else {
                                u[i] = v;
                            }
                        } else {
                            y = [10.0 * next(); MAX_ORDER];
                            u = [next(); MAX_ORDER];
                        }
                        plant.set_history(y, u);
                        reference.y_past = y;
                        reference.u_past = u;
                    }
                    _ => {
                        plant.advance(u);
                        reference.advance(u);
                    }
                }
                assert_eq!(bit(plant.output()), bit(reference.output()));
                let (y, u) = plant.history();
                assert_eq!(
                    (bits(y), bits(u)),
                    (bits(reference.y_past), bits(reference.u_past))
                );
                non_finite += usize::from(!plant.output().is_finite());
            }
        }
        assert!(non_finite > 10_000, "{non_finite} non-finite outputs");
    }
}
