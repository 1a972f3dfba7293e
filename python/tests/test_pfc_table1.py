"""The paper's Table 1 through the FMU: fmpy FMU2Slave as controller, the paper's ARX model
(written out in pfc_testing.plant) as plant, a 0 -> 100 mm step for 20 s (2001 samples).
Metrics by pfc_testing.metrics (MATLAB stepinfo semantics, independent of the Rust core).
Run with `pytest -s` to see the table."""

import pytest

from pfc_testing import paper
from pfc_testing.fmi import Slave
from pfc_testing.loop import closed_loop
from pfc_testing.metrics import step_info
from pfc_testing.plant import PAPER_A, PAPER_B, TS

FULL, REDUCED = 1, 2

# alpha, (Tr, Ts) reduced-order observer, (Tr, Ts) full-order observer -- the paper's Table 1
TABLE1 = [(alpha, reduced[1:], full[1:]) for alpha, reduced, full in paper.TABLE1]
SAMPLES = 2001
R = 100.0
TOLERANCE = 0.05  # relative, on Tr and Ts


def step_response(pfc, alpha, observer):
    with Slave(pfc, name=f"table1_{alpha}_{observer}") as s:
        s.init(reals={"alpha": alpha}, integers={"observer": observer})
        assert s.integer("coincidence_horizon_used") == 8
        ys, rec = closed_loop(s, SAMPLES, R, outputs=("u", "position_estimate"))
    return ys, rec["u"]


def test_table1_is_reproduced_within_five_percent_for_both_observers(pfc):
    rows, failures = [], []
    u_limit = 315.0
    dc_gain = sum(PAPER_B) / (1.0 + sum(PAPER_A))
    for alpha, reduced, full in TABLE1:
        for observer, (tr_paper, ts_paper) in ((REDUCED, reduced), (FULL, full)):
            ys, us = step_response(pfc, alpha, observer)
            m = step_info(ys, TS, R)
            dtr, dts = m.rise_time / tr_paper - 1, m.settling_time / ts_paper - 1
            name = "reduced" if observer == REDUCED else "full"
            rows.append(f"{alpha:.2f}  | {name:<7} | {tr_paper:.4f}  {m.rise_time:.4f} {dtr*100:+5.1f}% | "
                        f"{ts_paper:.4f}  {m.settling_time:.4f} {dts*100:+5.1f}% | "
                        f"{m.overshoot:.2e} | {m.sse:+.2e} | {max(us):7.2f}")
            where = f"alpha {alpha} {name}"
            if abs(dtr) >= TOLERANCE:
                failures.append(f"{where}: Tr {m.rise_time:.4f} vs paper {tr_paper}")
            if abs(dts) >= TOLERANCE:
                failures.append(f"{where}: Ts {m.settling_time:.4f} vs paper {ts_paper}")
            if not m.overshoot < 0.5:
                failures.append(f"{where}: %OS {m.overshoot}")
            if not abs(m.sse) < 0.01:
                failures.append(f"{where}: Sse {m.sse}")
            if not (min(us) >= -u_limit and max(us) <= u_limit):
                failures.append(f"{where}: u outside [-315, 315]: {min(us)}..{max(us)}")
            # holding 100 mm takes u = r / DC gain (167.8)
            if not abs(us[-1] - R / dc_gain) < 0.01:
                failures.append(f"{where}: final u {us[-1]} vs r/G = {R / dc_gain}")
    print("\nTable 1 through the FMU (paper | here | difference)")
    print("alpha | observer| Tr paper  here    diff  | Ts paper  here    diff  | %OS      | Sse       | max u")
    print("\n".join(rows))
    assert not failures, "\n".join(failures)


def test_both_observers_give_the_same_response_in_the_linear_simulation(pfc):
    """docs/paper-errata.md §6: started at rest, the estimate is exact whatever the observer."""
    for alpha in (0.9, 0.97):
        y_full, _ = step_response(pfc, alpha, FULL)
        y_red, _ = step_response(pfc, alpha, REDUCED)
        worst = max(abs(a - b) for a, b in zip(y_full, y_red))
        assert worst < 1e-6, f"alpha {alpha}: responses differ by up to {worst} mm"


@pytest.mark.parametrize("observer", [REDUCED, FULL], ids=["reduced", "full"])
def test_alpha_one_leaves_the_plant_at_rest(pfc, observer):
    ys, us = step_response(pfc, 1.0, observer)
    assert all(u == 0.0 for u in us), f"u moved: max |u| = {max(map(abs, us))}"
    assert all(y == 0.0 for y in ys)
    m = step_info(ys, TS, R)
    assert (m.rise_time, m.settling_time, m.overshoot) == (0.0, 0.0, 0.0)
    assert m.sse == R
