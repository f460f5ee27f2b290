"""Sliding, rolling and twisting reach their limits (physics.md §5-7, (9.9)), and a sphere spun on the wall
stops rolling.

Limits: three pairs at the JKR equilibrium overlap (F_ne = 0, x = 1) with prescribed, constant kinematics
(no integrator, so the geometry stays fixed while the springs load): sphere 2 is dragged (v along x),
rolled (Omega along y) and twisted (Omega along the normal z) on sphere 1. Once loaded, each spring is
clamped: |F_S| = mu |F_ne + 2 F_C| (5.5), |M_R| = 4 F_C x^{3/2} theta R (6.4)-(6.5),
|M_t| = (3 pi / 16) a F_crit (7.4); at equilibrium 2 mu F_C, 4 F_C theta R and (3 pi/16) a0 2 mu F_C. The
pair/local mobilisation p8 (8.1) is each spring's value over its limit, 1 at the limit.
"""

import math

import numpy as np
import pytest
from scene import (
    EQUILIBRIUM_OVERLAP_RATIO,
    MU,
    RADIUS,
    THETA,
    WORK_OF_ADHESION,
    JkrScales,
    effective_modulus,
    equal_spheres,
    header,
    held_pairs_script,
    material_words,
    read_dump_local_frames,
    read_table,
    sphere_mass,
)

TWIST_COEFF = 3 * math.pi / 16  # D3 default


