"""The DEM program that runs the scenes' decks: where it and its decks are, how it is started, how its output is read.

An :class:`Engine` is everything ``adpack run`` and ``adpack study`` need to know of that program.  LAMMPS
with the adpack plugin is the only one built (:data:`LAMMPS`); :func:`engine_named` is where another one
(``liggghts``) will be added, with its own decks folder, command line and output parser.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

from . import scenes
from .progress import RunProgress


@dataclass(frozen=True)
class Engine:
    """A DEM program and its decks.

    Attributes
    ----------
    name : str
        As ``--engine`` takes it.
    label : str
        The program in messages.
    executable_env, executable_default : str, Path
        The program: ``$<executable_env>``, else ``executable_default`` (under the checkout).
    plugin_env, plugin_default : str, Path
        The contact-law plugin it loads, found the same way.
    deck_folder : callable
        The folder of its decks (a function: it may follow the environment).
    decks : mapping
        Scene name -> deck file in that folder.
    output_parser : callable
        A new parser of its screen output (``feed(line)``, see :class:`adpack.progress.RunProgress`).
    summary_prefixes : tuple of str
        Output lines starting with one of these are the run's summary, repeated after the run.
    """

    name: str
    label: str
    executable_env: str
    executable_default: Path
    plugin_env: str
    plugin_default: Path
    deck_folder: Callable[[], Path]
    decks: Mapping[str, str]
    output_parser: Callable[[], RunProgress] = RunProgress
    summary_prefixes: tuple[str, ...] = ()

    def executable(self, given: Path | None = None) -> Path:
        """``given``, else ``$<executable_env>``, else the default (not checked: see :meth:`missing`)."""
        return Path(given) if given is not None else Path(os.environ.get(self.executable_env, self.executable_default))

    def plugin(self, given: Path | None = None) -> Path:
        """``given``, else ``$<plugin_env>``, else the default (not checked)."""
        return Path(given) if given is not None else Path(os.environ.get(self.plugin_env, self.plugin_default))

    def missing(self, executable: Path | None = None, plugin: Path | None = None) -> list[tuple[str, Path]]:
        """(what, path) of the program and plugin that do not exist, as looked up from ``executable``, ``plugin``."""
        found = ((self.label, self.executable(executable)), ("the adpack plugin", self.plugin(plugin)))
        return [(what, path) for what, path in found if not path.exists()]

    def deck(self, scene: str) -> Path:
        """The deck of ``scene``; :class:`adpack.scenes.ParameterError` for an unknown scene."""
        if scene not in self.decks:
            raise scenes.ParameterError(f"unknown scene '{scene}' (choose one of: {', '.join(self.decks)})")
        return self.deck_folder() / self.decks[scene]

    def command(self, scene: str, assignments: Mapping[str, str], executable: Path, plugin: Path, np: int) -> list[str]:
        """The command line that runs ``scene`` with the deck variables ``assignments`` on ``np`` MPI ranks
        (run it in the run folder)."""
        command = [str(executable), "-in", str(self.deck(scene)), "-var", "inputs", str(self.deck_folder()),
                   "-var", "plugin", str(plugin)]  # fmt: skip
        for name, value in assignments.items():
            command += ["-var", name, value]
        if np > 1:
            mpirun = shutil.which("mpirun")
            if mpirun is None:
                raise EngineError("--np > 1 needs mpirun (install openmpi-bin; scripts/setup.sh does)")
            launcher = [mpirun, "-np", str(np)]
            if hasattr(os, "geteuid") and os.geteuid() == 0:
                launcher.append("--allow-run-as-root")
            command = launcher + command
        return command


class EngineError(Exception):
    """An engine that cannot be used (unknown, not built, or missing a launcher); the message says why."""


#: LAMMPS with the adpack plugin (pair style jkr/marshall), the decks of inputs/
LAMMPS = Engine(
    name="lammps",
    label="LAMMPS (lmp)",
    executable_env="ADPACK_LMP",
    executable_default=scenes.REPO_ROOT / "build" / "lmp",
    plugin_env="ADPACK_PLUGIN",
    plugin_default=scenes.REPO_ROOT / "build" / "adpackplugin.so",
    deck_folder=scenes.inputs_dir,
    decks=scenes.SCENE_DECKS,
    summary_prefixes=(
        "adpack deposition: settled",
        "adpack deposition: all",
        "adpack collision: result",
        "adpack model: stiffness_scale auto",
        "adpack pulloff: result",
        "WARNING: adpack",
    ),
)

#: every engine adpack runs, by name
ENGINES: dict[str, Engine] = {LAMMPS.name: LAMMPS}
#: engines planned but not built: ``--engine`` names them, and they stop with a clear message
PLANNED_ENGINES = ("liggghts",)


def engine_named(name: str) -> Engine:
    """The engine ``name``; :class:`EngineError` for a planned or an unknown one."""
    if name in ENGINES:
        return ENGINES[name]
    if name in PLANNED_ENGINES:
        raise EngineError(f"--engine {name}: not built yet (adpack has no {name} decks or build; use --engine lammps)")
    raise EngineError(f"--engine {name}: unknown engine (choose one of: {', '.join(ENGINES)})")
