"""The venv the tests run in holds exactly the pinned versions of postprocess/constraints.txt (issue 25 item 1):
scripts/setup.sh installs from it and rebuilds .venv when it changes, so the numbers the golden tests compare were
made with these versions. A venv made with ``ADPACK_UNPINNED=1`` (scripts/update_python_lock.sh) is told apart."""

from __future__ import annotations

import os
import re
from importlib import metadata
from pathlib import Path

import pytest

LOCK = Path(__file__).resolve().parents[2] / "postprocess" / "constraints.txt"
_PIN = re.compile(r"^([A-Za-z0-9_.-]+)==(\S+)$")


def _pins() -> dict[str, str]:
    pins = {}
    for line in LOCK.read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        match = _PIN.match(line)
        assert match, f"{LOCK.name}: not an exact pin: {line!r}"
        pins[match.group(1).lower().replace("_", "-")] = match.group(2)
    return pins


def test_lock_pins_the_package_dependencies_and_tools():
    pins = _pins()
    for name in ("numpy", "scipy", "matplotlib", "mdanalysis", "pytest", "ruff", "pip"):
        assert name in pins, f"{LOCK.name} does not pin {name}"


@pytest.mark.skipif(os.environ.get("ADPACK_UNPINNED") == "1", reason="ADPACK_UNPINNED=1: a venv of the newest versions")
def test_the_venv_holds_exactly_the_pinned_versions():
    installed = {dist.metadata["Name"].lower().replace("_", "-"): dist.version for dist in metadata.distributions()}
    pins = _pins()
    wrong = {name: (version, installed.get(name)) for name, version in pins.items() if installed.get(name) != version}
    assert not wrong, f"pinned vs installed (rerun bash scripts/setup.sh): {wrong}"
