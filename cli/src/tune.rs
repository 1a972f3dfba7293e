//! Tuning by Particle Swarm Optimization: alpha, the coincidence horizon n1 and the observer
//! pole, against a closed-loop step on a plant model.
//!
//! **Search space.** alpha in [`ALPHA_RANGE`], n1 an integer in [`N1_RANGE`] (the particle
//! moves continuously; its position is rounded), observer pole in [`POLE_RANGE`]. The
//! parameter file's own values (clamped into the space) seed the first particle, so the
//! result is never worse than the starting point.
//!
//! **Score.** Each candidate runs the experiment (0 -> 100 mm, 20 s by default) and gets a
//! constraint violation `max(0, %OS - max_overshoot)` and an objective: ITAE (mm s^2), or
//! the 2 % settling time plus [`SSE_WEIGHT`] times |Sse| (s), where Sse is the setpoint minus
//! the mean position of the last second. Candidates are compared by Deb's feasibility rules:
//! a feasible candidate beats every infeasible one, infeasible ones compare by violation,
//! feasible ones by objective. A configuration the controller refuses (e.g. H = 0), a law that
//! rings by the rule of the automatic horizon (`pfc_core::horizon`), or a loop that diverges
//! has infinite violation.
//!
//! **Swarm.** Global-best PSO with Clerc's constriction coefficients ([`INERTIA`],
//! [`ACCELERATION`]), velocities limited to half the range of each dimension, positions
//! clamped to the bounds (the velocity component that hit a bound is zeroed).
//!
//! **Reproducibility.** All random numbers come from one ChaCha8 generator seeded with the
//! seed and are drawn in a fixed order by the sequential swarm update; the particles of a
//! swarm are evaluated in parallel (rayon) and the results collected in particle order. The
//! result is therefore the same for a given seed whatever the number of threads.

use crate::closed_loop::{performance, run, Experiment, Performance};
use pfc_core::horizon::admissible_dominant_pole;
use pfc_core::{PfcConfig, PfcController};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::cmp::Ordering;
use std::time::{Duration, Instant};

/// Search range of alpha.
pub const ALPHA_RANGE: (f64, f64) = (0.80, 0.999);
/// Search range of the coincidence horizon, samples.
pub const N1_RANGE: (usize, usize) = (1, 30);
/// Search range of the observer pole.
pub const POLE_RANGE: (f64, f64) = (0.0, 0.95);
/// Weight of |Sse| in the settling-time objective, s per mm.
pub const SSE_WEIGHT: f64 = 10.0;
/// PSO inertia weight (Clerc's constriction factor).
pub const INERTIA: f64 = 0.7298;
/// PSO cognitive and social acceleration coefficients.
pub const ACCELERATION: f64 = 1.49618;

/// What the tuner minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Objective {
    /// Integral of time times absolute error, mm s^2.
    Itae,
    /// 2 % settling time plus a penalty of 10 s per mm of |Sse|.
    Ts,
}

impl Objective {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Objective::Itae => "itae",
            Objective::Ts => "ts",
        }
    }
}

/// Settings of one tuning run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TuneSettings {
    /// The experiment each candidate runs.
    pub experiment: Experiment,
    /// The objective.
    pub objective: Objective,
    /// Largest overshoot allowed, %.
    pub max_overshoot: f64,
    /// Seed of the random generator.
    pub seed: u64,
    /// Particles in the swarm.
    pub particles: usize,
    /// Swarm updates after the initial evaluation.
    pub iterations: usize,
}

/// A candidate's standing: constraint violation first, then objective; lower is better.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Score {
    /// How far the overshoot constraint is violated, % (0 = feasible; infinite = refused
    /// configuration or diverging loop).
    pub violation: f64,
    /// The objective value (infinite when not computable).
    pub objective: f64,
}

impl Score {
    /// Deb's feasibility ordering.
    pub fn compare(&self, other: &Score) -> Ordering {
        self.violation
            .total_cmp(&other.violation)
            .then(self.objective.total_cmp(&other.objective))
    }

    /// True when the overshoot constraint holds.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }
}

/// One evaluated set of tuning parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// Reference-trajectory pole.
    pub alpha: f64,
    /// Coincidence horizon.
    pub n1: usize,
    /// Observer pole.
    pub pole: f64,
    /// The step's figures (None when the controller refused the configuration).
    pub performance: Option<Performance>,
    /// Its score.
    pub score: Score,
    /// Why it has no performance, when it has none.
    pub refused: Option<String>,
}

impl Candidate {
    /// The configuration `base` with this candidate's parameters.
    pub fn apply(&self, base: &PfcConfig) -> PfcConfig {
        PfcConfig {
            alpha: self.alpha,
            coincidence_horizon: self.n1,
            observer_pole: self.pole,
            ..*base
        }
    }

