"""The named case lists of ``adpack study --preset`` (the seed's Table I, Table III, Table II's grid, Fig. 3), the
rules that turn an adhesion number into a case, and the seed's tables shipped with the package.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from importlib import resources

from .. import formulas, scenes
from .layout import Case

#: the seed paper's density (Table II), used to turn the presets' Ad into (rp, U0, w)
SEED_RHO = 2500.0
#: lowest injection speed of the fig3 preset (the seed's own runs at Ad = 80 - 500 used 0.2 m/s)
FIG3_MIN_U0 = 0.2


@dataclass(frozen=True)
class Preset:
    """A named list of cases with a one-line description and deck values it fixes.

    Attributes
    ----------
    name : str
    description : str
        One line: what the cases are and how they were chosen.
    cases : tuple of Case
    params : tuple of (str, str)
        Deck variables the preset fixes for every run (they cannot be passed through).
    """

    name: str
    description: str
    cases: tuple[Case, ...]
    params: tuple[tuple[str, str], ...] = ()


def ad_label(Ad: float) -> str:
    """The label of an --Ad case: ``Ad<Ad>``."""
    return f"Ad{Ad:g}"


def triple_label(rp: float, U0: float, w: float) -> str:
    """The label of an explicit (rp, U0, w) case: ``rp<rp>_U0<U0>_w<w>``."""
    return f"rp{rp:g}_U0{U0:g}_w{w:g}"


def case_from_ad(label: str, Ad: float, rp: float, w: float, rho: float) -> Case:
    """The case ``label`` of adhesion number ``Ad`` with radius ``rp``, work of adhesion ``w`` and density ``rho``
    (U0 from Ad)."""
    return Case(label, rp, scenes.injection_speed_for(Ad, w, rho, rp), w)


#: the fig3 preset's highest injection speed is the base case's speed at this Ad: below it w is lowered instead
#: (at r_p = 1 um and w = 30 mJ/m^2 raising U0 would reach 110 m/s at Ad = 1e-3, where the Hertz estimate of the
#: largest overlap at E = 0.3 GPa is 0.75 r_p; at 3.46 m/s, the Ad = 1 speed, it is 0.05 r_p)
FIG3_MAX_U0_AD = 1.0


def fig3_case(
    Ad: float,
    rp: float = 1e-6,
    w: float = 0.03,
    rho: float = SEED_RHO,
    min_U0: float = FIG3_MIN_U0,
    max_U0_Ad: float = FIG3_MAX_U0_AD,
) -> Case:
    """The fig3 rule: rp and w fixed, U0 from Ad, within [min_U0, U0(max_U0_Ad)]; outside it w from Ad.

    Where Ad's U0 would be below ``min_U0`` (high Ad), U0 = ``min_U0``; where it would be above the base case's
    speed at ``max_U0_Ad`` (low Ad), U0 is that speed. In both cases w = 2 rho U0^2 R Ad.

    Parameters
    ----------
    Ad : float
        Adhesion number (> 0).
    rp, w, rho : float
        Radius [m], work of adhesion [J/m²] and density [kg/m³] of the base case.
    min_U0 : float
        Lowest admitted injection speed [m/s].
    max_U0_Ad : float
        The adhesion number whose base-case speed is the highest admitted injection speed.
    """
    U0 = scenes.injection_speed_for(Ad, w, rho, rp)
    clamped = min(max(U0, min_U0), scenes.injection_speed_for(max_U0_Ad, w, rho, rp))
    if clamped != U0:
        U0, w = clamped, formulas.work_of_adhesion(Ad, rho, clamped, rp)
    return Case(ad_label(Ad), rp, U0, w)


_TABLE1 = (
    Case("a-Ad48", 1e-6, 0.5, 0.03),
    Case("b-Ad9.6", 5e-6, 0.5, 0.03),
    Case("c-Ad4.8", 10e-6, 0.5, 0.03),
)

FIG3_AD = (1e-3, 1e-2, 0.1, 0.5, 1.0, 2.4, 4.8, 9.6, 20.0, 48.0, 100.0, 500.0)

#: seed Table III on the likely triples (docs/reproduction.md, "Table III's cases"): a, b, c are Table I's rows
#: (U0 0.5 m/s, w 30 mJ/m^2, Ad = 48 / rp[um]); d = 2.4 is rp = 20 um at 0.5 m/s (a-e one size series) or
#: rp = 5 um at 1 m/s (Table II's grid, Fig. 1c): the seed does not say which, both are run; e = 0.96 is
#: rp = 50 um at 0.5 m/s; f = 2.5e-4 is (10 um, 4 m/s, 0.1 mJ/m^2) and g = 8.9e-5 (50 um, 3 m/s, 0.1 mJ/m^2),
#: the only round triples of Table II's values with those Ad
_TABLE3 = _TABLE1 + (
    Case("d1-Ad2.4", 20e-6, 0.5, 0.03),
    Case("d2-Ad2.4", 5e-6, 1.0, 0.03),
    Case("e-Ad0.96", 50e-6, 0.5, 0.03),
    Case("f-Ad2.5e-4", 10e-6, 4.0, 1e-4),
    Case("g-Ad8.9e-5", 50e-6, 3.0, 1e-4),
)

#: Table II's grid of the seed: rp x w x U0 (80 cases; the study figure is phi(Ad), Z(Ad) of all of them)
GRID_RP = (1e-6, 5e-6, 10e-6, 50e-6)
GRID_W = (0.03, 0.01, 1e-3, 1e-4)
GRID_U0 = (0.5, 1.0, 2.0, 5.0, 10.0)

PRESETS: dict[str, Preset] = {
    preset.name: preset
    for preset in (
        Preset(
            "table1",
            "seed Table I rows with L = 20 rp (N = 1000 in the seed): rp = 1, 5, 10 um, U0 = 0.5 m/s, "
            "w = 30 mJ/m^2 (Table III cases a, b, c: Ad = 48, 9.6, 4.8)",
            _TABLE1,
            (("L_rp", "20"),),
        ),
        Preset(
            "table3",
            "seed Table III cases a-g on the likely triples (rp um, U0 m/s, w mJ/m^2): a, b, c as table1; "
            "d (20, 0.5, 30) and (5, 1, 30); e (50, 0.5, 30); f (10, 4, 0.1); g (50, 3, 0.1)",
            _TABLE3,
            (("L_rp", "20"),),
        ),
        Preset(
            "table3-speed",
            "the collapse test of Table III d and e reached by the speed: rp = 1 um, w = 30 mJ/m^2, "
            "U0 = sqrt(w / (2 rho Ad R)) (2.236 and 3.536 m/s), with a as the reference",
            (
                _TABLE1[0],
                case_from_ad("d-Ad2.4", 2.4, 1e-6, 0.03, SEED_RHO),
                case_from_ad("e-Ad0.96", 0.96, 1e-6, 0.03, SEED_RHO),
            ),
            (("L_rp", "20"),),
        ),
        Preset(
            "grid",
            "seed Table II's grid: rp = 1, 5, 10, 50 um x w = 30, 10, 1, 0.1 mJ/m^2 x U0 = 0.5, 1, 2, 5, 10 m/s "
            "(80 cases, labels rp_U0_w)",
            tuple(Case(triple_label(rp, U0, w), rp, U0, w) for rp in GRID_RP for w in GRID_W for U0 in GRID_U0),
            (("L_rp", "20"),),
        ),
        Preset(
            "fig3",
            "phi(Ad) and Z(Ad) over Ad = 1e-3 ... 500 (12 values): rp = 1 um, w = 30 mJ/m^2, "
            "U0 = sqrt(w / (2 rho Ad R)); where that is below 0.2 m/s (Ad > 300), U0 = 0.2 m/s and "
            "w = 2 rho U0^2 R Ad (the seed: w = 50-250 mJ/m^2 at 0.2 m/s); where it is above the Ad = 1 "
            "speed 3.46 m/s (Ad < 1), U0 = 3.46 m/s and w from Ad (so that impacts stay small-strain)",
            tuple(fig3_case(Ad) for Ad in FIG3_AD),
        ),
    )
}


def preset_listing(rho: float = SEED_RHO) -> str:
    """Text of ``--list-presets``: each preset, its description and its cases."""
    lines = []
    for preset in PRESETS.values():
        lines.append(f"{preset.name}: {preset.description}")
        if preset.params:
            lines.append("  fixed: " + " ".join(f"--{k} {v}" for k, v in preset.params))
        for case in preset.cases:
            lines.append(
                f"  {case.label:<10} rp = {case.rp:.4g} m  U0 = {case.U0:.4g} m/s  w = {case.w:.4g} J/m^2  "
                f"Ad = {case.adhesion_number(rho):.4g}"
            )
    return "\n".join(lines)


def seed_table(number: int) -> list[dict[str, str]]:
    """Rows of the seed paper's Table I (``number = 1``) or III (``3``) shipped with the package.

    Returns
    -------
    list of dict
        Column name -> text, comment lines (``#``) skipped.
    """
    text = (resources.files("adpack") / "data" / f"seed_table{number}.csv").read_text(encoding="utf-8")
    body = "\n".join(line for line in text.splitlines() if line.strip() and not line.startswith("#"))
    return list(csv.DictReader(io.StringIO(body)))
