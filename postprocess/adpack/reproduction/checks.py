r"""Every checkable number of the seed paper, evaluated on adpack's runs (issue 26 items 3 and 7).

The numbers and the triples they come from are those of the project's list of the seed's checkable numbers
(Tables I and III, §2.2, §3.1–3.4, Figs. 3, 4, 6, 7, 8). Each becomes one :class:`CheckRow`: the seed's value,
adpack's (mean ± standard error over seeds, with the number of seeds), the difference, the band and a verdict:

``pass``
    the difference is inside the band (a bound: the bound holds);
``miss``
    it is outside, by ``difference`` (a finding, with its size);
``TBD``
    no runs of the case(s) it needs were given; ``note`` names them, ``runs`` the study that makes them.

Bands (the issue's, and where it gives none, the choice stated here): φ ±0.02 and Z ±0.15 for Tables I and III
(the fit mean and variance of Z too); φ ±0.03 for the text's numbers, Z ±0.15; the P(f) exponents ±0.1 (the
seed gives no error; 0.1 is about the spread of its four exponents); the attractive share of Fig. 7 ±0.1
around one half; the g(r) peak positions ±0.05 d (2.5 bins of the seed's 0.02 d); ΔU the seed's 4 %.

Which case is which: Table I's rows from ``seed_table1.csv``, Table III's a–g from the ``table3`` preset
(:mod:`adpack.study`; d has two candidate triples, d1 and d2, and both are checked); the sweep checks (regimes,
Eq. 10, Fig. 4, the floor) use every case of N = 1000 in an L = 20 r_p box that was given.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

from .. import study
from ..analysis.rdf_features import SEED_PEAKS
from .pooled import SEED_EXPONENTS, attractive_share, pool_exponents
from .runs import Case, CaseIndex, RunData, Statistic, statistic

BAND_TABLE_PHI = 0.02
BAND_TABLE_Z = 0.15
BAND_TEXT_PHI = 0.03
BAND_TEXT_Z = 0.15
BAND_EXPONENT = 0.1
BAND_SHARE = 0.1
BAND_PEAK = 0.05
DU_LIMIT = 0.04
#: the seed's Eq. 10 and Fig. 4 fits and their ranges of Ad
EQ10_ALPHA, EQ10_LAMBDA, PHI_RCP = 0.134, 0.513, 0.64
FIG4_INTERCEPT, FIG4_SLOPE = 3.915, -1.113
#: the seed's strong-adhesion runs (Fig. 3's black squares, Ad = 80-500)
FLOOR_AD = 80.0

#: the studies that make the runs of each check (the ``runs`` column); N = 1000 unless stated
STUDIES: dict[str, str] = {
    "table1": "adpack study --preset table1 --N 1000 --seeds 3",
    "table1-N4000": "adpack study --case 1e-6,0.5,0.03 --case 5e-6,0.5,0.03 --case 1e-5,0.5,0.03 "
    "--N 4000 --L_rp 40 --seeds 3",
    "table3": "adpack study --preset table3 --N 1000 --seeds 3",
    "speed10": "adpack study --case 1e-6,10,0.03 --case 1e-6,0.5,0.03 --N 1000 --seeds 3",
    "floor": "adpack study --case 1e-6,0.5,0.05 --case 1e-6,0.5,0.15 --case 1e-6,0.5,0.25 --case 1e-6,0.2,0.05 "
    "--N 1000 --seeds 3",
    "sweep": "adpack study --preset grid --N 1000 --seeds 3",
    "sweep2": "adpack study --preset fig3 --N 1000 --seeds 2",
    "any": "every run folder given",
}


@dataclass
class CheckRow:
    """One checkable number of the seed against adpack's runs."""

    id: str
    source: str
    quantity: str
    paper: str
    paper_value: float | None
    value: float | None
    sem: float | None
    seeds: int | None
    adpack: str
    difference: float | None
    band: str
    verdict: str
    runs: str
    note: str = ""

    def as_dict(self) -> dict:
        return asdict(self)


def _format(value: float | None, digits: int) -> str:
    return "—" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


def _with_error(stat: Statistic, digits: int) -> str:
    if math.isfinite(stat.sem):
        return f"{stat.mean:.{digits}f} ± {stat.sem:.{digits}f}"
    return f"{stat.mean:.{digits}f}"


