"""The DEM programs that run the scenes' decks: where they and their decks are, how they are started, how their
output is read.

An :class:`Engine` is everything ``adpack run`` needs to know of that program: :data:`LAMMPS` (with the
adpack plugin, the decks of ``inputs/``) and :data:`LIGGGHTS` (LIGGGHTS 3.8.0 with the jkr/marshall models
compiled in, the decks of ``inputs/liggghts/``). :func:`engine_named` looks one up by its ``--engine`` name.

This module owns the decks: where they are, the snippets they include, the scene parameters and defaults read
from their ``variable NAME index VALUE`` lines (:func:`deck_variables`; the deck's own lines first, as the
program sees them: for LAMMPS ``inputs/`` and ``inputs/model.lmp``, for LIGGGHTS ``inputs/liggghts/`` and
``inputs/liggghts/materials.liggghts``), and the parameter rules one engine's decks add to or change from
:data:`adpack.scenes.RULES` (:data:`SCENE_RULES`, :data:`LIGGGHTS_RULES`). It builds on :mod:`adpack.scenes`,
which imports nothing of it.
"""

from __future__ import annotations

import os
import re
import shutil
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from . import scenes
from .progress import LiggghtsProgress, RunProgress

#: repository root (postprocess/adpack/engine.py -> ../..)
REPO_ROOT = Path(__file__).resolve().parents[2]


def inputs_dir() -> Path:
    """Folder of the decks: ``$ADPACK_INPUTS`` or ``inputs/`` of this checkout."""
    return Path(os.environ.get("ADPACK_INPUTS", REPO_ROOT / "inputs")).resolve()


#: scene name -> deck file in inputs/
SCENE_DECKS: dict[str, str] = {
    "deposition": "deposition.lmp",
    "collision": "collision.lmp",
    "pulloff": "pulloff.lmp",
}

#: the shared snippet every deck includes
MODEL_SNIPPET = "model.lmp"


def liggghts_inputs_dir() -> Path:
    """Folder of the LIGGGHTS decks: ``liggghts/`` in :func:`inputs_dir`."""
    return inputs_dir() / "liggghts"


#: scene name -> LIGGGHTS deck file in inputs/liggghts/ (the scenes of SCENE_DECKS, same names)
LIGGGHTS_SCENE_DECKS: dict[str, str] = {
    "deposition": "deposition.liggghts",
    "collision": "collision.liggghts",
    "pulloff": "pulloff.liggghts",
}

#: the material snippet every LIGGGHTS deck includes
LIGGGHTS_MATERIALS_SNIPPET = "materials.liggghts"

#: deck variables the runner sets itself (paths, the checkpoint of --resume), not user parameters
RUNNER_VARIABLES = frozenset({"inputs", "plugin", "resume"})

_INDEX_LINE = re.compile(r'^\s*variable\s+(\w+)\s+index\s+("[^"]*"|\S+)(?:\s*#\s*(.*))?')

#: rules that differ in one scene: the collision deck chooses the tangential effects itself by default
SCENE_RULES: dict[str, dict[str, scenes.Rule]] = {
    "collision": {
        name: scenes.Rule("choice", choices=("on", "off", "auto")) for name in ("sliding", "rolling", "twisting")
    },
}


#: rules of the LIGGGHTS decks (inputs/liggghts/) that differ from or add to RULES
LIGGGHTS_RULES: dict[str, scenes.Rule] = {
    "r": scenes.positive(),
    "dt": scenes.positive(),
    "steps": scenes.Rule("int", low=1),
    "delta0": scenes.Rule("float"),  # start overlap [m]; negative = a gap
    "v_pull": scenes.positive(),  # no automatic speed in this deck: 0 would never break the contact
    "seed": scenes.Rule("int", low=10001, prime=True),  # LIGGGHTS stops without a readable message otherwise
    "insertion": scenes.Rule("choice", choices=("create", "rate")),
    "model": scenes.Rule("text"),  # the collision and pull-off decks' model string and settings
    "settings": scenes.Rule("text"),
}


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
        Parameter rules of this engine's decks that differ from (or add to) :data:`adpack.scenes.RULES`
        (e.g. :data:`LIGGGHTS_RULES`).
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
        executable_default=REPO_ROOT / "build" / binary,
        executable_option=binary,
        **fields,
    )


