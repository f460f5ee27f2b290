"""Run a LAMMPS input and read its timings; the metadata and JSON output shared by the benchmark scripts.

Times are taken from LAMMPS's own "Loop time" line and its "MPI task timing breakdown" (the avg column)
of the last ``run`` in the input. The machine is shared: the scripts run their variants interleaved,
repeat by repeat, and report medians and ratios between runs of the same invocation.

Every script writes a JSON file (``--json``) with its results and :func:`metadata`: git revision, host,
LAMMPS version (from the log), date, load averages, repeats and the command line.
"""

from __future__ import annotations

import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
LMP = Path(os.environ.get("ADPACK_LMP", REPO / "build" / "lmp"))

#: the lattice-box scene of compare_builds.py and profile_breakdown.py, its pair_style deck, and the effect sets
LATTICE_SCENE = REPO / "bench" / "lattice_box.lmp"
LATTICE_OURS = REPO / "bench" / "pair_jkr_marshall.lmp"
LATTICE_EFFECTS = {
    "full": "adhesion on damping on sliding on rolling on twisting on",
    "jkr-damping-sliding-rolling": "adhesion on damping on sliding on rolling on twisting off",
    "jkr-damping": "adhesion on damping on sliding off rolling off twisting off",
    "hertz": "adhesion off damping off sliding off rolling off twisting off",
    # the Hertz branch with every other effect: what the w = 0 pairs of a mixed scene run
    "hertz-full": "adhesion off damping on sliding on rolling on twisting on",
}
PLUGIN = Path(os.environ.get("ADPACK_PLUGIN", REPO / "build" / "adpackplugin.so"))

_LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
_BREAKDOWN = "MPI task timing breakdown:"
_SECTION = re.compile(r"^(\w+)\s*\|\s*[0-9.eE+-]*\s*\|\s*([0-9.eE+-]+)\s*\|", re.M)
_VERSION = re.compile(r"^LAMMPS \((.+)\)\s*$", re.M)


@dataclass
class Timing:
    """Wall time of the last run of one LAMMPS invocation."""

    loop_seconds: float
    pair_seconds: float
    steps: int
    atoms: int
    log: str
    ranks: int = 1
    #: avg column of the timing breakdown: Pair, Neigh, Comm, Output, Modify, Other [s]
    sections: dict[str, float] = field(default_factory=dict)
    #: thermo rows of the last run (column name -> value)
    thermo: list[dict[str, float]] = field(default_factory=list)
    lammps_version: str = "unknown"
    neighbor_builds: int = 0


def _thermo_rows(log: str) -> list[dict[str, float]]:
    """The thermo table printed before the last "Loop time" line."""
    head = log[: log.rfind("Loop time of")]
    lines = head.splitlines()
    start = max((k for k, line in enumerate(lines) if line.split()[:1] == ["Step"]), default=None)
    if start is None:
        return []
    names = lines[start].split()
    rows = []
    for line in lines[start + 1:]:
        values = line.split()
        if len(values) != len(names):
            break
        try:
            rows.append({n: float(v) for n, v in zip(names, values)})
        except ValueError:
            break
    return rows


def parse_log(log: str) -> Timing:
    """Timing of the last run in a LAMMPS log."""
    loop = _LOOP.findall(log)[-1]
    tail = log[log.rfind(_BREAKDOWN):]
    sections = {name: float(value) for name, value in _SECTION.findall(tail.split("\n\n")[0])}
    version = _VERSION.search(log)
    builds = re.findall(r"Neighbor list builds = (\d+)", log)
    return Timing(float(loop[0]), sections.get("Pair", 0.0), int(loop[2]), int(loop[3]), log, int(loop[1]),
                  sections, _thermo_rows(log), version.group(1) if version else "unknown",
                  int(builds[-1]) if builds else 0)


def run_lammps(input_file: Path, variables: dict[str, object], np: int = 1) -> Timing:
    """Run ``lmp -in input_file -var k v ...`` in a scratch folder and return its last-run timing."""
    if not LMP.exists() or not PLUGIN.exists():
        raise SystemExit(f"benchmark: {LMP} or {PLUGIN} missing: run scripts/setup.sh first")
    cmd = [str(LMP), "-in", str(input_file), "-screen", "none", "-log", "log.lammps"]
    for key, value in {"plugin": PLUGIN, **variables}.items():
        cmd += ["-var", key, str(value)]
    if np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    with tempfile.TemporaryDirectory() as work:
        done = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        log_path = Path(work) / "log.lammps"
        log = log_path.read_text() if log_path.exists() else ""
    if done.returncode != 0 or "Loop time of" not in log:
        errors = [line for line in (log + done.stdout + done.stderr).splitlines() if "ERROR" in line]
        raise RuntimeError(f"{input_file.name} {variables}: {errors[-1] if errors else done.stderr[-500:]}")
    return parse_log(log)


def median_timing(input_file: Path, variables: dict[str, object], repeats: int, np: int = 1) -> Timing:
    """Median (by loop time) of ``repeats`` runs; pair time is the median of the pair column."""
    runs = [run_lammps(input_file, variables, np) for _ in range(repeats)]
    loop = statistics.median(r.loop_seconds for r in runs)
    pair = statistics.median(r.pair_seconds for r in runs)
    return Timing(loop, pair, runs[0].steps, runs[0].atoms, runs[0].log)


def rotated(items: list, shift: int) -> list:
    """``items`` cyclically shifted by ``shift``: repeat k starts at a different variant, so that a slow
    drift of the machine's load does not always hit the same variant first."""
    if not items:
        return items
    shift %= len(items)
    return items[shift:] + items[:shift]


