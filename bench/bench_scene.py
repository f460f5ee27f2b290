"""What accuracy costs in time at the scale of a packing: the levers of a deposition, alone and combined.

For each case (Table I's rows a, b, c and Table III e on their triples; the Ad = 48 and Ad = 0.96 scenes of
the N = 300 table of 16 Dec 2026) and each setting (the physical model; the shipped defaults; reduced
stiffness λ, with either similarity; faster injection; a larger time-step factor, with either contact
integrator; combinations) it runs the deposition deck over the same seeds, analyses every packing (φ in the
slab, geometric Z in the slab, P(f) exponents θ and β of the normal forces) and reports mean ± standard error
over seeds, the median wall time and the speed-up against the physical model of the same case, measured in
the same invocation with the runs of all settings interleaved (seed by seed), ``--jobs`` single-rank runs at
a time.

A setting is called *safe* when both its mean φ and its mean Z differ from the physical model's by no more
than the physical model's seed-to-seed standard deviation. ``shipped`` passes no parameter: the deck's own
rules (``stiffness_scale auto``, ``dt_factor auto``, ``events step``, clearance 1) decide, as for a user.

    .venv/bin/python bench/bench_scene.py [--N 1000] [--seeds 3] [--jobs 2] [--out bench/scene-runs]
        [--cases a b c e] [--settings physical shipped lambda0.01 ...] [--report docs/accuracy_cost.md]

Runs already finished in ``--out`` are reused (their wall time too), so an interrupted benchmark resumes.
It writes ``<out>/bench_scene.json`` and ``--json`` (default ``bench/results_scene_N<N>.json``; every run,
with git revision, host, load, LAMMPS version and date), the table between the markers of ``--report``, and
the figure ``docs/figures/accuracy_cost.png`` (error in units of the physical model's sd against wall time,
one point per setting, the shipped defaults marked). ``--from-json FILE`` runs nothing and redraws the table
and the figure from such a results file (``bench/results_scene_N300.json`` is the one of 16 Dec 2026).
"""

from __future__ import annotations

import argparse
import concurrent.futures as futures
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "postprocess"))

from adpack.pipeline import AnalysisOptions, analyse_run  # noqa: E402
from adpack.report import analysis_summary  # noqa: E402
from adpack.scenes import injection_speed_for  # noqa: E402
from lammps_timing import git_revision, lammps_version  # noqa: E402

BEGIN_MARK = "<!-- bench_scene:begin -->"
END_MARK = "<!-- bench_scene:end -->"


@dataclass(frozen=True)
class Case:
    """A deposition scene: particle radius [m], work of adhesion [J/m^2], adhesion number."""

    name: str
    rp: float
    w: float
    Ad: float
    speed: float | None = None  # the case's U0 where it is given as a triple (else from Ad, w and rp)

    @property
    def U0(self) -> float:
        return self.speed if self.speed is not None else injection_speed_for(self.Ad, self.w, 2500.0, self.rp)


@dataclass(frozen=True)
class Setting:
    """A set of deck parameters that trade accuracy for speed."""

    name: str
    params: dict[str, str]
    label: str


CASES = {
    # Table I's rows (= Table III a, b, c) and Table III e on the likely triples (docs/reproduction.md):
    # U0 0.5 m/s, w 30 mJ/m^2, rp 1, 5, 10, 50 µm
    "a": Case("a", 1e-6, 0.03, 48.0, 0.5),
    "b": Case("b", 5e-6, 0.03, 9.6, 0.5),
    "c": Case("c", 10e-6, 0.03, 4.8, 0.5),
    "e": Case("e", 50e-6, 0.03, 0.96, 0.5),
    # the N = 300 table of 16 Dec 2026 (bench/results_scene_N300.json): Ad 48 and 0.96 at rp 1 µm by the speed
    "ad48": Case("ad48", 1e-6, 0.03, 48.0),   # rp 1 µm, U0 0.5 m/s, w 30 mJ/m^2
    "ad096": Case("ad096", 1e-6, 0.03, 0.96),  # U0 = 3.536 m/s
}
DEFAULT_CASES = ("a", "b", "c", "e")
#: the levers one at a time and the shipped combination (issue 28 item 4)
DEFAULT_SETTINGS = ("physical", "shipped", "lambda0.01", "lambda0.1imp", "dt0.05", "dt0.1exact", "clear0.5")

