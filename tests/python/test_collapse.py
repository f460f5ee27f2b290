"""The Ad collapse test of a study: grouping by Ad, the spreads in value and in standard errors, the files."""

from __future__ import annotations

import io
import math

import pytest
from adpack import formulas, study
from adpack.analysis.collapse import collapse_groups, collapse_rows, describe, pairwise_max_sigma
from adpack.plotting.collapse import seed_values
from test_study import FAST, FakeLauncher


def case(label: str, rp: float, U0: float, w: float, phi: tuple[float, float], z: tuple[float, float]):
    summary = study.CaseSummary(label, rp, U0, w, formulas.adhesion_number(w, 2500.0, U0, rp), 1000, 3, 3)
    summary.means.update(phi_slab=phi[0], Z_geometric_mean=z[0])
    summary.sems.update(phi_slab=phi[1], Z_geometric_mean=z[1])
    return summary


def test_pairwise_max_sigma_is_the_largest_difference_over_its_combined_error():
    assert pairwise_max_sigma([0.20, 0.25], [0.01, 0.0]) == pytest.approx(5.0)
    # three values: the worst pair is the outer one, (0.30 - 0.20) / hypot(0.03, 0.04) = 2
    assert pairwise_max_sigma([0.20, 0.26, 0.30], [0.03, 0.01, 0.04]) == pytest.approx(2.0)
    assert math.isnan(pairwise_max_sigma([0.2, 0.3], [0.01, math.nan]))  # one run: no standard error
    assert math.isnan(pairwise_max_sigma([0.2, 0.3], [0.0, 0.0]))
    assert pairwise_max_sigma([0.2], [0.01]) == 0.0


def test_cases_of_one_ad_from_different_triples_form_a_group():
    a = case("a", 1e-6, 0.5, 0.03, (0.172, 0.011), (2.296, 0.016))
    # U0 written with eight digits: Ad = 48.0000016, the same adhesion number
    speed = case("speed", 2e-6, 0.35355339, 0.03, (0.181, 0.003), (2.298, 0.026))
    alone = case("b", 5e-6, 0.5, 0.03, (0.265, 0.009), (2.731, 0.024))
    near = case("near", 1e-6, 0.5 * 1.001, 0.03, (0.3, 0.01), (3.0, 0.01))  # Ad 0.2 % off: another Ad
    unknown = case("x", 1e-6, 0.5, 0.03, (0.1, 0.01), (2.0, 0.01))
    unknown.Ad = None
    groups = collapse_groups([a, alone, near, speed, unknown])
    assert len(groups) == 1
    group = groups[0]
    assert [c.label for c in group.cases] == ["a", "speed"]
    assert group.Ad == pytest.approx(48.0)
    assert group.spread["phi_slab"] == pytest.approx(0.009)
    assert group.max_sigma["phi_slab"] == pytest.approx(0.009 / math.hypot(0.011, 0.003))
    assert group.max_sigma["Z_geometric_mean"] == pytest.approx(0.002 / math.hypot(0.016, 0.026))
    # the same triple twice (two labels) is no collapse test
    assert collapse_groups([a, case("a again", 1e-6, 0.5, 0.03, (0.2, 0.01), (2.3, 0.01))]) == []
    with pytest.raises(ValueError, match="relative tolerance -1"):
        collapse_groups([a], relative=-1)


def test_rows_and_line_carry_the_groups_numbers():
    groups = collapse_groups(
        [
            case("b", 5e-6, 0.5, 0.03, (0.265, 0.009), (2.731, 0.024)),
            case("v", 1e-6, 1.11803399, 0.03, (0.211, 0.004), (2.550, 0.009)),
        ]
    )
    header, rows = collapse_rows(groups)
    assert len(rows) == 2
    fields = dict(zip(header, rows[1]))
    assert fields["Ad"] == pytest.approx(9.6) and fields["label"] == "v"
    assert fields["group_phi_slab_spread"] == pytest.approx(0.054)
    assert fields["group_phi_slab_max_sigma"] == pytest.approx(0.054 / math.hypot(0.009, 0.004))
    line = describe(groups[0])
    assert line.startswith("Ad collapse at Ad = 9.6, 2 triples: φ spread 0.0540 (largest pair 5.5 combined s.e.)")


def test_seed_reference_is_table_iii_where_it_has_the_ad_else_the_fits_where_they_hold():
    assert seed_values(48.0) == (0.155, 2.24, "seed Table III")
    phi, z, what = seed_values(5.0)
    assert what == "seed's fits"
    assert phi == pytest.approx(0.64 - 0.134 * 5.0**0.513) and z == pytest.approx(3.915 - 1.113 * math.log10(5.0))
    assert seed_values(500.0) is None


def test_a_study_with_one_ad_from_two_triples_writes_the_collapse_files(tmp_path):
    spec = study.build_spec(case=["1e-6,0.5,0.03", "2e-6,0.35355339,0.03"], seeds=2, extra=["--N", "12"])
    out = tmp_path / "collapse"
    stream = io.StringIO()
    study.run_study(spec, out, 2, FakeLauncher(), options=FAST, figure=True, stream=stream)
    lines = (out / study.COLLAPSE_CSV).read_text().splitlines()
    assert len(lines) == 1 + 2
    assert (out / study.COLLAPSE_FIGURE).stat().st_size > 10_000
    assert "Ad collapse at Ad = 48, 2 triples" in stream.getvalue()


def test_a_study_without_a_repeated_ad_writes_no_collapse_files(tmp_path):
    out = tmp_path / "plain"
    study.run_study(study.build_spec(ad="48,2.4", seeds=2, extra=["--N", "12"]), out, 2, FakeLauncher(), options=FAST)
    assert (out / study.CASES_CSV).is_file()
    assert not (out / study.COLLAPSE_CSV).exists() and not (out / study.COLLAPSE_FIGURE).exists()
