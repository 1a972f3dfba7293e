"""Generic FMI Co-Simulation conformance checks, for FMI 2.0 and FMI 3.0 FMUs alike.

Nothing here knows the controller: every test works from modelDescription.xml, so the module
runs unchanged for every FMU in pfc_testing.fmus.conformance_fmus() (the fixture `fmu`,
with `fut` holding the expected values of calculated parameters and `fmu_path` the file):
both FMUs in their FMI 2.0 and FMI 3.0 versions. An FMI 3 FMU is driven through
pfc_testing.fmi.Fmi3Calls, which gives fmpy's FMU3Slave the FMI 2 method names these tests
call (getReal is fmi3GetFloat64 with the arrays' nValues, ...); a refusal must name the FMI 3
function that was called. The FMI 3 specifics (arrays, event mode, the FMI 3 states) are in
test_fmi3.py.

Where FMI 2.0 leaves the behaviour after a refused call open, these tests hold the FMUs of
this repository to their documented contract: a call answered with fmi2Error changed
nothing, and the instance can go on.
"""

from __future__ import annotations

import math
import random

import fmpy
import fmpy.fmi2 as fmi2
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from pfc_testing.fmi import (
    FMICallException,
    Fmi3Calls,
    Slave,
    UNROUTED,
    assert_refused,
    call_status,
    capturing_callbacks,
    first_difference,
    integer_type,
    is_array,
    real_type,
    same_bits,
    start_value,
)

N_STEPS = 40  # steps before an FMU state is taken
M_STEPS = 40  # steps after it


# ---------------------------------------------------------------------------------------
# helpers


def real_inputs(fmu):
    return [v for v in fmu.variables if v.causality == "input" and real_type(v)]


def outputs(fmu):
    return [v for v in fmu.variables if v.causality == "output"]


def stimulus(fmu, k: int, scale: float = 1.0) -> list[float]:
    """Deterministic, non-trivial values of every Real input at step k."""
    return [
        scale * (j + 1) * math.sin(0.05 * (j + 1) * k + j)
        for j, _ in enumerate(real_inputs(fmu))
    ]


def read_outputs(slave: Slave) -> list:
    fmu = slave.fmu
    real = [v.valueReference for v in outputs(fmu) if real_type(v)]
    ints = [v.valueReference for v in outputs(fmu) if integer_type(v)]
    bools = [v.valueReference for v in outputs(fmu) if v.type == "Boolean"]
    values = slave.s.getReal(real) if real else []
    if ints:
        values += [float(x) for x in slave.s.getInteger(ints)]
    if bools:
        values += [float(x) for x in slave.s.getBoolean(bools)]
    return values


def run(slave: Slave, first: int, count: int, scale: float = 1.0) -> list[list]:
    """Steps k = first .. first+count-1 (t = k*h) with the stimulus; outputs after each."""
    fmu = slave.fmu
    h = fmu.step_size
    vrs = [v.valueReference for v in real_inputs(fmu)]
    rows = []
    for k in range(first, first + count):
        if vrs:
            slave.s.setReal(vrs, stimulus(fmu, k, scale))
        slave.s.doStep(k * h, h)
        rows.append(read_outputs(slave))
    return rows


def all_values(slave: Slave) -> list:
    """Every variable of the model description, as floats, in XML order (each element of
    an FMI 3 array)."""
    return [x for v in slave.fmu.variables for x in slave.values(v)]


def assert_same_values(got, want, what):
    d = first_difference(got, want)
    assert d is None, f"{what}: variable #{d[0]}: {d[1]!r} != {d[2]!r}"


def flat(rows):
    return [x for row in rows for x in row]


def assert_same_run(a, b, what):
    d = first_difference(flat(a), flat(b))
    assert d is None, f"{what}: first differing value at flat index {d[0]}: {d[1]!r} != {d[2]!r}"


