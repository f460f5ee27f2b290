"""Building an engine's program on its first run: LIGGGHTS, which ``scripts/setup.sh`` no longer builds.

``adpack run ... --engine liggghts`` with no ``build/liggghts`` (and none named with ``--liggghts`` or
``$ADPACK_LIGGGHTS``) says so in one line and runs ``scripts/setup_liggghts.sh`` (cached: about 4-6 minutes
the first time), then goes on with the run. The script's output goes to ``build/setup_liggghts.log``; if it
fails, its last lines and the log's path are the error. A named program that does not exist is an error as
before, never built (:meth:`adpack.engine.Engine.builds_itself`).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import TextIO

from .engine import REPO_ROOT, Engine, EngineError
from .interrupts import Interrupted, SignalForwarder, signal_name

#: lines of the builder's output quoted when it fails
TAIL_LINES = 20


def _shown(path: Path) -> str:
    """``path`` relative to the checkout where it lies in it (as the README names the scripts)."""
    try:
        return str(Path(path).relative_to(REPO_ROOT))
    except ValueError:
        return str(path)


def build_message(engine: Engine) -> str:
    """The line printed before the build, e.g. "LIGGGHTS is not built yet: building it now with
    scripts/setup_liggghts.sh (about 4-6 min, once)"."""
    assert engine.builder is not None
    name = engine.label.split(" (")[0]
    when = f" ({engine.builder_time})" if engine.builder_time else ""
    return f"{name} is not built yet: building it now with {_shown(engine.builder)}{when}"


def build(engine: Engine, forwarder: SignalForwarder | None = None, stream: TextIO | None = None) -> Path:
    """Run ``engine``'s builder for its default program; return the program's path.

    Raises
    ------
    EngineError
        If the builder fails or leaves no program (naming its exit code, its last lines and its log).
    Interrupted
        If SIGINT or SIGTERM came while it built (the builder is stopped).
    """
    assert engine.builder is not None
    forwarder = forwarder if forwarder is not None else SignalForwarder()
    stream = stream if stream is not None else sys.stdout
    program = Path(engine.executable_default)
    program.parent.mkdir(parents=True, exist_ok=True)
    log = program.parent / f"{Path(engine.builder).stem}.log"
    print(build_message(engine), file=stream, flush=True)
    with open(log, "w") as output:
        process = subprocess.Popen(
            ["bash", str(engine.builder), "--build-dir", str(program.parent)],
            cwd=REPO_ROOT,
            stdout=output,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
        )
        forwarder.add(process)
        try:
            code = process.wait()
        finally:
            forwarder.discard(process)
    if forwarder.received is not None:
        raise Interrupted(
            forwarder.received,
            f"adpack run: interrupted by {signal_name(forwarder.received)} while building with "
            f"{_shown(engine.builder)} (it continues where it stopped when run again); its output: {log}",
        )
    if code != 0:
        tail = "\n".join(log.read_text(errors="replace").splitlines()[-TAIL_LINES:])
        raise EngineError(f"{_shown(engine.builder)} failed (exit {code}); its last lines ({log}):\n{tail}")
    if not program.exists():
        raise EngineError(f"{_shown(engine.builder)} ended without building {program} (its output: {log})")
    return program