@pytest.mark.parametrize("twist_coeff", [TWIST_COEFF, 2.0 / 3.0], ids=["3pi/16", "2/3"])
def test_sliding_rolling_twisting_limits(lammps, tmp_path, twist_coeff):
    """The twisting prefactor c_t is the default 3 pi/16 (D3) or set with twist_limit (2/3, LAMMPS's)."""
    s = equal_spheres()
    gap = 2 * RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    dt, steps, every = 1e-10, 5000, 50
    pair_style = "pair_style jkr/marshall" + ("" if twist_coeff == TWIST_COEFF else f" twist_limit {twist_coeff!r}")
    script = held_pairs_script(gap, f"{pair_style}\npair_coeff * * {material_words(e=0.5)}", dt, steps, every)
    lammps.run(script, tmp_path)
    frames = read_dump_local_frames(tmp_path / "contacts.dump")
    assert len(frames) == steps // every + 1

    def series(atom, column):
        out = []
        for _, rows in frames:
            match = rows[(rows[:, 0] == atom) | (rows[:, 1] == atom)]
            assert len(match) == 1, f"contact of atom {atom} missing"
            out.append(match[0, column])
        return np.array(out)

    # columns: atom ids, then p1..p8 (F_N, |F_S|, |M_R|, |M_t|, a, delta, state, mobilisation)
    for name, atom, column in (("sliding", 1, 3), ("rolling", 3, 4), ("twisting", 5, 5)):
        F_ne = series(atom, 2)  # no normal motion: F_N = F_ne
        radius = series(atom, 6)
        x = radius / s.a0
        F_crit = MU * np.abs(F_ne + 2 * s.F_C)
        limit = {
            "sliding": F_crit,
            "rolling": 4 * s.F_C * x**1.5 * THETA * s.R,
            "twisting": twist_coeff * radius * F_crit,
        }[name]
        value = series(atom, column)
        equilibrium_limit = {
            "sliding": 2 * MU * s.F_C,
            "rolling": 4 * s.F_C * THETA * s.R,
            "twisting": twist_coeff * s.a0 * 2 * MU * s.F_C,
        }[name]
        late = slice(len(value) * 3 // 4, None)
        print(
            f"{name}: first sample {value[1] / limit[1]:.4f} of the limit, last {value[-1]:.6e} "
            f"(limit {limit[-1]:.6e}, equilibrium value {equilibrium_limit:.6e})"
        )
        assert value[1] < 0.7 * limit[1], f"{name} spring must start below its limit"
        assert np.max(np.abs(value[late] / limit[late] - 1.0)) < 1e-6, f"{name} must sit at its limit"
        assert value[-1] == pytest.approx(equilibrium_limit, rel=1e-3)
        assert np.all(value <= limit * (1 + 1e-9)), f"{name} must never exceed its limit"
        # p8, the mobilisation (8.1), the largest spring-over-limit ratio: for the dragged and the twisted pair
        # the other springs are unloaded, so it is this spring's ratio; the rolled pair also slips at its
        # contact point (Omega x n != 0), so its sliding spring is at the limit at once
        mobilisation = series(atom, 9)
        if name == "rolling":
            assert np.all(mobilisation[1:] > 1 - 1e-9), "the rolled pair slides too: p8 must be 1"
        else:
            assert np.max(np.abs(mobilisation[1:] - value[1:] / limit[1:])) < 1e-9, f"{name}: p8 is not value/limit"
        assert np.all(mobilisation[late] > 1 - 1e-6) and np.all(mobilisation <= 1.0)
        # the geometry stayed at equilibrium: F_N = 0, compressed state
        assert np.max(np.abs(F_ne)) < 1e-3 * s.F_C
        assert np.all(series(atom, 8) == 1)


def test_spinning_sphere_on_wall_stops_rolling(lammps, tmp_path):
    """A sphere at rest on the wall, spun about y: friction turns spin into rolling, rolling resistance
    (limit torque 4 F_C theta R with R = r for the wall) stops it after about the distance the energy
    balance gives; it ends bound to the wall, rocking only within the rolling spring's elastic range."""
    m = sphere_mass()
    wall = JkrScales(R=RADIUS, m_eff=m, E_eff=effective_modulus(), w=WORK_OF_ADHESION)
    z0 = RADIUS - EQUILIBRIUM_OVERLAP_RATIO * wall.delta_C
    omega0 = 1e6  # rad/s: surface speed 1 m/s, far above the rolling spring's elastic range
    dt, steps = 1e-10, 20000
    script = (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, 0.0, 4 * RADIUS))
        + f"""
create_atoms 1 single 0 0 {z0!r}
set type 1 diameter {2 * RADIUS!r}
set type 1 density 2500
set atom 1 omega 0 {omega0!r} 0
pair_style jkr/marshall
pair_coeff * * {material_words(e=0.5)}
fix wall all wall/jkr/marshall zplane 0 NULL {material_words(e=0.5)}
neighbor {0.2 * RADIUS!r} bin
timestep {dt!r}
fix integrate all nve/sphere
variable s equal step
variable x equal x[1]
variable z equal z[1]
variable vx equal vx[1]
compute spin all property/atom omegay
compute spin_sum all reduce sum c_spin
variable wy equal c_spin_sum
fix out all print 100 "${{s}} ${{x}} ${{z}} ${{vx}} ${{wy}}" file roll.txt screen no
run {steps}
"""
    )
    lammps.run(script, tmp_path)
    t = read_table(tmp_path / "roll.txt")
    x, z, vx, wy = t[:, 1], t[:, 2], t[:, 3], t[:, 4]
    # slip phase: angular momentum about the contact point is conserved, I w0 = (I + m r^2) w1 -> w1 = 2/7 w0
    v_roll = 2.0 / 7.0 * omega0 * RADIUS
    # rolling phase: kinetic energy (7/10) m v^2 spent against the limit torque M = 4 F_C theta r
    rolled = 0.7 * m * v_roll**2 / (4 * wall.F_C * THETA * RADIUS / RADIUS)
    last = slice(len(x) * 3 // 4, None)
    print(
        f"peak vx {vx.max():.4f} m/s (2/7 w0 r = {v_roll:.4f}), rolled {x[-1]:.4e} m (energy estimate {rolled:.4e} m)"
    )
    assert vx.max() == pytest.approx(v_roll, rel=0.05)
    assert x[-1] == pytest.approx(rolled, rel=0.2)
    # stopped: over the last quarter it only rocks within the rolling spring's range theta r. Without
    # rolling damping (6.6, D4) it keeps at most the spring's energy at the limit, k_R xi_crit^2 / (2 R)
    # = 2 F_C theta^2 r, as rolling kinetic energy (7/10) m v^2.
    v_rocking = math.sqrt(2 * wall.F_C * THETA**2 * RADIUS / (0.7 * m))
    print(
        f"last quarter: x range {np.ptp(x[last]):.3e} m, max |vx| {np.abs(vx[last]).max():.4f} m/s "
        f"(spring bound {v_rocking:.4f}), max |w| r {np.abs(wy[last]).max() * RADIUS:.4f} m/s"
    )
    assert np.ptp(x[last]) < 2 * THETA * RADIUS
    assert np.abs(vx[last]).max() < 1.05 * v_rocking
    assert np.abs(wy[last]).max() * RADIUS < 1.05 * v_rocking
    # still adhering to the wall (never lifted beyond the break distance)
    assert np.all(z - RADIUS < wall.delta_C)