def assert_varies(rows, what):
    """Guards against vacuous comparisons: the outputs must actually change."""
    assert rows and len({tuple(r) for r in rows}) > 1, f"{what}: outputs never change, the check is vacuous"


def initialized(fmu, **kw) -> Slave:
    s = Slave(fmu, **kw)
    s.init()
    return s


def other_value(v, current):
    """A value different from `current` that a setter accepts (not necessarily one
    that exitInitializationMode would accept): inside the variable's min/max, whose ends
    are avoided because a description may make them exclusive. For an FMI 3 array: each
    element's."""
    if is_array(v):
        return [_other_scalar(v, x) for x in current]
    return _other_scalar(v, current)


def _other_scalar(v, current):
    lo = float(v.min) if getattr(v, "min", None) is not None else -math.inf
    hi = float(v.max) if getattr(v, "max", None) is not None else math.inf
    if real_type(v):
        new = current * 1.25 + 0.5 if current != 0 else 0.375
        if not lo < new < hi:
            new = (current + hi) / 2 if current < hi else (current + lo) / 2
        return new
    if v.type == "Enumeration":
        items = [int(i.value) for i in v.declaredType.items]
        others = [i for i in items if i != current]
        assert others, f"{v.name}: enumeration with a single item"
        return others[0]
    if v.type in ("Integer", "Int32"):
        return current + 1 if current + 1 <= hi else current - 1
    if v.type == "Boolean":
        return not current
    return str(current) + "x"


def refused_instantiation(fmu, name="refused", guid=None):
    """Instantiates `fmu` with instance name `name` and `guid` (the instantiationToken for
    FMI 3), which must be refused: returns the log and the instantiation function's name."""
    if str(fmu.md.fmiVersion).startswith("3"):
        log = []
        with pytest.raises(FMICallException):
            Fmi3Calls(fmu, name, fmu.md.guid if guid is None else guid, False, log)
        return log, "fmi3InstantiateCoSimulation"
    callbacks, log = capturing_callbacks()
    slave = fmi2.FMU2Slave(guid=fmu.md.guid if guid is None else guid,
                           modelIdentifier=fmu.md.coSimulation.modelIdentifier,
                           unzipDirectory=fmu.unzipdir, instanceName=name)
    try:
        with pytest.raises(Exception, match="instantiate"):
            slave.instantiate(callbacks=callbacks)
        assert slave.component is None
    finally:
        if slave.component:
            slave.fmi2FreeInstance(slave.component)
        slave.freeLibrary()
    return log, "fmi2Instantiate"


def unused_value_reference(fmu) -> int:
    used = {v.valueReference for v in fmu.variables}
    vr = 9999
    while vr in used:
        vr += 1
    return vr


# ---------------------------------------------------------------------------------------
# 1, 2: validation and a default simulation


def test_validate_fmu_reports_no_problems(fmu_path):
    problems = validate_fmu(str(fmu_path))
    assert problems == [], "validate_fmu problems:\n" + "\n".join(problems)


def _check_simulation_result(fmu, result, interval):
    de = fmu.md.defaultExperiment
    start, stop = float(de.startTime), float(de.stopTime)
    names = result.dtype.names
    assert names[0] == "time"
    assert list(names[1:]) == [v.name for v in outputs(fmu)]
    t = result["time"]
    assert len(t) == round((stop - start) / interval) + 1
    assert t[0] == start and abs(t[-1] - stop) < 1e-9
    assert np.allclose(np.diff(t), interval, rtol=0, atol=1e-9)
    for name in names[1:]:
        assert np.all(np.isfinite(result[name])), name


def test_simulate_fmu_with_defaults_returns_every_output(fmu, fmu_path):
    """fmpy's defaults: the default experiment's interval, doubled by fmpy until there are
    at most 1000 communication steps (the default experiment is chosen so that this keeps
    the sample period; test_docs.py checks that)."""
    de = fmu.md.defaultExperiment
    interval = float(de.stepSize)
    while (float(de.stopTime) - float(de.startTime)) / interval > 1000:
        interval *= 2
    _check_simulation_result(fmu, fmpy.simulate_fmu(str(fmu_path)), interval)


