//! Re-packaging the PneumaticPFC FMU with other start values, FMI 2.0 or FMI 3.0 (the base
//! FMU's `fmiVersion` decides, see [`Layout`]).
//!
//! The new FMU is the base FMU with three entries rewritten and everything else copied byte
//! for byte (same binary, same GUID or instantiationToken):
//!
//! - `modelDescription.xml`: only the `start` attribute of each parameter's type element
//!   changes (FMI 3: of each parameter's variable element, all elements of an array in one
//!   attribute). The XML is parsed (roxmltree) to find each variable by name and the
//!   byte range of its start value, and only those bytes are replaced in the original text,
//!   so comments, layout and every other attribute stay as they were;
//! - `resources/start_values.txt`: every parameter as `name = value`, one a line (the FMU
//!   reads it at instantiation; reals are written in Rust's shortest round-trip form, so
//!   they are read back exactly; the names are the FMI 2 scalar names, `a[1]`..., in both
//!   versions: the FMI 3 FMU runs the same model);
//! - `documentation/index.html`, when present: the start column of the variable table.
//!
//! The written FMU is then opened again and validated: the required entries exist, every
//! start value in the XML and in `start_values.txt` equals the parameter, the GUID and the
//! binary are the base's.
//!
//! By job: [`start`] (the start values, typed, and `start_values.txt`), [`rewrite`] (the
//! byte-exact rewrite of the XML and the documentation); here the layouts, the packaging and
//! the validation.

use crate::error::{Error, Result};
use pfc_core::PfcConfig;
use std::fs::File;
use std::io::{Read, Write};
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipArchive, ZipWriter};

/// Archive path of the model description.
pub const MODEL_DESCRIPTION: &str = "modelDescription.xml";
/// Archive path of the Linux x86-64 binary of an FMI 2 FMU.
pub const BINARY: &str = "binaries/linux64/PneumaticPFC.so";
/// Archive path of the Linux x86-64 binary of an FMI 3 FMU.
pub const BINARY3: &str = "binaries/x86_64-linux/PneumaticPFC.so";

/// The interface of a base FMU: FMI 2.0 (`ScalarVariable`s, `a[1]`...) or FMI 3.0 (typed
/// variable elements, `a` one array).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// fmiVersion 2.0.
    Fmi2,
    /// fmiVersion 3.0.
    Fmi3,
}

impl Layout {
    /// The layout of a model description's text (its `fmiVersion`).
    pub fn of(xml: &str) -> Option<Layout> {
        let doc = roxmltree::Document::parse(xml).ok()?;
        match doc.root_element().attribute("fmiVersion")? {
            v if v.starts_with("2.") => Some(Layout::Fmi2),
            v if v.starts_with("3.") => Some(Layout::Fmi3),
            _ => None,
        }
    }

    /// The Linux x86-64 binary's archive path.
    pub fn binary(self) -> &'static str {
        match self {
            Layout::Fmi2 => BINARY,
            Layout::Fmi3 => BINARY3,
        }
    }

    /// The attribute naming the interface: `guid` or `instantiationToken`.
    pub fn token_attribute(self) -> &'static str {
        match self {
            Layout::Fmi2 => "guid",
            Layout::Fmi3 => "instantiationToken",
        }
    }
}

/// Archive path of the start values the FMU reads at instantiation.
pub const START_VALUES: &str = "resources/start_values.txt";
/// Archive path of the generated documentation.
pub const DOCUMENTATION: &str = "documentation/index.html";

pub mod rewrite;
pub mod start;

pub use rewrite::{locate_start, rewrite_documentation, rewrite_model_description, StartLocation};
pub use start::{parse_start_values, start_values, start_values_text, starts, Start, StartValue};

fn zip_error(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::input(format!(
        "{}: is not a readable FMU (zip): {e}",
        path.display()
    ))
}

fn read_entry<R: Read + std::io::Seek>(
    archive: &mut ZipArchive<R>,
    path: &Path,
    entry: &str,
) -> Result<Vec<u8>> {
    let mut f = archive.by_name(entry).map_err(|_| {
        Error::input(format!(
            "{}: has no {entry}: not a PneumaticPFC FMU",
            path.display()
        ))
    })?;
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes)
        .map_err(|e| zip_error(path, format!("{entry}: {e}")))?;
    Ok(bytes)
}

