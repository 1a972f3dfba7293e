//! Getting and setting variables: scalars and arrays (`nValues`), Float64, Int32,
//! enumerations as Int64, Boolean.

use super::*;

/// Looks up every value reference of `vrs` for an access of type `ty` by `function`, puts
/// the FMI 2 value references of their elements in `h.vrs` (none for `time`) and returns
/// whether `time` is among them; refuses an unknown reference, another type, a count of values other than
/// `n_values`, and any variable in the configuration modes (only structural parameters
/// are accessible there, and the FMU has none).
fn expand<M: Fmi3Model>(
    h: &mut Handle<M>,
    function: &str,
    vrs: &[u32],
    ty: Type,
    n_values: usize,
) -> Result<bool, Status> {
    if h.state().is_configuring() && !vrs.is_empty() {
        return Err(h.refuse(
            function,
            format_args!(
                "only structural parameters are accessible in {}, and this FMU has none",
                h.state().name()
            ),
        ));
    }
    let mut list = std::mem::take(&mut h.vrs);
    list.clear();
    // `time` has no FMI 2 element: its values are placed separately (see `fmi3GetFloat64`).
    let mut times = 0;
    for &vr in vrs {
        let Some(v) = <M::Fmi3Table as Fmi3Table>::lookup(vr) else {
            h.vrs = list;
            return Err(h.refuse(function, format_args!("unknown value reference {vr}")));
        };
        if v.ty != ty {
            h.vrs = list;
            return Err(wrong_type(h, function, v));
        }
        if v.causality == Causality::Independent {
            times += 1;
        }
        // A scalar is one push (a slice copy of run-time length is a memcpy call).
        match v.elements {
            [one] => list.push(*one),
            many => list.extend_from_slice(many),
        }
    }
    let count = list.len() + times;
    h.vrs = list;
    if count != n_values {
        return Err(h.refuse(
            function,
            format_args!(
                "nValues = {n_values}, but the {} value references have {count} values",
                vrs.len()
            ),
        ));
    }
    Ok(times > 0)
}

/// The refusal of a variable accessed with a function of another type.
pub(super) fn wrong_type<M: Fmi3Model>(h: &mut Handle<M>, function: &str, v: &Variable) -> Status {
    h.refuse(
        function,
        format_args!(
            "value reference {} ({}) is of type {}, not accessible with this function",
            v.value_reference,
            v.name,
            v.ty.name()
        ),
    )
}

/// The trip points of the direct calls of the FMI 2 instance's accessors (see
/// [`Handle::instance_for`]).
const GET: &str = "Instance::get";
const SET: &str = "Instance::set";

/// Whether an access of type `ty` to `vrs` with `n_values` values goes to the FMI 2
/// instance as it is: scalars only (one value each, their FMI 2 value references their own,
/// see [`Fmi3Table::is_direct`]), and not in a configuration mode. Every other access,
/// refusals included, is translated by [`expand`].
#[inline(always)]
fn direct<M: Fmi3Model>(h: &Handle<M>, vrs: &[u32], ty: Type, n_values: usize) -> bool {
    !h.state().is_configuring()
        && vrs.len() == n_values
        && vrs
            .iter()
            .all(|&vr| <M::Fmi3Table as Fmi3Table>::is_direct(vr, ty))
}

