r"""The seed's Ad collapse: do cases that reach one adhesion number by different (r_p, U0, w) pack alike?

Liu, Li & Chen's central claim is that φ and Z depend on the particles and the injection only through
Ad = w / (2 ρ U0² R) (seed §3.2, Table III). A study that holds several (r_p, U0, w) triples with the same
Ad tests it directly. This module groups a study's case summaries by Ad and measures, for each group, how
far apart its triples are: the spread of the means and the largest pairwise difference in units of its
combined standard error,

.. math:: \max_{a<b} |m_a - m_b| / \sqrt{s_a^2 + s_b^2},

which is the number a reader compares with 2 (the collapse holds within the error bars below it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

#: the quantities compared within a group (keys of a case summary's ``means`` and ``sems``)
COLLAPSE_QUANTITIES: tuple[str, ...] = ("phi_slab", "Z_geometric_mean")

#: two adhesion numbers are the same one when they differ by less than this fraction (a U0 written with
#: eight digits, as in ``--case 2e-6,0.35355339,0.03``, gives Ad to about 1e-8)
SAME_AD_RELATIVE = 1e-4


class CaseLike(Protocol):
    """What a group needs of a case: :class:`adpack.study.CaseSummary` has it."""

    label: str
    rp: float
    U0: float
    w: float
    Ad: float | None
    means: dict[str, float]
    sems: dict[str, float]


@dataclass(frozen=True)
class CollapseGroup:
    """Cases of one Ad reached by at least two different (r_p, U0, w).

    Attributes
    ----------
    Ad : float
        The group's adhesion number (that of its first case).
    cases : tuple
        The case summaries, in the study's order.
    spread : dict
        Per quantity, the largest mean minus the smallest.
    max_sigma : dict
        Per quantity, the largest pairwise |difference of means| / sqrt(sem_a² + sem_b²); NaN where a pair
        lacks a standard error (a case of one run) or both errors are zero.
    """

    Ad: float
    cases: tuple
    spread: dict[str, float]
    max_sigma: dict[str, float]


def _triple(case: CaseLike) -> tuple[float, float, float]:
    return (float(case.rp), float(case.U0), float(case.w))


def _finite(value: float | None) -> bool:
    return value is not None and math.isfinite(value)


def pairwise_max_sigma(means: Sequence[float], sems: Sequence[float]) -> float:
    """Largest |m_a − m_b| / sqrt(s_a² + s_b²) over all pairs; NaN if any pair's error is unknown or zero.

    Examples
    --------
    >>> pairwise_max_sigma([0.20, 0.25], [0.01, 0.0])
    5.000000000000001
    """
    worst = 0.0
    for a in range(len(means)):
        for b in range(a + 1, len(means)):
            combined = math.hypot(sems[a], sems[b]) if _finite(sems[a]) and _finite(sems[b]) else math.nan
            if not combined > 0.0:
                return math.nan
            worst = max(worst, abs(means[a] - means[b]) / combined)
    return worst


def collapse_groups(cases: Sequence[CaseLike], relative: float = SAME_AD_RELATIVE) -> list[CollapseGroup]:
    """Group cases by Ad (equal within ``relative``); keep groups of two or more different triples.

    Cases without a positive Ad are left out. Groups come in order of their first case; a case joins the
    first group whose Ad it matches. Quantities without a finite mean in some case of a group get NaN.
    """
    if not relative >= 0.0:
        raise ValueError(f"relative tolerance {relative}: must be >= 0")
    buckets: list[list[CaseLike]] = []
    for case in cases:
        if not (_finite(case.Ad) and case.Ad > 0.0):
            continue
        for bucket in buckets:
            if abs(case.Ad - bucket[0].Ad) <= relative * bucket[0].Ad:
                bucket.append(case)
                break
        else:
            buckets.append([case])
    groups = []
    for bucket in buckets:
        if len({_triple(c) for c in bucket}) < 2:
            continue
        spread, max_sigma = {}, {}
        for q in COLLAPSE_QUANTITIES:
            means = [c.means.get(q, math.nan) for c in bucket]
            sems = [c.sems.get(q, math.nan) for c in bucket]
            if not all(_finite(m) for m in means):
                spread[q] = max_sigma[q] = math.nan
                continue
            spread[q] = max(means) - min(means)
            max_sigma[q] = pairwise_max_sigma(means, sems)
        groups.append(CollapseGroup(float(bucket[0].Ad), tuple(bucket), spread, max_sigma))
    return groups


def collapse_rows(groups: Sequence[CollapseGroup]) -> tuple[list[str], list[list]]:
    """Header and rows of ``study_collapse.csv``: one row per case, with its group's spread and max_sigma."""
    header = ["Ad", "label", "rp", "U0", "w"]
    for q in COLLAPSE_QUANTITIES:
        header += [f"{q}_mean", f"{q}_sem"]
    for q in COLLAPSE_QUANTITIES:
        header += [f"group_{q}_spread", f"group_{q}_max_sigma"]
    rows = []
    for group in groups:
        for case in group.cases:
            row: list = [group.Ad, case.label, case.rp, case.U0, case.w]
            for q in COLLAPSE_QUANTITIES:
                row += [case.means.get(q), case.sems.get(q)]
            for q in COLLAPSE_QUANTITIES:
                row += [group.spread[q], group.max_sigma[q]]
            rows.append(row)
    return header, rows


def describe(group: CollapseGroup) -> str:
    """One line for a terminal: the group's Ad, how many triples, and the spreads in value and in sigma."""
    parts = []
    for q, name in zip(COLLAPSE_QUANTITIES, ("φ", "Z")):
        sigma = group.max_sigma[q]
        sigma_text = f"{sigma:.1f} combined s.e." if math.isfinite(sigma) else "no s.e."
        parts.append(f"{name} spread {group.spread[q]:.4f} (largest pair {sigma_text})")
    return f"Ad collapse at Ad = {group.Ad:.4g}, {len(group.cases)} triples: " + "; ".join(parts)