def _tbd(
    row_id: str, source: str, quantity: str, paper: str, paper_value: float | None, band: str, runs: str, needs: str
) -> CheckRow:
    return CheckRow(
        row_id, source, quantity, paper, paper_value, None, None, None, "TBD", None, band, "TBD", runs, f"needs {needs}"
    )


def compare(
    row_id: str,
    source: str,
    quantity: str,
    paper_value: float,
    stat: Statistic | None,
    band: float,
    runs: str,
    needs: str,
    digits: int = 3,
    note: str = "",
    paper_text: str | None = None,
) -> CheckRow:
    """A number against the paper's: pass when |adpack − paper| ≤ band (TBD without a statistic).

    ``paper_text`` is the paper's value as printed (default ``paper_value`` in ``%g``).
    """
    paper = paper_text if paper_text is not None else f"{paper_value:g}"
    if stat is None:
        return _tbd(row_id, source, quantity, paper, paper_value, f"±{band:g}", runs, needs)
    difference = stat.mean - paper_value
    verdict = "pass" if abs(difference) <= band else "miss"
    return CheckRow(
        row_id,
        source,
        quantity,
        paper,
        paper_value,
        stat.mean,
        stat.sem,
        stat.n,
        _with_error(stat, digits),
        difference,
        f"±{band:g}",
        verdict,
        runs,
        note,
    )


# --- getters of one run ----------------------------------------------------------------------------------------


def phi_of(run: RunData) -> float:
    return run.summary["phi_slab"]


def z_of(run: RunData) -> float:
    return run.summary["Z_geometric_mean"]


def z_definition(name: str, field: str) -> Callable[[RunData], float]:
    """Getter of one field of one Z definition."""
    return lambda run: run.summary["Z_definitions"][name][field]


# --- the checks ---------------------------------------------------------------------------------------------------


def _table1_rows(index: CaseIndex) -> list[CheckRow]:
    rows = []
    letters = {1.0: "a", 5.0: "b", 10.0: "c"}  # the rows are Table III's a, b, c; the N = 4000 ones primed
    for entry in study.seed_table(1):
        rp_um, L_um, N = float(entry["rp_um"]), float(entry["L_um"]), int(entry["N"])
        rp, U0, w = rp_um * 1e-6, float(entry["U0_m_s"]), float(entry["w_mJ_m2"]) * 1e-3
        L_rp = L_um / rp_um
        name = f"{letters[rp_um]}{'′' if N != 1000 else ''}"
        case = index.find(rp, U0, w, N, L_rp)
        runs = "table1" if N == 1000 else "table1-N4000"
        needs = f"runs of {case_text(rp, U0, w, N, L_rp)}"
        for quantity, getter, column, band, digits in (
            ("phi", phi_of, "phi", BAND_TABLE_PHI, 3),
            ("Z", z_of, "Z", BAND_TABLE_Z, 2),
        ):
            quantity_name = "phi_slab" if quantity == "phi" else "Z_geometric_mean"
            stat = case.statistic(getter, quantity_name) if case else None
            rows.append(
                compare(
                    f"I.{name}.{quantity}",
                    "Table I",
                    f"{'φ' if quantity == 'phi' else 'Z'} of row {name} (r_p {rp_um:g} µm, N {N}, L {L_rp:g} r_p)",
                    float(entry[column]),
                    stat,
                    band,
                    runs,
                    needs,
                    digits,
                    paper_text=entry[column],
                )
            )
    return rows


def case_text(rp: float, U0: float, w: float, N: int = 1000, L_rp: float = 20.0) -> str:
    """``(r_p, U0, w) = (1 µm, 0.5 m/s, 30 mJ/m²), N 1000, L 20 r_p`` for a case of the seed."""
    return f"(r_p, U0, w) = ({rp * 1e6:g} µm, {U0:g} m/s, {w * 1e3:g} mJ/m²), N {N}, L {L_rp:g} r_p"


def table3_cases() -> list[tuple[str, study.Case]]:
    """(letter, case) of the table3 preset: a, b, c, d1, d2, e, f, g."""
    return [(case.label.split("-")[0], case) for case in study.PRESETS["table3"].cases]


