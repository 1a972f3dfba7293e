"""The FMI 3.0 Co-Simulation FMUs (target/fmu/fmi3/) with fmpy's FMU3Slave: validate_fmu is
clean; the controller reproduces the paper's Table 1 with a u sequence bit-identical to the
FMI 2 FMU's; FMI 3 controller against FMI 3 plant (realistic preset) gives the u sequence of
FMI 2 against FMI 2 bit for bit; arrays are read and written with nValues; event mode works
as declared (hasEventMode); the FMI 3 state table refuses illegal calls with a message; FMU
states round-trip, hostile bytes are refused; the not-applicable functions return fmi3Error
with a message."""

from __future__ import annotations

import ctypes
import struct
from ctypes import byref

import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import (FMU3Slave, fmi3Boolean, fmi3Float64, fmi3IntermediateUpdateCallback,
                       fmi3LogMessageCallback)
from fmpy.validation import validate_fmu
from fmpy import extract

from pfc_testing import paper
from pfc_testing.fmus import fmi3_fmus, ipa_fmu, missing_message, pfc_fmu
from pfc_testing.metrics import step_info
from pfc_testing.plant import ArxPlant, TS
from pfc_testing.repackage import PARAMS

FMI3 = {f.id: f for f in fmi3_fmus()}
FMI3_PFC, FMI3_IPA = FMI3["PneumaticPFC-fmi3"], FMI3["PneumaticIPA-fmi3"]
OK, WARNING, DISCARD, ERROR, FATAL = range(5)


def need(*futs):
    for fut in futs:
        msg = missing_message(fut)
        if msg:
            pytest.fail(msg, pytrace=False)


class Fmu3:
    """An instantiated FMU3Slave whose log messages are kept in `self.log` as (status,
    category, message)."""

    def __init__(self, path, name="fmi3", event_mode=False, start=None):
        self.md = read_model_description(str(path))
        self.vrs = {v.name: v.valueReference for v in self.md.modelVariables}
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(str(path))
        self.log = []
        self.s = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)

        def log_message(env, status, category, message):
            self.log.append((status, category.decode(), message.decode()))

        self.s.instantiate(eventModeUsed=event_mode, logMessage=log_message)
        self.status = None

    def call(self, name, *args):
        """Calls fmi3<name> on the raw binding and returns its status (no exception)."""
        self.log.clear()
        fn = getattr(self.s.dll, "fmi3" + name)
        return fn(self.s.component, *args)

    def errors(self):
        return [m for s, c, m in self.log if s >= ERROR]

    def close(self):
        self.s.freeInstance()


def vr_array(vrs):
    return (ctypes.c_uint32 * len(vrs))(*vrs)


# ---------------------------------------------------------------- validation


@pytest.mark.parametrize("fut", fmi3_fmus(), ids=lambda f: f.id)
def test_validate_fmu_reports_no_problems_for_the_fmi3_fmus(fut):
    need(fut)
    problems = validate_fmu(str(fut.path))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("fut", fmi3_fmus(), ids=lambda f: f.id)
def test_fmi3_fmu_has_the_standard_layout_and_an_icon(fut):
    import zipfile
    need(fut)
    names = zipfile.ZipFile(fut.path).namelist()
    ident = fut.id.removesuffix("-fmi3")
    assert f"binaries/x86_64-linux/{ident}.so" in names
    assert "terminalsAndIcons/icon.png" in names
    png = zipfile.ZipFile(fut.path).read("terminalsAndIcons/icon.png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", png[16:24]) == (64, 64)
    assert read_model_description(str(fut.path)).fmiVersion == "3.0"


def test_fmi3_interface_has_arrays_and_fmi3_types():
    need(FMI3_PFC)
    md = read_model_description(str(FMI3_PFC.path))
    v = {x.name: x for x in md.modelVariables}
    for name in ("x_hat", "a", "b"):
        assert v[name].type == "Float64" and [int(d.start) for d in v[name].dimensions] == [8], name
    assert v["coincidence_horizon"].type == "Int32"
    assert v["observer"].type == "Enumeration" and v["observer"].declaredType.name == "ObserverKind"
    assert v["offset_free"].type == "Boolean"
    assert v["time"].causality == "independent"
    fmi2 = read_model_description(str(pfc_fmu().path))
    fmi2_vr = {x.name: x.valueReference for x in fmi2.modelVariables}
    for name, var in v.items():
        if name == "time":
            continue
        key = name if name in fmi2_vr else f"{name}[1]"
        assert var.valueReference == fmi2_vr[key], name


