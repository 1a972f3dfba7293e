//! Loads the packaged FMI 3.0 `PneumaticPFC.fmu` with the `fmi` crate's FMI 3 importer and
//! closes the paper's loop through it, with and without event mode: the FMI 3 FMU as a Rust
//! FMI 3 master sees it.
//!
//! The FMU is `$PFC_FMU3` (set by `make test`) or `target/fmu/fmi3/PneumaticPFC.fmu`; build
//! it with `make fmu`.

use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport as _;
use fmi::EventFlags;
use pfc_core::paper::TABLE1;
use pfc_core::sim::ArxPlant;
use pfc_core::{ArxModel, StepMetrics};
use pneumatic_pfc::fmi2::fmi3_variables::VARIABLES;
use std::path::PathBuf;

#[path = "../core/tests/common/table1_reproduced.rs"]
mod table1_reproduced;
use table1_reproduced::{PIN_TOLERANCE, REPRODUCED};

fn fmu_path() -> PathBuf {
    let path = std::env::var_os("PFC_FMU3")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/fmi3/PneumaticPFC.fmu")
        });
    assert!(
        path.exists(),
        "{} is missing: build it with `make fmu`",
        path.display()
    );
    path
}

/// The value reference of `name` (the FMU's table, which fmi3/modelDescription.xml is
/// generated with; tests/parameter_table.rs and fmpy's validation check the XML).
fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is not a variable"))
        .value_reference
}

/// Steps the FMU against the paper's ARX plant for a 0 -> 100 mm step of 20 s; returns
/// the positions and the last state estimate (the array `x_hat`).
fn closed_loop(
    import: &Fmi3Import,
    alpha: f64,
    observer: i64,
    event_mode: bool,
) -> (Vec<f64>, [f64; 8]) {
    let (r, y, u) = (vr("setpoint"), vr("position"), vr("u"));
    let mut inst = import
        .instantiate_cs("pfc", false, false, event_mode, false, &[])
        .expect("instantiate");
    inst.enter_initialization_mode(None, 0.0, Some(20.0))
        .expect("enter init");
    inst.set_float64(&[vr("alpha")], &[alpha]).expect("alpha");
    inst.set_int64(&[vr("observer")], &[observer])
        .expect("observer");
    inst.exit_initialization_mode().expect("exit init");
    if event_mode {
        let mut flags = EventFlags::default();
        inst.update_discrete_states(&mut flags).expect("update");
        assert_eq!(flags, EventFlags::default(), "no event, no next event time");
        inst.enter_step_mode().expect("step mode");
    }
    let mut plant = ArxPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B);
    let mut positions = Vec::with_capacity(2001);
    let mut out = [0.0];
    for k in 0..2001 {
        let position = plant.output();
        positions.push(position);
        inst.set_float64(&[r, y], &[100.0, position])
            .expect("set inputs");
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, 0.0);
        let t = k as f64 * 0.01;
        inst.do_step(
            t,
            0.01,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .expect("step");
        assert!(!event && !terminate && !early);
        assert_eq!(last, t + 0.01);
        inst.get_float64(&[u], &mut out).expect("get u");
        plant.advance(out[0]);
    }
    let mut x_hat = [0.0; 8];
    inst.get_float64(&[vr("x_hat")], &mut x_hat)
        .expect("the array x_hat, 8 values");
    inst.terminate().expect("terminate");
    (positions, x_hat)
}

#[test]
fn imported_fmi3_fmu_reproduces_table1_for_both_observers() {
    let import: Fmi3Import = fmi::import::from_path(fmu_path()).expect("load the FMU");
    assert_eq!(import.model_description().model_name, "PneumaticPFC");
    for (row, &(alpha, pin_tr, pin_ts)) in TABLE1.iter().zip(&REPRODUCED) {
        for (observer, paper) in [(2, row.reduced), (1, row.full)] {
            let (y, x_hat) = closed_loop(&import, alpha, observer, false);
            let m = StepMetrics::from_response(&y, 0.01, 100.0);
            assert!(
                (m.rise_time - pin_tr).abs() < PIN_TOLERANCE
                    && (m.settling_time - pin_ts).abs() < PIN_TOLERANCE,
                "alpha {alpha} observer {observer}: {m:?}, reproduced before as {pin_tr} {pin_ts}"
            );
            assert!(
                (m.rise_time / paper.rise_time - 1.0).abs() < 0.03
                    && (m.settling_time / paper.settling_time - 1.0).abs() < 0.03,
                "alpha {alpha} observer {observer}: {m:?}"
            );
            assert!(x_hat.iter().any(|&x| x != 0.0), "x_hat is read back");
        }
    }
}

