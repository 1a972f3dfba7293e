//! Build-script code generation: the FMU's FMI 3 interface from its FMI 2
//! `modelDescription.xml`, the one source of its variables. [`translate`] writes
//! `fmi3/modelDescription.xml` (arrays `x[1]`…`x[n]` become one variable with a
//! `<Dimension>`, `Real` `Float64`, `Integer` `Int32`, the enumeration types
//! `EnumerationType`s, a `time` variable is added) and the variable table of the glue.

use std::fmt::Write as _;

/// One FMI 3 variable being built from FMI 2 scalars.
struct Var3 {
    name: String,
    vr: u32,
    ty: &'static str,
    causality: String,
    variability: String,
    initial: Option<String>,
    description: String,
    descriptions: Vec<String>,
    declared_type: Option<String>,
    attributes: Vec<(String, String)>,
    starts: Vec<String>,
    elements: Vec<u32>,
    /// FMI 2 indices (1-based) of its elements.
    indices: Vec<usize>,
}

/// The FMI 3 modelDescription.xml and the Rust source of the variable table (for
/// `include!`), from the text of an FMI 2 modelDescription.xml.
pub fn translate(fmi2_xml: &str) -> Result<(String, String), String> {
    let doc =
        roxmltree::Document::parse(fmi2_xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let root = doc.root_element();
    let attr = |n: roxmltree::Node, a: &str| n.attribute(a).unwrap_or("").to_string();
    let cs = child(root, "CoSimulation").ok_or("modelDescription.xml has no CoSimulation")?;
    let model_identifier = attr(cs, "modelIdentifier");

    let mut vars: Vec<Var3> = Vec::new();
    let mut index_to_var: Vec<usize> = Vec::new();
    let mv = child(root, "ModelVariables").ok_or("no ModelVariables")?;
    for sv in mv.children().filter(|c| c.has_tag_name("ScalarVariable")) {
        let full = attr(sv, "name");
        let (base, index) = match full.strip_suffix(']').and_then(|s| s.split_once('[')) {
            Some((b, i)) => (
                b.to_string(),
                Some(i.parse::<usize>().map_err(|e| format!("{full}: {e}"))?),
            ),
            None => (full.clone(), None),
        };
        let ty_node = sv
            .children()
            .find(|c| c.is_element())
            .ok_or(format!("{full}: no type"))?;
        let ty = match ty_node.tag_name().name() {
            "Real" => "Float64",
            "Integer" => "Int32",
            "Boolean" => "Boolean",
            "Enumeration" => "Enumeration",
            other => {
                return Err(format!(
                    "{full}: type {other} has no FMI 3 translation here"
                ))
            }
        };
        let vr: u32 = attr(sv, "valueReference")
            .parse()
            .map_err(|e| format!("{full}: {e}"))?;
        let mut attributes = Vec::new();
        for a in ["unit", "displayUnit", "nominal"] {
            if ty_node.attribute(a).is_some() && !(a == "unit" && ty == "Float64") {
                return Err(format!("{full}: attribute {a} is not translated here"));
            }
        }
        for a in ["unit", "min", "max"] {
            if let Some(v) = ty_node.attribute(a) {
                attributes.push((a.to_string(), v.to_string()));
            }
        }
        let start = ty_node.attribute("start").map(|s| match (ty, s) {
            ("Boolean", "1") => "true".to_string(),
            ("Boolean", "0") => "false".to_string(),
            _ => s.to_string(),
        });
        let variability = sv
            .attribute("variability")
            .unwrap_or("continuous")
            .to_string();
        let continuing = index.is_some_and(|i| i > 1)
            && vars
                .last()
                .is_some_and(|v| v.name == base && v.elements.len() + 1 == index.unwrap());
        if continuing {
            let v = vars.last_mut().unwrap();
            if v.ty != ty
                || v.causality != attr(sv, "causality")
                || v.variability != variability
                || v.attributes != attributes
            {
                return Err(format!(
                    "{full}: differs from {base}[1] in type, causality, variability or attributes"
                ));
            }
            v.elements.push(vr);
            v.descriptions.push(attr(sv, "description"));
            v.starts.extend(start);
            v.indices.push(index_to_var.len() + 1);
        } else {
            if index.is_some_and(|i| i != 1) {
                return Err(format!(
                    "{full}: array elements must come in order from [1]"
                ));
            }
            vars.push(Var3 {
                name: base,
                vr,
                ty,
                causality: attr(sv, "causality"),
                variability,
                initial: sv.attribute("initial").map(str::to_string),
                description: String::new(),
                descriptions: vec![attr(sv, "description")],
                declared_type: ty_node.attribute("declaredType").map(str::to_string),
                attributes,
                starts: start.into_iter().collect(),
                elements: vec![vr],
                indices: vec![index_to_var.len() + 1],
            });
        }
        index_to_var.push(vars.len() - 1);
    }
    let is_array = |v: &Var3| v.indices.len() > 1 || vars_named_array(fmi2_xml, &v.name);
    for v in &mut vars {
        v.description = array_description(&v.descriptions);
    }
    if vars.iter().any(|v| v.causality == "independent") {
        return Err("an FMI 2 independent variable is not translated".into());
    }
    if vars.iter().any(|v| v.elements.contains(&0)) {
        return Err("value reference 0 is taken; FMI 3's time needs it".into());
    }

    // The XML.
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<!-- Generated from the FMI 2.0 modelDescription.xml by fmi3_slave::codegen (cargo build). Do not edit. -->\n");
    let token_text = interface_text(
        &attr(root, "modelName"),
        &model_identifier,
        &vars,
        &is_array,
    );
    let token = fmi2_slave::codegen::guid_of_text(&token_text);
    writeln!(x, "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{}\"\n  instantiationToken=\"{token}\"\n  description=\"{}\"\n  generationTool=\"{}\"\n  version=\"{}\"\n  variableNamingConvention=\"structured\">\n",
        esc(&attr(root, "modelName")), esc(&attr(root, "description")), esc(&attr(root, "generationTool")), esc(&attr(root, "version"))).unwrap();
    writeln!(x, "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"false\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    maxOutputDerivativeOrder=\"0\"\n    providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    canReturnEarlyAfterIntermediateUpdate=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    hasEventMode=\"true\"\n    providesEvaluateDiscreteStates=\"false\"/>\n", esc(&model_identifier)).unwrap();
    if let Some(ud) = child(root, "UnitDefinitions") {
        x.push_str("  <UnitDefinitions>\n");
        for u in ud.children().filter(|c| c.has_tag_name("Unit")) {
            writeln!(x, "    <Unit name=\"{}\">", esc(&attr(u, "name"))).unwrap();
            for b in u.children().filter(|c| c.is_element()) {
                writeln!(x, "      <{}{}/>", b.tag_name().name(), attributes_of(b)).unwrap();
            }
            x.push_str("    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n\n");
    }
    // Units: one Float64Type per unit, named as the unit, which the variables of that unit
    // declare as their type (the FMI 3 way that every importer here reads).
    let mut units: Vec<&str> = Vec::new();
    for v in &vars {
        for (a, val) in &v.attributes {
            if a == "unit" && !units.contains(&val.as_str()) {
                units.push(val);
            }
        }
    }
    let td = child(root, "TypeDefinitions");
    if td.is_some() || !units.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for u in &units {
            writeln!(x, "    <Float64Type name=\"{0}\" unit=\"{0}\"/>", esc(u)).unwrap();
        }
    }
    if let Some(td) = td {
        for st in td.children().filter(|c| c.has_tag_name("SimpleType")) {
            let e = child(st, "Enumeration").ok_or(format!(
                "SimpleType {}: only enumerations are translated",
                attr(st, "name")
            ))?;
            writeln!(
                x,
                "    <EnumerationType name=\"{}\">",
                esc(&attr(st, "name"))
            )
            .unwrap();
            for item in e.children().filter(|c| c.has_tag_name("Item")) {
                writeln!(x, "      <Item{}/>", attributes_of(item)).unwrap();
            }
            x.push_str("    </EnumerationType>\n");
        }
    }
    if td.is_some() || !units.is_empty() {
        x.push_str("  </TypeDefinitions>\n\n");
    }
    if let Some(lc) = child(root, "LogCategories") {
        x.push_str("  <LogCategories>\n");
        for c in lc.children().filter(|c| c.has_tag_name("Category")) {
            writeln!(x, "    <Category{}/>", attributes_of(c)).unwrap();
        }
        x.push_str("  </LogCategories>\n\n");
    }
    if let Some(de) = child(root, "DefaultExperiment") {
        writeln!(x, "  <DefaultExperiment{}/>\n", attributes_of(de)).unwrap();
    }
    x.push_str("  <ModelVariables>\n");
    x.push_str("    <Float64 name=\"time\" valueReference=\"0\" causality=\"independent\" variability=\"continuous\" description=\"Simulation time\"/>\n");
    for v in &vars {
        write!(
            x,
            "    <{} name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
            v.ty,
            esc(&v.name),
            v.vr,
            v.causality,
            v.variability
        )
        .unwrap();
        if let Some(i) = &v.initial {
            write!(x, " initial=\"{i}\"").unwrap();
        }
        if let Some(d) = &v.declared_type {
            write!(x, " declaredType=\"{}\"", esc(d)).unwrap();
        }
        for (a, val) in &v.attributes {
            // A unit is the variable's Float64Type's (see TypeDefinitions above).
            let (a, val) = if a == "unit" {
                ("declaredType", val.as_str())
            } else {
                (a.as_str(), val.as_str())
            };
            write!(x, " {a}=\"{}\"", esc(val)).unwrap();
        }
        if !v.starts.is_empty() {
            write!(x, " start=\"{}\"", esc(&v.starts.join(" "))).unwrap();
        }
        write!(x, "\n      description=\"{}\"", esc(&v.description)).unwrap();
        if is_array(v) {
            writeln!(
                x,
                ">\n      <Dimension start=\"{}\"/>\n    </{}>",
                v.elements.len(),
                v.ty
            )
            .unwrap();
        } else {
            x.push_str("/>\n");
        }
    }
    x.push_str("  </ModelVariables>\n\n  <ModelStructure>\n");
    if let Some(ms) = child(root, "ModelStructure") {
        for (section, tag) in [("Outputs", "Output"), ("InitialUnknowns", "InitialUnknown")] {
            let mut done: Vec<usize> = Vec::new();
            for u in child(ms, section)
                .iter()
                .flat_map(|s| s.children().filter(|c| c.has_tag_name("Unknown")))
            {
                let index: usize = attr(u, "index")
                    .parse()
                    .map_err(|e| format!("ModelStructure index: {e}"))?;
                let var = *index_to_var
                    .get(index - 1)
                    .ok_or("ModelStructure index out of range")?;
                if done.contains(&var) {
                    continue;
                }
                done.push(var);
                write!(x, "    <{tag} valueReference=\"{}\"", vars[var].vr).unwrap();
                if let Some(deps) = u.attribute("dependencies") {
                    let mut refs: Vec<u32> = Vec::new();
                    for d in deps.split_whitespace() {
                        let i: usize = d.parse().map_err(|e| format!("dependencies: {e}"))?;
                        let r = vars[*index_to_var.get(i - 1).ok_or("dependency out of range")?].vr;
                        if !refs.contains(&r) {
                            refs.push(r);
                        }
                    }
                    let refs: Vec<String> = refs.iter().map(u32::to_string).collect();
                    write!(x, " dependencies=\"{}\"", refs.join(" ")).unwrap();
                }
                x.push_str("/>\n");
            }
        }
    }
    x.push_str("  </ModelStructure>\n\n</fmiModelDescription>\n");

    // The table.
    let mut t = String::new();
    t.push_str("// Generated by fmi3_slave::codegen from modelDescription.xml. Do not edit.\n\n");
    writeln!(t, "/// The FMU's instantiationToken, as in fmi3/modelDescription.xml.\npub const INSTANTIATION_TOKEN: &str = {token:?};\n").unwrap();
    writeln!(t, "/// Every variable of fmi3/modelDescription.xml, in its order.\npub const VARIABLES: [::fmi3_slave::Variable; {}] = [", vars.len() + 1).unwrap();
    t.push_str("    ::fmi3_slave::Variable { name: \"time\", value_reference: 0, ty: ::fmi3_slave::Type::Float64, causality: ::fmi3_slave::Causality::Independent, variability: ::fmi3_slave::Variability::Continuous, elements: &[] },\n");
    let mut lookup = String::from("        0 => Some(&VARIABLES[0]),\n");
    for (i, v) in vars.iter().enumerate() {
        let elements: Vec<String> = v.elements.iter().map(u32::to_string).collect();
        writeln!(t, "    ::fmi3_slave::Variable {{ name: {:?}, value_reference: {}, ty: ::fmi3_slave::Type::{}, causality: ::fmi3_slave::Causality::{}, variability: ::fmi3_slave::Variability::{}, elements: &[{}] }},",
            v.name, v.vr, v.ty, camel(&v.causality), camel(&v.variability), elements.join(", ")).unwrap();
        writeln!(lookup, "        {} => Some(&VARIABLES[{}]),", v.vr, i + 1).unwrap();
    }
    t.push_str("];\n\n/// This FMU's FMI 3 variable table for the glue.\n#[derive(Debug)]\npub struct Table;\n\n");
    t.push_str("impl ::fmi3_slave::Fmi3Table for Table {\n    const INSTANTIATION_TOKEN: &'static str = INSTANTIATION_TOKEN;\n    fn lookup(vr: u32) -> Option<&'static ::fmi3_slave::Variable> {\n        match vr {\n");
    t.push_str(&lookup);
    t.push_str("            _ => None,\n        }\n    }\n    fn all() -> &'static [::fmi3_slave::Variable] {\n        &VARIABLES\n    }\n");
    // `is_direct`: per type, the value references of its one-value variables whose FMI 2
    // value reference is their own (a constant set the compiler tests as a bit mask).
    t.push_str("    #[inline(always)]\n    fn is_direct(vr: u32, ty: ::fmi3_slave::Type) -> bool {\n        match ty {\n");
    for ty in ["Float64", "Int32", "Boolean", "Enumeration"] {
        let direct: Vec<String> = vars
            .iter()
            .filter(|v| v.ty == ty && v.elements == [v.vr])
            .map(|v| v.vr.to_string())
            .collect();
        let test = if direct.is_empty() {
            "false".to_string()
        } else {
            format!("matches!(vr, {})", direct.join(" | "))
        };
        writeln!(t, "            ::fmi3_slave::Type::{ty} => {test},").unwrap();
    }
    t.push_str("        }\n    }\n}\n");
    Ok((x, t))
}

/// The first child element of `n` named `tag`.
fn child<'a, 'i>(n: roxmltree::Node<'a, 'i>, tag: &str) -> Option<roxmltree::Node<'a, 'i>> {
    n.children().find(|c| c.has_tag_name(tag))
}

/// Whether the FMI 2 XML names `base[1]` (an array of one element is still an array).
fn vars_named_array(xml: &str, base: &str) -> bool {
    xml.contains(&format!("name=\"{base}[1]\""))
}

/// The description of an array from its elements': the first one's with the element index
/// written `i` wherever the first and the second element's descriptions differ (by `1` and
/// `2`); a scalar's as it is.
fn array_description(descriptions: &[String]) -> String {
    let first = &descriptions[0];
    let Some(second) = descriptions.get(1) else {
        return first.clone();
    };
    let (a, b) = (first.as_bytes(), second.as_bytes());
    let index_only = a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x == y || (*x == b'1' && *y == b'2'));
    if !index_only {
        return first.clone();
    }
    let bytes: Vec<u8> = a
        .iter()
        .zip(b)
        .map(|(&x, &y)| if x == y { x } else { b'i' })
        .collect();
    String::from_utf8(bytes).unwrap_or_else(|_| first.clone())
}

