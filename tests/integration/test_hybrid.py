"""jkr/marshall as a sub-style of pair_style hybrid and hybrid/overlay (issue 14, item 7).

Two head-on impacts at 0.3 m/s with spin, which compress, rebound and stick: atoms 1-2 (type 1) and 3-4 (type 2), far
apart. Reference: pair_style jkr/marshall alone, both types of one material. With `hybrid jkr/marshall
granular` (jkr/marshall for 1-1, granular for the rest) the type-1 pair must follow the reference exactly;
with `hybrid/overlay jkr/marshall zero` (a style that adds nothing) all four atoms must. A restart in the
middle of the hybrid run must retrace the uninterrupted one, as with the plain pair style.
"""

import numpy as np
from scene import RADIUS, header, material_words, read_dump_frames

MATERIAL = material_words(e=0.7)
STEPS, EVERY = 20000, 200


def scene(pair_lines: str, steps: int = STEPS, restart: str = "") -> str:
    return (
        header((-6 * RADIUS, 6 * RADIUS, -6 * RADIUS, 8 * RADIUS, -6 * RADIUS, 6 * RADIUS), ntypes=2)
        + f"""
create_atoms 1 single 0 0 0
create_atoms 1 single {2.002 * RADIUS!r} 0 0
create_atoms 2 single 0 {5 * RADIUS!r} 0
create_atoms 2 single {2.002 * RADIUS!r} {5 * RADIUS!r} 0
set type * diameter {2 * RADIUS!r} density 2500
set atom 2 vx -0.3
set atom 4 vx -0.3
set atom 2 omega 0 0 3e4
set atom 4 omega 0 0 3e4
{pair_lines}
neighbor {0.2 * RADIUS!r} bin
timestep 1e-10
fix integrate all nve/sphere
dump traj all custom {EVERY} traj.dump id x y z vx vy vz omegax omegay omegaz
dump_modify traj format float %.17g sort id
run {steps}
{restart}
"""
    )


REFERENCE = f"pair_style jkr/marshall\npair_coeff * * {MATERIAL}"
HYBRID = (
    f"pair_style hybrid jkr/marshall granular\npair_coeff 1 1 jkr/marshall {MATERIAL}\n"
    "pair_coeff 2 2 granular hertz/material 1e9 0.5 0.3 tangential linear_nohistory 1.0 0.3\n"
    "pair_coeff 1 2 granular hertz/material 1e9 0.5 0.3 tangential linear_nohistory 1.0 0.3"
)
OVERLAY = (
    f"pair_style hybrid/overlay jkr/marshall zero {RADIUS!r}\npair_coeff * * jkr/marshall {MATERIAL}\n"
    "pair_coeff * * zero"
)


def trajectory(lammps, workdir, pair_lines, **kwargs):
    result = lammps.run(scene(pair_lines, **kwargs), workdir)
    assert "ERROR" not in result.output
    return read_dump_frames(workdir / "traj.dump")


def test_hybrid_sub_style_follows_the_plain_pair_style(lammps, tmp_path):
    reference = trajectory(lammps, tmp_path / "plain", REFERENCE)
    gap = reference[:, 1, 1] - reference[:, 0, 1] - 2 * RADIUS
    print("type-1 pair: gap / r at every dump", np.array2string(gap / RADIUS, precision=5))
    assert gap.min() < 0.0 and gap[-1] < 2.3e-9, "the pair must collide and stay in contact"
    hybrid = trajectory(lammps, tmp_path / "hybrid", HYBRID)
    overlay = trajectory(lammps, tmp_path / "overlay", OVERLAY)
    hybrid_deviation = np.abs(hybrid[:, :2, 1:] - reference[:, :2, 1:]).max()
    overlay_deviation = np.abs(overlay[:, :, 1:] - reference[:, :, 1:]).max()
    print(
        f"hybrid: type-1 pair max deviation {hybrid_deviation:.3e}; hybrid/overlay: all atoms {overlay_deviation:.3e}"
    )
    assert hybrid_deviation == 0.0
    assert overlay_deviation == 0.0
    # the granular 2-2 pair really is another law
    assert np.abs(hybrid[:, 2:, 1:4] - reference[:, 2:, 1:4]).max() > 1e-3 * RADIUS


def test_hybrid_restart_continues_the_trajectory(lammps, tmp_path):
    whole = trajectory(lammps, tmp_path / "whole", HYBRID)
    lammps.run(scene(HYBRID, STEPS // 2, restart="write_restart half.restart"), tmp_path / "split")
    continuation = (
        "\n".join(
            [
                "plugin load ${plugin}",
                "read_restart half.restart",
                "comm_modify vel yes",
                # pair_style hybrid stores each sub-style's settings, never its coefficients: they are given again
                *HYBRID.splitlines()[1:],
                f"neighbor {0.2 * RADIUS!r} bin",
                "fix integrate all nve/sphere",
                f"dump traj all custom {EVERY} traj2.dump id x y z vx vy vz omegax omegay omegaz",
                "dump_modify traj format float %.17g sort id",
                f"run {STEPS // 2}",
            ]
        )
        + "\n"
    )
    result = lammps.run(continuation, tmp_path / "split")
    assert "ERROR" not in result.output
    second = read_dump_frames(tmp_path / "split" / "traj2.dump")
    deviation = np.abs(second[-1, :, 1:4] - whole[-1, :, 1:4]).max() / (2 * RADIUS)
    print(f"hybrid restart: max |dx| / d = {deviation:.3e}")
    assert deviation < 1e-10
