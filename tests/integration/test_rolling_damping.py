"""The rolling damping (physics.md (6.8), keyword rolling_damping) through LAMMPS.

Scene: two equal spheres held at the JKR equilibrium overlap (positions fixed by zero force and velocity,
spins free under fix nve/sphere), sphere 2 spun about x. With sliding and twisting off, the rolling spring
alone acts, on the relative rotation: an oscillator of angular frequency sqrt(R k_R / I*) (k_R = 4 F_C at
x = 1, I* = I/2). rolling_damping zeta_R must be its damping ratio: successive maxima of the relative spin
fall by exp(-2 pi zeta / sqrt(1 - zeta^2)), zeta = 1 stops it without a second reversal, zeta = 0 (D4's
default) keeps its amplitude. The same scene with a sphere on an immobile one is bench/probe_stick_on_fixed.lmp.
"""

import math

import numpy as np
import pytest
from scene import EQUILIBRIUM_OVERLAP_RATIO, RADIUS, equal_spheres, header, material_words, read_table, sphere_mass

SPIN = 1e4  # initial spin of sphere 2 [rad/s]


def rocking(lammps, workdir, zeta: float, periods: float = 4.5, steps_per_period: int = 2000) -> np.ndarray:
    """The relative spin (omega_2 - omega_1) . x every 5 steps."""
    s = equal_spheres()
    m = sphere_mass(RADIUS, 2500.0)
    inertia_reduced = 0.5 * 0.4 * m * RADIUS**2
    k_R = 4.0 * s.F_C
    period = 2 * math.pi / math.sqrt(s.R * k_R / inertia_reduced)
    dt = period / steps_per_period
    steps = int(periods * steps_per_period)
    gap = 2 * RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    keywords = "sliding off twisting off" + (f" rolling_damping {zeta!r}" if zeta > 0 else "")
    script = (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 6 * RADIUS))
        + f"""
create_atoms 1 single 0 0 0
create_atoms 1 single 0 0 {gap!r}
set type 1 diameter {2 * RADIUS!r} density 2500
pair_style jkr/marshall {keywords}
pair_coeff * * {material_words(e=0.5, theta=10.0)}
neighbor {0.2 * RADIUS!r} bin
neigh_modify every 1 delay 0 check yes
timestep {dt!r}
group two id 2
set group two omega {SPIN!r} 0 0
fix spin all nve/sphere
fix hold all setforce 0 0 0
group one id 1
compute spin all property/atom omegax
compute spin1 one reduce sum c_spin
compute spin2 two reduce sum c_spin
variable rel equal c_spin2-c_spin1
fix out all print 5 "$(step) ${{rel}}" file spin.txt screen no
run {steps}
"""
    )
    lammps.run(script, workdir)
    table = read_table(workdir / "spin.txt")
    return table[:, 1]


def maxima(signal: np.ndarray) -> np.ndarray:
    inner = signal[1:-1]
    return inner[(inner > signal[:-2]) & (inner >= signal[2:]) & (inner > 0)]


def reversals(signal: np.ndarray, floor: float) -> int:
    signs = np.sign(signal[np.abs(signal) > floor])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


@pytest.mark.parametrize("zeta", [0.1, 0.3])
def test_ratio_is_the_logarithmic_decrement(lammps, tmp_path, zeta):
    spin = rocking(lammps, tmp_path, zeta)
    peaks = maxima(spin)
    assert len(peaks) >= 3
    expected = math.exp(-2 * math.pi * zeta / math.sqrt(1 - zeta**2))
    print(f"zeta {zeta}: peak ratio {peaks[2] / peaks[1]:.5f}, expected {expected:.5f}")
    assert peaks[2] / peaks[1] == pytest.approx(expected, rel=0.01)


def test_default_keeps_and_critical_stops_the_rocking(lammps, tmp_path):
    undamped = rocking(lammps, tmp_path / "none", 0.0)
    peaks = maxima(undamped)
    print(f"undamped: {len(peaks)} maxima, last/first {peaks[-1] / peaks[0]:.5f}")
    assert len(peaks) >= 4
    assert peaks[-1] / peaks[0] == pytest.approx(1.0, abs=2e-3)  # D4: no rolling damping by default
    critical = rocking(lammps, tmp_path / "critical", 1.0)
    print(f"critical: {reversals(critical, 1e-12 * SPIN)} reversal(s), last |spin| {abs(critical[-1]):.3e} rad/s")
    assert reversals(critical, 1e-12 * SPIN) == 1
    assert abs(critical[-1]) < 1e-6 * SPIN
