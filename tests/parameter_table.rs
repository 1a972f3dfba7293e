//! The parameter table `pfc_core::PARAMETERS` agrees with the FMU interface in
//! `modelDescription.xml` (the source of the FMU's variables), with the C header's
//! `PfcConfig` struct and with the README's variable table: same parameters in the same
//! order, same types, min/max equal to the table's bounds, start values equal to the
//! defaults, units and descriptions equal, each description stating the range.

use pfc_core::params::{ParamType, ParamValue, Parameter, PARAMETERS};
use std::path::Path;

fn read(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The start value as the table's value type.
fn parse_start(ty: ParamType, text: &str) -> ParamValue {
    match ty {
        ParamType::Real => ParamValue::Real(text.parse().expect("a real start")),
        ParamType::Integer | ParamType::Enumeration => {
            ParamValue::Integer(text.parse().expect("an integer start"))
        }
        ParamType::Boolean => ParamValue::Boolean(match text {
            "true" | "1" => true,
            "false" | "0" => false,
            other => panic!("boolean start {other:?}"),
        }),
    }
}

fn description_of(p: &Parameter, index: usize) -> String {
    p.description.replace("{i}", &(index + 1).to_string())
}

#[test]
fn model_description_parameters_agree_with_the_table() {
    let xml = read("modelDescription.xml");
    let doc = roxmltree::Document::parse(&xml).expect("modelDescription.xml is XML");
    let xml_parameters: Vec<roxmltree::Node> = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("ScalarVariable") && n.attribute("causality") == Some("parameter")
        })
        .collect();
    let table: Vec<(&Parameter, usize)> = PARAMETERS
        .iter()
        .flat_map(|p| (0..p.len()).map(move |i| (p, i)))
        .collect();
    let xml_names: Vec<&str> = xml_parameters
        .iter()
        .map(|n| n.attribute("name").unwrap())
        .collect();
    let table_names: Vec<&str> = table.iter().map(|(p, i)| p.fmu_names[*i]).collect();
    assert_eq!(
        xml_names, table_names,
        "the XML's parameters and the table's differ (names or order)"
    );
    for (sv, (p, i)) in xml_parameters.iter().zip(&table) {
        let name = p.fmu_names[*i];
        let ty = sv
            .children()
            .find(|c| c.is_element())
            .unwrap_or_else(|| panic!("{name} has no type element"));
        assert_eq!(ty.tag_name().name(), p.ty.xml_element(), "{name}: type");
        let start = ty
            .attribute("start")
            .unwrap_or_else(|| panic!("{name} has no start value"));
        assert_eq!(
            parse_start(p.ty, start),
            p.default_value(*i),
            "{name}: start value vs the default (PfcConfig::paper)"
        );
        for (attribute, bound) in [("min", p.range.min), ("max", p.range.max)] {
            let xml_bound = ty.attribute(attribute).map(|t| {
                t.parse::<f64>()
                    .unwrap_or_else(|_| panic!("{name}: {attribute} {t:?}"))
            });
            assert_eq!(xml_bound, bound.value(), "{name}: {attribute}");
        }
        assert_eq!(ty.attribute("unit"), p.unit, "{name}: unit");
        let description = sv.attribute("description").unwrap_or("");
        assert_eq!(description, description_of(p, *i), "{name}: description");
        assert!(
            description.contains(p.range.allowed),
            "{name}: the description does not state the range {:?}",
            p.range.allowed
        );
        if p.ty == ParamType::Enumeration {
            let declared = ty.attribute("declaredType").expect("an enumeration's type");
            assert_items(&doc, "SimpleType", declared, p, name);
        }
    }
}

/// Asserts that the type `declared` (an element `tag`: FMI 2's `SimpleType`, FMI 3's
/// `EnumerationType`) has the items of enumeration parameter `p` (named `name`).
fn assert_items(doc: &roxmltree::Document, tag: &str, declared: &str, p: &Parameter, name: &str) {
    let ty = doc
        .descendants()
        .find(|n| n.has_tag_name(tag) && n.attribute("name") == Some(declared))
        .unwrap_or_else(|| panic!("{name}: no {tag} {declared}"));
    let items: Vec<(&str, i32)> = ty
        .descendants()
        .filter(|n| n.has_tag_name("Item"))
        .map(|n| {
            (
                n.attribute("name").unwrap(),
                n.attribute("value").unwrap().parse().unwrap(),
            )
        })
        .collect();
    let table_items: Vec<(&str, i32)> = p.items.iter().map(|it| (it.xml_name, it.code)).collect();
    assert_eq!(items, table_items, "{name}: enumeration items");
}

/// The fields of `typedef struct PfcConfig { ... } PfcConfig;`: (name, is an array).
fn c_config_fields(header: &str) -> Vec<(String, bool)> {
    let start = header
        .find("typedef struct PfcConfig {")
        .expect("the header declares struct PfcConfig");
    let body = &header[start..];
    let body = &body[body.find('{').unwrap() + 1..body.find("} PfcConfig;").unwrap()];
    let mut without_comments = String::new();
    let mut rest = body;
    while let Some(open) = rest.find("/*") {
        without_comments.push_str(&rest[..open]);
        let close = rest[open..].find("*/").expect("closed comment") + open + 2;
        rest = &rest[close..];
    }
    without_comments.push_str(rest);
    without_comments
        .split(';')
        .map(str::trim)
        .filter(|d| !d.is_empty())
        .map(|declaration| {
            let declarator = declaration.split_whitespace().last().unwrap();
            match declarator.split_once('[') {
                Some((name, _)) => (name.to_string(), true),
                None => (declarator.to_string(), false),
            }
        })
        .collect()
}

