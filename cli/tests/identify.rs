//! `pfc identify`: recovers the paper's model from noisy PRBS data, fits logs of the realistic
//! actuator, and refuses bad logs with a message naming the line and exit status 2.
//! `cargo test -p pfc-cli --test identify -- --nocapture` prints the estimates.

mod common;

use common::*;
use pfc_core::actuator::{ActuatorEffects, ActuatorPlant};
use pfc_core::sim::{ArxPlant, Plant};
use std::path::Path;

/// `n` samples of `plant` driven open loop by `u`, with white measurement noise.
fn open_loop(plant: &mut impl Plant, u: &[f64], sigma: f64, seed: u64) -> Vec<f64> {
    let mut noise = Gaussian::new(seed);
    u.iter()
        .map(|&uk| {
            let y = plant.output() + noise.sample(sigma);
            plant.advance(uk);
            y
        })
        .collect()
}

/// Relative errors (%) of the identified coefficients against the paper's.
fn identified_errors(dir: &Path, log: &str, extra: &[&str]) -> (Vec<f64>, String) {
    let out_name = format!("{log}.toml");
    let mut args = vec![
        "identify", log, "--order", "3", "--delay", "1", "-o", &out_name,
    ];
    args.extend_from_slice(extra);
    let stdout = pfc_ok(dir, &args);
    let t = read_toml(&dir.join(&out_name));
    let (a, b) = (floats(&t, "a"), floats(&t, "b"));
    assert_eq!((a.len(), b.len()), (3, 3), "{stdout}");
    let errors = a
        .iter()
        .chain(&b)
        .zip(PAPER_A.iter().chain(&PAPER_B))
        .map(|(e, t)| (e - t) / t * 100.0)
        .collect();
    (errors, stdout)
}

fn worst(errors: &[f64]) -> f64 {
    errors.iter().fold(0.0, |m, e| m.max(e.abs()))
}

fn paper_log(dir: &Path, name: &str, amplitude: f64) {
    let u = prbs(1, 2000, amplitude, 0.0, 3);
    let mut plant = ArxPlant::new(&PAPER_A, &PAPER_B);
    let y = open_loop(&mut plant, &u, 0.01, 7);
    write_log(&dir.join(name), 0.01, &u, &y);
}

/// 2000 samples of the paper's model, PRBS held 3 samples, 0.01 mm white noise. Plain least
/// squares is far off (output noise biases it); the instrumental-variable estimate is within
/// 1 % of every coefficient. The amplitude is +-3000: at +-200 the Cramer-Rao bound alone is
/// about 1.1 % (one standard deviation) for a3 and b2 with this noise, so no estimator can
/// guarantee 1 % there (see the next test).
#[test]
fn identification_recovers_the_paper_coefficients_within_one_percent() {
    let dir = tempfile::tempdir().unwrap();
    paper_log(dir.path(), "paper.csv", 3000.0);
    let (ls, _) = identified_errors(
        dir.path(),
        "paper.csv",
        &["--validation", "0", "--method", "ls"],
    );
    let (iv, stdout) = identified_errors(dir.path(), "paper.csv", &["--validation", "0"]);
    println!("{stdout}");
    println!("least squares, error %: {ls:.3?}");
    println!("instrumental variables, error %: {iv:.3?}");
    assert!(worst(&iv) <= 1.0, "IV errors {iv:?} %");
    // The printed poles are the paper's (docs/paper-errata.md §1: 0.9894, 0.7218, 0.2208).
    let poles = stdout
        .lines()
        .find(|l| l.starts_with("poles:"))
        .expect("poles printed");
    for p in ["0.989", "0.72", "0.22"] {
        assert!(poles.contains(p), "{poles}");
    }
}

