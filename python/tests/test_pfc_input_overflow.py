"""Finite inputs so large that the controller update overflows f64 (setpoint = 1e308,
position = -1e308): fmi2DoStep is refused (fmi2Error) with a message naming the inputs and
their values, the instance changes nothing (time, outputs, state), and once sane inputs are
set the repeated step continues exactly as from the state before the huge inputs."""

import pytest
from fmpy import fmi2

from pfc_testing.fmi import Slave, assert_refused, same_bits
from pfc_testing.loop import OUTPUTS, closed_loop
from pfc_testing.plant import TS, ArxPlant

LAST_SUCCESSFUL_TIME = 2


def sane_loop(s, samples, t0):
    """`samples` closed-loop samples from t0 with a fresh ARX plant; u after each."""
    plant = ArxPlant()
    vin = [s.fmu.vr("setpoint"), s.fmu.vr("position")]
    vu = [s.fmu.vr("u")]
    us = []
    for k in range(samples):
        s.s.setReal(vin, [50.0, plant.output()])
        s.s.doStep(t0 + k * TS, TS)
        u = s.s.getReal(vu)[0]
        us.append(u)
        plant.advance(u)
    return us


@pytest.mark.parametrize("setpoint, position",
                         [("1e308", "-1e308"), ("100", "-1e308"), ("1e308", "1")])
def test_an_overflowing_update_refuses_the_step_and_changes_nothing(pfc, setpoint, position):
    """The values as the message writes them, parsed as the master's inputs."""
    setpoint_text, position_text = setpoint, position
    setpoint, position = float(setpoint), float(position)
    with Slave(pfc, name="overflow") as s:
        s.init()
        closed_loop(s, 40)
        t = s.s.getRealStatus(LAST_SUCCESSFUL_TIME)
        before = s.s.getFMUstate()
        outputs = s.reals(OUTPUTS)
        s.s.setReal([pfc.vr("setpoint"), pfc.vr("position")], [setpoint, position])
        errors = assert_refused(s, "fmi2DoStep", s.s.doStep, t, TS)
        text = " ".join(m.message for m in errors)
        assert f"setpoint = {setpoint_text} mm" in text, text
        assert f"position = {position_text} mm" in text, text
        assert s.s.getRealStatus(LAST_SUCCESSFUL_TIME) == t, "the communication point stays"
        assert same_bits(s.reals(OUTPUTS), outputs), "the outputs stay"
        # A longer step is refused as a whole too.
        assert_refused(s, "fmi2DoStep", s.s.doStep, t, 3 * TS)
        assert same_bits(s.reals(OUTPUTS), outputs)

        # Recovery: the same sane inputs from the same time give bit for bit the u
        # sequence of the state before the huge inputs were set.
        recovered = sane_loop(s, 300, t)
        s.s.setFMUstate(before)
        assert s.s.getRealStatus(LAST_SUCCESSFUL_TIME) == t
        assert same_bits(recovered, sane_loop(s, 300, t))
        s.s.freeFMUstate(before)


def test_large_inputs_the_controller_can_compute_are_accepted(pfc):
    """The line is f64 overflow, not a plausibility range: 1e300 mm saturates u."""
    with Slave(pfc, name="large") as s:
        s.init()
        s.s.setReal([pfc.vr("setpoint"), pfc.vr("position")], [1e300, 0.0])
        assert s.s.fmi2DoStep(s.s.component, 0.0, TS, fmi2.fmi2True) == fmi2.fmi2OK
        assert s.real("u") == 315.0
        assert not s.errors(), s.log_text()