/// The fast path of an access that [`direct`] passes to the FMI 2 instance as it is, outside
/// the configuration modes (which [`handle::try_with_handle`] leaves to the full path):
/// `access` of the value references and values (made by `arrays`, [`boundary::slices`] or
/// [`boundary::slices_mut`]). `None`, with nothing done, when it is not such an access, and
/// when either array is NULL or misaligned whatever `nValues` (the full path then decides
/// everything: NULL is fine for no values), and when `access`, the FMI 2 instance's own fast
/// path, declines with nothing done (the full path then hands the call to its full
/// accessor). The one test of the lengths is `nValues == nvr`, the count of a scalar access.
#[inline(always)]
fn direct_access<'a, M: Fmi3Model, V>(
    ty: Type,
    nvr: usize,
    n_values: usize,
    arrays: impl FnOnce() -> Option<(&'a [u32], V)>,
    access: impl FnOnce(&'a [u32], V) -> Option<Status>,
) -> Option<Status> {
    if n_values != nvr {
        return None;
    }
    let (vrs, values) = arrays()?;
    if !all_direct::<M>(vrs, ty) {
        return None;
    }
    access(vrs, values)
}

/// Whether every value reference of `vrs` is [`Fmi3Table::is_direct`] for type `ty`: one
/// and two value references (a master's usual output and inputs) tested one by one, without
/// the loop's counting, any other number in a loop.
#[inline(always)]
fn all_direct<M: Fmi3Model>(vrs: &[u32], ty: Type) -> bool {
    let direct = |vr: u32| <M::Fmi3Table as Fmi3Table>::is_direct(vr, ty);
    match *vrs {
        [a] => direct(a),
        [a, b] => direct(a) && direct(b),
        _ => vrs.iter().all(|&vr| direct(vr)),
    }
}

/// The FMI 2 accessors' type test and conversions.
fn is_boolean(k: Kind) -> bool {
    k == Kind::Boolean
}

fn integer_of(v: Value) -> Option<i32> {
    match v {
        Value::Integer(x) => Some(x),
        _ => None,
    }
}

fn boolean_of(v: Value) -> Option<i32> {
    match v {
        Value::Boolean(b) => Some(i32::from(b)),
        _ => None,
    }
}

/// `fmi3GetFloat64`: scalars and the elements of arrays, `nValues` in all. An access to
/// scalars only (each value reference its FMI 2 one, `nValues == nvr`) is the FMI 2
/// instance's own fast path ([`fast_get_reals`](Instance::fast_get_reals)) on the fast path
/// of [`handle::try_with_handle`]; everything else, refusals included, takes the full path
/// (the instance's [`get_reals`](Instance::get_reals) for such an access).
#[inline(always)]
pub unsafe fn fmi3GetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    if nvr != 1 {
        // SAFETY: the caller's contract is this function's.
        return unsafe { get_many_float64::<M>(instance, vr, nvr, values, n_values) };
    }
    let fast = handle::try_with_handle_and_slices::<M, _, _>(
        instance,
        vr,
        values,
        1,
        GET_FLOAT64,
        Call::GetValues,
        |h, vrs, out| {
            // Tested apart from `nvr` (one compare each, where both together take five
            // instructions); one value reference with another count takes the full path,
            // as it would from `get_many_float64`'s fast path.
            if n_values != 1 {
                return None;
            }
            get_one_float64(h, vrs, out)
        },
    );
    match fast {
        Some(status) => status,
        // SAFETY: the caller's contract is this function's.
        None => unsafe { get_float64_full::<M>(instance, vr, nvr, values, n_values) },
    }
}

/// fmi3GetFloat64 of any `nvr` and `nValues` but one and one: the fast path's loop, else the
/// full path. Out of line, so that a call that reads one value keeps none of its registers.
/// `extern "C"`, so that the call of it cannot unwind (a panic inside is caught by the
/// panic boundary within): the export's call of it is then a jump, without a stack frame.
#[inline(never)]
unsafe extern "C" fn get_many_float64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    let fast = handle::try_with_handle::<M>(instance, GET_FLOAT64, Call::GetValues, |h| {
        direct_access::<M, _>(
            Type::Float64,
            nvr,
            n_values,
            || boundary::slices_mut(vr, values, nvr),
            |vrs, out| {
                h.instance_for(GET)
                    .fast_get_reals(Fmi2Call::GetReal, vrs, out)
            },
        )
    });
    match fast {
        Some(status) => status,
        // SAFETY: the caller's contract is this function's.
        None => unsafe { get_float64_full::<M>(instance, vr, nvr, values, n_values) },
    }
}

/// The fast path of fmi3GetFloat64 of one value (`nvr == nValues == 1`, a master's usual
/// read of one output): the decisions of [`direct_access`] for that one value reference,
/// without the loop (whose setup a call that reads one value would pay for), and the FMI 2
/// instance's own fast path of one value ([`fast_get_real`](Instance::fast_get_real)).
/// `None`, with nothing done, where `direct_access` gives `None`.
#[inline(always)]
fn get_one_float64<M: Fmi3Model>(
    h: &mut Handle<M>,
    vrs: &[u32],
    out: &mut [f64],
) -> Option<Status> {
    let (&vr, slot) = (vrs.first()?, out.first_mut()?);
    // No test of `Fmi3Table::is_direct`: the FMI 2 fast path declines every value reference
    // that is not a direct Float64 (`into_instance` keeps its reads to those).
    h.instance_for(GET)
        .fast_get_real(Fmi2Call::GetReal, vr, slot)
}