# ---------------------------------------------------------------- closed loops


def fmi2_slave(path, name):
    md = read_model_description(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    return s, {v.name: v.valueReference for v in md.modelVariables}


def init(slave, vrs, version, reals=None, ints=None, enums=None):
    """Sets start values (reals, Int32 / FMI 2 integers, enumerations) and initialises."""
    if version == 2:
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        for name, value in (reals or {}).items():
            slave.setReal([vrs[name]], [value])
        for name, value in {**(ints or {}), **(enums or {})}.items():
            slave.setInteger([vrs[name]], [value])
    else:
        slave.enterInitializationMode(startTime=0.0)
        for name, value in (reals or {}).items():
            slave.setFloat64([vrs[name]], [value])
        for name, value in (ints or {}).items():
            slave.setInt32([vrs[name]], [value])
        for name, value in (enums or {}).items():
            slave.setInt64([vrs[name]], [value])
    slave.exitInitializationMode()


def controller_against_arx(version, alpha, observer, samples=2001, r=100.0):
    """The paper's step through one controller FMU (FMI `version`) against the Python ARX
    plant; returns (ys, us)."""
    if version == 2:
        s, vrs = fmi2_slave(pfc_fmu().path, "pfc2")
        get, put = s.getReal, s.setReal
    else:
        f = Fmu3(FMI3_PFC.path, "pfc3")
        s, vrs = f.s, f.vrs
        get, put = s.getFloat64, s.setFloat64
    init(s, vrs, version, reals={"alpha": alpha}, enums={"observer": observer})
    plant = ArxPlant()
    ys, us = [], []
    for k in range(samples):
        y = plant.output()
        ys.append(y)
        put([vrs["setpoint"], vrs["position"]], [r, y])
        s.doStep(k * TS, TS)
        u = get([vrs["u"]])[0]
        us.append(u)
        plant.advance(u)
    s.terminate()
    s.freeInstance()
    return ys, us


def bits(values):
    return [struct.pack("<d", v) for v in values]


def test_table1_through_the_fmi3_fmu_is_bit_identical_to_the_fmi2_fmu():
    need(FMI3_PFC, pfc_fmu())
    failures = []
    for alpha, reduced, full in paper.TABLE1:
        for observer, row in ((2, reduced), (1, full)):
            ys3, us3 = controller_against_arx(3, alpha, observer)
            _, us2 = controller_against_arx(2, alpha, observer)
            if bits(us3) != bits(us2):
                k = next(i for i, (a, b) in enumerate(zip(us3, us2)) if a != b)
                failures.append(f"alpha {alpha} observer {observer}: u differs first at k = {k}")
            m = step_info(ys3, TS, 100.0)
            for got, want, what in ((m.rise_time, row[1], "Tr"), (m.settling_time, row[2], "Ts")):
                if abs(got / want - 1) >= 0.03:
                    failures.append(f"alpha {alpha} observer {observer}: {what} {got} vs paper {want}")
    assert not failures, "\n".join(failures)


def fmu_against_fmu(version, samples=2000, r=100.0):
    """The controller FMU against the plant FMU (realistic preset 2), both of FMI `version`;
    returns the u sequence."""
    if version == 2:
        pfc, pv = fmi2_slave(pfc_fmu().path, "pfc2")
        ipa, iv = fmi2_slave(ipa_fmu().path, "ipa2")
        pget, pput, iget, iput = pfc.getReal, pfc.setReal, ipa.getReal, ipa.setReal
    else:
        p3, i3 = Fmu3(FMI3_PFC.path, "pfc3"), Fmu3(FMI3_IPA.path, "ipa3")
        pfc, pv, ipa, iv = p3.s, p3.vrs, i3.s, i3.vrs
        pget, pput, iget, iput = pfc.getFloat64, pfc.setFloat64, ipa.getFloat64, ipa.setFloat64
    init(pfc, pv, version, reals={"alpha": 0.9})
    init(ipa, iv, version, enums={"preset": 2})
    us = []
    for k in range(samples):
        t = k * TS
        y = iget([iv["position"]])[0]
        pput([pv["setpoint"], pv["position"]], [r, y])
        pfc.doStep(t, TS)
        u = pget([pv["u"]])[0]
        us.append(u)
        iput([iv["u"]], [u])
        ipa.doStep(t, TS)
    for s in (pfc, ipa):
        s.terminate()
        s.freeInstance()
    return us


def test_fmi3_controller_against_fmi3_plant_is_bit_identical_to_fmi2_against_fmi2():
    need(FMI3_PFC, FMI3_IPA, pfc_fmu(), ipa_fmu())
    us3, us2 = fmu_against_fmu(3), fmu_against_fmu(2)
    assert len(set(us2)) > 100, "the loop must move"
    assert bits(us3) == bits(us2)


# ---------------------------------------------------------------- arrays, events, states


def initialized(event_mode=False, path=None):
    f = Fmu3(path or FMI3_PFC.path, event_mode=event_mode)
    f.s.enterInitializationMode(startTime=0.0)
    f.s.exitInitializationMode()
    return f


def test_arrays_are_read_and_written_with_n_values():
    need(FMI3_PFC)
    f = Fmu3(FMI3_PFC.path)
    a, b = f.vrs["a"], f.vrs["b"]
    f.s.enterInitializationMode(startTime=0.0)
    assert f.s.getFloat64([a], 8) == list(paper_a_padded())
    new_a = [-1.9, 1.05, -0.14, 0, 0, 0, 0, 0]
    f.s.setFloat64([a], new_a)
    assert f.s.getFloat64([a], 8) == new_a
    both = f.s.getFloat64([a, b], 16)
    assert both[:8] == new_a and both[8:11] == [0.001269, 0.0004517, -0.0003498]
    # A wrong nValues is refused with a message and changes nothing.
    values = (ctypes.c_double * 7)(*new_a[:7])
    assert f.call("SetFloat64", vr_array([a]), 1, values, 7) == ERROR
    assert any("nValues = 7" in m for m in f.errors()), f.log
    assert f.s.getFloat64([a], 8) == new_a
    out = (ctypes.c_double * 9)()
    assert f.call("GetFloat64", vr_array([a]), 1, out, 9) == ERROR
    f.s.exitInitializationMode()
    f.s.setFloat64([f.vrs["setpoint"], f.vrs["position"]], [10.0, 0.0])
    for k in range(5):
        f.s.doStep(k * TS, TS)
    x = f.s.getFloat64([f.vrs["x_hat"]], 8)
    assert len(x) == 8 and any(v != 0 for v in x)
    # time is the communication point, also among other variables.
    assert f.s.getFloat64([f.vrs["time"]]) == [5 * TS]
    mixed = f.s.getFloat64([f.vrs["u"], f.vrs["time"], f.vrs["x_hat"]], 10)
    assert mixed[1] == 5 * TS and mixed[2:] == x
    f.close()


def paper_a_padded():
    return tuple(paper_a for paper_a in (-1.932, 1.092, -0.1577)) + (0.0,) * 5


def test_typed_access_checks_the_fmi3_type():
    need(FMI3_PFC)
    f = initialized()
    obs, n1, off = f.vrs["observer"], f.vrs["coincidence_horizon"], f.vrs["offset_free"]
    assert f.s.getInt64([obs]) == [2]
    assert f.s.getInt32([n1]) == [int(f.vars["coincidence_horizon"].start)]
    assert f.s.getBoolean([off]) == [False]
    out = (ctypes.c_int32 * 1)()
    assert f.call("GetInt32", vr_array([obs]), 1, out, 1) == ERROR
    assert any("Enumeration" in m and "fmi3GetInt32" in m for m in f.errors()), f.log
    dbl = (ctypes.c_float * 1)()
    assert f.call("GetFloat32", vr_array([f.vrs["u"]]), 1, dbl, 1) == ERROR
    assert any("Float64" in m for m in f.errors()), f.log
    f.close()


@pytest.mark.parametrize("fut", fmi3_fmus(), ids=lambda f: f.id)
def test_event_mode_as_declared_has_no_events(fut):
    need(fut)
    assert read_model_description(str(fut.path)).coSimulation.hasEventMode
    f = initialized(event_mode=True, path=fut.path)
    flags = [fmi3Boolean(True) for _ in range(5)]
    t = fmi3Float64(-1.0)
    assert f.call("UpdateDiscreteStates", *[byref(b) for b in flags], byref(t)) == OK
    assert [b.value for b in flags] == [False] * 5
    assert f.call("DoStep", fmi3Float64(0.0), fmi3Float64(TS), fmi3Boolean(True),
                  *[byref(fmi3Boolean()) for _ in range(3)], byref(fmi3Float64())) == ERROR
    assert any("not allowed in state EventMode" in m for m in f.errors()), f.log
    assert f.call("EnterStepMode") == OK
    f.s.doStep(0.0, TS)
    assert f.call("EnterEventMode") == OK
    assert f.call("EnterStepMode") == OK
    f.close()
    g = initialized(event_mode=False, path=fut.path)
    assert g.call("EnterEventMode") == ERROR
    assert any("eventModeUsed = false" in m for m in g.errors()), g.log
    g.close()


def test_do_step_reports_no_event_and_the_last_successful_time():
    need(FMI3_PFC)
    f = initialized()
    event, terminate, early = f.s.doStep(0.0, TS)[:3]
    assert (event, terminate, early) == (False, False, False)
    assert f.s.doStep(TS, TS)[3] == pytest.approx(2 * TS, abs=0)
    f.close()


@pytest.mark.parametrize("call,args", [
    ("DoStep", (fmi3Float64(0.0), fmi3Float64(TS), fmi3Boolean(True), None, None, None, None)),
    ("ExitInitializationMode", ()),
    ("Terminate", ()),
    ("EnterStepMode", ()),
    ("ExitConfigurationMode", ()),
])
def test_illegal_calls_in_instantiated_are_refused_with_the_fmi3_state(call, args):
    need(FMI3_PFC)
    f = Fmu3(FMI3_PFC.path)
    assert f.call(call, *args) == ERROR
    assert any(f"fmi3{call}" in m and "Instantiated" in m for m in f.errors()), f.log
    f.close()


@pytest.mark.parametrize("call,args,reason", [
    ("EnterContinuousTimeMode", (), "Model Exchange"),
    ("GetClock", (None, 0, None), "clocks"),
    ("GetIntervalDecimal", (None, 0, None, None), "clocks"),
    ("ActivateModelPartition", (0, fmi3Float64(0.0)), "Scheduled Execution"),
    ("GetDirectionalDerivative", (None, 0, None, 0, None, 0, None, 0), "providesDirectionalDerivatives"),
    ("GetOutputDerivatives", (None, 0, None, None, 0), "maxOutputDerivativeOrder"),
    ("EnterConfigurationMode", (), "structural parameters"),
])
def test_functions_that_do_not_apply_return_error_with_a_message(call, args, reason):
    need(FMI3_PFC)
    f = Fmu3(FMI3_PFC.path)
    assert f.call(call, *args) == ERROR
    assert any(reason in m for m in f.errors()), f.log
    f.close()


def test_null_instance_is_refused():
    need(FMI3_PFC)
    f = Fmu3(FMI3_PFC.path)
    assert f.s.dll.fmi3DoStep(None, fmi3Float64(0.0), fmi3Float64(TS), fmi3Boolean(True),
                              None, None, None, None) == ERROR
    assert f.s.dll.fmi3Reset(None) == ERROR
    f.close()


def test_wrong_instantiation_token_is_refused_with_a_message():
    need(FMI3_PFC)
    md = read_model_description(str(FMI3_PFC.path))
    log = []
    cb = fmi3LogMessageCallback(lambda env, s, c, m: log.append(m.decode()))
    s = FMU3Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=extract(str(FMI3_PFC.path)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="x")
    inst = s.dll.fmi3InstantiateCoSimulation(b"x", b"{bad}", None, False, False, False, False,
                                             None, 0, None, cb, fmi3IntermediateUpdateCallback())
    assert not inst
    assert any("instantiationToken" in m for m in log), log
    # A NULL resourcePath and a NULL intermediateUpdate are fine.
    inst = s.dll.fmi3InstantiateCoSimulation(b"x", md.guid.encode(), None, False, False, False, True,
                                             None, 0, None, cb, fmi3IntermediateUpdateCallback())
    assert inst
    s.dll.fmi3FreeInstance(inst)


def test_fmu_state_round_trips_and_matches_the_fmi2_format():
    need(FMI3_PFC)
    f = initialized()
    vin = [f.vrs["setpoint"], f.vrs["position"]]
    f.s.setFloat64(vin, [50.0, 1.0])
    f.s.doStep(0.0, TS)
    state = f.s.getFMUState()
    data = f.s.serializeFMUState(state)
    assert data[:8] == b"FMI2SLV1"
    us = []
    for k in range(1, 20):
        f.s.doStep(k * TS, TS)
        us.append(f.s.getFloat64([f.vrs["u"]])[0])
    restored = f.s.deserializeFMUState(data)
    f.s.setFMUState(restored)
    again = []
    for k in range(1, 20):
        f.s.doStep(k * TS, TS)
        again.append(f.s.getFloat64([f.vrs["u"]])[0])
    assert bits(again) == bits(us)
    f.s.freeFMUState(state)
    f.s.freeFMUState(restored)
    f.close()


def test_hostile_fmu_state_bytes_are_refused_and_change_nothing():
    need(FMI3_PFC)
    f = initialized()
    f.s.setFloat64([f.vrs["setpoint"]], [30.0])
    f.s.doStep(0.0, TS)
    state = f.s.getFMUState()
    data = bytearray(f.s.serializeFMUState(state))
    before = f.s.getFloat64([f.vrs["u"], f.vrs["x_hat"]], 9)
    hostile = [bytes(data[:n]) for n in (0, 1, 8, len(data) // 2, len(data) - 1)]
    for i in range(0, len(data), max(1, len(data) // 40)):
        flipped = bytearray(data)
        flipped[i] ^= 0x5A
        hostile.append(bytes(flipped))
    for h in hostile:
        buf = ctypes.create_string_buffer(h, size=max(1, len(h)))
        out = ctypes.c_void_p()
        status = f.call("DeserializeFMUState", ctypes.cast(buf, ctypes.POINTER(ctypes.c_uint8)),
                        len(h), byref(out))
        assert status == ERROR and not out.value, f"{len(h)} bytes accepted"
        assert f.errors(), "a refusal must be explained"
    assert f.s.getFloat64([f.vrs["u"], f.vrs["x_hat"]], 9) == before
    f.s.freeFMUState(state)
    f.close()


# ---------------------------------------------------------------- pfc fmu --fmi-version 3



def pfc_fmu_command(*args):
    import pathlib
    import subprocess
    root = pathlib.Path(__file__).resolve().parents[2]
    return subprocess.run(["cargo", "run", "-q", "-p", "pfc-cli", "--", "fmu", *map(str, args)],
                          cwd=root, capture_output=True, text=True, timeout=600)


def test_pfc_fmu_writes_an_fmi3_fmu_whose_binary_reads_the_start_values(tmp_path):
    need(FMI3_PFC, FMI3_IPA)
    params = tmp_path / "params.toml"
    params.write_text(PARAMS)
    out = tmp_path / "Mine.fmu"
    done = pfc_fmu_command("--params", params, "-o", out, "--fmi-version", "3", "--base", FMI3_PFC.path)
    assert done.returncode == 0, done.stderr
    assert "FMI 3.0, instantiationToken" in done.stdout, done.stdout
    assert validate_fmu(str(out)) == []
    assert read_model_description(str(out)).guid == read_model_description(str(FMI3_PFC.path)).guid
    mine = Fmu3(out, "mine")
    mine.s.enterInitializationMode(startTime=0.0)
    v = mine.vrs
    assert mine.s.getFloat64([v["alpha"], v["observer_pole"], v["u_min"], v["u_max"]]) == [0.95, 0.25, -250.0, 300.0]
    assert mine.s.getInt32([v["coincidence_horizon"]]) == [5]
    assert mine.s.getInt64([v["observer"]]) == [1]
    assert mine.s.getBoolean([v["offset_free"]]) == [True]
    assert mine.s.getFloat64([v["a"]], 8)[:3] == [-1.932, 1.092, -0.1577]
    mine.s.exitInitializationMode()
    # The same loop as the base FMU with those parameters set.
    base = Fmu3(FMI3_PFC.path, "base")
    base.s.enterInitializationMode(startTime=0.0)
    base.s.setFloat64([v["alpha"], v["observer_pole"], v["u_min"], v["u_max"]], [0.95, 0.25, -250.0, 300.0])
    base.s.setInt32([v["coincidence_horizon"]], [5])
    base.s.setInt64([v["observer"]], [1])
    base.s.setBoolean([v["offset_free"]], [True])
    base.s.exitInitializationMode()
    runs = []
    for f in (mine, base):
        plant, us = ArxPlant(), []
        for k in range(500):
            y = plant.output()
            f.s.setFloat64([v["setpoint"], v["position"]], [100.0, y])
            f.s.doStep(k * TS, TS)
            us.append(f.s.getFloat64([v["u"]])[0])
            plant.advance(us[-1])
        runs.append(bits(us))
        f.close()
    assert runs[0] == runs[1]


def test_pfc_fmu_refuses_a_base_of_the_other_fmi_version(tmp_path):
    need(FMI3_PFC)
    params = tmp_path / "params.toml"
    params.write_text(PARAMS)
    done = pfc_fmu_command("--params", params, "-o", tmp_path / "x.fmu", "--fmi-version", "2",
                           "--base", FMI3_PFC.path)
    assert done.returncode != 0 and "FMI 3.0 FMU" in done.stderr, done.stderr
    assert not (tmp_path / "x.fmu").exists()


def test_fmi3_only_calls_are_logged_in_log_calls():
    need(FMI3_PFC)
    from pfc_testing.fmi import Slave, open_fmu
    with Slave(open_fmu(FMI3_PFC.path), logging_on=True, event_mode_used=True) as s:
        s.init()
        s.s.s.enterStepMode()
        s.s.doStep(0.0, TS)
        calls = [m.message for m in s.log if m.category == "logCalls"]
        for function in ("fmi3EnterInitializationMode", "fmi3ExitInitializationMode",
                         "fmi3EnterStepMode", "fmi3DoStep"):
            assert function in calls, calls
        assert not [c for c in calls if c.startswith("fmi2")], calls


# ---------------------------------------------------------------- the FMI 3 state table

STATES = ["Instantiated", "InitializationMode", "EventMode", "StepMode", "Terminated"]


def in_state(state):
    """A new instance (eventModeUsed) driven into `state`."""
    f = Fmu3(FMI3_PFC.path, event_mode=True)
    if state != "Instantiated":
        f.s.enterInitializationMode(startTime=0.0)
    if state in ("EventMode", "StepMode", "Terminated"):
        f.s.exitInitializationMode()
    if state == "StepMode":
        f.s.enterStepMode()
    if state == "Terminated":
        f.s.terminate()
    return f


def calls(f):
    """Each call of the table with valid arguments: name -> a function making it."""
    b = [fmi3Boolean() for _ in range(5)]
    t = fmi3Float64()
    vr = vr_array([f.vrs["u"]])
    out = (ctypes.c_double * 1)()
    inp = vr_array([f.vrs["setpoint"]])
    one = (ctypes.c_double * 1)(1.0)
    return {
        "EnterInitializationMode": lambda: f.call("EnterInitializationMode", False, fmi3Float64(0.0),
                                                  fmi3Float64(0.0), False, fmi3Float64(0.0)),
        "ExitInitializationMode": lambda: f.call("ExitInitializationMode"),
        "EnterEventMode": lambda: f.call("EnterEventMode"),
        "UpdateDiscreteStates": lambda: f.call("UpdateDiscreteStates", *[byref(x) for x in b], byref(t)),
        "EnterStepMode": lambda: f.call("EnterStepMode"),
        "DoStep": lambda: f.call("DoStep", fmi3Float64(0.0), fmi3Float64(TS), True,
                                 *[byref(x) for x in b[:3]], byref(t)),
        "Terminate": lambda: f.call("Terminate"),
        "GetFloat64": lambda: f.call("GetFloat64", vr, 1, out, 1),
        "SetFloat64": lambda: f.call("SetFloat64", inp, 1, one, 1),
        "GetFMUState": lambda: f.call("GetFMUState", byref(ctypes.c_void_p())),
        "Reset": lambda: f.call("Reset"),
    }


# The FMI 3.0 Co-Simulation state machine, written out here: where each call is legal.
LEGAL = {
    "EnterInitializationMode": {"Instantiated"},
    "ExitInitializationMode": {"InitializationMode"},
    "EnterEventMode": {"StepMode"},
    "UpdateDiscreteStates": {"EventMode"},
    "EnterStepMode": {"EventMode"},
    "DoStep": {"StepMode"},
    "Terminate": {"EventMode", "StepMode"},
    "GetFloat64": {"InitializationMode", "EventMode", "StepMode", "Terminated"},
    "SetFloat64": {"Instantiated", "InitializationMode", "EventMode", "StepMode"},
    "GetFMUState": set(STATES),
    "Reset": set(STATES),
}


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("call", sorted(LEGAL))
def test_fmi3_state_table(state, call):
    need(FMI3_PFC)
    f = in_state(state)
    status = calls(f)[call]()
    illegal = [m for m in f.errors() if "illegal call sequence" in m]
    if state in LEGAL[call]:
        assert status in (OK, WARNING) and not illegal, (status, f.log)
    else:
        assert status == ERROR and illegal and f"fmi3{call}" in illegal[0], (status, f.log)
        assert f"state {state}" in illegal[0], f.log
    f.close()
