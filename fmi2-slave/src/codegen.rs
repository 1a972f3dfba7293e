//! Code generation for an FMU crate's build script.
//!
//! [`variables`] reads `modelDescription.xml` and writes the `Variable` enum (one variant per
//! variable or array of variables), the table `VARIABLES` with each one's value reference,
//! type, causality and variability, the value-reference lookup and the GUID. The model
//! matches on `Variable` exhaustively, so a variable added to the XML does not compile until
//! the code handles it, and the code cannot name a variable the XML does not have.
//!
//! [`exports`] writes the `#[no_mangle] unsafe extern "C"` fmi2* functions for one model
//! type: each a one-line call of the generic body in [`crate::exports`], with the official
//! prototype (checked against the bindgen types of the FMI 2 headers, and by `make c-test`
//! against the headers themselves). They are `unsafe` so that a Rust caller must write
//! `unsafe` to pass them pointers.

use fmi_schema::fmi2::{Causality, Fmi2ModelDescription, ScalarVariableElement, Variability};
use std::fmt::Write as _;
use std::str::FromStr;

/// The variable table of `xml` (a modelDescription.xml) as Rust source.
///
/// Refuses a description with a String variable (the glue has no String storage), one that
/// does not declare every log category the glue logs in (`logger::Category`, and
/// `logAll`), and one whose `guid` is not [`interface_guid`]: the GUID identifies the
/// interface (model name and identifier, and every variable's name, value reference, type,
/// causality, variability and initial), so it changes exactly when the interface does, and
/// a binary can never meet a description of another interface under the same GUID. Start
/// values, units and descriptions are not part of it: re-packaging an FMU with other start
/// values keeps its GUID.
pub fn variables(xml: &str) -> Result<String, String> {
    let md = Fmi2ModelDescription::from_str(xml)
        .map_err(|e| format!("modelDescription.xml does not parse: {e}"))?;
    if let Some(sv) = md
        .get_model_variables()
        .find(|sv| matches!(sv.elem, ScalarVariableElement::String))
    {
        return Err(format!(
            "modelDescription.xml: {} is a String variable; String variables are not supported",
            sv.name
        ));
    }
    let declared = log_categories(&md);
    let required = crate::logger::Category::ALL.map(crate::logger::Category::name);
    for name in required.iter().chain(&[crate::logger::LOG_ALL]) {
        if !declared.iter().any(|d| d == name) {
            return Err(format!(
                "modelDescription.xml: LogCategories must declare \"{name}\", a category the glue logs in"
            ));
        }
    }
    if declared.len() > crate::logger::MAX_CATEGORIES {
        return Err(format!(
            "modelDescription.xml: {} log categories, at most {} are supported",
            declared.len(),
            crate::logger::MAX_CATEGORIES
        ));
    }
    let guid = interface_guid(&md);
    if md.guid != guid {
        return Err(format!(
            "modelDescription.xml: guid is {} but this interface's GUID is {guid}: set guid=\"{guid}\"",
            md.guid
        ));
    }
    Ok(generate_variables(&md))
}

/// The names of the log categories of `md`, in its order.
fn log_categories(md: &Fmi2ModelDescription) -> Vec<String> {
    md.log_categories
        .as_ref()
        .map(|lc| lc.categories.iter().map(|c| c.name.clone()).collect())
        .unwrap_or_default()
}

/// The FMI type name of a variable (`Real`, `Integer`, ...).
fn kind_name(elem: &ScalarVariableElement) -> &'static str {
    match elem {
        ScalarVariableElement::Real(_) => "Real",
        ScalarVariableElement::Integer(_) => "Integer",
        ScalarVariableElement::Boolean(_) => "Boolean",
        ScalarVariableElement::Enumeration => "Enumeration",
        ScalarVariableElement::String => "String",
    }
}

