//! The closed-loop step experiment every subcommand shares: the controller of a parameter
//! file against a plant, a setpoint step from rest, and its performance figures.

use pfc_core::actuator::{ActuatorEffects, ActuatorPlant};
use pfc_core::sim::{run_closed_loop, ArxPlant, Plant};
use pfc_core::{ConfigError, PfcConfig, PfcController, StepMetrics};

/// Which plant closes the loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PlantKind {
    /// The ARX model of the parameter file itself (the design model).
    Linear,
    /// That ARX model with the actuator effects of `ActuatorEffects::REALISTIC`: dead band
    /// 10, Coulomb friction 4 and static friction 6 (units of u), one sample of transport
    /// delay, 0..200 mm stroke, 0.01 mm encoder resolution.
    Realistic,
}

impl PlantKind {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            PlantKind::Linear => "linear",
            PlantKind::Realistic => "realistic",
        }
    }
}

/// A plant of either kind, at rest at 0 mm. (One lives on the stack of each simulation; the
/// size difference between the variants costs nothing there, a box would cost an allocation.)
#[derive(Debug, Clone, Copy)]
#[allow(clippy::large_enum_variant)]
pub enum AnyPlant {
    /// ARX plant.
    Linear(ArxPlant),
    /// ARX plant with actuator effects.
    Realistic(ActuatorPlant),
}

impl AnyPlant {
    /// The plant of `kind` around the model of `config`.
    pub fn new(kind: PlantKind, config: &PfcConfig) -> Self {
        match kind {
            PlantKind::Linear => AnyPlant::Linear(ArxPlant::new(&config.a, &config.b)),
            PlantKind::Realistic => AnyPlant::Realistic(ActuatorPlant::new(
                &config.a,
                &config.b,
                ActuatorEffects::REALISTIC,
            )),
        }
    }
}

impl Plant for AnyPlant {
    #[inline]
    fn output(&self) -> f64 {
        match self {
            AnyPlant::Linear(p) => p.output(),
            AnyPlant::Realistic(p) => p.output(),
        }
    }
    #[inline]
    fn advance(&mut self, u: f64) {
        match self {
            AnyPlant::Linear(p) => p.advance(u),
            AnyPlant::Realistic(p) => p.advance(u),
        }
    }
}

/// The step experiment: setpoint from 0 to `setpoint` mm at t = 0, `duration` s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// The plant.
    pub plant: PlantKind,
    /// Setpoint after the step, mm.
    pub setpoint: f64,
    /// Length of the run, s.
    pub duration: f64,
}

impl Experiment {
    /// The paper's experiment: 0 -> 100 mm, 20 s.
    pub fn paper(plant: PlantKind) -> Self {
        Experiment {
            plant,
            setpoint: 100.0,
            duration: 20.0,
        }
    }

    /// Number of samples of a run at `sample_period` (both ends included: 20 s at 0.01 s is
    /// 2001 samples, 2000 steps).
    pub fn samples(&self, sample_period: f64) -> usize {
        (self.duration / sample_period).round() as usize + 1
    }
}

/// One closed-loop run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// Sample period, s.
    pub sample_period: f64,
    /// Setpoint after the step, mm.
    pub setpoint: f64,
    /// Measured positions `y(k)`, mm.
    pub position: Vec<f64>,
    /// Applied inputs `u(k)`.
    pub u: Vec<f64>,
}

/// Runs `experiment` with the controller of `config`.
pub fn run(config: &PfcConfig, experiment: &Experiment) -> Result<Run, ConfigError> {
    let mut pfc = PfcController::new(config)?;
    let mut plant = AnyPlant::new(experiment.plant, config);
    let n = experiment.samples(config.sample_period);
    let mut out = Run {
        sample_period: config.sample_period,
        setpoint: experiment.setpoint,
        position: Vec::with_capacity(n),
        u: Vec::with_capacity(n),
    };
    let result = run_closed_loop(
        &mut pfc,
        &mut plant,
        n,
        |_| experiment.setpoint,
        |_, y, u| {
            out.position.push(y);
            out.u.push(u);
        },
    );
    if result.is_err() {
        // A non-finite position (an unstable loop overflowed): pad so the figures say so.
        out.position.resize(n, f64::NAN);
        out.u.resize(n, f64::NAN);
    }
    Ok(out)
}

/// The figures of a step response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Performance {
    /// Rise time 10-90 %, s (MATLAB `stepinfo`, as the paper).
    pub rise_time: f64,
    /// 2 % settling time, s (relative to the final value, as the paper).
    pub settling_time: f64,
    /// Overshoot, % of the final change.
    pub overshoot_percent: f64,
    /// Steady-state error: setpoint minus the mean position over the last second, mm.
    pub sse: f64,
    /// Integral of time times absolute error, mm s^2.
    pub itae: f64,
}

impl Performance {
    /// True when every figure is a finite number (the loop stayed bounded).
    pub fn is_finite(&self) -> bool {
        [
            self.rise_time,
            self.settling_time,
            self.overshoot_percent,
            self.sse,
            self.itae,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}

/// The figures of `run`.
pub fn performance(run: &Run) -> Performance {
    let ts = run.sample_period;
    let y = &run.position;
    if y.iter().any(|v| !v.is_finite()) {
        return Performance {
            rise_time: f64::NAN,
            settling_time: f64::NAN,
            overshoot_percent: f64::NAN,
            sse: f64::NAN,
            itae: f64::INFINITY,
        };
    }
    let m = StepMetrics::from_response(y, ts, run.setpoint);
    let last = ((1.0 / ts).round() as usize).clamp(1, y.len());
    let tail = &y[y.len() - last..];
    let sse = run.setpoint - tail.iter().sum::<f64>() / tail.len() as f64;
    let itae = y
        .iter()
        .enumerate()
        .map(|(k, v)| k as f64 * ts * (run.setpoint - v).abs() * ts)
        .sum();
    Performance {
        rise_time: m.rise_time,
        settling_time: m.settling_time,
        overshoot_percent: m.overshoot_percent,
        sse,
        itae,
    }
}