#: LAMMPS with the adpack plugin (pair style jkr/marshall), the decks of inputs/
LAMMPS = _built_engine(
    "lammps",
    "LAMMPS",
    "lmp",
    plugin_env="ADPACK_PLUGIN",
    plugin_default=REPO_ROOT / "build" / "adpackplugin.so",
    deck_folder=inputs_dir,
    decks=SCENE_DECKS,
    snippets=(MODEL_SNIPPET,),
    scene_rules=SCENE_RULES,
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
    deck_folder=liggghts_inputs_dir,
    decks=LIGGGHTS_SCENE_DECKS,
    snippets=(LIGGGHTS_MATERIALS_SNIPPET,),
    rules=LIGGGHTS_RULES,
    output_parser=LiggghtsProgress,
    # scripts/setup.sh builds LAMMPS and the plugin only: the first LIGGGHTS run builds LIGGGHTS
    builder=REPO_ROOT / "scripts" / "setup_liggghts.sh",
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


def _engine(engine: Engine | str | None) -> Engine:
    if engine is None:
        return LAMMPS
    return engine_named(engine) if isinstance(engine, str) else engine


def deck_path(scene: str, engine: Engine | str | None = None) -> Path:
    """Path of the deck of ``scene`` for ``engine`` (default LAMMPS); :class:`adpack.scenes.ParameterError` for a
    scene it has no deck of."""
    return _engine(engine).deck(scene)


def deck_variables(scene: str, engine: Engine | str | None = None) -> dict[str, str]:
    """The user parameters of ``scene`` in ``engine``'s deck (default LAMMPS): name -> default text, in the
    order the program defines them.

    Read from the deck's and its snippets' top-level ``variable NAME index VALUE`` lines; the first
    definition wins (LAMMPS and LIGGGHTS ignore a later ``index`` definition of a set variable). A quoted
    default is given without its quotes.
    """
    return {name: default for name, (default, _) in _deck_index_lines(scene, _engine(engine)).items()}


def deck_variable_notes(scene: str, engine: Engine | str | None = None) -> dict[str, str]:
    """name -> the deck's comment on that variable (empty if none; a later definition's if the first has none)."""
    return {name: note for name, (_, note) in _deck_index_lines(scene, _engine(engine)).items()}


def _deck_index_lines(scene: str, engine: Engine) -> dict[str, tuple[str, str]]:
    found: dict[str, tuple[str, str]] = {}
    for path in engine.parameter_files(scene):
        for line in path.read_text().splitlines():
            match = _INDEX_LINE.match(line)
            if not match:
                continue
            name, default, note = match.group(1), match.group(2), (match.group(3) or "").strip()
            if len(default) >= 2 and default[0] == default[-1] == '"':
                default = default[1:-1]
            if name not in found:
                found[name] = (default, note)
            elif not found[name][1] and note:
                found[name] = (found[name][0], note)
    for name in RUNNER_VARIABLES:
        found.pop(name, None)
    return found


def validate(scene: str, values: dict[str, str], engine: Engine | str | None = None) -> None:
    """Raise :class:`adpack.scenes.ParameterError` for the first parameter of ``values`` that ``engine``'s deck of
    ``scene`` (default LAMMPS) does not have, or that it does not admit (:func:`adpack.scenes.check_value`)."""
    engine = _engine(engine)
    known = deck_variables(scene, engine)
    for name, text in values.items():
        if name not in known:
            raise scenes.ParameterError(
                f"unknown parameter --{name} for scene {scene} with --engine {engine.name} "
                f"(its parameters: {', '.join(sorted(known))})"
            )
        scenes.check_value(name, text, engine.rule(scene, name), known[name])