PHYSICAL = {"stiffness_scale": "1", "insert_clearance": "1", "dt_factor": "0.02", "events": "step"}


def _setting(name: str, label: str, **changes: str) -> Setting:
    return Setting(name, {**PHYSICAL, **changes}, label)


SETTINGS = {s.name: s for s in [
    _setting("physical", "physical model (λ = 1, clearance 1, dt_factor 0.02)"),
    # the deck's own rules decide: what a user gets
    Setting("shipped", {}, "shipped defaults (auto λ and dt_factor)"),
    # the impact similarity (docs/reduced_stiffness.md): the reduced model meant for bouncing impacts
    _setting("lambda0.1imp", "λ = 0.1, impact similarity", stiffness_scale="0.1", stiffness_similarity="impact"),
    # events exact buys a longer step at equal accuracy (docs/accuracy_cost.md): its lever is dt_factor
    _setting("dt0.1exact", "dt_factor 0.1, events exact", dt_factor="0.1", events="exact"),
    _setting("dt0.1", "dt_factor 0.1", dt_factor="0.1"),
    _setting("lambda0.1", "λ = 0.1", stiffness_scale="0.1"),
    _setting("lambda0.01", "λ = 0.01", stiffness_scale="0.01"),
    _setting("lambda0.001", "λ = 0.001", stiffness_scale="0.001"),
    _setting("clear0.5", "injection clearance 0.5", insert_clearance="0.5"),
    _setting("clear0.25", "injection clearance 0.25", insert_clearance="0.25"),
    _setting("dt0.05", "dt_factor 0.05", dt_factor="0.05"),
    # the contact integrator that resolves onset and break inside the step (physics.md §3.1, (4.5))
    _setting("exact", "events exact", events="exact"),
    _setting("dt0.05exact", "dt_factor 0.05, events exact", dt_factor="0.05", events="exact"),
    _setting("l0.01c0.25", "λ = 0.01, clearance 0.25", stiffness_scale="0.01", insert_clearance="0.25"),
    _setting("l0.001c0.25", "λ = 0.001, clearance 0.25", stiffness_scale="0.001", insert_clearance="0.25"),
    _setting("l0.01c0.25dt0.05", "λ = 0.01, clearance 0.25, dt_factor 0.05", stiffness_scale="0.01",
             insert_clearance="0.25", dt_factor="0.05"),
]}


@dataclass
class RunRecord:
    """One finished run and its observables."""

    case: str
    setting: str
    seed: int
    folder: str
    wall_s: float
    steps: int
    returncode: int
    phi: float | None = None
    Z: float | None = None
    theta: float | None = None
    beta: float | None = None
    extra: dict = field(default_factory=dict)


def seeds_for(count: int) -> list[int]:
    """The deck seeds, the same for every case and setting (common random numbers)."""
    return [11 + 7919 * k for k in range(count)]


def run_folder(out: Path, case: Case, setting: Setting, seed: int) -> Path:
    return out / case.name / setting.name / f"seed-{seed}"


def launch(folder: Path, case: Case, setting: Setting, seed: int, N: int) -> None:
    """Run one deposition with ``adpack run`` (one rank) into ``folder`` unless it is already finished."""
    if (folder / "run.json").is_file() and json.loads((folder / "run.json").read_text())["returncode"] == 0:
        return
    if folder.exists():  # an interrupted run: keep it aside, never delete results silently
        folder.rename(folder.with_name(folder.name + f".failed-{int(time.time())}"))
    folder.parent.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", "adpack.cli", "run", "deposition", "--out", str(folder),
               "--N", str(N), "--rp", repr(case.rp), "--w", repr(case.w), "--U0", f"{case.U0:.12g}",
               "--seed", str(seed)]
    for name, value in setting.params.items():
        command += [f"--{name}", value]
    env = dict(os.environ, PYTHONPATH=str(REPO / "postprocess"))
    log = folder.parent / f"seed-{seed}.out"
    with open(log, "w") as stream:
        subprocess.run(command, cwd=REPO, env=env, stdout=stream, stderr=subprocess.STDOUT, check=False)