def test_simulate_fmu_at_the_default_step_size(fmu, fmu_path):
    h = float(fmu.md.defaultExperiment.stepSize)
    _check_simulation_result(fmu, fmpy.simulate_fmu(str(fmu_path), output_interval=h), h)


# ---------------------------------------------------------------------------------------
# 4: state machine


def test_wrong_guid_is_refused_by_instantiate(fmu):
    log, function = refused_instantiation(fmu, "wrong_guid", "{00000000-0000-0000-0000-000000000000}")
    errors = [m for m in log if m.status == fmi2.fmi2Error]
    assert errors and any(function in m.message for m in errors), log
    assert all(m.category == "logStatusError" for m in errors), log


@pytest.mark.parametrize("name", ["", "   ", "\t"], ids=["empty", "spaces", "tab"])
def test_instance_name_without_a_visible_character_is_refused(fmu, name):
    """FMI 2.0 fmi2Instantiate: instanceName "must be non-empty (in other words, must have
    at least one character that is no white space)"; FMI 3.0 fmi3Instantiate* alike."""
    log, function = refused_instantiation(fmu, name)
    assert any(m.status == fmi2.fmi2Error and function in m.message for m in log), log


def test_do_step_before_initialization_is_refused(fmu):
    h = fmu.step_size
    with Slave(fmu) as s:
        assert_refused(s, "fmi2DoStep", s.s.doStep, 0.0, h)  # instantiated
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        assert_refused(s, "fmi2DoStep", s.s.doStep, 0.0, h)  # initialization mode
        s.s.exitInitializationMode()
        s.s.doStep(0.0, h)  # now legal


def test_initialization_calls_out_of_order_are_refused(fmu):
    with Slave(fmu) as s:
        assert_refused(s, "fmi2ExitInitializationMode", s.s.exitInitializationMode)
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        assert_refused(s, "fmi2EnterInitializationMode", s.s.enterInitializationMode)
        if s.version == 2:  # FMI 3 has no set-up call: the start time comes with the above
            assert_refused(s, "fmi2SetupExperiment", s.s.setupExperiment, None, 0.0)
        s.s.exitInitializationMode()
        assert_refused(s, "fmi2ExitInitializationMode", s.s.exitInitializationMode)
        assert_refused(s, "fmi2EnterInitializationMode", s.s.enterInitializationMode)
        s.s.doStep(0.0, fmu.step_size)  # still usable after the refusals


def test_get_before_initialization_mode_is_refused(fmu):
    getters = {
        "Real": ("fmi2GetReal", "getReal"),
        "Integer": ("fmi2GetInteger", "getInteger"),
        "Enumeration": ("fmi2GetInteger", "getInteger"),
        "Boolean": ("fmi2GetBoolean", "getBoolean"),
        "Float64": ("fmi2GetReal", "getReal"),
        "Int32": ("fmi2GetInteger", "getInteger"),
    }
    with Slave(fmu) as s:
        tried = 0
        for type_, (fname, method) in getters.items():
            vs = [v for v in fmu.variables if v.type == type_]
            if vs:
                assert_refused(s, fname, getattr(s.s, method), [vs[0].valueReference])
                tried += 1
        assert tried
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        for v in fmu.variables:
            s.get(v)  # legal now


def test_setting_outputs_is_refused_before_and_after_initialization(fmu):
    outs = outputs(fmu)
    assert outs
    with Slave(fmu) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        for v in outs:
            before = s.get(v)
            assert_refused(s, f"fmi2Set{'Integer' if v.type == 'Enumeration' else v.type}",
                           s.put, v, other_value(v, before))
            assert s.get(v) == before
        s.s.exitInitializationMode()
        run(s, 0, 3)
        for v in outs:
            before = s.get(v)
            assert_refused(s, f"fmi2Set{'Integer' if v.type == 'Enumeration' else v.type}",
                           s.put, v, other_value(v, before))
            assert same_bits(s.values(v), [float(x) for x in (before if is_array(v) else [before])]), v.name


