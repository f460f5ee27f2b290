r"""What the seed says of g(r), detected on a measured g(r) (seed §3.3, Fig. 6).

The seed describes three stages: very loose packings (φ < 0.3) drop below g = 1 "instantly after the first
peak" and rise to a second peak at 2 d; loose ones (0.3 < φ < 0.55) have "no valleys with g(r) < 1"; dense ones
dip below 1 again, with peaks at √3 d, √7 d and √13 d. Two detectors turn that into numbers:

Dip after the first peak
    The first peak is the largest g with :math:`0.8 \le r/d \le 1.2`. The valley is the smallest g in
    :math:`r_{peak} < r \le 1.6\,d` (beyond that the second shell begins). A bin whose g were 1 would hold
    the ideal-gas count :math:`n_{id}` (summed over the reference spheres) with a Poisson error, so the error
    of g against 1 is :math:`\sigma_1 = 1/\sqrt{n_{id}}`; the valley *dips below 1* when
    :math:`1 - g_{min} > 2\sigma_1` (and is *above 1* when :math:`g_{min} - 1 > 2\sigma_1`; otherwise it is
    undecided at this noise).

Peaks beyond the first shell
    Local maxima of g in :math:`1.2\,d \le r \le r_{max}` whose prominence exceeds three times the median
    Poisson error of g there, :math:`\sigma_g = \sqrt{g / n_{id}}` (``scipy.signal.find_peaks``). For each of
    the seed's distances √3, 2, √7, √13 (in d) the nearest such peak within ±0.15 d is reported (None if there
    is none).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.signal import find_peaks

#: the seed's peak distances of dense packings (§3.3), in units of d; 2 d is its second-shell peak of all stages
SEED_PEAKS: dict[str, float] = {"sqrt3": math.sqrt(3.0), "2": 2.0, "sqrt7": math.sqrt(7.0), "sqrt13": math.sqrt(13.0)}
#: where the first peak is looked for, in d
FIRST_PEAK_WINDOW = (0.8, 1.2)
#: the valley after the first peak is looked for up to this distance, in d
VALLEY_END = 1.6
#: peaks are looked for from this distance on, in d
PEAKS_FROM = 1.2
#: a difference from 1 (or a peak's prominence) counts when it exceeds this many standard errors of g
SIGNIFICANCE = 2.0
PROMINENCE_SIGMAS = 3.0
#: a peak farther than this from a seed's distance (in d) is not its peak
NEAREST_WINDOW = 0.15


@dataclass
class RDFFeatures:
    """The detectors of the module docstring on one g(r) (distances in d)."""

    first_peak_r: float | None
    first_peak_g: float | None
    valley_r: float | None
    valley_g: float | None
    valley_g_error: float | None
    dips_below_one: bool | None
    valley_above_one: bool | None
    peaks_r: list[float] = field(default_factory=list)
    peaks_g: list[float] = field(default_factory=list)
    nearest_peak: dict[str, float | None] = field(default_factory=dict)
    note: str = ""

    def as_dict(self) -> dict:
        return asdict(self)


def rdf_features(r_over_d: np.ndarray, g: np.ndarray, ideal: np.ndarray) -> RDFFeatures:
    """Detect the first peak, the valley after it and the later peaks of one g(r).

    Parameters
    ----------
    r_over_d : ndarray
        Bin centres in units of the mean diameter.
    g : ndarray
        g(r) (NaN where undefined).
    ideal : ndarray
        Ideal-gas neighbour counts per bin, summed over the reference spheres (for the errors of g).
    """
    r = np.asarray(r_over_d, dtype=float)
    g = np.asarray(g, dtype=float)
    ideal = np.asarray(ideal, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        sigma_one = np.where(ideal > 0, 1.0 / np.sqrt(ideal), np.nan)
        sigma = np.where(ideal > 0, np.sqrt(np.clip(g, 0.0, None) / ideal), np.nan)
    features = RDFFeatures(None, None, None, None, None, None, None)
    window = (r >= FIRST_PEAK_WINDOW[0]) & (r <= FIRST_PEAK_WINDOW[1]) & np.isfinite(g)
    if not window.any():
        features.note = f"no g(r) between {FIRST_PEAK_WINDOW[0]} and {FIRST_PEAK_WINDOW[1]} d"
        return features
    peak = int(np.flatnonzero(window)[np.argmax(g[window])])
    features.first_peak_r, features.first_peak_g = float(r[peak]), float(g[peak])
    after = (r > r[peak]) & (r <= VALLEY_END) & np.isfinite(g)
    if after.any():
        valley = int(np.flatnonzero(after)[np.argmin(g[after])])
        features.valley_r, features.valley_g = float(r[valley]), float(g[valley])
        error = float(sigma_one[valley]) if np.isfinite(sigma_one[valley]) else math.inf
        features.valley_g_error = error if math.isfinite(error) else None
        features.dips_below_one = bool(1.0 - g[valley] > SIGNIFICANCE * error)
        features.valley_above_one = bool(g[valley] - 1.0 > SIGNIFICANCE * error)
    beyond = np.flatnonzero((r >= PEAKS_FROM) & np.isfinite(g))
    if beyond.size >= 3:
        noise = float(np.nanmedian(sigma[beyond])) if np.isfinite(sigma[beyond]).any() else 0.0
        found, _ = find_peaks(g[beyond], prominence=PROMINENCE_SIGMAS * noise)
        features.peaks_r = [float(r[beyond[k]]) for k in found]
        features.peaks_g = [float(g[beyond[k]]) for k in found]
    for name, distance in SEED_PEAKS.items():
        close = [x for x in features.peaks_r if abs(x - distance) <= NEAREST_WINDOW]
        features.nearest_peak[name] = min(close, key=lambda x: abs(x - distance)) if close else None
    return features


def features_of_gr(gr: dict) -> RDFFeatures:
    """:func:`rdf_features` of the ``gr`` section of ``analysis.json`` (or :meth:`RDFResult.as_dict`)."""
    if not gr.get("r"):
        return RDFFeatures(None, None, None, None, None, None, None, note=gr.get("note", "no g(r)"))
    ideal = np.asarray(gr["ideal_counts_per_sphere"], dtype=float) * gr["n_reference"]
    g = np.array([math.nan if v is None else v for v in gr["g"]], dtype=float)
    return rdf_features(np.asarray(gr["r_over_d"], dtype=float), g, ideal)
