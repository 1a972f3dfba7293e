//! The parameter file: the identified model and the controller's parameters, as TOML.
//!
//! ```toml
//! sample_period = 0.01
//! a = [-1.932, 1.092, -0.1577]
//! b = [0.001269, 0.0004517, -0.0003498]
//! alpha = 0.9
//! coincidence_horizon = 8
//! observer = "reduced"      # or "full"
//! observer_pole = 0.5
//! u_min = -315.0
//! u_max = 315.0
//! offset_free = false
//! ```
//!
//! `sample_period`, `a` and `b` are required; every controller parameter that is left out
//! takes its value from [`PfcConfig::paper`]. Unknown keys are refused (a misspelt key would
//! otherwise be silently ignored). Every error names the file and the line.

use crate::error::{read_input, Error, Result};
use pfc_core::params::{self, InFile, ParamType, ParamValue, Parameter, PARAMETERS};
use pfc_core::{ConfigError, ObserverKind, PfcConfig, PfcController, MAX_ORDER};
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// 1-based line of byte offset `at` in `text`.
pub fn line_of(text: &str, at: usize) -> usize {
    text.as_bytes()[..at.min(text.len())]
        .iter()
        .filter(|&&c| c == b'\n')
        .count()
        + 1
}

/// Lines of the keys, for mapping a configuration error to the line that caused it.
struct Lines<'a> {
    text: &'a str,
    spans: Vec<(&'static str, Range<usize>)>,
}

impl Lines<'_> {
    fn of(&self, key: &str) -> Option<usize> {
        self.spans
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, r)| line_of(self.text, r.start))
    }
}

/// The keys of the file a `ConfigError` is about, first choice first.
fn keys_of(error: &ConfigError) -> Vec<&'static str> {
    match error {
        ConfigError::InputLimitsEmpty { .. } => vec!["u_min", "u_max"],
        other => vec![key_of(other)],
    }
}

/// The key of the file a `ConfigError` is about (`a[2]` is in `a`).
fn key_of(error: &ConfigError) -> &'static str {
    let by_name = |parameter: &str| params::find(parameter).map_or("a", |(p, _)| p.toml_key);
    match error {
        ConfigError::NotFinite { parameter, .. }
        | ConfigError::OutOfRange { parameter, .. }
        | ConfigError::WrongType { parameter, .. } => by_name(parameter),
        ConfigError::InputLimitsEmpty { .. } => "u_min",
        ConfigError::OrderTooHigh { .. } | ConfigError::EmptyModel | ConfigError::Unobservable => {
            "a"
        }
        ConfigError::ZeroPredictionGain { .. } | ConfigError::NoAdmissibleHorizon => {
            "coincidence_horizon"
        }
        ConfigError::IllConditionedPlacement => "observer_pole",
    }
}

/// The value of one entry of parameter `p` given in the file, typed as the table says.
fn value_of(p: &Parameter, v: &toml::Value) -> std::result::Result<ParamValue, String> {
    let key = p.toml_key;
    match (p.ty, v) {
        (ParamType::Real, toml::Value::Float(x)) => Ok(ParamValue::Real(*x)),
        (ParamType::Real, toml::Value::Integer(n)) => Ok(ParamValue::Real(*n as f64)),
        (ParamType::Real, _) => Err(format!("{key} must be a number")),
        (ParamType::Integer, toml::Value::Integer(n)) => {
            // Out of i32: out of every integer range of the table too.
            let clamped = (*n).clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
            if i64::from(clamped) == *n {
                Ok(ParamValue::Integer(clamped))
            } else {
                Err(ConfigError::OutOfRange {
                    parameter: p.fmu_names[0],
                    value: *n as f64,
                    allowed: p.range.allowed,
                }
                .to_string())
            }
        }
        (ParamType::Integer, _) => Err(format!("{key} must be an integer")),
        (ParamType::Enumeration, toml::Value::String(s)) => p
            .items
            .iter()
            .find(|item| item.toml_name == s)
            .map(|item| ParamValue::Integer(item.code))
            .ok_or_else(|| {
                let names: Vec<String> = p
                    .items
                    .iter()
                    .map(|i| format!("\"{}\"", i.toml_name))
                    .collect();
                format!(
                    "{key} = \"{s}\" is not a valid {key}: allowed are {}",
                    names.join(" and ")
                )
            }),
        (ParamType::Enumeration, _) => Err(format!("{key} must be a string")),
        (ParamType::Boolean, toml::Value::Boolean(b)) => Ok(ParamValue::Boolean(*b)),
        (ParamType::Boolean, _) => Err(format!("{key} must be true or false")),
    }
}