def test_fixed_parameters_cannot_be_set_after_initialization(fmu):
    fixed = [v for v in fmu.variables if v.causality == "parameter" and v.variability == "fixed"]
    if not fixed:
        pytest.skip("the FMU has no fixed parameters")
    with initialized(fmu) as s:
        run(s, 0, 3)
        for v in fixed:
            before = s.get(v)
            fname = f"fmi2Set{'Integer' if v.type == 'Enumeration' else v.type}"
            errors = assert_refused(s, fname, s.put, v, other_value(v, before))
            assert any(v.name in m.message for m in errors), (v.name, s.log_text())
            assert s.get(v) == before, v.name
        run(s, 3, 3)  # still usable


def test_tunable_parameters_can_be_set_after_initialization(fmu):
    tunable = [v for v in fmu.variables if v.causality == "parameter" and v.variability == "tunable"]
    if not tunable:
        pytest.skip("the FMU has no tunable parameters")
    for v in tunable:
        with initialized(fmu, name="tuned") as s, initialized(fmu, name="twin") as twin:
            assert_same_run(run(s, 0, 3), run(twin, 0, 3), "before tuning")
            value = s.get(v)
            assert real_type(v) and value != 0, v.name
            # A different valid value: 1 % of the current one (alpha 0.009 lies in (0, 1],
            # u_min = -3.15 and u_max = 3.15 keep u_min < u_max and make the limit bite).
            new = value * 0.01
            s.put(v, new)
            assert s.errors() == [], s.log_text()
            assert s.get(v) == new, v.name
            assert twin.get(v) == value, v.name
            tuned, untouched = run(s, 3, 20), run(twin, 3, 20)
            assert_varies(untouched, v.name)
            assert first_difference(flat(tuned), flat(untouched)) is not None, \
                f"{v.name} = {new} read back but changed nothing"


def test_terminate_then_do_step_is_refused(fmu):
    h = fmu.step_size
    with initialized(fmu) as s:
        run(s, 0, 5)
        last = read_outputs(s)
        s.s.terminate()
        assert_refused(s, "fmi2DoStep", s.s.doStep, 5 * h, h)
        assert_refused(s, "fmi2Terminate", s.s.terminate)
        assert read_outputs(s) == last  # getting is legal when terminated


def test_cancel_step_is_refused(fmu):
    """The FMU never returns fmi2Pending, so the state stepInProgress - the only one in
    which fmi2CancelStep is legal - never occurs. (FMI 3.0 has no fmi3CancelStep; its
    refusals of functions that do not apply are in test_fmi3.py.)"""
    if str(fmu.md.fmiVersion).startswith("3"):
        pytest.skip("FMI 3.0 has no fmi3CancelStep")
    with initialized(fmu) as s:
        run(s, 0, 2)
        assert_refused(s, "fmi2CancelStep", s.s.cancelStep)
        run(s, 2, 2)


# ---------------------------------------------------------------------------------------
# 5: non-finite inputs, unknown value references, wrong types


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
def test_non_finite_real_inputs_are_refused_and_change_nothing(fmu, bad):
    ins = real_inputs(fmu)
    if not ins:
        pytest.skip("the FMU has no Real inputs")
    with initialized(fmu, name="reference") as ref:
        run(ref, 0, N_STEPS)
        expected = run(ref, N_STEPS, M_STEPS)
    assert_varies(expected, "reference")
    for v in ins:
        with initialized(fmu, name="probe") as s:
            run(s, 0, N_STEPS)
            stored = s.get(v)
            outs = read_outputs(s)
            assert_refused(s, "fmi2SetReal", s.s.setReal, [v.valueReference], [bad])
            assert same_bits([s.get(v)], [stored]), f"{v.name} changed to {s.get(v)}"
            assert same_bits(read_outputs(s), outs)
            assert_same_run(run(s, N_STEPS, M_STEPS), expected, f"after refusing {v.name} = {bad}")


