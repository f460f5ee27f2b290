"""Figures of the distributions: P(Z) with its normal fit, g(r), and P(f) with the θ and β fits."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..analysis.coordination import CoordinationStatistics
from ..analysis.forces import ExponentFit, ForceAnalysis, fitted_density
from ..analysis.logbin_counts import LogBinCountAnalysis, LogBinCountFit, LogBinHistogram
from ..analysis.rdf import RDFResult
from .style import new_figure


def coordination_figure(geometric: CoordinationStatistics, network: CoordinationStatistics | None = None) -> Figure:
    """P(Z) bars (geometric, and force network if given) with their normal fits (seed Fig. 5)."""
    figure = new_figure()
    axes = figure.add_subplot()
    series = [("geometric", geometric, "tab:blue")]
    if network is not None:
        series.append(("force network", network, "tab:orange"))
    width = 0.8 / len(series)
    for k, (label, stats, colour) in enumerate(series):
        values = np.asarray(stats.values)
        offset = (k - (len(series) - 1) / 2) * width
        axes.bar(
            values + offset,
            stats.fractions,
            width=width,
            color=colour,
            alpha=0.6,
            label=f"{label}: <Z> = {stats.mean:.3f}",
        )
        z = np.linspace(-0.5, values.max() + 1.5, 300)
        if stats.fit_variance > 0:
            pdf = np.exp(-((z - stats.fit_mean) ** 2) / (2 * stats.fit_variance)) / np.sqrt(
                2 * np.pi * stats.fit_variance
            )
            axes.plot(
                z,
                pdf,
                color=colour,
                lw=1.5,
                label=f"normal fit: μ = {stats.fit_mean:.3f}, σ² = {stats.fit_variance:.3f}",
            )
    axes.set_xlabel("coordination number Z")
    axes.set_ylabel("P(Z)")
    axes.set_title(
        f"Z of the {geometric.n_spheres} spheres in the φ slab; "
        f"rattlers {geometric.rattler_fraction:.1%}, chain ends {geometric.chain_end_fraction:.1%}"
    )
    axes.legend(fontsize=8)
    return figure


def rdf_figure(rdf: RDFResult) -> Figure:
    """g(r) against r/d with the seed's reference distances marked (seed Fig. 6)."""
    figure = new_figure()
    axes = figure.add_subplot()
    axes.plot(rdf.r / rdf.diameter, rdf.g, color="k", lw=1.0, drawstyle="steps-mid", label="g(r) of this packing")
    axes.axhline(1.0, color="grey", lw=0.6, ls=":", label="g = 1 (no correlation)")
    marked = False
    for ratio, label in ((1.0, "d"), (np.sqrt(3.0), "√3 d"), (2.0, "2d"), (np.sqrt(7.0), "√7 d")):
        if ratio * rdf.diameter <= rdf.r_max:
            name = None if marked else "seed's reference distances (Fig. 6)"
            axes.axvline(ratio, color="tab:red", lw=0.5, ls="--", label=name)
            axes.text(ratio, 0.98, label, transform=axes.get_xaxis_transform(), fontsize=7, ha="center", va="top")
            marked = True
    axes.set_xlabel("r / d (d = 2 r_p, the mean sphere diameter)")
    axes.set_ylabel("g(r)")
    axes.legend(fontsize=7, loc="upper right")
    axes.set_title(
        f"g(r): Δr = {rdf.bin_width / rdf.diameter:.2f} d, {rdf.n_reference} reference spheres in the φ slab"
    )
    return figure


def _draw_fit(axes, fit: ExponentFit | None, colour: str, name: str) -> None:
    if fit is None or fit.theta is None:
        return
    lo_s, hi_s = fit.small_range
    lo_l, hi_l = fit.large_range
    f_small = np.geomspace(max(lo_s, 1e-3), hi_s, 50)
    upper = hi_l if np.isfinite(hi_l) else max(lo_l * 4, lo_l + 6.0)
    f_large = np.linspace(lo_l, upper, 50)
    theta = f"{name}: density θ = {fit.theta:.3f} ± {fit.theta_error or 0:.3f} ({lo_s:g} < f ≤ {hi_s:g})"
    axes.plot(f_small, fitted_density(fit, f_small, "small"), color=colour, lw=2.0, ls="--", label=theta)
    beta = f"{name}: density β = {fit.beta:.3f} ± {fit.beta_error or 0:.3f} (f ≥ {lo_l:g})"
    axes.plot(f_large, fitted_density(fit, f_large, "large"), color=colour, lw=2.0, ls=":", label=beta)


