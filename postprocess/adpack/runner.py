"""``adpack run SCENE [--param value ...]``: run a deck in LAMMPS (``inputs/``, the default) or, with
``--engine liggghts``, in LIGGGHTS (``inputs/liggghts/``), in a fresh run folder.

Parameter flags are named as the deck's variables (``--N 300 --rp 1e-6 --w 0.03 --U0 0.5``; list them with
``--list-params``). ``--Ad`` derives U0 from the adhesion number Ad = w/(2 rho U0^2 R), R = rp/2, with the
run's rp, w and rho. The run folder (``--out``, default ``runs/<scene>-<timestamp>``) receives
``command.txt`` (the exact command line), ``params.json`` (every deck variable and derived value, written
by the deck itself; LIGGGHTS's collision and pull-off decks write none, and the folder's one records what
was asked for), the program's log, ``screen.txt``, the deck's outputs, and ``run.json`` (wall time, steps,
particle-steps per second, exit status). An existing non-empty folder is never reused.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from datetime import datetime
from pathlib import Path

from adpack import deck_numbers, engine_build, formulas, scene_bounds, scenes
from adpack.engine import (
    ENGINES,
    LAMMPS,
    RUNNER_VARIABLES,
    SCENE_DECKS,
    Engine,
    EngineError,
    deck_variable_notes,
    deck_variables,
    engine_named,
    validate,
)
from adpack.interrupts import Interrupted, SignalForwarder, signal_name
from adpack.progress import ProgressDisplay, RunProgress
from adpack.run_lock import RUN_LOCK, FolderLock, FolderLocked

#: cli.py hands the unparsed ``--name value`` pairs to this module in ``args.extra``
ACCEPTS_EXTRA = True


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``adpack run``; scene parameters (``--NAME VALUE``) are taken from the leftovers."""
    parser.allow_abbrev = False  # --N must never be read as an abbreviation of --np
    parser.add_argument("scene", nargs="?", help=f"one of: {', '.join(SCENE_DECKS)} (not with --resume)")
    parser.add_argument(
        "--resume",
        type=Path,
        default=None,
        metavar="RUN_DIR",
        help="continue an interrupted deposition in RUN_DIR from its newest checkpoint (a run made with "
        "--restart_every N; docs/notes/cli-resume.md); it ends where the uninterrupted run would",
    )
    parser.add_argument("--engine", default=LAMMPS.name, metavar="NAME",
                        help="the DEM program: lammps (default, the decks of inputs/) or liggghts "
                        "(the decks of inputs/liggghts/; their own parameters, see --list-params)")  # fmt: skip
    parser.add_argument("--np", type=int, default=1, metavar="N", help="MPI ranks (runs under mpirun if > 1)")
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="DIR",
        help="run folder (default runs/<scene>-<timestamp>); must not exist or be empty",
    )
    parser.add_argument(
        "--lmp",
        type=Path,
        default=None,
        metavar="PATH",
        help="LAMMPS executable (default $ADPACK_LMP or build/lmp of this checkout)",
    )
    parser.add_argument(
        "--liggghts",
        type=Path,
        default=None,
        metavar="PATH",
        help="LIGGGHTS executable for --engine liggghts (default $ADPACK_LIGGGHTS or build/liggghts)",
    )
    parser.add_argument(
        "--plugin",
        type=Path,
        default=None,
        metavar="PATH",
        help="adpackplugin.so (LAMMPS; default $ADPACK_PLUGIN or build/adpackplugin.so)",
    )
    parser.add_argument(
        "--Ad",
        type=float,
        default=None,
        metavar="AD",
        help="deposition: derive U0 from the adhesion number Ad = w/(2 rho U0^2 R), R = rp/2",
    )
    parser.add_argument(
        "--fidelity",
        choices=("fast", "physical"),
        default="fast",
        help="fast (default): the decks' validated fast setting (deposition: stiffness_scale auto and "
        "dt_factor auto, docs/accuracy_cost.md); physical: the unscaled material at the time step of "
        "physics.md 12.5 (stiffness_scale 1, dt_factor 0.02)",
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="run values beyond the soft bounds of the scene (a time step above 10x the advice of physics.md 12.5, "
        "an impact whose Hertz overlap exceeds the radius; docs/notes/cli-bad-input.md); LAMMPS's integer limits and "
        "a box too small for N are never overridden",
    )
    parser.add_argument("--dry-run", action="store_true", help="check the arguments, print the command, run nothing")
    parser.add_argument("--list-params", action="store_true", help="list the scene's parameters and defaults")
    parser.epilog = "Scene parameters: --NAME VALUE for any deck variable (see --list-params)."


