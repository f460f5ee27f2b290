"""What accuracy costs: the time-step knob ``dt_factor`` against the error of the observables, for both
contact integrators (pair style keyword ``events step|exact``, physics.md (3.3)-(3.5), (4.5)).

For each integrator and dt_factor (dt = dt_factor * min(t_c, T0, 10 T_R), inputs/model.lmp) it runs the decks
and reports the relative error of:
- e_n(4v*): the effective restitution of an adhesive head-on impact at V = 4 v* (e = 0.7), against its mean
  over the same phases with events exact at a quarter of the finest dt_factor (the law's value to ~1e-5);
- e_n(2v*): the same at V = 2 v* without damping (e = 1), against the oracle of physics.md (9.1),
  e_n² = 1 - 2 · 0.935503 (v*/V)²: only the events at touch and break err there (with e = 0.7, 2 v* sticks);
- e(w=0): the restitution of a w = 0 head-on impact (e = 0.7, V = 0.5 m/s) against e (9.7);
- V_cr: the critical sticking velocity (e = 0.7, head-on), by bisection on V to 1e-5 of itself, against its
  value with events exact at a quarter of the finest dt_factor (checked against the oracle 3.3628 v* of
  physics.md 9.3, whose four digits hold it to 1.5e-5);
- spin: the spin omega_z of sphere 1 after an oblique impact (b = 0.5, V = 6 v*, e = 0.7, every effect), against
  its phase mean with events exact at a quarter of the finest dt_factor;
- F_min and the break point of a quasi-static pull-off (limited by the pulling speed, not by the step);
- the cost: time steps of the adhesive collision run and its wall time.
Every impact is repeated from ``--phases`` initial gaps that put the first touch at spread points of a step
(a golden-ratio sequence; ``--vcr-phases`` for the bisection), and the mean and the largest error over them
are reported: a force that jumps at an event makes one impact's error depend on where in its step the event
fell. For each observable and integrator the slope of log(mean error) against log(dt_factor) is fitted by
least squares over all factors: the measured order of the integrator.

    .venv/bin/python bench/bench_accuracy.py [--factors 0.005 0.01 0.02 0.05 0.1 0.2] [--events step exact]
        [--phases 12] [--vcr-phases 4] [--json bench/results_accuracy.json] [--figure docs/figures/accuracy_order.png]

Writes --json (the rows, references, slopes, git revision, host, LAMMPS version, date and load average) and
--figure (log-log, one panel per observable, both integrators, fitted slopes in the legends).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from lammps_timing import LMP, PLUGIN, REPO, finish_metadata, load_summary, metadata, sample_load, write_json

BASE_GAP = 0.01  # collision.lmp's default initial surface gap / (r1 + r2)
#: width of the initial gaps [/(r1 + r2)]: 1e-8 m of travel for 1 um spheres, many steps of the impact at any
#: dt_factor here, so the first touch falls at well-spread points of a step
GAP_SPAN = 0.005
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
HYSTERESIS = 0.935503  # physics.md (9.1): the undamped cycle's loss in F_C delta_C
V_CR_RATIO = 3.3628  # physics.md 9.3: V_cr / v* at e = 0.7 with alpha_exact (4.4), break at -delta_C
V_CR_BRACKET = (2.5, 4.5)  # V / v*: sticks at the low end, bounces at the high end, for every step here
V_CR_HALVINGS = 17  # bracket width 2 v* / 2^17 = 1.5e-5 v*: the midpoint is within 2.3e-6 of V_cr

OBSERVABLES = {
    "en_4vstar": "e_n(4v*), e = 0.7",
    "en_2vstar": "e_n(2v*), e = 1",
    "e_w0": "e(w=0), e = 0.7",
    "v_cr": "V_cr, e = 0.7",
    "spin": "spin, b = 0.5, 6 v*",
}


def phase_gaps(count: int) -> list[float]:
    """Initial gaps whose first touches fall at spread points of a step (a golden-ratio sequence)."""
    return [BASE_GAP + GAP_SPAN * ((k * GOLDEN) % 1.0) for k in range(count)]


@dataclass
class DeckRun:
    """One run of a deck: its result.json and params.json, wall seconds and total steps."""

    result: dict
    params: dict
    wall: float
    steps: int


def run_deck(deck: str, variables: dict[str, object]) -> DeckRun:
    """Run inputs/<deck> in a scratch folder with ``-var`` assignments; stop with the run's ERROR lines."""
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
            errors = [line for line in log.splitlines() if "ERROR" in line]
            raise RuntimeError(f"{deck} {variables}: " + "\n".join(errors))
        result = json.loads((Path(work) / "result.json").read_text())
        params = json.loads((Path(work) / "params.json").read_text())
    steps = sum(int(n) for n in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log))
    return DeckRun(result, params, wall, steps)


