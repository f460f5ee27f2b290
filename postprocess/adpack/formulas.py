r"""The adhesion number and the time-step factor: the one Python source of rules the decks share (issue 13).

.. math::  Ad = \frac{w}{2 \rho_p U_0^2 R}, \qquad R = \frac{r_p}{2}

(seed §3.1; physics.md §10), with w the work of adhesion [J/m²], ρ_p the particle density [kg/m³], U_0 the
injection speed [m/s] and R the effective radius of two equal spheres of radius r_p.  Solved for U_0 it
gives the injection speed of a requested Ad (``adpack run --Ad``, ``adpack study --Ad``), solved for w the
work of adhesion of the ``fig3`` study preset.

This module imports nothing heavy, so ``adpack run`` can use it.  The one copy that must remain is the
deposition deck's ``variable Ad`` (``inputs/deposition.lmp``, written to params.json; a deck cannot import
Python): ``tests/integration/test_rules_decks.py`` compares it with :func:`adhesion_number` at several
parameter points.
"""

from __future__ import annotations

import math


def _check_positive(what: str, **values: float) -> None:
    for name, value in values.items():
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{what}: {name} must be positive, got {value!r}")


def adhesion_number(w: float, rho: float, U0: float, rp: float) -> float:
    """Ad = w / (2 ρ U0² R) with R = rp / 2 (SI units in, dimensionless out).

    Raises
    ------
    ValueError
        Naming the parameter if rho, U0 or rp is not positive or w is negative.
    """
    _check_positive("adhesion number", rho=rho, U0=U0, rp=rp)
    if not (math.isfinite(w) and w >= 0):
        raise ValueError(f"adhesion number: w must be >= 0, got {w!r}")
    return float(w / (2.0 * rho * U0**2 * (0.5 * rp)))


def injection_speed(Ad: float, w: float, rho: float, rp: float) -> float:
    """The U0 of adhesion number ``Ad``: U0 = sqrt(w / (2 ρ Ad R)), R = rp / 2; ValueError unless all are > 0."""
    _check_positive("injection speed", Ad=Ad, w=w, rho=rho, rp=rp)
    return math.sqrt(w / (2.0 * rho * Ad * 0.5 * rp))


def work_of_adhesion(Ad: float, rho: float, U0: float, rp: float) -> float:
    """The w of adhesion number ``Ad``: w = 2 ρ U0² R Ad, R = rp / 2; ValueError unless all are > 0."""
    _check_positive("work of adhesion", Ad=Ad, rho=rho, U0=U0, rp=rp)
    return Ad * 2.0 * rho * U0**2 * 0.5 * rp


#: dt_factor of the physics.md 12.5 rule (t_c/50, T0/50, T_R/5), kept with the reduced-stiffness model
RESOLVED_DT_FACTOR = 0.02
#: dt_factor of the physical material in a deposition (impacts bounce): inside the physical model's
#: seed-to-seed spread at the packing scale (docs/accuracy_cost.md), 2.5x fewer steps
BOUNCING_DT_FACTOR = 0.05


def auto_dt_factor(stiffness_scale: float) -> float:
    """The decks' ``dt_factor auto``: 0.02 with a reduced-stiffness model (λ < 1), 0.05 with λ = 1.

    One approximation per scene: the reduced model already lengthens the step where impacts stick, and where
    they bounce it is not safe but the coarser step is (docs/accuracy_cost.md). The deck's copy is in
    ``inputs/model.lmp``; ``tests/integration/test_rules_decks.py`` ties the two together.

    Raises
    ------
    ValueError
        If ``stiffness_scale`` is not in (0, 1].
    """
    if not (math.isfinite(stiffness_scale) and 0.0 < stiffness_scale <= 1.0):
        raise ValueError(f"dt_factor auto: stiffness_scale must be in (0, 1], got {stiffness_scale!r}")
    return RESOLVED_DT_FACTOR if stiffness_scale < 1.0 else BOUNCING_DT_FACTOR