#: what ``--fidelity physical`` fixes: the unscaled material at the time step of physics.md 12.5
PHYSICAL_FIDELITY = {"stiffness_scale": "1", "dt_factor": f"{formulas.RESOLVED_DT_FACTOR:g}"}


class RunError(Exception):
    """Bad arguments or an unusable environment; the message says what to change."""


def parse_scene_parameters(extra: list[str]) -> dict[str, str]:
    """Turn ``['--N', '300', '--w=0.03']`` into ``{'N': '300', 'w': '0.03'}`` (order kept)."""
    values: dict[str, str] = {}
    i = 0
    while i < len(extra):
        token = extra[i]
        if not token.startswith("--") or len(token) == 2:
            raise RunError(f"unexpected argument '{token}' (scene parameters are given as --NAME VALUE)")
        name, sep, value = token[2:].partition("=")
        if not sep:
            if i + 1 >= len(extra):
                raise RunError(f"--{name} needs a value")
            value = extra[i + 1]
            i += 1
        i += 1
        if name in values:
            raise RunError(f"--{name} given twice ({values[name]} and {value})")
        if name in RUNNER_VARIABLES:
            raise RunError(f"--{name} is set by adpack run itself (use --plugin PATH for the plugin)")
        values[name] = value
    return values


def resolve_parameters(scene: str, values: dict[str, str], Ad: float | None, engine: Engine = LAMMPS) -> dict[str, str]:
    """Validate ``values`` for ``engine``'s deck of ``scene`` and apply ``--Ad``; return the -var assignments."""
    try:
        validate(scene, values, engine)
    except scenes.ParameterError as exc:
        raise RunError(str(exc)) from None
    values = {name: scenes.deck_value(text) for name, text in values.items()}
    if Ad is None:
        return dict(values)
    if scene != "deposition":
        raise RunError(f"--Ad applies to the deposition scene only (not {scene})")
    if "U0" in values:
        raise RunError(f"give either --Ad or --U0, not both (--Ad {Ad:g}, --U0 {values['U0']})")
    defaults = deck_variables(scene, engine)

    def number(name: str) -> float:
        return float(values.get(name, defaults[name]))

    try:
        U0 = scenes.injection_speed_for(Ad, number("w"), number("rho"), number("rp"))
    except scenes.ParameterError as exc:
        raise RunError(str(exc)) from None
    resolved = dict(values)
    resolved["U0"] = f"{U0:.12g}"
    return resolved


def _check_bounds(engine: Engine, args: argparse.Namespace, values: dict[str, str], assignments: dict[str, str]):
    """The scene's bounds (:mod:`adpack.scene_bounds`) on a LAMMPS run; RunError beyond one, the soft bounds
    that ``--force`` overrode otherwise."""
    if engine is not LAMMPS:
        return ()
    given = dict(values)
    if args.Ad is not None:
        given["U0"] = f"{assignments['U0']} (from --Ad {args.Ad:g})"
    try:
        return scene_bounds.check(args.scene, assignments, given, getattr(args, "force", False)).overridden
    except scene_bounds.BoundError as exc:
        raise RunError(f"{exc}; or --force to run it anyway" if exc.forceable else str(exc)) from None
    except deck_numbers.HostUnavailable as exc:
        raise RunError(str(exc)) from None


def _tools(engine: Engine, args: argparse.Namespace) -> tuple[Path, Path | None, bool]:
    """The engine's program and plugin (given, else from the environment or the checkout) and whether the program
    must be built first (:meth:`adpack.engine.Engine.builds_itself`); RunError if one is missing (and will not be
    built) or if an option names another engine's program."""
    for other in ENGINES.values():
        if other is not engine and getattr(args, other.executable_option, None) is not None:
            raise RunError(
                f"--{other.executable_option} is {other.label}'s executable; with --engine {engine.name} "
                f"use --{engine.executable_option}"
            )
    given = getattr(args, engine.executable_option, None)
    plugin = engine.plugin(getattr(args, "plugin", None))  # EngineError for a --plugin it cannot take
    to_build = engine.builds_itself(given)
    for what, path in engine.missing(given, plugin):
        if to_build and path == engine.executable(given):
            continue
        setup = "scripts/setup.sh" if engine.builder is None else f"scripts/setup.sh or {engine.builder.name}"
        raise RunError(f"{what} not found at {path}: run `bash {setup}` (or pass its path)")
    return engine.executable(given).absolute(), None if plugin is None else plugin.absolute(), to_build


