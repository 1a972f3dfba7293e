#!/usr/bin/env python3
"""`make demo`: the paper's experiments, co-simulated with fmpy — the PneumaticPFC controller
FMU against the PneumaticIPA plant FMU.

- Table 1 (simulation): the plant is the linear ARX model (preset custom, no effects);
- Table 2 pattern (real actuator): the plant's `realistic` preset (dead band, stick-slip,
  delay, stroke, quantization), with the plain law as in the paper and with offset-free PFC;
- the step and multi-step responses of the paper's figures 5-12 as PNG, one offset-free
  comparison figure, the hold phase of offset-free control with and without the hold logic
  (`hold_band`), and every run as CSV, under target/demo/.

usage: demo.py [--quick] [--out DIR]   (--quick: two alphas only, for the test suite)
"""
from __future__ import annotations

import argparse
import csv
import pathlib
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT / "python"))

from cosim import closed_loop  # noqa: E402
from pfc_testing import paper  # noqa: E402
from pfc_testing.metrics import step_info  # noqa: E402

TS = 0.01
ALPHAS = [0.90, 0.95, 0.96, 0.97, 0.98, 0.99, 1.00]
OBSERVERS = {"reduced": 2, "full": 1}
LINEAR, REALISTIC = {"preset": 1}, {"preset": 2}
# The realistic preset's effects with 5 units of play (input hysteresis) on the valve.
REALISTIC_PLAY = {"preset": 1, "dead_band": 10.0, "coulomb_friction": 4.0, "static_friction": 6.0,
                  "delay_samples": 1, "stroke": 200.0, "quantization": 0.01, "hysteresis": 5.0}
# The hold-phase figure: offset-free PFC, full-order observer, alpha 0.95, 10 -> 10.1 mm at
# 20 s, without the hold logic (hold_band 0, issue 6's law) and with it (one encoder count).
HOLD_PLANTS = {"realistic": REALISTIC, "realistic_play5": REALISTIC_PLAY}
HOLD_BANDS = (0.0, 0.01)
HOLD_CONTROLLER = {"alpha": 0.95, "observer": 1, "offset_free": True}


def hold_setpoint(t):
    """10 mm, then a 0.1 mm step at 20 s."""
    return 10.0 if t < 20.0 else 10.1


def multi_step(t):
    """Our multi-step setpoint (the paper does not give its levels): 50, 100, 30, 80 mm."""
    return (50.0, 100.0, 30.0, 80.0)[min(int(t // 5.0), 3)]


class Progress:
    """A one-line progress bar on stderr."""

    def __init__(self, total):
        self.total, self.done, self.start = total, 0, time.monotonic()

    def step(self, label):
        self.done += 1
        width = 30
        filled = int(width * self.done / self.total)
        elapsed = time.monotonic() - self.start
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} "
                         f"{elapsed:5.1f} s  {label:<40}")
        if self.done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "target/demo")
    parser.add_argument("--quick", action="store_true", help="alpha 0.90 and 0.99 only, no figures")
    parser.add_argument("--pfc", type=pathlib.Path, default=ROOT / "target/fmu/PneumaticPFC.fmu")
    parser.add_argument("--ipa", type=pathlib.Path, default=ROOT / "target/fmu/PneumaticIPA.fmu")
    args = parser.parse_args()
    for fmu in (args.pfc, args.ipa):
        if not fmu.exists():
            sys.exit(f"{fmu} not found: build it with `make fmu`")
    alphas = [0.90, 0.99] if args.quick else ALPHAS
    args.out.mkdir(parents=True, exist_ok=True)

    # name -> (plant, controller parameters, setpoint)
    runs = {}
    for alpha in alphas:
        for obs, code in OBSERVERS.items():
            ctl = {"alpha": alpha, "observer": code}
            runs[f"sim_step_{obs}_a{alpha:.2f}"] = (LINEAR, ctl, 100.0)
            runs[f"real_step_{obs}_a{alpha:.2f}"] = (REALISTIC, ctl, 100.0)
            if alpha < 1.0:
                runs[f"real_step_{obs}_a{alpha:.2f}_offset_free"] = (REALISTIC, {**ctl, "offset_free": True}, 100.0)
            if not args.quick:
                runs[f"sim_multistep_{obs}_a{alpha:.2f}"] = (LINEAR, ctl, multi_step)
                runs[f"real_multistep_{obs}_a{alpha:.2f}"] = (REALISTIC, ctl, multi_step)

    durations = {}
    if not args.quick:
        for label, plant in HOLD_PLANTS.items():
            for band in HOLD_BANDS:
                name = f"hold_{label}_band{band:.2f}"
                runs[name] = (plant, {**HOLD_CONTROLLER, "hold_band": band}, hold_setpoint)
                durations[name] = 60.0

    results, progress = {}, Progress(len(runs))
    started = time.monotonic()
    for name, (plant, ctl, r) in runs.items():
        res = closed_loop(args.pfc, args.ipa, controller=ctl, plant=plant, setpoint=r,
                          duration=durations.get(name, 20.0))
        results[name] = res
        with open(args.out / f"{name}.csv", "w", newline="") as f:
            w = csv.writer(f)
            keys = list(res)
            w.writerow(keys)
            w.writerows(zip(*(res[k] for k in keys)))
        progress.step(name)
    elapsed = time.monotonic() - started

    def metrics(name):
        return step_info(results[name]["position"], TS, 100.0)

    print_table1(metrics, alphas)
    print_table2(metrics, results, alphas)
    if not args.quick:
        print_hold(results)
    print(f"\n{len(runs)} co-simulations in {elapsed:.1f} s; CSV in {args.out}")
    if not args.quick:
        write_figures(results, args.out)


