"""Calls a careful master would not make: NULL arguments, functions the FMU does not
provide, status queries. Each is refused with fmi2Error and a message (or, without an
instance to log to, just the status) -- never a crash."""

from ctypes import byref, c_double, c_int, c_size_t, c_uint, c_void_p

import fmpy.fmi2 as fmi2
import pytest

from pfc_testing.fmi import Slave, assert_refused, call_status, same_bits
from pfc_testing.loop import closed_loop
from pfc_testing.plant import TS


@pytest.fixture
def running(pfc):
    s = Slave(pfc)
    s.init()
    closed_loop(s, 5)
    yield s
    s.free()


def test_null_arguments_are_refused(running):
    s = running
    c = s.s.component
    vr = (c_uint * 1)(s.fmu.vr("u"))
    st = s.s.getFMUstate()
    cases = [
        ("fmi2GetReal", s.s.fmi2GetReal, (c, None, 1, (c_double * 1)())),
        ("fmi2GetReal", s.s.fmi2GetReal, (c, vr, 1, None)),
        ("fmi2SetReal", s.s.fmi2SetReal, (c, None, 1, (c_double * 1)(1.0))),
        ("fmi2GetFMUstate", s.s.fmi2GetFMUstate, (c, None)),
        ("fmi2SetDebugLogging", s.s.fmi2SetDebugLogging, (c, 1, 1, None)),
        ("fmi2SerializedFMUstateSize", s.s.fmi2SerializedFMUstateSize, (c, st, None)),
        ("fmi2DeSerializeFMUstate", s.s.fmi2DeSerializeFMUstate, (c, None, 10, byref(c_void_p()))),
    ]
    for fname, fn, args in cases:
        errors = assert_refused(s, fname, fn, *args)
        assert any("NULL" in m.message for m in errors), (fname, s.log_text())
    s.s.getReal([s.fmu.vr("u")])  # zero-length and valid calls still work
    s.s.fmi2GetReal(c, None, 0, None)
    s.s.freeFMUstate(st)


def test_serialize_into_a_too_small_buffer_is_refused(running):
    s = running
    st = s.s.getFMUstate()
    size = c_size_t()
    s.s.fmi2SerializedFMUstateSize(s.s.component, st, byref(size))
    buf = (fmi2.fmi2Byte * size.value)()
    errors = assert_refused(s, "fmi2SerializeFMUstate", s.s.fmi2SerializeFMUstate, s.s.component, st,
                            buf, size.value - 1)
    assert any(str(size.value) in m.message for m in errors)
    s.s.fmi2SerializeFMUstate(s.s.component, st, buf, size.value)
    assert bytes(buf) == s.s.serializeFMUstate(st)
    s.s.freeFMUstate(st)


def test_null_component_gives_an_error_status(pfc):
    with Slave(pfc) as s:
        for name, args in [("fmi2DoStep", (None, 0.0, TS, 1)), ("fmi2Terminate", (None,)),
                           ("fmi2Reset", (None,)), ("fmi2GetReal", (None, None, 0, None))]:
            assert call_status(getattr(s.s, name), *args) == fmi2.fmi2Error, name
        s.s.fmi2FreeInstance(None)  # a no-op


def test_functions_the_fmu_does_not_provide_are_refused(running):
    s = running
    c = s.s.component
    vr = (c_uint * 1)(s.fmu.vr("u"))
    vk = (c_uint * 1)(s.fmu.vr("position"))
    one = (c_double * 1)(1.0)
    out = (c_double * 1)()
    order = (c_int * 1)(1)
    assert_refused(s, "fmi2GetDirectionalDerivative", s.s.fmi2GetDirectionalDerivative, c, vr, 1, vk, 1, one, out)
    assert_refused(s, "fmi2SetRealInputDerivatives", s.s.fmi2SetRealInputDerivatives, c, vk, 1, order, one)
    assert_refused(s, "fmi2GetRealOutputDerivatives", s.s.fmi2GetRealOutputDerivatives, c, vr, 1, order, out)
    closed_loop(s, 2, first=5)


def test_status_queries(running):
    s = running
    assert s.s.getRealStatus(fmi2.fmi2LastSuccessfulTime) == pytest.approx(5 * TS, abs=1e-15)
    assert s.s.getBooleanStatus(fmi2.fmi2Terminated) is False
    assert_refused(s, "fmi2GetStatus", s.s.getStatus, fmi2.fmi2DoStepStatus)
    assert_refused(s, "fmi2GetIntegerStatus", s.s.getIntegerStatus, fmi2.fmi2LastSuccessfulTime)
    assert_refused(s, "fmi2GetStringStatus", s.s.getStringStatus, fmi2.fmi2PendingStatus)
    assert_refused(s, "fmi2GetRealStatus", s.s.getRealStatus, fmi2.fmi2DoStepStatus)
    assert_refused(s, "fmi2GetBooleanStatus", s.s.getBooleanStatus, fmi2.fmi2LastSuccessfulTime)


def test_status_queries_before_initialization_are_refused(pfc):
    with Slave(pfc) as s:
        assert_refused(s, "fmi2GetRealStatus", s.s.getRealStatus, fmi2.fmi2LastSuccessfulTime)


def test_fmu_state_survives_reset(pfc):
    with Slave(pfc) as s:
        s.init()
        from pfc_testing.plant import ArxPlant
        import copy

        plant = ArxPlant()
        closed_loop(s, 40, plant=plant)
        st = s.s.getFMUstate()
        saved = copy.deepcopy(plant)
        _, a = closed_loop(s, 100, plant=plant, first=40)
        s.s.reset()
        s.s.setFMUstate(st)  # "FMU states handed out stay valid"
        _, b = closed_loop(s, 100, plant=saved, first=40)
        assert same_bits(a["u"], b["u"])
        s.s.freeFMUstate(st)


def test_types_platform_and_version(pfc):
    with Slave(pfc) as s:
        assert s.s.getTypesPlatform() == "default"
        assert s.s.getVersion() == "2.0"
