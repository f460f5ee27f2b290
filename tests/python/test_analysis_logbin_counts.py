"""P(f) as counts per logarithmic bin: the exponents a plot of counts gives, on forces of known density exponents.

The claim under test (adpack.analysis.logbin_counts): per log bin the counts carry one more power of f than the
density, so a power-law density f^θ gives counts f^(θ+1) exactly, while an exponential density exp(-βf) gives
counts f exp(-βf), whose fitted decay rate is below β. The predictions are computed here independently of the
module: the expected count of every bin from the exact distribution function, fitted by scipy's optimiser.
"""

from __future__ import annotations

import numpy as np
import pytest
from adpack.analysis.logbin_counts import (
    fit_logbin_count_exponents,
    logarithmic_bins,
    logbin_counts,
    poisson_log_linear_fit,
)
from scipy import optimize, special

SAMPLES = 400_000
BETA = 1.0
KNEE = 1.0  # the piecewise density is a pure power law below, a pure exponential above


def piecewise_forces(theta: float, beta: float, n: int, rng: np.random.Generator) -> np.ndarray:
    """Forces of density C f^theta for f <= 1 and C exp(-beta (f - 1)) above (continuous at f = 1)."""
    mass_power, mass_exponential = 1.0 / (theta + 1.0), 1.0 / beta
    power = rng.random(n) < mass_power / (mass_power + mass_exponential)
    f = np.empty(n)
    f[power] = rng.random(int(power.sum())) ** (1.0 / (theta + 1.0))
    f[~power] = KNEE + rng.exponential(1.0 / beta, int((~power).sum()))
    return f


def piecewise_cdf(f: np.ndarray, theta: float, beta: float) -> np.ndarray:
    mass_power, mass_exponential = 1.0 / (theta + 1.0), 1.0 / beta
    total = mass_power + mass_exponential
    below = np.minimum(f, KNEE) ** (theta + 1.0) / (theta + 1.0)
    above = np.where(f > KNEE, (1.0 - np.exp(-beta * (f - KNEE))) / beta, 0.0)
    return (below + above) / total


def predicted_slope(edges: np.ndarray, cdf, n: int, lo: float, hi: float, regressor) -> float:
    """The slope a Poisson fit of exp(a + s x(f)) gives to the *expected* counts of the bins centred in [lo, hi]."""
    centres = np.sqrt(edges[1:] * edges[:-1])
    expected = n * np.diff(cdf(edges))
    chosen = (centres > lo) & (centres <= hi)
    x, mu = regressor(centres[chosen]), expected[chosen]

    def negative_log_likelihood(params):
        model = params[0] + params[1] * x
        return float(np.sum(np.exp(model) - mu * model))

    start = np.polyfit(x, np.log(mu), 1)[::-1]
    solution = optimize.minimize(negative_log_likelihood, start, method="Nelder-Mead", options={"xatol": 1e-10})
    return float(solution.x[1])


@pytest.mark.parametrize("theta", [-0.3, 0.5])
def test_a_power_law_density_gives_counts_of_one_more_power(theta):
    f = piecewise_forces(theta, BETA, SAMPLES, np.random.default_rng(11))
    fit = fit_logbin_count_exponents(f)
    assert fit.reason == "" and fit.theta_error < 0.01
    assert abs(fit.theta - (theta + 1.0)) < 3.0 * fit.theta_error
    # the density exponent itself (no +1) is many standard errors away: the test can tell the conventions apart
    assert abs(fit.theta - theta) > 50 * fit.theta_error


@pytest.mark.parametrize("theta", [-0.3, 0.5])
def test_an_exponential_density_gives_a_slower_decay_of_the_counts(theta):
    """β is not the same under both conventions: the counts of a log bin are f exp(-βf), not exp(-βf)."""
    f = piecewise_forces(theta, BETA, SAMPLES, np.random.default_rng(12))
    fit = fit_logbin_count_exponents(f)
    edges = logarithmic_bins(f)
    beta_expected = -predicted_slope(edges, lambda x: piecewise_cdf(x, theta, BETA), f.size, 1.5, np.inf, lambda c: c)
    assert abs(fit.beta - beta_expected) < 3.0 * fit.beta_error + 1e-3
    # the shift is the slope of ln f against f over the fitted bins, about <1/f>: 0.2-0.5 here
    assert 0.2 < BETA - fit.beta < 0.5


def test_a_gamma_density_gives_less_than_one_more_power_with_a_separate_power_law():
    """For P ∝ f^θ exp(-βf) the power law alone over 0 < f <= 0.5 also absorbs the exponential's local slope."""
    theta, beta = 0.879, 0.839
    f = np.random.default_rng(13).gamma(theta + 1.0, 1.0 / beta, SAMPLES)
    fit = fit_logbin_count_exponents(f)
    edges = logarithmic_bins(f)
    cdf = lambda x: special.gammainc(theta + 1.0, beta * x)  # noqa: E731
    theta_expected = predicted_slope(edges, cdf, f.size, 0.0, 0.5, np.log)
    assert abs(fit.theta - theta_expected) < 3.0 * fit.theta_error + 1e-3
    assert 0.1 < (theta + 1.0) - theta_expected < 0.3


def test_the_poisson_fit_recovers_an_exact_log_linear_law():
    x = np.linspace(-3.0, 0.0, 25)
    intercept, slope, _, slope_error = poisson_log_linear_fit(x, 1000.0 * np.exp(0.7 * x))
    assert slope == pytest.approx(0.7, abs=1e-9) and intercept == pytest.approx(np.log(1000.0), abs=1e-9)
    assert 0 < slope_error < 0.05


def test_bins_are_fixed_decade_tenths_holding_every_force():
    values = np.array([0.0, 0.013, 0.1, 0.5, 1.0, 7.9])
    edges = logarithmic_bins(values)
    assert edges[0] == pytest.approx(10**-1.9) and edges[-1] == pytest.approx(10**0.9)
    assert np.allclose(np.diff(np.log10(edges)), 0.1)
    histogram = logbin_counts(values)
    assert sum(histogram.count) == 5  # the zero is not a magnitude on a log axis
    assert sum(histogram.fraction) == pytest.approx(1.0)


def test_too_few_forces_give_no_fit_and_say_why():
    fit = fit_logbin_count_exponents(np.array([0.1, 0.2, 3.0]))
    assert fit.theta is None and fit.beta is None and "too few" in fit.reason


def test_zero_bins_per_decade_is_refused_by_name():
    with pytest.raises(ValueError, match="bins_per_decade must be >= 1, got 0"):
        logarithmic_bins(np.array([0.5, 1.0]), 0)