def test_unknown_value_reference_is_refused(fmu):
    vr = unused_value_reference(fmu)
    with Slave(fmu) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        for fname, fn, arg in [
            ("fmi2GetReal", s.s.getReal, None),
            ("fmi2GetInteger", s.s.getInteger, None),
            ("fmi2GetBoolean", s.s.getBoolean, None),
            ("fmi2GetString", s.s.getString, None),
            ("fmi2SetReal", s.s.setReal, [1.0]),
            ("fmi2SetInteger", s.s.setInteger, [1]),
            ("fmi2SetBoolean", s.s.setBoolean, [True]),
            ("fmi2SetString", s.s.setString, ["x"]),
        ]:
            args = ([vr],) if arg is None else ([vr], arg)
            errors = assert_refused(s, fname, fn, *args)
            assert any(str(vr) in m.message for m in errors), s.log_text()


def test_value_reference_of_another_type_is_refused(fmu):
    real = [v for v in fmu.variables if real_type(v) and v.causality != "independent"]
    integer = [v for v in fmu.variables if integer_type(v)]
    assert real or integer
    with Slave(fmu) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        for v in integer:
            assert_refused(s, "fmi2GetReal", s.s.getReal, [v.valueReference])
            assert_refused(s, "fmi2GetBoolean", s.s.getBoolean, [v.valueReference])
            if v.causality in ("parameter", "input"):
                before = s.get(v)
                assert_refused(s, "fmi2SetReal", s.s.setReal, [v.valueReference], [float(before) + 1])
                assert s.get(v) == before
        for v in real:
            assert_refused(s, "fmi2GetInteger", s.s.getInteger, [v.valueReference])
            if v.causality in ("parameter", "input"):
                before = s.get(v)
                assert_refused(s, "fmi2SetInteger", s.s.setInteger, [v.valueReference],
                               [1] * (len(before) if is_array(v) else 1))
                assert s.get(v) == before if is_array(v) else same_bits([s.get(v)], [before])


# ---------------------------------------------------------------------------------------
# 6: FMU state


def test_get_and_set_fmu_state_replays_bit_identically(fmu):
    with initialized(fmu) as s:
        run(s, 0, N_STEPS)
        at_capture = all_values(s)
        state = s.s.getFMUstate()
        first = run(s, N_STEPS, M_STEPS)
        assert_varies(first, "first pass")
        s.s.setFMUstate(state)
        assert_same_values(all_values(s), at_capture, "right after fmi2SetFMUstate")
        again = run(s, N_STEPS, M_STEPS)
        assert_same_run(again, first, "after fmi2SetFMUstate")
        # the state stays usable: a second restore replays once more
        s.s.setFMUstate(state)
        assert_same_run(run(s, N_STEPS, M_STEPS), first, "after a second fmi2SetFMUstate")
        s.s.freeFMUstate(state)
        assert not state.value, "fmi2FreeFMUstate must set *FMUstate to NULL"


def test_get_fmu_state_overwrites_an_existing_state(fmu):
    with initialized(fmu) as s:
        state = s.s.getFMUstate()  # at t = 0
        run(s, 0, N_STEPS)
        address = state.value
        s.s.fmi2GetFMUstate(s.s.component, fmi2.byref(state))  # overwrite in place
        assert state.value == address
        first = run(s, N_STEPS, M_STEPS)
        s.s.setFMUstate(state)
        assert_same_run(run(s, N_STEPS, M_STEPS), first, "overwritten state")
        s.s.freeFMUstate(state)


