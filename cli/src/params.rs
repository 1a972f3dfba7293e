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
use pfc_core::{ConfigError, ObserverKind, PfcConfig, PfcController, MAX_ORDER};
use serde::Deserialize;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawParams {
    sample_period: Spanned<f64>,
    a: Spanned<Vec<f64>>,
    b: Spanned<Vec<f64>>,
    alpha: Option<Spanned<f64>>,
    coincidence_horizon: Option<Spanned<i64>>,
    observer: Option<Spanned<String>>,
    observer_pole: Option<Spanned<f64>>,
    u_min: Option<Spanned<f64>>,
    u_max: Option<Spanned<f64>>,
    offset_free: Option<Spanned<bool>>,
}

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

/// The name of a `ConfigError`'s parameter as a key of the file (`a[2]` is in `a`).
fn key_of(error: &ConfigError) -> &'static str {
    match error {
        ConfigError::NotFinite { parameter, .. } | ConfigError::OutOfRange { parameter, .. } => {
            if parameter.starts_with("a[") {
                "a"
            } else if parameter.starts_with("b[") {
                "b"
            } else {
                parameter
            }
        }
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

/// Parses a parameter file's text; `name` is used in messages. The configuration is checked
/// by designing the controller, so a file that loads is one the FMU accepts.
pub fn parse_params(text: &str, name: &str) -> Result<PfcConfig> {
    let raw: RawParams = toml::from_str(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        let message = e.message().trim().to_string();
        match line {
            Some(l) => Error::input(format!("{name}, line {l}: {message}")),
            None => Error::input(format!("{name}: {message}")),
        }
    })?;
    let mut spans: Vec<(&'static str, Range<usize>)> = vec![
        ("sample_period", raw.sample_period.span()),
        ("a", raw.a.span()),
        ("b", raw.b.span()),
    ];
    let mut config = PfcConfig::paper();
    config.a = [0.0; MAX_ORDER];
    config.b = [0.0; MAX_ORDER];
    let at = |r: &Range<usize>| line_of(text, r.start);
    for (key, v, dst) in [("a", &raw.a, &mut config.a), ("b", &raw.b, &mut config.b)] {
        if v.get_ref().len() > MAX_ORDER {
            return Err(Error::input(format!(
                "{name}, line {}: {key} has {} coefficients: at most {MAX_ORDER} are supported",
                at(&v.span()),
                v.get_ref().len()
            )));
        }
        dst[..v.get_ref().len()].copy_from_slice(v.get_ref());
    }
    config.sample_period = *raw.sample_period.get_ref();
    if let Some(v) = &raw.alpha {
        spans.push(("alpha", v.span()));
        config.alpha = *v.get_ref();
    }
    if let Some(v) = &raw.coincidence_horizon {
        spans.push(("coincidence_horizon", v.span()));
        let n1 = *v.get_ref();
        if !(0..=1000).contains(&n1) {
            return Err(Error::input(format!(
                "{name}, line {}: coincidence_horizon = {n1} is out of range: allowed is \
                 0 (automatic) to 1000 samples",
                at(&v.span())
            )));
        }
        config.coincidence_horizon = n1 as usize;
    }
    if let Some(v) = &raw.observer {
        spans.push(("observer", v.span()));
        config.observer = match v.get_ref().as_str() {
            "full" => ObserverKind::FullOrder,
            "reduced" => ObserverKind::ReducedOrder,
            other => {
                return Err(Error::input(format!(
                    "{name}, line {}: observer = {other:?} is not an observer: allowed are \
                     \"full\" and \"reduced\"",
                    at(&v.span())
                )))
            }
        };
    }
    if let Some(v) = &raw.observer_pole {
        spans.push(("observer_pole", v.span()));
        config.observer_pole = *v.get_ref();
    }
    if let Some(v) = &raw.u_min {
        spans.push(("u_min", v.span()));
        config.u_min = *v.get_ref();
    }
    if let Some(v) = &raw.u_max {
        spans.push(("u_max", v.span()));
        config.u_max = *v.get_ref();
    }
    if let Some(v) = &raw.offset_free {
        spans.push(("offset_free", v.span()));
        config.offset_free = *v.get_ref();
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
    match kind {
        ObserverKind::FullOrder => "full",
        ObserverKind::ReducedOrder => "reduced",
    }
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The TOML text of a configuration, with `header` lines as comments on top. Every real is
/// written with Rust's shortest round-trip representation, so reading the file back gives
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
    s.push_str(&format!("sample_period = {:?} # s\n", config.sample_period));
    s.push_str(&format!("a = [{}]\n", list(&config.a[..n])));
    s.push_str(&format!("b = [{}]\n", list(&config.b[..n])));
    s.push_str("\n# Controller\n");
    s.push_str(&format!(
        "alpha = {:?} # reference-trajectory pole, 0 < alpha <= 1\n",
        config.alpha
    ));
    s.push_str(&format!(
        "coincidence_horizon = {} # n1 in samples, 0 = automatic\n",
        config.coincidence_horizon
    ));
    s.push_str(&format!(
        "observer = \"{}\" # \"full\" or \"reduced\"\n",
        observer_name(config.observer)
    ));
    s.push_str(&format!(
        "observer_pole = {:?} # every observer pole, 0 <= p < 1\n",
        config.observer_pole
    ));
    s.push_str(&format!(
        "u_min = {:?} # input limits: set your valve's command range\n",
        config.u_min
    ));
    s.push_str(&format!("u_max = {:?}\n", config.u_max));
    s.push_str(&format!(
        "offset_free = {} # estimate and cancel a constant input disturbance\n",
        config.offset_free
    ));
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
