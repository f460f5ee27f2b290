"""scripts/fetch_debian_source.sh: the one way both setup scripts fetch and verify a Debian source package."""

from __future__ import annotations

import hashlib
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
FETCH = REPO / "scripts" / "fetch_debian_source.sh"


def _fetch(args, tmp_path, **env):
    """Run the script with fake apt-get and apt-cache first on PATH that record each call and fail."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir(exist_ok=True)
    calls = tmp_path / "apt_calls.txt"
    for tool in ("apt-get", "apt-cache"):
        fake = bin_dir / tool
        fake.write_text(f'#!/bin/sh\necho "{tool} $*" >> "{calls}"\nexit 1\n')
        fake.chmod(0o755)
    environment = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ['PATH']}", **env)
    result = subprocess.run(["bash", str(FETCH), *args], capture_output=True, text=True, env=environment)
    return result, calls.read_text().splitlines() if calls.exists() else []


@pytest.mark.parametrize("script", ["setup.sh", "setup_liggghts.sh"])
def test_both_setup_scripts_fetch_through_the_shared_script(script):
    text = (REPO / "scripts" / script).read_text()
    assert 'bash "$here/scripts/fetch_debian_source.sh"' in text
    for own_copy in ("apt-get source", "deb-src", "apt-cache showsrc", "sha256sum -c"):
        assert own_copy not in text, f"{script} still does '{own_copy}' itself"


def test_a_verified_tarball_is_kept_without_asking_apt(tmp_path):
    tarball = tmp_path / "cache" / "pkg_1.0.orig.tar.xz"
    tarball.parent.mkdir()
    tarball.write_bytes(b"the orig tarball")
    digest = hashlib.sha256(tarball.read_bytes()).hexdigest()
    result, calls = _fetch(["pkg", "1.0", "unstable", tarball.name, digest, str(tarball.parent)], tmp_path)
    assert result.returncode == 0, result.stderr
    assert calls == [] and tarball.read_bytes() == b"the orig tarball"


def test_bad_usage_exits_2(tmp_path):
    result, calls = _fetch(["pkg", "1.0"], tmp_path)
    assert result.returncode == 2 and "usage: fetch_debian_source.sh PACKAGE" in result.stderr and calls == []
