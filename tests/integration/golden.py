"""The golden forces file (tests/golden/golden_forces.txt, format in tests/core/golden.hpp) as Python data,
and the LAMMPS input that runs one of its cases with pair_style jkr/marshall (and fix wall/jkr/marshall)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scene import header

GOLDEN_FILE = Path(__file__).resolve().parents[1] / "golden" / "golden_forces.txt"
BOX = 20e-6  # every case sits well inside [0, 20 um]^3, the wall at z = 0

# every comparison: within 1e-10 of each quantity's largest magnitude in the case (tests/integration/test_golden.py)
TOLERANCE = 1e-10
QUANTITIES = {
    "position": slice(1, 4),
    "velocity": slice(4, 7),
    "angular velocity": slice(7, 10),
    "force": slice(10, 13),
    "torque": slice(13, 16),
}


@dataclass
class GoldenCase:
    name: str
    ntypes: int = 1
    settings: str = ""
    coeffs: list[str] = field(default_factory=list)  # "I J E .. nu .. ..."
    wall: str | None = None  # "zplane Z E .. ..."
    dt: float = 0.0
    steps: int = 0
    atoms: list[list[float]] = field(default_factory=list)  # id type radius mass x(3) v(3) omega(3)
    final: np.ndarray = field(default_factory=lambda: np.zeros((0, 16)))  # id x v omega force torque
    contacts: dict[tuple[int, int], np.ndarray] = field(default_factory=dict)  # F_N |F_S| |M_R| |M_t| a delta state


def read_golden(path: Path = GOLDEN_FILE) -> list[GoldenCase]:
    cases: list[GoldenCase] = []
    case: GoldenCase | None = None
    final: list[list[float]] = []
    for line in path.read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        word, _, rest = line.partition(" ")
        if word == "case":
            case, final = GoldenCase(rest.strip()), []
        elif case is None:
            raise ValueError(f"{path}: '{line}' before any case")
        elif word == "ntypes":
            case.ntypes = int(rest)
        elif word == "settings":
            case.settings = rest.strip()
        elif word == "coeff":
            case.coeffs.append(rest.strip())
        elif word == "wall":
            case.wall = rest.strip()
        elif word == "run":
            parts = rest.split()
            case.dt, case.steps = float(parts[1]), int(parts[3])
        elif word == "atom":
            case.atoms.append([float(v) for v in rest.split()])
        elif word == "final":
            final.append([float(v) for v in rest.split()])
        elif word == "contact":
            parts = rest.split()
            i, j = int(parts[0]), int(parts[1])
            if j != 0:  # wall contacts have no pair/local entry
                case.contacts[(min(i, j), max(i, j))] = np.array([float(v) for v in parts[2:9]])
        elif word == "end":
            case.final = np.array(final)
            cases.append(case)
        else:
            raise ValueError(f"{path}: unknown line '{line}'")
    return cases


def atom_lines(case: GoldenCase, units_box: bool = False, omega_components: bool = False) -> list[str]:
    """create_atoms and set atom lines of a case's atoms; `units_box` appends "units box" to create_atoms,
    `omega_components` states the spin as omegax/omegay/omegaz (LIGGGHTS) instead of omega x y z."""
    suffix = " units box" if units_box else ""
    lines = [f"create_atoms {int(atom[1])} single {atom[4]!r} {atom[5]!r} {atom[6]!r}{suffix}" for atom in case.atoms]
    for atom in case.atoms:
        k = int(atom[0])
        if omega_components:
            omega = f"omegax {atom[10]!r} omegay {atom[11]!r} omegaz {atom[12]!r}"
        else:
            omega = f"omega {atom[10]!r} {atom[11]!r} {atom[12]!r}"
        lines.append(
            f"set atom {k} diameter {2 * atom[2]!r} mass {atom[3]!r} vx {atom[7]!r} vy {atom[8]!r} "
            f"vz {atom[9]!r} {omega}"
        )
    return lines


def case_setup(case: GoldenCase, newton: str = "on") -> list[str]:
    """Box, atoms, pair style and wall of a case, before any run."""
    lines = [header((0.0, BOX, 0.0, BOX, 0.0, BOX), ntypes=case.ntypes, newton=newton).rstrip()]
    lines += atom_lines(case)
    lines.append(f"pair_style jkr/marshall {case.settings}")
    lines += [f"pair_coeff {coeff}" for coeff in case.coeffs]
    return lines


def run_lines(case: GoldenCase, steps: int, restart_file: str | None = None) -> list[str]:
    """The wall (defined again after a restart), integration, the run, and the final state and contacts."""
    lines = []
    if case.wall:
        words = case.wall.split()
        lines.append(f"fix wall all wall/jkr/marshall zplane {words[1]} NULL {' '.join(words[2:])} {case.settings}")
    lines += [
        f"neighbor {0.1 * BOX / 20!r} bin",  # 0.1 um: a fraction of the radius (the SI default is 1 mm)
        "neigh_modify every 1 delay 0 check yes",
        f"timestep {case.dt!r}",
        "fix integrate all nve/sphere",
        f"run {steps}",
    ]
    if restart_file:
        lines.append(f"write_restart {restart_file}")
        return lines
    lines += [
        "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz "
        "modify format float %.17g",
        # compute pair/local calls single(): the contacts of the final state without advancing them
        "compute outputs all pair/local p1 p2 p3 p4 p5 p6 p7",
        "compute ids all property/local patom1 patom2",
        "dump contacts all local 1 contacts.dump c_ids[1] c_ids[2] c_outputs[1] c_outputs[2] c_outputs[3] "
        "c_outputs[4] c_outputs[5] c_outputs[6] c_outputs[7]",
        "dump_modify contacts format float %.17g",
        "run 0",
    ]
    return lines


def script(case: GoldenCase, newton: str = "on") -> str:
    return "\n".join(case_setup(case, newton) + run_lines(case, case.steps)) + "\n"


def first_half_script(case: GoldenCase, restart_file: str) -> str:
    return "\n".join(case_setup(case) + run_lines(case, case.steps // 2, restart_file)) + "\n"


def continuation_script(case: GoldenCase, restart_file: str) -> str:
    lines = ["plugin load ${plugin}", f"read_restart {restart_file}", "comm_modify vel yes"]
    return "\n".join(lines + run_lines(case, case.steps - case.steps // 2)) + "\n"


def read_final(workdir: Path) -> np.ndarray:
    lines = (workdir / "final.dump").read_text().splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    rows = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
    return rows[np.argsort(rows[:, 0])]


def read_contacts(workdir: Path) -> dict[tuple[int, int], np.ndarray]:
    """Contacts alive in the last frame of contacts.dump (state != 0), keyed by sorted atom ids; a pair seen
    twice (newton off across ranks) once."""
    lines = (workdir / "contacts.dump").read_text().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")]
    contacts: dict[tuple[int, int], np.ndarray] = {}
    for line in lines[starts[-1] + 1 :]:
        values = [float(v) for v in line.split()]
        if not values or values[8] == 0:
            continue
        i, j = int(values[0]), int(values[1])
        contacts[(min(i, j), max(i, j))] = np.array(values[2:9])
    return contacts


def assert_final_matches(case: GoldenCase, final: np.ndarray) -> float:
    """The final state (rows id x v omega force torque) against the recorded one, each quantity within
    TOLERANCE of its scale; returns the largest deviation."""
    assert final.shape == case.final.shape
    assert np.array_equal(final[:, 0], case.final[:, 0])
    worst = 0.0
    for name, columns in QUANTITIES.items():
        scale = max(np.abs(case.final[:, columns]).max(), 1e-300)
        deviation = np.abs(final[:, columns] - case.final[:, columns]).max() / scale
        worst = max(worst, deviation)
        assert deviation <= TOLERANCE, f"{case.name}: {name} off by {deviation:.3g} of its scale"
    return worst
