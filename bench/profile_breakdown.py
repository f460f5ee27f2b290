"""Where the pair time of jkr/marshall goes: a sampling profile of the contact loop, by part of the law.

It builds a copy of the plugin with the release flags plus ``-g`` (same ``-O3`` code, with line tables,
in ``--build-dir``, outside the checkout), runs ``perf record -e cpu-clock`` on the lattice scene of
bench/lattice_box.lmp, and attributes every sample taken in the pair style to a part of the contact
law by its inlined call chain (``addr2line -i``): the innermost frame that is not a vector helper or a
standard-library header decides. Samples in libm's cbrt (with its frexp/scalbn helpers) count as the JKR
inversion, its only caller in the compressed contacts of the lattice. Shares are of the samples in the
pair style (plugin + libm), i.e. of LAMMPS's "Pair" time.

Needs perf (Debian: linux-perf) and addr2line (binutils); cpu-clock sampling works without hardware
counters (virtual machines, containers).

    .venv/bin/python bench/profile_breakdown.py [--n 24] [--steps 1000] [--effects full] [--json PATH]
"""

from __future__ import annotations

import argparse
import collections
import re
import subprocess
import tempfile
from pathlib import Path

from lammps_timing import (LATTICE_EFFECTS, LATTICE_OURS, LATTICE_SCENE, LMP, REPO, finish_metadata, load_summary,
                           metadata, parse_log, write_json)

SCENE = LATTICE_SCENE
OURS = LATTICE_OURS
EFFECTS = LATTICE_EFFECTS

#: frames that only carry arithmetic for their caller: attribution goes to the next outer frame
PASS_THROUGH = re.compile(r"(vec3\.hpp|stl_\w+\.h|cmath|math\.h|basic_string\.h|move\.h)$")
LIBM_CBRT = {"__cbrt", "cbrt", "__scalbn", "__wrap_scalbn", "__frexp", "frexp", "scalbn", "__cbrt_finite"}

#: categories in the order of the report
CBRT = "JKR inversion: cbrt (libm call)"
CLOSED_FORM = "JKR inversion (2.7) for new contacts: sqrt, divisions, arithmetic"
JKR_OTHER = "JKR: adhesive force, delta_C^3, the other jkr.hpp helpers"
JKR_ROOT = "JKR root from the last step's, (2.8): Chebyshev + Newton steps"
HERTZ = "Hertz branch: a = sqrt(R delta), F_ne"
DAMPING = "damping sqrt eta_N = alpha sqrt(m* k_N)"
PROJECTION = "tangent-plane projection + rescale (sliding and rolling)"
SLIDING = "sliding: slip velocity, trial force, cap"
ROLLING = "rolling: velocity, clamp, torque"
TWISTING = "twisting"
HISTORY = "history loads/stores, touch flags"
CONTACT_REST = "compute_contact: F_ne, F_crit, output struct"
INPUT = "contact input: gather x, v, omega, r, m; normal"
WALK = "neighbour-list traversal, cutoff test"
SCATTER = "force/torque scatter"
CHECKS = "finite checks (inputs, results, overlap guard)"
CALLS = "call overhead: out-of-line calls, PLT, prologues"
OTHER = "other pair code"
CATEGORIES = [CBRT, CLOSED_FORM, JKR_OTHER, JKR_ROOT, HERTZ, DAMPING, PROJECTION, SLIDING, ROLLING, TWISTING, HISTORY,
              CONTACT_REST, INPUT, WALK, SCATTER, CHECKS, CALLS, OTHER]


def lammps_dirs() -> tuple[str, str]:
    """LAMMPS_SOURCE_DIR and LAMMPS_BINARY_DIR of the regular build (build/CMakeCache.txt)."""
    cache = (REPO / "build" / "CMakeCache.txt").read_text()
    found = dict(re.findall(r"^(LAMMPS_(?:SOURCE|BINARY)_DIR):PATH=(.*)$", cache, re.M))
    return found["LAMMPS_SOURCE_DIR"], found["LAMMPS_BINARY_DIR"]


