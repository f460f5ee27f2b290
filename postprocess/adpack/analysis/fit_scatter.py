r"""How far a study's cases scatter about the seed's fits, regime by regime.

The seed (Liu, Li & Chen) makes its collapse claim from a grid of (r_p, U0, w) (its Table II) drawn as φ(Ad)
and Z(Ad) against two fits (§3.2, Figs. 3 and 4): φ = φ_RCP − 0.134 Ad^0.513 (its Eq. 10) and
Z = 3.915 − 1.113 log10 Ad, with the asymptotes φ → 1/8 and Z → 2 for Ad > 20 (§4). This module measures
that claim for a study: per regime of §3.1 (:data:`adpack.analysis.adhesion.REGIME_BOUNDS`), the number of
cases and the root mean square and mean of the case means' residuals about the seed's curve for that regime,

.. math:: \mathrm{RMS} = \sqrt{\tfrac{1}{n} \sum_k (m_k - f(\mathrm{Ad}_k))^2},

where the seed gives one. Which curve a regime is judged against (:func:`reference_for`):

- φ: Eq. 10 where the seed fitted it (Ad < 20: the RCP, RLP and adhesion regimes), 1/8 from 20 on (the
  asymptotic regime);
- Z: the log fit where the seed fitted it (1 ≤ Ad < 20), 2 from 20 on; below Ad = 1 the seed gives a range
  (4–6), not a curve, so those regimes have no Z residual.

An RMS much larger than the cases' own standard errors says the law does not collapse onto the seed's curve
there; the mean residual says in which direction.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from .adhesion import REGIME_BOUNDS, phi_reference, regime, z_reference
from .collapse import CaseLike

#: the seed's asymptotes for Ad > 20 (§4: "φ approaches 0.125 and Z approaches 2")
PHI_ASYMPTOTE = 0.125
Z_ASYMPTOTE = 2.0
#: the upper end of both fits' range (§3.2) and the lower end of the Z fit's
FIT_MAX_AD = 20.0
Z_FIT_MIN_AD = 1.0


@dataclass(frozen=True)
class RegimeScatter:
    """The residuals of one regime's cases about the seed's curves.

    Attributes
    ----------
    regime : str
        ``RCP``, ``RLP``, ``adhesion`` or ``asymptotic`` (seed §3.1).
    n_cases : int
        Cases of the study in the regime (with a finite mean φ).
    phi_reference, z_reference : str
        What the residuals are taken about ("" where the seed gives no curve).
    phi_rms, phi_mean : float
        RMS and mean of φ − reference over the cases (NaN without cases or reference).
    z_rms, z_mean : float
        The same for the geometric Z.
    phi_sem_rms : float
        RMS of the cases' own standard errors of φ (NaN where none has one): the scatter the seeds alone give.
    """

    regime: str
    n_cases: int
    phi_reference: str
    z_reference: str
    phi_rms: float
    phi_mean: float
    z_rms: float
    z_mean: float
    phi_sem_rms: float


def reference_for(quantity: str, ad: float) -> tuple[float, str] | None:
    """The seed's value of ``quantity`` (``phi`` or ``Z``) at ``ad`` and its name, or None where it has none.

    Examples
    --------
    >>> reference_for("Z", 0.5) is None
    True
    >>> reference_for("phi", 48.0)
    (0.125, 'asymptote 1/8 (§4)')
    """
    if not ad > 0.0:
        raise ValueError(f"reference_for: Ad must be > 0, got {ad!r}")
    if quantity == "phi":
        if ad < FIT_MAX_AD:
            return float(phi_reference(ad)), "Eq. 10"
        return PHI_ASYMPTOTE, "asymptote 1/8 (§4)"
    if quantity == "Z":
        if Z_FIT_MIN_AD <= ad < FIT_MAX_AD:
            return float(z_reference(ad)), "3.915 − 1.113 log10 Ad"
        if ad >= FIT_MAX_AD:
            return Z_ASYMPTOTE, "asymptote 2 (§4)"
        return None
    raise ValueError(f"reference_for: quantity must be 'phi' or 'Z', got {quantity!r}")


def _rms_and_mean(residuals: Sequence[float]) -> tuple[float, float]:
    if not residuals:
        return math.nan, math.nan
    n = len(residuals)
    return math.sqrt(sum(r * r for r in residuals) / n), sum(residuals) / n


def _finite(value: float | None) -> bool:
    return value is not None and math.isfinite(value)


def regime_scatter(cases: Sequence[CaseLike]) -> list[RegimeScatter]:
    """One :class:`RegimeScatter` per regime of §3.1 that holds a case, in increasing Ad.

    Cases without a positive Ad or a finite mean φ are left out; a case without a finite mean Z counts for
    φ only.
    """
    by_regime: dict[str, list[CaseLike]] = {}
    for case in cases:
        if not (_finite(case.Ad) and case.Ad > 0.0 and _finite(case.means.get("phi_slab"))):
            continue
        by_regime.setdefault(regime(case.Ad), []).append(case)
    rows = []
    for name, _ in REGIME_BOUNDS:
        members = by_regime.get(name)
        if not members:
            continue
        phi_res, z_res, phi_names, z_names, sems = [], [], set(), set(), []
        for case in members:
            phi_ref = reference_for("phi", case.Ad)
            if phi_ref is not None:
                phi_res.append(case.means["phi_slab"] - phi_ref[0])
                phi_names.add(phi_ref[1])
            z_ref = reference_for("Z", case.Ad)
            z = case.means.get("Z_geometric_mean")
            if z_ref is not None and _finite(z):
                z_res.append(z - z_ref[0])
                z_names.add(z_ref[1])
            sem = case.sems.get("phi_slab")
            if _finite(sem):
                sems.append(sem)
        phi_rms, phi_mean = _rms_and_mean(phi_res)
        z_rms, z_mean = _rms_and_mean(z_res)
        sem_rms = math.sqrt(sum(s * s for s in sems) / len(sems)) if sems else math.nan
        rows.append(
            RegimeScatter(
                name,
                len(members),
                " and ".join(sorted(phi_names)),
                " and ".join(sorted(z_names)),
                phi_rms,
                phi_mean,
                z_rms,
                z_mean,
                sem_rms,
            )
        )
    return rows


def scatter_rows(rows: Sequence[RegimeScatter]) -> tuple[list[str], list[list]]:
    """Header and rows of ``study_fit_scatter.csv``."""
    header = [
        "regime",
        "n_cases",
        "phi_reference",
        "phi_rms",
        "phi_mean_residual",
        "phi_sem_rms",
        "Z_reference",
        "Z_rms",
        "Z_mean_residual",
    ]
    body = [
        [r.regime, r.n_cases, r.phi_reference, r.phi_rms, r.phi_mean, r.phi_sem_rms, r.z_reference, r.z_rms, r.z_mean]
        for r in rows
    ]
    return header, body


def describe_scatter(row: RegimeScatter) -> str:
    """One line for a terminal: the regime, its cases and both RMS residuals."""

    def number(value: float) -> str:
        return f"{value:+.3f}" if math.isfinite(value) else "—"

    z_text = (
        f"Z RMS {row.z_rms:.3f} (mean {number(row.z_mean)}) about {row.z_reference}"
        if row.z_reference
        else "Z: no curve in the seed"
    )
    return (
        f"fit scatter, {row.regime} ({row.n_cases} cases): φ RMS {row.phi_rms:.4f} (mean {number(row.phi_mean)}) "
        f"about {row.phi_reference}; {z_text}"
    )
