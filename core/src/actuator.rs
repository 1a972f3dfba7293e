//! A model of the real actuator: the ARX model plus the effects that make the Intelligent
//! Pneumatic Actuator differ from it (the paper's section I): a dead band on the valve
//! command, Coulomb and static friction (stick-slip), a transport delay, the stroke limits
//! and the optical encoder's quantization. Every effect is off when its parameter is zero.
//!
//! This is a model for trying the controller against something harder than its own
//! design model, not an identification of the paper's hardware.
//!
//! Effects, in the order they act on one sample:
//!
//! 1. **transport delay**: the command reaches the valve `delay_samples` samples late;
//! 2. **input hysteresis** (play, backlash): the valve follows the command only once the
//!    command has moved more than `hysteresis` away from it; the valve's position `v` is the
//!    play operator `v = clamp(v, u - hysteresis, u + hysteresis)`, starting at 0. Reversing
//!    the command first crosses the play of width `2 hysteresis` before anything moves;
//! 3. **dead band**: commands with `|u| <= dead_band` do nothing, larger ones lose
//!    `dead_band` (`u - sign(u) dead_band`);
//! 4. **friction**, as forces in units of u against the spring of the ARX model (its static
//!    gain `g` maps a held input to a position): at rest the piston sticks while the net
//!    force `|u - y / g|` stays at most `static_friction`; moving, `coulomb_friction` opposes
//!    the motion, and when the velocity reverses the piston sticks again;
//! 5. **stroke**: the position is limited to `0 ..= stroke` mm (end stops);
//! 6. **quantization**: the measured position is rounded to a multiple of `quantization` mm.

use crate::sim::{ArxPlant, Plant};
use crate::MAX_ORDER;

/// Largest transport delay supported, in samples.
pub const MAX_DELAY_SAMPLES: usize = 64;

/// The actuator effects; all zero is the plain ARX model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorEffects {
    /// Dead band on u (units of u).
    pub dead_band: f64,
    /// Coulomb (sliding) friction, units of u.
    pub coulomb_friction: f64,
    /// Static (breakaway) friction, units of u.
    pub static_friction: f64,
    /// Transport delay of u, samples (at most [`MAX_DELAY_SAMPLES`]).
    pub delay_samples: usize,
    /// Input hysteresis: half-width of the play (backlash) on u, units of u (0 = off).
    pub hysteresis: f64,
    /// Stroke length, mm: the position is limited to `0 ..= stroke` (0 = unlimited).
    pub stroke: f64,
    /// Sensor resolution, mm (0 = exact).
    pub quantization: f64,
}

impl ActuatorEffects {
    /// No effect: the actuator is its ARX model.
    pub const NONE: ActuatorEffects = ActuatorEffects {
        dead_band: 0.0,
        coulomb_friction: 0.0,
        static_friction: 0.0,
        delay_samples: 0,
        hysteresis: 0.0,
        stroke: 0.0,
        quantization: 0.0,
    };

    /// The `realistic` preset: a dead band of 10 units, Coulomb friction 4 and static
    /// friction 6 units, one sample of transport delay, the 200 mm stroke and the encoder's
    /// 0.01 mm resolution. Chosen so that closing the loop with the paper's controller shows
    /// the pattern of the paper's Table 2 (Sse grows with alpha; the reduced-order observer
    /// gives the smaller Sse); a model, not the paper's hardware.
    pub const REALISTIC: ActuatorEffects = ActuatorEffects {
        dead_band: 10.0,
        coulomb_friction: 4.0,
        static_friction: 6.0,
        delay_samples: 1,
        hysteresis: 0.0,
        stroke: 200.0,
        quantization: 0.01,
    };
}

impl Default for ActuatorEffects {
    fn default() -> Self {
        Self::NONE
    }
}

/// Everything that changes in an [`ActuatorPlant`] from one sample to the next: copy it
/// out and back in to save and restore the plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorState {
    /// ARX output history `y(k-1) .. y(k-8)` the model continues from.
    pub y_past: [f64; MAX_ORDER],
    /// ARX input history `u(k-1) .. u(k-8)` (effective inputs).
    pub u_past: [f64; MAX_ORDER],
    /// Commands on their way to the valve.
    pub delay_line: [f64; MAX_DELAY_SAMPLES],
    /// Next slot of the delay line (below `delay_samples`, or 0).
    pub delay_index: usize,
    /// The valve's side of the play: the last output of the hysteresis operator.
    pub play_output: f64,
    /// True position now, mm.
    pub position: f64,
    /// True position one sample ago, mm.
    pub previous: f64,
    /// Whether static friction holds the piston.
    pub stuck: bool,
}

