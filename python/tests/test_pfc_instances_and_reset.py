"""Two controller instances in one process, and fmi2Reset, in the closed loop."""

from pfc_testing.fmi import Slave, same_bits
from pfc_testing.loop import OUTPUTS, closed_loop
from pfc_testing.plant import ArxPlant, TS

SAMPLES = 400


def alone(pfc, alpha, observer):
    with Slave(pfc, name=f"alone_{alpha}") as s:
        s.init(reals={"alpha": alpha}, integers={"observer": observer})
        return closed_loop(s, SAMPLES, outputs=OUTPUTS)


def test_two_instances_with_different_alpha_interleaved_equal_each_alone(pfc):
    ys_a, ra = alone(pfc, 0.90, 2)
    ys_b, rb = alone(pfc, 0.97, 1)
    assert ra["u"] != rb["u"]
    vin = [pfc.vr("setpoint"), pfc.vr("position")]
    vout = [pfc.vr(n) for n in OUTPUTS]
    with Slave(pfc, name="a") as a, Slave(pfc, name="b") as b:
        a.init(reals={"alpha": 0.90}, integers={"observer": 2})
        b.init(reals={"alpha": 0.97}, integers={"observer": 1})
        pa, pb = ArxPlant(), ArxPlant()
        got = {a: [], b: []}
        for k in range(SAMPLES):
            for inst, plant in ((a, pa), (b, pb)):  # strictly alternating calls
                inst.s.setReal(vin, [100.0, plant.output()])
            for inst in (b, a):
                inst.s.doStep(k * TS, TS)
            for inst, plant in ((a, pa), (b, pb)):
                values = inst.s.getReal(vout)
                got[inst].append(values)
                plant.advance(values[0])
        assert a.real("alpha") == 0.90 and b.real("alpha") == 0.97
    for name, i in zip(OUTPUTS, range(len(OUTPUTS))):
        assert same_bits([r[i] for r in got[a]], ra[name]), f"a: {name}"
        assert same_bits([r[i] for r in got[b]], rb[name]), f"b: {name}"


def test_reset_after_run_time_changes_reproduces_the_first_run(pfc):
    with Slave(pfc) as s:
        s.init()
        ys1, first = closed_loop(s, SAMPLES, outputs=OUTPUTS)
        s.set(reals={"alpha": 0.97, "u_max": 100.0, "setpoint": 3.0, "position": 4.0})
        closed_loop(s, 50, first=SAMPLES)
        s.s.reset()
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        assert s.reals(["alpha", "u_min", "u_max", "setpoint", "position"]) == [0.9, -315.0, 315.0, 0.0, 0.0]
        assert s.reals(OUTPUTS) == [0.0] * len(OUTPUTS)
        assert s.integer("observer") == 2 and s.integer("coincidence_horizon_used") == 8
        s.s.exitInitializationMode()
        ys2, second = closed_loop(s, SAMPLES, outputs=OUTPUTS)
    assert same_bits(ys1, ys2)
    for n in OUTPUTS:
        assert same_bits(first[n], second[n]), n


def test_reset_restores_the_start_time_and_sample_clock(pfc):
    with Slave(pfc) as s:
        s.init(start_time=3.0)
        closed_loop(s, 10, t0=3.0)
        s.s.reset()
        s.init()  # start time 0 again: stepping from 0 must be accepted
        _, rec = closed_loop(s, SAMPLES)
    with Slave(pfc) as t:
        t.init()
        _, ref = closed_loop(t, SAMPLES)
    assert same_bits(rec["u"], ref["u"])
