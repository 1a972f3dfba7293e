"""Communication step sizes other than the sample period Ts = 0.01 s.

The FMU performs every controller update whose sample instant t_k = t_start + k*Ts lies in
[t, t + h), with the inputs as set before that fmi2DoStep, and holds u in between. The
reference everywhere is the h = Ts loop (checked sample by sample against an independent
controller in test_pfc_reference.py). Times are given as masters compute them: t = n*h
(fmpy: start + n*interval, step = t_(n+1) - t_n) and, in one case, accumulated t += h.
"""

import math

import pytest

from pfc_testing.fmi import Slave, assert_refused, same_bits
from pfc_testing.loop import closed_loop
from pfc_testing.plant import TS, ArxPlant
from pfc_testing.reference import ReferencePfc
from pfc_testing.plant import PAPER_A, PAPER_B

SAMPLES = 500
R = 100.0


def baseline(pfc, samples=SAMPLES, t0=0.0):
    with Slave(pfc, name="h_eq_ts") as s:
        s.init(start_time=t0)
        ys, rec = closed_loop(s, samples, R, t0=t0, outputs=("u", "x_hat[2]"))
    return ys, rec


def fine_loop(pfc, per_sample, samples=SAMPLES, t0=0.0, accumulate=False):
    """h = Ts/per_sample; the plant is sampled every Ts and its output held in between,
    set again before every fmi2DoStep. Returns u after every doStep, grouped per sample."""
    h = TS / per_sample
    plant = ArxPlant()
    vin = [pfc.vr("setpoint"), pfc.vr("position")]
    vu = [pfc.vr("u")]
    groups = []
    with Slave(pfc, name=f"h_ts_over_{per_sample}") as s:
        s.init(start_time=t0)
        t = t0
        for n in range(samples * per_sample):
            if n % per_sample == 0:
                y = plant.output()
                groups.append([])
            s.s.setReal(vin, [R, y])
            if accumulate:
                s.s.doStep(t, h)
                t += h
            else:  # fmpy's way: t_n = start + n*h, step = t_(n+1) - t_n
                t_n, t_next = t0 + n * h, t0 + (n + 1) * h
                s.s.doStep(t_n, t_next - t_n)
            u = s.s.getReal(vu)[0]
            groups[-1].append(u)
            if n % per_sample == per_sample - 1:
                plant.advance(u)
    return groups


def check_held(groups, ref_u, what):
    assert len(groups) == len(ref_u)
    for k, (g, u) in enumerate(zip(groups, ref_u)):
        assert same_bits(g, [u] * len(g)), f"{what}: sample {k}: u within the period {g[:3]}... vs {u!r}"


def test_h_equal_to_ts_performs_one_update_per_step(pfc):
    """Each h = Ts step performs exactly the update of its sample: the outputs after step k
    are those of the k-th update of the independent reference controller."""
    ys, rec = baseline(pfc)
    ref = ReferencePfc(PAPER_A, PAPER_B)
    for k, y in enumerate(ys):
        u = ref.update(R, y)
        assert abs(rec["u"][k] - u) <= 1e-8, f"sample {k}: FMU u {rec['u'][k]} vs reference {u}"
        assert abs(rec["x_hat[2]"][k] - ref.x_hat[1]) <= 1e-8, f"sample {k}: x_hat[2]"


@pytest.mark.parametrize("per_sample", [10, 4])
def test_h_a_fraction_of_ts_gives_the_same_u_at_the_sample_instants(pfc, per_sample):
    _, rec = baseline(pfc)
    check_held(fine_loop(pfc, per_sample), rec["u"], f"h = Ts/{per_sample}, t = n*h")


def test_h_a_tenth_of_ts_with_accumulated_time(pfc):
    """t += h drifts from n*h by float rounding; the FMU's tolerance must absorb it."""
    samples = 2001
    drift = 0.0
    t = 0.0
    for n in range(samples * 10):
        t += TS / 10
    drift = abs(t - samples * TS)
    assert drift > 0.0, "no float drift: the case would not test the tolerance"
    _, rec = baseline(pfc, samples)
    check_held(fine_loop(pfc, 10, samples, accumulate=True), rec["u"], "h = Ts/10, t += h")


def test_h_equal_to_ts_with_accumulated_time_and_a_start_time(pfc):
    _, rec0 = baseline(pfc)
    _, rec = baseline(pfc, t0=5.0)
    assert same_bits(rec["u"], rec0["u"])
    check_held(fine_loop(pfc, 1, t0=5.0, accumulate=True), rec0["u"], "t0 = 5, h = Ts, t += h")
    check_held(fine_loop(pfc, 10, t0=5.0), rec0["u"], "t0 = 5, h = Ts/10")


def test_h_twice_ts_performs_two_updates_with_held_inputs(pfc):
    macro = SAMPLES // 2
    vin = [pfc.vr("setpoint"), pfc.vr("position")]
    outs = [pfc.vr("u"), pfc.vr("x_hat[2]"), pfc.vr("x_hat[3]")]
    plant = ArxPlant()
    inputs, coarse = [], []
    with Slave(pfc, name="h_2ts") as s:
        s.init()
        for m in range(macro):
            y = plant.output()
            inputs.append(y)
            s.s.setReal(vin, [R, y])
            t_m, t_next = m * 2 * TS, (m + 1) * 2 * TS
            s.s.doStep(t_m, t_next - t_m)
            values = s.s.getReal(outs)
            coarse.append(values)
            plant.advance(values[0])
            plant.advance(values[0])
    first, second = [], []
    with Slave(pfc, name="h_ts_replay") as s:
        s.init()
        for m, y in enumerate(inputs):
            for j, sink in ((0, first), (1, second)):
                s.s.setReal(vin, [R, y])  # the same held inputs for both sub-steps
                k = 2 * m + j
                s.s.doStep(k * TS, (k + 1) * TS - k * TS)
                sink.append(s.s.getReal(outs))
    for m in range(macro):
        assert same_bits(coarse[m], second[m]), f"macro step {m}: {coarse[m]} vs second update {second[m]}"
    assert any(not same_bits(a, b) for a, b in zip(first, second)), "the two updates never differ"
    # and against the reference controller with the same held inputs
    ref = ReferencePfc(PAPER_A, PAPER_B)
    for m, y in enumerate(inputs):
        ref.update(R, y)
        u = ref.update(R, y)
        assert abs(coarse[m][0] - u) <= 1e-8, f"macro step {m}: u {coarse[m][0]} vs reference {u}"