/// The ARX model with [`ActuatorEffects`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorPlant {
    arx: ArxPlant,
    effects: ActuatorEffects,
    /// Static gain of the ARX model (mm per unit of u); friction needs it finite.
    gain: f64,
    /// Whether friction acts ([`ActuatorPlant::friction_applies`], fixed by the effects and
    /// the gain, so decided once).
    friction: bool,
    /// Whether no effect acts on the input but a dead band of width 0 (no delay, no play,
    /// no friction, no stroke; decided once): then a sample is the ARX model's.
    linear: bool,
    /// Commands on their way to the valve (ring buffer of `delay_samples`).
    delay_line: [f64; MAX_DELAY_SAMPLES],
    delay_index: usize,
    /// The valve's side of the play (the hysteresis operator's output).
    play_output: f64,
    /// The true position now and one sample ago, mm.
    position: f64,
    previous: f64,
    stuck: bool,
}

impl ActuatorPlant {
    /// The actuator with ARX coefficients `a`, `b` and `effects`, at rest at 0 mm.
    /// The delay is capped at [`MAX_DELAY_SAMPLES`].
    pub fn new(a: &[f64], b: &[f64], effects: ActuatorEffects) -> Self {
        let arx = ArxPlant::new(a, b);
        let num: f64 = b.iter().sum();
        let den: f64 = 1.0 + a.iter().sum::<f64>();
        let mut effects = effects;
        effects.delay_samples = effects.delay_samples.min(MAX_DELAY_SAMPLES);
        let mut plant = ActuatorPlant {
            arx,
            effects,
            gain: num / den,
            friction: false,
            linear: false,
            delay_line: [0.0; MAX_DELAY_SAMPLES],
            delay_index: 0,
            play_output: 0.0,
            position: 0.0,
            previous: 0.0,
            stuck: effects.static_friction > 0.0,
        };
        plant.friction = plant.friction_applies();
        // Each test as the sample makes it (`h > 0.0` is false for a NaN, and so on).
        let e = &plant.effects;
        let acts = e.delay_samples != 0
            || e.hysteresis > 0.0
            || e.dead_band != 0.0
            || plant.friction
            || e.stroke > 0.0;
        plant.linear = !acts;
        plant
    }

    /// The true (unquantized) position, mm.
    pub fn true_position(&self) -> f64 {
        self.position
    }

    /// The effects in force (with the delay capped at [`MAX_DELAY_SAMPLES`]).
    pub fn effects(&self) -> &ActuatorEffects {
        &self.effects
    }

    /// A copy of the running state.
    pub fn state(&self) -> ActuatorState {
        let (y_past, u_past) = self.arx.history();
        ActuatorState {
            y_past,
            u_past,
            delay_line: self.delay_line,
            delay_index: self.delay_index,
            play_output: self.play_output,
            position: self.position,
            previous: self.previous,
            stuck: self.stuck,
        }
    }

    /// Restores a state taken with [`ActuatorPlant::state`] from a plant with the same
    /// effects; a delay index out of range is refused and nothing changes.
    pub fn restore(&mut self, state: &ActuatorState) -> Result<(), &'static str> {
        if state.delay_index >= self.effects.delay_samples.max(1) {
            return Err("delay index out of range");
        }
        self.arx.set_history(state.y_past, state.u_past);
        self.delay_line = state.delay_line;
        self.delay_index = state.delay_index;
        self.play_output = state.play_output;
        self.position = state.position;
        self.previous = state.previous;
        self.stuck = state.stuck;
        Ok(())
    }

    fn delayed(&mut self, u: f64) -> f64 {
        let n = self.effects.delay_samples;
        if n == 0 {
            return u;
        }
        let out = self.delay_line[self.delay_index];
        self.delay_line[self.delay_index] = u;
        // `(index + 1) % n` for an index below n, without the division.
        self.delay_index = if self.delay_index + 1 >= n {
            0
        } else {
            self.delay_index + 1
        };
        out
    }

    fn play(&mut self, u: f64) -> f64 {
        let h = self.effects.hysteresis;
        if h > 0.0 {
            // Not `clamp`: it would panic on a NaN bound.
            if self.play_output < u - h {
                self.play_output = u - h;
            } else if self.play_output > u + h {
                self.play_output = u + h;
            }
            self.play_output
        } else {
            u
        }
    }

    fn dead_band(&self, u: f64) -> f64 {
        let db = self.effects.dead_band;
        if u.abs() <= db {
            0.0
        } else {
            u - db.copysign(u)
        }
    }

    fn friction_applies(&self) -> bool {
        let e = &self.effects;
        (e.static_friction > 0.0 || e.coulomb_friction > 0.0)
            && self.gain.is_finite()
            && self.gain != 0.0
    }
}