#[test]
fn c_header_config_has_one_field_per_table_entry() {
    let fields = c_config_fields(&read("include/pneumatic_pfc.h"));
    for p in &PARAMETERS {
        let found: Vec<&(String, bool)> = fields.iter().filter(|(n, _)| n == p.c_field).collect();
        assert_eq!(
            found.len(),
            1,
            "struct PfcConfig must have one field {} (fields: {fields:?})",
            p.c_field
        );
        assert_eq!(found[0].1, p.len() > 1, "{}: array or scalar", p.c_field);
    }
    // `order` is the C API's own consistency check of a and b, not a parameter.
    let extra: Vec<&String> = fields
        .iter()
        .map(|(n, _)| n)
        .filter(|n| n.as_str() != "order" && !PARAMETERS.iter().any(|p| p.c_field == n.as_str()))
        .collect();
    assert!(
        extra.is_empty(),
        "struct PfcConfig has fields the table lacks: {extra:?}"
    );
}

#[test]
fn readme_variable_table_states_every_range() {
    let readme = read("README.md");
    for p in &PARAMETERS {
        let first = format!("`{}`", p.fmu_names[0]);
        let row = readme
            .lines()
            .find(|l| l.starts_with("| ") && l.contains(&first))
            .unwrap_or_else(|| panic!("README.md's variable table has no row for {first}"));
        assert!(
            row.contains(p.range.allowed),
            "README.md's row for {first} does not state {:?}",
            p.range.allowed
        );
    }
}

/// The FMI 3 type element of a table type.
fn fmi3_element(ty: ParamType) -> &'static str {
    match ty {
        ParamType::Real => "Float64",
        ParamType::Integer => "Int32",
        ParamType::Enumeration => "Enumeration",
        ParamType::Boolean => "Boolean",
    }
}

/// The same agreement for `fmi3/modelDescription.xml` (generated from the FMI 2 one by the
/// build): one variable per parameter, an array (`<Dimension>`) for `a` and `b`, FMI 3
/// types, start values (all elements), min/max, unit (through the variable's Float64Type),
/// description (`{i}` written `i`) and the enumeration items.
#[test]
fn fmi3_model_description_parameters_agree_with_the_table() {
    let xml = read("fmi3/modelDescription.xml");
    let doc = roxmltree::Document::parse(&xml).expect("fmi3/modelDescription.xml is XML");
    assert_eq!(doc.root_element().attribute("fmiVersion"), Some("3.0"));
    let variables = doc
        .descendants()
        .find(|n| n.has_tag_name("ModelVariables"))
        .expect("ModelVariables");
    let xml_parameters: Vec<roxmltree::Node> = variables
        .children()
        .filter(|n| n.is_element() && n.attribute("causality") == Some("parameter"))
        .collect();
    let names: Vec<&str> = xml_parameters
        .iter()
        .map(|n| n.attribute("name").unwrap())
        .collect();
    let table_names: Vec<&str> = PARAMETERS
        .iter()
        .map(|p| p.fmu_names[0].strip_suffix("[1]").unwrap_or(p.fmu_names[0]))
        .collect();
    assert_eq!(
        names, table_names,
        "the FMI 3 XML's parameters and the table's differ"
    );
    for (v, p) in xml_parameters.iter().zip(&PARAMETERS) {
        let name = v.attribute("name").unwrap();
        assert_eq!(v.tag_name().name(), fmi3_element(p.ty), "{name}: type");
        let dimension = v
            .children()
            .find(|c| c.has_tag_name("Dimension"))
            .map(|d| d.attribute("start").unwrap().parse::<usize>().unwrap());
        let is_array = p.fmu_names[0].ends_with("[1]");
        assert_eq!(dimension, is_array.then(|| p.len()), "{name}: dimension");
        let starts: Vec<ParamValue> = v
            .attribute("start")
            .unwrap_or_else(|| panic!("{name} has no start value"))
            .split_whitespace()
            .map(|s| parse_start(p.ty, s))
            .collect();
        let defaults: Vec<ParamValue> = (0..p.len()).map(|i| p.default_value(i)).collect();
        assert_eq!(starts, defaults, "{name}: start values vs the defaults");
        for (attribute, bound) in [("min", p.range.min), ("max", p.range.max)] {
            let xml_bound = v.attribute(attribute).map(|t| t.parse::<f64>().unwrap());
            assert_eq!(xml_bound, bound.value(), "{name}: {attribute}");
        }
        // FMI 3: a variable's unit is its Float64Type's.
        let unit = (v.tag_name().name() == "Float64")
            .then(|| v.attribute("declaredType"))
            .flatten()
            .map(|t| {
                doc.descendants()
                    .find(|n| n.has_tag_name("Float64Type") && n.attribute("name") == Some(t))
                    .unwrap_or_else(|| panic!("{name}: no Float64Type {t}"))
                    .attribute("unit")
                    .unwrap_or_else(|| panic!("{name}: Float64Type {t} has no unit"))
            });
        assert_eq!(
            v.attribute("unit"),
            None,
            "{name}: the unit is the declared type's"
        );
        assert_eq!(unit, p.unit, "{name}: unit");
        let description = v.attribute("description").unwrap_or("");
        assert_eq!(
            description,
            p.description.replace("{i}", "i"),
            "{name}: description"
        );
        assert!(
            description.contains(p.range.allowed),
            "{name}: range not stated"
        );
        if p.ty == ParamType::Enumeration {
            let declared = v.attribute("declaredType").expect("an enumeration's type");
            assert_items(&doc, "EnumerationType", declared, p, name);
        }
    }
}
