"""The paper's third-order ARX plant, written out here independently of the FMU:

    y(k) = -a1 y(k-1) - a2 y(k-2) - a3 y(k-3) + b1 u(k-1) + b2 u(k-2) + b3 u(k-3)
"""

from __future__ import annotations

PAPER_A = (-1.932, 1.092, -0.1577)
PAPER_B = (0.001269, 0.0004517, -0.0003498)
TS = 0.01


class ArxPlant:
    def __init__(self, a=PAPER_A, b=PAPER_B):
        self.a = tuple(a)
        self.b = tuple(b)
        self.ys = [0.0] * len(self.a)  # y(k-1), y(k-2), ...
        self.us = [0.0] * len(self.b)  # u(k-1), u(k-2), ...

    def output(self) -> float:
        """y(k): depends on past outputs and inputs only."""
        return -sum(a * y for a, y in zip(self.a, self.ys)) + sum(b * u for b, u in zip(self.b, self.us))

    def advance(self, u: float) -> float:
        """Applies u(k), moves to k+1 and returns y(k+1)."""
        y = self.output()
        self.ys = [y] + self.ys[:-1]
        self.us = [u] + self.us[:-1]
        return self.output()
