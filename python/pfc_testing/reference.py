"""An independent NumPy reimplementation of the controller the FMU runs (docs/paper-errata.md):
the PFC law with one coincidence point and the full- or reduced-order observer with every
pole at p, in the observable canonical form of the ARX model. Used as a second opinion on
the FMU's outputs; written from the notes, not from the Rust code.

In the observable canonical form the output-injection gains follow from the characteristic
polynomial directly (A - L C and Abb - K Aab are companion matrices), so no Ackermann
formula is needed: L_i = c_i - a_i with (z - p)^n = z^n + c_1 z^(n-1) + ... + c_n, and
K_i = d_i with (z - p)^(n-1) = z^(n-1) + d_1 z^(n-2) + ... .
"""

from __future__ import annotations

import numpy as np

FULL_ORDER = 1
REDUCED_ORDER = 2


def _poly_of_repeated_root(p: float, n: int) -> np.ndarray:
    """Coefficients [1, c1, ..., cn] of (z - p)^n."""
    return np.poly(np.full(n, p)) if n > 0 else np.array([1.0])


class ReferencePfc:
    def __init__(self, a, b, alpha=0.9, n1=8, observer=REDUCED_ORDER, pole=0.5,
                 u_min=-315.0, u_max=315.0):
        a = np.asarray(a, float)
        b = np.asarray(b, float)
        n = len(a)
        self.n = n
        A = np.zeros((n, n))
        A[:, 0] = -a
        A[: n - 1, 1:] = np.eye(n - 1)
        B = b.reshape(n)
        C = np.zeros(n)
        C[0] = 1.0
        self.A, self.B, self.C = A, B, C
        An = np.linalg.matrix_power(A, n1)
        self.P = C @ An
        self.H = sum(C @ np.linalg.matrix_power(A, i) @ B for i in range(n1))
        self.alpha_n1 = alpha ** n1
        self.u_min, self.u_max = u_min, u_max
        self.kind = observer
        if observer == FULL_ORDER:
            c = _poly_of_repeated_root(pole, n)[1:]
            self.L = c - a
            self.z = np.zeros(n)  # x^
        else:
            d = _poly_of_repeated_root(pole, n - 1)[1:]
            self.K = d
            Aaa, Aab = A[0, 0], A[0, 1:]
            Aba, Abb = A[1:, 0], A[1:, 1:]
            Ba, Bb = B[0], B[1:]
            F = Abb - np.outer(self.K, Aab)
            self.F = F
            self.Gy = F @ self.K + Aba - self.K * Aaa
            self.Gu = Bb - self.K * Ba
            self.z = np.zeros(n - 1)  # eta
        self.x_hat = np.zeros(n)
        self.u = 0.0

    def estimate(self, y: float) -> np.ndarray:
        if self.kind == FULL_ORDER:
            return self.z.copy()
        return np.concatenate(([y], self.z + self.K * y))

    def update(self, r: float, y: float) -> float:
        x = self.estimate(y)
        u = (r - (r - y) * self.alpha_n1 - self.P @ x) / self.H
        u = min(max(u, self.u_min), self.u_max)
        if self.kind == FULL_ORDER:
            self.z = self.A @ self.z + self.B * u + self.L * (y - self.C @ self.z)
        else:
            self.z = self.F @ self.z + self.Gy * y + self.Gu * u
        self.x_hat = x
        self.u = u
        return u


def _observer_gain(A: np.ndarray, c: np.ndarray, pole: float) -> np.ndarray:
    """Output-injection gain g placing every eigenvalue of A - g c^T at `pole`: Ackermann's
    formula on the dual system, g = phi(A) O^-1 e_m with phi(z) = (z - pole)^m and the
    observability matrix O = [c^T; c^T A; ...; c^T A^(m-1)]."""
    m = A.shape[0]
    O = np.array([c @ np.linalg.matrix_power(A, i) for i in range(m)])
    coeffs = _poly_of_repeated_root(pole, m)
    phi = sum(coeffs[i] * np.linalg.matrix_power(A, m - i) for i in range(m + 1))
    e = np.zeros(m)
    e[-1] = 1.0
    return phi @ np.linalg.solve(O, e)