/// The value of an entry an array in the file leaves out (an unused ARX coefficient).
fn zero(ty: ParamType) -> ParamValue {
    match ty {
        ParamType::Real => ParamValue::Real(0.0),
        ParamType::Integer | ParamType::Enumeration => ParamValue::Integer(0),
        ParamType::Boolean => ParamValue::Boolean(false),
    }
}

/// Parses a parameter file's text; `name` is used in messages. The keys and their types
/// come from `pfc_core::PARAMETERS`; each value is checked on its own as it is read, and the
/// whole configuration by designing the controller, so a file that loads is one the FMU
/// accepts.
pub fn parse_params(text: &str, name: &str) -> Result<PfcConfig> {
    let raw: BTreeMap<Spanned<String>, Spanned<toml::Value>> =
        toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| line_of(text, s.start));
            let message = e.message().trim().to_string();
            match line {
                Some(l) => Error::input(format!("{name}, line {l}: {message}")),
                None => Error::input(format!("{name}: {message}")),
            }
        })?;
    let at = |r: &Range<usize>| line_of(text, r.start);
    for key in raw.keys() {
        if params::find_toml_key(key.get_ref()).is_none() {
            let known: Vec<&str> = PARAMETERS.iter().map(|p| p.toml_key).collect();
            return Err(Error::input(format!(
                "{name}, line {}: unknown key `{}`: allowed are {}",
                at(&key.span()),
                key.get_ref(),
                known.join(", ")
            )));
        }
    }
    let given = |key: &str| raw.iter().find(|(k, _)| k.get_ref() == key).map(|(_, v)| v);
    if let Some(p) = PARAMETERS
        .iter()
        .find(|p| p.in_file == InFile::Required && given(p.toml_key).is_none())
    {
        return Err(Error::input(format!(
            "{name}: missing field `{}`",
            p.toml_key
        )));
    }
    let mut spans: Vec<(&'static str, Range<usize>)> = Vec::new();
    let mut config = PfcConfig::paper();
    for p in &PARAMETERS {
        let Some(v) = given(p.toml_key) else {
            continue;
        };
        let line = at(&v.span());
        let fail = |m: String| Error::input(format!("{name}, line {line}: {m}"));
        spans.push((p.toml_key, v.span()));
        let entries: Vec<&toml::Value> = match (p.len(), v.get_ref()) {
            (1, value) => vec![value],
            (_, toml::Value::Array(values)) => values.iter().collect(),
            _ => return Err(fail(format!("{} must be an array", p.toml_key))),
        };
        if entries.len() > p.len() {
            return Err(fail(format!(
                "{} has {} coefficients: at most {} are supported",
                p.toml_key,
                entries.len(),
                p.len()
            )));
        }
        // An array given in the file replaces the default entirely; missing entries are 0.
        for i in 0..p.len() {
            let value = match entries.get(i) {
                Some(e) => value_of(p, e).map_err(&fail)?,
                None => zero(p.ty),
            };
            p.set(&mut config, i, value)
                .map_err(|e| fail(e.to_string()))?;
        }
    }
    let lines = Lines { text, spans };
    check_config(&config).map_err(|e| match keys_of(&e).iter().find_map(|k| lines.of(k)) {
        Some(l) => Error::input(format!("{name}, line {l}: {e}")),
        None => Error::input(format!("{name}: {e} (default value)")),
    })?;
    Ok(config)
}

/// Checks a configuration by designing its controller.
pub fn check_config(config: &PfcConfig) -> std::result::Result<(), ConfigError> {
    PfcController::new(config).map(|_| ())
}

/// Reads and checks a parameter file.
pub fn load_params(path: &Path) -> Result<PfcConfig> {
    let text = read_input(path, "parameter file")?;
    parse_params(&text, &path.display().to_string())
}

