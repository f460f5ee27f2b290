"""Hard case 5 (issue 6): energy bookkeeping without damping (e = 1 gives alpha = 0, (4.4)).

w = 0 (Hertz branch D7), sliding/rolling/twisting off (stated: with them on, the Mindlin spring k_T = 8 G a
with displacement history has no potential when a changes, physics.md 12.10, and the Coulomb limit dissipates;
without them the spins never change). Energy = translational + rotational kinetic + elastic Hertz potential
(8/15) E sqrt(R) delta^{5/2} per contact, over 1e5 steps at the deck's time step rule:
- two spheres in a periodic box, colliding again and again;
- 100 spheres (5 x 5 x 4 lattice, random velocities) in a periodic box, a dense elastic gas.

w = 30 mJ/m^2 (JKR), same effects off: energy = kinetic + U(x) of §9.2 (U = 0 at first touch):
- a stuck pair (V = 0.1 m/s < V_s = 0.2155 m/s, (9.4)) oscillating in its neck for 1e5 steps: the energy,
  averaged over whole oscillation periods, drifts by < 1e-6 of the oscillation energy (E - U_min);
- a pair bouncing at V = 0.3 m/s loses exactly the hysteresis energy (9.1) 0.935503 F_C delta_C, within the
  O(F_C V dt) errors of the force jumps at formation and break (12.4): measured at the deck's time step and at
  1/16 of it; at formation (both pairs) the energy does not change beyond (8/9) F_C V dt.
"""

import numpy as np
import pytest
from hard_oracle import HYSTERESIS_LOSS, contact_radius_ratios, deck_timestep, jkr_potential
from hard_pairs import PairSpec, crossings, pairs_script, read_pair_traces
from scene import (
    DENSITY,
    POISSON,
    RADIUS,
    YOUNG,
    effective_modulus,
    equal_spheres,
    header,
    material_words,
    read_dump_local_frames,
    read_table,
    sphere_mass,
)

STEPS = 100_000
NO_TANGENTIAL = "pair_style jkr/marshall damping off sliding off rolling off twisting off"


def gas_script(positions, radii, velocities, box, dt, steps, every) -> str:
    lines = [header(box, boundary="p p p")]
    for p in np.asarray(positions).tolist():
        lines.append(f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r}")
    for k, (r, v) in enumerate(zip(np.asarray(radii).tolist(), np.asarray(velocities).tolist()), start=1):
        lines.append(f"set atom {k} diameter {2 * r!r} density {DENSITY!r} vx {v[0]!r} vy {v[1]!r} vz {v[2]!r}")
    lines += [
        NO_TANGENTIAL,
        f"pair_coeff * * {material_words(w=0.0, e=1.0)}",
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "compute rot all erotate/sphere",
        "compute contacts all pair/local p6",
        "compute ids all property/local patom1 patom2",
        f'fix trace all print {every} "$(step) $(ke:%.17g) $(c_rot:%.17g)" file energy.txt screen no',
        f"dump contacts all local {every} contacts.dump c_ids[1] c_ids[2] c_contacts",
        "dump_modify contacts format float %.17g",
        "thermo 0",
        f"run {steps}",
    ]
    return "\n".join(lines) + "\n"


def hertz_energy(workdir, radii) -> tuple[np.ndarray, np.ndarray]:
    """(kinetic, elastic) energy at each traced step."""
    table = read_table(workdir / "energy.txt")
    kinetic = table[:, 1] + table[:, 2]
    E_eff = effective_modulus(YOUNG, POISSON)
    elastic = []
    for _, rows in read_dump_local_frames(workdir / "contacts.dump"):
        if rows.size == 0:
            elastic.append(0.0)
            continue
        ri, rj = radii[rows[:, 0].astype(int) - 1], radii[rows[:, 1].astype(int) - 1]
        R = ri * rj / (ri + rj)
        delta = np.maximum(rows[:, 2], 0.0)
        elastic.append(float(np.sum(8.0 / 15.0 * E_eff * np.sqrt(R) * delta**2.5)))
    return kinetic, np.array(elastic)


