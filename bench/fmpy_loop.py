"""The closed loop in Python, with the controller as the FMU through fmpy and as plain
Python: how much of an fmpy co-simulation's time is fmpy's (and Python's), not the FMU's.

The loop is the paper's ARX plant (python/pfc_testing/plant.py) and the setpoint schedule
of the C benchmarks (100 mm and 20 mm alternating every 500 samples), 10 000 samples:

    fmpy:    y = plant.output(); setReal([setpoint, position], [r, y]);
             doStep(k Ts, Ts); u = getReal([u])[0]; plant.advance(u)
    numpy:   the same loop with python/pfc_testing/reference.py's ReferencePfc (NumPy)
    python:  the same loop with MinimalPfc below (plain floats and lists, no NumPy)
    plant:   the same loop with u = 1.5 r (the loop and the plant alone)

Each loop is timed `--repeats` times (a fresh FMU instance or controller each time; only
the loop is timed) and the median is printed, in microseconds per sample, as one JSON
object. The u sequences of the FMU and of both Python controllers must agree to 1e-9.

    .venv/bin/python bench/fmpy_loop.py [--fmu target/fmu/PneumaticPFC.fmu] [--steps N]
"""

from __future__ import annotations

import argparse
import json
import pathlib
import statistics
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

import fmpy  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

from pfc_testing.plant import TS, ArxPlant  # noqa: E402
from pfc_testing.reference import REDUCED_ORDER, ReferencePfc  # noqa: E402

PAPER = dict(a=(-1.932, 1.092, -0.1577), b=(0.001269, 0.0004517, -0.0003498))


def setpoint(k: int) -> float:
    return 100.0 if (k // 500) % 2 == 0 else 20.0


class MinimalPfc:
    """The reduced-order PFC update in plain Python, on ReferencePfc's design."""

    def __init__(self, design: ReferencePfc):
        self.p = [float(v) for v in design.P]
        self.inv_h = 1.0 / float(design.H)
        self.alpha_n1 = float(design.alpha_n1)
        self.k = [float(v) for v in design.K]
        self.f = [[float(v) for v in row] for row in design.F]
        self.gy = [float(v) for v in design.Gy]
        self.gu = [float(v) for v in design.Gu]
        self.u_min, self.u_max = design.u_min, design.u_max
        self.z = [0.0] * len(self.k)

    def update(self, r: float, y: float) -> float:
        z, k = self.z, self.k
        x = [y] + [zi + ki * y for zi, ki in zip(z, k)]
        px = sum(pi * xi for pi, xi in zip(self.p, x))
        u = (r - (r - y) * self.alpha_n1 - px) * self.inv_h
        u = min(max(u, self.u_min), self.u_max)
        self.z = [
            sum(fij * zj for fij, zj in zip(row, z)) + gy * y + gu * u
            for row, gy, gu in zip(self.f, self.gy, self.gu)
        ]
        return u


def fmpy_loop(fmu_path: str, unzipdir: str, md, steps: int):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    vin = [vr["setpoint"], vr["position"]]
    vout = [vr["u"]]
    plant = ArxPlant()
    us = []
    t0 = time.perf_counter()
    for k in range(steps):
        y = plant.output()
        slave.setReal(vin, [setpoint(k), y])
        slave.doStep(currentCommunicationPoint=k * TS, communicationStepSize=TS)
        u = slave.getReal(vout)[0]
        us.append(u)
        plant.advance(u)
    elapsed = time.perf_counter() - t0
    slave.terminate()
    slave.freeInstance()
    return elapsed, us


def python_loop(make, steps: int):
    ctrl = make()
    plant = ArxPlant()
    us = []
    t0 = time.perf_counter()
    for k in range(steps):
        y = plant.output()
        u = ctrl.update(setpoint(k), y)
        us.append(u)
        plant.advance(u)
    return time.perf_counter() - t0, us


def plant_loop(steps: int):
    plant = ArxPlant()
    us = []
    t0 = time.perf_counter()
    for k in range(steps):
        y = plant.output()
        u = 1.5 * setpoint(k) + 0.0 * y
        us.append(u)
        plant.advance(u)
    return time.perf_counter() - t0, us


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "PneumaticPFC.fmu"))
    ap.add_argument("--steps", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()

    md = fmpy.read_model_description(args.fmu)
    unzipdir = fmpy.extract(args.fmu)

    def reference():
        return ReferencePfc(PAPER["a"], PAPER["b"], alpha=0.9, n1=8, observer=REDUCED_ORDER,
                            pole=0.5)

    def minimal():
        return MinimalPfc(reference())

    loops = {
        "fmpy": lambda: fmpy_loop(args.fmu, unzipdir, md, args.steps),
        "numpy": lambda: python_loop(reference, args.steps),
        "python": lambda: python_loop(minimal, args.steps),
        "plant": lambda: plant_loop(args.steps),
    }
    times = {name: [] for name in loops}
    sequences = {}
    for _ in range(args.repeats):  # interleaved, so drift hits every loop alike
        for name, run in loops.items():
            elapsed, us = run()
            times[name].append(elapsed)
            sequences[name] = us
    worst = {
        name: max(abs(a - b) for a, b in zip(sequences["fmpy"], sequences[name]))
        for name in ("numpy", "python")
    }
    us_per_step = {name: statistics.median(t) / args.steps * 1e6 for name, t in times.items()}
    result = {
        "steps": args.steps,
        "repeats": args.repeats,
        **{f"{name}_us_per_step": round(v, 4) for name, v in us_per_step.items()},
        "fmpy_over_numpy": round(us_per_step["fmpy"] / us_per_step["numpy"], 3),
        "fmpy_over_python": round(us_per_step["fmpy"] / us_per_step["python"], 3),
        "max_u_difference_numpy": worst["numpy"],
        "max_u_difference_python": worst["python"],
        "fmpy_version": fmpy.__version__,
        "python_version": sys.version.split()[0],
    }
    print(json.dumps(result))
    if max(worst.values()) > 1e-9:
        print(f"fmpy_loop: the Python controllers differ from the FMU: {worst}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
