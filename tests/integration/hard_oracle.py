"""Reference values for the hard-case tests, computed here from physics.md alone (no plugin/core code):
the dimensionless head-on JKR collision of §9 (an ODE integrated with scipy), the Hertz maximum overlap,
the JKR elastic potential U(x) of §9.2 and the damping coefficient alpha_exact (4.4).

Units of §9: overlaps in delta_C, speeds in v* = sqrt(F_C delta_C / m*), times in t* = sqrt(m* delta_C / F_C).
In these units the head-on problem depends only on alpha and V/v* (§9, "key fact"):
    zeta'' = -f(x(zeta)) - alpha sqrt(2 x / 6^{1/3}) zeta',   f = 4x^3 - 4x^{3/2}   ((2.1), (4.2))
with zeta = delta/delta_C and x = a/a0 the root of (2.2) on the branch x >= 6^{-2/3}.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

CBRT6 = 6.0 ** (1.0 / 3.0)
X_SEPARATION = 6.0 ** (-2.0 / 3.0)  # x at delta = -delta_C (§2 table)
X_FIRST_TOUCH = (2.0 / 3.0) ** (2.0 / 3.0)  # x at delta = 0
EQUILIBRIUM_OVERLAP_RATIO = 2.0 / 3.0 * CBRT6  # 1.211414 (§2 table)
HYSTERESIS_LOSS = 0.935503  # (9.1): energy lost per stick/bounce cycle, in F_C delta_C


def alpha_exact(e: float) -> float:
    """(4.4): the damping factor for which a w = 0 Hertz impact has restitution e."""
    if e >= 1.0:
        return 0.0
    log_e = math.log(e)
    return -math.sqrt(5.0) * log_e / math.sqrt(log_e**2 + math.pi**2)


def overlap_ratio(x):
    """(2.2): delta/delta_C as a function of x = a/a0."""
    return CBRT6 * (2.0 * x * x - 4.0 / 3.0 * np.sqrt(x))


def contact_radius_ratio(ov: float) -> float:
    """x(delta/delta_C), root of (2.2) on the physical branch: the closed form (2.7), then one Newton step on
    (2.2) itself (so an error in the closed form would show as a residual, see contact_radius_ratio_exact)."""
    ov = max(ov, -1.0)
    s = math.sqrt(1.0 + ov**3)
    k = (2.0 + ov**3 + 2.0 * s) ** (1.0 / 3.0)
    k2 = ov * ov / k
    k3 = math.sqrt(ov + k2 + k)
    x = 6.0 ** (-2.0 / 3.0) * (k3 + math.sqrt(max(0.0, 2.0 * ov - k2 - k + 4.0 / k3)))
    slope = CBRT6 * (4.0 * x - 2.0 / (3.0 * math.sqrt(x)))
    if slope > 1e-3:
        x -= (overlap_ratio(x) - ov) / slope
    return x


def contact_radius_ratio_exact(ov: float) -> float:
    """The same root by bracketing (brentq): slow, for checking contact_radius_ratio."""
    ov = max(ov, -1.0)
    if ov == -1.0:
        return X_SEPARATION
    hi = 1.0
    while overlap_ratio(hi) < ov:
        hi *= 2.0
    return brentq(lambda x: overlap_ratio(x) - ov, X_SEPARATION, hi, xtol=1e-15, rtol=1e-15)


def contact_radius_ratios(ov: np.ndarray, iterations: int = 60) -> np.ndarray:
    """Vectorised x(delta/delta_C) by bisection on [6^{-2/3}, x_hi] (for long time series)."""
    ov = np.maximum(np.asarray(ov, dtype=float), -1.0)
    lo = np.full_like(ov, X_SEPARATION)
    hi = np.maximum(1.0, np.sqrt(np.abs(ov) / (2.0 * CBRT6)) * 2.0 + 1.0)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        below = overlap_ratio(mid) < ov
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    return 0.5 * (lo + hi)


def force_ratio(x):
    """(2.1): F_ne/F_C."""
    return 4.0 * x**3 - 4.0 * x**1.5


def jkr_potential(x):
    """§9.2: elastic energy stored in a JKR contact, dU = F_ne d(delta), in units F_C delta_C, with U = 0 at
    first touch (delta = 0): U(x) = 6^{1/3}[3.2 x^5 - (16/3) x^{7/2} + (4/3) x^2] - U(x(0))."""

    def antiderivative(x):
        return CBRT6 * (3.2 * x**5 - 16.0 / 3.0 * x**3.5 + 4.0 / 3.0 * x**2)

    return antiderivative(x) - antiderivative(X_FIRST_TOUCH)


@dataclass(frozen=True)
class HeadOn:
    stuck: bool
    restitution: float  # rebound speed / impact speed (0 if stuck)
    max_overlap_ratio: float  # largest delta/delta_C during the contact


def head_on(speed_ratio: float, alpha: float, break_ratio: float = -1.0, t_end: float | None = None) -> HeadOn:
    """The head-on collision at V/v* = speed_ratio: contact forms at zeta = 0 moving inward, breaks at
    zeta = break_ratio (D1 neck: -1). Stuck if it has not broken by t_end (default: 200 JKR periods)."""

    def rhs(_, y):
        zeta, rate = y
        x = contact_radius_ratio(zeta)
        return [rate, -force_ratio(x) - alpha * math.sqrt(2.0 * x / CBRT6) * rate]

    def broken(_, y):
        return y[0] - break_ratio

    broken.terminal = True
    broken.direction = -1
    # resolve the contact: time scale min(Hertz time ~ V^{-1/5}, JKR period)
    t_end = t_end if t_end is not None else 200 * 6.313
    sol = solve_ivp(
        rhs,
        (0.0, t_end),
        [0.0, speed_ratio],
        method="DOP853",
        rtol=1e-10,
        atol=1e-12,
        events=broken,
        max_step=0.05 * min(1.0, speed_ratio ** (-0.2)),
        dense_output=False,
    )
    zeta_max = float(np.max(sol.y[0]))
    if sol.status == 1:
        return HeadOn(False, float(-sol.y_events[0][0][1] / speed_ratio), zeta_max)
    return HeadOn(True, 0.0, zeta_max)


def hertz_max_overlap(m_eff: float, speed: float, E_eff: float, R: float) -> float:
    """Largest overlap of an undamped, non-adhesive Hertz impact: (15 m* V^2 / (16 E sqrt(R)))^{2/5}."""
    return (15.0 * m_eff * speed**2 / (16.0 * E_eff * math.sqrt(R))) ** 0.4


@dataclass(frozen=True)
class TimeScales:
    """The time scales a pair's time step is set against (physics.md 12.5), in s."""

    hertz: float  # (9.5): undamped Hertz contact time t_c at the impact speed
    jkr: float  # (9.6): JKR period T0 = 6.313 t*; inf without adhesion (w = 0)
    rayleigh: float  # 12.5: Rayleigh time T_R of the smallest particle

    def deck_timestep(self, dt_factor: float = 0.02) -> float:
        """The rule of inputs/model.lmp: dt_factor * min(t_c, T0, 10 T_R)."""
        return float(dt_factor * min(self.hertz, self.jkr, 10 * self.rayleigh))

    def advised_timestep(self) -> float:
        """The pair style's advice (12.5): min(t_c/50, T0/50, T_R/5)."""
        return min(self.hertz / 50, self.jkr / 50, self.rayleigh / 5)


