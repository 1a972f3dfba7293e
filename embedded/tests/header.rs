//! The checked-in header `embedded/include/pneumatic_pfc_embedded.h` is the one cbindgen
//! generates now from `src/lib.rs` with `cbindgen.toml`. Fix a difference with
//! `make embedded-header` (which sets `PFC_WRITE_HEADER=1`) and commit the result.

use std::path::Path;

fn generated() -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(dir.join("src/lib.rs"))
        .generate()
        .expect("cbindgen on embedded/src/lib.rs")
        .write(&mut out);
    String::from_utf8(out).expect("the header is UTF-8")
}

#[test]
fn checked_in_header_equals_the_cbindgen_output() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("include/pneumatic_pfc_embedded.h");
    let generated = generated();
    if std::env::var("PFC_WRITE_HEADER").as_deref() == Ok("1") {
        std::fs::write(&path, &generated).expect("write the header");
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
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
        "embedded/include/pneumatic_pfc_embedded.h is out of date; run `make embedded-header` \
         and commit it.\nFirst difference at {first_difference}"
    );
}

#[test]
fn header_declares_the_storage_api_and_nothing_that_needs_a_heap() {
    let header = generated();
    for item in [
        "pfc_config_default(",
        "pfc_controller_size(",
        "pfc_controller_init(",
        "pfc_controller_step(",
        "pfc_controller_reset(",
        "pfc_controller_set_alpha(",
        "pfc_controller_set_input_limits(",
        "pfc_controller_state_estimate(",
        "pfc_controller_disturbance_estimate(",
        "pfc_controller_coincidence_horizon(",
        "pfc_status_message(",
        "pfc_version(",
        "void pfc_panic(void);",
        "typedef struct PfcControllerStorage",
        "#define PFC_CONTROLLER_STORAGE_SIZE ",
    ] {
        assert!(header.contains(item), "{item} is missing from the header");
    }
    for absent in [
        "pfc_controller_new(",
        "pfc_controller_free(",
        "PFC_ERROR_PANIC",
    ] {
        assert!(!header.contains(absent), "{absent} is in the header");
    }
}