/// For an FMU crate's build script: reads `$CARGO_MANIFEST_DIR/modelDescription.xml` and
/// writes `$OUT_DIR/variables.rs` ([`variables`]) and `$OUT_DIR/exports.rs` ([`exports`]
/// for the model type at path `model`). Returns `$OUT_DIR`. Panics with the reason on any
/// problem, which is how a build script reports one.
pub fn generate_fmu_sources(model: &str) -> std::path::PathBuf {
    use std::{env, fs, path::PathBuf};
    let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let xml_path = manifest.join("modelDescription.xml");
    println!("cargo:rerun-if-changed={}", xml_path.display());
    let xml = fs::read_to_string(&xml_path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", xml_path.display()));
    let out_dir = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR"));
    let table = variables(&xml).unwrap_or_else(|e| panic!("{e}"));
    fs::write(out_dir.join("variables.rs"), table).expect("write variables.rs");
    fs::write(out_dir.join("exports.rs"), exports(model)).expect("write exports.rs");
    out_dir
}

/// The GUID of a model description's interface: a 128-bit hash (two FNV-1a 64 with
/// different offsets) of its model name, model identifier and, for every variable, name,
/// value reference, type, causality, variability and initial, written as `{8-4-4-4-12}`.
pub fn interface_guid(md: &Fmi2ModelDescription) -> String {
    let mut text = String::new();
    let identifier = md
        .co_simulation
        .as_ref()
        .map_or("", |cs| cs.model_identifier.as_str());
    writeln!(text, "{}\n{identifier}", md.model_name).unwrap();
    for sv in md.get_model_variables() {
        let kind = kind_name(&sv.elem);
        writeln!(
            text,
            "{} {} {kind} {:?} {:?} {:?}",
            sv.name, sv.value_reference, sv.causality, sv.variability, sv.initial
        )
        .unwrap();
    }
    guid_of_text(&text)
}

/// The GUID rule of [`interface_guid`] on a text that describes an interface: a 128-bit
/// hash (two FNV-1a 64 with different offsets) written as `{8-4-4-4-12}`. The FMI 3 glue
/// derives its instantiationToken with it.
pub fn guid_of_text(text: &str) -> String {
    let fnv = |offset: u64| {
        text.bytes().fold(offset, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        })
    };
    let (hi, lo) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        hi >> 32,
        (hi >> 16) & 0xffff,
        hi & 0xffff,
        lo >> 48,
        lo & 0xffff_ffff_ffff
    )
}