def analyse(folder: Path, case: Case, setting: Setting, seed: int) -> RunRecord:
    """Read run.json and analyse the final dumps (cached in analysis_bench.json)."""
    run = json.loads((folder / "run.json").read_text())
    record = RunRecord(case.name, setting.name, seed, str(folder.relative_to(folder.parents[2])),
                       float(run["wall_time_s"]), int(run.get("final_step") or 0), int(run["returncode"]))
    if record.returncode != 0:
        return record
    cache = folder / "analysis_bench.json"
    if cache.is_file():
        summary = json.loads(cache.read_text())
    else:
        params = json.loads((folder / "params.json").read_text())
        result = analyse_run(folder / "final_atoms.dump", folder / "final_contacts.dump", params,
                             AnalysisOptions(n_bootstrap=0))
        full = analysis_summary(result)
        summary = {key: full.get(key) for key in
                   ("phi_slab", "Z_geometric_mean", "fn_theta", "fn_beta", "h", "Z_network_mean")}
        cache.write_text(json.dumps(summary, indent=1))
    record.phi, record.Z = summary["phi_slab"], summary["Z_geometric_mean"]
    record.theta, record.beta = summary["fn_theta"], summary["fn_beta"]
    record.extra = {"h": summary["h"], "Z_network_mean": summary["Z_network_mean"]}
    return record


def case_title(case: Case) -> str:
    """The table's and the figure's name of a case: its letter, Ad and radius (the N = 300 cases: Ad only)."""
    if case.speed is None:
        return f"Ad = {case.Ad:g}"
    return f"{case.name}: Ad = {case.Ad:g}, r_p = {case.rp * 1e6:g} µm"


def mean_se(values: list[float | None]) -> tuple[float, float, float]:
    """Mean, standard error and sample standard deviation (NaN where undefined)."""
    data = [v for v in values if v is not None and math.isfinite(v)]
    if not data:
        return math.nan, math.nan, math.nan
    if len(data) == 1:
        return data[0], math.nan, math.nan
    sd = statistics.stdev(data)
    return statistics.fmean(data), sd / math.sqrt(len(data)), sd