def timestamped_folder(parent: str, name: str) -> Path:
    """``<parent>/<name>-<YYYYmmdd-HHMMSS>`` under the current directory, suffixed if taken."""
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    folder = Path(parent) / f"{name}-{stamp}"
    suffix = 2
    while folder.exists():
        folder = Path(parent) / f"{name}-{stamp}-{suffix}"
        suffix += 1
    return folder


def default_run_folder(scene: str) -> Path:
    """``runs/<scene>-<YYYYmmdd-HHMMSS>`` under the current directory, suffixed if taken."""
    return timestamped_folder("runs", scene)


@dataclass
class RunReport:
    """What ``run.json`` records of a run: the request, the command, the exit status and its cost.

    ``status`` is ``ok``, ``failed`` (the program's exit code, or an ERROR line) or ``interrupted`` (SIGINT or
    SIGTERM, named in ``signal``; ``returncode`` is then 128 + its number). ``final_step``, ``final_time_s``,
    ``atoms`` and ``inserted`` are the last state the program reported.
    """

    scene: str
    assignments: dict[str, str]
    Ad_requested: float | None
    np: int
    command: list[str]
    returncode: int
    wall_time_s: float
    final_step: int | None
    final_time_s: float | None
    particle_steps: float
    particle_steps_per_s: float | None
    engine: str = LAMMPS.name
    status: str = "ok"
    signal: str | None = None
    atoms: int | None = None
    inserted: int | None = None
    resumed_from: dict | None = None  # --resume: the checkpoint ({"checkpoint", "step", "phase"})
    earlier: list[dict] = field(default_factory=list)  # --resume: the run.json records of the earlier parts

    def write(self, folder: Path) -> None:
        """Write run.json atomically (a temporary file renamed over it: a reader never sees half of one)."""
        temporary = folder / f".run.json.{os.getpid()}"
        temporary.write_text(json.dumps(asdict(self), indent=2) + "\n")
        os.replace(temporary, folder / "run.json")


def _environment() -> dict[str, str]:
    env = dict(os.environ)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return env


def _stream(
    engine: Engine,
    command: list[str],
    folder: Path,
    scene: str,
    forwarder: SignalForwarder,
    lock: FolderLock,
    screen_name: str = "screen.txt",
) -> tuple[int | None, RunProgress, list[str]]:
    """Run ``command`` in ``folder``, teeing its output to ``screen_name`` and following the progress.

    The program is registered with ``forwarder`` (a signal stops it) and ``lock`` (the folder stays locked while
    it lives). Returns its exit code (None if a signal came before it started), the progress and the summary lines.
    """
    progress = engine.output_parser()
    display = ProgressDisplay(scene)
    summaries: list[str] = []
    with open(folder / screen_name, "w") as screen:
        if forwarder.received is not None:
            return None, progress, summaries
        # errors="replace": a program that prints bytes that are not UTF-8 (LIGGGHTS does, after some of its
        # errors) must not end the run with a decoding traceback instead of its own message
        process = subprocess.Popen(
            command,
            cwd=folder,
            env=_environment(),
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            text=True,
            errors="replace",
            bufsize=1,
        )
        forwarder.add(process)
        try:
            lock.add([process.pid], engine.name)
            assert process.stdout is not None
            for line in process.stdout:
                screen.write(line)
                if progress.feed(line):
                    display.update(progress)
                text = line.strip()
                if text.startswith(engine.summary_prefixes):
                    summaries.append(text)
        finally:
            returncode = process.wait()
            forwarder.discard(process)
    display.close(progress, final_line=forwarder.received is None)
    return returncode, progress, summaries


def distinct_lines(lines: list[str]) -> list[str]:
    """Each distinct line once, in the order of first appearance, with ``(printed N times)`` if repeated."""
    counts: dict[str, int] = {}
    for line in lines:
        counts[line] = counts.get(line, 0) + 1
    return [line if n == 1 else f"{line} (printed {n} times)" for line, n in counts.items()]


