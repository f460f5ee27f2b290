"""The rules of adpack.formulas that the decks copy (the deck side is tested in tests/integration)."""

from __future__ import annotations

import math

import pytest
from adpack import formulas


@pytest.mark.parametrize(
    "stiffness_scale,expected",
    [(0.01, formulas.RESOLVED_DT_FACTOR), (0.999, formulas.RESOLVED_DT_FACTOR), (1.0, formulas.BOUNCING_DT_FACTOR)],
)
def test_auto_dt_factor_keeps_the_rule_with_the_reduced_model_only(stiffness_scale, expected):
    assert formulas.auto_dt_factor(stiffness_scale) == expected
    # the values of docs/accuracy_cost.md: t_c/50 (physics.md 12.5) and the measured 2.5x coarser step
    assert (formulas.RESOLVED_DT_FACTOR, formulas.BOUNCING_DT_FACTOR) == (0.02, 0.05)


@pytest.mark.parametrize("bad", [0.0, -0.5, 1.5, math.nan, math.inf])
def test_auto_dt_factor_names_a_bad_stiffness_scale(bad):
    with pytest.raises(ValueError, match="stiffness_scale must be in \\(0, 1\\]"):
        formulas.auto_dt_factor(bad)


def test_injection_speed_and_work_of_adhesion_invert_the_adhesion_number():
    U0 = formulas.injection_speed(48.0, 0.03, 2500.0, 1e-6)
    assert formulas.adhesion_number(0.03, 2500.0, U0, 1e-6) == pytest.approx(48.0, rel=1e-12)
    w = formulas.work_of_adhesion(48.0, 2500.0, 0.5, 1e-6)
    assert w == pytest.approx(0.03, rel=1e-12)  # the seed's case a: w = 30 mJ/m^2 at U0 = 0.5 m/s gives Ad = 48
