//! `pfc tune`: on the linear plant it settles no slower than the best of the paper's hand
//! sweep with at most 1 % overshoot; on the realistic actuator with offset-free control the
//! steady-state error is at most 0.05 mm; a seed gives one result whatever the threads.
//! Every result is checked by an independent closed-loop run with the core.

mod common;

use common::*;
use pfc_core::actuator::{ActuatorEffects, ActuatorPlant};
use pfc_core::paper::TABLE1;
use pfc_core::sim::{run_closed_loop, ArxPlant, Plant};
use pfc_core::{ObserverKind, PfcConfig, PfcController, StepMetrics};
use std::path::Path;

/// The configuration of a parameter file written by `pfc tune`, read with the toml crate.
fn config_of(path: &Path) -> PfcConfig {
    let t = read_toml(path);
    let mut c = PfcConfig::paper();
    c.a = [0.0; 8];
    c.b = [0.0; 8];
    for (i, v) in floats(&t, "a").into_iter().enumerate() {
        c.a[i] = v;
    }
    for (i, v) in floats(&t, "b").into_iter().enumerate() {
        c.b[i] = v;
    }
    c.sample_period = float(&t, "sample_period");
    c.alpha = float(&t, "alpha");
    c.coincidence_horizon = t["coincidence_horizon"].as_integer().unwrap() as usize;
    c.observer = match t["observer"].as_str().unwrap() {
        "full" => ObserverKind::FullOrder,
        _ => ObserverKind::ReducedOrder,
    };
    c.observer_pole = float(&t, "observer_pole");
    c.u_min = float(&t, "u_min");
    c.u_max = float(&t, "u_max");
    c.offset_free = t["offset_free"].as_bool().unwrap();
    c
}

/// A 0 -> 100 mm step, 20 s.
fn step(config: &PfcConfig, plant: &mut impl Plant) -> Vec<f64> {
    let mut pfc = PfcController::new(config).expect("tuned configuration is valid");
    let mut y = Vec::new();
    run_closed_loop(&mut pfc, plant, 2001, |_| 100.0, |_, yk, _| y.push(yk)).unwrap();
    y
}

const SMALL_SWARM: [&str; 6] = ["--seed", "7", "--particles", "12", "--iterations", "15"];

#[test]
fn tuned_linear_plant_settles_no_slower_than_the_papers_best_hand_tuning() {
    let dir = tempfile::tempdir().unwrap();
    write_params(dir.path(), "paper.toml", "");
    let mut args = vec![
        "tune",
        "--params",
        "paper.toml",
        "--plant",
        "linear",
        "--objective",
        "ts",
        "--max-overshoot",
        "1",
        "-o",
        "tuned.toml",
    ];
    args.extend_from_slice(&SMALL_SWARM);
    let stdout = pfc_ok(dir.path(), &args);
    println!("{stdout}");
    let best_hand = TABLE1
        .iter()
        .flat_map(|r| [r.reduced.settling_time, r.full.settling_time])
        .fold(f64::INFINITY, f64::min);
    assert_eq!(best_hand, 0.8163);
    let config = config_of(&dir.path().join("tuned.toml"));
    let y = step(&config, &mut ArxPlant::new(&PAPER_A, &PAPER_B));
    let m = StepMetrics::from_response(&y, 0.01, 100.0);
    println!("independent check: {m:?} (Table 1 best Ts {best_hand} s)");
    // The figures from their definitions (docs/paper-errata.md §7), not from the metrics
    // code: overshoot is the largest excess over 100 mm; the 2 % settling time is at or
    // before the first sample after which |y - 100| stays within 2 mm.
    let peak = y.iter().fold(f64::NEG_INFINITY, |m, &v| m.max(v));
    assert!(peak - 100.0 <= 1.0, "overshoot {} %", peak - 100.0);
    let last_out = y.iter().rposition(|v| (v - 100.0).abs() > 2.0).unwrap();
    let settled_by = (last_out + 1) as f64 * 0.01;
    assert!(
        settled_by <= best_hand + 0.01,
        "settled by {settled_by} s only"
    );
    assert!((y[2000] - 100.0).abs() < 1e-6, "y(20 s) = {}", y[2000]);
    // "Must not ring" (docs/paper-errata.md §4): without input limits, the step input of
    // the tuned law keeps one sign for 300 samples.
    let unconstrained = PfcConfig {
        u_min: -1e12,
        u_max: 1e12,
        ..config
    };
    let mut pfc = PfcController::new(&unconstrained).expect("tuned configuration");
    let mut plant = ArxPlant::new(&PAPER_A, &PAPER_B);
    let mut u = Vec::new();
    run_closed_loop(&mut pfc, &mut plant, 300, |_| 100.0, |_, _, uk| u.push(uk)).unwrap();
    assert!(
        u.iter().all(|&v| v >= 0.0),
        "the tuned law rings (n1 = {}): unconstrained u changes sign, min {}",
        config.coincidence_horizon,
        u.iter().fold(f64::INFINITY, |m, &v| m.min(v))
    );
    assert!(m.overshoot_percent <= 1.0, "{m:?}");
    assert!(m.settling_time <= best_hand, "{m:?}");
    assert!(m.steady_state_error.abs() < 1e-6, "{m:?}");
    // The summary has the start row and five ranked rows.
    assert!(stdout.lines().any(|l| l.starts_with("start")));
    for rank in 1..=5 {
        assert!(
            stdout.lines().any(|l| l.starts_with(&format!("{rank} "))),
            "{stdout}"
        );
    }
}

