//! `pfc identify`: the log, the estimation stages (least squares, then the instrumental-
//! variable refinements while they stay stable), the model printout and the parameter file.

use super::args::{IdentifyArgs, Method};
use crate::csvlog::parse_log;
use crate::error::{read_input, write_output, Error, Result};
use crate::identify::{self, format_roots, ArxEstimate, IdentError, Structure};
use crate::params::to_toml;
use pfc_core::{PfcConfig, MAX_ORDER};

fn line_range(lines: &[usize], from: usize, to: usize) -> String {
    format!("lines {}-{}", lines[from], lines[to - 1])
}

fn identify_error(name: &str, range: &str, e: IdentError) -> Error {
    match e {
        IdentError::Constant { signal, value } => Error::input(format!(
            "{name}, {range}: column \"{signal}\" is constant ({value}) over the estimation data: \
             there is no excitation to identify a model from (drive the actuator with e.g. a PRBS, \
             see `pfc prbs`)"
        )),
        other => Error::input(format!("{name}, {range}: {other}")),
    }
}

/// `pfc identify`.
pub fn identify_command(a: &IdentifyArgs) -> Result<()> {
    let name = a.log.display().to_string();
    if !(1..=MAX_ORDER).contains(&a.order) {
        return Err(Error::input(format!(
            "--order {} is out of range: allowed is 1 to {MAX_ORDER}",
            a.order
        )));
    }
    let nb = a.nb.unwrap_or(a.order);
    if a.delay == 0 || nb == 0 || a.delay + nb - 1 > MAX_ORDER {
        return Err(Error::input(format!(
            "--delay {} with nb = {nb} is out of range: allowed is delay >= 1, nb >= 1 and \
             delay + nb - 1 <= {MAX_ORDER} (the controller's largest order)",
            a.delay
        )));
    }
    if !(0.0..=0.9).contains(&a.validation) {
        return Err(Error::input(format!(
            "--validation {} is out of range: allowed is 0 to 0.9 (a fraction of the log)",
            a.validation
        )));
    }
    if !(a.time_tolerance > 0.0 && a.time_tolerance < 1.0) {
        return Err(Error::input(format!(
            "--time-tolerance {} is out of range: allowed is 0 < tolerance < 1",
            a.time_tolerance
        )));
    }
    let s = Structure {
        na: a.order,
        nb,
        delay: a.delay,
    };
    let text = read_input(&a.log, "log")?;
    let log = parse_log(&text, &name, a.time_tolerance)?;
    let n = log.len();
    let n_val = (n as f64 * a.validation).round() as usize;
    let n_est = n - n_val;
    let needed = identify::samples_needed(s);
    let val_needed = if n_val > 0 { s.order() + 2 } else { 0 };
    if n_est < needed || n_val < val_needed {
        return Err(Error::input(format!(
            "{name}, {}: {n} data rows are too few for order {} with delay {} and nb {}: the \
             estimation part needs at least {needed} rows ({} start-up + {} equations for {} \
             coefficients){}",
            line_range(&log.lines, 0, n),
            s.na,
            s.delay,
            s.nb,
            s.order(),
            s.parameters() + 1,
            s.parameters(),
            if n_val > 0 {
                format!(
                    " and the validation part ({:.0} %) at least {val_needed}",
                    a.validation * 100.0
                )
            } else {
                String::new()
            }
        )));
    }
    let est_range = line_range(&log.lines, 0, n_est);
    let (u_est, y_est) = (&log.u[..n_est], &log.y[..n_est]);
    let ls = identify::least_squares(s, u_est, y_est)
        .map_err(|e| identify_error(&name, &est_range, e))?;
    let mut stages = vec![("least squares", ls.clone())];
    if a.method == Method::Iv {
        match identify::instrumental_variables(&ls, u_est, y_est, IV_ITERATIONS) {
            Ok(iv) => {
                stages.push(("instrumental variables", iv.clone()));
                match identify::refined_instrumental_variables(&iv, u_est, y_est, RIV_ITERATIONS) {
                    Ok(riv) => stages.push(("refined instrumental variables", riv)),
                    Err(e) => {
                        eprintln!(
                            "pfc: warning: refined instrumental variables skipped ({e}); \
                         instrumental-variable estimate kept"
                        )
                    }
                }
            }
            Err(e) => eprintln!(
                "pfc: warning: instrumental-variable refinement skipped ({e}); \
                 least-squares estimate kept"
            ),
        }
    }
    // The stage whose free-run simulation fits the estimation data best (the output-error
    // criterion; a refinement that made things worse is not taken).
    let fits: Vec<f64> = stages
        .iter()
        .map(|(_, m)| identify::fit_over(m, u_est, y_est, 0))
        .map(|f| if f.is_nan() { f64::NEG_INFINITY } else { f })
        .collect();
    let chosen = (0..stages.len())
        .rev()
        .max_by(|&i, &j| fits[i].total_cmp(&fits[j]))
        .unwrap_or(0);
    let method = stages
        .iter()
        .zip(&fits)
        .enumerate()
        .map(|(i, ((n, _), f))| {
            format!(
                "{n} (fit {}){}",
                percent(*f),
                if i == chosen { " <- chosen" } else { "" }
            )
        })
        .collect::<Vec<_>>()
        .join(", ");
    let method_name = stages[chosen].0;
    let model = stages.swap_remove(chosen).1;

    println!(
        "log: {name}, {n} samples, sample period {} s",
        log.sample_period
    );
    println!(
        "model: na = {}, nb = {}, delay = {} (state order {}); estimation {est_range} ({n_est} \
         samples){}",
        s.na,
        s.nb,
        s.delay,
        s.order(),
        if n_val > 0 {
            format!(
                ", validation {} ({n_val} samples)",
                line_range(&log.lines, n_est, n)
            )
        } else {
            String::new()
        }
    );
    println!("method: {method}");
    print_model(&model);
    let fit_est = identify::fit_over(&model, u_est, y_est, 0);
    if n_val > 0 {
        let fit_val = identify::fit_over(&model, &log.u, &log.y, n_est);
        println!(
            "fit on validation data: {} (NRMSE, free-run simulation); on estimation data: {}",
            percent(fit_val),
            percent(fit_est)
        );
    } else {
        println!(
            "fit on estimation data: {} (NRMSE, free-run simulation; no validation split)",
            percent(fit_est)
        );
    }

    if let Some(out) = &a.output {
        let mut config = PfcConfig::paper();
        config.a = [0.0; MAX_ORDER];
        config.b = [0.0; MAX_ORDER];
        config.a[..model.a.len()].copy_from_slice(&model.a);
        config.b[..model.b.len()].copy_from_slice(&model.b);
        config.sample_period = log.sample_period;
        let header = vec![
            format!(
                "model identified by pfc identify from {name} (na {}, nb {}, delay {}, {})",
                s.na,
                s.nb,
                s.delay,
                method_name
            ),
            "controller parameters: the defaults of PfcConfig::paper() (the paper's set-up);"
                .to_string(),
            "u_min/u_max were inferred for the paper's actuator: set your valve's range, then run pfc tune"
                .to_string(),
        ];
        write_output(out, to_toml(&config, &header).as_bytes())?;
        if let Err(e) = crate::params::check_config(&config) {
            eprintln!(
                "pfc: warning: the controller refuses this model with the default parameters: {e}"
            );
        }
        println!("wrote {}", out.display());
    }
    Ok(())
}

