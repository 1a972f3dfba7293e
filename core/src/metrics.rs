//! Step-response metrics as the paper's tables use them (MATLAB `stepinfo` semantics).
//!
//! For a response `y[0..N]` sampled every `ts` seconds after a step of the setpoint to `r`:
//!
//! - the final value `y_final` is the last sample and the initial value `y_init` the first;
//! - rise time `Tr`: from 10 % to 90 % of `y_final - y_init`, each crossing linearly
//!   interpolated between samples;
//! - settling time `Ts`: the time after which `|y - y_final|` stays within 2 % of
//!   `|y_final - y_init|`, interpolated between the last sample outside and the next;
//! - overshoot `%OS`: `(max y - y_final) / (y_final - y_init)` in percent, never negative;
//! - steady-state error `Sse = r - y_final`.
//!
//! A response that never leaves its initial value (alpha = 1 holds the actuator at rest)
//! has `Tr = Ts = %OS = 0`, as the paper's tables print it.

/// Metrics of one step response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepMetrics {
    /// Rise time 10 % -> 90 %, s.
    pub rise_time: f64,
    /// 2 % settling time, s.
    pub settling_time: f64,
    /// Overshoot, percent of the final change.
    pub overshoot_percent: f64,
    /// Setpoint minus final value (same unit as `y`).
    pub steady_state_error: f64,
}

/// Relative change below which a response counts as "at rest".
const AT_REST: f64 = 1e-9;

impl StepMetrics {
    /// Computes the metrics of `y` (at least one sample) sampled every `ts` seconds for a
    /// step of the setpoint to `setpoint`.
    pub fn from_response(y: &[f64], ts: f64, setpoint: f64) -> Self {
        let (Some(&y_init), Some(&y_final)) = (y.first(), y.last()) else {
            return StepMetrics {
                rise_time: 0.0,
                settling_time: 0.0,
                overshoot_percent: 0.0,
                steady_state_error: setpoint,
            };
        };
        let change = y_final - y_init;
        let steady_state_error = setpoint - y_final;
        if change.abs() <= AT_REST * (1.0 + setpoint.abs()) {
            return StepMetrics {
                rise_time: 0.0,
                settling_time: 0.0,
                overshoot_percent: 0.0,
                steady_state_error,
            };
        }
        // Work on the normalised response s = (y - y_init) / change, rising from 0 to 1.
        let s = |i: usize| (y[i] - y_init) / change;
        let crossing = |level: f64| -> f64 {
            for i in 1..y.len() {
                if s(i) >= level {
                    let (s0, s1) = (s(i - 1), s(i));
                    let frac = if s1 > s0 {
                        (level - s0) / (s1 - s0)
                    } else {
                        0.0
                    };
                    return ((i - 1) as f64 + frac) * ts;
                }
            }
            (y.len() - 1) as f64 * ts
        };
        let rise_time = crossing(0.9) - crossing(0.1);

        let band = 0.02;
        let outside = |i: usize| (s(i) - 1.0).abs() > band;
        let settling_time = match (0..y.len()).rev().find(|&i| outside(i)) {
            None => 0.0,
            Some(i) if i + 1 >= y.len() => i as f64 * ts,
            Some(i) => {
                let (e0, e1) = ((s(i) - 1.0).abs(), (s(i + 1) - 1.0).abs());
                let frac = if e0 > e1 {
                    (e0 - band) / (e0 - e1)
                } else {
                    1.0
                };
                (i as f64 + frac) * ts
            }
        };

        let peak = (0..y.len()).map(s).fold(f64::NEG_INFINITY, f64::max);
        let overshoot_percent = ((peak - 1.0) * 100.0).max(0.0);
        StepMetrics {
            rise_time,
            settling_time,
            overshoot_percent,
            steady_state_error,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order_lag_has_textbook_rise_time() {
        // y = 1 - exp(-t/tau): Tr = tau ln 9, Ts(2 %) = tau ln 50.
        let tau = 0.5;
        let ts = 0.001;
        let y: [f64; 10_001] = core::array::from_fn(|k| 1.0 - (-(k as f64) * ts / tau).exp());
        let m = StepMetrics::from_response(&y, ts, 1.0);
        assert!((m.rise_time - tau * 9f64.ln()).abs() < 1e-4, "{m:?}");
        assert!((m.settling_time - tau * 50f64.ln()).abs() < 1e-4, "{m:?}");
        assert!(m.overshoot_percent < 1e-12);
        assert!(m.steady_state_error.abs() < 1e-8);
    }

    #[test]
    fn overshoot_is_measured_from_the_final_value() {
        let y = [0.0, 50.0, 110.0, 100.0, 100.0];
        let m = StepMetrics::from_response(&y, 1.0, 100.0);
        assert!((m.overshoot_percent - 10.0).abs() < 1e-12);
        // 10 % at 0.2 s, 90 % at 1 + 40/60 s
        assert!((m.rise_time - (1.0 + 40.0 / 60.0 - 0.2)).abs() < 1e-12);
    }

    #[test]
    fn response_at_rest_reports_zeros_and_full_error() {
        let y = [0.0; 100];
        let m = StepMetrics::from_response(&y, 0.01, 100.0);
        assert_eq!(m.rise_time, 0.0);
        assert_eq!(m.settling_time, 0.0);
        assert_eq!(m.overshoot_percent, 0.0);
        assert_eq!(m.steady_state_error, 100.0);
    }
}
