//! The start values of the parameters: typed as their variables in the model description
//! (FMI 2 scalars, FMI 3 arrays) and as the text of `resources/start_values.txt`.

use super::Layout;
use pfc_core::params::{ParamType, ParamValue, PARAMETERS};
use pfc_core::PfcConfig;

/// The start value(s) of one variable of the base's interface: a scalar, or (FMI 3) every
/// element of an array, written space-separated.
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    /// The variable's name in the model description.
    pub name: String,
    /// Its type element's tag (`Real`, `Float64`, ...).
    pub element: &'static str,
    /// Its value, or its elements' values.
    pub values: Vec<StartValue>,
}

impl Start {
    /// The attribute text.
    pub fn text(&self) -> String {
        let texts: Vec<String> = self.values.iter().map(StartValue::text).collect();
        texts.join(" ")
    }

    /// Whether attribute text `text` holds these values.
    pub fn matches(&self, text: &str) -> bool {
        let parts: Vec<&str> = text.split_whitespace().collect();
        parts.len() == self.values.len()
            && parts
                .iter()
                .zip(&self.values)
                .all(|(t, v)| v.parse_like(t) == Some(*v))
    }
}

/// Every parameter of `config` as the start values of the variables of `layout`.
pub fn starts(config: &PfcConfig, layout: Layout) -> Vec<Start> {
    match layout {
        Layout::Fmi2 => start_values(config)
            .into_iter()
            .map(|(name, v)| Start {
                name,
                element: v.element(),
                values: vec![v],
            })
            .collect(),
        Layout::Fmi3 => PARAMETERS
            .iter()
            .map(|p| Start {
                name: p.fmu_names[0]
                    .strip_suffix("[1]")
                    .unwrap_or(p.fmu_names[0])
                    .to_string(),
                element: match p.ty {
                    ParamType::Real => "Float64",
                    ParamType::Integer => "Int32",
                    ParamType::Enumeration => "Enumeration",
                    ParamType::Boolean => "Boolean",
                },
                values: (0..p.len())
                    .map(|i| start_value(p.ty, p.get(config, i)))
                    .collect(),
            })
            .collect(),
    }
}

/// A start value, typed as its variable in `modelDescription.xml`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StartValue {
    /// `<Real start=...>`.
    Real(f64),
    /// `<Integer start=...>`.
    Integer(i64),
    /// `<Enumeration start=...>` (the item's value).
    Enumeration(i64),
    /// `<Boolean start=...>`.
    Boolean(bool),
}

impl StartValue {
    /// The type element's tag.
    pub fn element(&self) -> &'static str {
        match self {
            StartValue::Real(_) => "Real",
            StartValue::Integer(_) => "Integer",
            StartValue::Enumeration(_) => "Enumeration",
            StartValue::Boolean(_) => "Boolean",
        }
    }

    /// The attribute text: reals in shortest round-trip form (`{:?}`).
    pub fn text(&self) -> String {
        match self {
            StartValue::Real(v) => format!("{v:?}"),
            StartValue::Integer(v) | StartValue::Enumeration(v) => v.to_string(),
            StartValue::Boolean(v) => v.to_string(),
        }
    }

    /// Parses attribute text as a value of the same type as `self`.
    pub fn parse_like(&self, text: &str) -> Option<StartValue> {
        let t = text.trim();
        match self {
            StartValue::Real(_) => t.parse().ok().map(StartValue::Real),
            StartValue::Integer(_) => t.parse().ok().map(StartValue::Integer),
            StartValue::Enumeration(_) => t.parse().ok().map(StartValue::Enumeration),
            StartValue::Boolean(_) => match t {
                "true" | "1" => Some(StartValue::Boolean(true)),
                "false" | "0" => Some(StartValue::Boolean(false)),
                _ => None,
            },
        }
    }
}

/// Every parameter of `config` under its FMU variable name, in the order of
/// `pfc_core::PARAMETERS` (that of `modelDescription.xml`).
pub fn start_values(config: &PfcConfig) -> Vec<(String, StartValue)> {
    PARAMETERS
        .iter()
        .flat_map(|p| {
            p.fmu_names
                .iter()
                .enumerate()
                .map(move |(i, name)| (name.to_string(), start_value(p.ty, p.get(config, i))))
        })
        .collect()
}

/// A table value as the start value of a variable of type `ty`.
fn start_value(ty: ParamType, value: ParamValue) -> StartValue {
    match value {
        ParamValue::Real(v) => StartValue::Real(v),
        ParamValue::Integer(n) if ty == ParamType::Enumeration => {
            StartValue::Enumeration(i64::from(n))
        }
        ParamValue::Integer(n) => StartValue::Integer(i64::from(n)),
        ParamValue::Boolean(b) => StartValue::Boolean(b),
    }
}

/// The text of `resources/start_values.txt`.
pub fn start_values_text(values: &[(String, StartValue)], source: &str) -> String {
    let mut s = String::new();
    s.push_str("# PneumaticPFC start values, read by the FMU at instantiation.\n");
    s.push_str(&format!("# Written by pfc fmu from {source}.\n"));
    s.push_str("# One `name = value` a line, names as in the FMI 2 modelDescription.xml;\n");
    s.push_str("# observer: 1 = full order, 2 = reduced order.\n");
    for (name, value) in values {
        s.push_str(&format!("{name} = {}\n", value.text()));
    }
    s
}

/// Parses `start_values.txt` text into `(name, value text, line)`.
pub fn parse_start_values(text: &str) -> std::result::Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let content = line.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let (name, value) = content
            .split_once('=')
            .ok_or_else(|| format!("line {}: expected `name = value`", i + 1))?;
        out.push((name.trim().to_string(), value.trim().to_string()));
    }
    Ok(out)
}