def run(args: argparse.Namespace, forwarder: SignalForwarder | None = None) -> int:
    """Check everything, create the run folder, run the engine's program; return the exit code.

    ``forwarder`` records a SIGINT or SIGTERM and stops the program (default: one without handlers)."""
    forwarder = forwarder if forwarder is not None else SignalForwarder()
    if getattr(args, "resume", None) is not None:
        return resume(args, forwarder)
    if args.scene is None:
        raise RunError(f"give a scene ({', '.join(SCENE_DECKS)}), or --resume RUN_DIR")
    engine = engine_named(getattr(args, "engine", LAMMPS.name))
    engine.deck(args.scene)  # unknown scene -> ParameterError
    values = parse_scene_parameters(list(getattr(args, "extra", []) or []))
    if args.list_params:
        notes = deck_variable_notes(args.scene, engine)
        defaults = deck_variables(args.scene, engine)
        width = max(17, *(len(name) for name in defaults))  # one column for the values, whatever the names
        for name, default in defaults.items():
            print(f"--{name:<{width}} {default:<20} {notes[name]}".rstrip())
        return 0
    assignments = resolve_parameters(args.scene, values, args.Ad, engine)
    defaults = deck_variables(args.scene, engine)
    if getattr(args, "fidelity", "fast") == "physical":
        for name, value in PHYSICAL_FIDELITY.items():
            if name not in defaults:
                continue
            if name in values and float(scenes.deck_value(values[name])) != float(value):
                raise RunError(f"--fidelity physical runs {name} {value}, not --{name} {values[name]}")
            assignments[name] = value
    if args.np < 1:
        raise RunError(f"--np {args.np}: must be >= 1")
    overridden = _check_bounds(engine, args, values, assignments)
    executable, plugin, to_build = _tools(engine, args)
    command = engine.command(args.scene, assignments, executable, plugin, args.np)
    folder = args.out if args.out is not None else default_run_folder(args.scene)
    if folder.exists() and (not folder.is_dir() or any(folder.iterdir())):
        raise RunError(f"run folder {folder} exists and is not empty: choose another --out")
    for note in overridden:
        print(f"adpack run {args.scene}: --force: running beyond a bound: {note}", file=sys.stderr)
    if args.dry_run:
        if to_build:
            print(f"# {engine_build.build_message(engine)} (the run does that first)")
        print(shlex.join(command))
        print(f"# run folder: {folder}")
        return 0

    _check_signal(forwarder, args.scene, None)
    if to_build:
        engine_build.build(engine, forwarder)
    folder.mkdir(parents=True, exist_ok=True)
    folder = folder.resolve()
    lock = FolderLock.acquire(folder, RUN_LOCK, sys.stderr)
    try:
        (folder / "command.txt").write_text(f"# cd {folder}\n{shlex.join(command)}\n")
        # The deck overwrites this with every variable and derived value once LAMMPS has read them; until then
        # (or if LAMMPS fails first) it records what was asked for.
        (folder / "params.json").write_text(json.dumps({"scene": args.scene, **assignments}, indent=2) + "\n")

        shown = {name: assignments.get(name, defaults.get(name)) for name in PHYSICAL_FIDELITY if name in defaults}
        setting = ", ".join(f"{name} {'auto' if v == scenes.AUTO_VALUE else v}" for name, v in shown.items())
        print(
            f"adpack run {args.scene}: fidelity {getattr(args, 'fidelity', 'fast')}: {setting} "
            "(the values used are in params.json and the log)",
            flush=True,
        )
        report = RunReport(args.scene, assignments, args.Ad, args.np, command, 0, 0.0, None, None, 0.0, None,
                           engine.name)  # fmt: skip
        return _execute(engine, report, folder, forwarder, lock)
    finally:
        lock.release()


@dataclass(frozen=True)
class Checkpoint:
    """A checkpoint the deposition deck wrote (restart.<slot> and restart.<slot>.state)."""

    slot: str
    step: int
    phase: str

    @property
    def name(self) -> str:
        return f"restart.{self.slot}"


_STATE_STEP = re.compile(r"^variable resume_step equal (\d+)$", re.M)
_STATE_PHASE = re.compile(r"^variable resume_phase string (\w+)$", re.M)


def newest_checkpoint(folder: Path) -> Checkpoint | None:
    """The newest complete checkpoint of a deposition run folder, or None.

    The deck writes a checkpoint's restart file and its .state under temporary names and renames the restart file
    first (inputs/deposition.lmp, label checkpoint), so the .state with the highest step names a complete one.
    """
    found = []
    for slot in ("a", "b"):
        try:
            text = (folder / f"restart.{slot}.state").read_text()
        except OSError:
            continue
        step, phase = _STATE_STEP.search(text), _STATE_PHASE.search(text)
        if step and phase and (folder / f"restart.{slot}").is_file():
            found.append(Checkpoint(slot, int(step.group(1)), phase.group(1)))
    return max(found, key=lambda checkpoint: checkpoint.step) if found else None