#: the y-axis label of the density figure: which convention it shows (the log-bin count figure is the other)
DENSITY_LABEL = "P(f): probability density per unit f"
#: the y-axis label of the log-bin count figure
LOGBIN_COUNTS_LABEL = "fraction of forces per log bin (counts / n)"


def force_figure(forces: ForceAnalysis) -> Figure:
    """P(f) of normal (all, attractive, repulsive) and tangential forces on log axes with the fits (seed Fig. 8).

    The density convention: probability per unit f, with the maximum-likelihood density exponents.
    """
    figure = new_figure(11.0, 4.6)
    normal_axes = figure.add_subplot(1, 2, 1)
    tangential_axes = figure.add_subplot(1, 2, 2)
    hist = forces.histograms
    for key, colour, marker, label in (
        ("normal", "k", "o", f"all normal ({forces.n_contacts})"),
        ("repulsive", "tab:blue", "^", f"repulsive ({forces.n_repulsive})"),
        ("attractive", "tab:red", "v", f"attractive ({forces.n_attractive})"),
    ):
        data = hist.get(key)
        if data and data.f:
            P = np.asarray(data.P)
            keep = P > 0
            normal_axes.plot(np.asarray(data.f)[keep], P[keep], marker, color=colour, ms=4, mfc="none", label=label)
    _draw_fit(normal_axes, forces.normal, "k", "normal")
    normal_axes.set_title("density per unit f: normal force, f = |F_n| / <|F_n|>")
    data = hist.get("tangential")
    if data and data.f:
        P = np.asarray(data.P)
        keep = P > 0
        tangential_axes.plot(
            np.asarray(data.f)[keep], P[keep], "s", color="tab:green", ms=4, mfc="none", label="tangential"
        )
    _draw_fit(tangential_axes, forces.tangential, "tab:green", "tangential")
    tangential_axes.set_title("density per unit f: tangential force, f = |F_t| / <|F_t|>")
    for axes in (normal_axes, tangential_axes):
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel("f")
        axes.set_ylabel(DENSITY_LABEL)
        if axes.has_data():
            axes.legend(fontsize=7)
    return figure


def _draw_logbin_panel(
    axes, histogram: LogBinHistogram | None, fit: LogBinCountFit | None, colour: str, name: str
) -> None:
    if not histogram or not histogram.f:
        return
    n = int(np.sum(histogram.count))
    f = np.asarray(histogram.f)
    fraction = np.asarray(histogram.fraction)
    keep = fraction > 0
    per_decade = histogram.bins_per_decade
    axes.plot(f[keep], fraction[keep], "o", color=colour, ms=4, mfc="none", label=f"{name} ({n} forces)")
    axes.axhline(1.0 / n, color="grey", lw=0.6, ls=":", label="one force in a bin (1/n)")
    if fit is not None and fit.theta is not None:
        small = f[(f > fit.small_range[0]) & (f <= fit.small_range[1])]
        large = f[(f >= fit.large_range[0]) & (f <= fit.large_range[1])]
        axes.plot(
            small,
            fit.expected_counts(small, "small") / n,
            color=colour,
            lw=2.0,
            ls="--",
            label=f"counts ∝ f^θ: θ = {fit.theta:.3f} ± {fit.theta_error:.3f}",
        )
        axes.plot(
            large,
            fit.expected_counts(large, "large") / n,
            color=colour,
            lw=2.0,
            ls=":",
            label=f"counts ∝ exp(−βf): β = {fit.beta:.3f} ± {fit.beta_error:.3f}",
        )
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel(f"f (log bins, {per_decade} a decade)")
    axes.set_ylabel(LOGBIN_COUNTS_LABEL)
    axes.legend(fontsize=7)


def force_logbin_counts_figure(counts: LogBinCountAnalysis) -> Figure:
    """P(f) as counts per logarithmic bin with the exponents a plot of counts gives (the seed's Fig. 8 reading).

    Not the density of :func:`force_figure`: per log bin the counts carry one more power of f
    (:mod:`adpack.analysis.logbin_counts`).
    """
    figure = new_figure(11.0, 4.6)
    normal_axes = figure.add_subplot(1, 2, 1)
    tangential_axes = figure.add_subplot(1, 2, 2)
    _draw_logbin_panel(normal_axes, counts.histograms.get("normal"), counts.normal, "k", "normal")
    normal_axes.set_title("counts per log bin (not density): normal force")
    _draw_logbin_panel(
        tangential_axes, counts.histograms.get("tangential"), counts.tangential, "tab:green", "tangential"
    )
    tangential_axes.set_title("counts per log bin (not density): tangential force")
    return figure
