"""Runs the repository's decks (inputs/*.lmp) from the hard-case tests, through the conftest `lammps` fixture,
and reads their JSON outputs."""

from __future__ import annotations

import json
from pathlib import Path

from conftest import REPO

INPUTS = REPO / "inputs"


def run_deck(lammps, deck: str, workdir: Path, variables: dict[str, object], np: int = 1, check: bool = True):
    """`lmp -in inputs/<deck>` with the given -var values, in workdir (the deck's outputs land there)."""
    return lammps.run(
        f"include {INPUTS / deck}\n", workdir, np=np, check=check, variables={"inputs": INPUTS, **variables}
    )


def read_json(path: Path) -> dict:
    return json.loads(path.read_text())
