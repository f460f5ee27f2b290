#!/usr/bin/env bash
# adpack: LIGGGHTS-PUBLIC 3.8.0 with adpack's jkr/marshall models compiled in (plugin/liggghts).
#
# Source: Debian's liggghts 3.8.0+repack1 orig tarball (sha256 checked), patched with the project's own
# plugin/liggghts/patches/*.patch (gcc11-novtk: gcc >= 11 without VTK; settings-register: a public way for a
# contact model to register a keyword of its own). The build lives in the cache, in a scratch copy of src/
# keyed by version and patches; the model headers (plugin/liggghts/*.h and plugin/core)
# are synced into it file by file, so a changed model recompiles only the translation units that include
# it (ninja's dependency tracking). A stamp of the model sources' hash makes an unchanged rerun a no-op.
# Leaves <build-dir>/liggghts, a symlink to the binary.
#
# Usage: scripts/setup_liggghts.sh [--build-dir DIR]      (default build; relative to the checkout)
# Environment:
#   ADPACK_CACHE         cache folder (default $HOME/.cache/adpack)
#   LIGGGHTS_SOURCE_DIR  a LIGGGHTS src/ to build against instead of the download (each patch applied if it
#                        applies, skipped if it is already in)
#   ADPACK_JOBS          parallel jobs (default and at most 2)
#   ADPACK_SKIP_APT=1    do not call apt-get (packages already installed)
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${ADPACK_CACHE:-$HOME/.cache/adpack}
jobs=${ADPACK_JOBS:-2}
[ "$jobs" -le 2 ] 2>/dev/null || jobs=2

build_dir=build
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) [ $# -ge 2 ] || { echo "setup_liggghts.sh: --build-dir needs a folder" >&2; exit 2; }
                 build_dir=$2; shift 2 ;;
    *) echo "setup_liggghts.sh: unknown argument '$1' (usage: setup_liggghts.sh [--build-dir DIR])" >&2; exit 2 ;;
  esac