/// A fit in percent; a diverging simulation is named as such.
fn percent(fit: f64) -> String {
    if fit.is_finite() && fit > -1000.0 {
        format!("{fit:.2} %")
    } else {
        "-inf % (the model's simulation diverges)".to_string()
    }
}

/// Basic instrumental-variable iterations of `identify --method iv`.
pub const IV_ITERATIONS: usize = 3;
/// Largest number of refined (prefiltered) instrumental-variable iterations.
pub const RIV_ITERATIONS: usize = 20;

fn print_model(m: &ArxEstimate) {
    println!("coefficients (± one standard error):");
    for (i, (v, sd)) in m.a.iter().zip(&m.a_std).enumerate() {
        println!("  a[{}] = {v:>14.7e}  ± {sd:.1e}", i + 1);
    }
    for (i, (v, sd)) in m.b.iter().zip(&m.b_std).enumerate() {
        if i + 1 < m.structure.delay {
            println!("  b[{}] = {:>14}  (delay)", i + 1, "0");
        } else {
            println!("  b[{}] = {v:>14.7e}  ± {sd:.1e}", i + 1);
        }
    }
    let poles = m.poles();
    let unstable = poles.iter().any(|p| p.norm() >= 1.0);
    println!(
        "poles: {}{}",
        format_roots(&poles),
        if unstable {
            "  (UNSTABLE: a pole on or outside the unit circle)"
        } else {
            "  (stable)"
        }
    );
    println!("zeros: {}", format_roots(&m.zeros()));
    let g = m.dc_gain();
    if g.is_finite() && g != 0.0 {
        println!(
            "DC gain: {g:.6} mm per unit of u (holding 100 mm takes u = {:.1})",
            100.0 / g
        );
    } else {
        println!("DC gain: {g} (integrating or zero-gain model)");
    }
}
