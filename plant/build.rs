//! Generates the plant FMU's variable table and its fmi2* exports from
//! `modelDescription.xml` with `fmi2_slave::codegen`, and its FMI 3 interface
//! (`fmi3/modelDescription.xml`, the FMI 3 table) with `fmi3_slave::codegen` (see the
//! controller's `build.rs`).

fn main() {
    fmi2_slave::codegen::generate_fmu_sources("crate::IpaModel");
    fmi3_slave::codegen::generate_fmu_sources();
}