def collision(events: str, factor: float, gap: float, **variables: object) -> DeckRun:
    """inputs/collision.lmp with this integrator, dt_factor and initial gap."""
    return run_deck("collision.lmp", {"events": events, "dt_factor": factor, "gap": gap, **variables})


def v_star(events: str, factor: float) -> float:
    """v* of the decks' material (params.json of a short run)."""
    return float(collision(events, factor, BASE_GAP, V=0.5).params["v_star"])


def sticking_ratio(events: str, factor: float, gap: float, unit: float) -> float:
    """V_cr / v* of one phase, by bisection on V over :data:`V_CR_BRACKET`."""
    low, high = V_CR_BRACKET
    for _ in range(V_CR_HALVINGS):
        middle = 0.5 * (low + high)
        if collision(events, factor, gap, V=middle * unit).result["stuck"]:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)


def oblique_spin(events: str, factor: float, gap: float, unit: float) -> float:
    """omega_z of sphere 1 after the oblique impact (b = 0.5, V = 6 v*) [rad/s]."""
    return float(collision(events, factor, gap, V=6.0 * unit, b=0.5).result["omega1_final"][2])


@dataclass
class Row:
    """The errors of one integrator at one dt_factor: per observable the errors over the phases."""

    events: str
    factor: float
    errors: dict[str, list[float]] = field(default_factory=dict)
    signed_4vstar: list[float] = field(default_factory=list)
    pulloff_peak_error: float = math.nan
    break_point_error: float = math.nan
    collision_steps: int = 0
    collision_wall_seconds: float = 0.0

    def mean(self, key: str) -> float:
        return sum(self.errors[key]) / len(self.errors[key])

    def largest(self, key: str) -> float:
        return max(self.errors[key])

    def as_json(self) -> dict:
        entry: dict[str, object] = {"events": self.events, "dt_factor": self.factor}
        for key in OBSERVABLES:
            entry[f"{key}_error"] = self.mean(key)
            entry[f"{key}_error_max"] = self.largest(key)
        entry.update({"en_4vstar_bias": sum(self.signed_4vstar) / len(self.signed_4vstar),
                      "pulloff_peak_error": self.pulloff_peak_error, "break_point_error": self.break_point_error,
                      "collision_steps": self.collision_steps, "collision_wall_seconds": self.collision_wall_seconds})
        return entry


@dataclass
class References:
    """What the errors are measured against."""

    unit: float  # v* [m/s]
    en_4vstar: float
    en_2vstar: float
    spin: float
    v_cr_ratio: float
    reference_factor: float


def references(factor: float, gaps: list[float], vcr_gaps: list[float]) -> References:
    """The law's values at a quarter of the finest step with events exact, averaged over the phases, and the
    oracle of (9.1) at the decks' own v*."""
    unit = v_star("exact", factor)
    en4 = [collision("exact", factor, gap, V=4.0 * unit).result["e_n"] for gap in gaps]
    spin = [oblique_spin("exact", factor, gap, unit) for gap in gaps]
    v_cr = [sticking_ratio("exact", factor, gap, unit) for gap in vcr_gaps]
    return References(unit=unit, en_4vstar=sum(en4) / len(en4), en_2vstar=math.sqrt(1.0 - 2.0 * HYSTERESIS / 4.0),
                      spin=sum(spin) / len(spin), v_cr_ratio=sum(v_cr) / len(v_cr), reference_factor=factor)


