#!/usr/bin/env bash
# The README's main command: set everything up (cached), run the paper's deposition scene (300 spheres of
# 1 µm radius, w = 30 mJ/m², Ad = 1, H = 4L, on one rank: at this size a second rank mostly communicates)
# with the decks' defaults — gravity by the seed's own criteria (g auto: dU = 1 %, p_g/p_i < 1 %) and
# stiffness_scale auto (physical here: at Ad = 1 the spheres bounce, docs/accuracy_cost.md) with dt_factor
# auto (0.05 for the physical material) — and analyse it.
# The run folder is runs/main-<date-time>; its analysis.json and PNG figures are written into it.
# Extra arguments go to `adpack run` (e.g. --N 1000 --Ad 48, the paper's central case, or --np 2).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# LAMMPS and the plugin only: no core unit tests, no LIGGGHTS (test.sh builds them; `adpack run --engine
# liggghts` builds LIGGGHTS on its first use)
ADPACK_CORE_TESTS=0 bash scripts/setup.sh
run_dir=runs/main-$(date +%Y%m%d-%H%M%S)
.venv/bin/adpack run deposition --N 300 --Ad 1.0 --rp 1e-6 --w 0.03 --out "$run_dir" "$@"
.venv/bin/adpack analyze "$run_dir"
echo "adpack main: results in $run_dir (analysis.json and *.png)"
