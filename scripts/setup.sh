#!/usr/bin/env bash
# adpack setup: Debian packages, a LAMMPS source (the pinned one by default), a cached LAMMPS build,
# the plugin and core tests (build/), and the Python venv (.venv/).
#
# Usage: scripts/setup.sh [--build-dir DIR]
#   --build-dir DIR    where the plugin is built and lmp is linked (default build; relative to the checkout)
#
# Environment:
#   ADPACK_LAMMPS      LAMMPS version to fetch and build, a key of lammps_release below (default 20260704,
#                      the pinned one); e.g. ADPACK_LAMMPS=20250204 scripts/setup.sh --build-dir build-lammps20250204
#   ADPACK_CACHE       cache folder for the LAMMPS sources and builds (default $HOME/.cache/adpack)
#   LAMMPS_SOURCE_DIR  an existing LAMMPS src/ to build against instead of the download
#   ADPACK_JOBS        parallel build jobs (default: nproc)
#   ADPACK_SKIP_APT=1  do not call apt-get (packages already installed)
#   ADPACK_LIGGGHTS=1  also build LIGGGHTS (scripts/setup_liggghts.sh, its own variables there)
#   ADPACK_CORE_TESTS=0 do not build the core unit tests (scripts/main.sh: only the plugin)
#   ADPACK_UNPINNED=1  install the newest Python packages pyproject.toml admits, not postprocess/constraints.txt
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${ADPACK_CACHE:-$HOME/.cache/adpack}
jobs=${ADPACK_JOBS:-$(nproc)}

build_dir=build
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) [ $# -ge 2 ] || { echo "setup.sh: --build-dir needs a folder" >&2; exit 2; }
                 build_dir=$2; shift 2 ;;
    *) echo "setup.sh: unknown argument '$1' (usage: setup.sh [--build-dir DIR])" >&2; exit 2 ;;
  esac
