"""Build and run bench/kernel_micro.cpp (the contact kernel outside LAMMPS) and write its timings as JSON.

Compiles with the plugin's release flags (``g++ -O3 -DNDEBUG -std=c++17``) into a scratch folder, runs it
and records every kernel's ns per contact with git revision, host, date and load (--json, default
bench/results_kernel_micro.json).

    .venv/bin/python bench/kernel_micro.py [--sweeps 61] [--contacts 41472]
"""

from __future__ import annotations

import argparse
import re
import subprocess
import tempfile
from pathlib import Path

from lammps_timing import REPO, finish_metadata, load_summary, metadata, write_json


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sweeps", type=int, default=61)
    parser.add_argument("--contacts", type=int, default=41472)
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_kernel_micro.json")
    args = parser.parse_args()
    meta = metadata(args.sweeps, contacts=args.contacts, compiler="g++ -O3 -DNDEBUG -std=c++17")
    with tempfile.TemporaryDirectory() as work:
        exe = Path(work) / "kernel_micro"
        subprocess.run(["g++", "-O3", "-DNDEBUG", "-std=c++17", f"-I{REPO / 'plugin'}",
                        str(REPO / "bench" / "kernel_micro.cpp"), "-o", str(exe)], check=True)
        version = subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
        out = subprocess.run([str(exe), "--sweeps", str(args.sweeps), "--contacts", str(args.contacts)],
                             capture_output=True, text=True, check=True).stdout
    print(out, end="")
    kernels = {m.group(2).strip(): float(m.group(1)) for m in re.finditer(r"^\s*([0-9.]+)\s+(.+)$", out, re.M)}
    notes = [line for line in out.splitlines() if ":" in line and "error" in line]
    meta["compiler_version"] = version
    finish_metadata(meta, version="not used")
    print(load_summary(meta))
    write_json(args.json, meta, {"ns_per_contact": kernels, "notes": notes})


if __name__ == "__main__":
    main()
