//! Start values given by name (`name = value` lines, `#` comments), as an FMU carries them
//! in `resources/start_values.txt`.

use super::Instance;
use crate::variables::{Causality, Kind};
use crate::{Model, Value, VariableTable};

impl<M: Model> Instance<M> {
    /// Applies start values given by name (`name = value` lines), before initialisation.
    /// Every name must be a parameter of the model; on error nothing is changed and the
    /// message names the line.
    pub fn apply_start_values(&mut self, text: &str) -> Result<(), String> {
        let mut model = self.sim.model.clone();
        for (number, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let at = |msg: String| format!("start values, line {}: {msg}", number + 1);
            let (name, value) = line
                .split_once('=')
                .ok_or_else(|| at(format!("expected `name = value`, found \"{line}\"")))?;
            let (name, value) = (name.trim(), value.trim());
            let info = M::Table::all()
                .iter()
                .find(|v| v.name == name)
                .ok_or_else(|| at(format!("unknown variable \"{name}\"")))?;
            if info.causality != Causality::Parameter {
                return Err(at(format!("{name} is not a parameter")));
            }
            let parsed = match info.kind {
                Kind::Real => value.parse().ok().map(Value::Real),
                Kind::Integer | Kind::Enumeration => value.parse().ok().map(Value::Integer),
                Kind::Boolean => match value {
                    "true" | "1" => Some(Value::Boolean(true)),
                    "false" | "0" => Some(Value::Boolean(false)),
                    _ => None,
                },
            }
            .ok_or_else(|| {
                at(format!(
                    "\"{value}\" is not a valid {} for {name}",
                    info.kind.name()
                ))
            })?;
            if let Value::Real(v) = parsed {
                if !v.is_finite() {
                    return Err(at(format!("{name} = {v} must be finite")));
                }
            }
            model.check(info.variable, parsed).map_err(&at)?;
            model.set(info.variable, parsed);
        }
        self.start = model.clone();
        self.sim.model = model;
        self.forget_step_cache();
        Ok(())
    }
}
