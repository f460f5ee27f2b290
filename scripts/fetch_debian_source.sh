#!/usr/bin/env bash
# adpack: fetch one Debian source package's orig tarball and verify its sha256 (used by setup.sh for LAMMPS and
# by setup_liggghts.sh for LIGGGHTS).
#
# The tarball comes from Debian's source index of SUITE, reached through the mirror this machine's apt sources
# already name (a `deb-src <that URI> SUITE main` entry is added once, as /etc/apt/sources.list.d/
# adpack-SUITE-src.list); the Debian revision is whichever one SUITE carries for UPSTREAM (the orig tarball is
# the same for all of them, and the checksum is what counts). Only the orig tarball is needed: the .dsc or
# .debian.tar.xz may be missing on the mirror, so `apt-get source` is allowed to fail after fetching it.
#
# Usage: scripts/fetch_debian_source.sh PACKAGE UPSTREAM SUITE TARBALL SHA256 DEST_DIR
#   e.g. fetch_debian_source.sh lammps 20260704+dfsg unstable lammps_20260704+dfsg.orig.tar.gz <sha256> "$cache"
# Leaves DEST_DIR/TARBALL with that sha256; a file already there with it is kept (nothing is fetched). A partial
# download is discarded. Exit 0 on success, 1 (with the reason on stderr) otherwise, 2 on bad usage.
set -euo pipefail

if [ $# -ne 6 ]; then
  echo "usage: fetch_debian_source.sh PACKAGE UPSTREAM SUITE TARBALL SHA256 DEST_DIR" >&2
  exit 2
fi
package=$1 upstream=$2 suite=$3 tarball=$4 sha256=$5 dest=$6
target=$dest/$tarball

verified() { echo "$sha256  $1" | sha256sum -c --status 2>/dev/null; }

[ -f "$target" ] && verified "$target" && exit 0
rm -f "$target"
mkdir -p "$dest"

uri=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
[ -n "$uri" ] || uri=$(awk '$1=="deb"{print $2; exit}' /etc/apt/sources.list 2>/dev/null || true)
[ -n "$uri" ] || { echo "fetch_debian_source.sh: no Debian mirror found in the apt sources" >&2; exit 1; }
src_list=/etc/apt/sources.list.d/adpack-$suite-src.list
if [ ! -f "$src_list" ]; then
  echo "deb-src $uri $suite main" > "$src_list"
  apt-get update -qq
fi

deb_version=$(apt-cache showsrc "$package" 2>/dev/null | awk -v v="${upstream}-" \
              '$1=="Version:" && index($2, v)==1 {print $2; exit}')
[ -n "$deb_version" ] || { echo "fetch_debian_source.sh: Debian's source index has no $package $upstream" >&2; exit 1; }

dl=$(mktemp -d "$dest/download.XXXX")
trap 'rm -rf "$dl"' EXIT
(cd "$dl" && apt-get source --download-only "$package=$deb_version" >/dev/null 2>&1 || true)
[ -f "$dl/$tarball" ] || { echo "fetch_debian_source.sh: apt-get source did not deliver $tarball" >&2; exit 1; }
verified "$dl/$tarball" || { echo "fetch_debian_source.sh: sha256 mismatch for $tarball" >&2; exit 1; }
mv "$dl/$tarball" "$target"
