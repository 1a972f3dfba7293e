#!/usr/bin/env python3
"""Closed-loop step responses of the PneumaticPFC FMU with fmpy: the paper's Table 1.

The controller FMU is stepped by fmpy against the paper's third-order ARX model of the
Intelligent Pneumatic Actuator, written here in Python, for a 0 -> 100 mm step of 20 s,
for alpha 0.90 .. 1.00 and both observers. Prints Tr, Ts, %OS and Sse beside the paper's
Table 1. Use it as a template for your own fmpy master: replace `ArxPlant` by your plant.

usage: closed_loop.py [--fmu PATH] [--alpha A ...] [--csv DIR]
"""
import argparse
import pathlib
import sys

import fmpy
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))
from pfcsim import ArxPlant, PAPER_A, PAPER_B, TABLE1, step_metrics  # noqa: E402

TS = 0.01  # controller sample period, s
SAMPLES = 2001  # 20 s


class Controller:
    """The PneumaticPFC FMU, instantiated and initialised with the given parameters."""

    def __init__(self, fmu_path, **parameters):
        md = fmpy.read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=fmpy.extract(fmu_path),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="pfc",
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in parameters.items():
            if isinstance(value, int):
                self.fmu.setInteger([self.vr[name]], [value])
            else:
                self.fmu.setReal([self.vr[name]], [value])
        self.fmu.exitInitializationMode()

    def step(self, t, setpoint, position):
        """One sample: inputs in, fmi2DoStep, u out."""
        self.fmu.setReal([self.vr["setpoint"], self.vr["position"]], [setpoint, position])
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=TS)
        return self.fmu.getReal([self.vr["u"]])[0]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def step_response(fmu_path, alpha, observer, setpoint=100.0):
    """Positions and inputs of a 0 -> setpoint step, FMU against the ARX plant."""
    controller = Controller(fmu_path, alpha=alpha, observer=observer)
    plant = ArxPlant(PAPER_A, PAPER_B)
    ys, us = [], []
    for k in range(SAMPLES):
        y = plant.output()
        u = controller.step(k * TS, setpoint, y)
        plant.advance(u)
        ys.append(y)
        us.append(u)
    controller.close()
    return ys, us


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=ROOT / "target/fmu/PneumaticPFC.fmu", type=pathlib.Path)
    parser.add_argument("--csv", type=pathlib.Path, help="write each run as CSV into this folder")
    args = parser.parse_args()
    if not args.fmu.exists():
        sys.exit(f"{args.fmu} not found: build it with `make fmu`")

    print("PneumaticPFC FMU with fmpy: 0 -> 100 mm step, 20 s, paper's ARX model as the plant")
    print(f"{'alpha':>5} {'observer':>8} | {'Tr s':>7} {'paper':>7} {'diff':>6} | "
          f"{'Ts s':>7} {'paper':>7} {'diff':>6} | {'%OS':>6} | {'Sse mm':>9}")
    rows = [(r["alpha"], r) for r in TABLE1] + [(1.00, None)]
    worst = 0.0
    for alpha, paper in rows:
        for observer, name in ((2, "reduced"), (1, "full")):
            ys, us = step_response(args.fmu, alpha, observer)
            m = step_metrics(ys, TS, 100.0)
            if args.csv:
                args.csv.mkdir(parents=True, exist_ok=True)
                with open(args.csv / f"step_alpha{alpha:.2f}_{name}.csv", "w") as f:
                    f.write("time,setpoint,position,u\n")
                    for k, (y, u) in enumerate(zip(ys, us)):
                        f.write(f"{k * TS:.2f},100,{y:.17g},{u:.17g}\n")
            if paper is None:
                print(f"{alpha:5.2f} {name:>8} | {m.rise_time:7.4f} {'0':>7} {'':>6} | "
                      f"{m.settling_time:7.4f} {'0':>7} {'':>6} | {m.overshoot:6.3f} | {m.sse:9.2e}")
                continue
            tr_p, ts_p = paper[name]
            dtr, dts = m.rise_time / tr_p - 1, m.settling_time / ts_p - 1
            worst = max(worst, abs(dtr), abs(dts))
            print(f"{alpha:5.2f} {name:>8} | {m.rise_time:7.4f} {tr_p:7.4f} {dtr:+6.1%} | "
                  f"{m.settling_time:7.4f} {ts_p:7.4f} {dts:+6.1%} | {m.overshoot:6.3f} | {m.sse:9.2e}")
    print(f"largest relative difference from Table 1: {worst:.1%}")


if __name__ == "__main__":
    main()