    /// True when `other` would print as the same row, or differs only in an observer pole
    /// that changes none of the printed figures (on the linear plant the estimate is exact
    /// whatever the pole): such candidates count once in the summary.
    fn same_row(&self, other: &Candidate) -> bool {
        let figures = |c: &Candidate| {
            c.performance.map(|p| {
                format!(
                    "{:.4} {:.4} {:.3} {}",
                    p.rise_time,
                    p.settling_time,
                    p.overshoot_percent,
                    format_sse(p.sse)
                )
            })
        };
        (self.alpha * 1e4).round() == (other.alpha * 1e4).round()
            && self.n1 == other.n1
            && ((self.pole * 1e3).round() == (other.pole * 1e3).round()
                || figures(self) == figures(other))
    }
}

/// Evaluates `alpha`, `n1`, `pole` on `base` under `settings`.
pub fn evaluate(
    base: &PfcConfig,
    alpha: f64,
    n1: usize,
    pole: f64,
    settings: &TuneSettings,
) -> Candidate {
    let mut c = Candidate {
        alpha,
        n1,
        pole,
        performance: None,
        score: Score {
            violation: f64::INFINITY,
            objective: f64::INFINITY,
        },
        refused: None,
    };
    // The rule of the automatic horizon: a law whose nominal closed loop rings (negative or
    // complex poles above the limit, or an input that changes sign) is not a candidate, however
    // fast its step response (on the paper's model n1 = 1 cancels a plant zero and rings).
    if let Ok(controller) = PfcController::new(&c.apply(base)) {
        let ss = controller.model().state_space();
        if admissible_dominant_pole(&ss, controller.law()).is_none() {
            c.refused = Some(
                "the law rings (pfc_core::horizon's rule: negative or complex closed-loop poles, \
                 or an input that changes sign)"
                    .to_string(),
            );
            return c;
        }
    }
    match run(&c.apply(base), &settings.experiment) {
        Err(e) => c.refused = Some(e.to_string()),
        Ok(r) => {
            let p = performance(&r);
            if p.is_finite() {
                c.score = Score {
                    violation: (p.overshoot_percent - settings.max_overshoot).max(0.0),
                    objective: match settings.objective {
                        Objective::Itae => p.itae,
                        Objective::Ts => p.settling_time + SSE_WEIGHT * p.sse.abs(),
                    },
                };
            } else {
                c.refused = Some("the closed loop diverged".to_string());
            }
            c.performance = Some(p);
        }
    }
    c
}

/// The outcome of a tuning run.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneResult {
    /// The parameter file's own values under the same experiment.
    pub start: Candidate,
    /// The best candidates, best first, distinct at the printed precision (at most 5).
    pub top: Vec<Candidate>,
    /// Closed-loop simulations run.
    pub evaluations: usize,
    /// Wall time of the search.
    pub elapsed: Duration,
}

impl TuneResult {
    /// The best candidate.
    pub fn best(&self) -> &Candidate {
        &self.top[0]
    }
}

const DIMS: usize = 3;

fn bounds() -> [(f64, f64); DIMS] {
    [
        ALPHA_RANGE,
        (N1_RANGE.0 as f64 - 0.5, N1_RANGE.1 as f64 + 0.5),
        POLE_RANGE,
    ]
}

fn decode(x: &[f64; DIMS]) -> (f64, usize, f64) {
    let n1 = (x[1].round() as usize).clamp(N1_RANGE.0, N1_RANGE.1);
    (x[0], n1, x[2])
}

