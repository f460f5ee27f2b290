"""What accuracy costs: the time-step knob ``dt_factor`` against the error of the observables.

For each dt_factor (dt = dt_factor * min(t_c, T0, 10 T_R), inputs/model.lmp) it runs the decks and
reports:
- restitution of a w = 0 head-on impact (e = 0.7, V = 0.5 m/s) against the requested e;
- effective restitution of an adhesive head-on impact at V = 4 v* (e = 0.7) against the finest dt;
- the tensile peak of a quasi-static pull-off against -F_C, and the break point against -delta_C;
- the cost: time steps of the adhesive collision run (approach, contact, separation) and its wall time.

    .venv/bin/python bench/bench_accuracy.py [--factors 0.005 0.01 0.02 0.05 0.1] [--json PATH]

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
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_accuracy.json")
    args = parser.parse_args()
    meta = metadata(repeats=1, factors=args.factors)
    rows = []
    factors = sorted(args.factors)
    reference_factor = factors[0] / 4
    adhesive_ref, _, _ = run_deck("collision.lmp", {"V": 4 * V_STAR, "dt_factor": reference_factor})

    print(f"reference for the adhesive impact: dt_factor = {reference_factor:g}, "
          f"e_n = {adhesive_ref['e_n']:.6f}")
    header = (f"{'dt_factor':>9s} {'e err (w=0)':>12s} {'e_n err (4v*)':>14s} {'F_min/F_C+1':>12s} "
              f"{'break/dC+1':>11s} {'steps in run':>15s} {'collision s':>11s}")
    print(header)
    for f in factors:
        elastic, _, _ = run_deck("collision.lmp", {"w": 0, "adhesion": "off", "V": 0.5, "dt_factor": f,
                                                   "t_max_factor": 5})
        adhesive, wall, steps = run_deck("collision.lmp", {"V": 4 * V_STAR, "dt_factor": f})
        pull, _, _ = run_deck("pulloff.lmp", {"dt_factor": f})
        e_err = abs(elastic["e_n"] - 0.7) / 0.7
        en_err = abs(adhesive["e_n"] - adhesive_ref["e_n"]) / adhesive_ref["e_n"]
        fmin_err = pull["F_min_over_F_C"] + 1.0
        break_err = pull["delta_last_over_delta_C"] + 1.0
        print(f"{f:9.4g} {e_err:12.2e} {en_err:14.2e} {fmin_err:12.2e} {break_err:11.2e} "
              f"{steps:15d} {wall:11.2f}")
        rows.append({"dt_factor": f, "restitution_error_w0": e_err, "restitution_error_4vstar": en_err,
                     "pulloff_peak_error": fmin_err, "break_point_error": break_err, "collision_steps": steps,
                     "collision_wall_seconds": wall})
        if not all(math.isfinite(v) for v in (e_err, en_err, fmin_err, break_err)):
            raise SystemExit("non-finite error: the run diverged")
    finish_metadata(meta)
    print(load_summary(meta))
    write_json(args.json, meta, {"reference_dt_factor": reference_factor, "reference_e_n": adhesive_ref["e_n"],
                                 "rows": rows})


if __name__ == "__main__":
    main()