/// The full path of fmi3GetFloat64: every check, translation and refusal.
/// `extern "C"`, so that the call of it cannot unwind (a panic inside is caught by the
/// panic boundary within): the export's call of it is then a jump, without a stack frame.
#[inline(never)]
unsafe extern "C" fn get_float64_full<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    handle::with_handle::<M>(instance, GET_FLOAT64, Some(Call::GetValues), |h| {
        let (Some(vrs), Some(out)) = (
            boundary::slice(vr, nvr),
            boundary::slice_mut(values, n_values),
        ) else {
            return h.refuse(
                GET_FLOAT64,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        if direct(h, vrs, Type::Float64, n_values) {
            return h.instance_for(GET).get_reals(Fmi2Call::GetReal, vrs, out);
        }
        get_float64_translated(h, vrs, out)
    })
}

const GET_FLOAT64: &str = "fmi3GetFloat64";

/// fmi3GetFloat64 of arrays or `time`, and its refusals.
#[inline(never)]
fn get_float64_translated<M: Fmi3Model>(h: &mut Handle<M>, vrs: &[u32], out: &mut [f64]) -> Status {
    let time = match expand(h, GET_FLOAT64, vrs, Type::Float64, out.len()) {
        Ok(time) => time,
        Err(s) => return s,
    };
    if !time {
        let list = std::mem::take(&mut h.vrs);
        let status = h.instance_for(GET).get_reals(Fmi2Call::GetReal, &list, out);
        h.vrs = list;
        return status;
    }
    // With `time` among them, one variable at a time (reading changes nothing).
    let mut at = 0;
    for &vr in vrs {
        let Some(v) = <M::Fmi3Table as Fmi3Table>::lookup(vr) else {
            return Status::Error;
        };
        if v.causality == Causality::Independent {
            out[at] = h.instance().fmu_state().time;
            at += 1;
            continue;
        }
        let n = v.elements.len();
        let s = h
            .instance_for(GET)
            .get_reals(Fmi2Call::GetReal, v.elements, &mut out[at..at + n]);
        if s != Status::Ok {
            return s;
        }
        at += n;
    }
    Status::Ok
}

/// `fmi3SetFloat64`: all values are checked first; if any is refused, nothing is written.
/// An access to scalars only (each value reference its FMI 2 one, `nValues == nvr`) is the
/// FMI 2 instance's own fast path ([`fast_set_reals`](Instance::fast_set_reals)) on the
/// fast path of [`handle::try_with_handle`]; everything else, refusals included, takes the
/// full path (the instance's [`set_reals`](Instance::set_reals) for such an access).
#[inline(always)]
pub unsafe fn fmi3SetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    if nvr.wrapping_sub(1) >= 2 {
        // SAFETY: the caller's contract is this function's.
        return unsafe { set_many_float64::<M>(instance, vr, nvr, values, n_values) };
    }
    if n_values != nvr {
        // Not a scalar access: the full path decides (the fast path would decline it).
        // SAFETY: the caller's contract is this function's.
        return unsafe { set_float64_full::<M>(instance, vr, nvr, values, n_values) };
    }
    // `nvr` for `nValues` (the same number here): so the fast path need not keep `nValues`
    // for its full path, and has a register more for the two-value access.
    // SAFETY: the caller's contract is this function's.
    unsafe { set_few_float64::<M>(instance, vr, nvr, values, nvr) }
}

/// fmi3SetFloat64 of one or two value references (a master's usual inputs): the fast path,
/// else the full path; [`set_many_float64`] for any other number, out of line, so that the
/// usual call keeps none of its registers. Both are the same code, but for the number.
#[inline(always)]
unsafe fn set_few_float64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is this function's.
    unsafe { set_float64::<M>(instance, vr, nvr, values, n_values) }
}

/// fmi3SetFloat64 of no value reference or more than two (see [`set_few_float64`]).
/// `extern "C"`, so that the call of it cannot unwind (a panic inside is caught by the
/// panic boundary within): the export's call of it is then a jump, without a stack frame.
#[inline(never)]
unsafe extern "C" fn set_many_float64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is this function's.
    unsafe { set_float64::<M>(instance, vr, nvr, values, n_values) }
}

