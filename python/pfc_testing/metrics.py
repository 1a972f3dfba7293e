"""Step-response metrics with MATLAB `stepinfo` semantics, written independently of the
Rust core (core/src/metrics.rs documents the same definitions):

- y_init = first sample, y_final = last sample, change = y_final - y_init;
- rise time Tr: time between the first crossings of 10 % and 90 % of the change, each
  crossing linearly interpolated between the two samples around it;
- settling time Ts: the time after which |y - y_final| stays within 2 % of |change|,
  interpolated between the last sample outside the band and the next one;
- overshoot %OS = 100 (max y - y_final) / change, never negative;
- Sse = r - y_final.

A response that does not move (|change| tiny) gets Tr = Ts = %OS = 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class StepInfo:
    rise_time: float
    settling_time: float
    overshoot: float
    sse: float


def _first_crossing(s: np.ndarray, level: float, ts: float) -> float:
    idx = np.flatnonzero(s >= level)
    if idx.size == 0:
        return (len(s) - 1) * ts
    i = int(idx[0])
    if i == 0:
        return 0.0
    s0, s1 = s[i - 1], s[i]
    return (i - 1 + (level - s0) / (s1 - s0)) * ts


def step_info(y, ts: float, r: float, band: float = 0.02) -> StepInfo:
    y = np.asarray(y, dtype=float)
    y0, yf = y[0], y[-1]
    change = yf - y0
    if abs(change) <= 1e-9 * (1.0 + abs(r)):
        return StepInfo(0.0, 0.0, 0.0, r - yf)
    s = (y - y0) / change  # 0 -> 1
    tr = _first_crossing(s, 0.9, ts) - _first_crossing(s, 0.1, ts)
    err = np.abs(s - 1.0)
    outside = np.flatnonzero(err > band)
    if outside.size == 0:
        tset = 0.0
    else:
        i = int(outside[-1])
        if i == len(s) - 1:
            tset = i * ts
        else:
            e0, e1 = err[i], err[i + 1]
            tset = (i + (e0 - band) / (e0 - e1)) * ts
    overshoot = max(0.0, (float(s.max()) - 1.0) * 100.0)
    return StepInfo(float(tr), float(tset), overshoot, float(r - yf))
