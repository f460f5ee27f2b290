"""Cross-engine agreement (issue 11 item 5): the same oblique two-sphere collision with every effect (JKR,
damping, sliding, rolling, twisting), spins and a wall contact, run in LAMMPS (pair_style jkr/marshall +
fix wall/jkr/marshall, build/lmp with build/adpackplugin.so) and in LIGGGHTS (pair_style gran model
jkr/marshall + fix wall/gran), must give the same trajectory to 1e-9 of each quantity's scale.

Both hosts call the same core function per contact and integrate with the same velocity Verlet
(fix nve/sphere): what may differ is the order in which they sum contacts and the walls' normal, i.e.
rounding. The collision runs through impact, necking and the break of the pair contact while sphere 1
is driven into the adhesive wall; 1e-9 is far below any change of the law (the damping rule moves forces by
10-30 %) and far above rounding over the 20 000 steps (measured: 2e-15 at most, in the torques).
"""

from __future__ import annotations

import os
import subprocess

import golden
import numpy as np
from conftest import BUILD
from decks import header as liggghts_header
from decks import materials, model
from scene import MU, POISSON, RADIUS, THETA, WORK_OF_ADHESION, YOUNG, read_dump_frames
from scene import header as lammps_header

E_REST = 0.7
DT = 1e-11
STEPS = 20000
EVERY = 500
MASS = 4.0 / 3.0 * np.pi * RADIUS**3 * 2500.0
# sphere 1 in contact with the wall, sphere 2 arriving obliquely with spin and driving it into the wall
_Z1 = RADIUS * (1 - 1e-3)
_DIRECTION = np.array([1.2, 0.5, 1.6]) / np.linalg.norm([1.2, 0.5, 1.6])
_X2 = np.array([0.0, 0.0, _Z1]) + (2 * RADIUS + 5e-9) * _DIRECTION  # 5 nm surface gap
ATOMS = [
    (1, (0.0, 0.0, _Z1), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
    (2, tuple(float(v) for v in _X2), (-0.6, -0.3, -0.9), (1e5, -2e5, 3e5)),
]
COLUMNS = "id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz"
BOX = (-6 * RADIUS, 6 * RADIUS, -6 * RADIUS, 6 * RADIUS, 0.0, 8 * RADIUS)


def atom_lines(omega_words) -> list[str]:
    lines = [f"create_atoms 1 single {x!r} {y!r} {z!r} units box" for _, (x, y, z), _, _ in ATOMS]
    for k, _, (vx, vy, vz), w in ATOMS:
        lines.append(
            f"set atom {k} diameter {2 * RADIUS!r} mass {MASS!r} vx {vx!r} vy {vy!r} vz {vz!r} " + omega_words(w)
        )
    return lines


def tail_lines(dump_format: str) -> list[str]:
    return [
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify every 1 delay 0 check yes",
        f"timestep {DT!r}",
        "fix integrate all nve/sphere",
        f"dump traj all custom {EVERY} traj.dump {COLUMNS}",
        f"dump_modify traj {dump_format} sort id",
        f"run {STEPS}",
    ]


def lammps_script(settings: str = "") -> str:
    words = f"E {YOUNG!r} nu {POISSON!r} w {WORK_OF_ADHESION!r} e {E_REST!r} mu {MU!r} theta {THETA!r}"
    lines = [lammps_header(BOX, newton="off").rstrip()] + atom_lines(lambda w: f"omega {w[0]!r} {w[1]!r} {w[2]!r}")
    lines += [
        f"pair_style jkr/marshall {settings}".rstrip(),
        f"pair_coeff * * {words}",
        f"fix wall all wall/jkr/marshall zplane 0 NULL {words} {settings}".rstrip(),
    ]
    return "\n".join(lines + tail_lines("format float %.17g")) + "\n"


def liggghts_script(settings: str = "") -> str:
    lines = [
        liggghts_header(BOX).rstrip(),
        materials(1, e=E_REST).rstrip(),
        f"pair_style gran {model(settings=settings)}",
        "pair_coeff * *",
    ]
    lines += atom_lines(lambda w: f"omegax {w[0]!r} omegay {w[1]!r} omegaz {w[2]!r}")
    lines.append(f"fix wall all wall/gran {model()} primitive type 1 zplane 0.0 {settings}".rstrip())
    return "\n".join(lines + tail_lines('format "%d' + " %.17g" * 15 + '"')) + "\n"


def run_lammps(workdir, text: str | None = None):
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.lmp").write_text(lammps_script() if text is None else text)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run(
        [str((BUILD / "lmp").resolve()), "-in", "in.lmp", "-var", "plugin", str((BUILD / "adpackplugin.so").resolve())],
        cwd=workdir,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]