#[test]
fn imported_fmi3_fmu_steps_the_same_in_event_mode() {
    let import: Fmi3Import = fmi::import::from_path(fmu_path()).expect("load the FMU");
    let (a, xa) = closed_loop(&import, 0.9, 2, false);
    let (b, xb) = closed_loop(&import, 0.9, 2, true);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(bits(&xa), bits(&xb));
}

#[test]
fn imported_fmi3_fmu_refuses_nan_wrong_counts_and_unknown_references() {
    let import: Fmi3Import = fmi::import::from_path(fmu_path()).expect("load the FMU");
    let mut inst = import
        .instantiate_cs("pfc", false, false, false, false, &[])
        .expect("instantiate");
    inst.enter_initialization_mode(None, 0.0, None)
        .expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    let position = vr("position");
    inst.set_float64(&[position], &[12.5])
        .expect("finite value");
    assert!(inst.set_float64(&[position], &[f64::NAN]).is_err());
    let mut out = [0.0];
    inst.get_float64(&[position], &mut out).expect("get");
    assert_eq!(out[0], 12.5, "a refused value must change nothing");
    assert!(inst.get_float64(&[9999], &mut out).is_err());
    // 6 is x_hat[2]'s FMI 2 value reference, none of FMI 3's; 14 an Int32.
    assert!(inst.get_float64(&[6], &mut out).is_err());
    assert!(inst.set_float64(&[6], &[1.0]).is_err());
    assert!(inst
        .get_float64(&[vr("coincidence_horizon")], &mut out)
        .is_err());
    // A scalar reads the same alone (passed to the FMI 2 instance as it is) and beside
    // `time` (one variable at a time).
    let mut with_time = [f64::NAN; 2];
    inst.get_float64(&[0, position], &mut with_time)
        .expect("get with time");
    assert_eq!(with_time, [0.0, 12.5]);
    assert!(
        inst.get_float64(&[vr("x_hat")], &mut out).is_err(),
        "x_hat has 8 values, not 1"
    );
    let (mut e, mut t, mut r, mut l) = (false, false, false, 0.0);
    assert!(inst
        .do_step(0.0, -0.01, true, &mut e, &mut t, &mut r, &mut l)
        .is_err());
    inst.do_step(0.0, 0.01, true, &mut e, &mut t, &mut r, &mut l)
        .expect("a correct step still works");
}

#[test]
fn direct_access_is_for_exactly_the_scalars_whose_fmi2_reference_is_their_own() {
    use fmi3_slave::{Fmi3Table as _, Type};
    use pneumatic_pfc::fmi2::fmi3_variables::Table;
    let last = VARIABLES.iter().flat_map(|v| v.elements).max().copied();
    for vr in 0..=last.expect("variables") + 2 {
        for ty in [Type::Float64, Type::Int32, Type::Boolean, Type::Enumeration] {
            let scalar = VARIABLES
                .iter()
                .any(|v| v.value_reference == vr && v.ty == ty && v.elements == [vr]);
            assert_eq!(Table::is_direct(vr, ty), scalar, "{vr} as {ty:?}");
        }
    }
    // Not time, the arrays or their elements; the inputs and u are.
    for vr in [0, 5, 6, 12, 21, 28, 29, 36] {
        assert!(!Table::is_direct(vr, Type::Float64), "{vr}");
    }
    for name in ["setpoint", "position", "u"] {
        assert!(Table::is_direct(vr(name), Type::Float64), "{name}");
    }
    assert!(Table::is_direct(vr("observer"), Type::Enumeration));
    assert!(!Table::is_direct(vr("observer"), Type::Int32));
}