/// What [`package`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct PackageReport {
    /// Variables whose start value changed, with old and new text.
    pub changed: Vec<(String, String, String)>,
    /// Number of parameters written.
    pub parameters: usize,
    /// The model's GUID (FMI 3: instantiationToken).
    pub guid: String,
    /// The base's (and the written FMU's) interface.
    pub layout: Layout,
    /// Documentation rows that could not be updated.
    pub documentation_missing: Vec<String>,
}

/// The GUID (FMI 2) or instantiationToken (FMI 3) of a model description.
fn guid_of(xml: &str) -> Option<String> {
    let layout = Layout::of(xml)?;
    let doc = roxmltree::Document::parse(xml).ok()?;
    doc.root_element()
        .attribute(layout.token_attribute())
        .map(str::to_string)
}

/// The layout of the base's model description, or why it has none this tool knows.
fn layout_of(xml: &str, base: &str) -> Result<Layout> {
    Layout::of(xml).ok_or_else(|| {
        Error::input(format!(
            "{base}: modelDescription.xml has no fmiVersion 2.0 or 3.0: not a PneumaticPFC FMU"
        ))
    })
}

/// Writes the FMU `out` from `base` with the start values of `config`, then validates it.
pub fn package(base: &Path, out: &Path, config: &PfcConfig, source: &str) -> Result<PackageReport> {
    let file = File::open(base).map_err(|e| {
        Error::input(format!(
            "base FMU {}: cannot be opened: {e} (build it with `make fmu`, or pass --base)",
            base.display()
        ))
    })?;
    let mut archive = ZipArchive::new(file).map_err(|e| zip_error(base, e))?;
    let xml_bytes = read_entry(&mut archive, base, MODEL_DESCRIPTION)?;
    let xml = String::from_utf8(xml_bytes).map_err(|_| {
        Error::input(format!(
            "{}: modelDescription.xml is not UTF-8",
            base.display()
        ))
    })?;
    let base_name = base.display().to_string();
    let layout = layout_of(&xml, &base_name)?;
    read_entry(&mut archive, base, layout.binary())?;
    let values = starts(config, layout);
    let scalars = start_values(config);
    let new_xml = rewrite_model_description(&xml, &values, &base_name)?;
    let guid = guid_of(&xml).ok_or_else(|| {
        Error::input(format!(
            "{base_name}: modelDescription.xml has no {} attribute",
            layout.token_attribute()
        ))
    })?;
    let old_doc = roxmltree::Document::parse(&xml)
        .map_err(|e| Error::input(format!("{base_name}: modelDescription.xml: {e}")))?;
    let changed = values
        .iter()
        .filter_map(|v| {
            let old = locate_start(&old_doc, &xml, &v.name)?
                .current
                .unwrap_or_default();
            (!v.matches(&old)).then(|| (v.name.clone(), old, v.text()))
        })
        .collect();

    let tmp = out.with_extension("fmu.tmp");
    let mut documentation_missing = Vec::new();
    {
        let f = File::create(&tmp)
            .map_err(|e| Error::failure(format!("cannot write {}: {e}", tmp.display())))?;
        let mut w = ZipWriter::new(f);
        let options = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
        let werr = |e: &dyn std::fmt::Display| {
            Error::failure(format!("cannot write {}: {e}", tmp.display()))
        };
        let mut wrote_xml = false;
        // Rewritten entries keep the base's time stamp of modelDescription.xml.
        let stamp = archive
            .by_name(MODEL_DESCRIPTION)
            .ok()
            .and_then(|f| f.last_modified());
        let options = match stamp {
            Some(t) => options.last_modified_time(t),
            None => options,
        };
        for i in 0..archive.len() {
            let name = archive
                .by_index_raw(i)
                .map_err(|e| zip_error(base, e))?
                .name()
                .to_string();
            if name == MODEL_DESCRIPTION {
                w.start_file(name, options).map_err(|e| werr(&e))?;
                w.write_all(new_xml.as_bytes()).map_err(|e| werr(&e))?;
                wrote_xml = true;
            } else if name == START_VALUES {
                // Replaced below.
            } else if name == DOCUMENTATION {
                let html = read_entry(&mut archive, base, DOCUMENTATION)?;
                let html = String::from_utf8_lossy(&html);
                let (doc, missing) = rewrite_documentation(&html, &values);
                documentation_missing = missing;
                w.start_file(name, options).map_err(|e| werr(&e))?;
                w.write_all(doc.as_bytes()).map_err(|e| werr(&e))?;
            } else {
                let entry = archive.by_index_raw(i).map_err(|e| zip_error(base, e))?;
                w.raw_copy_file(entry).map_err(|e| werr(&e))?;
            }
        }
        debug_assert!(wrote_xml);
        w.start_file(START_VALUES, options).map_err(|e| werr(&e))?;
        w.write_all(start_values_text(&scalars, source).as_bytes())
            .map_err(|e| werr(&e))?;
        w.finish().map_err(|e| werr(&e))?;
    }
    let result = validate(&tmp, base, config).and_then(|()| {
        std::fs::rename(&tmp, out)
            .map_err(|e| Error::failure(format!("cannot write {}: {e}", out.display())))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result?;
    Ok(PackageReport {
        changed,
        parameters: scalars.len(),
        guid,
        layout,
        documentation_missing,
    })
}

/// Checks a written FMU against its base and the parameters it must carry: the required
/// entries exist, every start value (XML and `start_values.txt`) equals the parameter, the
/// GUID (instantiationToken) and the binary are unchanged.
pub fn validate(fmu: &Path, base: &Path, config: &PfcConfig) -> Result<()> {
    let fail = |m: String| Error::failure(format!("validation of {} failed: {m}", fmu.display()));
    let open = |p: &Path| -> Result<ZipArchive<File>> {
        let f = File::open(p).map_err(|e| fail(format!("{}: {e}", p.display())))?;
        ZipArchive::new(f).map_err(|e| fail(format!("{}: {e}", p.display())))
    };
    let mut new = open(fmu)?;
    let mut old = open(base)?;
    let xml = String::from_utf8(read_entry(&mut new, fmu, MODEL_DESCRIPTION)?)
        .map_err(|_| fail("modelDescription.xml is not UTF-8".into()))?;
    let layout = Layout::of(&xml).ok_or_else(|| fail("no fmiVersion 2.0 or 3.0".into()))?;
    let binary = layout.binary();
    for entry in [MODEL_DESCRIPTION, binary, START_VALUES] {
        if new.by_name(entry).is_err() {
            return Err(fail(format!("{entry} is missing")));
        }
    }
    let old_xml =
        String::from_utf8_lossy(&read_entry(&mut old, base, MODEL_DESCRIPTION)?).into_owned();
    if guid_of(&xml) != guid_of(&old_xml) {
        return Err(fail("the GUID differs from the base FMU's".into()));
    }
    if read_entry(&mut new, fmu, binary)? != read_entry(&mut old, base, binary)? {
        return Err(fail(format!("{binary} differs from the base FMU's")));
    }
    let doc = roxmltree::Document::parse(&xml)
        .map_err(|e| fail(format!("modelDescription.xml is not XML: {e}")))?;
    let txt = String::from_utf8(read_entry(&mut new, fmu, START_VALUES)?)
        .map_err(|_| fail("start_values.txt is not UTF-8".into()))?;
    let listed = parse_start_values(&txt).map_err(|e| fail(format!("start_values.txt, {e}")))?;
    for value in starts(config, layout) {
        let name = &value.name;
        let loc = locate_start(&doc, &xml, name)
            .ok_or_else(|| fail(format!("variable {name} is missing")))?;
        let text = loc.current.unwrap_or_default();
        if !value.matches(&text) {
            return Err(fail(format!(
                "{name} has start \"{text}\" in modelDescription.xml, expected {}",
                value.text()
            )));
        }
    }
    let values = start_values(config);
    for (name, value) in &values {
        let in_txt: Vec<&String> = listed
            .iter()
            .filter(|(n, _)| n == name)
            .map(|(_, v)| v)
            .collect();
        match in_txt.as_slice() {
            [v] if value.parse_like(v) == Some(*value) => {}
            _ => {
                return Err(fail(format!(
                    "{name} is not listed once with value {} in start_values.txt",
                    value.text()
                )))
            }
        }
    }
    if listed.len() != values.len() {
        return Err(fail(format!(
            "start_values.txt lists {} values, expected {}",
            listed.len(),
            values.len()
        )));
    }
    Ok(())
}