def _table3_rows(index: CaseIndex) -> list[CheckRow]:
    paper = {row["case"]: row for row in study.seed_table(3)}
    rows = []
    for letter, preset_case in table3_cases():
        entry = paper[letter[0]]
        case = index.find(preset_case.rp, preset_case.U0, preset_case.w)
        needs = f"runs of {case_text(preset_case.rp, preset_case.U0, preset_case.w)}"
        where = f"case {letter} (Ad {entry['Ad']})"
        rows.append(
            compare(
                f"III.{letter}.phi",
                "Table III",
                f"φ of {where}",
                float(entry["phi"]),
                case.statistic(phi_of, "phi_slab") if case else None,
                BAND_TABLE_PHI,
                "table3",
                needs,
                paper_text=entry["phi"],
            )
        )
        rows.append(
            compare(
                f"III.{letter}.Z",
                "Table III",
                f"Z (geometric, slab) of {where}",
                float(entry["Z"]),
                case.statistic(z_of, "Z_geometric_mean") if case else None,
                BAND_TABLE_Z,
                "table3",
                needs,
                2,
                paper_text=entry["Z"],
            )
        )
        fit_mean = case.statistic(z_definition("geometric_slab", "fit_mean")) if case else None
        rows.append(
            compare(
                f"III.{letter}.fit_mean",
                "Table III",
                f"normal-fit mean of Z, {where}",
                float(entry["Z_fit_mean"]),
                fit_mean,
                BAND_TABLE_Z,
                "table3",
                needs,
                paper_text=entry["Z_fit_mean"],
            )
        )
        variance = case.statistic(z_definition("geometric_slab", "fit_variance")) if case else None
        sigma = case.statistic(z_definition("geometric_slab", "fit_sigma")) if case else None
        note = ""
        if sigma is not None:
            shift = sigma.mean - float(entry["Z_fit_variance"])
            note = f"read as σ: adpack's fit σ {_with_error(sigma, 3)}, Δ {shift:+.3f}"
        rows.append(
            compare(
                f"III.{letter}.variance",
                "Table III",
                f"normal-fit variance of Z, {where}",
                float(entry["Z_fit_variance"]),
                variance,
                BAND_TABLE_Z,
                "table3",
                needs,
                note=note,
                paper_text=entry["Z_fit_variance"],
            )
        )
    return rows


#: relative tolerance of a case's Ad at the ends of a range (a preset's Ad = 1 case has Ad = 0.99999999719)
AD_TOLERANCE = 1e-3


def ad_between(case: Case, low: float, high: float, inclusive: bool = False) -> bool:
    """Whether the case's Ad lies in (low, high), or [low, high] if ``inclusive``, to :data:`AD_TOLERANCE`."""
    Ad = case.Ad
    if inclusive:
        return low * (1.0 - AD_TOLERANCE) <= Ad <= high * (1.0 + AD_TOLERANCE)
    return low * (1.0 + AD_TOLERANCE) < Ad < high * (1.0 - AD_TOLERANCE)


def _difference(first: Statistic | None, second: Statistic | None) -> Statistic | None:
    if first is None or second is None:
        return None
    sem = (
        math.sqrt(first.sem**2 + second.sem**2) if math.isfinite(first.sem) and math.isfinite(second.sem) else math.nan
    )
    return Statistic(first.mean - second.mean, sem, min(first.n, second.n))


def _speed_rows(index: CaseIndex) -> list[CheckRow]:
    fast = index.find(1e-6, 10.0, 0.03)
    slow = index.find(1e-6, 0.5, 0.03)
    phi_fast = fast.statistic(phi_of, "phi_slab") if fast else None
    phi_slow = slow.statistic(phi_of, "phi_slab") if slow else None
    needs = f"runs of {case_text(1e-6, 10.0, 0.03)}"
    return [
        compare(
            "3.1.phi",
            "§3.1",
            "φ at r_p 1 µm, U0 10 m/s, w 30 mJ/m² (Ad 0.12)",
            0.582,
            phi_fast,
            BAND_TEXT_PHI,
            "speed10",
            needs,
        ),
        compare(
            "3.1.increment",
            "§3.1",
            "its increment over case a (0.5 m/s)",
            0.427,
            _difference(phi_fast, phi_slow),
            BAND_TEXT_PHI,
            "speed10",
            needs + " and of case a",
        ),
    ]


Getter = Callable[[RunData], float | None]


