"""Hard case 7 (issue 6): the time step.

- At init the pair style reports the characteristic times of the scene (physics.md 12.5: Hertz contact time
  (9.5) at its impact_speed, JKR period T0 = 6.313 t* (9.6), Rayleigh time); the numbers must equal those
  computed here from physics.md. With the deck's rule (inputs/model.lmp, dt_factor 0.02) there is no
  warning; beyond the advised time step min(t_c/50, T0/50, T_R/5) (12.5) it warns and gives the advice.
- Divergence: a dense adhesive packing (periodic 4 x 4 x 4 simple cubic, overlap 2e-9 m, random velocities)
  at 31x and 1560x the advised time step stops within a few steps with an error that names two atoms and
  the overlap that exceeds the smaller radius; at 7.8x it still runs (no false alarm); the trajectory dump
  (every step) never holds a NaN. Coincident spheres stop at step 0 the same way. An atom whose position
  became infinite upstream (fix addforce with an infinite force) stops the run with the atom and the quantity
  ("non-finite position") before any dump is written with it.
"""

import re
from dataclasses import asdict

import numpy as np
import pytest
from hard_decks import read_json, run_deck
from hard_oracle import time_scales
from scene import DENSITY, POISSON, RADIUS, WORK_OF_ADHESION, YOUNG, equal_spheres, header, material_words

ROUNDING = 1e-3  # the warning's allowance for the decks' own arithmetic


def reported_times(log: str) -> dict[str, float]:
    times = {}
    for key, pattern in (
        ("hertz", r"Hertz contact time at impact speed \S+ m/s \(types 1 1\): (\S+) s"),
        ("jkr", r"JKR oscillation period 6.313 t\* \(types 1 1\):\s+(\S+) s"),
        ("rayleigh", r"Rayleigh time \(type 1\):\s+(\S+) s"),
    ):
        match = re.search(pattern, log)
        assert match, f"no '{key}' line in the pair style's report"
        times[key] = float(match.group(1))
    return times


@pytest.mark.parametrize("dt_factor,warns", [(0.02, False), (0.05, True)])
def test_timestep_advice_and_warning(lammps, tmp_path, dt_factor, warns):
    speed = 0.5
    result = run_deck(lammps, "collision.lmp", tmp_path, {"V": speed, "dt_factor": dt_factor})
    params = read_json(tmp_path / "params.json")
    scales = equal_spheres()
    oracle = time_scales(scales.m_eff, scales.R, YOUNG, POISSON, WORK_OF_ADHESION, speed, RADIUS, DENSITY)
    expected = asdict(oracle)
    times = reported_times(result.output)
    print(
        f"dt_factor {dt_factor}: dt = {params['dt']:.4g} s; reported {times}; expected "
        f"{ {k: float(f'{v:.6g}') for k, v in expected.items()} }"
    )
    for key in expected:
        assert times[key] == pytest.approx(expected[key], rel=1e-4)
    warning = re.search(
        r"WARNING: jkr/marshall: timestep (\S+) s exceeds the advised min\(t_c/50, T0/50, T_R/5\) "
        r"\(physics.md 12.5\); use timestep <= (\S+)",
        result.output,
    )
    assert (warning is not None) == warns
    assert (params["dt"] > oracle.advised_timestep() * (1 + ROUNDING)) == warns
    # the deck's rule at dt_factor 0.02 is the advice itself
    assert params["dt"] == pytest.approx(oracle.advised_timestep() * dt_factor / 0.02, rel=1e-4, abs=0)
    if warns:
        assert float(warning.group(1)) == pytest.approx(params["dt"], rel=1e-5, abs=0)
        assert float(warning.group(2)) == pytest.approx(oracle.advised_timestep(), rel=1e-4, abs=0)


def two_spheres(x2: float) -> str:
    """Two spheres of the test material at x = 0 and x = x2, with the pair style and a neighbour skin."""
    return header((-1e-5, 1e-5, -1e-5, 1e-5, -1e-5, 1e-5)) + (
        f"create_atoms 1 single 0 0 0\ncreate_atoms 1 single {x2!r} 0 0\n"
        f"set type 1 diameter {2 * RADIUS!r} density {DENSITY!r}\npair_style jkr/marshall\n"
        f"pair_coeff * * {material_words(e=0.7)}\nneighbor {0.2 * RADIUS!r} bin\n"
    )


def test_advice_and_warning_come_once_per_change_not_per_run(lammps, tmp_path):
    # a deck of many `run` commands (the deposition deck makes hundreds) re-inits the pair style at each; the
    # report and its warning repeat only when the timestep or the advice changes
    advised = time_scales(
        equal_spheres().m_eff, equal_spheres().R, YOUNG, POISSON, WORK_OF_ADHESION, 1.0, RADIUS, DENSITY
    ).advised_timestep()
    script = (
        two_spheres(3e-6)
        + f"""fix integrate all nve/sphere
timestep {2.5 * advised!r}
run 5
run 5
run 5
timestep {3.0 * advised!r}
run 5
run 5
timestep {0.5 * advised!r}
run 5
"""
    )
    output = lammps.run(script, tmp_path).output
    warned = [float(v) for v in re.findall(r"WARNING: jkr/marshall: timestep (\S+) s exceeds the advised", output)]
    reports = re.findall(r"timestep (\S+) s = (\S+) of the advised", output)
    print(f"warnings at dt = {warned}; reports {reports}")
    assert warned == pytest.approx([2.5 * advised, 3.0 * advised], rel=1e-5, abs=0)
    # one report per timestep: 2.5x and 3x (with their warnings) and 0.5x (none)
    assert [float(ratio) for _, ratio in reports] == pytest.approx([2.5, 3.0, 0.5], rel=1e-3)