class ReferenceOffsetFreePfc(ReferencePfc):
    """The offset-free PFC (docs/paper-errata.md §8, the `offset_free` parameter), written
    from its equations: the model is augmented with a constant input disturbance,

        x(k+1) = A x(k) + B (u(k) + d(k)),   d(k+1) = d(k),   y = x1,

    the full- or reduced-order observer of §3 is built on the augmented system (order n + 1,
    every pole at p, gains by Ackermann's formula, not by the companion-form shortcut of
    ReferencePfc, since the augmented A is not a companion matrix), and the law applies
    u = [r - (r - y) alpha^n1 - P x^] / H - d^, clipped; the observer sees the clipped u.
    `estimate` (inherited) returns [x^; d^]."""

    def __init__(self, a, b, alpha=0.9, n1=8, observer=REDUCED_ORDER, pole=0.5,
                 u_min=-315.0, u_max=315.0):
        plain = ReferencePfc(a, b, alpha=alpha, n1=n1, observer=FULL_ORDER, pole=pole,
                             u_min=u_min, u_max=u_max)
        n = plain.n
        self.n = n
        self.P, self.H, self.alpha_n1 = plain.P, plain.H, plain.alpha_n1
        self.u_min, self.u_max = u_min, u_max
        A = np.zeros((n + 1, n + 1))
        A[:n, :n] = plain.A
        A[:n, n] = plain.B
        A[n, n] = 1.0
        B = np.concatenate((plain.B, [0.0]))
        C = np.zeros(n + 1)
        C[0] = 1.0
        self.A, self.B, self.C = A, B, C
        self.kind = observer
        if observer == FULL_ORDER:
            self.L = _observer_gain(A, C, pole)
            self.z = np.zeros(n + 1)  # [x^; d^]
        else:
            Aaa, Aab = A[0, 0], A[0, 1:]
            Aba, Abb = A[1:, 0], A[1:, 1:]
            Ba, Bb = B[0], B[1:]
            self.K = _observer_gain(Abb, Aab, pole)
            F = Abb - np.outer(self.K, Aab)
            self.F = F
            self.Gy = F @ self.K + Aba - self.K * Aaa
            self.Gu = Bb - self.K * Ba
            self.z = np.zeros(n)  # eta for [x2 .. xn, d]
        self.x_hat = np.zeros(n)
        self.d_hat = 0.0
        self.u = 0.0

    def update(self, r: float, y: float) -> float:
        xd = self.estimate(y)
        x, d = xd[: self.n], xd[self.n]
        u = (r - (r - y) * self.alpha_n1 - self.P @ x) / self.H - d
        u = min(max(u, self.u_min), self.u_max)
        if self.kind == FULL_ORDER:
            self.z = self.A @ self.z + self.B * u + self.L * (y - self.C @ self.z)
        else:
            self.z = self.F @ self.z + self.Gy * y + self.Gu * u
        self.x_hat, self.d_hat, self.u = x, d, u
        return u


def run_loop(ref, samples: int, r: float = 100.0, plant=None, outputs=None):
    """Closes the loop of pfc_testing.loop.closed_loop with the reference controller `ref`
    instead of the FMU: returns (ys, {name: [values]}) for the FMU's output names (u,
    position_estimate, x_hat[1..8], and disturbance_estimate for the offset-free one)."""
    from .loop import OUTPUTS
    from .plant import ArxPlant

    plant = ArxPlant() if plant is None else plant
    names = OUTPUTS if outputs is None else outputs
    ys, rec = [], {n: [] for n in names}
    for _ in range(samples):
        y = plant.output()
        ys.append(y)
        u = ref.update(r, y)
        values = {"u": u, "position_estimate": ref.x_hat[0],
                  "disturbance_estimate": getattr(ref, "d_hat", 0.0)}
        for i in range(8):
            values[f"x_hat[{i+1}]"] = ref.x_hat[i] if i < len(ref.x_hat) else 0.0
        for n in names:
            rec[n].append(values[n])
        plant.advance(u)
    return ys, rec
