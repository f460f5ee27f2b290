"""What a deposition costs against its size: wall time per sphere at a fixed bed height, 1 and 2 ranks.

The seed's deposition (inputs/deposition.lmp through ``adpack run deposition``, the decks' defaults) with N
spheres over a plane of side L = 20 r_p sqrt(N / 1000), so that the bed has the seed's height for every N
(N/L^2 fixed), injected from a fixed height H = --H-rp r_p (default 80, the seed's 4 L at N = 1000: with
H = 4 L the fall, and its share of the time, would grow like sqrt(N)). Two models of the same scene
(Table I row a, Ad = 48): ``reduced`` (stiffness_scale auto, which is 0.01 there; dt_factor auto 0.02) and
``physical`` (stiffness_scale 1; dt_factor auto 0.05). For each size, model and rank count:
- the wall time of the whole run (run.json) and per sphere, and the loop time of the insertion (until the
  deck reports all N in) and of the landing and settling phase, summed over the deck's ``run`` commands;
- the Pair, Neigh, Comm, Modify, Output and Other shares of the loop time (the avg column of LAMMPS's
  "MPI task timing breakdown", summed over the runs), and the settling rule that ended the run;
- with --fraction F < 1 the run stops (step limit) once a fraction F of the spheres is in, for sizes too
  large to run whole: its time per sphere is compared with the smaller sizes' at the same fraction (the
  loop time until F N spheres are in, from the loop times of the insertion's chunks, for every size).
Runs of one repeat are interleaved, each repeat starting at a different configuration (lammps_timing.rotated);
the machine's load is recorded. Writes --json and --figure, prints the table of docs/performance.md.

    .venv/bin/python bench/bench_deposition_scaling.py [--N 1000 4000 16000 64000] [--ranks 1 2]
        [--models reduced physical] [--repeats 1] [--fraction 1.0] [--fraction-from 64000]
        [--json bench/results_deposition_scaling.json] [--figure docs/figures/deposition_scaling.png]
        [--keep DIR]
    .venv/bin/python bench/bench_deposition_scaling.py --collect DIR [DIR ...] [--fraction F]   (no runs)
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from lammps_timing import REPO, finish_metadata, load_summary, metadata, rotated, sample_load, write_json

ADPACK = REPO / ".venv" / "bin" / "adpack"
SECTIONS = ("Pair", "Neigh", "Comm", "Modify", "Output", "Other")
MODELS = {"reduced": [], "physical": ["--stiffness_scale", "1"]}
_LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
_SECTION = re.compile(r"^(\w+)\s*\|\s*[0-9.eE+-]*\s*\|\s*([0-9.eE+-]+)\s*\|", re.M)
_INJECTED = re.compile(r"^adpack deposition: all (\d+) particles injected at step (\d+)", re.M)
_SETTLED = re.compile(r"^adpack deposition: settled \((\w+) criterion\) at step (\d+), t = ([0-9.eE+-]+) s", re.M)


def side_rp(n: int) -> float:
    """L / r_p for N spheres at the seed's bed height (N = 1000 on L = 20 r_p)."""
    return 20.0 * math.sqrt(n / 1000.0)


def _adpack(arguments: list[str], folder: Path, env: dict[str, str]) -> subprocess.CompletedProcess:
    return subprocess.run([str(ADPACK), "run", "deposition", *arguments, "--out", str(folder)],
                          capture_output=True, text=True, env=env)  # fmt: skip


def scene_arguments(n: int, model: str, h_rp: float) -> list[str]:
    L_rp = side_rp(n)
    return ["--N", str(n), "--L_rp", f"{L_rp:.10g}", "--H_L", f"{h_rp / L_rp:.10g}", *MODELS[model]]


def step_limit(n: int, model: str, h_rp: float, fraction: float, work: Path, env: dict[str, str]) -> int:
    """The step at which a fraction of the N spheres is in, from the deck's own derived values (a 1-step run)."""
    probe = work / f"probe-{n}-{model}"
    done = _adpack([*scene_arguments(n, model, h_rp), "--max_steps", "1"], probe, env)
    params_path = probe / "params.json"
    if not params_path.exists():
        raise SystemExit(f"probe of N = {n} ({model}) failed: {done.stderr[-500:]}")
    params = json.loads(params_path.read_text())
    shutil.rmtree(probe, ignore_errors=True)
    return int(math.ceil(fraction * (n - 1) * params["M_insert"])) + 1


