"""The paper's Table 1 through the FMU: fmpy FMU2Slave as controller, the paper's ARX model
(written out in pfc_testing.plant) as plant, a 0 -> 100 mm step for 20 s (2001 samples).
Metrics by pfc_testing.metrics (MATLAB stepinfo semantics, independent of the Rust core).
Each row is pinned to the same step run through the independent NumPy controller
(pfc_testing.reference) and must lie within 3 % of the paper. Run with `pytest -s` to see
the table."""

import pytest

from pfc_testing import paper
from pfc_testing.fmi import Slave
from pfc_testing.loop import OUTPUTS, closed_loop
from pfc_testing.metrics import step_info
from pfc_testing.plant import PAPER_A, PAPER_B, TS, ArxPlant
from pfc_testing.reference import ReferencePfc, run_loop

FULL, REDUCED = 1, 2

# alpha, (Tr, Ts) reduced-order observer, (Tr, Ts) full-order observer -- the paper's Table 1
TABLE1 = [(alpha, reduced[1:], full[1:]) for alpha, reduced, full in paper.TABLE1]
SAMPLES = 2001
R = 100.0
TOLERANCE = 0.03  # relative, on Tr and Ts against the paper (2.94 % at worst)
PIN = 2e-6  # s, on Tr and Ts against the NumPy reference's run of the same row


def reference_step(alpha, observer, samples=SAMPLES, plant=None, pole=0.5):
    """The same loop with the NumPy controller (n1 = 8, |u| <= 315, the FMU's defaults)."""
    ref = ReferencePfc(PAPER_A, PAPER_B, alpha=alpha, observer=observer, pole=pole)
    return run_loop(ref, samples, R, plant)


def step_response(pfc, alpha, observer):
    with Slave(pfc, name=f"table1_{alpha}_{observer}") as s:
        s.init(reals={"alpha": alpha}, integers={"observer": observer})
        assert s.integer("coincidence_horizon_used") == 8
        ys, rec = closed_loop(s, SAMPLES, R, outputs=("u", "position_estimate"))
    return ys, rec["u"]


def test_table1_is_reproduced_within_three_percent_and_matches_the_reference(pfc):
    rows, failures = [], []
    u_limit = 315.0
    dc_gain = sum(PAPER_B) / (1.0 + sum(PAPER_A))
    for alpha, reduced, full in TABLE1:
        for observer, (tr_paper, ts_paper) in ((REDUCED, reduced), (FULL, full)):
            ys, us = step_response(pfc, alpha, observer)
            m = step_info(ys, TS, R)
            want = step_info(reference_step(alpha, observer)[0], TS, R)
            dtr, dts = m.rise_time / tr_paper - 1, m.settling_time / ts_paper - 1
            name = "reduced" if observer == REDUCED else "full"
            rows.append(f"{alpha:.2f}  | {name:<7} | {tr_paper:.4f}  {m.rise_time:.4f} {dtr*100:+5.1f}% | "
                        f"{ts_paper:.4f}  {m.settling_time:.4f} {dts*100:+5.1f}% | "
                        f"{m.overshoot:.2e} | {m.sse:+.2e} | {max(us):7.2f}")
            where = f"alpha {alpha} {name}"
            if abs(m.rise_time - want.rise_time) >= PIN or abs(m.settling_time - want.settling_time) >= PIN:
                failures.append(f"{where}: Tr {m.rise_time:.6f} Ts {m.settling_time:.6f}, "
                                f"reference {want.rise_time:.6f} {want.settling_time:.6f}")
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


def plant_at_rest_at(position):
    """The ARX plant at rest at `position` mm (u holding it = position / DC gain)."""
    plant = ArxPlant()
    dc_gain = sum(PAPER_B) / (1.0 + sum(PAPER_A))
    plant.ys = [position] * 3
    plant.us = [position / dc_gain] * 3
    return plant


@pytest.mark.parametrize("observer", [REDUCED, FULL], ids=["reduced", "full"])
def test_started_off_rest_the_observer_pole_shapes_the_response(pfc, observer):
    """docs/paper-errata.md §6: from rest the observer does not matter. Here the plant rests
    at 20 mm while the estimate starts at zero; u and the estimates then depend on the
    observer and its pole, and must equal the NumPy reference's sample by sample."""
    samples = 400
    got = {}
    for pole in (0.3, 0.8):
        with Slave(pfc, name=f"off_rest_{observer}_{pole}") as s:
            s.init(reals={"alpha": 0.9, "observer_pole": pole}, integers={"observer": observer})
            ys, rec = closed_loop(s, samples, R, plant=plant_at_rest_at(20.0), outputs=OUTPUTS)
        ys_ref, want = reference_step(0.9, observer, samples, plant_at_rest_at(20.0), pole)
        for name in OUTPUTS:
            worst = max(abs(a - b) for a, b in zip(rec[name], want[name]))
            assert worst <= 1e-8, f"pole {pole}: {name} differs from the reference by {worst}"
        got[pole] = rec
    # The pole must show (the limit |u| <= 315 hides most of it in u, none in x^2), far above
    # the 1e-8 of the comparison.
    for name, least in (("u", 0.01), ("x_hat[2]", 1.0)):
        spread = max(abs(a - b) for a, b in zip(got[0.3][name], got[0.8][name]))
        assert spread > least, f"{name}: poles 0.3 and 0.8 differ by only {spread}"
