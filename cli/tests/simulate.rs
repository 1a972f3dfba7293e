//! `pfc simulate`, `pfc prbs` and `pfc bench-tune`: figures agree with Table 1 and the
//! core's own closed loop, the CSV obeys the plant's difference equation, the PRBS is the
//! documented shift register, the PNG is what it claims, bad inputs are refused.

mod common;

#[path = "../../core/tests/common/table1_reproduced.rs"]
mod table1_reproduced;

use common::*;
use pfc_core::paper::TABLE1;
use pfc_core::sim::{run_closed_loop, ArxPlant};
use pfc_core::{PfcConfig, PfcController, StepMetrics};
use table1_reproduced::REPRODUCED;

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
    let (tr, ts) = (figure(&stdout, "Tr "), figure(&stdout, "Ts "));
    assert!((tr - m.rise_time).abs() < 1e-4, "{m:?}");
    assert!((ts - m.settling_time).abs() < 1e-4, "{m:?}");
    // Table 1's alpha = 0.95 row: the paper within 3 %, and this project's pinned
    // reproduction to the 4 decimals printed.
    let (row, &(alpha, pin_tr, pin_ts)) = TABLE1.iter().zip(&REPRODUCED).nth(1).unwrap();
    assert_eq!((row.alpha, alpha), (0.95, 0.95));
    assert!((tr / row.reduced.rise_time - 1.0).abs() < 0.03, "Tr {tr}");
    assert!(
        (ts / row.reduced.settling_time - 1.0).abs() < 0.03,
        "Ts {ts}"
    );
    assert!(
        (tr - pin_tr).abs() < 6e-5 && (ts - pin_ts).abs() < 6e-5,
        "Tr {tr} Ts {ts}"
    );
    assert!(figure(&stdout, "%OS").abs() < 0.5);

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
        assert!(r[3].abs() <= 315.0, "k = {k}: u = {}", r[3]);
        // The position column obeys the paper's difference equation (docs/paper-errata.md
        // §1) driven by the u column, written out here.
        let past = |i: usize, c: usize| if k >= i { rows[k - i][c] } else { 0.0 };
        let want = 1.932 * past(1, 2) - 1.092 * past(2, 2)
            + 0.1577 * past(3, 2)
            + 0.001269 * past(1, 3)
            + 0.0004517 * past(2, 3)
            - 0.0003498 * past(3, 3);
        assert!((r[2] - want).abs() < 1e-9, "k = {k}: y {} vs {want}", r[2]);
    }
    // At rest at 100 mm: u = r / G with G = B(1)/A(1) = 0.596.
    let g = (0.001269 + 0.0004517 - 0.0003498) / (1.0 - 1.932 + 1.092 - 0.1577);
    let last = &rows[2000];
    assert!((last[2] - 100.0).abs() < 1e-6 && (last[3] - 100.0 / g).abs() < 1e-6);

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
    let u: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    // The documented register (`pfc prbs --help`): a 16-bit Galois LFSR with taps 16, 14,
    // 13, 11 (mask 0xB400), seeded with seed + 1 = 2, bit 1 -> offset + amplitude, each bit
    // held 5 samples (the default), written out here.
    let mut state: u16 = 2;
    let mut want = Vec::new();
    for _ in 0..20 {
        let bit = state & 1 == 1;
        state >>= 1;
        if bit {
            state ^= 0xB400;
        }
        want.extend([if bit { 60.0 } else { -40.0 }; 5]);
    }
    assert_eq!(u, want);
    let switches = u.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(switches >= 5, "{switches} switches in 100 samples");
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
