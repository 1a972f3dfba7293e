"""The closed loop of the paper's experiment: the FMU as controller, the ARX plant of
pfc_testing.plant in Python. At each sample k: y = plant output, setReal(setpoint = r,
position = y), doStep(t0 + k*Ts, Ts), u = getReal(u), plant advanced with u."""

from __future__ import annotations

from .plant import TS, ArxPlant

OUTPUTS = ("u", "position_estimate") + tuple(f"x_hat[{i}]" for i in range(1, 9))


def closed_loop(slave, samples: int = 2001, r: float = 100.0, t0: float = 0.0, plant=None,
                outputs=("u",), first: int = 0, on_step=None):
    """Runs `samples` samples from sample index `first`; returns (ys, {name: [values]}).
    `on_step(k)` is called before sample k's inputs are set (to change parameters)."""
    plant = ArxPlant() if plant is None else plant
    fmu = slave.fmu
    vin = [fmu.vr("setpoint"), fmu.vr("position")]
    vout = [fmu.vr(n) for n in outputs]
    iu = outputs.index("u")
    ys = []
    rec = {n: [] for n in outputs}
    for k in range(first, first + samples):
        if on_step is not None:
            on_step(k)
        y = plant.output()
        ys.append(y)
        slave.s.setReal(vin, [r, y])
        slave.s.doStep(t0 + k * TS, TS)
        values = slave.s.getReal(vout)
        for n, v in zip(outputs, values):
            rec[n].append(v)
        plant.advance(values[iu])
    return ys, rec