def parse_run(folder: Path) -> dict:
    """Timings of one deposition run folder: loop times and sections summed over its runs, split at the end of
    the insertion, and how it ended."""
    log = (folder / "log.lammps").read_text()
    run = json.loads((folder / "run.json").read_text())
    loops = [(m.start(), float(m.group(1)), int(m.group(3))) for m in _LOOP.finditer(log)]
    injected = _INJECTED.search(log)
    cut = injected.start() if injected else len(log)
    sections = dict.fromkeys(SECTIONS, 0.0)
    for m in re.finditer(r"MPI task timing breakdown:", log):
        block = log[m.end():].lstrip("\n").split("\n\n", 1)[0]  # the table, up to the blank line after it
        for name, value in _SECTION.findall(block):
            if name in sections:
                sections[name] += float(value)
    settled = _SETTLED.search(log)
    # The insertion runs in chunks (about 1/20 of it each): the loop line at each chunk's end gives the spheres
    # in by then, so the cumulative loop time against the spheres in is known at 20 points of the insertion.
    curve, total = [], 0.0
    for at, seconds, _ in loops:
        total += seconds
        if at < cut or not injected:
            atoms = int(_LOOP.search(log, at).group(4))
            curve.append((atoms, total))
    return {
        "wall_s": run["wall_time_s"],
        "returncode": run["returncode"],
        "loop_s": sum(t for _, t, _ in loops),
        "insertion_loop_s": sum(t for at, t, _ in loops if at < cut),
        "settling_loop_s": sum(t for at, t, _ in loops if at >= cut),
        "steps": sum(s for _, _, s in loops),
        "sections_s": sections,
        "inserted": int(injected.group(1)) if injected else (curve[-1][0] if curve else 0),
        "insertion_curve": curve,
        "settle_rule": settled.group(1) if settled else (
            "step limit" if run["returncode"] == 3 else run.get("status", "unknown")  # e.g. interrupted
        ),
        "simulated_s": float(settled.group(3)) if settled else run.get("final_time_s"),
        "settled": bool(settled),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--N", type=int, nargs="+", default=[1000, 4000, 16000, 64000])
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--models", nargs="+", default=list(MODELS), choices=list(MODELS))
    parser.add_argument("--H-rp", type=float, default=80.0, help="injection height in r_p (default 80)")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--fraction", type=float, default=1.0,
                        help="stop once this fraction of the spheres is in, for N >= --fraction-from")
    parser.add_argument("--fraction-from", type=int, default=0, help="N from which --fraction applies (0: all)")
    parser.add_argument("--keep", type=Path, default=None, help="keep the run folders under this folder")
    parser.add_argument("--collect", type=Path, nargs="+", default=None, metavar="DIR",
                        help="run nothing: summarise the run folders N<n>-<model>-np<p>-r<k> under these folders "
                             "(what --keep leaves, or an adpack run folder renamed so)")  # fmt: skip
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_deposition_scaling.json")
    parser.add_argument("--figure", type=Path, default=REPO / "docs" / "figures" / "deposition_scaling.png")
    args = parser.parse_args()
    if not ADPACK.exists():
        raise SystemExit(f"{ADPACK} missing: run bash scripts/setup.sh first")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")

    if args.collect:
        collect(args)
        return
    meta = metadata(args.repeats, H_rp=args.H_rp, fraction=args.fraction, fraction_from=args.fraction_from)
    configs = [(n, model, p) for n in args.N for model in args.models for p in args.ranks]
    work = Path(tempfile.mkdtemp(prefix="adpack-scaling-")) if args.keep is None else args.keep
    work.mkdir(parents=True, exist_ok=True)
    limits = {}
    for n, model, _ in configs:
        partial = args.fraction < 1.0 and n >= args.fraction_from
        if partial and (n, model) not in limits:
            limits[(n, model)] = step_limit(n, model, args.H_rp, args.fraction, work, env)
    results: dict[str, list[dict]] = {}
    for repeat in range(args.repeats):
        sample_load(meta)
        for n, model, p in rotated(configs, repeat):
            key = f"N{n}-{model}-np{p}"
            folder = work / f"{key}-r{repeat}"
            arguments = [*scene_arguments(n, model, args.H_rp), "--np", str(p)]
            if (n, model) in limits:
                arguments += ["--max_steps", str(limits[(n, model)])]
            print(f"repeat {repeat + 1}/{args.repeats}: {key} ...", flush=True)
            done = _adpack(arguments, folder, env)
            if done.returncode not in (0, 3):
                raise SystemExit(f"{key}: adpack run failed ({done.returncode}): {done.stderr[-800:]}")
            row = parse_run(folder)
            row["partial"] = (n, model) in limits
            results.setdefault(key, []).append(row)
            print(f"  {row['wall_s']:.1f} s wall, {row['wall_s'] / n * 1e3:.2f} ms per sphere, "
                  f"ended by {row['settle_rule']}", flush=True)  # fmt: skip
            if args.keep is None:
                shutil.rmtree(folder, ignore_errors=True)
    meta = finish_metadata(meta)
    summary = summarise(results, configs, args.fraction)
    write_json(args.json, meta, {"runs": results, "summary": summary})
    print(table(summary, args.N))
    print(load_summary(meta))
    figure(summary, args.figure)


