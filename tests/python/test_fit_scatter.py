"""The grid's scatter about the seed's fits, per regime: the references, the RMS, the files of a study."""

from __future__ import annotations

import io
import math

import pytest
from adpack import study
from adpack.analysis.fit_scatter import describe_scatter, reference_for, regime_scatter, scatter_rows
from test_collapse import case
from test_study import FAST, FakeLauncher


def test_each_regime_is_judged_against_the_seeds_curve_for_it():
    # Eq. 10 at Ad = 1: 0.64 - 0.134; the Z fit at Ad = 10: 3.915 - 1.113
    assert reference_for("phi", 1.0) == (pytest.approx(0.506), "Eq. 10")
    assert reference_for("Z", 10.0)[0] == pytest.approx(2.802)
    assert reference_for("phi", 0.001)[0] == pytest.approx(0.64 - 0.134 * 0.001**0.513)
    # from Ad = 20 on the asymptotes of §4, below Ad = 1 no Z curve (the seed gives a range)
    assert reference_for("phi", 20.0)[0] == 0.125 and reference_for("Z", 48.0)[0] == 2.0
    assert reference_for("Z", 0.96) is None
    with pytest.raises(ValueError, match="Ad must be > 0"):
        reference_for("phi", 0.0)
    with pytest.raises(ValueError, match="quantity"):
        reference_for("theta", 1.0)


def test_the_rms_and_the_mean_residual_per_regime():
    # Ad = 48 (1 um), 9.6 (5 um), 4.8 (10 um): w = 0.03, U0 = 0.5, rho 2500; Ad 0.96 at 50 um
    high = case("a", 1e-6, 0.5, 0.03, (0.175, 0.01), (2.30, 0.02))
    b = case("b", 5e-6, 0.5, 0.03, (0.0, 0.005), (0.0, 0.03))
    c = case("c", 10e-6, 0.5, 0.03, (0.0, 0.002), (0.0, 0.04))
    b.means.update(phi_slab=reference_for("phi", b.Ad)[0] + 0.03, Z_geometric_mean=reference_for("Z", b.Ad)[0] - 0.2)
    c.means.update(phi_slab=reference_for("phi", c.Ad)[0] - 0.01, Z_geometric_mean=reference_for("Z", c.Ad)[0] + 0.1)
    e = case("e", 50e-6, 0.5, 0.03, (0.52, 0.001), (3.73, 0.02))
    unknown = case("x", 1e-6, 0.5, 0.03, (0.3, 0.01), (3.0, 0.01))
    unknown.Ad = None
    rows = {row.regime: row for row in regime_scatter([high, b, c, e, unknown])}
    assert list(rows) == ["RLP", "adhesion", "asymptotic"]
    adhesion = rows["adhesion"]
    assert adhesion.n_cases == 2
    assert adhesion.phi_rms == pytest.approx(math.sqrt((0.03**2 + 0.01**2) / 2))
    assert adhesion.phi_mean == pytest.approx(0.01)
    assert adhesion.z_rms == pytest.approx(math.sqrt((0.2**2 + 0.1**2) / 2))
    assert adhesion.z_mean == pytest.approx(-0.05)
    assert adhesion.phi_sem_rms == pytest.approx(math.sqrt((0.005**2 + 0.002**2) / 2))
    assert rows["asymptotic"].phi_mean == pytest.approx(0.05) and rows["asymptotic"].z_mean == pytest.approx(0.3)
    assert rows["RLP"].phi_mean == pytest.approx(0.52 - reference_for("phi", e.Ad)[0])
    assert rows["RLP"].z_reference == "" and math.isnan(rows["RLP"].z_rms)
    assert "Z: no curve in the seed" in describe_scatter(rows["RLP"])
    header, body = scatter_rows(list(rows.values()))
    assert header[:2] == ["regime", "n_cases"] and [r[1] for r in body] == [1, 2, 1]


def test_a_study_over_two_sizes_writes_the_grid_files_and_one_size_does_not(tmp_path):
    spec = study.build_spec(case=["1e-6,0.5,0.03", "5e-6,0.5,0.03"], seeds=2, extra=["--N", "12"])
    out = tmp_path / "grid"
    stream = io.StringIO()
    study.run_study(spec, out, 2, FakeLauncher(), options=FAST, figure=True, stream=stream)
    lines = (out / study.SCATTER_CSV).read_text().splitlines()
    assert lines[0].startswith("regime,n_cases") and len(lines) == 1 + 2  # Ad 48 and 9.6: two regimes
    assert (out / study.GRID_FIGURE).stat().st_size > 10_000
    assert stream.getvalue().count("fit scatter, ") == 2
    plain = tmp_path / "plain"
    study.run_study(study.build_spec(ad="48,2.4", seeds=2, extra=["--N", "12"]), plain, 2, FakeLauncher(), options=FAST)
    assert not (plain / study.SCATTER_CSV).exists() and not (plain / study.GRID_FIGURE).exists()
