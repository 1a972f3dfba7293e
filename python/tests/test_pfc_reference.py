"""The FMU's outputs sample by sample against an independent NumPy implementation of the
controller (pfc_testing.reference): u, the state estimate and the position estimate after
every fmi2DoStep with h = Ts equal those of one reference update per step."""

import pytest

from pfc_testing.fmi import Slave
from pfc_testing.loop import OUTPUTS, closed_loop
from pfc_testing.plant import PAPER_A, PAPER_B, ArxPlant
from pfc_testing.reference import FULL_ORDER, REDUCED_ORDER, ReferencePfc

ATOL = 1e-8  # on u (|u| <= 315) and on the estimates; float rounding only


def reference_loop(samples, r=100.0, **kw):
    ref = ReferencePfc(PAPER_A, PAPER_B, **kw)
    plant = ArxPlant()
    ys, rec = [], {n: [] for n in OUTPUTS}
    for _ in range(samples):
        y = plant.output()
        ys.append(y)
        u = ref.update(r, y)
        rec["u"].append(u)
        rec["position_estimate"].append(ref.x_hat[0])
        for i in range(8):
            rec[f"x_hat[{i+1}]"].append(ref.x_hat[i] if i < len(ref.x_hat) else 0.0)
        plant.advance(u)
    return ys, rec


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