impl Plant for ActuatorPlant {
    #[inline]
    fn output(&self) -> f64 {
        let q = self.effects.quantization;
        if q > 0.0 {
            <f64 as nalgebra::ComplexField>::round(self.position / q) * q
        } else {
            self.position
        }
    }

    #[inline]
    fn advance(&mut self, u: f64) {
        if self.linear {
            // The dead band of width 0 maps -0 to +0 and leaves every other input as it is,
            // as `u + 0.0` does.
            let next = self.arx.advance_to(u + 0.0);
            self.previous = self.position;
            self.position = next;
            return;
        }
        let u = self.delayed(u);
        let u = self.play(u);
        let u = self.dead_band(u);
        let mut next;
        if self.friction {
            // Net force on the piston against the spring, in units of u.
            let net = u - self.position / self.gain;
            if self.stuck && net.abs() <= self.effects.static_friction {
                next = self.position;
                self.arx.hold_at(next);
            } else {
                let velocity = self.position - self.previous;
                let direction = if self.stuck || velocity == 0.0 {
                    net.signum()
                } else {
                    velocity.signum()
                };
                self.stuck = false;
                let driving = u - self.effects.coulomb_friction * direction;
                next = self.arx.peek(driving);
                if (next - self.position) * direction < 0.0 {
                    // The velocity reversed: friction holds the piston where it is.
                    next = self.position;
                    self.arx.hold_at(next);
                    self.stuck = self.effects.static_friction > 0.0;
                } else {
                    self.arx.shift_in(driving, next);
                }
            }
        } else {
            self.arx.advance(u);
            next = self.arx.output();
        }
        let stroke = self.effects.stroke;
        if stroke > 0.0 && !(0.0..=stroke).contains(&next) {
            next = next.clamp(0.0, stroke);
            self.arx.hold_at(next);
        }
        self.previous = self.position;
        self.position = next;
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    /// The actuator without effects takes its short path, and that path gives the bits of
    /// the long one (delay, play, dead band of width 0, no friction, no stroke), inputs
    /// of both signs and zeros of both signs included: the dead band turns -0 into +0.
    #[test]
    fn the_linear_path_is_the_chain_of_effects_bit_for_bit() {
        let (a, b) = (crate::ArxModel::PAPER_A, crate::ArxModel::PAPER_B);
        let mut short = ActuatorPlant::new(&a, &b, ActuatorEffects::NONE);
        assert!(short.linear);
        let mut long = short;
        long.linear = false;
        for effects in [
            ActuatorEffects {
                delay_samples: 1,
                ..ActuatorEffects::NONE
            },
            ActuatorEffects {
                dead_band: 0.1,
                ..ActuatorEffects::NONE
            },
            ActuatorEffects {
                hysteresis: 0.1,
                ..ActuatorEffects::NONE
            },
            ActuatorEffects {
                stroke: 200.0,
                ..ActuatorEffects::NONE
            },
            ActuatorEffects {
                coulomb_friction: 1.0,
                ..ActuatorEffects::NONE
            },
            ActuatorEffects::REALISTIC,
        ] {
            assert!(!ActuatorPlant::new(&a, &b, effects).linear, "{effects:?}");
        }
        let mut rng = crate::lcg::Lcg(0x2545_f491);
        for k in 0..10_000 {
            let draw = rng.next_uniform();
            let u = match k % 5 {
                0 => 0.0,
                1 => -0.0,
                _ => 600.0 * (draw - 0.5),
            };
            short.advance(u);
            long.advance(u);
            let bits = |p: &ActuatorPlant| {
                let s = p.state();
                let mut v: Vec<u64> = s
                    .y_past
                    .iter()
                    .chain(&s.u_past)
                    .map(|v| v.to_bits())
                    .collect();
                v.extend([
                    p.position.to_bits(),
                    p.previous.to_bits(),
                    p.output().to_bits(),
                ]);
                v
            };
            assert_eq!(bits(&short), bits(&long), "sample {k}");
        }
    }
}