LATTICE = 4  # cells per side of the packing that is made to diverge
DT_UNIT = 8.65398e-10  # s: T_R/10 of r = 1 um, the unit of the time steps tried below
# the pair style's advice for this packing (impact_speed 1 m/s): t_c(1 m/s)/50 (physics.md (9.5), 12.5)
ADVISED = time_scales(
    equal_spheres().m_eff, equal_spheres().R, YOUNG, POISSON, WORK_OF_ADHESION, 1.0, RADIUS, DENSITY
).advised_timestep()
OVERLAP_ERROR = re.compile(
    r"ERROR.*jkr/marshall: atoms (\d+) and (\d+) overlap by (\S+) m, more than the smaller "
    r"radius (\S+) m, at step (\d+)"
)


def packing_script(dt: float) -> str:
    spacing = 2 * RADIUS - 2e-9
    side = LATTICE * spacing
    rng = np.random.default_rng(7)
    lines = [header((0.0, side, 0.0, side, 0.0, side), boundary="p p p")]
    grid = [(i, j, k) for i in range(LATTICE) for j in range(LATTICE) for k in range(LATTICE)]
    for n, cell in enumerate(grid, start=1):
        p = ((np.array(cell) + 0.5) * spacing).tolist()
        v = rng.normal(0.0, 0.01, 3).tolist()
        lines.append(f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r}")
        lines.append(f"set atom {n} diameter {2 * RADIUS!r} density {DENSITY!r} vx {v[0]!r} vy {v[1]!r} vz {v[2]!r}")
    lines += [
        "pair_style jkr/marshall",
        f"pair_coeff * * {material_words(e=0.7)}",
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "dump positions all custom 1 positions.dump id x y z vx vy vz",
        "thermo 10",
        "run 300",
    ]
    return "\n".join(lines) + "\n"


def dumped_values(path) -> np.ndarray:
    rows = [line.split() for line in path.read_text().splitlines() if line[:1].isdigit() and len(line.split()) == 7]
    return np.array([[float(v) for v in row] for row in rows])


@pytest.mark.parametrize("factor,diverges", [(5.8, False), (23.0, True), (1160.0, True)])
def test_divergence_stops_with_the_atoms_named(lammps, tmp_path, factor, diverges):
    dt = factor * DT_UNIT
    result = lammps.run(packing_script(dt), tmp_path, check=False)
    values = dumped_values(tmp_path / "positions.dump")
    assert values.size and np.isfinite(values).all(), "NaN or inf written to the dump"
    match = OVERLAP_ERROR.search(result.output)
    print(f"dt = {dt / ADVISED:.3g} x advised: exit {result.returncode}; " + (match.group(0) if match else "no error"))
    if not diverges:
        assert result.returncode == 0 and match is None
        return
    assert result.returncode != 0 and match, result.output[-1500:]
    i, j = int(match.group(1)), int(match.group(2))
    assert 1 <= i <= LATTICE**3 and 1 <= j <= LATTICE**3 and i != j
    assert float(match.group(3)) > float(match.group(4)) == pytest.approx(RADIUS)
    assert int(match.group(5)) <= 10, "the divergence should be caught within a few steps"
    advice = re.search(r"advised timestep <= (\S+) s", result.output)
    assert advice and float(advice.group(1)) == pytest.approx(ADVISED, rel=1e-4, abs=0)
    # the error names the cause: here the timestep, tens to thousands of times the advice
    assert re.search(r"cause: the timestep \S+ s is \S+ times the advised", result.output), result.output[-1500:]


def test_coincident_spheres_stop_at_step_zero(lammps, tmp_path):
    script = (
        header((-1e-5, 1e-5, -1e-5, 1e-5, -1e-5, 1e-5))
        + f"""create_atoms 1 single 0 0 0
create_atoms 1 single 3e-6 0 0
create_atoms 1 single 0 0 0
set type 1 diameter {2 * RADIUS!r} density {DENSITY!r}
pair_style jkr/marshall
pair_coeff * * {material_words(e=0.7)}
neighbor {0.2 * RADIUS!r} bin
timestep 1e-10
fix integrate all nve/sphere
run 10
"""
    )
    result = lammps.run(script, tmp_path, check=False)
    match = OVERLAP_ERROR.search(result.output)
    assert result.returncode != 0 and match, result.output[-1500:]
    assert {int(match.group(1)), int(match.group(2))} == {1, 3}
    assert float(match.group(3)) == pytest.approx(2 * RADIUS) and int(match.group(5)) == 0
    assert "the spheres were placed overlapping, or another command moved them" in result.output


def test_infinite_position_upstream_is_named(lammps, tmp_path):
    script = (
        two_spheres(1.999e-6)
        + """neigh_modify every 1000 delay 0 check no
timestep 1e-10
variable infinite equal 1e308*10
group first id 1
fix kick first addforce v_infinite 0 0
fix integrate all nve/sphere
dump positions all custom 1 positions.dump id x y z vx vy vz
run 3
"""
    )
    result = lammps.run(script, tmp_path, check=False)
    match = re.search(r"ERROR.*jkr/marshall: atom (\d+) has a non-finite (position|velocity) \((\S+), ", result.output)
    assert result.returncode != 0 and match, result.output[-1500:]
    assert int(match.group(1)) == 1 and match.group(3) == "inf"
    values = dumped_values(tmp_path / "positions.dump")
    assert np.isfinite(values).all(), "a non-finite value reached the dump"
