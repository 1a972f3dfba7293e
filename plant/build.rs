//! Generates the plant FMU's variable table and its fmi2* exports from
//! `modelDescription.xml` with `fmi2_slave::codegen` (see the controller's `build.rs`).

use std::{env, fs, path::PathBuf};

fn main() {
    let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").unwrap());
    let xml_path = manifest.join("modelDescription.xml");
    println!("cargo:rerun-if-changed={}", xml_path.display());
    let xml = fs::read_to_string(&xml_path).expect("read modelDescription.xml");
    let out_dir = PathBuf::from(env::var("OUT_DIR").unwrap());
    let variables = fmi2_slave::codegen::variables(&xml).unwrap_or_else(|e| panic!("{e}"));
    fs::write(out_dir.join("variables.rs"), variables).expect("write variables.rs");
    let exports = fmi2_slave::codegen::exports("crate::IpaModel");
    fs::write(out_dir.join("exports.rs"), exports).expect("write exports.rs");
}