/// Every exported function: name, C parameters (name: type) and return type.
const EXPORTS: &[(&str, &str, &str)] = &[
    ("fmi2GetTypesPlatform", "", "*const ::std::ffi::c_char"),
    ("fmi2GetVersion", "", "*const ::std::ffi::c_char"),
    ("fmi2SetDebugLogging", "c: fmi2Component, logging_on: fmi2Boolean, n_categories: usize, categories: *const fmi2String", "fmi2Status"),
    ("fmi2Instantiate", "instance_name: fmi2String, fmu_type: fmi2Type, fmu_guid: fmi2String, fmu_resource_location: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean", "fmi2Component"),
    ("fmi2FreeInstance", "c: fmi2Component", ""),
    ("fmi2SetupExperiment", "c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real, start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real", "fmi2Status"),
    ("fmi2EnterInitializationMode", "c: fmi2Component", "fmi2Status"),
    ("fmi2ExitInitializationMode", "c: fmi2Component", "fmi2Status"),
    ("fmi2Terminate", "c: fmi2Component", "fmi2Status"),
    ("fmi2Reset", "c: fmi2Component", "fmi2Status"),
    ("fmi2GetReal", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real", "fmi2Status"),
    ("fmi2GetInteger", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer", "fmi2Status"),
    ("fmi2GetBoolean", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean", "fmi2Status"),
    ("fmi2GetString", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String", "fmi2Status"),
    ("fmi2SetReal", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real", "fmi2Status"),
    ("fmi2SetInteger", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer", "fmi2Status"),
    ("fmi2SetBoolean", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean", "fmi2Status"),
    ("fmi2SetString", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String", "fmi2Status"),
    ("fmi2GetFMUstate", "c: fmi2Component, state: *mut fmi2FMUstate", "fmi2Status"),
    ("fmi2SetFMUstate", "c: fmi2Component, state: fmi2FMUstate", "fmi2Status"),
    ("fmi2FreeFMUstate", "c: fmi2Component, state: *mut fmi2FMUstate", "fmi2Status"),
    ("fmi2SerializedFMUstateSize", "c: fmi2Component, state: fmi2FMUstate, size: *mut usize", "fmi2Status"),
    ("fmi2SerializeFMUstate", "c: fmi2Component, state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize", "fmi2Status"),
    ("fmi2DeSerializeFMUstate", "c: fmi2Component, bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate", "fmi2Status"),
    ("fmi2GetDirectionalDerivative", "c: fmi2Component, v_unknown: *const fmi2ValueReference, n_unknown: usize, v_known: *const fmi2ValueReference, n_known: usize, dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real", "fmi2Status"),
    ("fmi2SetRealInputDerivatives", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *const fmi2Real", "fmi2Status"),
    ("fmi2GetRealOutputDerivatives", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *mut fmi2Real", "fmi2Status"),
    ("fmi2DoStep", "c: fmi2Component, t: fmi2Real, h: fmi2Real, no_set_prior: fmi2Boolean", "fmi2Status"),
    ("fmi2CancelStep", "c: fmi2Component", "fmi2Status"),
    ("fmi2GetStatus", "c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status", "fmi2Status"),
    ("fmi2GetRealStatus", "c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real", "fmi2Status"),
    ("fmi2GetIntegerStatus", "c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Integer", "fmi2Status"),
    ("fmi2GetBooleanStatus", "c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean", "fmi2Status"),
    ("fmi2GetStringStatus", "c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2String", "fmi2Status"),
];

/// The `extern "C"` fmi2* exports for the model type at path `model` (e.g.
/// `crate::fmu::PfcModel`) as Rust source, to `include!` in a module of the FMU crate.
pub fn exports(model: &str) -> String {
    let mut code = String::new();
    code.push_str("// Generated by fmi2_slave::codegen::exports. Do not edit.\n");
    code.push_str("#[allow(unused_imports)]\nuse ::fmi2_slave::binding::*;\n\n");
    for (name, params, ret) in EXPORTS {
        let args: Vec<&str> = params
            .split(", ")
            .filter(|p| !p.is_empty())
            .map(|p| p.split(':').next().unwrap_or("").trim())
            .collect();
        let ret = if ret.is_empty() {
            String::new()
        } else {
            format!(" -> {ret}")
        };
        writeln!(code, "/// `{name}`: see [`::fmi2_slave::exports::{name}`].").unwrap();
        writeln!(
            code,
            "///\n/// # Safety\n///\n/// Every pointer argument is NULL or valid as the FMI 2.0 standard says for `{name}`."
        )
        .unwrap();
        writeln!(code, "#[no_mangle]").unwrap();
        writeln!(code, "pub unsafe extern \"C\" fn {name}({params}){ret} {{").unwrap();
        writeln!(
            code,
            "    // SAFETY: the caller's contract is the FMI one, as the generic body requires.\n    \
             unsafe {{ ::fmi2_slave::exports::{name}::<{model}>({}) }}",
            args.join(", ")
        )
        .unwrap();
        writeln!(code, "}}\n").unwrap();
    }
    code.push_str("// Every export has the official prototype: a mismatch is a type error here.\n");
    code.push_str("const _: () = {\n");
    for (name, _, _) in EXPORTS {
        writeln!(code, "    let _: {name}TYPE = Some({name});").unwrap();
    }
    code.push_str("};\n");
    code
}

/// Splits `x_hat[3]` into (`x_hat`, Some(3)).
fn split_name(name: &str) -> (&str, Option<usize>) {
    match name.strip_suffix(']').and_then(|s| s.split_once('[')) {
        Some((base, index)) => (base, Some(index.parse().expect("array index"))),
        None => (name, None),
    }
}

fn camel(base: &str) -> String {
    base.split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect()
}

fn generate_variables(md: &Fmi2ModelDescription) -> String {
    let cs = md
        .co_simulation
        .as_ref()
        .expect("modelDescription.xml must have a CoSimulation element");
    let mut variants: Vec<(String, bool)> = Vec::new();
    let mut table = String::new();
    let mut lookup = String::new();
    let mut seen_vr = std::collections::BTreeSet::new();
    for (i, sv) in md.get_model_variables().enumerate() {
        let (base, index) = split_name(&sv.name);
        let variant = camel(base);
        let expr = match index {
            Some(k) => {
                assert!(k >= 1, "{}: array indices start at 1", sv.name);
                format!("Variable::{variant}({})", k - 1)
            }
            None => format!("Variable::{variant}"),
        };
        if !variants.iter().any(|(v, _)| *v == variant) {
            variants.push((variant, index.is_some()));
        }
        assert!(
            seen_vr.insert(sv.value_reference),
            "{}: value reference {} used twice",
            sv.name,
            sv.value_reference
        );
        let kind = kind_name(&sv.elem);
        let causality = match sv.causality {
            Causality::Parameter => "Parameter",
            Causality::CalculatedParameter => "CalculatedParameter",
            Causality::Input => "Input",
            Causality::Output => "Output",
            Causality::Local => "Local",
            Causality::Independent => "Independent",
        };
        let variability = match sv.variability.unwrap_or(Variability::Continuous) {
            Variability::Constant => "Constant",
            Variability::Fixed => "Fixed",
            Variability::Tunable => "Tunable",
            Variability::Discrete => "Discrete",
            Variability::Continuous => "Continuous",
        };
        writeln!(
            table,
            "    VariableInfo {{ name: {:?}, value_reference: {}, variable: {expr}, kind: ::fmi2_slave::Kind::{kind}, \
             causality: ::fmi2_slave::Causality::{causality}, variability: ::fmi2_slave::Variability::{variability} }},",
            sv.name, sv.value_reference
        )
        .unwrap();
        writeln!(
            lookup,
            "        {} => Some(&VARIABLES[{i}]),",
            sv.value_reference
        )
        .unwrap();
    }
    let count = seen_vr.len();
    let mut code = String::new();
    code.push_str(
        "// Generated by fmi2_slave::codegen from modelDescription.xml. Do not edit.\n\n",
    );
    code.push_str("/// A row of this FMU's variable table.\n");
    code.push_str("pub type VariableInfo = ::fmi2_slave::VariableInfo<Variable>;\n\n");
    writeln!(code, "/// The FMU's GUID, as in modelDescription.xml.").unwrap();
    writeln!(code, "pub const GUID: &str = {:?};", md.guid).unwrap();
    writeln!(code, "/// The co-simulation model identifier.").unwrap();
    writeln!(
        code,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        cs.model_identifier
    )
    .unwrap();
    writeln!(
        code,
        "/// The log categories, in modelDescription.xml order."
    )
    .unwrap();
    writeln!(
        code,
        "pub const LOG_CATEGORIES: &[&str] = &{:?};",
        log_categories(md)
    )
    .unwrap();
    code.push_str(
        "\n/// Every variable of modelDescription.xml; arrays carry their 0-based index.\n",
    );
    code.push_str("#[derive(Debug, Clone, Copy, PartialEq, Eq)]\npub enum Variable {\n");
    for (v, is_array) in &variants {
        writeln!(code, "    /// See modelDescription.xml.").unwrap();
        if *is_array {
            writeln!(code, "    {v}(usize),").unwrap();
        } else {
            writeln!(code, "    {v},").unwrap();
        }
    }
    code.push_str("}\n\n");
    writeln!(code, "/// All variables, in modelDescription.xml order.").unwrap();
    writeln!(code, "pub const VARIABLES: [VariableInfo; {count}] = [").unwrap();
    code.push_str(&table);
    code.push_str("];\n\n");
    code.push_str(
        "/// This FMU's variable table for the glue.\n#[derive(Debug)]\npub struct Table;\n\n\
         impl ::fmi2_slave::VariableTable for Table {\n    type Variable = Variable;\n    \
         const GUID: &'static str = GUID;\n    \
         const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;\n    \
         const LOG_CATEGORIES: &'static [&'static str] = LOG_CATEGORIES;\n    \
         fn lookup(vr: u32) -> Option<&'static VariableInfo> {\n        lookup(vr)\n    }\n    \
         fn all() -> &'static [VariableInfo] {\n        &VARIABLES\n    }\n}\n\n",
    );
    code.push_str("/// The variable with value reference `vr`, if any.\n");
    code.push_str(
        "pub const fn lookup(vr: u32) -> Option<&'static VariableInfo> {\n    match vr {\n",
    );
    code.push_str(&lookup);
    code.push_str("        _ => None,\n    }\n}\n");
    code
}
