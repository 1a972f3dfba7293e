//! `pfc simulate`, `pfc prbs` and `pfc bench-tune`: figures agree with the core's own
//! closed loop, the CSV and the PNG are what they claim, bad inputs are refused.

mod common;

use common::*;
use pfc_core::sim::{run_closed_loop, ArxPlant};
use pfc_core::{PfcConfig, PfcController, StepMetrics};

fn figure(stdout: &str, name: &str) -> f64 {
    let line = stdout
        .lines()
        .find(|l| l.starts_with(name))
        .unwrap_or_else(|| panic!("{name} printed:\n{stdout}"));
    line.split('=')
        .nth(1)
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn simulate_prints_the_papers_figures_and_writes_csv_and_png() {
    let dir = tempfile::tempdir().unwrap();
    write_params(dir.path(), "paper.toml", "alpha = 0.95\n");
    let stdout = pfc_ok(
        dir.path(),
        &[
            "simulate",
            "--params",
            "paper.toml",
            "--csv",
            "out.csv",
            "--plot",
            "out.png",
        ],
    );
    println!("{stdout}");
    // The same experiment with the core directly.
    let config = PfcConfig {
        alpha: 0.95,
        ..PfcConfig::paper()
    };
    let mut pfc = PfcController::new(&config).unwrap();
    let mut plant = ArxPlant::new(&PAPER_A, &PAPER_B);
    let (mut y, mut u) = (Vec::new(), Vec::new());
    run_closed_loop(
        &mut pfc,
        &mut plant,
        2001,
        |_| 100.0,
        |_, yk, uk| {
            y.push(yk);
            u.push(uk);
        },
    )
    .unwrap();
    let m = StepMetrics::from_response(&y, 0.01, 100.0);
    assert!((figure(&stdout, "Tr ") - m.rise_time).abs() < 1e-4, "{m:?}");
    assert!(
        (figure(&stdout, "Ts ") - m.settling_time).abs() < 1e-4,
        "{m:?}"
    );

    let csv = std::fs::read_to_string(dir.path().join("out.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("time,setpoint,position,u"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 2001);
    for (k, r) in rows.iter().enumerate() {
        assert!((r[0] - k as f64 * 0.01).abs() < 1e-9);
        assert_eq!(r[1], 100.0);
        assert_eq!(r[2], y[k]);
        assert_eq!(r[3], u[k]);
    }

    let png = std::fs::read(dir.path().join("out.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let (w, h) = (
        u32::from_be_bytes(png[16..20].try_into().unwrap()),
        u32::from_be_bytes(png[20..24].try_into().unwrap()),
    );
    assert_eq!((w, h), (pfc_cli::plot::WIDTH, pfc_cli::plot::HEIGHT));
}

#[test]
fn bad_simulation_inputs_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write_params(d, "paper.toml", "");
    write_params(d, "pole.toml", "observer_pole = 1.0\n");
    assert_input_error(
        d,
        &["simulate", "--params", "pole.toml"],
        &["pole.toml, line 4", "observer_pole"],
    );
    write_params(d, "horizon.toml", "coincidence_horizon = -3\n");
    assert_input_error(
        d,
        &["simulate", "--params", "horizon.toml"],
        &["line 4", "coincidence_horizon"],
    );
    std::fs::write(
        d.join("long.toml"),
        "sample_period = 0.01\na = [1,1,1,1,1,1,1,1,1]\nb = [1]\n",
    )
    .unwrap();
    assert_input_error(
        d,
        &["simulate", "--params", "long.toml"],
        &["long.toml, line 2", "at most 8"],
    );
    assert_input_error(
        d,
        &["simulate", "--params", "paper.toml", "--duration", "-1"],
        &["--duration -1"],
    );
    assert_input_error(
        d,
        &["simulate", "--params", "paper.toml", "--setpoint", "nan"],
        &["--setpoint NaN"],
    );
}

#[test]
fn prbs_writes_an_excitation_and_refuses_bad_options() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    pfc_ok(
        d,
        &[
            "prbs",
            "-o",
            "u.csv",
            "--samples",
            "100",
            "--amplitude",
            "50",
            "--offset",
            "10",
        ],
    );
    let csv = std::fs::read_to_string(d.join("u.csv")).unwrap();
    assert!(csv.starts_with("time,u\n"));
    assert_eq!(csv.lines().count(), 101);
    assert!(csv
        .lines()
        .skip(1)
        .all(|l| l.ends_with(",60.0") || l.ends_with(",-40.0")));
    assert_input_error(d, &["prbs", "-o", "x.csv", "--hold", "0"], &["--hold 0"]);
    assert_input_error(
        d,
        &["prbs", "-o", "x.csv", "--noise", "-1"],
        &["--noise -1"],
    );
}

#[test]
fn bench_tune_reports_simulations_per_second() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = pfc_ok(dir.path(), &["bench-tune", "--seconds", "0.2"]);
    println!("{stdout}");
    let rates: Vec<f64> = stdout
        .lines()
        .filter(|l| l.contains("simulations/s"))
        .map(|l| {
            l.split(':')
                .nth(1)
                .unwrap()
                .split_whitespace()
                .next()
                .unwrap()
                .parse()
                .unwrap()
        })
        .collect();
    assert_eq!(rates.len(), 2, "{stdout}");
    assert!(rates.iter().all(|&r| r.is_finite() && r > 0.0), "{rates:?}");
    assert_input_error(
        dir.path(),
        &["bench-tune", "--seconds", "0"],
        &["--seconds 0"],
    );
}