def loop_time_at(curve: list[tuple[int, float]], spheres: float) -> float | None:
    """Loop time until a number of spheres is in, interpolated linearly between the chunk ends of the insertion."""
    previous = (0, 0.0)
    for atoms, seconds in curve:
        if atoms >= spheres:
            span = atoms - previous[0]
            weight = (spheres - previous[0]) / span if span > 0 else 1.0
            return previous[1] + weight * (seconds - previous[1])
        previous = (atoms, seconds)
    return None


_FOLDER = re.compile(r"^N(\d+)-(\w+)-np(\d+)-r(\d+)$")


def collect(args: argparse.Namespace) -> None:
    """Summarise kept run folders (several benchmark invocations, or a run made by hand) into one table."""
    meta = metadata(0, H_rp=args.H_rp, fraction=args.fraction, collected=[str(d.name) for d in args.collect])
    results: dict[str, list[dict]] = {}
    configs = []
    for parent in args.collect:
        for folder in sorted(parent.iterdir()):
            match = _FOLDER.match(folder.name)
            if not match or not (folder / "run.json").exists():
                continue
            n, model, p = int(match.group(1)), match.group(2), int(match.group(3))
            row = parse_run(folder)
            row["partial"] = row["settled"] is False
            results.setdefault(f"N{n}-{model}-np{p}", []).append(row)
            if (n, model, p) not in configs:
                configs.append((n, model, p))
    if not configs:
        raise SystemExit(f"no run folders N<n>-<model>-np<p>-r<k> under {', '.join(map(str, args.collect))}")
    configs.sort()
    meta = finish_metadata(meta)
    summary = summarise(results, configs, args.fraction)
    write_json(args.json, meta, {"runs": results, "summary": summary})
    print(table(summary, sorted({n for n, _, _ in configs})))
    figure(summary, args.figure)


def summarise(results: dict[str, list[dict]], configs, fraction: float = 1.0) -> dict[str, dict]:
    """Medians over the repeats of each configuration; with fraction < 1 also the loop time per sphere until
    that fraction of the spheres is in (every size, full runs included, so that the sizes compare at the same
    stage of the bed)."""
    out = {}
    for n, model, p in configs:
        rows = results[f"N{n}-{model}-np{p}"]

        def median(name: str) -> float:
            return statistics.median(r[name] for r in rows)

        sections = {s: statistics.median(r["sections_s"][s] for r in rows) for s in SECTIONS}
        loop = median("loop_s")
        at_fraction = [loop_time_at(r["insertion_curve"], fraction * n) for r in rows]
        known = [t for t in at_fraction if t is not None]
        fraction_ms = statistics.median(known) / (fraction * n) * 1e3 if fraction < 1.0 and known else None
        out[f"N{n}-{model}-np{p}"] = {
            "N": n, "model": model, "ranks": p, "repeats": len(rows), "partial": rows[0]["partial"],
            "wall_s": median("wall_s"), "wall_ms_per_sphere": median("wall_s") / n * 1e3,
            "insertion_ms_per_sphere": median("insertion_loop_s") / (rows[0]["inserted"] or n) * 1e3,
            "fraction": fraction if fraction < 1.0 else None, "fraction_ms_per_sphere": fraction_ms,
            "insertion_complete": rows[0]["inserted"] == n,
            "settling_s": median("settling_loop_s"), "steps": median("steps"),
            "shares": {s: sections[s] / loop if loop > 0 else None for s in SECTIONS},
            "settle_rules": [r["settle_rule"] for r in rows],
        }  # fmt: skip
    for key, row in out.items():
        one_rank = out.get(key.replace(f"np{row['ranks']}", "np1"))
        row["speedup_vs_1_rank"] = one_rank["wall_s"] / row["wall_s"] if one_rank and row["ranks"] > 1 else None
    return out


