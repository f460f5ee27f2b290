"""What accuracy costs: the time-step knob ``dt_factor`` against the error of the observables.

For each dt_factor (dt = dt_factor * min(t_c, T0, 10 T_R), inputs/model.lmp) it runs the decks and
reports:
- restitution of a w = 0 head-on impact (e = 0.7, V = 0.5 m/s) against the requested e;
- effective restitution of an adhesive head-on impact at V = 4 v* (e = 0.7) against its mean over the same
  phases at a quarter of the finest dt;
  both impacts are repeated from ``--phases`` initial gaps that put the first touch at different points
  of a time step, and the mean and the largest error over them are reported: the force jumps at contact
  formation and break (physics.md 12.4) make the error of one impact depend on where in its step the
  touch and the break fall, so one impact alone can be 30x luckier than its neighbours in dt_factor;
- the tensile peak of a quasi-static pull-off against -F_C, and the break point against -delta_C;
- the cost: time steps of the adhesive collision run (approach, contact, separation) and its wall time.

    .venv/bin/python bench/bench_accuracy.py [--factors 0.005 0.01 0.02 0.05 0.1] [--phases 12] [--json PATH]

Writes --json (default bench/results_accuracy.json): the rows with git revision, host, LAMMPS version,
date and load average.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import subprocess
import tempfile
import time
from pathlib import Path

from lammps_timing import LMP, PLUGIN, REPO, finish_metadata, load_summary, metadata, write_json

V_STAR = 0.15751  # m/s, physics.md §9.3 worked example (the decks' default material)
BASE_GAP = 0.01  # collision.lmp's default initial surface gap / (r1 + r2)
#: width of the initial gaps [/(r1 + r2)]: 1e-8 m of travel for 1 um spheres, 6-80 steps of the impact at
#: dt_factor 0.05-0.005, so the first touch falls at well-spread points of a step
GAP_SPAN = 0.005
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


def phase_gaps(count: int) -> list[float]:
    """Initial gaps whose first touches fall at spread points of a step (a golden-ratio sequence)."""
    return [BASE_GAP + GAP_SPAN * ((k * GOLDEN) % 1.0) for k in range(count)]


def run_deck(deck: str, variables: dict[str, object]) -> tuple[dict, float, int]:
    """Run inputs/<deck>; return its result.json, wall seconds and total steps."""
    cmd = [str(LMP), "-in", str(REPO / "inputs" / deck), "-screen", "none",
           "-var", "inputs", str(REPO / "inputs"), "-var", "plugin", str(PLUGIN)]
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    with tempfile.TemporaryDirectory() as work:
        start = time.perf_counter()
        done = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        wall = time.perf_counter() - start
        log = (Path(work) / "log.lammps").read_text()
        if done.returncode != 0:
            raise RuntimeError(f"{deck} {variables}: " + "\n".join(l for l in log.splitlines() if "ERROR" in l))
        result = json.loads((Path(work) / "result.json").read_text())
    steps = sum(int(n) for n in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log))
    return result, wall, steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--factors", type=float, nargs="+", default=[0.005, 0.01, 0.02, 0.05, 0.1])
    parser.add_argument("--phases", type=int, default=12,
                        help="impacts per dt_factor, from initial gaps spread over a step (default 12)")
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_accuracy.json")
    args = parser.parse_args()
    if args.phases < 1:
        parser.error(f"--phases must be >= 1, got {args.phases}")
    gaps = phase_gaps(args.phases)
    meta = metadata(repeats=1, factors=args.factors, phases=args.phases)
    rows = []
    factors = sorted(args.factors)
    reference_factor = factors[0] / 4
    # the reference is itself averaged over the phases: one impact at the finest step still carries a
    # phase error of ~1e-3 (the jumps cost O(F_C V dt) at any dt)
    reference = [run_deck("collision.lmp", {"V": 4 * V_STAR, "dt_factor": reference_factor, "gap": gap})[0]["e_n"]
                 for gap in gaps]
    reference_e_n = sum(reference) / len(reference)

    print(f"reference for the adhesive impact: dt_factor = {reference_factor:g}, e_n = {reference_e_n:.6f} "
          f"(mean of {len(gaps)}; {min(reference):.6f}-{max(reference):.6f})")
    print(f"errors over {len(gaps)} impacts per dt_factor (initial gaps {min(gaps):.4g}-{max(gaps):.4g} of "
          "r1 + r2): mean and largest")
    header = (f"{'dt_factor':>9s} {'e err (w=0)':>19s} {'e_n err (4v*)':>19s} {'F_min/F_C+1':>12s} "
              f"{'break/dC+1':>11s} {'steps in run':>13s} {'collision s':>11s}")
    print(header)
    for f in factors:
        e_errs, en_errs, en_signed = [], [], []
        for gap in gaps:
            elastic, _, _ = run_deck("collision.lmp", {"w": 0, "adhesion": "off", "V": 0.5, "dt_factor": f,
                                                       "t_max_factor": 5, "gap": gap})
            adhesive, wall, steps = run_deck("collision.lmp", {"V": 4 * V_STAR, "dt_factor": f, "gap": gap})
            e_errs.append(abs(elastic["e_n"] - 0.7) / 0.7)
            en_signed.append((adhesive["e_n"] - reference_e_n) / reference_e_n)
            en_errs.append(abs(en_signed[-1]))
        pull, _, _ = run_deck("pulloff.lmp", {"dt_factor": f})
        e_err, e_err_max = sum(e_errs) / len(e_errs), max(e_errs)
        en_err, en_err_max = sum(en_errs) / len(en_errs), max(en_errs)
        fmin_err = pull["F_min_over_F_C"] + 1.0
        break_err = pull["delta_last_over_delta_C"] + 1.0
        print(f"{f:9.4g} {e_err:9.2e} {e_err_max:9.2e} {en_err:9.2e} {en_err_max:9.2e} {fmin_err:12.2e} "
              f"{break_err:11.2e} {steps:13d} {wall:11.2f}")
        rows.append({"dt_factor": f, "restitution_error_w0": e_err, "restitution_error_w0_max": e_err_max,
                     "restitution_error_4vstar": en_err, "restitution_error_4vstar_max": en_err_max,
                     "restitution_bias_4vstar": sum(en_signed) / len(en_signed),
                     "pulloff_peak_error": fmin_err, "break_point_error": break_err, "collision_steps": steps,
                     "collision_wall_seconds": wall})
        if not all(math.isfinite(v) for v in (e_err_max, en_err_max, fmin_err, break_err)):
            raise SystemExit("non-finite error: the run diverged")
    finish_metadata(meta)
    print(load_summary(meta))
    write_json(args.json, meta, {"reference_dt_factor": reference_factor, "reference_e_n": reference_e_n,
                                 "gaps": gaps, "rows": rows})


if __name__ == "__main__":
    main()
