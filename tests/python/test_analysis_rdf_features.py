"""The g(r) detectors of the seed's §3.3 statements: on an FCC lattice, whose shells are at √n d, and on g(r)
curves whose valleys are known."""

from __future__ import annotations

import math

import numpy as np
import pytest
from adpack.analysis.rdf import radial_distribution
from adpack.analysis.rdf_features import features_of_gr, rdf_features
from packings import lattice_dump


def test_the_peaks_of_an_fcc_lattice_are_its_shells(tmp_path):
    frame, _ = lattice_dump(tmp_path, "fcc", n_cells=4, n_planes=21)
    features = features_of_gr(radial_distribution(frame).as_dict())
    assert features.first_peak_r == pytest.approx(1.0, abs=0.02)
    # between the first shell (d) and the second (√2 d) an FCC lattice has no neighbour at all
    assert features.valley_g == 0.0 and features.dips_below_one
    assert features.nearest_peak["sqrt3"] == pytest.approx(math.sqrt(3.0), abs=0.02)
    assert features.nearest_peak["2"] == pytest.approx(2.0, abs=0.02)
    assert features.nearest_peak["sqrt7"] == pytest.approx(math.sqrt(7.0), abs=0.02)
    # √13 d lies beyond r_max (half the 5.7 d period): not reported rather than matched to another peak
    assert features.nearest_peak["sqrt13"] is None
    # √2 d is a peak of FCC but not one of the seed's distances
    assert any(abs(r - math.sqrt(2.0)) < 0.02 for r in features.peaks_r)


def _curve(valley: float, ideal_per_bin: float):
    r = np.arange(0.01, 4.0, 0.02)
    g = np.ones_like(r)
    g[np.abs(r - 0.99) < 0.015] = 8.0  # the contact peak
    g[(r > 1.0) & (r < 1.7)] = valley  # the whole window of the valley search, 1 d .. 1.6 d
    return r, g, np.full(r.size, ideal_per_bin)


def test_a_valley_below_one_is_told_from_noise():
    # 400 ideal neighbours a bin: sigma of g against 1 is 0.05, so 0.85 is 3 sigma below
    features = rdf_features(*_curve(0.85, 400.0))
    assert features.dips_below_one and not features.valley_above_one
    assert features.valley_g_error == pytest.approx(0.05)
    # 25 a bin: sigma 0.2, and the same valley is undecided
    features = rdf_features(*_curve(0.85, 25.0))
    assert not features.dips_below_one and not features.valley_above_one


def test_a_valley_above_one_is_above_one():
    features = rdf_features(*_curve(1.3, 400.0))
    assert features.valley_above_one and not features.dips_below_one
    assert features.valley_g == pytest.approx(1.3) and 1.0 < features.valley_r <= 1.6
