"""Several independent two-sphere collisions in one LAMMPS run, each pair with its own atom type (so its own
material line), traced every `every` steps: per pair the centre distance, translational and rotational
kinetic energy. Pairs sit far apart along y, so they never interact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scene import DENSITY, RADIUS, header, material_words, read_table

PAIR_SPACING = 20 * RADIUS  # between pairs (far beyond any cutoff)


@dataclass
class PairSpec:
    """One collision: equal spheres of `radius`, relative approach speed `speed` along x, impact parameter
    b (offset b (r_i + r_j) along z), initial spins of both spheres, material of its own type."""

    speed: float
    w: float
    e: float
    radius: float = RADIUS
    impact_parameter: float = 0.0
    omega_i: tuple[float, float, float] = (0.0, 0.0, 0.0)
    omega_j: tuple[float, float, float] = (0.0, 0.0, 0.0)
    gap: float = 1e-11  # m, initial surface gap along the line of centres

    @property
    def mass(self) -> float:
        return 4.0 / 3.0 * math.pi * self.radius**3 * DENSITY


def pairs_script(
    pairs: list[PairSpec],
    dt: float,
    steps: int,
    every: int,
    pair_style: str = "pair_style jkr/marshall",
    E: float = 1e9,
    nu: float = 0.3,
    mu: float = 0.3,
    theta: float = 0.01,
) -> str:
    """Input text; trace.txt gets `time, then per pair: distance, ke (translational), erotate`."""
    top = len(pairs) * PAIR_SPACING
    lines = [
        header(
            (-PAIR_SPACING / 2, PAIR_SPACING / 2, -PAIR_SPACING / 2, top, -PAIR_SPACING / 2, PAIR_SPACING / 2),
            ntypes=len(pairs),
        )
    ]
    for k, p in enumerate(pairs):
        t = k + 1
        y = k * PAIR_SPACING
        rsum = 2 * p.radius
        centre_gap = rsum + p.gap
        dz = p.impact_parameter * rsum
        dx = math.sqrt(centre_gap**2 - dz**2)
        i, j = 2 * k + 1, 2 * k + 2
        lines += [
            f"create_atoms {t} single {-dx / 2!r} {y!r} {-dz / 2!r}",
            f"create_atoms {t} single {dx / 2!r} {y!r} {dz / 2!r}",
            f"set atom {i}*{j} diameter {2 * p.radius!r} density {DENSITY!r}",
            f"set atom {i} vx {p.speed / 2!r} omega {p.omega_i[0]!r} {p.omega_i[1]!r} {p.omega_i[2]!r}",
            f"set atom {j} vx {-p.speed / 2!r} omega {p.omega_j[0]!r} {p.omega_j[1]!r} {p.omega_j[2]!r}",
            f"group pair{t} id {i} {j}",
        ]
    lines.append(pair_style)
    for k, p in enumerate(pairs):
        lines.append(f"pair_coeff {k + 1} {k + 1} {material_words(E=E, nu=nu, w=p.w, e=p.e, mu=mu, theta=theta)}")
    columns = ["$(time:%.17g)"]
    for k in range(len(pairs)):
        t = k + 1
        i, j = 2 * k + 1, 2 * k + 2
        lines += [
            f"variable dist{t} equal sqrt((x[{j}]-x[{i}])^2+(y[{j}]-y[{i}])^2+(z[{j}]-z[{i}])^2)",
            f"compute ke{t} pair{t} ke",
            f"compute rot{t} pair{t} erotate/sphere",
        ]
        columns += [f"$(v_dist{t}:%.17g)", f"$(c_ke{t}:%.17g)", f"$(c_rot{t}:%.17g)"]
    lines += [
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        f'fix trace all print {every} "{" ".join(columns)}" file trace.txt screen no',
        "thermo 0",
        f"run {steps}",
        "write_dump all custom final.dump id type x y z vx vy vz omegax omegay omegaz "
        "modify format float %.17g sort id",
    ]
    return "\n".join(lines) + "\n"


@dataclass
class PairTrace:
    time: np.ndarray
    distance: np.ndarray
    ke: np.ndarray  # translational kinetic energy of the pair
    erot: np.ndarray  # rotational kinetic energy

    def overlap(self, radius: float) -> np.ndarray:
        return 2 * radius - self.distance


def read_pair_traces(workdir: Path, count: int) -> list[PairTrace]:
    table = read_table(workdir / "trace.txt")
    return [PairTrace(table[:, 0], table[:, 1 + 3 * k], table[:, 2 + 3 * k], table[:, 3 + 3 * k]) for k in range(count)]


def crossings(signal: np.ndarray) -> np.ndarray:
    """Indices where `signal` goes from below zero to >= 0 (same phase once per oscillation period)."""
    return np.nonzero((signal[:-1] < 0) & (signal[1:] >= 0))[0] + 1