def build_debug_plugin(build_dir: Path) -> Path:
    source, binary = lammps_dirs()
    subprocess.run(["cmake", "-S", str(REPO), "-B", str(build_dir), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                    "-DCMAKE_CXX_FLAGS=-g", "-DADPACK_BUILD_TESTS=OFF", f"-DLAMMPS_SOURCE_DIR={source}",
                    f"-DLAMMPS_BINARY_DIR={binary}"], check=True, capture_output=True)
    subprocess.run(["cmake", "--build", str(build_dir)], check=True, capture_output=True)
    return build_dir / "adpackplugin.so"


def symbol_addresses(so: Path) -> dict[str, int]:
    out = subprocess.run(["nm", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    table = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[1] in "tTwW":
            table[parts[2]] = int(parts[0], 16)
    return table


def inline_chains(so: Path, addresses: list[int]) -> dict[int, list[tuple[str, str, int]]]:
    """address -> [(function, file, line), ...], innermost first."""
    text = "\n".join(f"{a:x}" for a in addresses) + "\n"
    out = subprocess.run(["addr2line", "-a", "-f", "-i", "-C", "-e", str(so)], input=text, capture_output=True,
                         text=True, check=True).stdout.splitlines()
    chains: dict[int, list[tuple[str, str, int]]] = {}
    current = None
    k = 0
    while k < len(out):
        line = out[k]
        if line.startswith("0x"):
            current = int(line, 16)
            chains[current] = []
            k += 1
            continue
        function, where = line, out[k + 1] if k + 1 < len(out) else "??:0"
        path, _, number = where.partition(":")
        number = re.match(r"\d*", number).group(0)
        chains[current].append((function, Path(path).name, int(number) if number else 0))
        k += 2
    return chains


_source_cache: dict[str, list[str]] = {}


def source_line(name: str, number: int) -> str:
    if name not in _source_cache:
        hits = list((REPO / "plugin").rglob(name))
        _source_cache[name] = hits[0].read_text().splitlines() if hits else []
    lines = _source_cache[name]
    return lines[number - 1] if 0 < number <= len(lines) else ""


def classify(chain: list[tuple[str, str, int]]) -> str:
    for function, name, number in chain:
        if PASS_THROUGH.search(name) or name == "??":
            continue
        text = source_line(name, number)
        if name == "tangent_plane.hpp":
            return PROJECTION
        if name == "jkr.hpp":
            if "jkr_contact_radius" in function or "contact_radius_ratio" in function:
                return CLOSED_FORM
            if "jkr_root_from_previous" in function:
                return JKR_ROOT
            if "hertz" in function:
                return HERTZ
            return JKR_OTHER
        if name == "damping.hpp":
            return DAMPING if "normal_damping_coefficient" in function else CONTACT_REST
        if name == "sliding.hpp":
            return SLIDING
        if name == "rolling.hpp":
            return ROLLING
        if name == "twisting.hpp":
            return TWISTING
        if name == "contact.hpp":
            if "load_vec3" in function or "store_vec3" in function or "history" in text:
                return HISTORY
            if "compute_contact(" in text or text.strip().startswith("double* history"):
                return CALLS
            return CONTACT_REST
        if name == "pair_jkr_marshall.h" and "index" in function:
            return INPUT  # the type-pair lookup of the pair constants
        if name == "pair_jkr_marshall.cpp":
            if "add_to" in function:
                return SCATTER
            if "require_finite" in function or "checksum" in function or "finite3" in function:
                return CHECKS
            if "contact_of" in function:
                return CALLS if "PairJkrMarshall::contact_of(" in text else INPUT
            if "compute_contacts" in function:
                if "add_to" in text:
                    return SCATTER
                if "deepest" in text or "stop_diverged" in text or "require_finite" in text:
                    return CHECKS
                if "history" in text or "touch[" in text:
                    return HISTORY
                if "contact_of" in text:
                    return CALLS
                return WALK
            return OTHER
        return OTHER
    return OTHER


def profile(plugin: Path, args: argparse.Namespace, effects: str, work: Path) -> dict:
    data = work / "perf.data"
    cmd = [str(LMP), "-in", str(SCENE), "-screen", "none", "-log", str(work / "log.lammps"),
           "-var", "plugin", str(plugin), "-var", "pairfile", str(OURS), "-var", "n", str(args.n),
           "-var", "steps", str(args.steps), "-var", "effects", effects, "-var", "check", "0"]
    subprocess.run(["perf", "record", "-q", "-e", "cpu-clock", "-F", str(args.frequency), "-o", str(data), *cmd],
                   check=True, capture_output=True)
    timing = parse_log((work / "log.lammps").read_text())
    script = subprocess.run(["perf", "script", "-i", str(data), "--no-demangle", "-F", "ip,sym,symoff,dso"],
                            capture_output=True, text=True, check=True).stdout
    symbols = symbol_addresses(plugin)
    samples: collections.Counter[tuple[str, str, int]] = collections.Counter()
    total = 0
    for line in script.splitlines():
        m = re.match(r"\s*[0-9a-f]+\s+(\S+?)(?:\+0x([0-9a-f]+))?\s+\((.*)\)\s*$", line)
        if not m:
            continue
        total += 1
        symbol, offset, dso = m.group(1), int(m.group(2) or "0", 16), Path(m.group(3)).name
        samples[(dso, symbol, offset)] += 1
    counts: collections.Counter[str] = collections.Counter()
    plugin_samples = {k: c for k, c in samples.items() if k[0] == plugin.name}
    addresses = {k: symbols[k[1]] + k[2] for k in plugin_samples if k[1] in symbols}
    chains = inline_chains(plugin, sorted(set(addresses.values())))
    by_line: collections.Counter[str] = collections.Counter()
    for key, count in samples.items():
        dso, symbol, _ = key
        if dso.startswith("libm") and symbol.lstrip("_") in {s.lstrip("_") for s in LIBM_CBRT}:
            counts[CBRT] += count
        elif dso == plugin.name:
            if symbol.endswith("@plt") or key not in addresses:
                counts[CALLS] += count
                continue
            chain = chains.get(addresses[key], [])
            category = classify(chain)
            counts[category] += count
            inner = next(((f, n, l) for f, n, l in chain if not PASS_THROUGH.search(n)), ("??", "??", 0))
            by_line[f"{inner[1]}:{inner[2]}"] += count
    pair_samples = sum(counts.values())
    return {"effects": effects, "atoms": timing.atoms, "steps": timing.steps, "pair_seconds": timing.pair_seconds,
            "loop_seconds": timing.loop_seconds, "lammps": timing.lammps_version,
            "pair_us_per_atom_step": timing.pair_seconds / (timing.atoms * timing.steps) * 1e6,
            "samples_total": total, "samples_pair": pair_samples,
            "pair_share_of_samples": pair_samples / total if total else 0.0,
            "breakdown_percent": {c: 100.0 * counts[c] / pair_samples for c in CATEGORIES if counts[c]},
            "hottest_lines_percent": {k: 100.0 * v / pair_samples for k, v in by_line.most_common(25)}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=24, help="lattice cells per side (n^3 spheres)")
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--effects", nargs="+", default=["full"], choices=list(EFFECTS))
    parser.add_argument("--frequency", type=int, default=4000, help="perf sampling frequency [Hz]")
    parser.add_argument("--plugin", type=Path, default=None, help="a plugin built with -g (default: build one)")
    parser.add_argument("--build-dir", type=Path, default=Path(tempfile.gettempdir()) / "adpack-profile-build")
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_profile.json")
    args = parser.parse_args()
    meta = metadata(repeats=1, n=args.n, steps=args.steps, sampler="perf record -e cpu-clock",
                    frequency_hz=args.frequency, build="Release (-O3 -DNDEBUG) plus -g, same sources")
    plugin = args.plugin or build_debug_plugin(args.build_dir)
    results = {}
    version = None
    for name in args.effects:
        with tempfile.TemporaryDirectory() as work:
            result = profile(plugin, args, EFFECTS[name], Path(work))
        version = result.pop("lammps")
        results[name] = result
        print(f"\n{name}: {result['atoms']} spheres, {result['steps']} steps, pair "
              f"{result['pair_us_per_atom_step']:.3f} us/atom-step, {result['samples_pair']} samples in the pair "
              f"style ({100 * result['pair_share_of_samples']:.1f} % of all)")
        for category, share in result["breakdown_percent"].items():
            print(f"  {share:5.1f} %  {category}")
        print("  hottest lines:", ", ".join(f"{k} {v:.1f}%" for k, v in list(result["hottest_lines_percent"].items())[:10]))
    finish_metadata(meta, version)
    print(load_summary(meta))
    write_json(args.json, meta, results)


if __name__ == "__main__":
    main()
