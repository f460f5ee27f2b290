#!/usr/bin/env bash
# The README's main command: set everything up (cached), run a default deposition
# (300 spheres of 1 µm radius, w = 30 mJ/m², Ad = 1, on 2 MPI ranks) and analyse it.
# Two demo settings keep it to a few minutes (README, "The main job"): H = 2L instead of 4L, and
# g = 1e4 m/s², which keeps the seed's own criteria for negligible gravity (dU = 3.3 % < 4 %,
# p_g/p_i = 0.4 %) while spheres that rebound off the packing land within ~0.1 ms instead of ~2 ms.
# The run folder is runs/main-<date-time>; its analysis.json and PNG figures are written into it.
# Extra arguments go to `adpack run` (e.g. --N 500 --Ad 0.5 --np 1).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
bash scripts/setup.sh
run_dir=runs/main-$(date +%Y%m%d-%H%M%S)
.venv/bin/adpack run deposition --N 300 --Ad 1.0 --rp 1e-6 --w 0.03 --H_L 2 --g 1e4 --np 2 --out "$run_dir" "$@"
.venv/bin/adpack analyze "$run_dir"
echo "adpack main: results in $run_dir (analysis.json and *.png)"