@pytest.mark.parametrize("count", [2, 100])
def test_elastic_hertz_energy_conserved(lammps, tmp_path, count):
    rng = np.random.default_rng(count)
    if count == 2:
        box = (0.0, 8 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS)
        positions = np.array([[RADIUS, 0.0, 0.0], [5 * RADIUS, 0.0, 0.0]])
        velocities = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
        radii = np.array([RADIUS, 0.9 * RADIUS])
    else:
        spacing = 2.3 * RADIUS
        grid = np.array([(i, j, k) for i in range(5) for j in range(5) for k in range(4)], dtype=float)
        positions = (grid + 0.5) * spacing
        box = (0.0, 5 * spacing, 0.0, 5 * spacing, 0.0, 4 * spacing)
        radii = RADIUS * rng.uniform(0.8, 1.0, count)
        velocities = rng.normal(0.0, 0.6, (count, 3))
        velocities -= velocities.mean(axis=0)
    r_min = float(radii.min())
    m_min = sphere_mass(r_min)
    dt = deck_timestep(m_min / 2, r_min / 2, YOUNG, POISSON, 0.0, 2.0, r_min, DENSITY)
    every = 5 if count == 2 else 50
    lammps.run(gas_script(positions, radii, velocities, box, dt, STEPS, every=every), tmp_path)
    kinetic, elastic = hertz_energy(tmp_path, radii)
    n = min(len(kinetic), len(elastic))
    total = kinetic[:n] + elastic[:n]
    assert np.isfinite(total).all()
    e0 = total[0]
    deviation = np.abs(total - e0).max() / e0
    tenth = n // 10
    drift = abs(total[-tenth:].mean() - total[:tenth].mean()) / e0
    in_contact = elastic > 0
    contacts_seen = int(in_contact.sum())
    episodes = int(np.count_nonzero(in_contact[1:] & ~in_contact[:-1]))
    print(
        f"{count} spheres, dt = {dt:.4g} s, {STEPS} steps: max |E - E0|/E0 = {deviation:.3g}, drift of the "
        f"mean (first vs last 10 %) {drift:.3g}; elastic energy > 0 in {contacts_seen} of {n} samples, "
        f"max elastic/E0 = {elastic.max() / e0:.3g}; {episodes} collisions (2 spheres)"
    )
    if count == 2:
        assert episodes >= 20, "too few collisions to test anything"
        assert elastic.max() > 0.5 * e0, "the collisions were not traced"
        # between collisions the energy is kinetic only: what every collision gives back
        free = kinetic[:n][~in_contact[:n]]
        rebound_error = np.abs(free - e0).max() / e0
        print(f"  kinetic energy in free flight: max |KE - E0|/E0 = {rebound_error:.3g}")
        # each collision returns its energy up to a phase-dependent Verlet error (where the first touch falls
        # between two steps), measured <= 9.3e-5 at dt = t_c/50 (1 m/s); it does not accumulate
        assert rebound_error < 2e-4
        assert deviation < 1e-3  # during a contact (elastic energy up to 98 % of the total)
    else:
        assert contacts_seen > n // 2, "the scene has too few contacts to test anything"
        # the collision errors of different pairs add up like a random walk: measured 3.5e-5 over 1e5 steps
        assert deviation < 1e-4
        assert drift < 1e-4


def jkr_energy(trace, scales) -> tuple[np.ndarray, np.ndarray]:
    """(total energy, in-contact flag) of a traced pair: kinetic + F_C delta_C U(x) while in contact (§9.2);
    the contact exists from the first traced overlap >= 0 on (the pair never breaks while this is used)."""
    ov = trace.overlap(RADIUS) / scales.delta_C
    touching = np.maximum.accumulate(ov >= 0.0)
    potential = np.where(touching, jkr_potential(contact_radius_ratios(ov)), 0.0) * scales.F_C * scales.delta_C
    return trace.ke + trace.erot + potential, touching