def test_serialized_state_restores_bit_identically_here_and_in_a_second_instance(fmu):
    with initialized(fmu, name="first") as s:
        run(s, 0, N_STEPS)
        at_capture = all_values(s)
        state = s.s.getFMUstate()
        data = s.s.serializeFMUstate(state)
        assert isinstance(data, bytes) and len(data) > 0
        assert s.s.serializeFMUstate(state) == data, "serialization is not deterministic"
        first = run(s, N_STEPS, M_STEPS)
        assert_varies(first, "first pass")

        restored = s.s.deSerializeFMUstate(data)
        s.s.setFMUstate(restored)
        assert_same_values(all_values(s), at_capture, "right after restoring the deserialized state")
        assert_same_run(run(s, N_STEPS, M_STEPS), first, "deserialized in the same instance")
        end_bytes = s.s.serializeFMUstate(s.s.getFMUstate())

        with Slave(fmu, name="second") as other:  # freshly instantiated, not initialized
            st2 = other.s.deSerializeFMUstate(data)
            other.s.setFMUstate(st2)
            assert_same_values(all_values(other), at_capture, "second instance, right after restoring")
            assert_same_run(run(other, N_STEPS, M_STEPS), first, "deserialized in a second instance")
            other_end = other.s.serializeFMUstate(other.s.getFMUstate())
            assert other_end == end_bytes, "the two instances ended in different states"
            other.s.freeFMUstate(st2)
        s.s.freeFMUstate(state)
        s.s.freeFMUstate(restored)


