#!/usr/bin/env bash
# The README's test command: set everything up (cached), then run the core unit
# tests (ctest) and the Python and LAMMPS integration tests (pytest).
# Extra arguments go to pytest (e.g. -k pulloff).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
bash scripts/setup.sh
echo "== core unit tests (ctest)"
ctest --test-dir build --output-on-failure -j "$(nproc)"
echo "== integration and analysis tests (pytest)"
.venv/bin/python -m pytest tests "$@"
