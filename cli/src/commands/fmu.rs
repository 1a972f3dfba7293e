//! `pfc fmu`: the parameter file packaged as a PneumaticPFC FMU.

use super::args::FmuArgs;
use crate::error::Result;
use crate::params::load_params;

/// `pfc fmu`.
pub fn fmu_command(a: &FmuArgs) -> Result<()> {
    let config = load_params(&a.params)?;
    let source = a.params.display().to_string();
    let base = crate::base_fmu::locate(a.base.as_deref())?;
    let report = crate::fmu::package(&base, &a.output, &config, &source)?;
    println!(
        "wrote {} from {} (GUID {} unchanged, binary unchanged)",
        a.output.display(),
        base.display(),
        report.guid
    );
    println!(
        "{} parameters as start values in modelDescription.xml and {}",
        report.parameters,
        crate::fmu::START_VALUES
    );
    if report.changed.is_empty() {
        println!("no start value differs from the base FMU's");
    } else {
        println!("changed start values:");
        for (name, old, new) in &report.changed {
            println!("  {name:<20} {old:>22} -> {new}");
        }
    }
    if !report.documentation_missing.is_empty() {
        eprintln!(
            "pfc: warning: documentation/index.html has no row for {}; left as it was",
            report.documentation_missing.join(", ")
        );
    }
    println!(
        "validated: {}, {}, {} present; every start value equals the parameter file's",
        crate::fmu::MODEL_DESCRIPTION,
        crate::fmu::BINARY,
        crate::fmu::START_VALUES
    );
    Ok(())
}
