"""Non-finite setpoint or position in the middle of the closed loop: refused with a message
naming the input; the stored value and every later output are as if the call had not
been made."""

import math

import pytest

from pfc_testing.fmi import Slave, assert_refused, same_bits
from pfc_testing.loop import OUTPUTS, closed_loop
from pfc_testing.plant import ArxPlant

SAMPLES = 400
AT = 120


def reference_run(pfc):
    with Slave(pfc, name="ref") as s:
        s.init()
        return closed_loop(s, SAMPLES, outputs=OUTPUTS)


@pytest.mark.parametrize("name", ["setpoint", "position"])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
def test_non_finite_input_in_the_loop_is_refused(pfc, name, bad):
    ys_ref, ref = reference_run(pfc)
    with Slave(pfc) as s:
        s.init()
        plant = ArxPlant()
        ys1, first = closed_loop(s, AT, outputs=OUTPUTS, plant=plant)
        stored = s.reals(["setpoint", "position"])
        outs = s.reals(OUTPUTS)
        errors = assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr(name)], [bad])
        assert any(name in m.message for m in errors), s.log_text()
        assert same_bits(s.reals(["setpoint", "position"]), stored)
        assert same_bits(s.reals(OUTPUTS), outs)
        # one step with the held (last accepted) inputs, as a master would do after the error
        ys2, rest = closed_loop(s, SAMPLES - AT, outputs=OUTPUTS, plant=plant, first=AT)
    for n in OUTPUTS:
        assert same_bits(first[n] + rest[n], ref[n]), n
    assert same_bits(ys1 + ys2, ys_ref)


def test_non_finite_value_among_valid_ones_writes_nothing(pfc):
    with Slave(pfc) as s:
        s.init()
        s.set(reals={"setpoint": 10.0, "position": 2.0})
        assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr("setpoint"), pfc.vr("position")],
                       [50.0, math.nan])
        assert s.reals(["setpoint", "position"]) == [10.0, 2.0]


@pytest.mark.parametrize("name", ["setpoint", "position"])
def test_non_finite_input_is_refused_before_initialization_too(pfc, name):
    with Slave(pfc) as s:
        assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr(name)], [math.nan])  # instantiated
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr(name)], [math.inf])
        assert s.real(name) == 0.0


def test_refused_value_in_initialization_mode_writes_nothing(pfc):
    with Slave(pfc) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        assert_refused(s, "fmi2SetReal", s.s.setReal,
                       [pfc.vr("alpha"), pfc.vr("setpoint"), pfc.vr("position")], [0.95, 7.0, math.inf])
        assert s.reals(["alpha", "setpoint", "position"]) == [0.9, 0.0, 0.0]
        assert_refused(s, "fmi2SetInteger", s.s.setInteger,
                       [pfc.vr("coincidence_horizon"), pfc.vr("observer")], [4, 9])
        assert [s.integer("coincidence_horizon"), s.integer("observer")] == [8, 2]