/// Runs the swarm. `on_iteration(done, total, best)` is called after each swarm
/// evaluation (the initial one included), for a progress display.
pub fn tune(
    base: &PfcConfig,
    settings: &TuneSettings,
    mut on_iteration: impl FnMut(usize, usize, &Candidate),
) -> TuneResult {
    let started = Instant::now();
    let b = bounds();
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let p = settings.particles.max(1);
    let total = settings.iterations + 1;

    let mut x: Vec<[f64; DIMS]> = (0..p)
        .map(|_| std::array::from_fn(|d| b[d].0 + rng.random::<f64>() * (b[d].1 - b[d].0)))
        .collect();
    x[0] = [
        base.alpha.clamp(b[0].0, b[0].1),
        (base.coincidence_horizon as f64).clamp(N1_RANGE.0 as f64, N1_RANGE.1 as f64),
        base.observer_pole.clamp(b[2].0, b[2].1),
    ];
    let mut v: Vec<[f64; DIMS]> = (0..p)
        .map(|_| std::array::from_fn(|d| (rng.random::<f64>() - 0.5) * 0.2 * (b[d].1 - b[d].0)))
        .collect();
    let vmax: [f64; DIMS] = std::array::from_fn(|d| 0.5 * (b[d].1 - b[d].0));

    let eval_swarm = |x: &[[f64; DIMS]]| -> Vec<Candidate> {
        x.par_iter()
            .map(|xi| {
                let (alpha, n1, pole) = decode(xi);
                evaluate(base, alpha, n1, pole, settings)
            })
            .collect()
    };

    let mut seen: Vec<Candidate> = Vec::new();
    // Every distinct row seen, the better of two same rows kept.
    let remember =
        |c: &Candidate, seen: &mut Vec<Candidate>| match seen.iter_mut().find(|s| s.same_row(c)) {
            Some(s) if c.score.compare(&s.score) == Ordering::Less => *s = c.clone(),
            Some(_) => {}
            None => seen.push(c.clone()),
        };

    let scores = eval_swarm(&x);
    let mut pbest_x = x.clone();
    let mut pbest = scores.clone();
    let mut g = 0;
    for (i, c) in scores.iter().enumerate() {
        remember(c, &mut seen);
        if c.score.compare(&pbest[g].score) == Ordering::Less {
            g = i;
        }
    }
    let mut gbest_x = pbest_x[g];
    let mut gbest = pbest[g].clone();
    let mut evaluations = p;
    on_iteration(1, total, &gbest);

    for it in 0..settings.iterations {
        for i in 0..p {
            for d in 0..DIMS {
                let (r1, r2) = (rng.random::<f64>(), rng.random::<f64>());
                let vi = INERTIA * v[i][d]
                    + ACCELERATION * r1 * (pbest_x[i][d] - x[i][d])
                    + ACCELERATION * r2 * (gbest_x[d] - x[i][d]);
                v[i][d] = vi.clamp(-vmax[d], vmax[d]);
                x[i][d] += v[i][d];
                if x[i][d] < b[d].0 || x[i][d] > b[d].1 {
                    x[i][d] = x[i][d].clamp(b[d].0, b[d].1);
                    v[i][d] = 0.0;
                }
            }
        }
        let scores = eval_swarm(&x);
        evaluations += p;
        for (i, c) in scores.into_iter().enumerate() {
            remember(&c, &mut seen);
            if c.score.compare(&pbest[i].score) == Ordering::Less {
                pbest_x[i] = x[i];
                pbest[i] = c;
                if pbest[i].score.compare(&gbest.score) == Ordering::Less {
                    gbest_x = x[i];
                    gbest = pbest[i].clone();
                }
            }
        }
        on_iteration(it + 2, total, &gbest);
    }

    seen.sort_by(|a, b| a.score.compare(&b.score));
    seen.truncate(5);
    let start = evaluate(
        base,
        base.alpha,
        base.coincidence_horizon,
        base.observer_pole,
        settings,
    );
    TuneResult {
        start,
        top: seen,
        evaluations: evaluations + 1,
        elapsed: started.elapsed(),
    }
}

/// Sse as the table prints it: rounding noise below 1e-9 mm is shown as 0.
pub fn format_sse(sse: f64) -> String {
    if sse.abs() < 1e-9 {
        "0".to_string()
    } else {
        format!("{sse:.2e}")
    }
}

/// The summary table: the starting point and the best candidates.
pub fn summary_table(result: &TuneResult, objective: Objective) -> String {
    let mut s = format!(
        "{:<6} {:>7} {:>3} {:>6} | {:>7} {:>7} {:>7} {:>10} | {:>10} {}\n",
        "rank",
        "alpha",
        "n1",
        "pole",
        "Tr s",
        "Ts s",
        "%OS",
        "Sse mm",
        objective.name(),
        ""
    );
    let row = |label: &str, c: &Candidate| -> String {
        let (tr, ts, os, sse) = match &c.performance {
            Some(p) => (
                format!("{:.4}", p.rise_time),
                format!("{:.4}", p.settling_time),
                format!("{:.3}", p.overshoot_percent),
                format_sse(p.sse),
            ),
            None => ("-".into(), "-".into(), "-".into(), "-".into()),
        };
        let note = if let Some(r) = &c.refused {
            format!("  refused: {r}")
        } else if !c.score.is_feasible() {
            "  overshoot above limit".to_string()
        } else {
            String::new()
        };
        format!(
            "{label:<6} {:>7.4} {:>3} {:>6.3} | {tr:>7} {ts:>7} {os:>7} {sse:>10} | {:>10.4}{note}\n",
            c.alpha, c.n1, c.pole, c.score.objective
        )
    };
    s.push_str(&row("start", &result.start));
    for (i, c) in result.top.iter().enumerate() {
        s.push_str(&row(&format!("{}", i + 1), c));
    }
    s
}