/// At the +-200 excitation, least squares is biased by the noise far beyond its scatter,
/// while the instrumental-variable estimate is not.
#[test]
fn least_squares_is_biased_by_output_noise_and_iv_removes_the_bias() {
    let dir = tempfile::tempdir().unwrap();
    paper_log(dir.path(), "paper200.csv", 200.0);
    let (ls, _) = identified_errors(
        dir.path(),
        "paper200.csv",
        &["--validation", "0", "--method", "ls"],
    );
    let (iv, stdout) = identified_errors(dir.path(), "paper200.csv", &["--validation", "0"]);
    println!("{stdout}");
    println!("+-200: least squares error %: {ls:.2?}");
    println!("+-200: instrumental variables error %: {iv:.2?}");
    assert!(
        worst(&ls) > 10.0,
        "least squares unexpectedly unbiased: {ls:?}"
    );
    assert!(
        worst(&iv) < worst(&ls) / 5.0,
        "IV {iv:?} not much better than LS {ls:?}"
    );
}

/// A log of the realistic actuator (dead band, friction, delay, stroke, quantization) around
/// 100 mm: the fit is a finite number well above chance.
#[test]
fn realistic_actuator_log_is_fitted() {
    let dir = tempfile::tempdir().unwrap();
    let u = prbs(3, 3000, 100.0, 168.0, 10);
    let mut plant = ActuatorPlant::new(&PAPER_A, &PAPER_B, ActuatorEffects::REALISTIC);
    let y = open_loop(&mut plant, &u, 0.0, 1);
    write_log(&dir.path().join("real.csv"), 0.01, &u, &y);
    for delay in ["1", "2"] {
        let stdout = pfc_ok(
            dir.path(),
            &["identify", "real.csv", "--order", "3", "--delay", delay],
        );
        let line = stdout
            .lines()
            .find(|l| l.starts_with("fit on validation data:"))
            .expect("fit printed");
        let fit: f64 = line
            .trim_start_matches("fit on validation data:")
            .split('%')
            .next()
            .unwrap()
            .trim()
            .parse()
            .expect("fit is a number");
        println!("realistic actuator, delay {delay}: NRMSE fit {fit:.2} %\n{stdout}");
        assert!(fit.is_finite() && fit > 50.0, "fit {fit}");
    }
}

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).unwrap();
}

/// `rows` lines of a valid log with time step 0.01 and a varying u.
fn good_rows(rows: usize) -> String {
    (0..rows)
        .map(|k| {
            format!(
                "{:?},{},{}\n",
                k as f64 * 0.01,
                if (k * 7 % 11) < 5 { 1.0 } else { -1.0 },
                (k as f64 * 0.3).sin()
            )
        })
        .collect()
}