def worst_deviations(a: np.ndarray, b: np.ndarray, names) -> dict[str, float]:
    """Largest |a - b| over two trajectories (frames, atoms, id + golden.QUANTITIES columns) per quantity,
    over the largest |a| of that quantity."""
    worst = {}
    for name in names:
        cols = golden.QUANTITIES[name]
        scale = np.abs(a[:, :, cols]).max()
        worst[name] = np.abs(a[:, :, cols] - b[:, :, cols]).max() / scale
    return worst


def test_lammps_and_liggghts_give_the_same_trajectory(liggghts, tmp_path):
    assert (BUILD / "lmp").exists() and (BUILD / "adpackplugin.so").exists(), "run scripts/setup.sh (LAMMPS)"
    run_lammps(tmp_path / "lammps")
    liggghts.run(liggghts_script(), tmp_path / "liggghts")
    a = read_dump_frames(tmp_path / "lammps" / "traj.dump")
    b = read_dump_frames(tmp_path / "liggghts" / "traj.dump")
    assert a.shape == b.shape == (STEPS // EVERY + 1, 2, 16)
    # the scene does what it claims: the pair touches and separates again, sphere 1 stays on the wall
    gap = np.linalg.norm(a[:, 1, 1:4] - a[:, 0, 1:4], axis=1) - 2 * RADIUS
    assert gap.min() < 0 and gap[-1] > 0, "the pair must collide and separate"
    assert a[:, 0, 3].min() < RADIUS, "sphere 1 must be pressed into the wall"
    assert np.abs(a[:, :, 13:16]).max() > 0, "torques (sliding, rolling, twisting) must act"
    worst = worst_deviations(a, b, ("position", "velocity", "angular velocity", "force", "torque"))
    print(
        "LAMMPS vs LIGGGHTS, largest deviation over the trajectory / scale: "
        + ", ".join(f"{k} {v:.2e}" for k, v in worst.items())
    )
    assert max(worst.values()) < 1e-9


def test_rolling_damping_is_the_same_in_both_engines(liggghts, tmp_path):
    """rolling_damping (physics.md (6.8)) is a core keyword both hosts pass on: the collision above with
    zeta_R = 1 agrees across the engines as closely, and differs from the undamped one (so a keyword one
    engine dropped would show)."""
    run_lammps(tmp_path / "lammps", lammps_script("rolling_damping 1"))
    run_lammps(tmp_path / "undamped")
    liggghts.run(liggghts_script("rolling_damping 1"), tmp_path / "liggghts")
    a = read_dump_frames(tmp_path / "lammps" / "traj.dump")
    b = read_dump_frames(tmp_path / "liggghts" / "traj.dump")
    plain = read_dump_frames(tmp_path / "undamped" / "traj.dump")
    worst = worst_deviations(a, b, ("position", "velocity", "angular velocity", "force", "torque"))
    effect = worst_deviations(a, plain, ("angular velocity", "torque"))
    print(
        "rolling_damping 1, LAMMPS vs LIGGGHTS: "
        + ", ".join(f"{k} {v:.2e}" for k, v in worst.items())
        + "; against undamped: "
        + ", ".join(f"{k} {v:.2e}" for k, v in effect.items())
    )
    assert max(worst.values()) < 1e-9
    assert min(effect.values()) > 1e-4


# --- many contacts: 150 spheres fall onto the adhesive wall under gravity and pile up (periodic in x, y) ---

FALL_N, FALL_STEPS, FALL_EVERY = 150, 100000, 5000
FALL_DT = 4.675468147e-09  # the deposition deck's step at stiffness_scale 0.01
FALL_BOX = (0.0, 20 * RADIUS, 0.0, 20 * RADIUS, 0.0, 84 * RADIUS)


def fall_atoms() -> list[list[float]]:
    rng = np.random.default_rng(7)
    side = FALL_BOX[1]
    points: list[np.ndarray] = []
    while len(points) < FALL_N:
        p = np.array([rng.uniform(0, side), rng.uniform(0, side), rng.uniform(1.05 * RADIUS, 60 * RADIUS)])
        gaps = [q - p for q in points]
        for g in gaps:
            g[:2] -= side * np.round(g[:2] / side)
        if all(np.linalg.norm(g) >= 2.1 * RADIUS for g in gaps):
            points.append(p)
    return [[float(v) for v in p] for p in points]


def fall_lines(omega_words: str) -> list[str]:
    atoms = fall_atoms()
    lines = [f"create_atoms 1 single {x!r} {y!r} {z!r} units box" for x, y, z in atoms]
    lines += [
        f"set atom {k + 1} diameter {2 * RADIUS!r} mass {MASS!r} vx 0 vy 0 vz -0.5 {omega_words}"
        for k in range(len(atoms))
    ]
    return lines


def fall_tail(dump_format: str) -> list[str]:
    return [
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify every 1 delay 0 check yes",
        f"timestep {FALL_DT!r}",
        "fix gravity all gravity 31.40625 vector 0 0 -1",
        "fix integrate all nve/sphere",
        f"dump traj all custom {FALL_EVERY} traj.dump {COLUMNS}",
        f"dump_modify traj {dump_format} sort id",
        f"run {FALL_STEPS}",
    ]


def test_many_spheres_landing_agree_in_both_engines(liggghts, tmp_path):
    """150 spheres at random heights (1-60 r) fall at 0.5 m/s under gravity onto the adhesive wall and pile
    up, with every effect and the deposition deck's reduced stiffness (0.01): hundreds of contacts form,
    neck and break, across re-neighbouring and the periodic boundaries. Both engines must agree to 1e-9
    of scale at every dump (measured: 1.2e-14 in position, 5e-13 in velocity, 1.3e-12 in force)."""
    words = f"E {YOUNG!r} nu {POISSON!r} w {WORK_OF_ADHESION!r} e {E_REST!r} mu {MU!r} theta {THETA!r}"
    scale_word = "stiffness_scale 0.01"
    lammps_text = (
        "\n".join(
            [lammps_header(FALL_BOX, boundary="p p f", newton="off").rstrip()]
            + fall_lines("omega 0 0 0")
            + [
                f"pair_style jkr/marshall {scale_word}",
                f"pair_coeff * * {words}",
                f"fix wall all wall/jkr/marshall zplane 0 NULL {words} {scale_word}",
            ]
            + fall_tail("format float %.17g")
        )
        + "\n"
    )
    liggghts_text = (
        "\n".join(
            [
                liggghts_header(FALL_BOX).replace("boundary f f f", "boundary p p f").rstrip(),
                materials(1, e=E_REST).rstrip(),
                f"pair_style gran {model(settings=scale_word)}",
                "pair_coeff * *",
            ]
            + fall_lines("omegax 0 omegay 0 omegaz 0")
            + [f"fix wall all wall/gran {model()} primitive type 1 zplane 0.0 {scale_word}"]
            + fall_tail('format "%d' + " %.17g" * 15 + '"')
        )
        + "\n"
    )
    run_lammps(tmp_path / "lammps", lammps_text)
    liggghts.run(liggghts_text, tmp_path / "liggghts")
    a = read_dump_frames(tmp_path / "lammps" / "traj.dump")
    b = read_dump_frames(tmp_path / "liggghts" / "traj.dump")
    assert a.shape == b.shape == (FALL_STEPS // FALL_EVERY + 1, FALL_N, 16)
    landed = a[-1, :, 3] < 20 * RADIUS
    assert landed.mean() > 0.9, "the spheres must have landed and piled up"
    assert np.abs(a[-1, landed, 6]).max() < 0.2, "and the landed ones be nearly at rest"
    worst = worst_deviations(a, b, ("position", "velocity", "force", "torque"))
    print("150 spheres landing, LAMMPS vs LIGGGHTS / scale: " + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    assert max(worst.values()) < 1e-9
