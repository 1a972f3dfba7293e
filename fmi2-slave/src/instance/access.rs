//! Variable access: fmi2Get*/fmi2Set* with FMI's causality and variability rules, finite
//! reals, the model's own checks, and all-or-nothing writes.

use super::access_table::{Access, AccessTable};
use super::Instance;
use crate::state::{Call, FmiState};
use crate::variables::{Causality, Kind, Variability, VariableInfo};
use crate::{Model, Status, Value, Var, VariableTable};

impl<M: Model> Instance<M> {
    /// Checks that `value` may be written to `info` now, without writing it (the messages of
    /// [`Instance::refuse_set`]).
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

    /// Looks up `vr` and checks its type against the accessor `accepts` (for the messages of
    /// the refusals).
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
    ///
    /// The hot path tests the precomputed access flags; a value reference refused there is
    /// refused by `Instance::refuse_get`, which finds the message.
    #[inline]
    pub fn get<T>(
        &self,
        call: Call,
        vrs: &[u32],
        out: &mut [T],
        accepts: impl Fn(Kind) -> bool + Copy,
        convert: impl Fn(Value) -> Option<T> + Copy,
    ) -> Status {
        if let Err(s) = self.check_call(call) {
            return s;
        }
        let kinds = Access::<Var<M>>::kinds(accepts);
        let model = &self.sim.model;
        let read = |vr: u32| match self.access.get(vr) {
            Some(a) if a.flags & kinds != 0 => model.get(a.variable).ok().and_then(convert),
            _ => None,
        };
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match read(vr) {
                Some(v) => *slot = v,
                None => return self.refuse_get(call, vr, accepts, convert),
            }
        }
        Status::Ok
    }

    /// The refusal of a get of `vr`, with the message that says why.
    #[cold]
    #[inline(never)]
    fn refuse_get<T>(
        &self,
        call: Call,
        vr: u32,
        accepts: impl Fn(Kind) -> bool,
        convert: impl Fn(Value) -> Option<T>,
    ) -> Status {
        let msg = self
            .variable(vr, accepts)
            .and_then(|info| self.sim.model.get(info.variable))
            .and_then(|v| {
                convert(v).ok_or_else(|| format!("value reference {vr} has another type"))
            })
            .err()
            .unwrap_or_else(|| format!("value reference {vr} cannot be read"));
        self.refuse(call, format_args!("{msg}"))
    }

    /// fmi2Set{Real,Integer,Boolean,String}: all values are checked first; if any is
    /// refused, nothing is written. Tunable parameters set while stepping are applied to a
    /// copy of the model, which replaces it only if [`Model::retune`] accepts them.
    ///
    /// The hot path tests the precomputed access flags, finiteness and the model's own
    /// check; a value refused there is refused by `Instance::refuse_set`, which finds
    /// the message.
    #[inline(always)]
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
        let stepping = self.sim.phase == FmiState::StepComplete;
        let settable = if stepping {
            Access::<Var<M>>::SETTABLE
        } else {
            Access::<Var<M>>::SETTABLE | Access::<Var<M>>::SETTABLE_BEFORE_STEPPING
        };
        let kinds = Access::<Var<M>>::kinds(accepts);
        let mut parameters = 0;
        let model = &self.sim.model;
        let refused = vrs.iter().zip(values).position(|(&vr, &v)| {
            let value = wrap(v);
            match self.access.get(vr) {
                Some(a) if a.flags & kinds != 0 && a.flags & settable != 0 && finite(value) => {
                    parameters |= a.flags;
                    model.check(a.variable, value).is_err()
                }
                _ => true,
            }
        });
        if let Some(i) = refused {
            return self.refuse_set(call, vrs, values, i, accepts, wrap);
        }
        if stepping && parameters & Access::<Var<M>>::PARAMETER != 0 {
            let mut model = self.sim.model.clone();
            store(&mut model, &self.access, vrs, values, wrap);
            if let Err(e) = model.retune() {
                return self.refuse(call, format_args!("{e}; nothing was changed"));
            }
            self.sim.model = model;
        } else {
            store(&mut self.sim.model, &self.access, vrs, values, wrap);
        }
        Status::Ok
    }

    /// The refusal of the set of `values[i]` to `vrs[i]`, with the message that says why.
    #[cold]
    #[inline(never)]
    fn refuse_set<T: Copy>(
        &self,
        call: Call,
        vrs: &[u32],
        values: &[T],
        i: usize,
        accepts: impl Fn(Kind) -> bool,
        wrap: impl Fn(T) -> Value,
    ) -> Status {
        let (Some(&vr), Some(&v)) = (vrs.get(i), values.get(i)) else {
            return Status::Error;
        };
        let msg = self
            .variable(vr, accepts)
            .and_then(|info| self.check_set(info, wrap(v)))
            .err()
            .unwrap_or_else(|| format!("value reference {vr} cannot be set"));
        self.refuse(call, format_args!("{msg}"))
    }
}

/// Whether `value` is not a non-finite Real.
#[inline(always)]
fn finite(value: Value) -> bool {
    match value {
        Value::Real(v) => v.is_finite(),
        _ => true,
    }
}

/// Writes checked values into `model`.
#[inline(always)]
fn store<M: Model, T: Copy>(
    model: &mut M,
    access: &AccessTable<Var<M>>,
    vrs: &[u32],
    values: &[T],
    wrap: impl Fn(T) -> Value,
) {
    for (&vr, &v) in vrs.iter().zip(values) {
        if let Some(a) = access.get(vr) {
            model.set(a.variable, wrap(v));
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
