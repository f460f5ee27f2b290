"""The DEM programs that run the scenes' decks: where they and their decks are, how they are started, how their
output is read.

An :class:`Engine` is everything ``adpack run`` needs to know of that program: :data:`LAMMPS` (with the
adpack plugin, the decks of ``inputs/``) and :data:`LIGGGHTS` (LIGGGHTS 3.8.0 with the jkr/marshall models
compiled in, the decks of ``inputs/liggghts/``). :func:`engine_named` looks one up by its ``--engine`` name.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from . import scenes
from .progress import LiggghtsProgress, RunProgress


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
    executable_option : str
        The ``adpack run`` option that names the program (``lmp`` for ``--lmp``).
    deck_folder : callable
        The folder of its decks (a function: it may follow the environment).
    decks : mapping
        Scene name -> deck file in that folder.
    snippets : tuple of str
        Files of that folder every deck includes; their ``variable NAME index VALUE`` lines are parameters too
        (read after the deck's own, as the program sees them).
    plugin_env, plugin_default : str, Path or None
        The contact-law plugin it loads, found like the program; None for a program with the law compiled in
        (then it takes no ``--plugin`` and its command line passes none).
    rules : mapping
        Parameter rules of this engine's decks that differ from (or add to) :data:`adpack.scenes.RULES`.
    scene_rules : mapping
        Scene name -> rules that differ in that scene only (they win over ``rules``).
    output_parser : callable
        A new parser of its screen output (``feed(line)``, see :class:`adpack.progress.RunProgress`).
    summary_prefixes : tuple of str
        Output lines starting with one of these are the run's summary, repeated after the run (and after them
        every distinct WARNING line the program printed).
    builder : Path or None
        A script that builds the program at ``executable_default`` (run as ``bash builder --build-dir DIR``),
        for a program ``scripts/setup.sh`` does not build; ``builder_time`` says how long it takes.
    """

    name: str
    label: str
    executable_env: str
    executable_default: Path
    executable_option: str
    deck_folder: Callable[[], Path]
    decks: Mapping[str, str]
    snippets: tuple[str, ...] = ()
    plugin_env: str | None = None
    plugin_default: Path | None = None
    rules: Mapping[str, scenes.Rule] = field(default_factory=dict)
    scene_rules: Mapping[str, Mapping[str, scenes.Rule]] = field(default_factory=dict)
    output_parser: Callable[[], RunProgress] = RunProgress
    summary_prefixes: tuple[str, ...] = ()
    builder: Path | None = None
    builder_time: str = ""

    @property
    def has_plugin(self) -> bool:
        """Whether the program loads the contact law as a plugin (else it is compiled in)."""
        return self.plugin_env is not None

    def executable(self, given: Path | None = None) -> Path:
        """``given``, else ``$<executable_env>``, else the default (not checked: see :meth:`missing`)."""
        return Path(given) if given is not None else Path(os.environ.get(self.executable_env, self.executable_default))

    def plugin(self, given: Path | None = None) -> Path | None:
        """``given``, else ``$<plugin_env>``, else the default (not checked); None for an engine without a
        plugin, which refuses a ``given`` one with :class:`EngineError`."""
        if not self.has_plugin:
            if given is not None:
                raise EngineError(f"--engine {self.name}: {self.label} has the contact law compiled in (no --plugin)")
            return None
        assert self.plugin_env is not None and self.plugin_default is not None
        return Path(given) if given is not None else Path(os.environ.get(self.plugin_env, self.plugin_default))

    def builds_itself(self, executable: Path | None = None) -> bool:
        """Whether the program must be built first: it has a builder, none was named (``executable`` or
        ``$<executable_env>``) and it is missing from its default place. A named program that is missing is an
        error, never built."""
        if self.builder is None or executable is not None or self.executable_env in os.environ:
            return False
        return not Path(self.executable_default).exists()

    def missing(self, executable: Path | None = None, plugin: Path | None = None) -> list[tuple[str, Path]]:
        """(what, path) of the program and plugin that do not exist, as looked up from ``executable``, ``plugin``."""
        found = [(self.label, self.executable(executable))]
        plugin_path = self.plugin(plugin)
        if plugin_path is not None:
            found.append(("the adpack plugin", plugin_path))
        return [(what, path) for what, path in found if not path.exists()]

    def deck(self, scene: str) -> Path:
        """The deck of ``scene``; :class:`adpack.scenes.ParameterError` for a scene this engine has no deck of."""
        if scene not in self.decks:
            raise scenes.ParameterError(
                f"unknown scene '{scene}' for --engine {self.name} (its scenes: {', '.join(self.decks)})"
            )
        return self.deck_folder() / self.decks[scene]

    def parameter_files(self, scene: str) -> list[Path]:
        """The deck of ``scene`` and the snippets it includes, in the order their variables are defined."""
        return [self.deck(scene)] + [self.deck_folder() / snippet for snippet in self.snippets]

    def rule(self, scene: str, name: str) -> scenes.Rule | None:
        """The rule of parameter ``name`` in ``scene`` (None: only checked as a number if its default is one)."""
        for table in (self.scene_rules.get(scene, {}), self.rules, scenes.RULES):
            if name in table:
                return table[name]
        return None

    def command(
        self, scene: str, assignments: Mapping[str, str], executable: Path, plugin: Path | None = None, np: int = 1
    ) -> list[str]:
        """The command line that runs ``scene`` with the deck variables ``assignments`` on ``np`` MPI ranks
        (run it in the run folder); ``plugin`` is passed as ``-var plugin`` to an engine that loads one."""
        command = [str(executable), "-in", str(self.deck(scene)), "-var", "inputs", str(self.deck_folder())]
        if self.has_plugin:
            if plugin is None:
                raise EngineError(f"--engine {self.name}: the command needs the plugin's path")
            command += ["-var", "plugin", str(plugin)]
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