def test_h_of_two_and_a_half_ts(pfc):
    """Samples at 0, 1, 2 | 3, 4 | 5, 6, 7 | 8, 9 ... : [t, t + h) holds 3 or 2 of them."""
    h = 2.5 * TS
    vin = [pfc.vr("setpoint"), pfc.vr("position")]
    ys = [float(k % 7) for k in range(40)]  # any inputs: open loop
    counts = []
    with Slave(pfc) as coarse, Slave(pfc) as fine:
        coarse.init()
        fine.init()
        k = 0
        for n, y in enumerate(ys):
            coarse.s.setReal(vin, [R, y])
            coarse.s.doStep(n * h, (n + 1) * h - n * h)
            due = [j for j in range(k, k + 4) if j * TS < (n + 1) * h - 1e-12]
            counts.append(len(due))
            for j in due:
                fine.s.setReal(vin, [R, y])
                fine.s.doStep(j * TS, TS)
            k += len(due)
            assert same_bits(coarse.reals(["u", "x_hat[2]"]), fine.reals(["u", "x_hat[2]"])), f"step {n}"
    assert counts[:4] == [3, 2, 3, 2]


def test_wrong_communication_point_and_step_size_are_refused(pfc):
    with Slave(pfc) as s:
        s.init()
        s.s.doStep(0.0, TS)
        u = s.real("u")
        for t, h in [(0.0, TS), (0.02, TS), (0.0101, TS), (TS, 0.0), (TS, -TS), (TS, float("nan")),
                     (float("nan"), TS), (TS, float("inf"))]:
            assert_refused(s, "fmi2DoStep", s.s.doStep, t, h)
            assert s.real("u") == u
        assert s.s.getRealStatus(2) == TS  # fmi2LastSuccessfulTime
        s.s.doStep(TS, TS)  # the right point still works
        assert s.s.getRealStatus(2) == 2 * TS


def test_sample_period_parameter_sets_the_update_instants(pfc):
    """sample_period = 0.02 with h = 0.01: an update at every other step only, and the
    same u as stepping that controller with h = 0.02."""
    vin = [pfc.vr("setpoint"), pfc.vr("position")]
    ys = [float((k * 37) % 11) for k in range(60)]
    with Slave(pfc) as fine, Slave(pfc) as coarse:
        fine.init(reals={"sample_period": 0.02})
        coarse.init(reals={"sample_period": 0.02})
        changes = 0
        for n in range(60):
            fine.s.setReal(vin, [R, ys[n - n % 2]])
            before = fine.reals(["u", "x_hat[2]"])
            fine.s.doStep(n * 0.01, (n + 1) * 0.01 - n * 0.01)
            after = fine.reals(["u", "x_hat[2]"])
            if n % 2 == 1:
                assert same_bits(after, before), f"step {n}: an update between samples"
            else:
                changes += after != before
                coarse.s.setReal(vin, [R, ys[n]])
                coarse.s.doStep(n // 2 * 0.02, (n // 2 + 1) * 0.02 - n // 2 * 0.02)
                assert same_bits(after, coarse.reals(["u", "x_hat[2]"])), f"step {n}"
        assert changes > 20


def test_variable_communication_steps(pfc):
    """canHandleVariableCommunicationStepSize: random step sizes from 0.1 Ts to 3.3 Ts,
    accumulated time. Every sample instant in [t, t + h) is updated, with the inputs set
    before that step; the replay at h = Ts with those inputs gives the same outputs."""
    import random

    rng = random.Random(7)
    vin = [pfc.vr("setpoint"), pfc.vr("position")]
    names = ["u", "x_hat[2]", "x_hat[3]"]
    with Slave(pfc, name="variable") as var, Slave(pfc, name="replay") as rep:
        var.init()
        rep.init()
        t, k = 0.0, 0
        for n in range(300):
            h = rng.uniform(0.1, 3.3) * TS
            y = 50.0 * math.sin(0.3 * n)
            var.s.setReal(vin, [R, y])
            var.s.doStep(t, h)
            t += h
            # samples k*Ts inside [t - h, t): replay them with this step's inputs
            while k * TS < t - 1e-9:
                rep.s.setReal(vin, [R, y])
                rep.s.doStep(k * TS, (k + 1) * TS - k * TS)
                k += 1
            assert same_bits(var.reals(names), rep.reals(names)), f"step {n} at t = {t}"
        assert k > 400


def test_fixed_calculated_parameter_does_not_change_after_initialization(pfc):
    """coincidence_horizon_used is fixed: retuning alpha keeps the automatic n1."""
    with Slave(pfc) as s:
        s.init(integers={"coincidence_horizon": 0})
        n1 = s.integer("coincidence_horizon_used")
        closed_loop(s, 10)
        s.set(reals={"alpha": 0.5})
        assert s.integer("coincidence_horizon_used") == n1