def time_scales(
    m_eff: float, R: float, E: float, nu: float, w: float, speed: float, r_min: float, density: float
) -> TimeScales:
    """The Hertz contact time (9.5) at ``speed``, the JKR period T0 = 6.313 t* (9.6) and the Rayleigh time T_R
    (12.5) of ``r_min``, for a pair of one material (E, nu, w) with effective radius R and reduced mass m*."""
    E_eff = E / (2.0 * (1.0 - nu * nu))
    t_hertz = 2.868265699195333 * (m_eff**2 / (R * E_eff**2 * speed)) ** 0.2
    T0 = math.inf
    if w > 0:
        F_C = 1.5 * math.pi * w * R
        a0 = (4.5 * math.pi * w * R**2 / E_eff) ** (1.0 / 3.0)
        delta_C = a0**2 / (2.0 * CBRT6 * R)
        T0 = 6.31300 * math.sqrt(m_eff * delta_C / F_C)
    G = E / (2.0 * (1.0 + nu))
    return TimeScales(t_hertz, T0, math.pi * r_min * math.sqrt(density / G) / (0.1631 * nu + 0.8766))


def deck_timestep(
    m_eff: float,
    R: float,
    E: float,
    nu: float,
    w: float,
    speed: float,
    r_min: float,
    density: float,
    dt_factor: float = 0.02,
) -> float:
    """The time step rule of inputs/model.lmp (physics.md 12.5): dt_factor * min(t_c(V), T0, 10 T_R), with the
    Hertz contact time (9.5), the JKR period T0 = 6.313 t* (9.6) and the Rayleigh time T_R of r_min.
    tests/integration/test_rules_decks.py ties it to the decks' own dt."""
    return time_scales(m_eff, R, E, nu, w, speed, r_min, density).deck_timestep(dt_factor)