def table(summary: dict[str, dict], sizes: list[int]) -> str:
    fractions = {row["fraction"] for row in summary.values() if row["fraction"]}
    head = f"ms/sphere to {fractions.pop():g} N" if fractions else "ms/sphere to F N"
    lines = ["| N | L/r_p | model | ranks | wall time | ms per sphere | insertion ms/sphere | " + head + " | settling | "
             "2-rank speed-up | Pair / Neigh / Comm / Modify / Other | ended by |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for row in sorted(summary.values(), key=lambda r: (r["model"], r["ranks"], r["N"])):
        shares = " / ".join(f"{100 * (row['shares'][s] or 0):.0f}" for s in ("Pair", "Neigh", "Comm", "Modify", "Other"))
        speedup = f"{row['speedup_vs_1_rank']:.2f}" if row["speedup_vs_1_rank"] else "–"
        wall = f"{row['wall_s']:.0f} s" + (" (partial)" if row["partial"] else "")
        to_fraction = f"{row['fraction_ms_per_sphere']:.2f}" if row["fraction_ms_per_sphere"] else "–"
        per_sphere = "–" if row["partial"] else f"{row['wall_ms_per_sphere']:.2f}"
        lines.append(
            f"| {row['N']} | {side_rp(row['N']):.0f} | {row['model']} | {row['ranks']} | {wall} | "
            f"{per_sphere} | {row['insertion_ms_per_sphere']:.2f} | {to_fraction} | {row['settling_s']:.0f} s | "
            f"{speedup} | {shares} % | {', '.join(str(r) for r in row['settle_rules'])} |"
        )
    return "\n".join(lines)


def figure(summary: dict[str, dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    groups: dict[tuple[str, int], list[dict]] = {}
    for row in summary.values():
        groups.setdefault((row["model"], row["ranks"]), []).append(row)
    for (model, ranks), rows in sorted(groups.items()):
        rows.sort(key=lambda r: r["N"])
        ns = [r["N"] for r in rows]
        whole = [r["wall_ms_per_sphere"] if not r["partial"] else math.nan for r in rows]
        staged = [r["fraction_ms_per_sphere"] for r in rows]
        complete = [r for r in rows if r.get("insertion_complete")]
        label = f"{model}, {ranks} rank{'s' if ranks > 1 else ''}"
        if all(math.isnan(v) for v in whole):  # only partial runs: no whole-run line, the colour still set
            line = ax.plot([], [], "o-")[0]
        else:
            line = ax.plot(ns, whole, "o-", label=f"{label}: whole run")[0]
        if complete:
            ax.plot([r["N"] for r in complete], [r["insertion_ms_per_sphere"] for r in complete], "^:",
                    color=line.get_color(), label=f"{label}: whole insertion")  # fmt: skip
        if all(v is not None for v in staged):
            ax.plot(ns, staged, "s--", color=line.get_color(), mfc="none",
                    label=f"{label}: insertion up to {rows[0]['fraction']:g} N")  # fmt: skip
        else:
            insertion = [r["insertion_ms_per_sphere"] for r in rows]
            ax.plot(ns, insertion, "s--", color=line.get_color(), mfc="none", label=f"{label}: insertion phase")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres N (plane side L = 20 r_p (N/1000)^1/2, bed height fixed)")
    ax.set_ylabel("wall time per sphere [ms]")
    ax.set_title("Deposition cost against size (Table I row a, Ad = 48)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    print(f"wrote {path.resolve().relative_to(REPO) if path.resolve().is_relative_to(REPO) else path}")


if __name__ == "__main__":
    sys.exit(main())
