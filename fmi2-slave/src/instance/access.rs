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
        self.read_values(
            vrs,
            out,
            Access::<Var<M>>::kinds(accepts),
            |model, variable| model.get(variable).ok().and_then(convert),
            |vr| self.refuse_get(call, vr, accepts, convert),
        )
    }

    /// fmi2GetReal (or another version's getter of FMI 2 Reals): [`Instance::get`] of
    /// Reals, through the fast path ([`Model::get_real`]) where it applies. Same statuses
    /// and messages.
    ///
    /// With the test-only feature `fault-injection`, this is the trip point
    /// `"Instance::get_reals"` (the test-only module `fault`).
    #[inline]
    pub fn get_reals(&self, call: Call, vrs: &[u32], out: &mut [f64]) -> Status {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("Instance::get_reals");
        match self.try_get_reals(call, vrs, out) {
            Some(status) => status,
            None => self.get_reals_full(call, vrs, out),
        }
    }

    /// The fast path of [`Instance::get_reals`] alone, for the glue of another FMI version
    /// that has a full path of its own: `None`, with nothing done, where `get_reals` would
    /// take its full path (which the caller then takes through its own). Nothing here can
    /// unwind, so the caller's panic boundary costs nothing on the way through.
    ///
    /// With the test-only feature `fault-injection`, this is the trip point
    /// `"Instance::get_reals"`, as `get_reals` is.
    #[inline(always)]
    pub fn fast_get_reals(&self, call: Call, vrs: &[u32], out: &mut [f64]) -> Option<Status> {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("Instance::get_reals");
        self.try_get_reals(call, vrs, out)
    }

    /// [`Instance::fast_get_reals`] of one value reference, `vr`, into `out`: the same
    /// decisions and value without a loop (for a master's usual read of one output).
    ///
    /// With the test-only feature `fault-injection`, this is the trip point
    /// `"Instance::get_reals"`, as `get_reals` is.
    #[inline(always)]
    pub fn fast_get_real(&self, call: Call, vr: u32, out: &mut f64) -> Option<Status> {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("Instance::get_reals");
        self.try_get_real(call, vr, out)
    }

    /// The full path of [`Instance::get_reals`], out of line so that its caller's fast path
    /// carries none of it.
    #[inline(never)]
    fn get_reals_full(&self, call: Call, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get(call, vrs, out, is_real, real_of)
    }

    /// [`Instance::get`] of Reals once the caller has found `call` legal in the current
    /// state (the fmi2GetReal export checks the state before its pointer arguments): logs
    /// the call and reads.
    #[inline(always)]
    pub(crate) fn get_reals_in_legal_state(
        &self,
        call: Call,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Status {
        self.log_call_if_enabled(call);
        self.read_values(
            vrs,
            out,
            Access::<Var<M>>::REAL,
            |model, variable| model.get(variable).ok().and_then(real_of),
            |vr| self.refuse_get(call, vr, is_real, real_of),
        )
    }

    /// The fast path of fmi2GetReal (`call`), for a call that is legal now with `logCalls` off:
    /// every value reference a Real in the direct table whose value [`Model::get_real`]
    /// gives. `None` when any of that does not hold: the call must then take its full path
    /// ([`Instance::get`]), which does everything again (the values written here are the
    /// ones it writes, in the same order), so this path decides nothing on its own.
    #[inline(always)]
    pub(crate) fn try_get_reals(&self, call: Call, vrs: &[u32], out: &mut [f64]) -> Option<Status> {
        if !self.fast_path_open(call) {
            return None;
        }
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            *slot = self.fast_real(vr)?;
        }
        Some(Status::Ok)
    }

    /// [`Instance::try_get_reals`] of one value reference, `vr`, into `out`: the same
    /// decisions and value without a loop (whose setup, hoisted out of it by the compiler,
    /// a call that reads one value would pay for).
    #[inline(always)]
    pub(crate) fn try_get_real(&self, call: Call, vr: u32, out: &mut f64) -> Option<Status> {
        if !self.fast_path_open(call) {
            return None;
        }
        *out = self.fast_real(vr)?;
        Some(Status::Ok)
    }

    /// The value of `vr` for [`Instance::try_get_reals`]: a Real in the direct table
    /// ([`Access::FAST_REAL_READ`], which only a Real has) that [`Model::get_real`] gives;
    /// `None` otherwise.
    #[inline(always)]
    fn fast_real(&self, vr: u32) -> Option<f64> {
        let a = self.access.direct(vr)?;
        if a.flags & Access::<Var<M>>::FAST_REAL_READ == 0 {
            return None;
        }
        self.sim.model.get_real(a.variable)
    }

    /// The fast path of fmi2SetReal (`call`), for a call that is legal now with `logCalls`
    /// off and 1 to [`FAST_SET_MAX`] values: every value reference a Real input in the
    /// direct table (no parameter, so no retuning and no state rule) that the model stores
    /// as it is, in its array [`Model::real_inputs`], every value finite. All of that is
    /// checked first, with nothing stored; only then is every value stored, in the order
    /// given (so of a value reference given twice the last value stays, as on the full
    /// path). At the first value that does not qualify, `None` sends the call, with nothing
    /// changed, to its full path ([`Instance::set`]), which decides and reports everything.
    #[inline(always)]
    pub(crate) fn try_set_reals(
        &mut self,
        call: Call,
        vrs: &[u32],
        values: &[f64],
    ) -> Option<Status> {
        // One test for 1 to FAST_SET_MAX values (none: the full path answers).
        if !self.fast_path_open(call) || vrs.len().wrapping_sub(1) >= FAST_SET_MAX {
            return None;
        }
        let inputs = self.sim.model.real_inputs().len();
        // `real_input` is NO_REAL_INPUT (255, past every array of inputs) for anything but
        // an input stored as it is, so this one test also refuses every other variable.
        let input = |vr: u32| {
            let i = usize::from(self.access.direct(vr)?.real_input);
            (i < inputs).then_some(i)
        };
        // One and two values (a master's usual inputs) without the loops' counting: the
        // same checks, then the same stores in the same order.
        match (vrs, values) {
            (&[a], &[x]) => {
                if !finite_real(x) {
                    return None;
                }
                let i = input(a)?;
                let inputs = self.sim.model.real_inputs();
                inputs[i] = x;
                return Some(Status::Ok);
            }
            (&[a, b], &[x, y]) => {
                if !finite_reals(x, y) {
                    return None;
                }
                let (i, j) = (input(a)?, input(b)?);
                let inputs = self.sim.model.real_inputs();
                inputs[i] = x;
                inputs[j] = y;
                return Some(Status::Ok);
            }
            _ => {}
        }
        let mut elements = [0usize; FAST_SET_MAX];
        for ((&vr, &v), element) in vrs.iter().zip(values).zip(&mut elements) {
            // `real_input` is NO_REAL_INPUT (255, past every array of inputs) for anything
            // but an input stored as it is, so this one test also refuses every other
            // variable.
            let i = usize::from(self.access.direct(vr)?.real_input);
            if i >= inputs || !finite_real(v) {
                return None;
            }
            *element = i;
        }
        let inputs = self.sim.model.real_inputs();
        for k in 0..FAST_SET_MAX {
            let (Some(&i), Some(&v)) = (elements.get(k), values.get(k)) else {
                break;
            };
            if let Some(input) = inputs.get_mut(i) {
                *input = v;
            }
        }
        Some(Status::Ok)
    }

    /// The loop of every getter: each value reference's flags tested against `kinds`, its
    /// value read by `read`; the first one refused is refused by `refuse`.
    #[inline(always)]
    fn read_values<T>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        kinds: u8,
        read: impl Fn(&M, Var<M>) -> Option<T>,
        refuse: impl FnOnce(u32) -> Status,
    ) -> Status {
        let model = &self.sim.model;
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let value = match self.access.get(vr) {
                Some(a) if a.flags & kinds != 0 => read(model, a.variable),
                _ => None,
            };
            match value {
                Some(v) => *slot = v,
                None => return refuse(vr),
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
        self.write_values(
            call,
            vrs,
            values,
            Access::<Var<M>>::kinds(accepts),
            |model, variable, v| {
                let value = wrap(v);
                finite(value) && model.check(variable, value).is_ok()
            },
            |model, variable, v| model.set(variable, wrap(v)),
            |inst, i| inst.refuse_set(call, vrs, values, i, accepts, wrap),
        )
    }

    /// fmi2SetReal (or another version's setter of FMI 2 Reals): [`Instance::set`] of
    /// Reals, through the fast path ([`Model::real_inputs`]) where it applies. Same
    /// statuses, messages and all-or-nothing rule.
    ///
    /// With the test-only feature `fault-injection`, this is the trip point
    /// `"Instance::set_reals"` (the test-only module `fault`).
    #[inline]
    pub fn set_reals(&mut self, call: Call, vrs: &[u32], values: &[f64]) -> Status {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("Instance::set_reals");
        match self.try_set_reals(call, vrs, values) {
            Some(status) => status,
            None => self.set_reals_full(call, vrs, values),
        }
    }

    /// Every value reference that the fast path of [`Instance::set_reals`] (and so
    /// [`Instance::fast_set_reals`]) may store: that path declines, with nothing changed,
    /// every call with any other value reference.
    pub fn fast_real_input_vrs(&self) -> impl Iterator<Item = u32> + '_ {
        self.access.real_input_vrs()
    }

    /// Lets the fast path of fmi2GetReal (and [`Instance::fast_get_real`]) read only the
    /// value references `keep` accepts, declining the others for the full path: for the
    /// glue of another FMI version whose value references name other variables for some
    /// of them, so that its own fast path need not test each value reference. Called once,
    /// when the instance is made; the full paths are not affected.
    pub fn keep_fast_real_reads(&mut self, keep: impl Fn(u32) -> bool) {
        self.access.keep_fast_real_reads(keep);
    }

    /// The fast path of [`Instance::set_reals`] alone, for the glue of another FMI version
    /// that has a full path of its own: `None`, with nothing changed, where `set_reals`
    /// would take its full path (which the caller then takes through its own). Nothing here
    /// can unwind, so the caller's panic boundary costs nothing on the way through.
    ///
    /// With the test-only feature `fault-injection`, this is the trip point
    /// `"Instance::set_reals"`, as `set_reals` is.
    #[inline(always)]
    pub fn fast_set_reals(&mut self, call: Call, vrs: &[u32], values: &[f64]) -> Option<Status> {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("Instance::set_reals");
        self.try_set_reals(call, vrs, values)
    }

    /// The full path of [`Instance::set_reals`], out of line so that its caller's fast path
    /// carries none of it.
    #[inline(never)]
    fn set_reals_full(&mut self, call: Call, vrs: &[u32], values: &[f64]) -> Status {
        self.set(call, vrs, values, is_real, Value::Real)
    }

    /// [`Instance::set`] of Reals once the caller has found `call` legal in the current
    /// state (the fmi2SetReal export checks the state before its pointer arguments): logs
    /// the call, checks and writes.
    #[inline(always)]
    pub(crate) fn set_reals_in_legal_state(
        &mut self,
        call: Call,
        vrs: &[u32],
        values: &[f64],
    ) -> Status {
        self.log_call_if_enabled(call);
        self.write_values(
            call,
            vrs,
            values,
            Access::<Var<M>>::REAL,
            |model, variable, v: f64| {
                v.is_finite() && model.check(variable, Value::Real(v)).is_ok()
            },
            |model, variable, v| model.set(variable, Value::Real(v)),
            |inst, i| inst.refuse_set(call, vrs, values, i, is_real, Value::Real),
        )
    }

    /// The body of every setter once the call is legal: each value's flags tested against
    /// `kinds` and settability now, then `accepts`; the first one refused is refused by
    /// `refuse` (with its index) and nothing is written. Otherwise every value is stored by
    /// `store`, into a copy of the model that must pass [`Model::retune`] if a parameter
    /// is set while stepping.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn write_values<T: Copy>(
        &mut self,
        call: Call,
        vrs: &[u32],
        values: &[T],
        kinds: u8,
        accepts: impl Fn(&M, Var<M>, T) -> bool,
        store: impl Fn(&mut M, Var<M>, T) + Copy,
        refuse: impl FnOnce(&Self, usize) -> Status,
    ) -> Status {
        let stepping = self.sim.phase == FmiState::StepComplete;
        let settable = if stepping {
            Access::<Var<M>>::SETTABLE
        } else {
            Access::<Var<M>>::SETTABLE | Access::<Var<M>>::SETTABLE_BEFORE_STEPPING
        };
        let mut parameters = 0;
        let model = &self.sim.model;
        let refused = vrs
            .iter()
            .zip(values)
            .position(|(&vr, &v)| match self.access.get(vr) {
                Some(a) if a.flags & kinds != 0 && a.flags & settable != 0 => {
                    parameters |= a.flags;
                    !accepts(model, a.variable, v)
                }
                _ => true,
            });
        if let Some(i) = refused {
            return refuse(self, i);
        }
        if stepping && parameters & Access::<Var<M>>::PARAMETER != 0 {
            return self.retune_with(call, vrs, values, store);
        }
        store_all(&mut self.sim.model, &self.access, vrs, values, store);
        if parameters & Access::<Var<M>>::PARAMETER != 0 {
            self.forget_step_cache();
        }
        Status::Ok
    }

    /// The checked values of a set while stepping that includes a parameter: stored into
    /// a copy of the model, which replaces it only if [`Model::retune`] accepts them.
    #[cold]
    #[inline(never)]
    fn retune_with<T: Copy>(
        &mut self,
        call: Call,
        vrs: &[u32],
        values: &[T],
        store: impl Fn(&mut M, Var<M>, T),
    ) -> Status {
        let mut model = self.sim.model.clone();
        store_all(&mut model, &self.access, vrs, values, store);
        if let Err(e) = model.retune() {
            return self.refuse(call, format_args!("{e}; nothing was changed"));
        }
        self.sim.model = model;
        self.forget_step_cache();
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

/// Writes checked values into `model` through `store`.
#[inline(always)]
fn store_all<M: Model, T: Copy>(
    model: &mut M,
    access: &AccessTable<Var<M>>,
    vrs: &[u32],
    values: &[T],
    store: impl Fn(&mut M, Var<M>, T),
) {
    for (&vr, &v) in vrs.iter().zip(values) {
        if let Some(a) = access.get(vr) {
            store(model, a.variable, v);
        }
    }
}

/// The most values the fast path of fmi2SetReal takes in one call (a master that sets
/// more at once takes the full path).
const FAST_SET_MAX: usize = 4;

/// Whether `v` is finite, as [`f64::is_finite`], with floating-point instructions only (no
/// integer constants to keep in registers on a fast path).
#[inline(always)]
fn finite_real(v: f64) -> bool {
    v.abs() <= f64::MAX
}

/// Whether `x` and `y` are both finite, in one test: `v - v` is 0 for a finite `v` and NaN
/// for an infinite one or a NaN, and a NaN stays NaN through the sum (no constant needed).
#[inline(always)]
#[allow(clippy::eq_op, reason = "v - v is NaN exactly when v is not finite")]
fn finite_reals(x: f64, y: f64) -> bool {
    !((x - x) + (y - y)).is_nan()
}

/// The kinds fmi2GetReal and fmi2SetReal accept (for their refusals' messages).
fn is_real(kind: Kind) -> bool {
    kind == Kind::Real
}

/// A Real value (for fmi2GetReal's refusal messages).
fn real_of(value: Value) -> Option<f64> {
    match value {
        Value::Real(v) => Some(v),
        _ => None,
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

#[cfg(test)]
mod tests {
    use super::super::SPECIAL_F64S;
    use super::{finite_real, finite_reals};

    /// Both tests decide as [`f64::is_finite`] on every special value and pair of them.
    #[test]
    fn finiteness_tests_are_is_finite() {
        let specials = SPECIAL_F64S;
        for x in specials {
            assert_eq!(finite_real(x), x.is_finite(), "{x:e}");
            for y in specials {
                assert_eq!(
                    finite_reals(x, y),
                    x.is_finite() && y.is_finite(),
                    "{x:e}, {y:e}"
                );
            }
        }
    }
}