done
case "$build_dir" in /*) build=$build_dir ;; *) build=$here/$build_dir ;; esac

# The LAMMPS versions adpack is tested with, each as Debian's lammps source package:
#   version -> Debian upstream version, the suite whose source index carries it, orig tarball, its sha256,
#   and the date its src/version.h states.
pinned_lammps=20260704
lammps_release() {
  case "$1" in
    20260704) echo "20260704+dfsg unstable lammps_20260704+dfsg.orig.tar.gz" \
                   "cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62 4 Jul 2026" ;;
    20250204) echo "20250204+dfsg.1 trixie lammps_20250204+dfsg.1.orig.tar.xz" \
                   "3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7 4 Feb 2025" ;;
    *) return 1 ;;
  esac
}
lammps_version=${ADPACK_LAMMPS:-$pinned_lammps}
release=$(lammps_release "$lammps_version") \
  || { echo "setup.sh: ADPACK_LAMMPS=$lammps_version is not a known LAMMPS version (20260704, 20250204)" >&2; exit 2; }
read -r deb_upstream deb_suite lammps_tarball lammps_sha256 lammps_date <<< "$release"
lammps_log=$cache/lammps-build.log

step=""
fail() {
  echo "adpack setup: step '$step' failed." >&2
  case "$step" in
    apt*) echo "  Retry: run 'apt-get update' and re-run $0 (or set ADPACK_SKIP_APT=1 if the packages are installed)." >&2 ;;
    download*) echo "  Retry: re-run $0; a partial download is discarded. Or set LAMMPS_SOURCE_DIR to a LAMMPS src/ of version $lammps_date." >&2 ;;
    lammps*) echo "  Retry: re-run $0; the failed build folder is removed. Log: $lammps_log" >&2 ;;
    *) echo "  Retry: re-run $0 after fixing the error above." >&2 ;;
  esac
  exit 1
}
trap fail ERR

mkdir -p "$cache"

# 1. Debian packages -------------------------------------------------------
step="apt packages"
packages=(build-essential cmake ninja-build libopenmpi-dev openmpi-bin googletest libgtest-dev
          python3-venv python3-dev dpkg-dev xz-utils clang-format)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ] && [ "${ADPACK_SKIP_APT:-0}" != 1 ]; then
  echo "adpack setup: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# 2. LAMMPS source -----------------------------------------------------------
step="download LAMMPS source"
if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
  [ -f "$LAMMPS_SOURCE_DIR/version.h" ] || { echo "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR has no version.h: it must be a LAMMPS src/ folder" >&2; false; }
  lammps_src=$(cd "$LAMMPS_SOURCE_DIR" && pwd)
else
  lammps_root=$cache/src/lammps-$lammps_version
  lammps_src=$lammps_root/src
  if [ ! -f "$lammps_root/.complete" ]; then
    tarball=$cache/$lammps_tarball
    # Debian's source package, through the mirror this machine already uses (sha256 checked; cached)
    bash "$here/scripts/fetch_debian_source.sh" lammps "$deb_upstream" "$deb_suite" "$lammps_tarball" \
      "$lammps_sha256" "$cache"
    rm -rf "$lammps_root" "$lammps_root.tmp"
    mkdir -p "$lammps_root.tmp"
    tar -xf "$tarball" -C "$lammps_root.tmp"
    # Accept a tarball with or without a single top-level folder.
    top=$lammps_root.tmp
    if [ ! -d "$top/src" ] && [ "$(ls -A "$top" | wc -l)" = 1 ]; then top=$top/$(ls -A "$top"); fi
    [ -f "$top/src/version.h" ] || { echo "$lammps_tarball holds no src/version.h" >&2; false; }
    mv "$top" "$lammps_root"
    rm -rf "$lammps_root.tmp"
    touch "$lammps_root/.complete"
  fi
fi
grep -q "$lammps_date" "$lammps_src/version.h" || echo "adpack setup: warning: $lammps_src is not LAMMPS $lammps_date" >&2

# 3. Python package (in the background while LAMMPS builds; waited for in 5) ----------------------
# The exact versions the tests were made with (postprocess/constraints.txt, pip -c). A change to the package's
# dependencies or to the pins rebuilds .venv from scratch, so that it holds exactly the pinned set.
# ADPACK_UNPINNED=1 installs the newest versions pyproject.toml admits instead (scripts/update_python_lock.sh).
# It needs neither LAMMPS nor the compilers, so it runs while LAMMPS builds (about 30 s of a cold setup).
make_venv() {
  stamp=$here/.venv/.adpack-installed
  constraints=$here/postprocess/constraints.txt
  if [ "${ADPACK_UNPINNED:-0}" = 1 ]; then
    pins=()
    want=unpinned-$(sha256sum "$here/postprocess/pyproject.toml" | cut -c1-16)
  else
    pins=(-c "$constraints")
    want=$(cat "$here/postprocess/pyproject.toml" "$constraints" | sha256sum | cut -c1-16)
  fi
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    [ -d "$here/.venv" ] && echo "adpack setup: the Python pins or dependencies changed: rebuilding .venv"
    rm -rf "$here/.venv"
    python3 -m venv "$here/.venv"
    "$here/.venv/bin/pip" install -q "${pins[@]}" --upgrade pip > "$cache/pip.log" 2>&1 \
      || { tail -30 "$cache/pip.log" >&2; false; }
    "$here/.venv/bin/pip" install -q "${pins[@]}" -e "$here/postprocess[test,dev]" >> "$cache/pip.log" 2>&1 \
      || { tail -30 "$cache/pip.log" >&2; false; }
    "$here/.venv/bin/python" -c "import adpack, MDAnalysis, scipy, matplotlib"
    echo "$want" > "$stamp"
  fi
}
make_venv &
venv_pid=$!

# 4. LAMMPS build (cached, keyed by version and options) ------------------------
step="lammps build"
# The sources a run does not spend its steps in are compiled at -O1 (scripts/lammps_cold_sources.cmake says
# which and why: it keeps a fresh machine's main.sh inside 6 minutes); its content, not its path, is part of
# the key, so that every checkout shares the cached build.
cold_sources=$here/scripts/lammps_cold_sources.cmake
lammps_options=(-DPKG_GRANULAR=on -DPKG_PLUGIN=on -DBUILD_MPI=on -DBUILD_SHARED_LIBS=on
                -DBUILD_OMP=off -DCMAKE_BUILD_TYPE=Release -DLAMMPS_EXCEPTIONS=on)
key=$( (grep LAMMPS_VERSION "$lammps_src/version.h"; echo "$lammps_src"; printf '%s\n' "${lammps_options[@]}"
        cat "$cold_sources") | sha256sum | cut -c1-12)
lammps_build=$cache/lammps-build-$key
lammps_log=$lammps_build.log
if [ ! -f "$lammps_build/.complete" ]; then
  echo "adpack setup: building LAMMPS $lammps_date in $lammps_build (about 4 minutes on 2 cores)"
  rm -rf "$lammps_build"
  if ! { cmake -S "$lammps_src/../cmake" -B "$lammps_build" -G Ninja "${lammps_options[@]}" \
             -DCMAKE_PROJECT_INCLUDE="$cold_sources" \
         && cmake --build "$lammps_build" -j "$jobs"; } > "$lammps_log" 2>&1; then
    tail -30 "$lammps_log" >&2
    rm -rf "$lammps_build"
    false
  fi
  touch "$lammps_build/.complete"
fi

# 5. Python package: wait for 3 -----------------------------------------------------------
step="python venv"
wait "$venv_pid"

# 6. adpack plugin and core tests ------------------------------------------------
step="adpack build"
# The core unit tests do not depend on LAMMPS: built once, with the pinned version.
core_tests=ON
[ "$lammps_version" = "$pinned_lammps" ] && [ "${ADPACK_CORE_TESTS:-1}" != 0 ] || core_tests=OFF
mkdir -p "$build"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DADPACK_BUILD_TESTS=$core_tests \
  -DLAMMPS_SOURCE_DIR="$lammps_src" -DLAMMPS_BINARY_DIR="$lammps_build" > "$build/adpack-build.log" 2>&1 \
  || { cat "$build/adpack-build.log" >&2; false; }
cmake --build "$build" -j "$jobs" >> "$build/adpack-build.log" 2>&1 || { tail -40 "$build/adpack-build.log" >&2; false; }
[ -x "$build/lmp" ] || { echo "$build_dir/lmp was not created" >&2; false; }

# 7. LIGGGHTS 3.8.0 with the jkr/marshall models (scripts/setup_liggghts.sh; cached) -------------------
# Only when asked (ADPACK_LIGGGHTS=1: scripts/test.sh does; `adpack run --engine liggghts` builds it on first
# use): the main job runs in LAMMPS and need not wait for it.
if [ "$lammps_version" = "$pinned_lammps" ] && [ "${ADPACK_LIGGGHTS:-0}" = 1 ]; then
  step="liggghts (scripts/setup_liggghts.sh)"
  bash "$here/scripts/setup_liggghts.sh" --build-dir "$build_dir"
fi

echo "adpack setup: done (LAMMPS $lammps_date; lmp: $build_dir/lmp, plugin: $build_dir/adpackplugin.so, venv: .venv)"
