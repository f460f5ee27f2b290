"""Hard case 4 (issue 6): strong adhesion, w = 250 mJ/m^2 at U0 = 0.2 m/s (r_p = 1 um, rho = 2500 kg/m^3:
Ad = w/(2 rho U0^2 R) = 2500 with R = r_p/2, the deck's definition; V/v* = 0.22, far below sticking).
Time step: the deck rule (hard_oracle.deck_timestep, 58 steps per JKR period). Three pairs in one run:

- damped head-on pair (e = 0.7): sticks, the overlap settles to the JKR equilibrium (2/3) 6^{1/3} delta_C =
  1.211414 delta_C (§2 table) and the kinetic energy decays to ~0 (the pair comes to rest and stays there);
- undamped head-on pair (e = 1): sticks, and its kinetic energy stays bounded by the energy released when the
  neck forms, KE0 + [U(x(0)) - U(1)] = KE0 + 0.607083 F_C delta_C (§9.2), without growing over the run;
- damped oblique pair (b = 0.4, spins, all effects on): sticks, the neck holds the overlap at the equilibrium
  (within 1e-3 delta_C: the dimer spins, the centrifugal pull is tiny); its kinetic energy falls to the rigid
  rotation energy L.I^-1.L/2 that the conserved angular momentum L keeps, plus an undamped rolling oscillation
  (D4: no rolling damping) that stays below 5 % of the peak kinetic energy and does not grow.
"""

import numpy as np
import pytest
from hard_oracle import EQUILIBRIUM_OVERLAP_RATIO, deck_timestep, jkr_potential
from hard_pairs import PairSpec, pairs_script, read_pair_traces
from scene import RADIUS, equal_spheres, read_last_dump

W = 0.25
SPEED = 0.2
PERIODS = 170


def test_strong_adhesion_sticks_and_rests(lammps, tmp_path):
    scales = equal_spheres(w=W)
    pairs = [
        PairSpec(SPEED, W, 0.7),
        PairSpec(SPEED, W, 1.0),
        PairSpec(SPEED, W, 0.7, impact_parameter=0.4, omega_i=(0.0, 2e5, 1e5), omega_j=(-1e5, 0.0, 0.0)),
    ]
    dt = deck_timestep(scales.m_eff, scales.R, 1e9, 0.3, W, SPEED, RADIUS, 2500.0)
    period = 6.313 * scales.t_star
    steps = int(PERIODS * period / dt)
    lammps.run(pairs_script(pairs, dt, steps, every=10), tmp_path)
    traces = read_pair_traces(tmp_path, len(pairs))
    final = read_last_dump(tmp_path / "final.dump")
    assert np.isfinite(final).all()
    FdC = scales.F_C * scales.delta_C
    ke0 = 0.5 * scales.m_eff * SPEED**2
    tail = slice(-len(traces[0].time) // 10, None)  # last 10 % of the run

    damped, undamped, oblique = traces
    ov = damped.overlap(RADIUS) / scales.delta_C
    print(
        f"dt = {dt:.4g} s, {steps} steps; damped head-on: final overlap {ov[-1]:.7f} delta_C, "
        f"KE final/KE0 = {damped.ke[-1] / ke0:.3g}"
    )
    assert ov.min() > -1.0, "the damped pair broke"
    assert ov[-1] == pytest.approx(EQUILIBRIUM_OVERLAP_RATIO, abs=1e-5)
    assert np.ptp(ov[tail]) < 1e-6, "the pair at rest drifts"
    assert damped.ke[-1] < 1e-12 * ke0
    # no drift of the pair as a whole: its centre of mass stays where it started (momentum is zero)
    centre = 0.5 * (final[0, 2:5] + final[1, 2:5])
    assert np.linalg.norm(centre - np.array([0.0, 0.0, 0.0])) < 1e-6 * scales.delta_C

    ov = undamped.overlap(RADIUS) / scales.delta_C
    bound = ke0 + (jkr_potential(0.76314) - jkr_potential(1.0)) * FdC
    ke = undamped.ke + undamped.erot
    early = slice(0, len(ke) // 10)
    print(
        f"undamped head-on: overlap in [{ov.min():.4f}, {ov.max():.4f}] delta_C, KE max {ke.max() / FdC:.5f} "
        f"F_C delta_C (bound {bound / FdC:.5f}); early/late max {ke[early].max() / FdC:.5f}/{ke[tail].max() / FdC:.5f}"
    )
    assert ov.min() > -1.0
    assert ke.max() < bound
    assert ke[tail].max() == pytest.approx(ke[early].max(), rel=0.01)

    ov = oblique.overlap(RADIUS) / scales.delta_C
    ke = oblique.ke + oblique.erot
    print(
        f"damped oblique: final overlap {ov[-1]:.7f} delta_C (tail range {np.ptp(ov[tail]):.2g}), "
        f"KE final/max {ke[-1] / ke.max():.3g}"
    )
    assert ov.min() > -1.0
    assert ov[-1] == pytest.approx(EQUILIBRIUM_OVERLAP_RATIO, abs=1e-3)
    # what cannot decay: the rigid rotation of the stuck dimer carries its angular momentum L (conserved),
    # with kinetic energy at least L.I^-1.L / 2 (I the dimer's inertia tensor about its centre of mass)
    rigid = rigid_rotation_energy(final[4:6], RADIUS, scales.m_eff * 2)
    # The rest, in the tail, is the undamped rolling mode (D4: no rolling damping): it must not grow.
    internal = ke - rigid
    middle = slice(4 * len(ke) // 10, 5 * len(ke) // 10)
    print(
        f"  rigid rotation energy {rigid / FdC:.5g} F_C delta_C; KE - rigid: max over 40-50 % of the run "
        f"{internal[middle].max() / FdC:.4g}, over the last 10 % {internal[tail].max() / FdC:.4g}, "
        f"min {internal[tail].min() / FdC:.3g} F_C delta_C; max KE {ke.max() / FdC:.4g}"
    )
    assert internal[tail].min() > -1e-3 * rigid
    assert internal[tail].max() < 0.05 * ke.max()
    assert internal[tail].max() < 1.05 * internal[middle].max()


def rigid_rotation_energy(rows: np.ndarray, radius: float, mass: float) -> float:
    """L.I^-1.L / 2 for two spheres (dump rows id type x y z vx vy vz wx wy wz) about their centre of mass."""
    x, v, omega = rows[:, 2:5], rows[:, 5:8], rows[:, 8:11]
    d = x - x.mean(axis=0)
    u = v - v.mean(axis=0)
    L = (mass * np.cross(d, u)).sum(axis=0) + (0.4 * mass * radius**2 * omega).sum(axis=0)
    inertia = sum(0.4 * mass * radius**2 * np.eye(3) + mass * (di @ di * np.eye(3) - np.outer(di, di)) for di in d)
    return 0.5 * float(L @ np.linalg.solve(inertia, L))
