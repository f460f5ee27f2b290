#!/usr/bin/env bash
# The README's test command: set everything up (cached), then check the C++ and Python formatting and lint
# (clang-format, ruff), run the core unit tests (ctest), the Python and LAMMPS integration tests (pytest)
# with the pinned LAMMPS, the LAMMPS integration tests again with each other supported LAMMPS version
# (built into build-lammps<version>/), and the LIGGGHTS tests (tests/liggghts) against build/liggghts.
# Extra arguments go to every pytest run (e.g. -k pulloff).
#
# Environment:
#   ADPACK_TEST_LAMMPS  the other LAMMPS versions to test against (default "20250204"; "" for none)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
others=${ADPACK_TEST_LAMMPS-20250204}

ADPACK_LIGGGHTS=1 bash scripts/setup.sh   # the LIGGGHTS tests below need build/liggghts
for v in $others; do
  ADPACK_LAMMPS=$v bash scripts/setup.sh --build-dir "build-lammps$v"
done

# The lints and every pytest run go ahead even if an earlier check failed; the script fails if any did.
summary=()
status=0

# The C++ formatting (the .clang-format files; to fix: clang-format -i FILE).
echo "== C++ format (clang-format --dry-run)"
rc=0
clang-format --dry-run --Werror plugin/core/*.hpp plugin/lammps/*.cpp plugin/lammps/*.h plugin/liggghts/*.h \
  tests/core/*.cpp tests/core/*.hpp || rc=$?
summary+=("C++ format (clang-format): exit $rc")
[ "$rc" = 0 ] || status=1

# The Python of postprocess/ and tests/ is linted and its formatting checked (config: postprocess/pyproject.toml;
# to fix: .venv/bin/ruff check --fix ... and .venv/bin/ruff format ... with the same arguments).
echo "== lint and format (ruff)"
ruff=(.venv/bin/ruff --config postprocess/pyproject.toml)
rc=0
"${ruff[@]}" check postprocess tests || rc=$?
"${ruff[@]}" format --check postprocess tests || rc=$?
summary+=("lint and format (ruff): exit $rc")
[ "$rc" = 0 ] || status=1

echo "== core unit tests (ctest)"
ctest --test-dir build --output-on-failure -j "$(nproc)"

run_pytest() {  # label, then pytest arguments
  local label=$1 rc=0
  shift
  echo "== $label"
  .venv/bin/python -m pytest "$@" || rc=$?
  summary+=("$label: pytest exit $rc")
  [ "$rc" = 0 ] || status=1
}
run_pytest "integration and analysis tests (pytest, pinned LAMMPS)" tests --ignore=tests/liggghts "$@"
for v in $others; do
  ADPACK_BUILD_DIR=build-lammps$v run_pytest "integration tests against LAMMPS $v (pytest)" tests/integration "$@"
done

# --- LIGGGHTS 3.8.0 with the jkr/marshall models (built above: setup.sh with ADPACK_LIGGGHTS=1) ---
run_pytest "LIGGGHTS oracle and golden tests (pytest, build/liggghts)" tests/liggghts "$@"

echo "== summary"
printf '  %s\n' "${summary[@]}"
exit "$status"
