r"""Distributions of contact forces, P(f), and their two exponents θ and β.

Forces come from the ``dump local`` of ``compute pair/local`` (contacts alive:
state 1 or 2).  The signed normal force is positive when repulsive and
negative when attractive (physics.md D10; the seed's Fig. 7 uses the opposite
sign).  Magnitudes are normalised by their mean (seed §3.4),
:math:`f = |F| / \langle |F| \rangle`, separately for the normal and the
tangential force; the attractive and repulsive normal forces are normalised by
the mean magnitude of *all* normal forces, so that their distributions add up
to the unsigned one.

Two exponents (seed §3.4): :math:`P(f) \propto f^{\theta}` for small f and
:math:`P(f) \propto e^{-\beta f}` for large f.  Both are fitted with the one
form that has both limits,

.. math::  P(f) \propto f^{\theta} e^{-\beta f}

(the q-model's distribution is of this form), each exponent in its own range:
θ by maximum likelihood on the forces in the small-force range
:math:`f_{s,lo} < f \le f_{s,hi}` (default 0 < f ≤ 0.5) with β fixed, β by
maximum likelihood on the forces in the large-force range
:math:`f \ge f_{l,lo}` (default f ≥ 1.5) with θ fixed, alternating until both
settle.  The likelihood of a force in a range :math:`[a, b]` is the model
density truncated to that range,

.. math::

    \ell = \sum_k \left(\theta \ln f_k - \beta f_k\right) - n \ln \int_a^b f^{\theta} e^{-\beta f}\,df,
    \qquad \int_a^b f^{\theta} e^{-\beta f} df = \frac{\Gamma(\theta+1)}{\beta^{\theta+1}}
    \left[P(\theta+1, \beta b) - P(\theta+1, \beta a)\right],

so no binning enters the fit.  Uncertainties: the inverse Fisher information of
each one-parameter likelihood, :math:`\sigma_\theta^2 = 1/(n_s \mathrm{Var}[\ln f])`,
:math:`\sigma_\beta^2 = 1/(n_l \mathrm{Var}[f])` (variances under the fitted
truncated model; conditional on the other exponent, so too small by the
coupling of the two: on 2·10⁵ gamma samples σ_β came out 0.0019 against a
bootstrap spread of 0.0029), and optionally a bootstrap over the contacts,
which ``adpack analyze`` reports when it has one.  The binned
P(f) (log-spaced bins, density per unit f) is returned for plotting.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
from scipy import integrate, optimize, special

from ..readers.contacts import ContactFrame

DEFAULT_SMALL_RANGE: tuple[float, float] = (0.0, 0.5)
DEFAULT_LARGE_RANGE: tuple[float, float] = (1.5, np.inf)
#: fewer forces than this in a range: no fit
MIN_FORCES_PER_RANGE = 10


def _log_normaliser(theta: float, beta: float, a: float, b: float) -> float:
    """ln of the integral of f^theta exp(-beta f) over [a, b]."""
    if beta > 0.0 and theta > -1.0:
        s = theta + 1.0
        if np.isinf(b):
            mass = special.gammaincc(s, beta * a)
        else:
            mass = special.gammainc(s, beta * b) - special.gammainc(s, beta * a)
        if mass > 1e-300:
            return float(special.gammaln(s) - s * np.log(beta) + np.log(mass))
    if np.isinf(b):
        if beta <= 0.0:
            return np.inf
    value, _ = integrate.quad(lambda f: f**theta * np.exp(-beta * f), a, b, limit=200)
    return float(np.log(value)) if value > 0 else -np.inf


def _model_moments(theta: float, beta: float, a: float, b: float, transform) -> tuple[float, float]:
    """Mean and variance of transform(f) under the truncated model."""
    log_norm = _log_normaliser(theta, beta, a, b)
    density = lambda f: np.exp(theta * np.log(f) - beta * f - log_norm)  # noqa: E731
    upper = b if np.isfinite(b) else a + 60.0 / beta
    lower = max(a, 1e-300)
    m1, _ = integrate.quad(lambda f: transform(f) * density(f), lower, upper, limit=200)
    m2, _ = integrate.quad(lambda f: transform(f) ** 2 * density(f), lower, upper, limit=200)
    return m1, max(m2 - m1**2, 0.0)


def _fit_theta(forces: np.ndarray, beta: float, a: float, b: float) -> float:
    sum_log = float(np.sum(np.log(forces)))
    sum_f = float(np.sum(forces))
    n = forces.size
    negative_ll = lambda theta: -(theta * sum_log - beta * sum_f - n * _log_normaliser(theta, beta, a, b))  # noqa: E731
    return float(
        optimize.minimize_scalar(negative_ll, bounds=(-0.999, 30.0), method="bounded", options={"xatol": 1e-10}).x
    )


def _fit_beta(forces: np.ndarray, theta: float, a: float, b: float, scale: float) -> float:
    sum_log = float(np.sum(np.log(forces)))
    sum_f = float(np.sum(forces))
    n = forces.size
    negative_ll = lambda beta: -(theta * sum_log - beta * sum_f - n * _log_normaliser(theta, beta, a, b))  # noqa: E731
    lower = 1e-4 / scale if np.isinf(b) else -50.0 / scale
    return float(
        optimize.minimize_scalar(
            negative_ll, bounds=(lower, 100.0 / scale), method="bounded", options={"xatol": 1e-12 / scale}
        ).x
    )


@dataclass
class ExponentFit:
    """θ and β of :math:`P(f) \\propto f^\\theta e^{-\\beta f}` with their ranges and uncertainties."""

    theta: float | None
    theta_error: float | None
    beta: float | None
    beta_error: float | None
    small_range: tuple[float, float]
    large_range: tuple[float, float]
    n_small: int
    n_large: int
    n_forces: int
    mean_force: float
    normalised: bool
    iterations: int = 0
    theta_error_bootstrap: float | None = None
    beta_error_bootstrap: float | None = None
    reason: str = ""

    def as_dict(self) -> dict:
        out = asdict(self)
        out["small_range"] = [float(v) if np.isfinite(v) else None for v in self.small_range]
        out["large_range"] = [float(v) if np.isfinite(v) else None for v in self.large_range]
        return out


#: the theta-beta alternation stops when both change by less than this (beta: in units of 1/scale); theta and
#: beta are determined to about ten times this, absolute (tests/python/test_analysis_json_golden.py)
EXPONENT_CONVERGENCE = 1e-7


def _alternate(
    small: np.ndarray, large: np.ndarray, small_range, large_range, scale: float
) -> tuple[float, float, int]:
    a_l = large_range[0]
    beta = 1.0 / max(float(np.mean(large - a_l)), 1e-300) if np.isinf(large_range[1]) else 1.0 / scale
    theta = 0.0
    iterations = 0
    for iterations in range(1, 101):  # noqa: B007 - the count of the last iteration is returned
        theta_new = _fit_theta(small, beta, *small_range)
        beta_new = _fit_beta(large, theta_new, *large_range, scale)
        tolerance = EXPONENT_CONVERGENCE
        converged = abs(theta_new - theta) < tolerance and abs(beta_new - beta) < tolerance / scale
        theta, beta = theta_new, beta_new
        if converged:
            break
    return theta, beta, iterations


def fit_exponents(
    forces: np.ndarray,
    small_range: tuple[float, float] = DEFAULT_SMALL_RANGE,
    large_range: tuple[float, float] = DEFAULT_LARGE_RANGE,
    normalise: bool = True,
    mean_force: float | None = None,
    n_bootstrap: int = 0,
    seed: int = 0,
) -> ExponentFit:
    """Fit θ (small-force range) and β (large-force range) of P(f) ∝ f^θ exp(−βf).

    Parameters
    ----------
    forces : ndarray
        Force magnitudes (any sign is taken as magnitude; zeros are dropped).
    small_range, large_range : (float, float)
        Fit ranges in units of f (normalised force if ``normalise``); the
        upper bound of ``large_range`` may be ``inf``.
    normalise : bool
        Divide by ``mean_force`` (default: the mean of ``forces``) first.
    mean_force : float, optional
        Normalising force, e.g. the mean over all normal forces for the
        attractive subset.
    n_bootstrap : int
        Number of bootstrap resamples of the forces for a second error estimate.
    seed : int
        Seed of the bootstrap.
    """
    magnitudes = np.abs(np.asarray(forces, dtype=float))
    magnitudes = magnitudes[magnitudes > 0.0]
    if magnitudes.size == 0:
        return ExponentFit(
            None,
            None,
            None,
            None,
            small_range,
            large_range,
            0,
            0,
            0,
            float("nan"),
            normalise,
            reason="no non-zero forces",
        )
    mean = float(np.mean(magnitudes)) if mean_force is None else float(mean_force)
    f = magnitudes / mean if normalise else magnitudes
    scale = 1.0 if normalise else mean
    in_small = (f > small_range[0]) & (f <= small_range[1])
    in_large = (f >= large_range[0]) & (f <= large_range[1])
    n_small, n_large = int(in_small.sum()), int(in_large.sum())
    result = ExponentFit(
        None, None, None, None, small_range, large_range, n_small, n_large, int(f.size), mean, normalise
    )
    if n_small < MIN_FORCES_PER_RANGE or n_large < MIN_FORCES_PER_RANGE:
        result.reason = (
            f"too few forces in the fit ranges ({n_small} small, {n_large} large; need {MIN_FORCES_PER_RANGE} each)"
        )
        return result
    theta, beta, iterations = _alternate(f[in_small], f[in_large], small_range, large_range, scale)
    _, var_log = _model_moments(theta, beta, *small_range, np.log)
    _, var_f = _model_moments(theta, beta, *large_range, lambda x: x)
    result.theta, result.beta, result.iterations = theta, beta, iterations
    result.theta_error = float(1.0 / np.sqrt(n_small * var_log)) if var_log > 0 else None
    result.beta_error = float(1.0 / np.sqrt(n_large * var_f)) if var_f > 0 else None
    if n_bootstrap > 0:
        rng = np.random.default_rng(seed)
        samples = []
        for _ in range(n_bootstrap):
            resampled = f[rng.integers(0, f.size, f.size)]
            small = resampled[(resampled > small_range[0]) & (resampled <= small_range[1])]
            large = resampled[(resampled >= large_range[0]) & (resampled <= large_range[1])]
            if small.size >= MIN_FORCES_PER_RANGE and large.size >= MIN_FORCES_PER_RANGE:
                samples.append(_alternate(small, large, small_range, large_range, scale)[:2])
        if len(samples) > 1:
            spread = np.std(np.array(samples), axis=0, ddof=1)
            result.theta_error_bootstrap, result.beta_error_bootstrap = float(spread[0]), float(spread[1])
    return result


def fitted_density(fit: ExponentFit, f: np.ndarray, which: str, n_total: int | None = None) -> np.ndarray:
    """The fitted P(f) over one range, scaled to the fraction of forces in it (for plots)."""
    lo, hi = fit.small_range if which == "small" else fit.large_range
    n = fit.n_small if which == "small" else fit.n_large
    total = fit.n_forces if n_total is None else n_total
    log_norm = _log_normaliser(fit.theta, fit.beta, lo, hi)
    return (n / total) * np.exp(fit.theta * np.log(f) - fit.beta * f - log_norm)


@dataclass(frozen=True)
class DensityHistogram:
    """P(f) on log-spaced bins (:func:`binned_density`); every list empty for fewer than two positive values.

    Attributes
    ----------
    f : list of float
        Geometric bin centres.
    P : list of float
        Density per unit f.
    count : list of int
        Values per bin.
    edges : list of float
        Bin edges (one more than the bins).
    """

    f: list[float]
    P: list[float]
    count: list[int]
    edges: list[float]

    def as_dict(self) -> dict:
        """The ``analysis.json`` form (keys f, P, count, edges)."""
        return asdict(self)


def binned_density(values: np.ndarray, n_bins: int = 30, total: int | None = None) -> DensityHistogram:
    """P(f) on log-spaced bins between the smallest and largest positive value.

    Density per unit f, normalised by ``total`` values (default: all given),
    so subsets normalised by the full count add up.
    """
    values = np.asarray(values, dtype=float)
    values = values[values > 0.0]
    total = values.size if total is None else total
    if values.size < 2:
        return DensityHistogram([], [], [], [])
    edges = np.geomspace(values.min(), values.max() * (1 + 1e-12), n_bins + 1)
    counts, _ = np.histogram(values, bins=edges)
    density = counts / (total * np.diff(edges))
    return DensityHistogram(np.sqrt(edges[1:] * edges[:-1]).tolist(), density.tolist(), counts.tolist(), edges.tolist())


@dataclass
class ForceAnalysis:
    """Normal (unsigned, attractive, repulsive) and tangential force statistics of one contact frame."""

    n_contacts: int
    n_attractive: int
    n_repulsive: int
    mean_normal_force: float
    mean_tangential_force: float
    normal: ExponentFit
    tangential: ExponentFit | None
    attractive: ExponentFit
    repulsive: ExponentFit
    histograms: dict[str, DensityHistogram] = field(default_factory=dict)  # normal, attractive, repulsive, tangential
    signed_normal: dict = field(default_factory=dict)


def analyse_contact_forces(
    contacts: ContactFrame,
    small_range: tuple[float, float] = DEFAULT_SMALL_RANGE,
    large_range: tuple[float, float] = DEFAULT_LARGE_RANGE,
    n_bootstrap: int = 0,
    seed: int = 0,
) -> ForceAnalysis:
    """P(f) and exponents of the normal and tangential forces of the live contacts.

    Raises
    ------
    ValueError
        If the contact dump has no normal-force column.
    """
    if "normal_force" not in contacts.quantities:
        raise ValueError(f"{contacts.source}: no normal-force column (p1 of compute pair/local) in the contact dump")
    alive = contacts.alive()
    fn = contacts.quantities["normal_force"][alive]
    mean_fn = float(np.mean(np.abs(fn))) if fn.size else float("nan")
    attractive = fn[fn < 0.0]  # D10: negative = attractive
    repulsive = fn[fn > 0.0]
    common = dict(small_range=small_range, large_range=large_range, n_bootstrap=n_bootstrap, seed=seed)
    normal = fit_exponents(fn, **common)
    fit_attractive = fit_exponents(attractive, mean_force=mean_fn, **common)
    fit_repulsive = fit_exponents(repulsive, mean_force=mean_fn, **common)
    tangential_fit = None
    mean_ft = float("nan")
    histograms: dict[str, DensityHistogram] = {}
    if fn.size:
        histograms["normal"] = binned_density(np.abs(fn) / mean_fn)
        histograms["attractive"] = binned_density(np.abs(attractive) / mean_fn, total=fn.size)
        histograms["repulsive"] = binned_density(repulsive / mean_fn, total=fn.size)
    if "tangential_force" in contacts.quantities:
        ft = np.abs(contacts.quantities["tangential_force"][alive])
        if ft.size and np.any(ft > 0):
            mean_ft = float(np.mean(ft))
            tangential_fit = fit_exponents(ft, **common)
            histograms["tangential"] = binned_density(ft / mean_ft)
    signed = {}
    if fn.size:
        # signed distribution of Fig. 7 (here positive = repulsive, D10)
        counts, edges = np.histogram(fn / mean_fn, bins=41)
        signed = {
            "f": (0.5 * (edges[1:] + edges[:-1])).tolist(),
            "P": (counts / (fn.size * np.diff(edges))).tolist(),
            "sign_convention": "positive = repulsive, negative = attractive",
        }
    return ForceAnalysis(
        n_contacts=int(fn.size),
        n_attractive=int(attractive.size),
        n_repulsive=int(repulsive.size),
        mean_normal_force=mean_fn,
        mean_tangential_force=mean_ft,
        normal=normal,
        tangential=tangential_fit,
        attractive=fit_attractive,
        repulsive=fit_repulsive,
        histograms=histograms,
        signed_normal=signed,
    )