def table(records: list[RunRecord], cases: list[Case], settings: list[Setting], N: int, n_seeds: int) -> str:
    """The markdown table of the report."""
    lines = [f"N = {N}, {n_seeds} seeds per row (mean ± standard error); wall = median wall time of one run "
             "(1 rank); speed-up = physical median / setting median, same case, same invocation; "
             "safe = |Δφ| and |ΔZ| ≤ the physical model's seed-to-seed standard deviation.", "",
             "| case | setting | φ | Z | θ (normal) | β (normal) | wall s | speed-up | Δφ / sd | ΔZ / sd | safe |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for case in cases:
        by_setting = {s.name: [r for r in records if r.case == case.name and r.setting == s.name
                               and r.returncode == 0] for s in settings}
        phys = by_setting.get("physical", [])
        phi0, _, phi_sd = mean_se([r.phi for r in phys])
        z0, _, z_sd = mean_se([r.Z for r in phys])
        wall0 = statistics.median([r.wall_s for r in phys]) if phys else math.nan
        for s in settings:
            rs = by_setting[s.name]
            if not rs:
                continue
            phi, phi_se, _ = mean_se([r.phi for r in rs])
            z, z_se, _ = mean_se([r.Z for r in rs])
            th, th_se, _ = mean_se([r.theta for r in rs])
            be, be_se, _ = mean_se([r.beta for r in rs])
            wall = statistics.median([r.wall_s for r in rs])
            dphi, dz = (phi - phi0) / phi_sd, (z - z0) / z_sd
            safe = "yes" if abs(dphi) <= 1 and abs(dz) <= 1 else "no"
            if s.name == "physical":
                safe = "—"
            lines.append(f"| {case_title(case)} | {s.label} | {phi:.4f} ± {phi_se:.4f} | {z:.3f} ± {z_se:.3f} | "
                         f"{th:.2f} ± {th_se:.2f} | {be:.2f} ± {be_se:.2f} | {wall:.1f} | {wall0 / wall:.2f} | "
                         f"{dphi:+.2f} | {dz:+.2f} | {safe} |")
    return "\n".join(lines)


def figure(records: list[RunRecord], cases: list[Case], settings: list[Setting], path: Path) -> None:
    """Error against cost: max(|Δφ|, |ΔZ|) in units of the physical model's seed-to-seed sd against the median
    wall time of a run, one point per setting (the physical model at zero), the shipped defaults marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    fig, axes = plt.subplots(1, len(cases), figsize=(4.6 * len(cases), 4.2), squeeze=False)
    for ax, case in zip(axes[0], cases):
        phys = [r for r in records if r.case == case.name and r.setting == "physical" and r.returncode == 0]
        if not phys:
            continue
        phi0, _, phi_sd = mean_se([r.phi for r in phys])
        z0, _, z_sd = mean_se([r.Z for r in phys])
        for s in settings:
            rs = [r for r in records if r.case == case.name and r.setting == s.name and r.returncode == 0]
            if not rs:
                continue
            phi, _, _ = mean_se([r.phi for r in rs])
            z, _, _ = mean_se([r.Z for r in rs])
            dev = max(abs(phi - phi0) / phi_sd, abs(z - z0) / z_sd)
            wall = statistics.median([r.wall_s for r in rs])
            shipped = s.name == "shipped"
            ax.scatter(wall, dev, s=90 if shipped else 30, marker="*" if shipped else "o",
                       color="C3" if shipped else "C0", zorder=3,
                       label="shipped defaults" if shipped else None)
            ax.annotate(s.label, (wall, dev), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.axhline(1.0, color="k", lw=0.8, ls="--", label="1 sd: safe at or below")
        ax.legend(fontsize=7, loc="best")
        ax.margins(x=0.25, y=0.08)  # room for the annotations of the outer points
        ax.set_xscale("log")
        ax.xaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.set_xlabel("median wall time of one run [s] (1 rank)")
        ax.set_ylabel("max(|Δφ|, |ΔZ|) / physical seed-to-seed sd")
        n = phys[0].extra.get("N", "")
        ax.set_title(f"{case_title(case)}" + (f", N = {n}" if n else "") + f"\nphysical: φ {phi0:.3f}, Z {z0:.2f}",
                     fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)


def write_report(report: Path, text: str) -> None:
    """Replace the text between the markers of ``report`` (append the markers if absent), atomically."""
    old = report.read_text() if report.exists() else ""
    block = f"{BEGIN_MARK}\n{text}\n{END_MARK}"
    if BEGIN_MARK in old and END_MARK in old:
        new = old[:old.index(BEGIN_MARK)] + block + old[old.index(END_MARK) + len(END_MARK):]
    else:
        new = old + ("\n" if old and not old.endswith("\n") else "") + block + "\n"
    tmp = report.with_suffix(".tmp")
    tmp.write_text(new)
    os.replace(tmp, report)


def redraw(results: Path, figure_path: Path, report: Path | None) -> None:
    """The table and the figure of an earlier invocation, from its results file alone (no run is started)."""
    if not results.is_file():
        raise SystemExit(f"--from-json {results}: file not found")
    data = json.loads(results.read_text())
    meta, runs = data["meta"], data["runs"]
    records = [RunRecord(**run) for run in runs]
    cases = [CASES[name] for name in meta["cases"] if name in CASES]
    settings = [SETTINGS[name] for name in meta["settings"] if name in SETTINGS]
    n_seeds = len({r.seed for r in records})
    header = (f"`{meta['command']}` — {meta['date']}, git {meta['git']}, LAMMPS {meta['lammps']}, "
              f"{meta['cpus']} cores, {meta['jobs']} runs at a time, load average {meta['load_before'][0]:.1f} "
              f"before and {meta['load_after'][0]:.1f} after.\n")
    text = table(records, cases, settings, meta["N"], n_seeds)
    print(header)
    print(text)
    if report is not None:
        write_report(report, header + "\n" + text)
    figure(records, cases, settings, figure_path)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--N", type=int, default=1000)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, default=REPO / "bench" / "scene-runs")
    parser.add_argument("--cases", nargs="+", default=list(DEFAULT_CASES), choices=list(CASES))
    parser.add_argument("--settings", nargs="+", default=list(DEFAULT_SETTINGS), choices=list(SETTINGS))
    parser.add_argument("--report", type=Path, default=None, help="markdown file whose marked block gets the table")
    parser.add_argument("--figure", type=Path, default=REPO / "docs" / "figures" / "accuracy_cost.png")
    parser.add_argument("--json", type=Path, default=None,
                        help="results file (default bench/results_scene_N<N>.json)")
    parser.add_argument("--from-json", type=Path, default=None, metavar="JSON",
                        help="run nothing: print the table and draw --figure from the runs recorded in JSON "
                        "(a results file of an earlier invocation, e.g. bench/results_scene_N300.json)")
    args = parser.parse_args()
    if args.from_json is not None:
        redraw(args.from_json, args.figure, args.report)
        return
    if args.json is None:
        args.json = REPO / "bench" / f"results_scene_N{args.N}.json"
    if "physical" not in args.settings:
        args.settings = ["physical", *args.settings]
    cases = [CASES[c] for c in args.cases]
    settings = [SETTINGS[s] for s in args.settings]
    seeds = seeds_for(args.seeds)
    out = args.out.resolve() / f"N{args.N}"
    jobs = [(case, setting, seed) for seed in seeds for case in cases for setting in settings]
    load_before = os.getloadavg()
    started = time.time()
    with futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        pending = {pool.submit(launch, run_folder(out, c, s, k), c, s, k, args.N): (c, s, k) for c, s, k in jobs}
        for done, future in enumerate(futures.as_completed(pending), 1):
            c, s, k = pending[future]
            future.result()
            print(f"[{done}/{len(jobs)}] {c.name} {s.name} seed {k} ({time.time() - started:.0f} s)", flush=True)
    records = []
    for c, s, k in jobs:
        record = analyse(run_folder(out, c, s, k), c, s, k)
        record.extra["N"] = args.N
        records.append(record)
    text = table(records, cases, settings, args.N, len(seeds))
    meta = {"git": git_revision(), "host": platform.node(), "cpus": os.cpu_count(),
            "lammps": lammps_version(REPO / "build" / "lmp"),
            "load_before": load_before, "load_after": os.getloadavg(), "jobs": args.jobs, "N": args.N,
            # the command as typed, with the run folder written as OUT (no machine paths in reports)
            "command": " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]).replace(str(args.out), "OUT"),
            "date": time.strftime("%Y-%m-%d %H:%M"), "repeats": len(seeds), "settings": {s.name: s.params for s in settings},
            "cases": {c.name: {**asdict(c), "U0": c.U0} for c in cases}}
    summary = json.dumps({"meta": meta, "runs": [asdict(r) for r in records]}, indent=1)
    (out / "bench_scene.json").write_text(summary)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(summary)
    header = (f"`{meta['command']}` — {meta['date']}, git {meta['git']}, LAMMPS {meta['lammps']}, "
              f"{meta['cpus']} cores, {args.jobs} runs at a time, load average {load_before[0]:.1f} before and "
              f"{meta['load_after'][0]:.1f} after.\n")
    print(header)
    print(text)
    if args.report is not None:
        write_report(args.report, header + "\n" + text)
    figure(records, cases, settings, args.figure)


if __name__ == "__main__":
    main()