def rel(here, published):
    return f"{here / published - 1:+6.1%}" if published else "     -"


def print_table1(metrics, alphas):
    print("\nTable 1 (simulation): linear ARX plant, 0 -> 100 mm, 20 s")
    print(f"{'alpha':>5} {'observer':>8} | {'Tr s':>7} {'paper':>7} {'diff':>6} | "
          f"{'Ts s':>7} {'paper':>7} {'diff':>6} | {'%OS':>5} | {'Sse mm':>9}")
    published = {a: {"reduced": r, "full": f} for a, r, f in paper.TABLE1}
    for alpha in alphas:
        for obs in OBSERVERS:
            m = metrics(f"sim_step_{obs}_a{alpha:.2f}")
            p = published.get(alpha, {}).get(obs, (100.0, 0.0, 0.0))
            print(f"{alpha:5.2f} {obs:>8} | {m.rise_time:7.4f} {p[1]:7.4f} {rel(m.rise_time, p[1])} | "
                  f"{m.settling_time:7.4f} {p[2]:7.4f} {rel(m.settling_time, p[2])} | "
                  f"{m.overshoot:5.2f} | {m.sse:9.2e}")


def sse_last_second(res):
    tail = res["position"][-100:]
    return 100.0 - sum(tail) / len(tail)


def print_table2(metrics, results, alphas):
    print("\nTable 2 pattern (real actuator): realistic plant preset, 0 -> 100 mm, 20 s")
    print("Sse = 100 - position at 20 s; offset-free: mean of the last second")
    print(f"{'alpha':>5} {'observer':>8} | {'Sse mm':>7} {'paper':>6} | {'Tr s':>6} {'paper':>6} | "
          f"{'Ts s':>6} {'paper':>6} | {'%OS':>5} | {'offset-free Sse':>15} {'%OS':>5}")
    published = {a: {"reduced": r, "full": f} for a, r, f in paper.TABLE2}
    for alpha in alphas:
        for obs in OBSERVERS:
            m = metrics(f"real_step_{obs}_a{alpha:.2f}")
            p = published.get(alpha, {}).get(obs, (100.0, 0.0, 0.0))
            line = (f"{alpha:5.2f} {obs:>8} | {m.sse:7.2f} {p[0]:6.2f} | {m.rise_time:6.3f} {p[1]:6.3f} | "
                    f"{m.settling_time:6.3f} {p[2]:6.3f} | {m.overshoot:5.2f} |")
            name = f"real_step_{obs}_a{alpha:.2f}_offset_free"
            if name in results:
                line += f" {sse_last_second(results[name]):15.3f} {metrics(name).overshoot:5.2f}"
            print(line)


def hold_phase(res):
    """Sse (setpoint minus mean position), position and u peak-to-peak over the last 2 s."""
    tail = int(round(2.0 / TS))
    y, u = res["position"][-tail:], res["u"][-tail:]
    return res["setpoint"][-1] - sum(y) / tail, max(y) - min(y), max(u) - min(u)


