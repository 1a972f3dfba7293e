"""Controller-specific parameter handling: fixed vs tunable after initialization, and
invalid configurations refused at fmi2ExitInitializationMode with a message naming the
parameter (the instance stays in initialization mode so the value can be corrected)."""

import math

import pytest

from pfc_testing.fmi import Slave, assert_refused, same_bits
from pfc_testing.loop import closed_loop
from pfc_testing.metrics import step_info
from pfc_testing.plant import TS

SAMPLES = 300


@pytest.mark.parametrize("name,value", [("observer_pole", 0.2), ("a[1]", -1.9), ("b[1]", 0.002),
                                        ("sample_period", 0.02)])
def test_fixed_real_parameter_after_initialization_is_refused_and_unchanged(pfc, name, value):
    with Slave(pfc) as s:
        s.init()
        _, ref = closed_loop(s, 50)
        before = s.real(name)
        errors = assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr(name)], [value])
        assert any(name in m.message and "fixed" in m.message for m in errors), s.log_text()
        assert s.real(name) == before


@pytest.mark.parametrize("name,value", [("observer", 1), ("coincidence_horizon", 3)])
def test_fixed_integer_parameter_after_initialization_is_refused_and_unchanged(pfc, name, value):
    with Slave(pfc) as s:
        s.init()
        before = s.integer(name)
        errors = assert_refused(s, "fmi2SetInteger", s.s.setInteger, [pfc.vr(name)], [value])
        assert any(name in m.message for m in errors), s.log_text()
        assert s.integer(name) == before
        assert s.integer("coincidence_horizon_used") == 8


def test_alpha_is_tunable_after_initialization_and_changes_the_response(pfc):
    with Slave(pfc, name="fixed") as s:
        s.init()
        ys_a, base = closed_loop(s, SAMPLES)
    switched = []

    with Slave(pfc, name="tuned") as s:
        s.init()

        def retune(k):
            if k == 20:
                s.s.setReal([pfc.vr("alpha")], [0.99])
                switched.append(s.real("alpha"))

        ys_b, tuned = closed_loop(s, SAMPLES, on_step=retune)
    assert switched == [0.99]
    assert same_bits(tuned["u"][:20], base["u"][:20])
    assert tuned["u"][20] != base["u"][20], "alpha changed but u did not"
    # a slower reference trajectory: the tuned loop lags behind
    assert ys_b[150] < ys_a[150] - 1.0


def test_alpha_set_after_initialization_equals_alpha_set_during_it(pfc):
    with Slave(pfc) as s:
        s.init(reals={"alpha": 0.97})
        _, a = closed_loop(s, SAMPLES)
    with Slave(pfc) as s:
        s.init()
        s.s.setReal([pfc.vr("alpha")], [0.97])
        _, b = closed_loop(s, SAMPLES)
    assert same_bits(a["u"], b["u"])


def test_input_limits_are_tunable_after_initialization(pfc):
    with Slave(pfc) as s:
        s.init()
        ys, rec = closed_loop(s, SAMPLES, on_step=lambda k: k == 10 and s.set(reals={"u_max": 200.0}))
        assert s.real("u_max") == 200.0
    assert max(rec["u"][:10]) == 315.0
    assert max(rec["u"][10:]) == 200.0


@pytest.mark.parametrize("bad", [1.5, 0.0, -0.1], ids=["1.5", "0", "-0.1"])
def test_invalid_alpha_after_initialization_is_refused_and_changes_nothing(pfc, bad):
    with Slave(pfc, name="ref") as s:
        s.init()
        _, ref = closed_loop(s, SAMPLES)
    with Slave(pfc) as s:
        s.init()

        def poke(k):
            if k == 30:
                errors = assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr("alpha")], [bad])
                assert any("alpha" in m.message for m in errors), s.log_text()
                assert s.real("alpha") == 0.9

        _, got = closed_loop(s, SAMPLES, on_step=poke)
    assert same_bits(got["u"], ref["u"])


