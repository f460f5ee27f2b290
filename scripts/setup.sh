#!/usr/bin/env bash
# adpack setup: Debian packages, the pinned LAMMPS source, a cached LAMMPS build,
# the plugin and core tests (build/), and the Python venv (.venv/).
#
# Environment:
#   ADPACK_CACHE       cache folder for the LAMMPS source and builds (default $HOME/.cache/adpack)
#   LAMMPS_SOURCE_DIR  an existing LAMMPS src/ to build against instead of the pinned download
#   ADPACK_JOBS        parallel build jobs (default: nproc)
#   ADPACK_SKIP_APT=1  do not call apt-get (packages already installed)
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${ADPACK_CACHE:-$HOME/.cache/adpack}
jobs=${ADPACK_JOBS:-$(nproc)}

lammps_version=20260704
lammps_tarball=lammps_${lammps_version}+dfsg.orig.tar.gz
lammps_sha256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62

step=""
fail() {
  echo "adpack setup: step '$step' failed." >&2
  case "$step" in
    apt*) echo "  Retry: run 'apt-get update' and re-run $0 (or set ADPACK_SKIP_APT=1 if the packages are installed)." >&2 ;;
    download*) echo "  Retry: re-run $0; a partial download is discarded. Or set LAMMPS_SOURCE_DIR to a LAMMPS src/ of version $lammps_version." >&2 ;;
    lammps*) echo "  Retry: re-run $0; the failed build folder is removed. Log: $cache/lammps-build.log" >&2 ;;
    *) echo "  Retry: re-run $0 after fixing the error above." >&2 ;;
  esac
  exit 1
}
trap fail ERR

mkdir -p "$cache"

# 1. Debian packages -------------------------------------------------------
step="apt packages"
packages=(build-essential cmake ninja-build libopenmpi-dev openmpi-bin googletest libgtest-dev
          python3-venv python3-dev dpkg-dev xz-utils)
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
    if [ ! -f "$tarball" ] || ! echo "$lammps_sha256  $tarball" | sha256sum -c --status; then
      rm -f "$tarball"
      # Debian's unstable source index, reached through the mirror this machine already uses.
      uri=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
      [ -n "$uri" ] || uri=$(awk '$1=="deb"{print $2; exit}' /etc/apt/sources.list 2>/dev/null || true)
      [ -n "$uri" ] || { echo "no Debian mirror found in the apt sources" >&2; false; }
      src_list=/etc/apt/sources.list.d/adpack-unstable-src.list
      if [ ! -f "$src_list" ]; then
        echo "deb-src $uri unstable main" > "$src_list"
        apt-get update -qq
      fi
      dl=$(mktemp -d "$cache/download.XXXX")
      # Only the orig tarball is needed; the .debian.tar.xz may be missing, so tolerate the failure.
      # The Debian revision is whatever unstable carries for this upstream version.
      deb_version=$(apt-cache showsrc lammps 2>/dev/null | awk -v v="${lammps_version}+dfsg" \
                    '$1=="Version:" && index($2, v)==1 {print $2; exit}')
      [ -n "$deb_version" ] || { echo "Debian's source index has no lammps ${lammps_version}+dfsg" >&2; rm -rf "$dl"; false; }
      (cd "$dl" && apt-get source --download-only "lammps=$deb_version" >/dev/null 2>&1 || true)
      [ -f "$dl/$lammps_tarball" ] || { echo "apt-get source did not deliver $lammps_tarball" >&2; rm -rf "$dl"; false; }
      echo "$lammps_sha256  $dl/$lammps_tarball" | sha256sum -c --status \
        || { echo "sha256 mismatch for $lammps_tarball" >&2; rm -rf "$dl"; false; }
      mv "$dl/$lammps_tarball" "$tarball"
      rm -rf "$dl"
    fi
    rm -rf "$lammps_root" "$lammps_root.tmp"
    mkdir -p "$lammps_root.tmp"
    tar -xzf "$tarball" -C "$lammps_root.tmp"
    # Accept a tarball with or without a single top-level folder.
    top=$lammps_root.tmp
    if [ ! -d "$top/src" ] && [ "$(ls -A "$top" | wc -l)" = 1 ]; then top=$top/$(ls -A "$top"); fi
    [ -f "$top/src/version.h" ] || { echo "$lammps_tarball holds no src/version.h" >&2; false; }
    mv "$top" "$lammps_root"
    rm -rf "$lammps_root.tmp"
    touch "$lammps_root/.complete"
  fi
fi
grep -q "4 Jul 2026" "$lammps_src/version.h" || echo "adpack setup: warning: $lammps_src is not LAMMPS 4 Jul 2026" >&2

# 3. LAMMPS build (cached, keyed by version and options) ------------------------
step="lammps build"
lammps_options=(-DPKG_GRANULAR=on -DPKG_PLUGIN=on -DBUILD_MPI=on -DBUILD_SHARED_LIBS=on
                -DBUILD_OMP=off -DCMAKE_BUILD_TYPE=Release -DLAMMPS_EXCEPTIONS=on)
key=$( (grep LAMMPS_VERSION "$lammps_src/version.h"; echo "$lammps_src"; printf '%s\n' "${lammps_options[@]}") | sha256sum | cut -c1-12)
lammps_build=$cache/lammps-build-$key
if [ ! -f "$lammps_build/.complete" ]; then
  echo "adpack setup: building LAMMPS in $lammps_build (about 4 minutes on 2 cores)"
  rm -rf "$lammps_build"
  if ! { cmake -S "$lammps_src/../cmake" -B "$lammps_build" -G Ninja "${lammps_options[@]}" \
         && cmake --build "$lammps_build" -j "$jobs"; } > "$cache/lammps-build.log" 2>&1; then
    tail -30 "$cache/lammps-build.log" >&2
    rm -rf "$lammps_build"
    false
  fi
  touch "$lammps_build/.complete"
fi

# 4. Python package ----------------------------------------------------------------
step="python venv"
if [ ! -x "$here/.venv/bin/python" ]; then python3 -m venv "$here/.venv"; fi
# Reinstall only when the package's dependencies change (the install is editable).
stamp=$here/.venv/.adpack-installed
want=$(sha256sum "$here/postprocess/pyproject.toml" | cut -c1-16)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  "$here/.venv/bin/pip" install -q --upgrade pip >/dev/null
  "$here/.venv/bin/pip" install -q -e "$here/postprocess[test]" > "$cache/pip.log" 2>&1 \
    || { tail -30 "$cache/pip.log" >&2; false; }
  "$here/.venv/bin/python" -c "import adpack, MDAnalysis, scipy, matplotlib"
  echo "$want" > "$stamp"
fi

# 5. adpack plugin and core tests ------------------------------------------------
step="adpack build"
mkdir -p "$here/build"
cmake -S "$here" -B "$here/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DLAMMPS_SOURCE_DIR="$lammps_src" -DLAMMPS_BINARY_DIR="$lammps_build" > "$here/build/adpack-build.log" 2>&1 \
  || { cat "$here/build/adpack-build.log" >&2; false; }
cmake --build "$here/build" -j "$jobs" >> "$here/build/adpack-build.log" 2>&1 || { tail -40 "$here/build/adpack-build.log" >&2; false; }
[ -x "$here/build/lmp" ] || { echo "build/lmp was not created" >&2; false; }

echo "adpack setup: done (lmp: build/lmp, plugin: build/adpackplugin.so, venv: .venv)"