def _built_engine(name: str, label: str, binary: str, **fields) -> Engine:
    """An engine whose executable scripts/setup*.sh puts at build/<binary>: labelled "<label> (<binary>)",
    overridden by $ADPACK_<BINARY> or --<binary>."""
    return Engine(
        name=name,
        label=f"{label} ({binary})",
        executable_env=f"ADPACK_{binary.upper()}",
        executable_default=scenes.REPO_ROOT / "build" / binary,
        executable_option=binary,
        **fields,
    )


#: LAMMPS with the adpack plugin (pair style jkr/marshall), the decks of inputs/
LAMMPS = _built_engine(
    "lammps",
    "LAMMPS",
    "lmp",
    plugin_env="ADPACK_PLUGIN",
    plugin_default=scenes.REPO_ROOT / "build" / "adpackplugin.so",
    deck_folder=scenes.inputs_dir,
    decks=scenes.SCENE_DECKS,
    snippets=(scenes.MODEL_SNIPPET,),
    scene_rules=scenes.SCENE_RULES,
    summary_prefixes=(
        "adpack deposition: settled",
        "adpack deposition: all",
        "adpack collision: result",
        "adpack model: stiffness_scale auto",
        "adpack pulloff: result",
    ),
)

#: LIGGGHTS 3.8.0 with the jkr/marshall models compiled in (scripts/setup_liggghts.sh), the decks of
#: inputs/liggghts/ (plugin/liggghts/README.md)
LIGGGHTS = _built_engine(
    "liggghts",
    "LIGGGHTS",
    "liggghts",
    deck_folder=scenes.liggghts_inputs_dir,
    decks=scenes.LIGGGHTS_SCENE_DECKS,
    snippets=(scenes.LIGGGHTS_MATERIALS_SNIPPET,),
    rules=scenes.LIGGGHTS_RULES,
    output_parser=LiggghtsProgress,
    # scripts/setup.sh builds LAMMPS and the plugin only: the first LIGGGHTS run builds LIGGGHTS
    builder=scenes.REPO_ROOT / "scripts" / "setup_liggghts.sh",
    builder_time="about 4-6 min, once",
    summary_prefixes=(
        "adpack deposition (LIGGGHTS): N =",
        "adpack deposition (LIGGGHTS): all",
        "adpack deposition (LIGGGHTS): settled",
        "adpack collision: e_n",
        "ERROR: adpack",
    ),
)

#: every engine adpack runs, by name
ENGINES: dict[str, Engine] = {engine.name: engine for engine in (LAMMPS, LIGGGHTS)}


def engine_named(name: str) -> Engine:
    """The engine ``name``; :class:`EngineError` for an unknown one."""
    if name in ENGINES:
        return ENGINES[name]
    raise EngineError(f"--engine {name}: unknown engine (choose one of: {', '.join(ENGINES)})")
