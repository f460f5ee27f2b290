"""Adhesion number, regimes and the seed's fits against its Table III."""

from __future__ import annotations

import numpy as np
import pytest
from adpack.analysis.adhesion import (
    SEED_TABLE_III,
    adhesion_number,
    adhesion_summary,
    phi_reference,
    regime,
    z_reference,
)


@pytest.mark.parametrize(
    "rp, U0, w, expected",
    [
        (1e-6, 0.5, 0.030, 48.0),  # Table III case a (r_p = 1 um, Table I)
        (5e-6, 0.5, 0.030, 9.6),  # case b
        (10e-6, 0.5, 0.030, 4.8),  # case c
        (5e-6, 1.0, 0.030, 2.4),  # case d
    ],
)
def test_adhesion_number_of_the_seed_cases(rp, U0, w, expected):
    # Ad = w / (2 rho U0^2 R), R = rp / 2, rho = 2500 kg/m^3
    assert adhesion_number(w, 2500.0, U0, rp) == pytest.approx(expected, rel=1e-12)


def test_bad_parameters_are_named():
    with pytest.raises(ValueError, match="U0 must be positive"):
        adhesion_number(0.03, 2500.0, 0.0, 1e-6)
    with pytest.raises(ValueError, match="w must be >= 0"):
        adhesion_number(-1.0, 2500.0, 1.0, 1e-6)
    with pytest.raises(KeyError, match="rho"):
        adhesion_summary({"rp": 1e-6, "w": 0.03, "U0": 1.0})


def test_regimes():
    assert [regime(a) for a in (1e-4, 0.01, 0.011, 0.5, 1.0, 19.9, 20.0, 500.0)] == [
        "RCP",
        "RCP",
        "RLP",
        "RLP",
        "adhesion",
        "adhesion",
        "asymptotic",
        "asymptotic",
    ]


def test_z_fit_reproduces_table_iii_in_the_adhesion_regime():
    assert z_reference(9.6) == pytest.approx(2.8217, abs=1e-4)  # decimal log: 3.915 - 1.113 * 0.98227
    for ad, _phi, z, _fit, _var in SEED_TABLE_III:
        if 1.0 < ad < 20.0:
            assert z_reference(ad) == pytest.approx(z, abs=0.03)
    # a natural log would miss Table III by far
    assert abs(3.915 - 1.113 * np.log(9.6) - 2.80) > 0.5


def test_phi_fit_values():
    assert phi_reference(1.0) == pytest.approx(0.64 - 0.134)
    assert phi_reference(2.4) == pytest.approx(0.64 - 0.134 * 2.4**0.513, rel=1e-12)
    for ad, phi, *_ in SEED_TABLE_III:
        if 1.0 < ad < 20.0:
            assert phi_reference(ad) == pytest.approx(phi, abs=0.06)  # the fit's scatter in Fig. 3


def test_summary_keeps_the_deck_ad():
    summary = adhesion_summary({"rp": 1e-6, "rho": 2500, "w": 0.03, "U0": 0.5, "Ad": 47.0})
    assert summary["Ad"] == pytest.approx(48.0) and summary["regime"] == "asymptotic"
    assert summary["Ad_from_params"] == 47.0
    assert summary["Z_reference"] == pytest.approx(3.915 - 1.113 * np.log10(48.0))