def _case_means(cases: Sequence[Case], getter: Getter, quantity: str) -> list[tuple[Case, Statistic]]:
    out = []
    for case in cases:
        stat = case.statistic(getter, quantity)
        if stat is not None:
            out.append((case, stat))
    return out


def _over_cases(
    pairs: Sequence[tuple[Case, Statistic]],
    transform: Callable[[Case, float], float] = lambda case, mean: mean,
) -> Statistic | None:
    """Mean ± s.e. over cases of transform(case mean) (of one case: its own s.e.); n is the total number of seeds."""
    if not pairs:
        return None
    if len(pairs) == 1:
        case, stat = pairs[0]
        return Statistic(transform(case, stat.mean), stat.sem, stat.n)
    found = statistic(transform(case, stat.mean) for case, stat in pairs)
    return Statistic(found.mean, found.sem, sum(stat.n for _, stat in pairs)) if found else None


def _floor_rows(index: CaseIndex) -> list[CheckRow]:
    sweep = index.sweep()
    strong = [case for case in sweep if ad_between(case, FLOOR_AD, math.inf, True)]
    needs = f"runs at Ad ≥ {FLOOR_AD:g} (N 1000, L 20 r_p)"
    rows = []
    for quantity, getter, column, paper, band, digits in (
        ("phi", phi_of, "phi_slab", 0.128, BAND_TEXT_PHI, 3),
        ("Z", z_of, "Z_geometric_mean", 2.09, BAND_TEXT_Z, 2),
    ):
        pairs = _case_means(strong, getter, column)
        lowest = min(pairs, key=lambda pair: pair[1].mean) if pairs else None
        note = f"lowest of {len(pairs)} cases: Ad {lowest[0].Ad:.3g}" if lowest else ""
        rows.append(
            compare(
                f"3.1.floor.{quantity}",
                "§3.1–3.2, Fig. 3–4",
                f"lowest {'φ' if quantity == 'phi' else 'Z'} at Ad ≥ {FLOOR_AD:g}",
                paper,
                lowest[1] if lowest else None,
                band,
                "floor",
                needs,
                digits,
                note,
            )
        )
    plateau = [case for case in sweep if ad_between(case, 20.0, math.inf)]
    for quantity, getter, column, paper, band, digits in (
        ("phi", phi_of, "phi_slab", 0.125, BAND_TEXT_PHI, 3),
        ("Z", z_of, "Z_geometric_mean", 2.0, BAND_TEXT_Z, 2),
    ):
        pairs = _case_means(plateau, getter, column)
        rows.append(
            compare(
                f"4.plateau.{quantity}",
                "§4",
                f"{'φ' if quantity == 'phi' else 'Z'} approached at Ad > 20 (mean over cases)",
                paper,
                _over_cases(pairs),
                band,
                "floor",
                "runs at Ad > 20",
                digits,
                f"{len(pairs)} cases" if pairs else "",
            )
        )
    return rows


def _range_row(
    row_id: str,
    quantity: str,
    cases: Sequence[Case],
    getter: Getter,
    column: str,
    low: float,
    high: float,
    band: float,
    digits: int,
) -> CheckRow:
    """Whether every case mean lies in [low, high] (to the band), as the range of the case means."""
    pairs = _case_means(cases, getter, column)
    paper = f"{low:g}–{high:g}"
    if not pairs:
        return _tbd(row_id, "§3.1–3.2", quantity, paper, None, f"±{band:g}", "sweep", "runs at Ad < 1")
    means = [stat.mean for _, stat in pairs]
    excursion = max(low - min(means), max(means) - high, 0.0)
    below = low - min(means) >= max(means) - high
    difference = (-excursion if below else excursion) if excursion > 0 else 0.0
    return CheckRow(
        row_id,
        "§3.1–3.2",
        quantity,
        paper,
        None,
        None,
        None,
        sum(stat.n for _, stat in pairs),
        f"{min(means):.{digits}f}–{max(means):.{digits}f}",
        difference,
        f"±{band:g}",
        "pass" if excursion <= band else "miss",
        "sweep",
        f"{len(pairs)} cases, Ad {min(c.Ad for c, _ in pairs):.2g}–{max(c.Ad for c, _ in pairs):.2g}",
    )


