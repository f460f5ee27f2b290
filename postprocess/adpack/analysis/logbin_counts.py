r"""P(f) as counts per logarithmic bin, and the exponents a plot of those counts gives (seed §3.4, Fig. 8).

adpack's own exponents (:mod:`adpack.analysis.forces`) are those of the probability *density* per unit f.
The seed does not say how its Fig. 8 was binned, but its wording points to counts per logarithmic bin: "the
probability of finding the biggest or smallest force should be around 1/NZ" is one count in a bin, and its
(θ, β) pairs give a mean force of 1 under the density :math:`f^{\theta-1} e^{-\beta f}` only, i.e. if its θ is
one more than the density's. This module gives the second convention, under names that cannot be taken for the
first (``*_logbin_counts``).

Bins
    Fixed logarithmic bins of :math:`\Delta \log_{10} f = 1/b` (``bins_per_decade`` b, default 10), with
    edges at :math:`10^{k/b}` (k integer) from the bin holding the smallest force to the one holding the
    largest; f at a bin is its geometric centre :math:`f_k`. The count :math:`c_k` is the number of forces in
    the bin; the plotted value is :math:`c_k / n` (the fraction of the forces in that bin), so a bin with one
    force sits at 1/n, the seed's "1/NZ".

Relation to the density
    A bin spans :math:`[f_k e^{-\Delta/2}, f_k e^{\Delta/2}]` with :math:`\Delta = \ln 10 / b`, so
    :math:`E[c_k] = n \int p(f)\,df \approx n\,\Delta\, f_k\, p(f_k)`: the counts carry one more power of f
    than the density. For :math:`p \propto f^{\theta}` the counts go as :math:`f_k^{\theta+1}`, exactly (the
    integral of a power law over a log bin is a constant times its centre's value). For
    :math:`p \propto e^{-\beta f}` they go as :math:`f_k e^{-\beta f_k}`, and an exponential fitted to them
    decays more slowly than the density: its rate is β minus the (count-weighted) slope of ln f against f
    over the fitted bins, about :math:`\langle 1/f \rangle`, 0.2–0.6 for f between 1.5 and 5.

What is fitted, the way a reader of a counts plot fits it
    - θ (``theta_logbin_counts``): a power law :math:`c_k = A f_k^{\theta}` on the bins whose centre lies in
      the small-force range (default 0 < f ≤ 0.5, the density fit's);
    - β (``beta_logbin_counts``): an exponential :math:`c_k = B e^{-\beta f_k}` on the bins whose centre lies
      in the large-force range (default f ≥ 1.5) up to the largest force;

    each by Poisson maximum likelihood of the counts (empty bins inside the range included): the
    log-likelihood :math:`\sum_k c_k \ln \mu_k - \mu_k` of the two-parameter log-linear model, which is
    least squares of :math:`\ln c_k` weighted by the expected count :math:`\mu_k` (the inverse Poisson variance
    of ln c), iterated (Newton's method). Errors: the inverse Fisher information
    :math:`(X^T \mathrm{diag}(\mu) X)^{-1}` of the two parameters, the slope's diagonal element.
    The two fits are separate (a power law alone over 0 < f ≤ 0.5, an exponential alone over f ≥ 1.5), as a
    reader reading the seed's "P(f) ~ f^θ for small forces, P(f) ~ exp(−βf) for big forces" off such a plot
    would do; so for a density :math:`f^{\theta} e^{-\beta f}` the counts' θ is θ + 1 minus the local slope
    βf of the exponential over the small range (about 0.2 at β = 0.84), not θ + 1 exactly.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from ..readers.contacts import ContactFrame
from .forces import DEFAULT_LARGE_RANGE, DEFAULT_SMALL_RANGE, MIN_FORCES_PER_RANGE

#: logarithmic bins per decade of f
BINS_PER_DECADE = 10
#: fewer bins than this in a range: no fit (a line through two points has no error)
MIN_BINS_PER_RANGE = 3
#: Newton's method stops when the largest parameter step is below this
POISSON_FIT_TOLERANCE = 1e-12


def logarithmic_bins(values: np.ndarray, bins_per_decade: int = BINS_PER_DECADE) -> np.ndarray:
    """Edges 10^(k/b), k integer, from the bin of the smallest to the bin of the largest positive value.

    Raises
    ------
    ValueError
        If there is no positive value or ``bins_per_decade`` < 1.
    """
    if bins_per_decade < 1:
        raise ValueError(f"bins_per_decade must be >= 1, got {bins_per_decade}")
    positive = np.asarray(values, dtype=float)
    positive = positive[positive > 0.0]
    if positive.size == 0:
        raise ValueError("no positive values to bin")
    low = math.floor(math.log10(float(positive.min())) * bins_per_decade)
    high = math.floor(math.log10(float(positive.max())) * bins_per_decade) + 1
    return 10.0 ** (np.arange(low, high + 1) / bins_per_decade)


@dataclass(frozen=True)
class LogBinHistogram:
    """Counts per logarithmic bin (:func:`logbin_counts`); the lists are empty for no positive value.

    Attributes
    ----------
    f : list of float
        Geometric bin centres.
    count : list of int
    fraction : list of float
        count / (number of positive values).
    edges : list of float
    bins_per_decade : int
    """

    f: list[float]
    count: list[int]
    fraction: list[float]
    edges: list[float]
    bins_per_decade: int

    def as_dict(self) -> dict:
        """The ``analysis.json`` form (keys f, count, fraction, edges, bins_per_decade)."""
        return asdict(self)


def logbin_counts(values: np.ndarray, bins_per_decade: int = BINS_PER_DECADE) -> LogBinHistogram:
    """Counts per logarithmic bin of the positive ``values``: edges, geometric centres, counts, fractions.

    The fraction is count / (number of positive values); an empty input gives empty lists.
    """
    positive = np.asarray(values, dtype=float)
    positive = positive[positive > 0.0]
    if positive.size == 0:
        return LogBinHistogram([], [], [], [], bins_per_decade)
    edges = logarithmic_bins(positive, bins_per_decade)
    counts, _ = np.histogram(positive, bins=edges)
    return LogBinHistogram(
        np.sqrt(edges[1:] * edges[:-1]).tolist(),
        counts.tolist(),
        (counts / positive.size).tolist(),
        edges.tolist(),
        bins_per_decade,
    )


def poisson_log_linear_fit(x: np.ndarray, counts: np.ndarray) -> tuple[float, float, float, float]:
    """Maximum-likelihood (a, s) of counts ~ Poisson(exp(a + s x)); returns (a, s, error of a, error of s).

    The regressor is centred internally (so the two parameters are nearly uncorrelated), the start is the
    weighted least-squares line of ln(c + 1/2), and Newton's method runs to :data:`POISSON_FIT_TOLERANCE`.

    Raises
    ------
    ValueError
        If fewer than two bins are non-empty or the iteration does not converge.
    """
    x = np.asarray(x, dtype=float)
    counts = np.asarray(counts, dtype=float)
    if np.count_nonzero(counts) < 2 or np.ptp(x) == 0.0:
        raise ValueError("a log-linear fit needs at least two non-empty bins at different f")
    centre = float(np.average(x, weights=counts))
    design = np.column_stack([np.ones_like(x), x - centre])
    log_start = np.log(counts + 0.5)
    weights = counts + 0.5
    params = np.linalg.solve(design.T @ (weights[:, None] * design), design.T @ (weights * log_start))
    for _ in range(200):
        expected = np.exp(design @ params)
        hessian = design.T @ (expected[:, None] * design)
        step = np.linalg.solve(hessian, design.T @ (counts - expected))
        # a step that would overflow the exponential is shortened: the log-likelihood is concave, so the
        # damped step still increases it
        scale = min(1.0, 5.0 / max(float(np.max(np.abs(design @ step))), 1e-300))
        params = params + scale * step
        if scale == 1.0 and float(np.max(np.abs(step))) < POISSON_FIT_TOLERANCE * (1.0 + float(np.max(np.abs(params)))):
            break
    else:
        raise ValueError("the Poisson log-linear fit did not converge in 200 Newton steps")
    expected = np.exp(design @ params)
    covariance = np.linalg.inv(design.T @ (expected[:, None] * design))
    slope, slope_error = float(params[1]), float(math.sqrt(covariance[1, 1]))
    intercept = float(params[0] - slope * centre)
    # error of the intercept at x = 0: var(a0) + centre^2 var(s) - 2 centre cov(a0, s)
    intercept_var = covariance[0, 0] + centre**2 * covariance[1, 1] - 2.0 * centre * covariance[0, 1]
    return intercept, slope, float(math.sqrt(max(intercept_var, 0.0))), slope_error


@dataclass
class LogBinCountFit:
    """θ and β of a plot of counts per logarithmic bin (module docstring), with what they were fitted on."""

    theta: float | None
    theta_error: float | None
    beta: float | None
    beta_error: float | None
    small_range: tuple[float, float]
    large_range: tuple[float, float]
    bins_per_decade: int
    n_bins_small: int
    n_bins_large: int
    n_small: int
    n_large: int
    n_forces: int
    log_amplitude_small: float | None = None
    log_amplitude_large: float | None = None
    reason: str = ""

    def as_dict(self) -> dict:
        out = asdict(self)
        out["small_range"] = [float(v) if np.isfinite(v) else None for v in self.small_range]
        out["large_range"] = [float(v) if np.isfinite(v) else None for v in self.large_range]
        return out

    def expected_counts(self, f: np.ndarray, which: str) -> np.ndarray:
        """The fitted counts per bin at ``f``: the power law (``"small"``) or the exponential (``"large"``)."""
        f = np.asarray(f, dtype=float)
        if which == "small":
            return np.exp(self.log_amplitude_small + self.theta * np.log(f))
        return np.exp(self.log_amplitude_large - self.beta * f)


def fit_logbin_count_exponents(
    f: np.ndarray,
    small_range: tuple[float, float] = DEFAULT_SMALL_RANGE,
    large_range: tuple[float, float] = DEFAULT_LARGE_RANGE,
    bins_per_decade: int = BINS_PER_DECADE,
) -> LogBinCountFit:
    """θ (power law on the small-force bins) and β (exponential on the large-force bins) of the log-bin counts.

    Parameters
    ----------
    f : ndarray
        Normalised force magnitudes (any sign is taken as magnitude; zeros are dropped).
    small_range, large_range : (float, float)
        The ranges of the bin centres fitted (those of the density fit by default).
    bins_per_decade : int
        Logarithmic bins per decade of f.
    """
    values = np.abs(np.asarray(f, dtype=float))
    values = values[values > 0.0]
    result = LogBinCountFit(
        None, None, None, None, small_range, large_range, bins_per_decade, 0, 0, 0, 0, int(values.size)
    )
    if values.size == 0:
        result.reason = "no non-zero forces"
        return result
    histogram = logbin_counts(values, bins_per_decade)
    centres, counts = np.asarray(histogram.f), np.asarray(histogram.count)
    small = (centres > small_range[0]) & (centres <= small_range[1])
    large = (centres >= large_range[0]) & (centres <= large_range[1])
    result.n_bins_small, result.n_bins_large = int(small.sum()), int(large.sum())
    result.n_small, result.n_large = int(counts[small].sum()), int(counts[large].sum())
    reasons = []
    for name, chosen, n_forces in (("small", small, result.n_small), ("large", large, result.n_large)):
        if chosen.sum() < MIN_BINS_PER_RANGE or n_forces < MIN_FORCES_PER_RANGE:
            reasons.append(f"{name} range: {int(chosen.sum())} bins, {n_forces} forces")
    if reasons:
        result.reason = (
            f"too few bins or forces ({'; '.join(reasons)}; need {MIN_BINS_PER_RANGE} bins and "
            f"{MIN_FORCES_PER_RANGE} forces each)"
        )
        return result
    try:
        a_small, theta, _, theta_error = poisson_log_linear_fit(np.log(centres[small]), counts[small])
        a_large, slope, _, beta_error = poisson_log_linear_fit(centres[large], counts[large])
    except ValueError as exc:
        result.reason = str(exc)
        return result
    result.theta, result.theta_error, result.log_amplitude_small = theta, theta_error, a_small
    result.beta, result.beta_error, result.log_amplitude_large = -slope, beta_error, a_large
    return result


@dataclass
class LogBinCountAnalysis:
    """The log-bin count convention of one contact frame: the normal and tangential fits and their histograms."""

    normal: LogBinCountFit
    tangential: LogBinCountFit | None
    histograms: dict[str, LogBinHistogram]  # normal, and tangential with a tangential-force column


def analyse_logbin_counts(
    contacts: ContactFrame,
    small_range: tuple[float, float] = DEFAULT_SMALL_RANGE,
    large_range: tuple[float, float] = DEFAULT_LARGE_RANGE,
    bins_per_decade: int = BINS_PER_DECADE,
) -> LogBinCountAnalysis:
    """Counts per logarithmic bin of f = |F| / <|F|> over the live contacts, and their θ and β.

    The forces and their normalisation are those of :func:`adpack.analysis.forces.analyse_contact_forces`
    (normal and tangential separately, each by its own mean magnitude).

    Raises
    ------
    ValueError
        If the contact dump has no normal-force column.
    """
    if "normal_force" not in contacts.quantities:
        raise ValueError(f"{contacts.source}: no normal-force column (p1 of compute pair/local) in the contact dump")
    alive = contacts.alive()
    f_normal = normalised_magnitudes(contacts.quantities["normal_force"][alive])
    normal_fit = fit_logbin_count_exponents(f_normal, small_range, large_range, bins_per_decade)
    histograms = {"normal": logbin_counts(f_normal, bins_per_decade)}
    tangential_fit = None
    if "tangential_force" in contacts.quantities:
        f_tangential = normalised_magnitudes(contacts.quantities["tangential_force"][alive])
        if f_tangential.size:
            tangential_fit = fit_logbin_count_exponents(f_tangential, small_range, large_range, bins_per_decade)
            histograms["tangential"] = logbin_counts(f_tangential, bins_per_decade)
    return LogBinCountAnalysis(normal_fit, tangential_fit, histograms)


def normalised_magnitudes(forces: np.ndarray) -> np.ndarray:
    """f = |F| / <|F|> over the non-zero magnitudes, as :func:`adpack.analysis.forces.fit_exponents` forms it."""
    magnitudes = np.abs(np.asarray(forces, dtype=float))
    magnitudes = magnitudes[magnitudes > 0.0]
    return magnitudes / magnitudes.mean() if magnitudes.size else magnitudes
