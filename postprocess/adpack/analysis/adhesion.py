r"""The adhesion number Ad, its regime, and the seed's fits φ(Ad) and Z(Ad).

Adhesion number (seed §3.1; physics.md §10; computed by :func:`adpack.formulas.adhesion_number`)

.. math::  Ad = \frac{w}{2 \rho_p U_0^2 R}, \qquad R = \frac{r_p}{2},

with w the work of adhesion (J/m²), ρ_p the particle density (kg/m³), U_0 the
deposition speed (m/s) and R the effective radius of two equal spheres of
radius r_p (physics.md 1.3).  Ad = 48 for r_p = 1 μm, U_0 = 0.5 m/s,
w = 30 mJ/m², ρ_p = 2500 kg/m³ (seed Table III, case a).

Regimes (seed §3.1): RCP for Ad ≤ 0.01, RLP for 0.01 < Ad < 1, adhesion for
1 ≤ Ad < 20, asymptotic for Ad ≥ 20.

Reference fits (seed eq. 10 and §3.2)

.. math::

    \phi_{RCP} - \phi = 0.134\, Ad^{0.513},\quad \phi_{RCP} = 0.64; \qquad
    Z = 3.915 - 1.113 \log_{10} Ad .

The logarithm is decimal: it reproduces Table III (Ad = 9.6 → Z = 2.82 against
2.80).  Both fits describe the adhesion regime; the seed's data level off
for Ad > 20 (φ → 0.128, Z → 2.09).
"""

from __future__ import annotations

import numpy as np

from ..formulas import adhesion_number as adhesion_number  # the one source of Ad (re-exported)

PHI_RCP = 0.64
PHI_FIT_ALPHA = 0.134
PHI_FIT_ALPHA_ERROR = 0.005
PHI_FIT_LAMBDA = 0.513
PHI_FIT_LAMBDA_ERROR = 0.016
Z_FIT_INTERCEPT = 3.915
Z_FIT_SLOPE = 1.113

#: seed Table III: Ad, phi, mean Z, normal-fit mean of Z, its variance (cases a..g)
SEED_TABLE_III: tuple[tuple[float, float, float, float, float], ...] = (
    (48.0, 0.155, 2.24, 2.166, 0.841),
    (9.6, 0.265, 2.80, 2.738, 0.992),
    (4.8, 0.372, 3.18, 3.035, 1.109),
    (2.4, 0.436, 3.49, 3.319, 1.136),
    (0.96, 0.536, 4.11, 3.761, 1.274),
    (2.5e-4, 0.642, 4.77, 4.505, 1.272),
    (8.9e-5, 0.641, 5.69, 5.648, 1.334),
)

#: upper bounds of the regimes (seed §3.1), in increasing order
REGIME_BOUNDS: tuple[tuple[str, float], ...] = (("RCP", 0.01), ("RLP", 1.0), ("adhesion", 20.0), ("asymptotic", np.inf))


def regime(ad: float) -> str:
    """Packing regime of seed §3.1 for adhesion number ``ad``."""
    if not ad >= 0:
        raise ValueError(f"regime: Ad must be >= 0, got {ad!r}")
    if ad <= REGIME_BOUNDS[0][1]:
        return "RCP"
    for name, upper in REGIME_BOUNDS[1:]:
        if ad < upper:
            return name
    return "asymptotic"


def phi_reference(ad: np.ndarray | float) -> np.ndarray | float:
    """Seed eq. 10: φ = φ_RCP − 0.134 Ad^0.513."""
    return PHI_RCP - PHI_FIT_ALPHA * np.power(ad, PHI_FIT_LAMBDA)


def z_reference(ad: np.ndarray | float) -> np.ndarray | float:
    """Seed §3.2: Z = 3.915 − 1.113 log10(Ad)."""
    return Z_FIT_INTERCEPT - Z_FIT_SLOPE * np.log10(ad)


def adhesion_summary(params: dict) -> dict:
    """Ad, its regime and the reference φ, Z from a run's parameters (keys rp, rho, w, U0; SI).

    Raises
    ------
    KeyError
        If a key is missing (the message names it).
    """
    missing = [key for key in ("rp", "rho", "w", "U0") if key not in params]
    if missing:
        raise KeyError(f"run parameters lack {', '.join(missing)} (needed for Ad)")
    ad = adhesion_number(float(params["w"]), float(params["rho"]), float(params["U0"]), float(params["rp"]))
    summary = {
        "Ad": ad,
        "regime": regime(ad),
        "phi_reference": float(phi_reference(ad)) if ad > 0 else PHI_RCP,
        "Z_reference": float(z_reference(ad)) if ad > 0 else None,
    }
    if "Ad" in params:
        summary["Ad_from_params"] = float(params["Ad"])  # as the deck computed it, for comparison
    return summary
