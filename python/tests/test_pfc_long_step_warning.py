"""The step-size trap: a communication step longer than sample_period makes the controller
perform several updates with the inputs held. The first such fmi2DoStep of an instance
returns fmi2Warning and logs one logStatusWarning message (how many updates, "step at most
sample_period"); later ones return fmi2OK; fmi2Reset re-arms it. fmpy treats fmi2Warning as
success, so simulate_fmu still runs at h = 2 Ts."""

import fmpy
from fmpy import fmi2

from pfc_testing.fmi import Slave
from pfc_testing.plant import TS


def do_step(s, t, h):
    """fmi2DoStep's status (fmpy's doStep drops it)."""
    return s.s.fmi2DoStep(s.s.component, t, h, fmi2.fmi2True)


def warnings(s):
    return [m for m in s.log if m.category == "logStatusWarning"]


def test_the_first_long_step_warns_once_and_reset_rearms_it(pfc):
    with Slave(pfc, name="long_steps", logging_on=True) as s:
        s.init()
        s.s.setReal([pfc.vr("setpoint"), pfc.vr("position")], [100.0, 0.0])
        assert do_step(s, 0.0, TS) == fmi2.fmi2OK
        assert do_step(s, TS, TS / 2) == fmi2.fmi2OK
        assert do_step(s, 1.5 * TS, TS / 2) == fmi2.fmi2OK
        assert not warnings(s), s.log_text()
        assert do_step(s, 2 * TS, 4 * TS) == fmi2.fmi2Warning
        [w] = warnings(s)
        assert w.status == fmi2.fmi2Warning
        for part in ("fmi2DoStep", "communicationStepSize = 0.04 s", "sample_period = 0.01 s",
                     "performed 4 updates with the inputs held", "step at most sample_period"):
            assert part in w.message, w.message
        assert do_step(s, 6 * TS, 2 * TS) == fmi2.fmi2OK, "once per instance"
        assert len(warnings(s)) == 1
        s.s.reset()
        s.init()
        assert do_step(s, 0.0, 2 * TS) == fmi2.fmi2Warning, "fmi2Reset re-arms the warning"
        assert len(warnings(s)) == 2


def test_without_logging_the_status_still_says_it(pfc):
    with Slave(pfc, name="quiet", logging_on=False) as s:
        s.init()
        assert do_step(s, 0.0, 2 * TS) == fmi2.fmi2Warning
        assert not s.log, s.log_text()


def test_simulate_fmu_runs_at_twice_the_sample_period(pfc):
    result = fmpy.simulate_fmu(str(pfc.path), stop_time=1.0, output_interval=2 * TS,
                               start_values={"alpha": 0.95, "setpoint": 100.0}, output=["u"])
    assert len(result) == 51
    assert result["time"][-1] == 1.0
    assert result["u"][1] == 315.0, "the controller ran: a step to 100 mm saturates u"