def lammps_version(lmp: Path = LMP) -> str:
    """The version string of ``lmp -h`` (for scripts whose runs do not keep the log)."""
    try:
        text = subprocess.run([str(lmp), "-h"], capture_output=True, text=True, timeout=60).stdout
    except OSError:
        return "unknown"
    for line in text.splitlines():
        if line.startswith("Large-scale Atomic/Molecular Massively Parallel Simulator"):
            return line.split(" - ", 1)[-1].strip()
    return "unknown"


def git_revision() -> str:
    """Short hash of HEAD, with +dirty if tracked files differ from it."""
    proc = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    return proc.stdout.strip() + ("+dirty" if dirty else "")


def scrub_path(text: str) -> str:
    """``text`` with paths inside the checkout made relative and other absolute paths shortened to
    SCRATCH/<file name> (no machine paths, not even a scratch folder's name, in the results)."""
    text = text.replace(str(REPO) + "/", "").replace(str(REPO), ".")
    return re.sub(r"(?<![\w.])/(?:[^\s/=]+/)+([^\s/=]+)", r"SCRATCH/\1", text)


def command_line() -> str:
    """The command as typed, relative to the checkout (no machine paths in the results)."""
    return scrub_path(" ".join([f"bench/{Path(sys.argv[0]).name}", *sys.argv[1:]]))


def metadata(repeats: int, **extra: object) -> dict:
    """What a results file needs besides the results; call at the start, then :func:`finish_metadata`."""
    return {"git": git_revision(), "host": platform.node(), "cpus": os.cpu_count(), "lammps": "unknown",
            "date": time.strftime("%Y-%m-%d %H:%M %Z"), "command": command_line(), "repeats": repeats,
            "plugin": scrub_path(str(PLUGIN.resolve())),
            "load_before": list(os.getloadavg()), "load_during": [], "started": time.time(), **extra}


def idle_fraction(seconds: float = 2.0) -> float:
    """Fraction of all CPUs' time spent idle over the next ``seconds`` (from /proc/stat)."""
    def read() -> tuple[int, int]:
        fields = [int(v) for v in Path("/proc/stat").read_text().splitlines()[0].split()[1:]]
        return fields[3] + fields[4], sum(fields)  # idle + iowait, total
    idle0, total0 = read()
    time.sleep(seconds)
    idle1, total1 = read()
    return (idle1 - idle0) / max(1, total1 - total0)


def wait_for_idle(meta: dict, max_wait: float, idle: float = 0.9) -> None:
    """Wait (at most ``max_wait`` s) until the CPUs are at least ``idle`` idle; record what was found.
    For runs that need every core (MPI on all cores of a shared machine)."""
    if max_wait <= 0:
        return
    start = time.time()
    found = idle_fraction()
    while found < idle and time.time() - start < max_wait:
        time.sleep(8.0)
        found = idle_fraction()
    meta.setdefault("idle_before_repeat", []).append(
        {"idle_fraction": round(found, 3), "waited_seconds": round(time.time() - start)})


def sample_load(meta: dict) -> None:
    """Record the 1-minute load average now (call once per repeat)."""
    meta["load_during"].append(round(os.getloadavg()[0], 2))


def finish_metadata(meta: dict, version: str | None = None) -> dict:
    meta["load_after"] = list(os.getloadavg())
    meta["lammps"] = version or lammps_version()
    meta["seconds"] = round(time.time() - meta.pop("started", time.time()))
    return meta


def load_summary(meta: dict) -> str:
    during = meta["load_during"] or [meta["load_before"][0]]
    return (f"load average (1 min) {meta['load_before'][0]:.2f} before, {min(during):.2f}-{max(during):.2f} "
            f"during, {meta['load_after'][0]:.2f} after, on {meta['cpus']} cores")


def _rounded(value: object, digits: int = 5) -> object:
    """``value`` with every float rounded to ``digits`` significant digits (timings are not better)."""
    if isinstance(value, float):
        return float(f"{value:.{digits}g}")
    if isinstance(value, dict):
        return {k: _rounded(v, digits) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_rounded(v, digits) for v in value]
    return value


def _flat(value: object) -> bool:
    """A scalar, or a list/dict holding only scalars and lists of scalars: printed on one line."""
    if isinstance(value, (list, tuple)):
        return all(not isinstance(v, (list, tuple, dict)) for v in value)
    if isinstance(value, dict):
        return all(not isinstance(v, dict) and _flat(v) for v in value.values())
    return True


def _dump(value: object, indent: int) -> str:
    if _flat(value) and (not isinstance(value, dict) or len(json.dumps(value, ensure_ascii=False)) <= 110):
        return json.dumps(value, ensure_ascii=False)
    pad = " " * (indent + 1)
    if isinstance(value, dict):
        items = [f"{pad}{json.dumps(k, ensure_ascii=False)}: {_dump(v, indent + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + " " * indent + "}"
    items = [pad + _dump(v, indent + 1) for v in value]
    return "[\n" + ",\n".join(items) + "\n" + " " * indent + "]"


def summary_json(data: object) -> str:
    """Indented JSON, floats to 5 significant digits, short flat lists and objects on one line."""
    return _dump(_rounded(data), 0)


def write_json(path: Path, meta: dict, results: object) -> None:
    """Write {"meta": ..., "results": ...} atomically (see summary_json)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(summary_json({"meta": meta, "results": results}) + "\n")
    os.replace(tmp, path)
    shown = path.resolve()
    print(f"wrote {shown.relative_to(REPO) if shown.is_relative_to(REPO) else shown}")