def _read_json_object(path: Path) -> dict | None:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _recorded_command(folder: Path) -> list[str]:
    """The command line of the run in ``folder`` (command.txt, written before the program starts)."""
    try:
        lines = [line for line in (folder / "command.txt").read_text().splitlines() if not line.startswith("#")]
    except OSError:
        raise RunError(f"--resume {folder}: not an adpack run folder (no command.txt)") from None
    if not lines or not lines[0].strip():
        raise RunError(f"--resume {folder}: command.txt holds no command")
    return shlex.split(lines[0])


def resume(args: argparse.Namespace, forwarder: SignalForwarder) -> int:
    """``adpack run --resume RUN_DIR``: continue a deposition from its newest checkpoint, in its own folder.

    The command is the recorded one with ``-var resume <slot>`` (the deck reads the checkpoint's restart file and
    loop counters) and its own log; the output goes to ``screen.resume-<k>.txt`` and ``log.resume-<k>.lammps``
    (the earlier parts' files stay), run.json is the continued run's with the earlier records in ``earlier``.
    """
    folder = Path(args.resume)
    extra = list(getattr(args, "extra", []) or [])
    if args.scene is not None and args.scene not in SCENE_DECKS:
        extra.append(args.scene)  # argparse gave the value of an unknown --NAME to the optional scene
    given = [f"the scene {args.scene}"] if args.scene in SCENE_DECKS else []
    if extra:
        given.append(" ".join(extra))
    for option, value, default in (("--out", args.out, None), ("--Ad", args.Ad, None), ("--np", args.np, 1),
                                   ("--lmp", args.lmp, None), ("--plugin", args.plugin, None),
                                   ("--liggghts", getattr(args, "liggghts", None), None),
                                   ("--engine", getattr(args, "engine", LAMMPS.name), LAMMPS.name),
                                   ("--fidelity", getattr(args, "fidelity", "fast"), "fast"),
                                   ("--force", getattr(args, "force", False), False)):  # fmt: skip
        if value != default:
            given.append(option)
    if given:
        raise RunError(f"--resume {folder} continues the run as it was started: not with {', '.join(given)}")
    if not folder.is_dir():
        raise RunError(f"--resume {folder}: no such run folder")
    folder = folder.resolve()
    command = _recorded_command(folder)
    deck = command[command.index("-in") + 1] if "-in" in command else ""
    if Path(deck).name != SCENE_DECKS["deposition"]:
        raise RunError(f"--resume {folder}: only a deposition continues from a checkpoint (this run's deck: {deck})")
    lock = FolderLock.acquire(folder, RUN_LOCK, sys.stderr)
    try:
        record = _read_json_object(folder / "run.json")
        if record is not None and record.get("status", "ok" if record.get("returncode") == 0 else "failed") == "ok":
            raise RunError(f"--resume {folder}: the run has finished (run.json status ok): nothing to continue")
        checkpoint = newest_checkpoint(folder)
        if checkpoint is None:
            raise RunError(
                f"--resume {folder}: no checkpoint (restart.a/b with its .state): the run was started without "
                "--restart_every N, or stopped before its first checkpoint; start it again"
            )
        part = 1 + sum(1 for _ in folder.glob("screen.resume-*.txt"))
        command = [*command, "-var", "resume", checkpoint.slot, "-log", f"log.resume-{part}.lammps"]
        screen = f"screen.resume-{part}.txt"
        if args.dry_run:
            print(shlex.join(command))
            print(f"# run folder: {folder} (output {screen})")
            return 0
        earlier = (
            list(record.get("earlier", [])) + [{k: v for k, v in record.items() if k != "earlier"}] if record else []
        )
        assignments = dict(record.get("assignments", {})) if record else _assignments_of(command)
        np = int(command[command.index("-np") + 1]) if "-np" in command else 1
        report = RunReport("deposition", assignments, record.get("Ad_requested") if record else None, np, command,
                           0, 0.0, None, None, 0.0, None, LAMMPS.name,
                           resumed_from={"checkpoint": checkpoint.name, "step": checkpoint.step,
                                         "phase": checkpoint.phase},
                           earlier=earlier)  # fmt: skip
        print(
            f"adpack run deposition: continuing {folder} from {checkpoint.name} (step {checkpoint.step}, "
            f"{checkpoint.phase} phase); output in {screen}",
            flush=True,
        )
        return _execute(LAMMPS, report, folder, forwarder, lock, screen)
    finally:
        lock.release()


