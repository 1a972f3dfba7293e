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
    if matches!(
        h.state,
        Fmi3State::ConfigurationMode | Fmi3State::ReconfigurationMode
    ) && !vrs.is_empty()
    {
        return Err(h.refuse(
            function,
            format_args!(
                "only structural parameters are accessible in {}, and this FMU has none",
                h.state.name()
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

/// `fmi3GetFloat64`: scalars and the elements of arrays, `nValues` in all.
pub unsafe fn fmi3GetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const NAME: &str = "fmi3GetFloat64";
    handle::with_handle::<M>(instance, NAME, Some(Call::GetValues), |h| {
        let (Some(vrs), Some(out)) = (
            boundary::slice(vr, nvr),
            boundary::slice_mut(values, n_values),
        ) else {
            return h.refuse(
                NAME,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        let time = match expand(h, NAME, vrs, Type::Float64, n_values) {
            Ok(time) => time,
            Err(s) => return s,
        };
        if !time {
            // SAFETY: `h.vrs` and `out` have `n_values` elements.
            return st(unsafe {
                e2::fmi2GetReal::<M>(h.inner, h.vrs.as_ptr(), n_values, out.as_mut_ptr())
            });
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
            // SAFETY: `v.elements` and `out[at..]` have `n` elements.
            let s = st(unsafe {
                e2::fmi2GetReal::<M>(h.inner, v.elements.as_ptr(), n, out[at..].as_mut_ptr())
            });
            if s != Status::Ok {
                return s;
            }
            at += n;
        }
        Status::Ok
    })
}

/// `fmi3SetFloat64`: all values are checked first; if any is refused, nothing is written.
pub unsafe fn fmi3SetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const NAME: &str = "fmi3SetFloat64";
    handle::with_handle::<M>(instance, NAME, Some(Call::SetValues), |h| {
        let (Some(vrs), Some(input)) =
            (boundary::slice(vr, nvr), boundary::slice(values, n_values))
        else {
            return h.refuse(
                NAME,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        match expand(h, NAME, vrs, Type::Float64, n_values) {
            Ok(true) => h.refuse(NAME, format_args!("time (independent) cannot be set")),
            // SAFETY: `h.vrs` and `input` have `n_values` elements.
            Ok(false) => st(unsafe {
                e2::fmi2SetReal::<M>(h.inner, h.vrs.as_ptr(), n_values, input.as_ptr())
            }),
            Err(s) => s,
        }
    })
}

/// The shared body of fmi3GetInt32, fmi3GetInt64 (enumerations) and fmi3GetBoolean: the FMI 2
/// integers (`fmi2GetInteger` or `fmi2GetBoolean`) converted with `convert`.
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
        if let Err(s) = expand(h, function, vrs, ty, n_values) {
            return s;
        }
        let mut ints = std::mem::take(&mut h.ints);
        ints.clear();
        ints.resize(n_values, 0);
        if ty == Type::Enumeration {
            h.instance().set_call_names(fmi3_name_int64);
        }
        // SAFETY: `h.vrs` and `ints` have `n_values` elements.
        let status = st(unsafe {
            if ty == Type::Boolean {
                e2::fmi2GetBoolean::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_mut_ptr())
            } else {
                e2::fmi2GetInteger::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_mut_ptr())
            }
        });
        h.instance().set_call_names(fmi3_name);
        if status == Status::Ok {
            for (slot, &v) in out.iter_mut().zip(&ints) {
                *slot = convert(v);
            }
        }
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
        if let Err(s) = expand(h, function, vrs, ty, n_values) {
            return s;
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
        if ty == Type::Enumeration {
            h.instance().set_call_names(fmi3_name_int64);
        }
        // SAFETY: `h.vrs` and `ints` have `n_values` elements.
        let status = st(unsafe {
            if ty == Type::Boolean {
                e2::fmi2SetBoolean::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_ptr())
            } else {
                e2::fmi2SetInteger::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_ptr())
            }
        });
        h.instance().set_call_names(fmi3_name);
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
