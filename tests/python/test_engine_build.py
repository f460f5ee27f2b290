"""The first ``adpack run --engine liggghts`` builds LIGGGHTS (scripts/setup.sh builds LAMMPS and the plugin only;
issue 25 item 2): the decision and the messages, with a fake build script in place of scripts/setup_liggghts.sh
(it writes a fake program and counts its calls), never by building LIGGGHTS."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
from adpack import cli, engine
from adpack.engine_build import build_message

FAKE_BUILDER = """#!/usr/bin/env bash
# the arguments of scripts/setup_liggghts.sh: --build-dir DIR
[ "$1" = --build-dir ] || { echo "unexpected arguments: $*"; exit 2; }
echo called >> "$(dirname "$0")/calls"
echo "building LIGGGHTS (fake)"
{exit}
mkdir -p "$2"
printf '#!/bin/sh\\necho "LIGGGHTS (fake) ran $*"\\n' > "$2/liggghts"
chmod +x "$2/liggghts"
"""


@pytest.fixture
def fake_liggghts(tmp_path, monkeypatch):
    """The LIGGGHTS engine with its program at tmp/build/liggghts and a fake builder; returns a factory that
    writes the builder (``exit`` code: 0 builds, else it fails before building)."""
    monkeypatch.delenv("ADPACK_LIGGGHTS", raising=False)

    def make(exit_code: int = 0):
        builder = tmp_path / "scripts" / "setup_liggghts.sh"
        builder.parent.mkdir(exist_ok=True)
        builder.write_text(FAKE_BUILDER.replace("{exit}", f"[ {exit_code} = 0 ] || exit {exit_code}"))
        fake = dataclasses.replace(engine.LIGGGHTS, executable_default=tmp_path / "build" / "liggghts", builder=builder)
        monkeypatch.setitem(engine.ENGINES, "liggghts", fake)
        return fake

    return make


def calls(fake: engine.Engine) -> int:
    path = Path(fake.builder).parent / "calls"
    return len(path.read_text().splitlines()) if path.exists() else 0


def run(tmp_path, *argv: str) -> int:
    return cli.main(["run", "collision", "--engine", "liggghts", *argv])


def test_the_message_names_the_script_and_the_time():
    assert build_message(engine.LIGGGHTS) == (
        "LIGGGHTS is not built yet: building it now with scripts/setup_liggghts.sh (about 4-6 min, once)"
    )
    assert engine.LIGGGHTS.builder == engine.LIGGGHTS.executable_default.parents[1] / "scripts" / "setup_liggghts.sh"
    assert engine.LAMMPS.builder is None  # LAMMPS and the plugin come from scripts/setup.sh


def test_the_first_run_builds_it_once_and_goes_on(tmp_path, fake_liggghts, capsys):
    fake = fake_liggghts()
    assert run(tmp_path, "--out", str(tmp_path / "first")) == 0
    out = capsys.readouterr().out
    assert out.count("LIGGGHTS is not built yet: building it now with") == 1
    assert out.splitlines()[0].endswith("setup_liggghts.sh (about 4-6 min, once)")
    assert calls(fake) == 1 and fake.executable_default.is_file()
    assert "LIGGGHTS (fake) ran -in" in (tmp_path / "first" / "screen.txt").read_text()  # the run went on
    assert "building LIGGGHTS (fake)" in (fake.executable_default.parent / "setup_liggghts.log").read_text()
    # built: the next run does not build
    assert run(tmp_path, "--out", str(tmp_path / "second")) == 0
    assert "not built yet" not in capsys.readouterr().out and calls(fake) == 1


def test_a_named_program_that_does_not_exist_is_an_error_not_a_build(tmp_path, fake_liggghts, capsys, monkeypatch):
    fake = fake_liggghts()
    missing = tmp_path / "nowhere" / "liggghts"
    assert run(tmp_path, "--liggghts", str(missing), "--out", str(tmp_path / "run")) == 2
    assert f"LIGGGHTS (liggghts) not found at {missing}" in capsys.readouterr().err
    monkeypatch.setenv("ADPACK_LIGGGHTS", str(missing))
    assert run(tmp_path, "--out", str(tmp_path / "run")) == 2
    assert f"not found at {missing}" in capsys.readouterr().err
    assert calls(fake) == 0 and not (tmp_path / "run").exists()


def test_a_failed_build_stops_with_the_scripts_last_lines(tmp_path, fake_liggghts, capsys):
    fake = fake_liggghts(exit_code=3)
    assert run(tmp_path, "--out", str(tmp_path / "run")) == 2
    err = capsys.readouterr().err
    assert "setup_liggghts.sh failed (exit 3); its last lines" in err and "building LIGGGHTS (fake)" in err
    assert calls(fake) == 1 and not fake.executable_default.exists() and not (tmp_path / "run").exists()


def test_a_dry_run_builds_nothing(tmp_path, fake_liggghts, capsys):
    fake = fake_liggghts()
    assert run(tmp_path, "--out", str(tmp_path / "run"), "--dry-run") == 0
    assert "(the run does that first)" in capsys.readouterr().out
    assert calls(fake) == 0 and not fake.executable_default.exists()
