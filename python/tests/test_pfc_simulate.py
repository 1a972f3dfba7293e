"""fmpy.simulate_fmu on the controller: defaults, and a constant step with start values."""

import fmpy
import numpy as np
import pytest

from pfc_testing.fmus import pfc_fmu_path
from pfc_testing.plant import PAPER_A, PAPER_B
from pfc_testing.reference import ReferencePfc

NAMES = ["u", "position_estimate"] + [f"x_hat[{i}]" for i in range(1, 9)]


def test_simulate_with_defaults_returns_the_controller_outputs(pfc):
    result = fmpy.simulate_fmu(str(pfc.path), output_interval=0.01)
    names = list(result.dtype.names)
    assert names[0] == "time"
    assert names[1:] == [v.name for v in pfc.variables if v.causality == "output"]
    for n in NAMES:
        assert n in names
    assert len(result) == 1001  # DefaultExperiment: 0 .. 10 s
    assert result["time"][0] == 0.0 and result["time"][-1] == pytest.approx(10.0, abs=1e-9)
    for n in NAMES:  # inputs at their start values 0: nothing to do
        assert np.all(result[n] == 0.0), n


def _step_input():
    return np.array([(0.0, 100.0, 0.0), (20.0, 100.0, 0.0)],
                    dtype=[("time", float), ("setpoint", float), ("position", float)])


def test_simulate_a_step_against_a_plant_that_does_not_move(pfc):
    """Setpoint 100, measured position stuck at 0: the first update asks for full input."""
    result = fmpy.simulate_fmu(str(pfc.path), input=_step_input(), output_interval=0.01,
                               stop_time=1.0)
    assert result["u"][0] == 0.0  # before the first step
    assert result["u"][1] == 315.0  # after the update at t = 0, clipped to u_max
    assert np.all(result["position_estimate"][1:] == 0.0)  # reduced order: the measurement


def test_simulate_with_alpha_one_holds_the_actuator_at_rest(pfc):
    result = fmpy.simulate_fmu(str(pfc.path), input=_step_input(), output_interval=0.01,
                               start_values={"alpha": 1.0}, stop_time=2.0)
    assert np.all(result["u"] == 0.0)


def test_simulate_20_s_with_fmpys_default_interval_of_two_samples(pfc):
    """Over 20 s, fmpy's default output interval is 0.02 s = 2 Ts (it doubles the default
    experiment's step until a run has at most 1000 steps; the FMU warns): two updates
    per step, so the step at t = 0 already uses the held inputs twice. Without input limits
    (so that u is not stuck at u_max) each update changes u; output row k must then equal
    the NumPy reference's u after exactly 2k updates with the same held inputs, not after
    k or 3k."""
    limits = {"u_min": -1e9, "u_max": 1e9}
    result = fmpy.simulate_fmu(str(pfc.path), input=_step_input(), start_values=limits,
                               stop_time=20.0)
    t = result["time"]
    assert np.allclose(np.diff(t), 0.02)
    ref = ReferencePfc(PAPER_A, PAPER_B, u_min=-1e9, u_max=1e9)
    after = [0.0] + [ref.update(100.0, 0.0) for _ in range(120)]  # u after j updates
    assert after[1] != after[2] != after[3], after[:4]
    got = result["u"][:60]
    want = np.array([after[2 * k] for k in range(60)])
    assert np.allclose(got, want, rtol=1e-9, atol=1e-9), (got[:4], want[:4], after[:6])


def test_default_path_is_in_the_repository(monkeypatch):
    monkeypatch.delenv("PFC_FMU", raising=False)
    p = pfc_fmu_path()
    assert p.name == "PneumaticPFC.fmu" and p.parent.name == "fmu" and p.parent.parent.name == "target"
    monkeypatch.setenv("PFC_FMU", "/somewhere/else.fmu")
    assert str(pfc_fmu_path()) == "/somewhere/else.fmu"
