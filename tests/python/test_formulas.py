"""The rules of adpack.formulas (the deck side is tested in tests/integration)."""

from __future__ import annotations

import pytest
from adpack import formulas


def test_injection_speed_and_work_of_adhesion_invert_the_adhesion_number():
    U0 = formulas.injection_speed(48.0, 0.03, 2500.0, 1e-6)
    assert formulas.adhesion_number(0.03, 2500.0, U0, 1e-6) == pytest.approx(48.0, rel=1e-12)
    w = formulas.work_of_adhesion(48.0, 2500.0, 0.5, 1e-6)
    assert w == pytest.approx(0.03, rel=1e-12)  # the seed's case a: w = 30 mJ/m^2 at U0 = 0.5 m/s gives Ad = 48
