"""The typical scene of the integration tests and its reference scales, computed here from physics.md
(independently of plugin/core): r = 1 um, rho = 2500 kg/m^3, E = 1 GPa, nu = 0.3, w = 0.03 J/m^2 (§9.3).

Also small helpers to write LAMMPS input headers and to read `fix print` / `dump` output.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

RADIUS = 1e-6
DENSITY = 2500.0
YOUNG = 1e9
POISSON = 0.3
WORK_OF_ADHESION = 0.03
MU = 0.3
THETA = 0.01

CBRT6 = 6.0 ** (1.0 / 3.0)


def sphere_mass(radius: float = RADIUS, density: float = DENSITY) -> float:
    return 4.0 / 3.0 * math.pi * radius**3 * density


def effective_modulus(E: float = YOUNG, nu: float = POISSON) -> float:
    """(1.4) for two bodies of one material."""
    return E / (2.0 * (1.0 - nu * nu))


def effective_shear_modulus(E: float = YOUNG, nu: float = POISSON) -> float:
    """(1.5) for two bodies of one material."""
    G = E / (2.0 * (1.0 + nu))
    return G / (2.0 * (2.0 - nu))


@dataclass(frozen=True)
class JkrScales:
    """(2.3) and §9: F_C, a0, delta_C, v*, t* of a pair with effective radius R and mass m*."""

    R: float
    m_eff: float
    E_eff: float
    w: float

    @property
    def F_C(self) -> float:
        return 1.5 * math.pi * self.w * self.R

    @property
    def a0(self) -> float:
        return (4.5 * math.pi * self.w * self.R**2 / self.E_eff) ** (1.0 / 3.0)

    @property
    def delta_C(self) -> float:
        return self.a0**2 / (2.0 * CBRT6 * self.R)

    @property
    def v_star(self) -> float:
        return math.sqrt(self.F_C * self.delta_C / self.m_eff)

    @property
    def t_star(self) -> float:
        return math.sqrt(self.m_eff * self.delta_C / self.F_C)


def equal_spheres(
    radius: float = RADIUS, density: float = DENSITY, w: float = WORK_OF_ADHESION, E: float = YOUNG, nu: float = POISSON
) -> JkrScales:
    m = sphere_mass(radius, density)
    return JkrScales(R=radius / 2.0, m_eff=m / 2.0, E_eff=effective_modulus(E, nu), w=w)


def contact_radius_ratio(ov: float) -> float:
    """x = a/a0 for ov = delta/delta_C: the root of (2.2) on the physical branch x >= 6^{-2/3}, by bisection."""

    def overlap_ratio(x: float) -> float:
        return CBRT6 * (2.0 * x * x - 4.0 / 3.0 * math.sqrt(x))

    lo, hi = 6.0 ** (-2.0 / 3.0), 1.0
    while overlap_ratio(hi) < ov:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if overlap_ratio(mid) < ov:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


EQUILIBRIUM_OVERLAP_RATIO = 2.0 / 3.0 * CBRT6  # delta/delta_C at F_ne = 0, x = 1 (§2 table)
PULLOFF_OVERLAP_RATIO = -(3.0 ** (-2.0 / 3.0))  # D1 pulloff rule, F = -F_C


def material_words(E=YOUNG, nu=POISSON, w=WORK_OF_ADHESION, e=1.0, mu=MU, theta=THETA) -> str:
    return f"E {E!r} nu {nu!r} w {w!r} e {e!r} mu {mu!r} theta {theta!r}"


def header(
    box: tuple[float, float, float, float, float, float],
    ntypes: int = 1,
    boundary: str = "f f f",
    newton: str = "on",
    extra_atom_modify: str = "",
) -> str:
    """Common start of every input: SI units, spheres, ghost velocities, the plugin."""
    xlo, xhi, ylo, yhi, zlo, zhi = box
    return f"""units si