def test_refused_tunable_change_also_drops_the_inputs_of_the_same_call(pfc):
    """instance.rs: if any value of a set call is refused, nothing is written."""
    with Slave(pfc) as s:
        s.init()
        s.set(reals={"setpoint": 10.0, "position": 1.0})
        assert_refused(s, "fmi2SetReal", s.s.setReal,
                       [pfc.vr("setpoint"), pfc.vr("alpha")], [50.0, 2.0])
        assert s.reals(["setpoint", "position", "alpha"]) == [10.0, 1.0, 0.9]
        assert_refused(s, "fmi2SetReal", s.s.setReal,
                       [pfc.vr("u_min"), pfc.vr("u_max")], [100.0, 50.0])
        assert s.reals(["u_min", "u_max"]) == [-315.0, 315.0]


INVALID_CONFIGS = [
    # (what is set, names that must appear in the message, the fix). Only combinations: a
    # value invalid on its own is refused by the setter (test_pfc_setter_ranges.py).
    ({"u_min": 315.0}, ["u_min", "u_max"], {"u_min": -315.0}),
    ({"u_min": 400.0}, ["u_min", "u_max"], {"u_min": -315.0}),
    ({"u_max": -400.0}, ["u_min", "u_max"], {"u_max": 315.0}),
    ({f"a[{i}]": 0.0 for i in (1, 2, 3)} | {f"b[{i}]": 0.0 for i in (1, 2, 3)}, ["a[", "b["],
     {"a[1]": -1.932, "a[2]": 1.092, "a[3]": -0.1577, "b[1]": 0.001269, "b[2]": 0.0004517,
      "b[3]": -0.0003498}),
]


@pytest.mark.parametrize("bad,names,fix", INVALID_CONFIGS,
                         ids=["u_min=u_max", "u_min>u_max", "u_max<u_min", "empty model"])
def test_invalid_configuration_is_refused_at_exit_and_can_be_corrected(pfc, bad, names, fix):
    with Slave(pfc) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        s.set(reals=bad)  # accepted: the combination is checked as a whole at exit
        errors = assert_refused(s, "fmi2ExitInitializationMode", s.s.exitInitializationMode)
        for n in names:
            assert any(n in m.message for m in errors), f"message does not name {n}:\n{s.log_text()}"
        # still in initialization mode: stepping is illegal, parameters can be corrected
        assert_refused(s, "fmi2DoStep", s.s.doStep, 0.0, TS)
        s.set(reals=fix)
        s.s.exitInitializationMode()
        ys, rec = closed_loop(s, 2001)
        assert abs(step_info(ys, TS, 100.0).sse) < 0.01


def test_invalid_configuration_set_before_initialization_mode(pfc):
    """Set while instantiated (before fmi2EnterInitializationMode)."""
    with Slave(pfc) as s:
        s.set(reals={"u_min": 400.0})
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        errors = assert_refused(s, "fmi2ExitInitializationMode", s.s.exitInitializationMode)
        assert any("u_min" in m.message for m in errors)
        s.set(reals={"u_min": -315.0})
        s.s.exitInitializationMode()


@pytest.mark.parametrize("name,value", [("observer", 0), ("observer", 3), ("coincidence_horizon", -1)])
def test_out_of_range_integer_parameters_are_refused_by_set(pfc, name, value):
    with Slave(pfc) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        before = s.integer(name)
        errors = assert_refused(s, "fmi2SetInteger", s.s.setInteger, [pfc.vr(name)], [value])
        assert any(name in m.message for m in errors)
        assert s.integer(name) == before


def test_non_finite_parameter_is_refused_by_set(pfc):
    with Slave(pfc) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        for name in ("alpha", "observer_pole", "a[1]", "u_max"):
            before = s.real(name)
            for bad in (math.nan, math.inf):
                errors = assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr(name)], [bad])
                assert any(name in m.message for m in errors)
                assert s.real(name) == before


def test_coincidence_horizon_used_follows_the_parameter(pfc):
    with Slave(pfc) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        assert s.integer("coincidence_horizon_used") == 8
        s.set(integers={"coincidence_horizon": 5})
        assert s.integer("coincidence_horizon_used") == 5
        s.set(integers={"coincidence_horizon": 0})  # automatic
        n1 = s.integer("coincidence_horizon_used")
        assert n1 > 1, "the automatic choice must reject the ringing n1 = 1 (docs/paper-errata.md §4)"
        s.s.exitInitializationMode()
        assert s.integer("coincidence_horizon_used") == n1
        assert s.integer("coincidence_horizon") == 0
        ys, rec = closed_loop(s, 2001)
        # no ringing: the input never changes sign during the step
        assert min(rec["u"]) >= 0.0, min(rec["u"])