#[test]
fn tuned_realistic_actuator_with_offset_free_control_has_small_steady_state_error() {
    let dir = tempfile::tempdir().unwrap();
    write_params(dir.path(), "paper.toml", "");
    let mut args = vec![
        "tune",
        "--params",
        "paper.toml",
        "--plant",
        "realistic",
        "--offset-free",
        "--max-overshoot",
        "1",
        "-o",
        "tuned.toml",
    ];
    args.extend_from_slice(&SMALL_SWARM);
    let stdout = pfc_ok(dir.path(), &args);
    println!("{stdout}");
    let config = config_of(&dir.path().join("tuned.toml"));
    assert!(config.offset_free, "--offset-free is written to the file");
    let mut plant = ActuatorPlant::new(&PAPER_A, &PAPER_B, ActuatorEffects::REALISTIC);
    let y = step(&config, &mut plant);
    let tail = &y[y.len() - 100..];
    let sse = 100.0 - tail.iter().sum::<f64>() / tail.len() as f64;
    let m = StepMetrics::from_response(&y, 0.01, 100.0);
    println!("independent check: Sse (mean of the last second) {sse:.4} mm, {m:?}");
    assert!(sse.abs() <= 0.05, "Sse {sse} mm");
    assert!(m.overshoot_percent <= 1.0, "{m:?}");
}

#[test]
fn a_seed_gives_the_same_result_on_one_thread_and_on_all_cores() {
    let dir = tempfile::tempdir().unwrap();
    write_params(dir.path(), "paper.toml", "");
    let run = |threads: &str, out: &str| {
        let mut args = vec![
            "tune",
            "--params",
            "paper.toml",
            "--plant",
            "realistic",
            "--threads",
            threads,
            "-o",
            out,
        ];
        args.extend_from_slice(&["--seed", "3", "--particles", "8", "--iterations", "6"]);
        pfc_ok(dir.path(), &args);
        std::fs::read_to_string(dir.path().join(out)).unwrap()
    };
    let one = run("1", "one.toml");
    let many = run("4", "many.toml");
    assert_eq!(one, many);
    let other_seed = {
        let args = [
            "tune",
            "--params",
            "paper.toml",
            "--plant",
            "realistic",
            "-o",
            "other.toml",
            "--seed",
            "4",
            "--particles",
            "8",
            "--iterations",
            "6",
        ];
        pfc_ok(dir.path(), &args);
        std::fs::read_to_string(dir.path().join("other.toml")).unwrap()
    };
    assert_ne!(one, other_seed, "the seed has no effect");
}

#[test]
fn bad_tuning_inputs_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write_params(d, "paper.toml", "");
    std::fs::write(
        d.join("syntax.toml"),
        "sample_period = 0.01\na = [-0.5\nb = [1.0]\n",
    )
    .unwrap();
    assert_input_error(
        d,
        &["tune", "--params", "syntax.toml"],
        &["syntax.toml, line "],
    );
    write_params(d, "alpha.toml", "alpha = 1.5\n");
    assert_input_error(
        d,
        &["tune", "--params", "alpha.toml"],
        &["alpha.toml, line 4", "alpha", "0 < alpha <= 1"],
    );
    write_params(d, "typo.toml", "alpah = 0.9\n");
    assert_input_error(
        d,
        &["tune", "--params", "typo.toml"],
        &["typo.toml, line 4", "alpah"],
    );
    write_params(d, "observer.toml", "observer = \"kalman\"\n");
    assert_input_error(
        d,
        &["tune", "--params", "observer.toml"],
        &["line 4", "\"kalman\"", "\"full\""],
    );
    write_params(d, "limits.toml", "u_min = 10\nu_max = -10\n");
    assert_input_error(
        d,
        &["tune", "--params", "limits.toml"],
        &["line 4", "u_min"],
    );
    std::fs::write(d.join("nomodel.toml"), "sample_period = 0.01\n").unwrap();
    assert_input_error(
        d,
        &["tune", "--params", "nomodel.toml"],
        &["nomodel.toml", "missing field `a`"],
    );
    assert_input_error(
        d,
        &["tune", "--params", "absent.toml"],
        &["absent.toml", "cannot be read"],
    );
    assert_input_error(
        d,
        &["tune", "--params", "paper.toml", "--particles", "0"],
        &["--particles 0"],
    );
    assert_input_error(
        d,
        &["tune", "--params", "paper.toml", "--max-overshoot", "-1"],
        &["--max-overshoot -1"],
    );
    assert_input_error(
        d,
        &["tune", "--params", "paper.toml", "--duration", "0"],
        &["--duration 0"],
    );
    assert_input_error(
        d,
        &["tune", "--params", "paper.toml", "--plant", "rubber"],
        &["rubber"],
    );
}
