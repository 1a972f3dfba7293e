"""A small fmpy co-simulation master: the PneumaticPFC controller FMU against a plant FMU
(PneumaticIPA by default). Copy it as the template for your own fmpy script: replace the
plant FMU by yours, keep the loop.

    from cosim import Fmu, closed_loop
    run = closed_loop("target/fmu/PneumaticPFC.fmu", "target/fmu/PneumaticIPA.fmu",
                      controller={"alpha": 0.95, "observer": 2}, plant={"preset": 2})
    run["position"][-1]

The master steps both FMUs with the same communication step `step` (default 0.01 s, the
controller's sample period). At each communication point it reads the plant's position,
gives it to the controller with the setpoint, steps the controller, passes u to the plant
and steps the plant. With a step finer than the sample period (e.g. 0.001 s) both FMUs
still sample at their own 0.01 s instants and hold their outputs in between, so the
samples are the same.
"""

from __future__ import annotations

import fmpy
from fmpy.fmi2 import FMU2Slave


class Fmu:
    """One FMU instance, initialised with parameters given by name."""

    _extracted: dict = {}

    def __init__(self, path, parameters=None, name=None):
        path = str(path)
        self.md = fmpy.read_model_description(path)
        if path not in Fmu._extracted:
            Fmu._extracted[path] = fmpy.extract(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=Fmu._extracted[path],
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name or self.md.coSimulation.modelIdentifier,
        )
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        for key, value in (parameters or {}).items():
            self.set(key, value)
        self.slave.exitInitializationMode()

    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, name, value):
        """Sets a variable by name with the setter of its type."""
        kind = self.vars[name].type
        if kind == "Real":
            self.slave.setReal([self.vr(name)], [float(value)])
        elif kind in ("Integer", "Enumeration"):
            self.slave.setInteger([self.vr(name)], [int(value)])
        elif kind == "Boolean":
            self.slave.setBoolean([self.vr(name)], [bool(value)])
        else:
            raise TypeError(f"{name} is a {kind}")

    def get(self, name):
        kind = self.vars[name].type
        if kind == "Real":
            return self.slave.getReal([self.vr(name)])[0]
        if kind in ("Integer", "Enumeration"):
            return self.slave.getInteger([self.vr(name)])[0]
        return self.slave.getBoolean([self.vr(name)])[0]

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


def closed_loop(controller_fmu, plant_fmu, controller=None, plant=None, setpoint=100.0,
                duration=20.0, step=0.01, record=("u", "position_estimate", "disturbance_estimate")):
    """Runs the closed loop for `duration` s; `setpoint` is a number or a function of time.
    Returns a dict of lists: time, setpoint, position and the controller outputs `record`,
    one entry per communication point (the values at that point, before the step)."""
    record = ("u",) + tuple(name for name in record if name != "u")
    pfc = Fmu(controller_fmu, controller, name="pfc")
    ipa = Fmu(plant_fmu, plant, name="ipa")
    r_of = setpoint if callable(setpoint) else (lambda t: setpoint)
    vr_in = [pfc.vr("setpoint"), pfc.vr("position")]
    vr_out = [pfc.vr(name) for name in record]
    vr_position, vr_u = ipa.vr("position"), ipa.vr("u")
    out = {"time": [], "setpoint": [], "position": [], **{name: [] for name in record}}
    steps = int(round(duration / step))
    for n in range(steps + 1):
        t = n * step
        y = ipa.slave.getReal([vr_position])[0]
        r = r_of(t)
        pfc.slave.setReal(vr_in, [r, y])
        pfc.slave.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        values = pfc.slave.getReal(vr_out)
        ipa.slave.setReal([vr_u], [values[0]])
        ipa.slave.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        out["time"].append(t)
        out["setpoint"].append(r)
        out["position"].append(y)
        for name, v in zip(record, values):
            out[name].append(v)
    pfc.close()
    ipa.close()
    return out
