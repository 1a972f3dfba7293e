//! `pfc fmu`: the parameter file packaged as a PneumaticPFC FMU (FMI 2.0 or FMI 3.0).

use super::args::FmuArgs;
use crate::error::Result;
use crate::params::load_params;

/// `pfc fmu`.
pub fn fmu_command(a: &FmuArgs) -> Result<()> {
    let config = load_params(&a.params)?;
    let source = a.params.display().to_string();
    let version = a.fmi_version.unwrap_or(2);
    let base = crate::base_fmu::locate(a.base.as_deref(), version)?;
    let report = crate::fmu::package(&base, &a.output, &config, &source)?;
    let found = match report.layout {
        crate::fmu::Layout::Fmi2 => 2,
        crate::fmu::Layout::Fmi3 => 3,
    };
    if a.fmi_version.is_some_and(|v| v != found) {
        let _ = std::fs::remove_file(&a.output);
        return Err(crate::error::Error::input(format!(
            "--fmi-version {version}, but the base FMU {} is an FMI {found}.0 FMU",
            base.display()
        )));
    }
    println!(
        "wrote {} from {} (FMI {found}.0, {} {} unchanged, binary unchanged)",
        a.output.display(),
        base.display(),
        report.layout.token_attribute(),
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
        report.layout.binary(),
        crate::fmu::START_VALUES
    );
    Ok(())
}
