"""The suite's own Python pieces (metrics, plant, reference), checked against textbook
facts so the FMU tests rest on something: these need no FMU."""

import math

import numpy as np
import pytest

from pfc_testing.fmi import names_function
from pfc_testing.metrics import step_info
from pfc_testing.plant import PAPER_A, PAPER_B, ArxPlant


def test_first_order_lag_has_textbook_rise_and_settling_time():
    tau, ts = 0.5, 0.001
    y = 1.0 - np.exp(-np.arange(10001) * ts / tau)
    m = step_info(y, ts, 1.0)
    assert m.rise_time == pytest.approx(tau * math.log(9), abs=1e-4)
    assert m.settling_time == pytest.approx(tau * math.log(50), abs=1e-4)
    assert m.overshoot < 1e-12 and abs(m.sse) < 1e-8


def test_overshoot_and_interpolated_rise_time():
    m = step_info([0.0, 50.0, 110.0, 100.0, 100.0], 1.0, 100.0)
    assert m.overshoot == pytest.approx(10.0)
    assert m.rise_time == pytest.approx(1 + 40 / 60 - 0.2)
    # last sample outside the 2 % band is index 2 (10 %), next is inside: interpolated
    assert m.settling_time == pytest.approx(2 + (0.10 - 0.02) / (0.10 - 0.0))


def test_response_at_rest():
    m = step_info([0.0] * 50, 0.01, 100.0)
    assert (m.rise_time, m.settling_time, m.overshoot, m.sse) == (0.0, 0.0, 0.0, 100.0)


def test_arx_plant_has_the_papers_dc_gain_and_delay():
    p = ArxPlant()
    ys = [p.output()]
    for _ in range(3000):
        ys.append(p.advance(1.0))
    assert ys[0] == 0.0 and ys[1] == PAPER_B[0]  # one sample of delay, then b1
    gain = sum(PAPER_B) / (1 + sum(PAPER_A))
    assert gain == pytest.approx(0.596, abs=5e-4)  # docs/paper-errata.md §1: 0.596 mm per unit of u
    assert ys[-1] == pytest.approx(gain, rel=1e-9)


def test_function_names_in_messages():
    assert names_function("fmi2DoStep: refused", "fmi2DoStep")
    assert names_function("fmi2GetInteger: x", "fmi2GetInteger")
    assert not names_function("fmi2GetRealStatus: x", "fmi2GetReal")
    assert not names_function("fmi2GetReal: x", "fmi2SetReal")
    assert not names_function("fmi2DoStep: x", "fmi2Terminate")