atom_style sphere
atom_modify map array {extra_atom_modify}
boundary {boundary}
comm_modify vel yes
newton {newton}
region box block {xlo!r} {xhi!r} {ylo!r} {yhi!r} {zlo!r} {zhi!r}
create_box {ntypes} box
plugin load ${{plugin}}
"""


def read_table(path: Path) -> np.ndarray:
    """Numbers of a `fix print` file (comment lines skipped), one row per line."""
    rows = [
        list(map(float, line.split()))
        for line in path.read_text().splitlines()
        if line.strip() and not line.startswith("#")
    ]
    return np.array(rows)


def run_table(lammps, lines: list[str], workdir: Path, table_name: str) -> np.ndarray:
    """Runs the script of `lines` in `workdir` and reads the `fix print` file `table_name` it writes."""
    lammps.run("\n".join(lines) + "\n", workdir)
    return read_table(workdir / table_name)


def read_last_dump(path: Path) -> np.ndarray:
    """The last frame of a `dump custom` file, rows sorted by the first column (id)."""
    lines = path.read_text().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    if not starts:
        raise ValueError(f"{path} has no ATOMS frame")
    start = starts[-1]
    body = []
    for line in lines[start + 1 :]:
        if line.startswith("ITEM:"):
            break
        body.append(list(map(float, line.split())))
    data = np.array(body)
    return data[np.argsort(data[:, 0])]


def read_dump_frames(path: Path) -> np.ndarray:
    """All frames of a `dump custom` file with a fixed atom count: array (frames, atoms, columns), by id."""
    lines = path.read_text().splitlines()
    frames = []
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[k + 1])
        if lines[k].startswith("ITEM: ATOMS"):
            body = np.array([list(map(float, line.split())) for line in lines[k + 1 : k + 1 + n]])
            frames.append(body[np.argsort(body[:, 0])])
            k += n
        k += 1
    return np.array(frames)


def read_dump_local_frames(path: Path) -> list[tuple[int, np.ndarray]]:
    """All frames of a `dump local` file as (timestep, rows)."""
    lines = path.read_text().splitlines()
    frames = []
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
        if lines[k].startswith("ITEM: NUMBER OF ENTRIES"):
            n = int(lines[k + 1])
        if lines[k].startswith("ITEM: ENTRIES"):
            rows = np.array([list(map(float, line.split())) for line in lines[k + 1 : k + 1 + n]])
            frames.append((step, rows.reshape(n, -1) if n else np.zeros((0, 0))))
            k += n
        k += 1
    return frames


def held_pairs_script(
    gap: float, pair_lines: str, dt: float, steps: int, every: int, drag_speed: float = 0.01, spin: float = 1e5
) -> str:
    """Three pairs held at centre distance `gap` with prescribed, constant kinematics (no integrator, so the
    geometry stays fixed while the springs load): sphere 2 is dragged along x at `drag_speed`, sphere 4
    rolled (Omega along y) and sphere 6 twisted (Omega along the normal z) at `spin`, each on its partner.
    `pair_lines` holds the pair_style and pair_coeff lines; pair/local (ids, p1..p8) is dumped every `every`
    steps to contacts.dump."""
    return (
        header((-4 * RADIUS, 28 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 6 * RADIUS))
        + f"""
create_atoms 1 single 0 0 0
create_atoms 1 single 0 0 {gap!r}
create_atoms 1 single {10 * RADIUS!r} 0 0
create_atoms 1 single {10 * RADIUS!r} 0 {gap!r}
create_atoms 1 single {20 * RADIUS!r} 0 0
create_atoms 1 single {20 * RADIUS!r} 0 {gap!r}
set type 1 diameter {2 * RADIUS!r}
set type 1 density 2500
set atom 2 vx {drag_speed!r}
set atom 4 omega 0 {spin!r} 0
set atom 6 omega 0 0 {spin!r}
{pair_lines}
neighbor {0.2 * RADIUS!r} bin
timestep {dt!r}
compute pl all pair/local p1 p2 p3 p4 p5 p6 p7 p8
compute ids all property/local patom1 patom2
dump contacts all local {every} contacts.dump c_ids[1] c_ids[2] c_pl[*]
dump_modify contacts format float %.17g
run {steps}
"""
    )
