"""P(f) exponents recovered from forces drawn from a known distribution."""

from __future__ import annotations

import numpy as np
import pytest
from adpack.analysis.forces import analyse_contact_forces, binned_density, fit_exponents
from adpack.readers import iter_contact_frames
from dump_text_writer import local_frame_text

THETA, BETA = 0.879, 0.839  # seed §3.4, normal forces
SAMPLES = 200_000


@pytest.fixture(scope="module")
def gamma_forces():
    # P(f) ∝ f^0.879 exp(-0.839 f) is a gamma distribution of shape 1.879 and rate 0.839
    return np.random.default_rng(2024).gamma(THETA + 1.0, 1.0 / BETA, SAMPLES)


def test_exponents_of_the_raw_forces(gamma_forces):
    fit = fit_exponents(gamma_forces, normalise=False)
    assert fit.theta == pytest.approx(THETA, rel=0.05)
    assert fit.beta == pytest.approx(BETA, rel=0.05)
    # the statistical errors are small against the 5 % tolerance and the truth lies within 4 sigma
    assert abs(fit.theta - THETA) < 4 * fit.theta_error and fit.theta_error < 0.02
    assert abs(fit.beta - BETA) < 4 * max(fit.beta_error, 0.003)
    assert fit.n_small + fit.n_large < fit.n_forces


def test_exponents_of_normalised_forces(gamma_forces):
    fit = fit_exponents(gamma_forces, n_bootstrap=20, seed=1)
    mean = gamma_forces.mean()
    # f = F / <F>: theta is scale free, beta scales with the mean
    assert fit.mean_force == pytest.approx(mean)
    assert fit.theta == pytest.approx(THETA, rel=0.05)
    assert fit.beta == pytest.approx(BETA * mean, rel=0.05)
    assert fit.theta_error_bootstrap is not None and 0 < fit.theta_error_bootstrap < 0.03
    assert fit.small_range == (0.0, 0.5) and fit.large_range == (1.5, np.inf)


def test_a_pure_exponential_has_theta_zero():
    forces = np.random.default_rng(8).exponential(1.0, SAMPLES)
    fit = fit_exponents(forces)
    assert fit.theta == pytest.approx(0.0, abs=0.04)
    assert fit.beta == pytest.approx(1.0, rel=0.03)


def test_too_few_forces_give_no_fit():
    fit = fit_exponents(np.array([0.1, 0.2, 3.0]))
    assert fit.theta is None and fit.beta is None and "too few" in fit.reason


def test_binned_density_integrates_to_one(gamma_forces):
    hist = binned_density(gamma_forces / gamma_forces.mean())
    assert np.sum(np.asarray(hist.P) * np.diff(hist.edges)) == pytest.approx(1.0, rel=1e-12)


def test_attractive_and_repulsive_are_separated(tmp_path):
    rng = np.random.default_rng(3)
    n = 40_000
    repulsive = rng.gamma(THETA + 1.0, 1.0 / BETA, n)
    attractive = rng.gamma(1.5, 1.0 / 2.0, n // 2)  # a different law for the attractive half
    normal = np.r_[repulsive, -attractive] * 1e-7  # D10: negative = attractive
    m = normal.size
    table = {
        "c_ids[1]": np.arange(m) % 500 + 1,
        "c_ids[2]": np.arange(m) % 499 + 2,
        "c_pf[1]": normal,
        "c_pf[2]": rng.gamma(1.848, 1 / 0.888, m) * 1e-8,
        **{f"c_pf[{k}]": np.zeros(m) for k in (3, 4, 5, 6)},
        "c_pf[7]": np.ones(m),
    }
    table["c_pf[7]"][:100] = 0  # not in contact: left out
    path = tmp_path / "contacts.dump"
    path.write_text(local_frame_text(0, [0, 0, 0], [1, 1, 1], table))
    forces = analyse_contact_forces(next(iter_contact_frames(path)))
    assert forces.n_contacts == m - 100
    assert (forces.n_repulsive, forces.n_attractive) == (n - 100, n // 2)
    assert forces.mean_normal_force == pytest.approx(np.mean(np.abs(normal[100:])))
    assert forces.repulsive.theta == pytest.approx(THETA, rel=0.1)
    assert forces.attractive.theta == pytest.approx(0.5, rel=0.1)
    # both subsets are normalised by the mean of all normal forces: beta in those units
    mean = forces.mean_normal_force / 1e-7
    assert forces.repulsive.beta == pytest.approx(BETA * mean, rel=0.1)
    assert forces.attractive.beta == pytest.approx(2.0 * mean, rel=0.1)
    assert forces.tangential.theta == pytest.approx(0.848, rel=0.1)
    # the attractive and repulsive histograms add up to the unsigned one
    total = sum(
        np.sum(np.asarray(forces.histograms[k].P) * np.diff(forces.histograms[k].edges))
        for k in ("attractive", "repulsive")
    )
    assert total == pytest.approx(1.0, rel=1e-9)
