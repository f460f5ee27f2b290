#!/usr/bin/env bash
# Move adpack's Python pins to the newest versions that postprocess/pyproject.toml admits: resolve them in a
# scratch venv, rewrite postprocess/constraints.txt from what was installed (its header kept), and say what
# changed. Then run `bash scripts/test.sh` (setup.sh rebuilds .venv from the new pins) and commit the file if
# the tests pass; a golden comparison that fails beyond its tolerance is a real change to look at.
#
# Usage: scripts/update_python_lock.sh
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
lock=$here/postprocess/constraints.txt
scratch=$(mktemp -d "${TMPDIR:-/tmp}/adpack-lock.XXXX")
trap 'rm -rf "$scratch"' EXIT

python3 -m venv "$scratch/venv"
"$scratch/venv/bin/pip" install -q --upgrade pip
# a non-editable install of the package, so that freeze lists only its dependencies and the tools
"$scratch/venv/bin/pip" install -q "$here/postprocess[test,dev]"
{
  grep '^#' "$lock"
  echo "pip==$("$scratch/venv/bin/pip" --version | awk '{print $2}')"
  "$scratch/venv/bin/pip" freeze --exclude adpack --exclude pip
} > "$scratch/constraints.txt"
if diff -u "$lock" "$scratch/constraints.txt"; then
  echo "update_python_lock: the pins are the newest versions already"
else
  cp "$scratch/constraints.txt" "$lock"
  echo "update_python_lock: rewrote postprocess/constraints.txt (diff above); now run: bash scripts/test.sh"
fi
