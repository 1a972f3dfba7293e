//! The checked-in C header is the one cbindgen generates now: build.rs writes a fresh
//! `$OUT_DIR/pneumatic_pfc.h` from `src/capi.rs` at every build, and this test fails on any
//! difference. Fix with `make header` (which sets `PFC_WRITE_HEADER=1`) and commit the
//! result.

const GENERATED: &str = include_str!(concat!(env!("OUT_DIR"), "/pneumatic_pfc.h"));
const CHECKED_IN: &str = include_str!("../include/pneumatic_pfc.h");

#[test]
fn checked_in_header_equals_the_cbindgen_output() {
    if GENERATED == CHECKED_IN {
        return;
    }
    let first_difference = GENERATED
        .lines()
        .zip(CHECKED_IN.lines())
        .enumerate()
        .find(|(_, (g, c))| g != c)
        .map(|(i, (g, c))| format!("line {}:\n  generated:  {g}\n  checked in: {c}", i + 1))
        .unwrap_or_else(|| {
            format!(
                "one is a prefix of the other ({} vs {} lines)",
                GENERATED.lines().count(),
                CHECKED_IN.lines().count()
            )
        });
    panic!(
        "include/pneumatic_pfc.h is out of date; run `make header` and commit it.\n\
         First difference at {first_difference}"
    );
}

#[test]
fn header_declares_the_c_api_and_no_fmi_function() {
    assert!(
        !GENERATED.contains("fmi2"),
        "an fmi2 item leaked into the C API header"
    );
    for function in [
        "pfc_config_default(",
        "pfc_controller_new(",
        "pfc_controller_free(",
        "pfc_controller_step(",
        "pfc_controller_reset(",
        "pfc_controller_set_alpha(",
        "pfc_controller_set_input_limits(",
        "pfc_controller_state_estimate(",
        "pfc_controller_disturbance_estimate(",
        "pfc_controller_coincidence_horizon(",
        "pfc_status_message(",
        "pfc_version(",
    ] {
        assert!(GENERATED.contains(function), "{function} is not declared");
    }
    for item in [
        "#ifndef PNEUMATIC_PFC_H",
        "typedef struct PfcController PfcController;",
        "PFC_OK = 0,",
        "PFC_ERROR_NULL_ARGUMENT",
        "PFC_ERROR_INVALID_CONFIG",
        "PFC_ERROR_INVALID_INPUT",
        "PFC_ERROR_PANIC",
        "PFC_OBSERVER_REDUCED_ORDER = 2,",
        "#define PFC_MAX_ORDER 8",
        "char message[PFC_ERROR_MESSAGE_SIZE];",
    ] {
        assert!(GENERATED.contains(item), "{item} is not in the header");
    }
}

#[test]
fn every_export_of_the_c_api_has_a_documented_declaration() {
    // Each prototype is preceded by the end of its doc comment (` */`), copied from the
    // Rust doc comment that says who owns what.
    let lines: Vec<&str> = GENERATED.lines().collect();
    for (i, line) in lines.iter().enumerate() {
        if line.contains(" pfc_") && line.contains('(') && !line.trim_start().starts_with('*') {
            assert!(
                i > 0 && lines[i - 1].trim() == "*/",
                "{line} has no doc comment"
            );
        }
    }
}
