"""The packing coloured by coordination number: a rendered 3-D view and a side projection."""

from __future__ import annotations

import numpy as np
from matplotlib.collections import EllipseCollection
from matplotlib.figure import Figure

from ..readers.atoms import AtomFrame
from .style import new_figure, z_colours

#: above this many spheres the 3-D view shows a random subset (the side view shows all)
MAX_SPHERES_3D = 20000


def packing_figure(
    frame: AtomFrame, z_per_sphere: np.ndarray, slab: tuple[float, float] | None = None, title: str = ""
) -> Figure:
    """Figure with a 3-D view (left) and an x–z side projection (right), spheres coloured by Z.

    Lengths are drawn in units of the mean sphere radius r_p (the dump's own length unit divided by it).
    The side projection draws every sphere at its true radius, far ones first
    (sorted by y), with the φ slab marked.
    """
    cmap, norm = z_colours(int(z_per_sphere.max()) if z_per_sphere.size else 1)
    figure = new_figure(11.0, 5.2)
    view = figure.add_subplot(1, 2, 1, projection="3d")
    side = figure.add_subplot(1, 2, 2)
    # lengths in units of the mean sphere radius r_p, so that the axes read in sphere sizes whatever the units
    unit = float(np.mean(frame.radii)) if frame.n_atoms else 1.0
    unit = unit if unit > 0 else 1.0
    positions, radii = frame.positions / unit, frame.radii / unit
    shown = np.arange(frame.n_atoms)
    if shown.size > MAX_SPHERES_3D:
        shown = np.sort(np.random.default_rng(0).choice(shown, MAX_SPHERES_3D, replace=False))
    extent = float(np.max(np.ptp(positions, axis=0))) or 1.0
    order = shown[np.argsort(positions[shown, 1] - positions[shown, 0])]  # far spheres first
    view.scatter(
        positions[order, 0],
        positions[order, 1],
        positions[order, 2],
        c=z_per_sphere[order],
        cmap=cmap,
        norm=norm,
        # marker area in points^2: the projected box spans about 200 pt of the axis, a sphere 2r/extent of it
        s=(2.0 * radii[order] / extent * 200.0) ** 2,
        depthshade=True,
        edgecolors="k",
        linewidths=0.1,
    )
    lo, hi = np.asarray(frame.box.lo) / unit, np.asarray(frame.box.hi) / unit
    top = float(np.max(positions[:, 2] + radii))
    view.set_xlim(lo[0], hi[0])
    view.set_ylim(lo[1], hi[1])
    view.set_zlim(float(np.min(positions[:, 2] - radii)), top)
    view.set_box_aspect((hi[0] - lo[0], hi[1] - lo[1], max(top - float(np.min(positions[:, 2] - radii)), 1e-30)))
    view.set_xlabel("x / r_p")
    view.set_ylabel("y / r_p")
    view.set_zlabel("z / r_p")
    view.set_title("3-D view")
    depth = np.argsort(-positions[:, 1])
    circles = EllipseCollection(
        widths=2.0 * radii[depth],
        heights=2.0 * radii[depth],
        angles=0.0,
        units="xy",
        offsets=positions[depth][:, [0, 2]],
        offset_transform=side.transData,
        cmap=cmap,
        norm=norm,
        edgecolors="k",
        linewidths=0.15,
    )
    circles.set_array(z_per_sphere[depth].astype(float))
    side.add_collection(circles)
    side.set_xlim(lo[0] - float(radii.max()), hi[0] + float(radii.max()))
    side.set_ylim(float(np.min(positions[:, 2] - radii)), top)
    side.set_aspect("equal")
    if slab is not None:
        for k, z in enumerate(slab):
            side.axhline(z / unit, color="crimson", lw=0.8, ls="--", label="φ slab 0.3h–0.8h" if k == 0 else None)
        side.legend(fontsize=7, loc="upper right")
    side.set_xlabel("x / r_p")
    side.set_ylabel("z / r_p")
    side.set_title(f"side projection (x–z); r_p = mean radius = {unit:.3g} (the dump's length unit)")
    colourbar = figure.colorbar(circles, ax=side, ticks=range(int(norm.boundaries[-1] + 0.5)))
    colourbar.set_label("geometric Z")
    if title:
        figure.suptitle(title)
    return figure
