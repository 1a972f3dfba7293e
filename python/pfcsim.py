"""Plain-Python pieces for driving the PneumaticPFC FMU: the paper's ARX plant, its
published Table 1, and step-response metrics with MATLAB stepinfo semantics.

Used by the fmpy examples and tests; independent of the Rust implementation on purpose,
so that checks through fmpy do not reuse the code they check.
"""
from dataclasses import dataclass

PAPER_A = [-1.932, 1.092, -0.1577]
PAPER_B = [0.001269, 0.0004517, -0.0003498]

# Table 1 of the paper (simulation): alpha, then (Tr, Ts) in s for each observer.
TABLE1 = [
    {"alpha": 0.90, "reduced": (0.5665, 0.8166), "full": (0.5665, 0.8163)},
    {"alpha": 0.95, "reduced": (0.6379, 1.0493), "full": (0.6379, 1.0485)},
    {"alpha": 0.96, "reduced": (0.6953, 1.1874), "full": (0.6949, 1.1863)},
    {"alpha": 0.97, "reduced": (0.8130, 1.4394), "full": (0.8122, 1.4378)},
    {"alpha": 0.98, "reduced": (1.1080, 2.0030), "full": (1.1066, 2.0004)},
    {"alpha": 0.99, "reduced": (2.1909, 3.9114), "full": (2.1878, 3.9058)},
]


class ArxPlant:
    """y(k) = -sum a_i y(k-i) + sum b_i u(k-i), started at rest."""

    def __init__(self, a, b):
        self.a, self.b = list(a), list(b)
        self.y_past = [0.0] * len(a)
        self.u_past = [0.0] * len(b)

    def output(self):
        """y(k); depends on inputs up to u(k-1)."""
        return sum(bi * ui for bi, ui in zip(self.b, self.u_past)) - sum(
            ai * yi for ai, yi in zip(self.a, self.y_past)
        )

    def advance(self, u):
        """Apply u(k) and move to k + 1."""
        y = self.output()
        self.y_past = [y] + self.y_past[:-1]
        self.u_past = [u] + self.u_past[:-1]


@dataclass
class StepMetrics:
    rise_time: float  # s, 10 % -> 90 %
    settling_time: float  # s, 2 % band
    overshoot: float  # percent of the final change
    sse: float  # setpoint - final value


def step_metrics(y, ts, setpoint):
    """Metrics of a step response y sampled every ts seconds (MATLAB stepinfo semantics:
    final value = last sample, crossings linearly interpolated). A response that never
    leaves its initial value reports Tr = Ts = %OS = 0."""
    y0, yf = y[0], y[-1]
    change = yf - y0
    if abs(change) <= 1e-9 * (1 + abs(setpoint)):
        return StepMetrics(0.0, 0.0, 0.0, setpoint - yf)
    s = [(v - y0) / change for v in y]

    def crossing(level):
        for i in range(1, len(s)):
            if s[i] >= level:
                frac = (level - s[i - 1]) / (s[i] - s[i - 1]) if s[i] > s[i - 1] else 0.0
                return (i - 1 + frac) * ts
        return (len(s) - 1) * ts

    band = 0.02
    outside = [i for i, v in enumerate(s) if abs(v - 1) > band]
    if not outside:
        settling = 0.0
    elif outside[-1] + 1 >= len(s):
        settling = outside[-1] * ts
    else:
        i = outside[-1]
        e0, e1 = abs(s[i] - 1), abs(s[i + 1] - 1)
        settling = (i + ((e0 - band) / (e0 - e1) if e0 > e1 else 1.0)) * ts
    overshoot = max(0.0, (max(s) - 1) * 100)
    return StepMetrics(crossing(0.9) - crossing(0.1), settling, overshoot, setpoint - yf)