def _regime_rows(index: CaseIndex) -> list[CheckRow]:
    sweep = index.sweep()
    rows = []
    adhesive = _case_means([case for case in sweep if ad_between(case, 1.0, math.inf)], phi_of, "phi_slab")
    if adhesive:
        case, stat = max(adhesive, key=lambda pair: pair[1].mean)
        rows.append(
            CheckRow(
                "3.1.below_rlp",
                "§3.1",
                "every Ad > 1 below RLP: the largest φ",
                "< 0.55",
                0.55,
                stat.mean,
                stat.sem,
                stat.n,
                _with_error(stat, 3),
                stat.mean - 0.55,
                "bound",
                "pass" if stat.mean < 0.55 else "miss",
                "sweep",
                f"{len(adhesive)} cases; the largest at Ad {case.Ad:.3g}",
            )
        )
    else:
        rows.append(
            _tbd(
                "3.1.below_rlp",
                "§3.1",
                "every Ad > 1 below RLP: the largest φ",
                "< 0.55",
                0.55,
                "bound",
                "sweep",
                "runs at Ad > 1",
            )
        )
    inertial = [case for case in sweep if ad_between(case, 0.0, 1.0)]
    rows.append(_range_row("3.1.inertial.phi", "Ad < 1: φ", inertial, phi_of, "phi_slab", 0.50, 0.64, BAND_TEXT_PHI, 3))
    rows.append(_range_row("3.2.inertial.Z", "Ad < 1: Z", inertial, z_of, "Z_geometric_mean", 4.0, 6.0, BAND_TEXT_Z, 2))
    near_rlp = _case_means([case for case in sweep if ad_between(case, 0.05, 0.2, True)], phi_of, "phi_slab")
    rows.append(
        compare(
            "3.1.rlp",
            "§3.1",
            "RLP near Ad 0.1: φ at 0.05 ≤ Ad ≤ 0.2 (mean over cases)",
            0.55,
            _over_cases(near_rlp),
            BAND_TEXT_PHI,
            "sweep",
            "runs at 0.05 ≤ Ad ≤ 0.2",
        )
    )
    rcp = _case_means([case for case in sweep if ad_between(case, 0.0, 0.01, True)], phi_of, "phi_slab")
    rows.append(
        compare(
            "3.1.rcp",
            "§3.1",
            "RCP regime: φ at Ad ≤ 0.01 (mean over cases)",
            0.64,
            _over_cases(rcp),
            BAND_TEXT_PHI,
            "sweep",
            "runs at Ad ≤ 0.01",
        )
    )
    eq10 = _case_means([case for case in sweep if ad_between(case, 0.01, 20.0)], phi_of, "phi_slab")
    residual = _over_cases(eq10, lambda case, mean: mean - (PHI_RCP - EQ10_ALPHA * case.Ad**EQ10_LAMBDA))
    rows.append(
        compare(
            "eq10",
            "Eq. 10, Fig. 3",
            "φ − (0.64 − 0.134 Ad^0.513), 0.01 < Ad < 20 (mean over cases)",
            0.0,
            residual,
            BAND_TEXT_PHI,
            "sweep",
            "runs at 0.01 < Ad < 20",
            note=f"{len(eq10)} cases" if eq10 else "",
        )
    )
    fig4 = _case_means([case for case in sweep if ad_between(case, 1.0, 20.0)], z_of, "Z_geometric_mean")
    residual = _over_cases(fig4, lambda case, mean: mean - (FIG4_INTERCEPT + FIG4_SLOPE * math.log10(case.Ad)))
    rows.append(
        compare(
            "fig4",
            "Fig. 4",
            "Z − (3.915 − 1.113 log10 Ad), 1 < Ad < 20 (mean over cases)",
            0.0,
            residual,
            BAND_TEXT_Z,
            "sweep",
            "runs at 1 < Ad < 20",
            2,
            note=f"{len(fig4)} cases" if fig4 else "",
        )
    )
    return rows


def _runs_of(index: CaseIndex, letters: Sequence[str]) -> tuple[list[RunData], list[str]]:
    runs, present = [], []
    for letter, preset_case in table3_cases():
        if letter[0] in letters or letter in letters:
            case = index.find(preset_case.rp, preset_case.U0, preset_case.w)
            if case is not None and case.runs:
                runs.extend(case.runs)
                present.append(letter)
    return runs, present


