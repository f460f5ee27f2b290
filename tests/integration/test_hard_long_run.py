"""Hard case 10 (issue 6), CI size: the seed's deposition (hard_deposition.py: the deck's scene, model and
injection rule on a fixed schedule) at N = 120 with restart files every 100 000 steps, killed (SIGKILL) once
4 restart files exist and continued from the last complete one, against the uninterrupted run with the same
seed and three uninterrupted runs with other random seeds. The full-size version (N = 1000) is
tests/integration/long_run.py (by hand; numbers in docs/hard_cases.md).

Asserted: the continued run reaches the planned end step with all N particles and finite positions; its
packing fraction phi (slab 0.3h-0.8h) and mean geometric Z (spheres in that slab) lie within the spread of
the seeds: |x - mean| <= max(3 sigma, max - min) of the three other seeds. Beyond that (measured: the
restart continues the same trajectory, final positions agree to ~1e-11 r_p): its final positions equal those
of the uninterrupted run with its own seed within 1e-6 r_p.
"""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from hard_deposition import Deposition, end_step, launch, packing_statistics, run_killed, start_script
from scene import read_last_dump

N = 120
SEEDS = [2, 3, 4]
RESTART_EVERY = 80_000


@pytest.mark.slow  # ~40 s: four depositions of N = 120, one killed and continued
def test_killed_deposition_continues_into_the_seed_spread(lammps, tmp_path):
    def killed():
        d = Deposition(N=N, seed=1, restart_every=RESTART_EVERY)
        info = run_killed(lammps, d, tmp_path / "killed", kill_after=4, timeout=900)
        return info, packing_statistics(tmp_path / "killed"), end_step(tmp_path / "killed")

    def plain(seed, label=None):
        d = Deposition(N=N, seed=seed)
        workdir = tmp_path / (label or f"seed{seed}")
        proc = launch(lammps, start_script(d), workdir, d)
        assert proc.wait(timeout=900) == 0, (workdir / "screen.txt").read_text()[-2000:]
        return packing_statistics(workdir), end_step(workdir)

    with ThreadPoolExecutor(max_workers=2) as pool:
        killed_future = pool.submit(killed)
        same_seed_future = pool.submit(plain, 1, "same_seed")
        plain_futures = [pool.submit(plain, s) for s in SEEDS]
        info, resumed, resumed_end = killed_future.result()
        same_seed_future.result()
        seeds = [f.result() for f in plain_futures]

    planned_end = seeds[0][1]
    print(
        f"killed after {info['restart_files_at_kill']} restart files (newest at step "
        f"{info['newest_restart_step']}), continued from step {info['resumed_from_step']} to {resumed_end}"
    )
    for label, stats in [("killed+resumed seed 1", resumed)] + [(f"seed {s}", st) for s, (st, _) in zip(SEEDS, seeds)]:
        print(
            f"  {label:22s} phi = {stats['phi']:.4f}, Z = {stats['Z_mean']:.3f}, h = {stats['h_rp']:.2f} r_p, "
            f"N = {stats['n_atoms']}"
        )
    assert info["resumed_from_step"] >= 2 * RESTART_EVERY, "the run was not killed mid-way"
    assert resumed_end == planned_end
    assert resumed["n_atoms"] == N and resumed["finite"]
    for key in ("phi", "Z_mean"):
        values = np.array([st[key] for st, _ in seeds])
        allowed = max(3 * values.std(ddof=1), np.ptp(values))
        print(
            f"  {key}: seeds {values.mean():.4f} +- {values.std(ddof=1):.4f} (range {np.ptp(values):.4f}); "
            f"resumed {resumed[key]:.4f}, allowed deviation {allowed:.4f}"
        )
        assert abs(resumed[key] - values.mean()) <= allowed

    resumed_atoms = read_last_dump(tmp_path / "killed" / "final_atoms.dump")
    reference_atoms = read_last_dump(tmp_path / "same_seed" / "final_atoms.dump")
    assert resumed_atoms.shape == reference_atoms.shape
    moved = np.abs(resumed_atoms[:, 2:5] - reference_atoms[:, 2:5]).max() / resumed_atoms[:, 5].min()
    print(f"  killed+resumed against uninterrupted, same seed: positions differ by {moved:.3g} r_p")
    assert moved < 1e-6