def _corruptions(data: bytes):
    rng = random.Random(20260101)
    flips = sorted({0, 8, 12, len(data) // 2, len(data) - 9, len(data) - 1})
    cases = [("empty", b"")]
    cases += [(f"truncated to {n}", data[:n]) for n in (1, 15, len(data) // 2, len(data) - 1)]
    cases += [(f"byte {i} flipped", data[:i] + bytes([data[i] ^ 0x5A]) + data[i + 1:]) for i in flips]
    cases += [("one extra byte", data + b"\0")]
    cases += [(f"random {n} bytes", bytes(rng.randrange(256) for _ in range(n))) for n in (len(data), 64, 7)]
    return cases


def test_corrupt_serialized_state_is_refused(fmu):
    with initialized(fmu) as s:
        run(s, 0, N_STEPS)
        state = s.s.getFMUstate()
        data = s.s.serializeFMUstate(state)
        expected = run(s, N_STEPS, M_STEPS)
        s.s.setFMUstate(state)
        for what, bad in _corruptions(data):
            assert bad != data
            assert_refused(s, "fmi2DeSerializeFMUstate", s.s.deSerializeFMUstate, bad)
        # the refusals changed nothing: the instance continues as if they had not happened
        assert_same_run(run(s, N_STEPS, M_STEPS), expected, "after refused deserializations")
        s.s.freeFMUstate(state)


def test_free_fmu_state(fmu):
    with initialized(fmu) as s:
        states = [s.s.getFMUstate() for _ in range(3)]
        assert len({st.value for st in states}) == 3
        for st in states:
            s.s.freeFMUstate(st)
            assert not st.value
        s.s.freeFMUstate(states[0])  # *FMUstate == NULL: nothing to do, fmi2OK
        run(s, 0, 3)


# ---------------------------------------------------------------------------------------
# 7: reset


def _assert_start_values(s: Slave, fut, when: str):
    for v in s.fmu.variables:
        value = s.get(v)
        expected = start_value(v)
        if expected is None:
            assert v.name in fut.calculated, (
                f"{v.name} has no start attribute: add its expected default value to "
                f"FmuUnderTest.calculated for {fut.id}"
            )
            expected = fut.calculated[v.name]
        assert value == expected, f"{when}: {v.name} = {value!r}, start/expected {expected!r}"


def test_reset_returns_to_the_freshly_instantiated_state(fmu, fut):
    with initialized(fmu) as s:
        first = run(s, 0, N_STEPS)
        assert_varies(first, "first run")
        settable = [v for v in fmu.variables if v.causality in ("parameter", "input")]

        s.s.reset()  # from stepping
        reals = [v for v in fmu.variables if real_type(v)]
        if reals:  # back in the instantiated state, where getting is illegal
            assert_refused(s, "fmi2GetReal", s.s.getReal, [reals[0].valueReference])
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        _assert_start_values(s, fut, "after reset from step mode")
        for v in settable:
            s.put(v, other_value(v, s.get(v)))
        s.s.reset()  # from initialization mode, with every parameter changed
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        _assert_start_values(s, fut, "after reset from initialization mode")
        s.s.exitInitializationMode()
        assert_same_run(run(s, 0, N_STEPS), first, "run after reset")

        s.s.terminate()
        s.s.reset()  # from terminated
        s.init()
        assert_same_run(run(s, 0, N_STEPS), first, "run after reset from terminated")


# ---------------------------------------------------------------------------------------
# 8: two instances


def test_two_instances_interleaved_equal_each_run_alone(fmu):
    with initialized(fmu, name="alone_a") as a:
        ra = run(a, 0, N_STEPS + M_STEPS, scale=1.0)
    with initialized(fmu, name="alone_b") as b:
        rb = run(b, 0, N_STEPS + M_STEPS, scale=3.0)
    assert_varies(ra, "a")
    assert flat(ra) != flat(rb), "the two stimuli give the same outputs: vacuous"
    with initialized(fmu, name="a") as a, initialized(fmu, name="b") as b:
        ia, ib = [], []
        for k in range(N_STEPS + M_STEPS):
            ia += run(a, k, 1, scale=1.0)
            ib += run(b, k, 1, scale=3.0)
        assert_same_run(ia, ra, "instance a interleaved")
        assert_same_run(ib, rb, "instance b interleaved")
        # a refused call on one instance is logged to that instance only
        a.clear_log()
        b.clear_log()
        assert_refused(b, "fmi2CancelStep", b.s.refusedCall)
        assert not a.errors(), a.log_text()
        assert all(m.instance == "b" for m in b.log), b.log_text()


# ---------------------------------------------------------------------------------------
# 10: every variable


def test_every_variable_is_gettable_with_its_start_value(fmu, fut):
    with Slave(fmu) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        _assert_start_values(s, fut, "in initialization mode")
        s.s.exitInitializationMode()
        for v in fmu.variables:
            if v.causality in ("parameter", "calculatedParameter", "input") or v.initial == "exact":
                expected = start_value(v)
                expected = fut.calculated[v.name] if expected is None else expected
                assert s.get(v) == expected, f"after initialization: {v.name}"


def test_inputs_and_parameters_can_be_set_in_initialization_mode(fmu):
    settable = [v for v in fmu.variables if v.causality in ("parameter", "input")]
    assert settable
    with Slave(fmu) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        for v in settable:
            new = other_value(v, s.get(v))
            s.put(v, new)
            got = s.get(v)
            if real_type(v):
                assert same_bits(got if is_array(v) else [got], new if is_array(v) else [new]), (v.name, got, new)
            else:
                assert got == new, (v.name, got, new)


def test_outputs_and_calculated_parameters_cannot_be_set(fmu):
    fixed_out = [v for v in fmu.variables if v.causality in ("output", "calculatedParameter")]
    assert fixed_out
    with Slave(fmu) as s:
        for v in fixed_out:  # instantiated
            fname = f"fmi2Set{'Integer' if v.type == 'Enumeration' else v.type}"
            assert_refused(s, fname, s.put, v, other_value(v, start_value(v) or 0))
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        for v in fixed_out:
            before = s.get(v)
            fname = f"fmi2Set{'Integer' if v.type == 'Enumeration' else v.type}"
            assert_refused(s, fname, s.put, v, other_value(v, before))
            assert s.get(v) == before


# ---------------------------------------------------------------------------------------
# 11: logging


def test_refused_calls_are_logged_as_errors_in_a_declared_category(fmu):
    declared = {c.name for c in fmu.md.logCategories}
    with initialized(fmu, logging_on=True) as s:
        s.clear_log()
        assert_refused(s, "fmi2CancelStep", s.s.refusedCall)
        assert_refused(s, "fmi2EnterInitializationMode", s.s.enterInitializationMode)
        run(s, 0, 3)
        assert s.log
        for m in s.log:
            assert m.category in declared, f"undeclared log category: {m}"
            assert m.instance == "instance", m
        assert all(m.category == "logStatusError" for m in s.log if m.status == fmi2.fmi2Error)


@pytest.mark.parametrize("text", ["100% wrong", "%s%d%n%%", "%"])
def test_percent_signs_in_messages_arrive_intact(fmu, text):
    """The FMU echoes the name of an unknown log category in its error message, so this
    makes the FMU itself log a '%'. Passed as a printf format instead of as its argument,
    '%s%d%n' would be expanded (or crash)."""
    with initialized(fmu) as s:
        errors = assert_refused(s, "fmi2SetDebugLogging", s.s.setDebugLogging, True, [text])
        assert any(text in m.message for m in errors), s.log_text()


def test_percent_sign_in_a_wrong_guid_arrives_intact(fmu):
    guid = "{%s-%d-100%}"
    log, function = refused_instantiation(fmu, "pct", guid)
    assert any(guid in m.message and function in m.message for m in log), log


def test_set_debug_logging_with_an_unknown_category_is_refused(fmu):
    with initialized(fmu) as s:
        errors = assert_refused(s, "fmi2SetDebugLogging", s.s.setDebugLogging, True, ["noSuchCategory"])
        assert any("noSuchCategory" in m.message for m in errors)
        for c in fmu.md.logCategories:  # every declared one is accepted
            s.s.setDebugLogging(True, [c.name])
        s.s.setDebugLogging(True, [])


def test_without_logging_on_calls_are_not_logged_but_errors_are(fmu):
    with Slave(fmu, logging_on=False) as s:
        s.init()
        run(s, 0, 5)
        s.s.getFMUstate()
        assert not [m for m in s.log if m.category == "logCalls"], s.log_text()
        assert not s.log, f"messages without loggingOn and without errors:\n{s.log_text()}"
        assert_refused(s, "fmi2CancelStep", s.s.refusedCall)
    with Slave(fmu, logging_on=True) as s:
        s.init()
        run(s, 0, 2)
        if "logCalls" in {c.name for c in fmu.md.logCategories}:
            calls = [m for m in s.log if m.category == "logCalls"]
            do_step = "fmi2DoStep" if s.version == 2 else "fmi3DoStep"
            assert any(do_step in m.message for m in calls), s.log_text()
            assert all(m.status == fmi2.fmi2OK for m in calls)
        else:
            assert s.log


def test_messages_carry_the_component_environment(fmu):
    before = len(UNROUTED)
    with Slave(fmu, name="env", logging_on=True) as s:
        s.init()
        call_status(s.s.refusedCall)
        assert s.log
    stray = [m for m in UNROUTED[before:] if m.instance == "env"]
    assert not stray, f"messages with a wrong componentEnvironment: {stray}"


def test_fmi_call_exception_carries_the_status(fmu):
    """fmpy raises FMICallException with the status the FMU returned."""
    with Slave(fmu) as s:
        with pytest.raises(FMICallException) as e:
            s.s.doStep(0.0, fmu.step_size)
        do_step = "fmi2DoStep" if s.version == 2 else "fmi3DoStep"
        assert e.value.status == fmi2.fmi2Error and e.value.function == do_step