def _count_row(
    row_id: str,
    quantity: str,
    paper: str,
    runs: Sequence[RunData],
    present: Sequence[str],
    flag: Callable[[RunData], bool | None],
    needs: str,
) -> CheckRow:
    """How many runs show a g(r) feature: pass when all do."""
    flags = [flag(run) for run in runs]
    flags = [f for f in flags if f is not None]
    if not flags:
        return _tbd(row_id, "§3.3, Fig. 6", quantity, paper, None, "all runs", "table3", needs)
    k = sum(1 for f in flags if f)
    return CheckRow(
        row_id,
        "§3.3, Fig. 6",
        quantity,
        paper,
        None,
        k / len(flags),
        None,
        len(flags),
        f"{k} of {len(flags)} runs",
        None,
        "all runs",
        "pass" if k == len(flags) else "miss",
        "table3",
        f"cases {', '.join(present)}",
    )


def _peak_row(
    row_id: str, name: str, runs: Sequence[RunData], present: Sequence[str], needs: str, quantity: str
) -> CheckRow:
    """The mean position of the peak nearest one of the seed's distances: pass when every run has it, in band."""
    distance = SEED_PEAKS[name]
    if not runs:
        return _tbd(row_id, "§3.3, Fig. 6", quantity, f"{distance:.3f}", distance, f"±{BAND_PEAK:g} d", "table3", needs)
    found = [run.gr_features().nearest_peak.get(name) for run in runs]
    stat = statistic(found)
    k = sum(1 for value in found if value is not None)
    if stat is None:
        return CheckRow(
            row_id,
            "§3.3, Fig. 6",
            quantity,
            f"{distance:.3f}",
            distance,
            None,
            None,
            len(runs),
            f"no peak within 0.15 d in {len(runs)} runs",
            None,
            f"±{BAND_PEAK:g} d",
            "miss",
            "table3",
            f"cases {', '.join(present)}",
        )
    row = compare(
        row_id,
        "§3.3, Fig. 6",
        quantity,
        distance,
        stat,
        BAND_PEAK,
        "table3",
        needs,
        note=f"found in {k} of {len(runs)} runs; cases {', '.join(present)}",
    )
    row.band = f"±{BAND_PEAK:g} d"
    if k < len(runs):
        row.verdict = "miss"
    return row


def _gr_rows(index: CaseIndex) -> list[CheckRow]:
    loose, loose_cases = _runs_of(index, "ab")
    middle, middle_cases = _runs_of(index, "cde")
    dense, dense_cases = _runs_of(index, "fg")

    def dips(run: RunData) -> bool | None:
        return run.gr_features().dips_below_one

    def no_dip(run: RunData) -> bool | None:
        value = run.gr_features().dips_below_one
        return None if value is None else not value

    rows = [
        _count_row(
            "3.3.loose.dip",
            "φ < 0.3 (a, b): g < 1 just after the first peak",
            "yes",
            loose,
            loose_cases,
            dips,
            "runs of Table III a, b",
        ),
    ]
    rows.append(
        _peak_row(
            "3.3.loose.2d", "2", loose, loose_cases, "runs of Table III a, b", "φ < 0.3 (a, b): second peak at 2 d"
        )
    )
    rows.append(
        _count_row(
            "3.3.middle.no_dip",
            "0.3 < φ < 0.55 (c, d, e): no g < 1 after the first peak",
            "yes",
            middle,
            middle_cases,
            no_dip,
            "runs of Table III c, d, e",
        )
    )
    rows.append(
        _count_row(
            "3.3.dense.dip",
            "dense (f, g): g < 1 after the first peak",
            "yes",
            dense,
            dense_cases,
            dips,
            "runs of Table III f, g",
        )
    )
    for name in ("sqrt3", "sqrt7", "sqrt13"):
        quantity = f"dense (f, g): peak at {name.replace('sqrt', '√')} d = {SEED_PEAKS[name]:.3f} d"
        rows.append(_peak_row(f"3.3.dense.{name}", name, dense, dense_cases, "runs of Table III f, g", quantity))
    return rows