def print_hold(results):
    print("\nHold phase, offset-free PFC (full-order observer, alpha 0.95), 10 -> 10.1 mm at 20 s,"
          " last 2 s of 60 s")
    print("plant            hold_band | Sse mm  p-p mm  u p-p")
    for label in HOLD_PLANTS:
        for band in HOLD_BANDS:
            sse, pp, upp = hold_phase(results[f"hold_{label}_band{band:.2f}"])
            print(f"{label:<16} {band:>9.2f} | {sse:>6.3f} {pp:>7.3f} {upp:>6.2f}")


def save_panels(plt, fig, axes, ylabel, path):
    """Grid and legend on every panel, the y label on the first; writes and closes `fig`."""
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    axes[0].set_ylabel(ylabel)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_figures(results, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figures = [
        ("fig05_sim_step_reduced", "sim_step_reduced", "Simulation, reduced-order observer, step"),
        ("fig06_sim_step_full", "sim_step_full", "Simulation, full-order observer, step"),
        ("fig07_sim_multistep_reduced", "sim_multistep_reduced", "Simulation, reduced-order observer, multi-step"),
        ("fig08_sim_multistep_full", "sim_multistep_full", "Simulation, full-order observer, multi-step"),
        ("fig09_real_step_reduced", "real_step_reduced", "Realistic plant, reduced-order observer, step"),
        ("fig10_real_step_full", "real_step_full", "Realistic plant, full-order observer, step"),
        ("fig11_real_multistep_reduced", "real_multistep_reduced", "Realistic plant, reduced-order observer, multi-step"),
        ("fig12_real_multistep_full", "real_multistep_full", "Realistic plant, full-order observer, multi-step"),
    ]
    for file, prefix, title in figures:
        fig, ax = plt.subplots(figsize=(8, 4.5))
        first = results[f"{prefix}_a{ALPHAS[0]:.2f}"]
        ax.plot(first["time"], first["setpoint"], "k--", lw=1, label="reference")
        for alpha in ALPHAS:
            res = results[f"{prefix}_a{alpha:.2f}"]
            ax.plot(res["time"], res["position"], lw=1.2, label=f"alpha = {alpha:.2f}")
        ax.set(title=title, xlabel="Time (s)", ylabel="Position (mm)", xlim=(0, 20))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
        fig.tight_layout()
        fig.savefig(out / f"{file}.png", dpi=110)
        plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, obs in zip(axes, OBSERVERS):
        for alpha in (0.90, 0.99):
            plain = results[f"real_step_{obs}_a{alpha:.2f}"]
            fixed = results[f"real_step_{obs}_a{alpha:.2f}_offset_free"]
            ax.plot(plain["time"], plain["position"], lw=1.2, label=f"plain PFC, alpha = {alpha:.2f}")
            ax.plot(fixed["time"], fixed["position"], lw=1.2, ls="--", label=f"offset-free, alpha = {alpha:.2f}")
        ax.axhline(100.0, color="k", lw=0.8, ls=":")
        ax.set(title=f"Realistic plant, {obs}-order observer", xlabel="Time (s)", xlim=(0, 20), ylim=(80, 102))
    save_panels(plt, fig, axes, "Position (mm)", out / "fig13_offset_free.png")

    fig, axes = plt.subplots(1, len(HOLD_PLANTS), figsize=(11, 4.5), sharey=True)
    for ax, label in zip(axes, HOLD_PLANTS):
        for band in HOLD_BANDS:
            res = results[f"hold_{label}_band{band:.2f}"]
            what = "issue 6 offset-free (hold_band 0)" if band == 0 else f"hold logic (hold_band {band})"
            ax.step(res["time"], res["position"], where="post", lw=1.1, label=what)
        ax.axhline(10.1, color="k", lw=0.8, ls=":")
        ax.set(title=f"Hold phase, {label.replace('_play5', ' + play 5')} plant", xlabel="Time (s)",
               xlim=(20, 60), ylim=(10.0, 10.2))
    save_panels(plt, fig, axes, "Measured position (mm)", out / "fig14_hold.png")
    print(f"figures: {', '.join(f[0] for f in figures)}, fig13_offset_free, fig14_hold (PNG in {out})")


if __name__ == "__main__":
    main()
