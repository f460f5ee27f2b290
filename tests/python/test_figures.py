"""The figures' reading rules (issue 25, item 7): every line a legend (or an annotation) explains, no legend entry
twice in one panel, every axis named, and length axes in a stated unit (r_p or d = 2 r_p, never bare metres).

The per-run figures are built from a synthetic run folder (the one of test_analysis_cli), the study and collapse
figures from case summaries; nothing is written to disk.
"""

from __future__ import annotations

import json
import math

import pytest
from adpack import formulas, study
from adpack.analysis.collapse import collapse_groups
from adpack.pipeline import AnalysisOptions, analyse_run
from adpack.plotting import run_figures
from adpack.plotting.adhesion_map import AdhesionPoint, adhesion_figure, study_figure
from adpack.plotting.collapse import collapse_figure
from matplotlib.colors import to_rgba
from matplotlib.container import ErrorbarContainer
from test_analysis_cli import make_run


def _style(artist) -> tuple:
    """What tells two lines apart to a reader: colour, line style and marker."""
    return (to_rgba(artist.get_color()), artist.get_linestyle(), artist.get_marker())


def unexplained_lines(axes) -> list[str]:
    """Lines of ``axes`` that no legend entry explains: unlabelled, and not drawn in the style of a labelled line.

    The lines an errorbar draws (caps) belong to its entry; a line whose style a labelled line shares is explained
    by that entry (e.g. the regime bounds: one entry, three lines).
    """
    in_errorbars = set()
    labelled_styles = set()
    for container in axes.containers:
        if isinstance(container, ErrorbarContainer):
            data_line, caps, _ = container.lines
            in_errorbars.update(caps)
            if data_line is not None:
                in_errorbars.add(data_line)
                if not container.get_label().startswith("_"):
                    labelled_styles.add(_style(data_line))
    for line in axes.lines:
        if not line.get_label().startswith("_"):
            labelled_styles.add(_style(line))
    return [
        f"{axes.get_title() or axes.get_ylabel()}: line {line.get_label()} {_style(line)}"
        for line in axes.lines
        if line not in in_errorbars and line.get_label().startswith("_") and _style(line) not in labelled_styles
    ]


def duplicate_entries(axes) -> list[str]:
    labels = axes.get_legend_handles_labels()[1]
    return sorted({label for label in labels if labels.count(label) > 1})


def check_figure(figure) -> None:
    for axes in figure.axes:
        if axes.get_label() == "<colorbar>" or not (axes.lines or axes.collections or axes.containers):
            continue  # a colour bar names itself (its label), an empty panel has nothing to explain
        assert not unexplained_lines(axes), unexplained_lines(axes)
        assert not duplicate_entries(axes), duplicate_entries(axes)
        assert axes.get_xlabel() and axes.get_ylabel(), f"unnamed axis in {axes.get_title()!r}"
        if axes.lines and any(not line.get_label().startswith("_") for line in axes.lines):
            assert axes.get_legend() is not None, f"labelled lines without a legend in {axes.get_title()!r}"


@pytest.fixture(scope="module")
def run_analysis(tmp_path_factory):
    folder = tmp_path_factory.mktemp("figures") / "run"
    make_run(folder)
    params = json.loads((folder / "params.json").read_text())
    return analyse_run(
        folder / "final_atoms.dump", folder / "final_contacts.dump", params, AnalysisOptions(n_bootstrap=0)
    )


def test_per_run_figures_explain_every_line(run_analysis):
    figures = run_figures(run_analysis)
    assert set(figures) == {"packing", "coordination", "rdf", "forces", "forces_logbin_counts", "adhesion"}
    for figure in figures.values():
        check_figure(figure)


def test_each_force_figure_names_its_convention(run_analysis):
    """P(f) as a density and as counts per log bin differ by one power of f: each figure says which it shows."""
    figures = run_figures(run_analysis)
    for axes in figures["forces"].axes:
        assert axes.get_ylabel() == "P(f): probability density per unit f" and "density" in axes.get_title()
    for axes in figures["forces_logbin_counts"].axes:
        assert "per log bin" in axes.get_ylabel() and "counts per log bin" in axes.get_title()
        assert any("counts ∝ f^θ" in label for label in axes.get_legend_handles_labels()[1])


def test_length_axes_state_their_unit(run_analysis):
    figures = run_figures(run_analysis)
    packing = figures["packing"]
    for axes in packing.axes:
        if axes.get_xlabel().startswith("x"):
            assert "r_p" in axes.get_xlabel(), axes.get_xlabel()
    side = [axes for axes in packing.axes if axes.get_ylabel().startswith("z")][0]
    # in r_p: the synthetic packing is 10 r-units wide with r = 0.5 * 1.03 (in µm), so about 19.4 r_p
    low, high = side.get_xlim()
    assert high - low == pytest.approx(10 / (0.5 * 1.03) + 2, rel=0.02)
    assert "2 r_p" in figures["rdf"].axes[0].get_xlabel()


def summary(label, rp, U0, w, phi, z):
    case = study.CaseSummary(label, rp, U0, w, formulas.adhesion_number(w, 2500.0, U0, rp), 1000, 3, 3)
    case.means.update(phi_slab=phi[0], Z_geometric_mean=z[0], Z_network_mean=z[0])
    case.sems.update(phi_slab=phi[1], Z_geometric_mean=z[1], Z_network_mean=z[1])
    return case


CASES = [
    summary("a", 1e-6, 0.5, 0.03, (0.17, 0.01), (2.30, 0.02)),
    summary("a2", 2e-6, 0.35355339, 0.03, (0.18, 0.003), (2.30, 0.03)),
    summary("e", 1e-6, 3.5355339, 0.03, (0.42, 0.002), (3.68, 0.02)),
    summary("f", 1e-6, 3.4641016, 3e-5, (0.62, 0.002), (4.61, 0.02)),
]


def test_study_and_collapse_figures_explain_every_line():
    check_figure(study_figure(CASES, title="4 cases"))
    groups = collapse_groups(CASES)
    assert len(groups) == 1 and math.isclose(groups[0].Ad, 48.0, rel_tol=1e-6)
    check_figure(collapse_figure(groups))


@pytest.mark.parametrize("runs", [3, 12])
def test_many_runs_share_one_legend_entry(runs):
    points = [AdhesionPoint(10.0 ** (k / 4), 0.3, 3.0, 3.1) for k in range(runs)]
    figure = adhesion_figure(points, title=f"{runs} runs")
    check_figure(figure)
    labels = figure.axes[0].get_legend_handles_labels()[1]
    run_entries = [label for label in labels if "run" in label]
    assert len(run_entries) == (runs if runs <= 8 else 1), run_entries
