//! `pfc simulate`: one closed-loop step, its figures, CSV and plot.

use super::args::SimulateArgs;
use super::check_experiment;
use crate::closed_loop::{performance, run, Experiment, PlantKind};
use crate::error::{write_output, Error, Result};
use crate::params::load_params;

/// `pfc simulate`.
pub fn simulate_command(a: &SimulateArgs) -> Result<()> {
    let config = load_params(&a.params)?;
    check_experiment(a.setpoint, a.duration)?;
    if a.plant == PlantKind::Realistic && !(0.0..=200.0).contains(&a.setpoint) {
        eprintln!(
            "pfc: warning: the realistic actuator's stroke is 0..200 mm; setpoint {} mm is outside it",
            a.setpoint
        );
    }
    let experiment = Experiment {
        plant: a.plant,
        setpoint: a.setpoint,
        duration: a.duration,
    };
    let r = run(&config, &experiment)
        .map_err(|e| Error::input(format!("{}: {e}", a.params.display())))?;
    let p = performance(&r);
    println!(
        "step 0 -> {} mm on the {} plant, {} s ({} samples), n1 = {}, alpha = {}, observer {}, \
         offset-free {}",
        a.setpoint,
        a.plant.name(),
        a.duration,
        r.position.len(),
        config.coincidence_horizon,
        config.alpha,
        crate::params::observer_name(config.observer),
        if config.offset_free { "on" } else { "off" }
    );
    println!("Tr  = {:.4} s   (rise time 10-90 %)", p.rise_time);
    println!("Ts  = {:.4} s   (2 % settling time)", p.settling_time);
    println!("%OS = {:.3} %", p.overshoot_percent);
    println!(
        "Sse = {:.3e} mm (setpoint - mean position of the last second)",
        p.sse
    );
    println!("ITAE = {:.4} mm s^2", p.itae);
    if let Some(path) = &a.csv {
        let mut s = String::from("time,setpoint,position,u\n");
        for k in 0..r.position.len() {
            s.push_str(&format!(
                "{:?},{:?},{:?},{:?}\n",
                k as f64 * r.sample_period,
                r.setpoint,
                r.position[k],
                r.u[k]
            ));
        }
        write_output(path, s.as_bytes())?;
        println!("wrote {}", path.display());
    }
    if let Some(path) = &a.plot {
        crate::plot::write_png(path, &r, (config.u_min, config.u_max))?;
        println!(
            "wrote {} (top: position y and setpoint r, mm; bottom: input u with its limits)",
            path.display()
        );
    }
    Ok(())
}
