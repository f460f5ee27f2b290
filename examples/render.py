"""Render the last frame of an example's dump (columns id type radius x y z) as a PNG.

Each particle is a disc of its radius in a projection of the scene, drawn from the back to the front and
shaded by depth, coloured by type; `--outline` adds the walls of the example (a few line segments).

Usage: python3 examples/render.py DUMP PNG --view xz|yz|xy --length-unit UNIT [--title TEXT] [--outline NAME]

UNIT names the dump's length unit on the axes: "σ" for the examples in LAMMPS `units lj` (pour.flatwall,
pour.drum), "m" for those in `units si` (funnel).
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

COLOURS = {1: np.array([0.80, 0.33, 0.10]), 2: np.array([0.13, 0.40, 0.67]), 3: np.array([0.30, 0.60, 0.30])}


def last_frame(path: Path) -> tuple[int, np.ndarray]:
    lines = path.read_text().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    if not starts:
        raise SystemExit(f"{path}: no ATOMS frame")
    k = starts[-1]
    step = int(lines[max(j for j in range(k) if lines[j].startswith("ITEM: TIMESTEP")) + 1])
    columns = lines[k].split()[2:]
    rows = []
    for line in lines[k + 1:]:
        if line.startswith("ITEM:"):
            break
        rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    index = {name: columns.index(name) for name in ("type", "radius", "x", "y", "z")}
    return step, np.stack([data[:, index[c]] for c in ("type", "radius", "x", "y", "z")], axis=1)


def outline_segments(name: str) -> list[tuple[list[float], list[float]]]:
    """Wall outlines in the projection's coordinates (horizontal, vertical)."""
    if name == "flatwall":
        return [([0, 20], [0, 0])]
    if name.startswith("drum"):
        _, radius, xc, yc = name.split(":")
        r, x0, y0 = float(radius), float(xc), float(yc)
        t = np.linspace(0, 2 * math.pi, 200)
        return [((x0 + r * np.cos(t)).tolist(), (y0 + r * np.sin(t)).tolist())]
    if name.startswith("funnel"):
        # funnel:xc:r_tube:z_tube:z_cone:r_top:z_top:z_floor:x_lo:x_hi
        xc, r_out, z0, z1, r_hi, z2, z_floor, x_lo, x_hi = (float(v) for v in name.split(":")[1:])
        return [([xc - r_hi, xc - r_out, xc - r_out], [z2, z1, z0]),
                ([xc + r_hi, xc + r_out, xc + r_out], [z2, z1, z0]), ([x_lo, x_hi], [z_floor, z_floor])]
    raise SystemExit(f"unknown outline {name}")


def render(dump: Path, png: Path, view: str, title: str, outline: str | None, length_unit: str) -> None:
    step, atoms = last_frame(dump)
    axes = {"x": 2, "y": 3, "z": 4}
    h, v = axes[view[0]], axes[view[1]]
    depth = ({"x", "y", "z"} - set(view)).pop()
    d = atoms[:, axes[depth]]
    order = np.argsort(d if view != "xz" else -d)  # back to front (xz: looking along +y)
    span = max(d.max() - d.min(), 1e-12)
    patches, colours = [], []
    for k in order:
        t, r, *_ = atoms[k]
        shade = 0.55 + 0.45 * (d[k] - d.min()) / span if view != "xz" else 0.55 + 0.45 * (d.max() - d[k]) / span
        patches.append(Circle((atoms[k, h], atoms[k, v]), r))
        colours.append(np.clip(COLOURS.get(int(t), np.array([0.5, 0.5, 0.5])) * shade + 0.05, 0, 1))
    fig, ax = plt.subplots(figsize=(5.0, 4.0), dpi=100)
    ax.add_collection(PatchCollection(patches, facecolors=colours, edgecolors="k", linewidths=0.1))
    if outline:
        for xs, ys in outline_segments(outline):
            ax.plot(xs, ys, color="0.2", linewidth=1.2)
    ax.set_aspect("equal")
    ax.autoscale_view()
    lo_h, hi_h = atoms[:, h].min(), atoms[:, h].max()
    lo_v, hi_v = atoms[:, v].min(), atoms[:, v].max()
    pad = 0.08 * max(hi_h - lo_h, hi_v - lo_v)
    if outline:
        for xs, ys in outline_segments(outline):
            lo_h, hi_h = min(lo_h, min(xs)), max(hi_h, max(xs))
            lo_v, hi_v = min(lo_v, min(ys)), max(hi_v, max(ys))
    ax.set_xlim(lo_h - pad, hi_h + pad)
    ax.set_ylim(lo_v - pad, hi_v + pad)
    ax.set_xlabel(f"{view[0]} [{length_unit}]")
    ax.set_ylabel(f"{view[1]} [{length_unit}]")
    ax.set_title(f"{title} (step {step}, {len(atoms)} particles)", fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump", type=Path)
    parser.add_argument("png", type=Path)
    parser.add_argument("--view", default="xz", choices=["xz", "yz", "xy"])
    parser.add_argument("--title", default="")
    parser.add_argument("--outline", default=None)
    parser.add_argument("--length-unit", required=True, metavar="UNIT",
                        help="the dump's length unit, written on the axes (σ for units lj, m for units si)")
    args = parser.parse_args()
    render(args.dump, args.png, args.view, args.title, args.outline, args.length_unit)
    print(f"{args.png}: {args.png.stat().st_size // 1024} kB")


if __name__ == "__main__":
    main()