def _assignments_of(command: list[str]) -> dict[str, str]:
    """The ``-var NAME VALUE`` pairs of a command that are scene parameters."""
    pairs = {command[i + 1]: command[i + 2] for i, word in enumerate(command[:-2]) if word == "-var"}
    return {name: value for name, value in pairs.items() if name not in RUNNER_VARIABLES}


def _check_signal(forwarder: SignalForwarder, scene: str, folder: Path | None) -> None:
    """Raise :class:`Interrupted` if a signal came (before anything was started)."""
    if forwarder.received is not None:
        where = f"; run folder {folder}" if folder is not None else "; nothing was started"
        raise Interrupted(forwarder.received, f"adpack run {scene}: interrupted by "
                          f"{signal_name(forwarder.received)}{where}")  # fmt: skip


def _execute(
    engine: Engine,
    report: RunReport,
    folder: Path,
    forwarder: SignalForwarder,
    lock: FolderLock,
    screen_name: str = "screen.txt",
) -> int:
    """Run ``report.command`` in ``folder``, complete ``report`` into run.json, print the outcome; return the exit
    code (raise :class:`Interrupted` after a signal, run.json written)."""
    scene = report.scene
    started = time.monotonic()
    exit_status, progress, summaries = _stream(engine, report.command, folder, scene, forwarder, lock, screen_name)
    wall = time.monotonic() - started
    report.wall_time_s = wall
    report.final_step, report.final_time_s = progress.step, progress.sim_time
    report.atoms, report.inserted = progress.atoms, progress.inserted
    report.particle_steps = progress.particle_steps
    report.particle_steps_per_s = progress.particle_steps / wall if wall > 0 else None
    if forwarder.received is not None:
        report.status, report.signal = "interrupted", signal_name(forwarder.received)
        report.returncode = 128 + forwarder.received
        report.write(folder)
        state = []
        if progress.step is not None:
            state.append(f"at step {progress.step}")
        if progress.sim_time is not None:
            state.append(f"t = {progress.sim_time:.4g} s")
        if progress.inserted is not None and "N" in progress.plan:
            state.append(f"{progress.inserted}/{int(progress.plan['N'])} inserted")
        where = f" ({', '.join(state)})" if state else ""
        checkpoint = newest_checkpoint(folder) if scene == "deposition" else None
        hint = (
            f"; adpack run --resume {folder} continues it from {checkpoint.name} (step {checkpoint.step})"
            if checkpoint is not None
            else ""
        )
        raise Interrupted(
            forwarder.received,
            f"adpack run {scene}: interrupted by {report.signal}{where} after {wall:.1f} s; run.json of {folder} "
            f"says status interrupted{hint}",
        )
    assert exit_status is not None
    # A deck that reports an ERROR line fails even if the program exits 0 (LIGGGHTS has no `quit N`).
    returncode = exit_status if exit_status != 0 or not progress.errors else 1
    report.returncode = returncode
    report.status = "ok" if returncode == 0 else "failed"
    report.write(folder)
    for line in summaries:
        print(line)
    for line in distinct_lines(progress.warnings):
        print(line)
    if returncode != 0:
        shown = progress.errors[:3] or ["(no ERROR line; see screen.txt)"]
        for line in shown:
            print(line, file=sys.stderr)
        why = f"exit {exit_status}" if exit_status != 0 else "an ERROR line, exit 0"
        print(f"adpack run {scene}: {engine.label} failed ({why}); run folder {folder}", file=sys.stderr)
        return returncode
    print(f"adpack run {scene}: done in {wall:.1f} s; run folder {folder}")
    return 0


def main(args: argparse.Namespace) -> int:
    """Entry point of ``adpack run``: returns 0 on success, 2 on bad arguments, the program's code on failure
    (1 if it exited 0 after an ERROR line), 128 + the signal number after SIGINT or SIGTERM."""
    with SignalForwarder() as forwarder:
        try:
            return run(args, forwarder)
        except (RunError, EngineError, scenes.ParameterError) as exc:
            print(f"adpack run: {exc}", file=sys.stderr)
            return 2
        except FolderLocked as exc:
            print(f"adpack run: {exc}", file=sys.stderr)
            return 2
        except Interrupted as exc:
            print(str(exc), file=sys.stderr, flush=True)
            return exc.exit_code
