r"""The adhesion number and the time-step factor: the one Python source of rules the decks share (issue 13).

.. math::  Ad = \frac{w}{2 \rho_p U_0^2 R}, \qquad R = \frac{r_p}{2}

(seed §3.1; physics.md §10), with w the work of adhesion [J/m²], ρ_p the particle density [kg/m³], U_0 the
injection speed [m/s] and R the effective radius of two equal spheres of radius r_p.  Solved for U_0 it
gives the injection speed of a requested Ad (``adpack run --Ad``, ``adpack study --Ad``), solved for w the
work of adhesion of the ``fig3`` study preset.

This module imports nothing heavy, so ``adpack run`` can use it.  The one copy that must remain is the
deposition deck's ``variable Ad`` (``inputs/deposition.lmp``, written to params.json; a deck cannot import
Python): ``tests/integration/test_rules_decks.py`` compares it with :func:`adhesion_number` at several
parameter points.  The law's numbers (time scales, time step, reduced stiffness) are not here: the decks get
them from plugin/core through the command ``jkr/marshall/scales`` and write them to params.json.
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


#: the dt_factor ``adpack run --fidelity physical`` passes: the one at which the time step that the decks get from
#: plugin/core (command jkr/marshall/scales) is the advice of physics.md 12.5, min(t_c/50, T0/50, T_R/5)
#: (tests/integration/test_rules_decks.py checks it against the pair style's advice). dt_factor auto and
#: stiffness_scale auto are the core's rules (docs/jkr_marshall_scales.md); Python has no copy of them.
RESOLVED_DT_FACTOR = 0.02