#[test]
fn bad_logs_are_refused_with_the_line_and_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let rows = good_rows(200);

    write(d, "nocol.csv", &format!("time,u,pos\n{rows}"));
    assert_input_error(
        d,
        &["identify", "nocol.csv"],
        &["nocol.csv, line 1", "missing column \"y\""],
    );

    write(d, "noheader.csv", &rows);
    assert_input_error(d, &["identify", "noheader.csv"], &["line 1", "header row"]);

    let mut lines: Vec<String> = rows.lines().map(str::to_string).collect();
    lines[56] = "0.56,abc,0.1".to_string(); // file line 58 (header is line 1)
    write(d, "nan.csv", &format!("time,u,y\n{}\n", lines.join("\n")));
    assert_input_error(
        d,
        &["identify", "nan.csv"],
        &["line 58", "column \"u\" is not a number: \"abc\""],
    );

    let mut lines: Vec<String> = rows.lines().map(str::to_string).collect();
    lines[9] = "0.09,1,inf".to_string();
    write(d, "inf.csv", &format!("time,u,y\n{}\n", lines.join("\n")));
    assert_input_error(
        d,
        &["identify", "inf.csv"],
        &["line 11", "not a finite number"],
    );

    let mut lines: Vec<String> = rows.lines().map(str::to_string).collect();
    lines[120] = "1.2051,1,0".to_string(); // a step of 0.0151 s
    write(
        d,
        "uneven.csv",
        &format!("time,u,y\n{}\n", lines.join("\n")),
    );
    assert_input_error(
        d,
        &["identify", "uneven.csv"],
        &["line 122", "uneven sampling"],
    );

    let mut lines: Vec<String> = rows.lines().map(str::to_string).collect();
    lines[30] = "0.3,1".to_string();
    write(d, "short.csv", &format!("time,u,y\n{}\n", lines.join("\n")));
    assert_input_error(
        d,
        &["identify", "short.csv"],
        &["line 32", "expected 3 fields", "found 2"],
    );

    let mut lines: Vec<String> = rows.lines().map(str::to_string).collect();
    lines.swap(40, 41);
    write(d, "order.csv", &format!("time,u,y\n{}\n", lines.join("\n")));
    assert_input_error(
        d,
        &["identify", "order.csv"],
        &["line 43", "time must increase"],
    );

    write(d, "few.csv", &format!("time,u,y\n{}", good_rows(12)));
    assert_input_error(
        d,
        &["identify", "few.csv", "--order", "3"],
        &["lines 2-13", "too few"],
    );

    let constant: String = (0..300)
        .map(|k| format!("{:?},5,{}\n", k as f64 * 0.01, (k as f64 * 0.1).sin()))
        .collect();
    write(d, "constant.csv", &format!("time,u,y\n{constant}"));
    assert_input_error(
        d,
        &["identify", "constant.csv"],
        &["lines 2-", "column \"u\" is constant (5)"],
    );

    // u takes one value for a single sample: the u columns are nearly dependent.
    let flat: String = (0..300)
        .map(|k| {
            format!(
                "{:?},{},{}\n",
                k as f64 * 0.01,
                if k == 0 { 1 } else { 0 },
                0.5 * k as f64
            )
        })
        .collect();
    write(d, "flat.csv", &format!("time,u,y\n{flat}"));
    assert_input_error(d, &["identify", "flat.csv"], &["lines 2-", "singular"]);

    write(d, "empty.csv", "");
    assert_input_error(d, &["identify", "empty.csv"], &["empty"]);
    assert_input_error(
        d,
        &["identify", "missing.csv"],
        &["missing.csv", "cannot be read"],
    );
    write(d, "ok.csv", &format!("time,u,y\n{rows}"));
    assert_input_error(
        d,
        &["identify", "ok.csv", "--order", "9"],
        &["--order 9", "1 to 8"],
    );
    assert_input_error(d, &["identify", "ok.csv", "--delay", "0"], &["--delay 0"]);
    assert_input_error(
        d,
        &["identify", "ok.csv", "--validation", "1.5"],
        &["--validation 1.5"],
    );
}

/// The written parameter file is one the other subcommands read, with the paper's
/// controller defaults.
#[test]
fn parameter_file_has_the_model_and_the_paper_defaults() {
    let dir = tempfile::tempdir().unwrap();
    paper_log(dir.path(), "p.csv", 200.0);
    pfc_ok(dir.path(), &["identify", "p.csv", "-o", "p.toml"]);
    let t = read_toml(&dir.path().join("p.toml"));
    let paper = pfc_core::PfcConfig::paper();
    assert_eq!(float(&t, "sample_period"), 0.01);
    assert_eq!(float(&t, "alpha"), paper.alpha);
    assert_eq!(t["coincidence_horizon"].as_integer(), Some(8));
    assert_eq!(t["observer"].as_str(), Some("reduced"));
    assert_eq!(float(&t, "observer_pole"), paper.observer_pole);
    assert_eq!(float(&t, "u_min"), paper.u_min);
    assert_eq!(float(&t, "u_max"), paper.u_max);
    assert_eq!(t["offset_free"].as_bool(), Some(false));
    pfc_ok(dir.path(), &["simulate", "--params", "p.toml"]);
}
