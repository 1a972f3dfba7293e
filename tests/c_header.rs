//! The checked-in C headers are the ones cbindgen generates now: build.rs writes a fresh
//! `$OUT_DIR/pneumatic_pfc.h` (from `capi-common/` and `src/capi/`) and
//! `$OUT_DIR/pneumatic_pfc_embedded.h` (from `capi-common/` and `embedded/src/lib.rs`) at
//! every build, and these tests fail on any difference. Fix with `make header` (which sets
//! `PFC_WRITE_HEADER=1`) and commit the result.

const GENERATED: &str = include_str!(concat!(env!("OUT_DIR"), "/pneumatic_pfc.h"));
const CHECKED_IN: &str = include_str!("../include/pneumatic_pfc.h");
const EMBEDDED_GENERATED: &str =
    include_str!(concat!(env!("OUT_DIR"), "/pneumatic_pfc_embedded.h"));
const EMBEDDED_CHECKED_IN: &str = include_str!("../embedded/include/pneumatic_pfc_embedded.h");

/// Fails, naming the first differing line, when the checked-in header `path` is not the
/// generated one.
fn assert_up_to_date(path: &str, generated: &str, checked_in: &str) {
    if generated == checked_in {
        return;
    }
    let first_difference = generated
        .lines()
        .zip(checked_in.lines())
        .enumerate()
        .find(|(_, (g, c))| g != c)
        .map(|(i, (g, c))| format!("line {}:\n  generated:  {g}\n  checked in: {c}", i + 1))
        .unwrap_or_else(|| {
            format!(
                "one is a prefix of the other ({} vs {} lines)",
                generated.lines().count(),
                checked_in.lines().count()
            )
        });
    panic!(
        "{path} is out of date; run `make header` and commit it.\n\
         First difference at {first_difference}"
    );
}

/// Fails unless every item is in the header and no absent one is.
fn assert_declares(header: &str, items: &[&str], absent: &[&str]) {
    for item in items {
        assert!(header.contains(item), "{item} is not in the header");
    }
    for item in absent {
        assert!(!header.contains(item), "{item} is in the header");
    }
}

/// The functions both C APIs declare.
const COMMON_FUNCTIONS: [&str; 10] = [
    "pfc_config_default(",
    "pfc_controller_step(",
    "pfc_controller_reset(",
    "pfc_controller_set_alpha(",
    "pfc_controller_set_input_limits(",
    "pfc_controller_state_estimate(",
    "pfc_controller_disturbance_estimate(",
    "pfc_controller_coincidence_horizon(",
    "pfc_status_message(",
    "pfc_version(",
];

/// The types and constants both C APIs declare alike (from `capi-common/`).
const COMMON_ITEMS: [&str; 7] = [
    "PFC_OK = 0,",
    "PFC_ERROR_NULL_ARGUMENT",
    "PFC_ERROR_INVALID_CONFIG",
    "PFC_ERROR_INVALID_INPUT",
    "PFC_OBSERVER_REDUCED_ORDER = 2,",
    "#define PFC_MAX_ORDER 8",
    "char message[PFC_ERROR_MESSAGE_SIZE];",
];

#[test]
fn checked_in_header_equals_the_cbindgen_output() {
    assert_up_to_date("include/pneumatic_pfc.h", GENERATED, CHECKED_IN);
}

#[test]
fn checked_in_embedded_header_equals_the_cbindgen_output() {
    assert_up_to_date(
        "embedded/include/pneumatic_pfc_embedded.h",
        EMBEDDED_GENERATED,
        EMBEDDED_CHECKED_IN,
    );
}

#[test]
fn header_declares_the_c_api_and_no_fmi_function() {
    assert!(
        !GENERATED.contains("fmi2"),
        "an fmi2 item leaked into the C API header"
    );
    assert_declares(GENERATED, &COMMON_FUNCTIONS, &[]);
    assert_declares(GENERATED, &COMMON_ITEMS, &[]);
    assert_declares(
        GENERATED,
        &[
            "#ifndef PNEUMATIC_PFC_H",
            "typedef struct PfcController PfcController;",
            "pfc_controller_new(",
            "pfc_controller_free(",
            "PFC_ERROR_PANIC",
        ],
        &["pfc_controller_init(", "PFC_ERROR_INVALID_STORAGE"],
    );
}

#[test]
fn embedded_header_declares_the_storage_api_and_nothing_that_needs_a_heap() {
    assert_declares(EMBEDDED_GENERATED, &COMMON_FUNCTIONS, &[]);
    assert_declares(EMBEDDED_GENERATED, &COMMON_ITEMS, &[]);
    assert_declares(
        EMBEDDED_GENERATED,
        &[
            "#ifndef PNEUMATIC_PFC_EMBEDDED_H",
            "pfc_controller_size(",
            "pfc_controller_init(",
            "void pfc_panic(void);",
            "typedef struct PfcControllerStorage",
            "#define PFC_CONTROLLER_STORAGE_SIZE ",
            "PFC_ERROR_INVALID_STORAGE",
        ],
        &[
            "pfc_controller_new(",
            "pfc_controller_free(",
            "PFC_ERROR_PANIC",
            "fmi2",
        ],
    );
}

#[test]
fn every_export_of_the_c_api_has_a_documented_declaration() {
    // Each prototype is preceded by the end of its doc comment (` */`), copied from the
    // Rust doc comment that says who owns what.
    for header in [GENERATED, EMBEDDED_GENERATED] {
        let lines: Vec<&str> = header.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if line.contains(" pfc_") && line.contains('(') && !line.trim_start().starts_with('*') {
                assert!(
                    i > 0 && lines[i - 1].trim() == "*/",
                    "{line} has no doc comment"
                );
            }
        }
    }
}
