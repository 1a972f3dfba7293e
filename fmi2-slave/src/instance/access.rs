//! Variable access: fmi2Get*/fmi2Set* with FMI's causality and variability rules, finite
//! reals, the model's own checks, and all-or-nothing writes.

use super::Instance;
use crate::state::{Call, FmiState};
use crate::variables::{Causality, Kind, Variability, VariableInfo};
use crate::{Model, Status, Value, Var, VariableTable};

impl<M: Model> Instance<M> {
    /// Checks that `value` may be written to `info` now, without writing it.
    #[inline(always)]
    fn check_set(&self, info: &VariableInfo<Var<M>>, value: Value) -> Result<(), String> {
        let phase = self.sim.phase;
        let settable = match (info.causality, info.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => phase != FmiState::StepComplete,
            _ => false,
        };
        if !settable {
            return Err(match info.causality {
                Causality::Parameter => format!(
                    "{} is a fixed parameter and cannot be set after initialization",
                    info.name
                ),
                _ => format!("{} ({}) cannot be set", info.name, info.causality.name()),
            });
        }
        if let Value::Real(v) = value {
            if !v.is_finite() {
                return Err(format!(
                    "{} = {v} refused: the value must be finite",
                    info.name
                ));
            }
        }
        self.sim
            .model
            .check(info.variable, value)
            .map_err(|e| format!("{} = {}", info.name, e))
    }

    /// Looks up `vr` and checks its type against the accessor `accepts`.
    #[inline]
    fn variable(
        &self,
        vr: u32,
        accepts: impl Fn(Kind) -> bool,
    ) -> Result<&'static VariableInfo<Var<M>>, String> {
        let info = M::Table::lookup(vr).ok_or_else(|| unknown(vr))?;
        if accepts(info.kind) {
            Ok(info)
        } else {
            Err(wrong_type(info))
        }
    }

    /// fmi2GetString and fmi2SetString: codegen refuses a model with String variables, so
    /// the first value reference, if any, is refused as unknown or of another type.
    pub fn refuse_strings(&self, call: Call, vrs: &[u32]) -> Status {
        if let Err(s) = self.check_call(call) {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(&vr) => {
                let msg = M::Table::lookup(vr).map_or_else(|| unknown(vr), wrong_type);
                self.refuse(call, format_args!("{msg}"))
            }
        }
    }

    /// fmi2Get{Real,Integer,Boolean,String}: fills `out` (same length as `vrs`) through
    /// `convert`.
    #[inline]
    pub fn get<T>(
        &self,
        call: Call,
        vrs: &[u32],
        out: &mut [T],
        accepts: impl Fn(Kind) -> bool + Copy,
        convert: impl Fn(Value) -> Option<T>,
    ) -> Status {
        if let Err(s) = self.check_call(call) {
            return s;
        }
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let result = self
                .variable(vr, accepts)
                .and_then(|info| self.sim.model.get(info.variable))
                .and_then(|v| {
                    convert(v).ok_or_else(|| format!("value reference {vr} has another type"))
                });
            match result {
                Ok(v) => *slot = v,
                Err(msg) => return self.refuse(call, format_args!("{msg}")),
            }
        }
        Status::Ok
    }

    /// fmi2Set{Real,Integer,Boolean,String}: all values are checked first; if any is
    /// refused, nothing is written. Tunable parameters set while stepping are applied to a
    /// copy of the model, which replaces it only if [`Model::retune`] accepts them.
    #[inline]
    pub fn set<T: Copy>(
        &mut self,
        call: Call,
        vrs: &[u32],
        values: &[T],
        accepts: impl Fn(Kind) -> bool + Copy,
        wrap: impl Fn(T) -> Value + Copy,
    ) -> Status {
        if let Err(s) = self.check_call(call) {
            return s;
        }
        let mut retune = false;
        for (&vr, &v) in vrs.iter().zip(values) {
            let result = self
                .variable(vr, accepts)
                .and_then(|info| self.check_set(info, wrap(v)).map(|()| info));
            match result {
                Ok(info) => retune |= info.causality == Causality::Parameter,
                Err(msg) => return self.refuse(call, format_args!("{msg}")),
            }
        }
        if retune && self.sim.phase == FmiState::StepComplete {
            let mut model = self.sim.model.clone();
            store(&mut model, vrs, values, wrap);
            if let Err(e) = model.retune() {
                return self.refuse(call, format_args!("{e}; nothing was changed"));
            }
            self.sim.model = model;
        } else {
            store(&mut self.sim.model, vrs, values, wrap);
        }
        Status::Ok
    }
}

/// Writes checked values into `model`.
#[inline(always)]
fn store<M: Model, T: Copy>(model: &mut M, vrs: &[u32], values: &[T], wrap: impl Fn(T) -> Value) {
    for (&vr, &v) in vrs.iter().zip(values) {
        if let Some(info) = M::Table::lookup(vr) {
            model.set(info.variable, wrap(v));
        }
    }
}

/// The refusal of a value reference the model does not have.
fn unknown(vr: u32) -> String {
    format!("unknown value reference {vr}")
}

/// The refusal of a variable accessed with a function of another type.
fn wrong_type<V>(info: &VariableInfo<V>) -> String {
    format!(
        "value reference {} ({}) is of type {}, not accessible with this function",
        info.value_reference,
        info.name,
        info.kind.name()
    )
}