def measure(events: str, factor: float, gaps: list[float], vcr_gaps: list[float], ref: References) -> Row:
    """Every observable of one integrator at one dt_factor."""
    row = Row(events, factor, {key: [] for key in OBSERVABLES})
    unit = ref.unit
    for gap in gaps:
        adhesive = collision(events, factor, gap, V=4.0 * unit)
        en = adhesive.result["e_n"]
        row.signed_4vstar.append((en - ref.en_4vstar) / ref.en_4vstar)
        row.errors["en_4vstar"].append(abs(row.signed_4vstar[-1]))
        row.collision_steps, row.collision_wall_seconds = adhesive.steps, adhesive.wall
        undamped = collision(events, factor, gap, V=2.0 * unit, e=1)
        row.errors["en_2vstar"].append(abs(undamped.result["e_n"] - ref.en_2vstar) / ref.en_2vstar)
        elastic = collision(events, factor, gap, w=0, adhesion="off", V=0.5, t_max_factor=5)
        row.errors["e_w0"].append(abs(elastic.result["e_n"] - 0.7) / 0.7)
        row.errors["spin"].append(abs(oblique_spin(events, factor, gap, unit) - ref.spin) / abs(ref.spin))
    for gap in vcr_gaps:
        row.errors["v_cr"].append(abs(sticking_ratio(events, factor, gap, unit) - ref.v_cr_ratio) / ref.v_cr_ratio)
    pull = run_deck("pulloff.lmp", {"dt_factor": factor, "events": events}).result
    row.pulloff_peak_error = pull["F_min_over_F_C"] + 1.0
    row.break_point_error = pull["delta_last_over_delta_C"] + 1.0
    for key in OBSERVABLES:
        if not all(math.isfinite(v) for v in row.errors[key]):
            raise SystemExit(f"non-finite error of {key} at events {events}, dt_factor {factor}: the run diverged")
    return row


def fitted_slope(factors: list[float], errors: list[float]) -> float:
    """Least-squares slope of log(error) against log(factor)."""
    xs = [math.log(f) for f in factors]
    ys = [math.log(max(e, 1e-300)) for e in errors]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else math.nan


def slopes(rows: list[Row]) -> dict[str, dict[str, float]]:
    """Per integrator, per observable: the fitted order over all factors."""
    out: dict[str, dict[str, float]] = {}
    for events in sorted({r.events for r in rows}):
        mine = sorted((r for r in rows if r.events == events), key=lambda r: r.factor)
        if len(mine) < 2:
            continue
        out[events] = {key: fitted_slope([r.factor for r in mine], [r.mean(key) for r in mine]) for key in OBSERVABLES}
    return out


def print_table(rows: list[Row], events: str) -> None:
    print(f"\nevents {events}: relative error, mean / largest over the phases")
    header = f"{'dt_factor':>9s}" + "".join(f" {OBSERVABLES[k]:>21s}" for k in OBSERVABLES)
    print(header + f" {'F_min/F_C+1':>12s} {'break/dC+1':>11s} {'steps':>6s} {'s':>5s}")
    for r in sorted((r for r in rows if r.events == events), key=lambda r: r.factor):
        cells = "".join(f" {r.mean(k):10.2e}/{r.largest(k):9.2e}" for k in OBSERVABLES)
        print(f"{r.factor:9.4g}{cells} {r.pulloff_peak_error:12.2e} {r.break_point_error:11.2e} "
              f"{r.collision_steps:6d} {r.collision_wall_seconds:5.2f}")


