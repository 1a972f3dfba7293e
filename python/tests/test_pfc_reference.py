"""The FMU's outputs sample by sample against an independent NumPy implementation of the
controller (pfc_testing.reference): u, the state estimate and the position estimate after
every fmi2DoStep with h = Ts equal those of one reference update per step."""

import pytest

from pfc_testing.fmi import Slave
from pfc_testing.loop import OUTPUTS, closed_loop
from pfc_testing.plant import PAPER_A, PAPER_B, ArxPlant
from pfc_testing.reference import (FULL_ORDER, REDUCED_ORDER, ReferenceOffsetFreePfc, ReferencePfc,
                                    run_loop)

ATOL = 1e-8  # on u (|u| <= 315) and on the estimates; float rounding only


def reference_loop(samples, r=100.0, **kw):
    return run_loop(ReferencePfc(PAPER_A, PAPER_B, **kw), samples, r)


CASES = [
    # (alpha, observer, pole, n1, u limit)
    (0.90, REDUCED_ORDER, 0.5, 8, 315.0),
    (0.90, FULL_ORDER, 0.5, 8, 315.0),
    (0.97, FULL_ORDER, 0.0, 8, 315.0),
    (0.95, REDUCED_ORDER, 0.8, 5, 1e6),  # unconstrained
    (0.99, FULL_ORDER, 0.3, 12, 100.0),
]


@pytest.mark.parametrize("alpha,observer,pole,n1,limit", CASES)
def test_fmu_matches_the_reference_controller_every_sample(pfc, alpha, observer, pole, n1, limit):
    samples = 600
    with Slave(pfc) as s:
        s.init(reals={"alpha": alpha, "observer_pole": pole, "u_min": -limit, "u_max": limit},
               integers={"observer": observer, "coincidence_horizon": n1})
        ys, got = closed_loop(s, samples, outputs=OUTPUTS)
    ys_ref, want = reference_loop(samples, alpha=alpha, observer=observer, pole=pole, n1=n1,
                                  u_min=-limit, u_max=limit)
    assert max(abs(u) for u in want["u"]) > 1.0  # the loop does something
    for name in OUTPUTS:
        worst = max(abs(a - b) for a, b in zip(got[name], want[name]))
        k = max(range(samples), key=lambda i: abs(got[name][i] - want[name][i]))
        assert worst <= ATOL, f"{name}: differs by {worst} at sample {k}: {got[name][k]} vs {want[name][k]}"
    for i in range(4, 9):  # past the model order
        assert all(v == 0.0 for v in got[f"x_hat[{i}]"]), f"x_hat[{i}] non-zero"


# -- offset-free mode: the augmented observers of pfc_testing.reference ------------------

class DeadBandPlant(ArxPlant):
    """The ARX plant behind a dead band of `width` on u (a mismatch the model lacks)."""

    def __init__(self, width, **kw):
        super().__init__(**kw)
        self.width = width

    def advance(self, u):
        w = self.width
        return super().advance(0.0 if abs(u) <= w else u - w * (1 if u > 0 else -1))


def gain_plant(factor):
    return ArxPlant(b=[b * factor for b in PAPER_B])


OFFSET_FREE_OUTPUTS = OUTPUTS + ("disturbance_estimate",)

OFFSET_FREE_CASES = [
    # (id, alpha, observer, pole, n1, u limit, plant factory)
    ("nominal-reduced", 0.90, REDUCED_ORDER, 0.5, 8, 315.0, ArxPlant),
    ("gain0.7-reduced", 0.90, REDUCED_ORDER, 0.5, 8, 315.0, lambda: gain_plant(0.7)),
    ("gain1.3-full", 0.95, FULL_ORDER, 0.5, 8, 315.0, lambda: gain_plant(1.3)),
    ("gain0.7-full-pole0.3", 0.97, FULL_ORDER, 0.3, 8, 315.0, lambda: gain_plant(0.7)),
    ("deadband10-reduced-pole0.8", 0.95, REDUCED_ORDER, 0.8, 8, 315.0, lambda: DeadBandPlant(10.0)),
    ("deadband20-full-n1=5-limit250", 0.90, FULL_ORDER, 0.6, 5, 250.0, lambda: DeadBandPlant(20.0)),
]


def offset_free_reference_loop(samples, plant, r=100.0, **kw):
    return run_loop(ReferenceOffsetFreePfc(PAPER_A, PAPER_B, **kw), samples, r, plant,
                    OFFSET_FREE_OUTPUTS)


@pytest.mark.parametrize("case", OFFSET_FREE_CASES, ids=[c[0] for c in OFFSET_FREE_CASES])
def test_offset_free_fmu_matches_the_reference_every_sample(pfc, case):
    _, alpha, observer, pole, n1, limit, make_plant = case
    samples = 1500
    with Slave(pfc) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        s.set(reals={"alpha": alpha, "observer_pole": pole, "u_min": -limit, "u_max": limit},
              integers={"observer": observer, "coincidence_horizon": n1})
        s.s.setBoolean([pfc.vr("offset_free")], [True])
        s.s.exitInitializationMode()
        ys, got = closed_loop(s, samples, plant=make_plant(), outputs=OFFSET_FREE_OUTPUTS)
    ys_ref, want = offset_free_reference_loop(samples, make_plant(), alpha=alpha,
                                              observer=observer, pole=pole, n1=n1,
                                              u_min=-limit, u_max=limit)
    for name in OFFSET_FREE_OUTPUTS:
        worst = max(abs(a - b) for a, b in zip(got[name], want[name]))
        k = max(range(samples), key=lambda i: abs(got[name][i] - want[name][i]))
        assert worst <= 1e-7, f"{name}: differs by {worst} at sample {k}: {got[name][k]} vs {want[name][k]}"
    assert abs(ys[-1] - 100.0) < 1e-3, f"offset remains: y = {ys[-1]}"


@pytest.mark.parametrize("observer", [REDUCED_ORDER, FULL_ORDER], ids=["reduced", "full"])
@pytest.mark.parametrize("factor", [0.7, 1.3])
def test_reference_disturbance_estimate_settles_at_the_hand_value(observer, factor):
    """A check of the reference itself: with the plant's gain off by `factor`, holding
    y = r = 100 mm takes u = r / (factor G), and the model y = G (u + d) then needs
    d = r / G - u = (r / G) (1 - 1 / factor), G = B(1) / A(1) = 0.596."""
    dc_gain = sum(PAPER_B) / (1.0 + sum(PAPER_A))
    _, rec = offset_free_reference_loop(3000, gain_plant(factor), observer=observer)
    want = 100.0 / dc_gain * (1.0 - 1.0 / factor)
    assert abs(rec["disturbance_estimate"][-1] - want) < 1e-6, (rec["disturbance_estimate"][-1], want)
    assert abs(rec["u"][-1] - 100.0 / (factor * dc_gain)) < 1e-6
