"""Hard case 10, full size (run by hand; too long for CI): the seed's default deposition (N = 1000, r_p = 1 um,
U0 = 0.5 m/s, w = 30 mJ/m^2, L = 20 r_p, H = 4L) with restart files, killed mid-run (SIGKILL) and continued
from the last complete restart file, against uninterrupted runs with other random seeds.

    .venv/bin/python tests/integration/long_run.py [--N 1000] [--seeds 2 3 4] [--jobs 2] [--out DIR]

Writes DIR/summary.json (per run: phi in the slab 0.3h-0.8h, mean geometric Z in that slab, h, steps) and
prints the table. The scene and schedule are those of hard_deposition.py (the deck's model and injection
rule on a fixed schedule). Runs are started `nice`d, `--jobs` at a time.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1] / "postprocess"))

from conftest import BUILD, Lammps  # noqa: E402
from hard_deposition import Deposition, end_step, launch, packing_statistics, run_killed, start_script  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--N", type=int, default=1000)
    parser.add_argument("--killed-seed", type=int, default=1)
    parser.add_argument("--seeds", type=int, nargs="*", default=[2, 3, 4])
    parser.add_argument("--restarts", type=int, default=10, help="restart files over the run")
    parser.add_argument("--kill-after", type=int, default=5, help="kill once this many restart files exist")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("long_run"))
    args = parser.parse_args()

    lammps = Lammps((BUILD / "lmp").resolve(), (BUILD / "adpackplugin.so").resolve())
    # steps of the fixed schedule at the deck's defaults: t_insert_end + t_fall + hold, dt = 7.4207e-10 s
    base = Deposition(N=args.N)
    steps_estimate = ((args.N - 1) * 4e-6 + 1.6e-4 + base.hold_periods * 7.3656e-8) / 7.4207e-10
    restart_every = max(1000, int(steps_estimate / args.restarts) // 1000 * 1000)
    args.out.mkdir(parents=True, exist_ok=True)

    def killed() -> dict:
        d = Deposition(N=args.N, seed=args.killed_seed, restart_every=restart_every)
        t0 = time.time()
        info = run_killed(lammps, d, args.out / f"killed_seed{args.killed_seed}", args.kill_after, timeout=6 * 3600)
        stats = packing_statistics(args.out / f"killed_seed{args.killed_seed}")
        return {
            "run": "killed+resumed",
            "seed": args.killed_seed,
            **info,
            **stats,
            "end_step": end_step(args.out / f"killed_seed{args.killed_seed}"),
            "wall_s": time.time() - t0,
        }

    def plain(seed: int) -> dict:
        d = Deposition(N=args.N, seed=seed)
        t0 = time.time()
        workdir = args.out / f"seed{seed}"
        proc = launch(lammps, start_script(d), workdir, d)
        if proc.wait() != 0:
            raise RuntimeError(f"seed {seed} failed: {(workdir / 'screen.txt').read_text()[-2000:]}")
        return {
            "run": "uninterrupted",
            "seed": seed,
            **packing_statistics(workdir),
            "end_step": end_step(workdir),
            "wall_s": time.time() - t0,
        }

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(killed)] + [pool.submit(plain, s) for s in args.seeds]
        results = [f.result() for f in futures]
    (args.out / "summary.json").write_text(json.dumps(results, indent=1, default=float))
    print(f"{'run':16s} {'seed':>4s} {'phi':>7s} {'Z slab':>7s} {'h/rp':>6s} {'steps':>9s} {'wall s':>7s}")
    for r in results:
        print(
            f"{r['run']:16s} {r['seed']:4d} {r['phi']:7.4f} {r['Z_mean']:7.3f} {r['h_rp']:6.2f} "
            f"{r['end_step']:9d} {r['wall_s']:7.0f}"
        )


if __name__ == "__main__":
    main()