/// The model order of a configuration (highest non-zero coefficient), at least 1.
pub fn model_order(config: &PfcConfig) -> usize {
    (0..MAX_ORDER)
        .rev()
        .find(|&i| config.a[i] != 0.0 || config.b[i] != 0.0)
        .map_or(1, |i| i + 1)
}

/// The file's name for an observer.
pub fn observer_name(kind: ObserverKind) -> &'static str {
    let (observer, _) = params::find("observer").expect("the table has the observer");
    observer
        .items
        .iter()
        .find(|item| item.code == kind.code())
        .map_or("?", |item| item.toml_name)
}

/// The TOML text of a parameter's value in `config` (an array: its first `n` entries).
fn toml_value(p: &Parameter, config: &PfcConfig, n: usize) -> String {
    let text = |v: ParamValue| match v {
        ParamValue::Integer(code) if p.ty == ParamType::Enumeration => {
            p.items.iter().find(|item| item.code == code).map_or_else(
                || code.to_string(),
                |item| format!("\"{}\"", item.toml_name),
            )
        }
        ParamValue::Real(x) => format!("{x:?}"),
        ParamValue::Integer(k) => k.to_string(),
        ParamValue::Boolean(b) => b.to_string(),
    };
    if p.len() > 1 {
        let entries: Vec<String> = (0..n.min(p.len()))
            .map(|i| text(p.get(config, i)))
            .collect();
        format!("[{}]", entries.join(", "))
    } else {
        text(p.get(config, 0))
    }
}

/// One `key = value # comment` line of a parameter.
fn toml_line(p: &Parameter, config: &PfcConfig, n: usize) -> String {
    let items: Vec<String> = p
        .items
        .iter()
        .map(|item| format!("\"{}\"", item.toml_name))
        .collect();
    let comment = if p.toml_comment.is_empty() {
        items.join(" or ")
    } else {
        p.toml_comment.to_string()
    };
    let value = toml_value(p, config, n);
    if comment.is_empty() {
        format!("{} = {value}\n", p.toml_key)
    } else {
        format!("{} = {value} # {comment}\n", p.toml_key)
    }
}

/// The TOML text of a configuration, with `header` lines as comments on top: the model (the
/// required keys), then the controller, each key of `pfc_core::PARAMETERS` once. Every real
/// is written with Rust's shortest round-trip representation, so reading the file back gives
/// the same bits.
pub fn to_toml(config: &PfcConfig, header: &[String]) -> String {
    let n = model_order(config);
    let mut s = String::new();
    s.push_str("# PneumaticPFC controller parameters (read by pfc tune, pfc simulate, pfc fmu)\n");
    for h in header {
        s.push_str(&format!("# {h}\n"));
    }
    s.push_str(
        "\n# Model A(q^-1) y = B(q^-1) u: A = 1 + a1 q^-1 + ..., B = b1 q^-1 + ...,\n\
         # b[i] multiplies u(k-i); y in mm, u in valve-command units.\n",
    );
    for p in PARAMETERS.iter().filter(|p| p.in_file == InFile::Required) {
        s.push_str(&toml_line(p, config, n));
    }
    s.push_str("\n# Controller\n");
    for p in PARAMETERS.iter().filter(|p| p.in_file == InFile::Optional) {
        s.push_str(&toml_line(p, config, n));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_parameters_read_back_bit_for_bit() {
        let mut c = PfcConfig::paper();
        c.alpha = 0.1 + 0.2; // 0.30000000000000004
        c.observer_pole = 1e-7;
        c.offset_free = true;
        c.observer = ObserverKind::FullOrder;
        let back = parse_params(&to_toml(&c, &["test".into()]), "t").unwrap();
        assert_eq!(back, c);
    }

    #[test]
    fn errors_name_the_line_of_the_key() {
        let text = "sample_period = 0.01\na = [-0.5]\nb = [1.0]\n\nalpha = 1.5\n";
        let e = parse_params(text, "p.toml").unwrap_err();
        assert!(
            e.message().starts_with("p.toml, line 5: parameter alpha"),
            "{e}"
        );
    }
}