/// The body of fmi3SetFloat64 (inlined into [`set_few_float64`] and [`set_many_float64`]):
/// the fast path, else the full path.
#[inline(always)]
unsafe fn set_float64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // The value array as writable for the shared pointer test: only read.
    let fast = handle::try_with_handle_and_slices::<M, _, _>(
        instance,
        vr,
        values.cast_mut(),
        nvr,
        SET_FLOAT64,
        Call::SetValues,
        |h, vrs, input| {
            // The one test of the lengths: the count of a scalar access.
            if n_values != nvr {
                return None;
            }
            // The FMI 2 fast path is open only where every value reference it stores is
            // direct (`Handle::inputs_direct`, see `Handle::set_state`): it declines any
            // other, with nothing changed.
            h.instance_for(SET)
                .fast_set_reals(Fmi2Call::SetReal, vrs, input)
        },
    );
    match fast {
        Some(status) => status,
        // SAFETY: the caller's contract is this function's.
        None => unsafe { set_float64_full::<M>(instance, vr, nvr, values, n_values) },
    }
}

/// The full path of fmi3SetFloat64: every check, translation and refusal.
/// `extern "C"`, so that the call of it cannot unwind (a panic inside is caught by the
/// panic boundary within): the export's call of it is then a jump, without a stack frame.
#[inline(never)]
unsafe extern "C" fn set_float64_full<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    handle::with_handle::<M>(instance, SET_FLOAT64, Some(Call::SetValues), |h| {
        let (Some(vrs), Some(input)) =
            (boundary::slice(vr, nvr), boundary::slice(values, n_values))
        else {
            return h.refuse(
                SET_FLOAT64,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        if direct(h, vrs, Type::Float64, n_values) {
            return h.instance_for(SET).set_reals(Fmi2Call::SetReal, vrs, input);
        }
        set_float64_translated(h, vrs, input)
    })
}

const SET_FLOAT64: &str = "fmi3SetFloat64";

/// fmi3SetFloat64 of arrays, and its refusals (`time` among them, too).
#[inline(never)]
fn set_float64_translated<M: Fmi3Model>(h: &mut Handle<M>, vrs: &[u32], input: &[f64]) -> Status {
    match expand(h, SET_FLOAT64, vrs, Type::Float64, input.len()) {
        Ok(true) => h.refuse(
            SET_FLOAT64,
            format_args!("time (independent) cannot be set"),
        ),
        Ok(false) => {
            let list = std::mem::take(&mut h.vrs);
            let status = h
                .instance_for(SET)
                .set_reals(Fmi2Call::SetReal, &list, input);
            h.vrs = list;
            status
        }
        Err(s) => s,
    }
}

/// The FMI 2 accessor of the integers behind FMI 3 type `ty`: its call (which names it in
/// the instance's messages) and type test.
fn fmi2_ints(ty: Type) -> (Fmi2Call, Fmi2Call, fn(Kind) -> bool) {
    if ty == Type::Boolean {
        (Fmi2Call::GetBoolean, Fmi2Call::SetBoolean, is_boolean)
    } else {
        (Fmi2Call::GetInteger, Fmi2Call::SetInteger, Kind::is_integer)
    }
}

/// The shared body of fmi3GetInt32, fmi3GetInt64 (enumerations) and fmi3GetBoolean: the FMI 2
/// integers (as fmi2GetInteger or fmi2GetBoolean gives them) converted with `convert`; on a
/// refusal nothing is written.
fn get_ints<M: Fmi3Model, T>(
    instance: fmi3Instance,
    function: &'static str,
    ty: Type,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    convert: impl Fn(i32) -> T,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, Some(Call::GetValues), |h| {
        let (Some(vrs), Some(out)) = (
            boundary::slice(vr, nvr),
            boundary::slice_mut(values, n_values),
        ) else {
            return h.refuse(
                function,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        let is_direct = direct(h, vrs, ty, n_values);
        if !is_direct {
            if let Err(s) = expand(h, function, vrs, ty, n_values) {
                return s;
            }
        }
        let list = std::mem::take(&mut h.vrs);
        let mut ints = std::mem::take(&mut h.ints);
        ints.clear();
        ints.resize(n_values, 0);
        let fmi2_vrs = if is_direct { vrs } else { &list };
        let (call, _, accepts) = fmi2_ints(ty);
        let names = if ty == Type::Enumeration {
            fmi3_name_int64
        } else {
            fmi3_name
        };
        let inner = h.instance_for(GET);
        inner.set_call_names(names);
        let status = if ty == Type::Boolean {
            inner.get(call, fmi2_vrs, &mut ints, accepts, boolean_of)
        } else {
            inner.get(call, fmi2_vrs, &mut ints, accepts, integer_of)
        };
        inner.set_call_names(fmi3_name);
        if status == Status::Ok {
            for (slot, &v) in out.iter_mut().zip(&ints) {
                *slot = convert(v);
            }
        }
        h.vrs = list;
        h.ints = ints;
        status
    })
}

/// The shared body of fmi3SetInt32, fmi3SetInt64 (enumerations) and fmi3SetBoolean.
fn set_ints<M: Fmi3Model, T: Copy>(
    instance: fmi3Instance,
    function: &'static str,
    ty: Type,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    convert: impl Fn(T) -> Option<i32>,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, Some(Call::SetValues), |h| {
        let (Some(vrs), Some(input)) =
            (boundary::slice(vr, nvr), boundary::slice(values, n_values))
        else {
            return h.refuse(
                function,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        let is_direct = direct(h, vrs, ty, n_values);
        if !is_direct {
            if let Err(s) = expand(h, function, vrs, ty, n_values) {
                return s;
            }
        }
        let mut ints = std::mem::take(&mut h.ints);
        ints.clear();
        for &v in input {
            match convert(v) {
                Some(i) => ints.push(i),
                None => {
                    h.ints = ints;
                    return h.refuse(
                        function,
                        format_args!(
                            "a value is outside the 32-bit range of every enumeration item"
                        ),
                    );
                }
            }
        }
        let list = std::mem::take(&mut h.vrs);
        let fmi2_vrs = if is_direct { vrs } else { &list };
        let (_, call, accepts) = fmi2_ints(ty);
        let names = if ty == Type::Enumeration {
            fmi3_name_int64
        } else {
            fmi3_name
        };
        let inner = h.instance_for(SET);
        inner.set_call_names(names);
        let status = if ty == Type::Boolean {
            inner.set(call, fmi2_vrs, &ints, accepts, |b| Value::Boolean(b != 0))
        } else {
            inner.set(call, fmi2_vrs, &ints, accepts, Value::Integer)
        };
        inner.set_call_names(fmi3_name);
        h.vrs = list;
        h.ints = ints;
        status
    })
}

/// `fmi3GetInt32`.
pub unsafe fn fmi3GetInt32<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    get_ints::<M, _>(
        instance,
        "fmi3GetInt32",
        Type::Int32,
        vr,
        nvr,
        values,
        n_values,
        |v| v,
    )
}

/// `fmi3SetInt32`.
pub unsafe fn fmi3SetInt32<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    set_ints::<M, _>(
        instance,
        "fmi3SetInt32",
        Type::Int32,
        vr,
        nvr,
        values,
        n_values,
        Some,
    )
}

/// `fmi3GetInt64`: enumerations.
pub unsafe fn fmi3GetInt64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    get_ints::<M, _>(
        instance,
        "fmi3GetInt64",
        Type::Enumeration,
        vr,
        nvr,
        values,
        n_values,
        i64::from,
    )
}

/// `fmi3SetInt64`: enumerations.
pub unsafe fn fmi3SetInt64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    set_ints::<M, _>(
        instance,
        "fmi3SetInt64",
        Type::Enumeration,
        vr,
        nvr,
        values,
        n_values,
        |v| i32::try_from(v).ok(),
    )
}

/// `fmi3GetBoolean`.
pub unsafe fn fmi3GetBoolean<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    get_ints::<M, _>(
        instance,
        "fmi3GetBoolean",
        Type::Boolean,
        vr,
        nvr,
        values,
        n_values,
        |v| v != 0,
    )
}

/// `fmi3SetBoolean`.
pub unsafe fn fmi3SetBoolean<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    set_ints::<M, _>(
        instance,
        "fmi3SetBoolean",
        Type::Boolean,
        vr,
        nvr,
        values,
        n_values,
        |v| Some(i32::from(v)),
    )
}