def write_figure(path: Path, rows: list[Row], fitted: dict[str, dict[str, float]], phases: int,
                 vcr_phases: int) -> None:
    """One log-log panel per observable: mean error against dt_factor, both integrators, slopes in the legend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), constrained_layout=True)
    style = {"step": dict(color="tab:red", marker="o", linestyle="--"),
             "exact": dict(color="tab:blue", marker="s", linestyle="-")}
    for ax, key in zip(axes.flat, OBSERVABLES):
        for events in ("step", "exact"):
            mine = sorted((r for r in rows if r.events == events), key=lambda r: r.factor)
            if not mine:
                continue
            slope = fitted.get(events, {}).get(key, math.nan)
            ax.loglog([r.factor for r in mine], [r.mean(key) for r in mine],
                      label=f"events {events}: slope {slope:.2f}", **style[events])
        ax.set_title(OBSERVABLES[key])
        ax.set_xlabel("dt_factor = Δt / min(t_c, T0, 10 T_R)  [–]")
        ax.set_ylabel(f"relative error, mean of {vcr_phases if key == 'v_cr' else phases} phases  [–]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    guide = axes.flat[-1]
    xs = [0.005, 0.2]
    for order, ls in ((1, ":"), (2, "-.")):
        guide.loglog(xs, [1e-3 * (x / 0.05) ** order for x in xs], color="grey", linestyle=ls, label=f"slope {order}")
    guide.set_title("guides: first and second order")
    guide.set_xlabel("dt_factor  [–]")
    guide.set_ylabel("relative error  [–]")
    guide.grid(True, which="both", alpha=0.3)
    guide.legend(fontsize=8)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--factors", type=float, nargs="+", default=[0.005, 0.01, 0.02, 0.05, 0.1, 0.2])
    parser.add_argument("--events", nargs="+", choices=["step", "exact"], default=["step", "exact"])
    parser.add_argument("--phases", type=int, default=12,
                        help="impacts per dt_factor, from initial gaps spread over a step (default 12)")
    parser.add_argument("--vcr-phases", type=int, default=4, help="phases of the sticking-velocity bisection")
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_accuracy.json")
    parser.add_argument("--figure", type=Path, default=REPO / "docs" / "figures" / "accuracy_order.png")
    args = parser.parse_args()
    if args.phases < 1 or args.vcr_phases < 1:
        parser.error(f"--phases and --vcr-phases must be >= 1, got {args.phases} and {args.vcr_phases}")
    if any(not (f > 0.0) or not math.isfinite(f) for f in args.factors):
        parser.error(f"--factors must be positive, got {args.factors}")
    gaps, vcr_gaps = phase_gaps(args.phases), phase_gaps(args.vcr_phases)
    factors = sorted(args.factors)
    meta = metadata(repeats=1, factors=factors, phases=args.phases, vcr_phases=args.vcr_phases, events=args.events)
    ref = references(factors[0] / 4, gaps, vcr_gaps)
    print(f"references: events exact at dt_factor {ref.reference_factor:g}, mean of {len(gaps)} phases: "
          f"e_n(4v*) = {ref.en_4vstar:.6f}, spin = {ref.spin:.6g} rad/s, V_cr = {ref.v_cr_ratio:.6f} v* "
          f"({len(vcr_gaps)} phases; oracle {V_CR_RATIO}, 9.3); oracles e_n(2v*, e = 1) = {ref.en_2vstar:.6f} (9.1), "
          f"e(w = 0) = 0.7 (9.7); v* = {ref.unit:.6g} m/s", flush=True)
    rows: list[Row] = []
    for factor in factors:
        for events in args.events:
            rows.append(measure(events, factor, gaps, vcr_gaps, ref))
            sample_load(meta)
    for events in args.events:
        print_table(rows, events)
    fitted = slopes(rows)
    print("\nmeasured order (least-squares slope of log mean error over the factors):")
    for events, per in fitted.items():
        print(f"  events {events}: " + ", ".join(f"{OBSERVABLES[k]} {v:.2f}" for k, v in per.items()))
    finish_metadata(meta)
    print(load_summary(meta))
    write_json(args.json, meta, {"reference_dt_factor": ref.reference_factor, "v_star": ref.unit,
                                 "reference_en_4vstar": ref.en_4vstar, "oracle_en_2vstar": ref.en_2vstar,
                                 "reference_spin": ref.spin, "reference_v_cr_ratio": ref.v_cr_ratio,
                                 "oracle_v_cr_ratio": V_CR_RATIO, "gaps": gaps,
                                 "vcr_gaps": vcr_gaps, "slopes": fitted, "rows": [r.as_json() for r in rows]})
    write_figure(args.figure, rows, fitted, args.phases, args.vcr_phases)
    print(f"wrote {args.json.relative_to(REPO) if args.json.is_relative_to(REPO) else args.json.name} and "
          f"{args.figure.relative_to(REPO) if args.figure.is_relative_to(REPO) else args.figure.name}")


if __name__ == "__main__":
    main()