/// The text the instantiationToken is a hash of: model name, identifier and every
/// variable's name, value reference, type, causality, variability, initial and dimension.
fn interface_text(
    model: &str,
    id: &str,
    vars: &[Var3],
    is_array: &dyn Fn(&Var3) -> bool,
) -> String {
    let mut s = format!("fmi3\n{model}\n{id}\n");
    for v in vars {
        let dim = if is_array(v) { v.elements.len() } else { 0 };
        writeln!(
            s,
            "{} {} {} {} {} {:?} {dim}",
            v.name, v.vr, v.ty, v.causality, v.variability, v.initial
        )
        .unwrap();
    }
    s
}

/// An element's attributes as ` a="v"`….
fn attributes_of(n: roxmltree::Node) -> String {
    n.attributes()
        .map(|a| format!(" {}=\"{}\"", a.name(), esc(a.value())))
        .collect()
}

/// XML attribute escaping.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `calculatedParameter` → `CalculatedParameter`.
fn camel(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
        .unwrap_or_default()
}

/// For an FMU crate's build script: translates `$CARGO_MANIFEST_DIR/modelDescription.xml`,
/// writes the table to `$OUT_DIR/fmi3_variables.rs` and checks that
/// `$CARGO_MANIFEST_DIR/fmi3/modelDescription.xml` is the translation; with
/// `PFC_WRITE_FMI3=1` it (re)writes that file instead. Panics with the reason on any
/// problem, which is how a build script reports one.
pub fn generate_fmu_sources() {
    use std::{env, fs, path::PathBuf};
    let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let xml_path = manifest.join("modelDescription.xml");
    let out_xml = manifest.join("fmi3").join("modelDescription.xml");
    println!("cargo:rerun-if-changed={}", xml_path.display());
    println!("cargo:rerun-if-changed={}", out_xml.display());
    println!("cargo:rerun-if-env-changed=PFC_WRITE_FMI3");
    let xml = fs::read_to_string(&xml_path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", xml_path.display()));
    let (fmi3_xml, table) = translate(&xml).unwrap_or_else(|e| panic!("{e}"));
    let out_dir = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR"));
    fs::write(out_dir.join("fmi3_variables.rs"), table).expect("write fmi3_variables.rs");
    fs::write(out_dir.join("fmi3_modelDescription.xml"), &fmi3_xml).expect("write the FMI 3 XML");
    if env::var("PFC_WRITE_FMI3").as_deref() == Ok("1") {
        fs::create_dir_all(out_xml.parent().unwrap()).expect("create fmi3/");
        fs::write(&out_xml, &fmi3_xml).expect("write fmi3/modelDescription.xml");
    } else if fs::read_to_string(&out_xml).ok().as_deref() != Some(fmi3_xml.as_str()) {
        panic!(
            "{} is not the FMI 3 translation of modelDescription.xml: run `make fmi3-xml` \
             (PFC_WRITE_FMI3=1 cargo build) to regenerate it",
            out_xml.display()
        );
    }
}