def test_stuck_jkr_pair_conserves_energy(lammps, tmp_path):
    scales = equal_spheres()
    speed = 0.1  # < V_s = 1.3678 v* = 0.2155 m/s (9.4): sticks and oscillates without damping
    dt = deck_timestep(scales.m_eff, scales.R, YOUNG, POISSON, 0.03, speed, RADIUS, DENSITY)
    lammps.run(pairs_script([PairSpec(speed, 0.03, 1.0)], dt, STEPS, every=1, pair_style=NO_TANGENTIAL), tmp_path)
    (trace,) = read_pair_traces(tmp_path, 1)
    energy, touching = jkr_energy(trace, scales)
    ov = trace.overlap(RADIUS) / scales.delta_C
    assert np.isfinite(energy).all()
    assert touching[-1] and ov[touching].min() > -1.0, "the pair did not stick"
    well_bottom = jkr_potential(1.0) * scales.F_C * scales.delta_C
    # whole periods: from one upward crossing of the equilibrium overlap to another
    starts = crossings(ov - 1.2114)
    periods = 20
    first = energy[starts[0] : starts[periods]].mean()
    last = energy[starts[-1 - periods] : starts[-1]].mean()
    oscillation = first - well_bottom
    drift = abs(last - first) / oscillation
    fluctuation = np.ptp(energy[starts[0] :]) / oscillation
    print(
        f"stuck pair, dt = {dt:.4g} s ({len(starts)} oscillations in {STEPS} steps): energy averaged over "
        f"{periods} periods drifts by {drift:.3g} of the oscillation energy {oscillation:.4g} J; "
        f"within a period it fluctuates by {fluctuation:.3g}"
    )
    # formation: U = 0 at first touch, so the energy right after it is the impact energy, up to the
    # force jump (-8/9 F_C) acting over the part of the step after touch, <= (8/9) F_C V dt (12.4)
    formed = int(np.argmax(touching))
    formation_change = abs(energy[formed] - trace.ke[0])
    print(f"  energy change at formation {formation_change / (scales.F_C * speed * dt):.3g} F_C V dt")
    assert formation_change < 8 / 9 * scales.F_C * speed * dt
    assert len(starts) > 500
    assert drift < 1e-6
    assert fluctuation < 1e-2


@pytest.mark.parametrize("refinement", [1, 16])
def test_bouncing_jkr_pair_loses_the_hysteresis_energy(lammps, tmp_path, refinement):
    scales = equal_spheres()
    speed = 0.3  # > V_s = 0.2155 m/s: bounces
    dt = deck_timestep(scales.m_eff, scales.R, YOUNG, POISSON, 0.03, speed, RADIUS, DENSITY) / refinement
    steps = int(6 * 6.313 * scales.t_star / dt)
    lammps.run(pairs_script([PairSpec(speed, 0.03, 1.0)], dt, steps, every=1, pair_style=NO_TANGENTIAL), tmp_path)
    (trace,) = read_pair_traces(tmp_path, 1)
    ov = trace.overlap(RADIUS) / scales.delta_C
    assert np.isfinite(ov).all() and np.isfinite(trace.ke).all()
    assert ov[-1] < -1.5, "the pair did not separate"
    ke0 = trace.ke[0]
    energy, touching = jkr_energy(trace, scales)
    formed = int(np.argmax(touching))
    formation_change = abs(energy[formed] - ke0)
    assert formation_change < 8 / 9 * scales.F_C * speed * dt  # 12.4, as for the stuck pair
    loss = (ke0 - trace.ke[-1]) / (scales.F_C * scales.delta_C)
    jump = speed * dt / scales.delta_C
    print(
        f"bouncing pair, dt = {dt:.4g} s (V dt/delta_C = {jump:.3g}): energy lost {loss:.5f} F_C delta_C "
        f"(9.1: {HYSTERESIS_LOSS}), error {abs(loss - HYSTERESIS_LOSS) / HYSTERESIS_LOSS:.3g}"
    )
    # 12.4: the force jumps at formation (-8/9 F_C) and break (-5/9 F_C) each cost up to F_jump x (V dt)
    assert loss == pytest.approx(HYSTERESIS_LOSS, abs=(8 / 9 + 5 / 9) * jump)
    # and without the jumps the loss is the exact one: at the fine step within 1 %
    if refinement == 16:
        assert loss == pytest.approx(HYSTERESIS_LOSS, rel=0.01)