done
case "$build_dir" in /*) build=$build_dir ;; *) build=$here/$build_dir ;; esac

version=3.8.0
deb_upstream=3.8.0+repack1   # Debian revision: whichever the suite carries (3.8.0+repack1-16 when written)
deb_suite=unstable
tarball_name=liggghts_3.8.0+repack1.orig.tar.xz
tarball_sha256=c18721d9a870c5170f03b91e4f1ffe13335c66ed1f0ff2c64ebd3be91c37867a
patch_files=("$here"/plugin/liggghts/patches/*.patch)   # applied in this (name) order
log=$cache/liggghts-build.log

step=""
fail() {
  echo "adpack setup (LIGGGHTS): step '$step' failed." >&2
  case "$step" in
    apt*) echo "  Retry: run 'apt-get update' and re-run $0 (or ADPACK_SKIP_APT=1 if the packages are installed)." >&2 ;;
    download*) echo "  Retry: re-run $0 (a partial download is discarded), or set LIGGGHTS_SOURCE_DIR to a LIGGGHTS $version src/." >&2 ;;
    patch*) echo "  Retry: remove the scratch tree named above and re-run $0; with LIGGGHTS_SOURCE_DIR, check it is LIGGGHTS $version." >&2 ;;
    build*) echo "  Retry: re-run $0 (the build resumes where it stopped). Log: $log" >&2 ;;
    *) echo "  Retry: re-run $0 after fixing the error above." >&2 ;;
  esac
  exit 1
}
trap fail ERR
mkdir -p "$cache"

# 1. Debian packages (the LAMMPS setup installs the same toolchain) ------------------------------------
step="apt packages"
packages=(build-essential cmake ninja-build libopenmpi-dev openmpi-bin dpkg-dev xz-utils patch)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ] && [ "${ADPACK_SKIP_APT:-0}" != 1 ]; then
  echo "adpack setup (LIGGGHTS): installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# 2. Source: a pristine tree in the cache, or the user's --------------------------------------------------
step="download LIGGGHTS source"
if [ -n "${LIGGGHTS_SOURCE_DIR:-}" ]; then
  [ -f "$LIGGGHTS_SOURCE_DIR/Make.sh" ] && [ -f "$LIGGGHTS_SOURCE_DIR/version_liggghts.txt" ] \
    || { echo "LIGGGHTS_SOURCE_DIR=$LIGGGHTS_SOURCE_DIR has no Make.sh/version_liggghts.txt: it must be a LIGGGHTS src/ folder" >&2; false; }
  pristine_src=$(cd "$LIGGGHTS_SOURCE_DIR" && pwd)
  source_id="user:$pristine_src"
else
  pristine=$cache/src/liggghts-$version
  pristine_src=$pristine/src
  source_id="debian:$tarball_sha256"
  if [ ! -f "$pristine/.complete" ]; then
    tarball=$cache/$tarball_name
    # Debian's source package, through the mirror this machine already uses, as for LAMMPS (sha256 checked)
    bash "$here/scripts/fetch_debian_source.sh" liggghts "$deb_upstream" "$deb_suite" "$tarball_name" \
      "$tarball_sha256" "$cache"
    rm -rf "$pristine" "$pristine.tmp"
    mkdir -p "$pristine.tmp"
    tar -xf "$tarball" -C "$pristine.tmp"
    top=$pristine.tmp
    if [ ! -d "$top/src" ] && [ "$(ls -A "$top" | wc -l)" = 1 ]; then top=$top/$(ls -A "$top"); fi
    [ -f "$top/src/Make.sh" ] || { echo "$tarball_name holds no src/Make.sh" >&2; false; }
    mv "$top" "$pristine"
    rm -rf "$pristine.tmp"
    touch "$pristine/.complete"
  fi
fi

# 3. Scratch tree (copy of src/ + the patches), keyed by version, source and patches ----------------------
step="patch LIGGGHTS source"
tree_key=$( (echo "$version $source_id"; cat "${patch_files[@]}") | sha256sum | cut -c1-12)
tree=$cache/liggghts-$version-$tree_key
log=$tree.log
if [ ! -f "$tree/.patched" ]; then
  echo "adpack setup (LIGGGHTS): preparing $tree"
  rm -rf "$tree"
  mkdir -p "$tree"
  cp -a "$pristine_src" "$tree/src"
  for patch_file in "${patch_files[@]}"; do
    name=$(basename "$patch_file")
    if (cd "$tree" && patch -p1 --dry-run -s < "$patch_file" >/dev/null 2>&1); then
      (cd "$tree" && patch -p1 -s < "$patch_file")
    elif (cd "$tree" && patch -p1 -R --dry-run -s < "$patch_file" >/dev/null 2>&1); then
      echo "adpack setup (LIGGGHTS): the source already has $name"
    else
      echo "$name does not apply to $pristine_src" >&2
      false
    fi
  done
  touch "$tree/.patched"
fi

# 4. Models in, styles and whitelist regenerated, incremental build --------------------------------------
step="build LIGGGHTS"
model_files=("$here"/plugin/liggghts/*.h "$here"/plugin/liggghts/style_contact_model_user.whitelist)
core_files=("$here"/plugin/core/*.hpp)
models_hash=$( (cd "$here" && sha256sum plugin/liggghts/*.h plugin/liggghts/style_contact_model_user.whitelist plugin/core/*.hpp) | sha256sum | cut -c1-16)
binary=$tree/build/liggghts
if [ "$(cat "$tree/.models" 2>/dev/null)" != "$models_hash" ] || [ ! -x "$binary" ]; then
  echo "adpack setup (LIGGGHTS): building in $tree/build (cold: about 4 min on 2 idle cores, far longer on a busy machine; log $log)"
  start=$(date +%s)
  sync_file() {  # copy only a changed file, so that ninja sees only real changes
    cmp -s "$1" "$2" 2>/dev/null || cp "$1" "$2"
  }
  mkdir -p "$tree/src/core"
  for f in "${model_files[@]}"; do sync_file "$f" "$tree/src/$(basename "$f")"; done
  for f in "${core_files[@]}"; do sync_file "$f" "$tree/src/core/$(basename "$f")"; done
  build_steps() (  # a subshell; every step checked (errexit does not hold on the left of ||)
    cd "$tree/src" || exit 1
    # Make.sh style rewrites version_liggghts.h with the date each time; keep the first one so that a
    # model change does not recompile what includes it.
    if [ -f version_liggghts.h ]; then cp -p version_liggghts.h ../version_liggghts.h.keep || exit 1; fi
    LC_ALL=C sh Make.sh style >/dev/null || { echo "sh Make.sh style failed"; exit 1; }
    LC_ALL=C sh Make.sh models >/dev/null || { echo "sh Make.sh models failed"; exit 1; }
    if [ -f ../version_liggghts.h.keep ]; then cp -p ../version_liggghts.h.keep version_liggghts.h || exit 1; fi
    grep -q "JKR_MARSHALL" style_contact_model.h || { echo "the jkr/marshall combinations are not in style_contact_model.h"; exit 1; }
    # LIGGGHTS's own flags, with C++17 for plugin/core (and without the warning C++17 gives for 'register'),
    # and src/ on the include path for the core's own "core/..." includes (src/core/)
    if [ ! -f ../build/build.ninja ]; then
      LC_ALL=C cmake -S . -B ../build -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_FLAGS="-O2 -funroll-loops -fstrict-aliasing -Wall -Wno-uninitialized -std=c++17 -Wno-literal-suffix -Wno-register -fPIC -I$tree/src" \
        || { echo "cmake failed"; exit 1; }
    fi
    LC_ALL=C nice -n 19 ninja -C ../build -j "$jobs" liggghts_bin || { echo "ninja failed"; exit 1; }
  )
  if ! build_steps > "$log" 2>&1; then
    grep -E "error|failed" "$log" | head -20 >&2
    tail -5 "$log" >&2
    false
  fi
  [ -x "$binary" ] || { echo "ninja finished but $binary is missing" >&2; false; }
  echo "$models_hash" > "$tree/.models"
  echo "adpack setup (LIGGGHTS): built in $(( $(date +%s) - start )) s"
fi

mkdir -p "$build"
ln -sfn "$binary" "$build/liggghts"
echo "adpack setup (LIGGGHTS): done ($build_dir/liggghts -> $binary)"
