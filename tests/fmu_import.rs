//! Loads the packaged `PneumaticPFC.fmu` with the `fmi` crate's importer and closes the
//! paper's loop through it: the FMU as any Rust FMI master would see it.
//!
//! The FMU is `$PFC_FMU` (set by `make test`) or `target/fmu/PneumaticPFC.fmu`; build it
//! with `make fmu`.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::traits::FmiImport as _;
use pfc_core::paper::TABLE1;
use pfc_core::sim::ArxPlant;
use pfc_core::{ArxModel, StepMetrics};
use std::path::PathBuf;

#[path = "../core/tests/common/table1_reproduced.rs"]
mod table1_reproduced;
use table1_reproduced::{PIN_TOLERANCE, REPRODUCED};

fn fmu_path() -> PathBuf {
    let path = std::env::var_os("PFC_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/PneumaticPFC.fmu")
        });
    assert!(
        path.exists(),
        "{} is missing: build it with `make fmu`",
        path.display()
    );
    path
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("{name} is not in modelDescription.xml"))
        .value_reference
}

/// Steps the FMU against the paper's ARX plant for a 0 -> 100 mm step of 20 s.
fn closed_loop(import: &Fmi2Import, alpha: f64, observer: i32) -> Vec<f64> {
    let (r, y, u) = (
        vr(import, "setpoint"),
        vr(import, "position"),
        vr(import, "u"),
    );
    let mut inst = import
        .instantiate_cs("pfc", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.set_real(&[vr(import, "alpha")], &[alpha])
        .expect("alpha");
    inst.set_integer(&[vr(import, "observer")], &[observer])
        .expect("observer");
    inst.exit_initialization_mode().expect("exit init");
    let mut plant = ArxPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B);
    let mut positions = Vec::with_capacity(2001);
    let mut out = [0.0];
    for k in 0..2001 {
        let position = plant.output();
        positions.push(position);
        inst.set_real(&[r, y], &[100.0, position])
            .expect("set inputs");
        inst.do_step(k as f64 * 0.01, 0.01, true).expect("step");
        inst.get_real(&[u], &mut out).expect("get u");
        plant.advance(out[0]);
    }
    inst.terminate().expect("terminate");
    positions
}

#[test]
fn imported_fmu_reproduces_table1_for_both_observers() {
    let import: Fmi2Import = fmi::import::from_path(fmu_path()).expect("load the FMU");
    assert_eq!(import.model_description().model_name, "PneumaticPFC");
    for (row, &(alpha, pin_tr, pin_ts)) in TABLE1.iter().zip(&REPRODUCED) {
        assert_eq!(row.alpha, alpha);
        for (observer, paper) in [(2, row.reduced), (1, row.full)] {
            let y = closed_loop(&import, row.alpha, observer);
            let m = StepMetrics::from_response(&y, 0.01, 100.0);
            let dtr = (m.rise_time / paper.rise_time - 1.0).abs();
            let dts = (m.settling_time / paper.settling_time - 1.0).abs();
            assert!(
                (m.rise_time - pin_tr).abs() < PIN_TOLERANCE
                    && (m.settling_time - pin_ts).abs() < PIN_TOLERANCE,
                "alpha {alpha} observer {observer}: {m:?}, reproduced before as {pin_tr} {pin_ts}"
            );
            assert!(
                dtr < 0.03 && dts < 0.03,
                "alpha {} observer {observer}: {m:?}",
                row.alpha
            );
            assert!(
                m.overshoot_percent < 0.5 && m.steady_state_error.abs() < 0.01,
                "{m:?}"
            );
        }
    }
}

#[test]
fn imported_fmu_refuses_nan_and_unknown_references() {
    let import: Fmi2Import = fmi::import::from_path(fmu_path()).expect("load the FMU");
    let mut inst = import
        .instantiate_cs("pfc", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    let position = vr(&import, "position");
    inst.set_real(&[position], &[12.5]).expect("finite value");
    assert!(inst.set_real(&[position], &[f64::NAN]).is_err());
    let mut out = [0.0];
    inst.get_real(&[position], &mut out).expect("get");
    assert_eq!(out[0], 12.5, "a refused value must change nothing");
    assert!(inst.get_real(&[9999], &mut out).is_err());
    assert!(inst.do_step(0.0, -0.01, true).is_err());
    assert!(
        inst.do_step(0.5, 0.01, true).is_err(),
        "wrong communication point"
    );
    inst.do_step(0.0, 0.01, true)
        .expect("a correct step still works");
}