def _share_rows(index: CaseIndex) -> list[CheckRow]:
    rows = []
    shares = {}
    for letter in ("a", "c", "e"):
        runs, _ = _runs_of(index, [letter])
        stat = statistic(attractive_share(run) for run in runs)
        shares[letter] = stat
        rows.append(
            compare(
                f"fig7.{letter}",
                "§3.4, Fig. 7",
                f"attractive share of the contacts, case {letter}",
                0.5,
                stat,
                BAND_SHARE,
                "table3",
                f"runs of Table III {letter}",
            )
        )
    runs_g, _ = _runs_of(index, ["g"])
    share_g = statistic(attractive_share(run) for run in runs_g)
    present = [stat for stat in shares.values() if stat is not None]
    reference = None
    if present:
        found = statistic(stat.mean for stat in present)
        sem = math.sqrt(sum(stat.sem**2 for stat in present if math.isfinite(stat.sem))) / len(present)
        reference = Statistic(found.mean, sem, sum(stat.n for stat in present))
    difference = _difference(share_g, reference)
    quantity = "attractive share at g minus its mean at a, c, e"
    if difference is None:
        rows.append(
            _tbd(
                "fig7.g",
                "§3.4, Fig. 7",
                quantity,
                "< 0 (fewer)",
                None,
                "< 0",
                "table3",
                "runs of Table III g and of a, c or e",
            )
        )
    else:
        significant = math.isfinite(difference.sem) and difference.mean < -2.0 * difference.sem
        rows.append(
            CheckRow(
                "fig7.g",
                "§3.4, Fig. 7",
                quantity,
                "< 0 (fewer)",
                None,
                difference.mean,
                difference.sem,
                difference.n,
                _with_error(difference, 3),
                difference.mean,
                "< 0 by 2 s.e.",
                "pass" if significant else "miss",
                "table3",
            )
        )
    return rows


def _force_rows(index: CaseIndex, n_bootstrap: int) -> list[CheckRow]:
    runs, present = _runs_of(index, "abcdefg")
    runs = [run for run in runs if run.has_contacts()]
    fits = pool_exponents(runs, n_bootstrap) if runs else {}
    rows = []
    for kind, (seed_theta, seed_beta) in SEED_EXPONENTS.items():
        short = "n" if kind == "normal" else "t"
        for exponent, paper in (("theta", seed_theta), ("beta", seed_beta)):
            for convention, label in (("density", "density (MLE)"), ("logbin_counts", "counts per log bin")):
                fit = fits.get(kind)
                value = getattr(fit, f"{exponent}_{convention}") if fit else None
                error = getattr(fit, f"{exponent}_{convention}_error") if fit else None
                stat = Statistic(value, math.nan if error is None else error, fit.n_runs) if value is not None else None
                note = (
                    f"pooled {fit.n_forces} forces of cases {', '.join(present)}; ± is the fit's error" if fit else ""
                )
                rows.append(
                    compare(
                        f"fig8.{exponent}_{short}.{convention}",
                        "§3.4, Fig. 8",
                        f"{exponent}_{short} as {label}",
                        paper,
                        stat,
                        BAND_EXPONENT,
                        "table3",
                        "runs of Table III (with contact dumps)",
                        note=note,
                    )
                )
    return rows


def _du_row(index: CaseIndex) -> CheckRow:
    values = [run.params.get("dU") for run in index.runs()]
    values = [float(v) for v in values if v is not None]
    if not values:
        return _tbd(
            "2.2.dU",
            "§2.2",
            "ΔU = (U − U0)/U0 of every run: the largest",
            "< 0.04",
            0.04,
            "bound",
            "any",
            "run folders (params.json)",
        )
    largest = max(values)
    return CheckRow(
        "2.2.dU",
        "§2.2",
        "ΔU = (U − U0)/U0 of every run: the largest",
        "< 0.04",
        0.04,
        largest,
        None,
        len(values),
        f"{largest:.4f}",
        largest - DU_LIMIT,
        "bound",
        "pass" if largest < DU_LIMIT else "miss",
        "any",
        f"{len(values)} runs",
    )


def evaluate(index: CaseIndex, n_bootstrap: int = 200) -> list[CheckRow]:
    """Every check of the module docstring on the cases of ``index``, in the order of the table.

    Raises
    ------
    adpack.reproduction.runs.AmbiguousCase
        If the runs of one case were given at two physics.
    """
    return [
        *_table1_rows(index),
        *_table3_rows(index),
        *_speed_rows(index),
        *_floor_rows(index),
        *_regime_rows(index),
        *_gr_rows(index),
        *_share_rows(index),
        *_force_rows(index, n_bootstrap),
        _du_row(index),
    ]
