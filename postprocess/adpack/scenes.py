"""The scenes ``adpack run`` can launch, their deck variables, and the checks on user values.

The decks are the single source of truth: a scene's parameters and their defaults are read from the
``variable NAME index VALUE`` lines of its deck and of the snippets it includes (the deck's own lines first,
as the program sees them): for LAMMPS the decks of ``inputs/`` and ``inputs/model.lmp``, for LIGGGHTS those
of ``inputs/liggghts/`` and ``inputs/liggghts/materials.liggghts`` (the engine picks; :mod:`adpack.engine`).
This module adds what a deck cannot say: which values are admissible, so that bad input stops before the
program starts, and the U0 of a requested adhesion number Ad = w / (2 rho_p U0^2 R), R = rp / 2 (design.md;
seed section 3; the formula is :mod:`adpack.formulas`).
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from . import formulas
from .formulas import adhesion_number as adhesion_number  # re-exported for the scenes' users

if TYPE_CHECKING:
    from .engine import Engine

#: repository root (postprocess/adpack/scenes.py -> ../..)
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


class ParameterError(ValueError):
    """A user-supplied scene parameter is unknown or out of range; the message names it and its value."""


@dataclass(frozen=True)
class Rule:
    """What a parameter admits: a kind and an interval (``None`` = unbounded)."""

    kind: str  # "int", "float", "choice" or "text" (any value, e.g. a deck's model string)
    low: float | None = None
    high: float | None = None
    low_open: bool = False  # True: low itself is excluded
    high_open: bool = False
    choices: tuple[str, ...] = ()
    words: tuple[str, ...] = ()  # words a number rule also accepts (e.g. "auto")
    prime: bool = False  # an int rule for a prime (LIGGGHTS's random seeds)

    def check(self, name: str, text: str) -> None:
        """Raise :class:`ParameterError` unless ``text`` is an admissible value of parameter ``name``."""
        if text in self.words or self.kind == "text":
            return
        if self.kind == "choice":
            if text not in self.choices:
                raise ParameterError(f"--{name} {text}: must be one of {', '.join(self.choices)}")
            return
        try:
            value = int(text) if self.kind == "int" else float(text)
        except ValueError:
            what = "an integer" if self.kind == "int" else "a number"
            words = [word for word in self.words if not _is_number(word)]
            if words:
                what += " or " + " or ".join(words)
            raise ParameterError(f"--{name} {text}: must be {what}") from None
        if not math.isfinite(value):
            raise ParameterError(f"--{name} {text}: must be finite")
        if self.low is not None and (value < self.low or (self.low_open and value == self.low)):
            raise ParameterError(f"--{name} {text}: must be {self._range_text()}")
        if self.high is not None and (value > self.high or (self.high_open and value == self.high)):
            raise ParameterError(f"--{name} {text}: must be {self._range_text()}")
        if self.prime and not is_prime(int(value)):
            raise ParameterError(f"--{name} {text}: must be a prime")

    def _range_text(self) -> str:
        if self.low is not None and self.high is not None:
            left = "(" if self.low_open else "["
            right = ")" if self.high_open else "]"
            return f"in {left}{self.low:g}, {self.high:g}{right}"
        if self.low is not None:
            return ("> " if self.low_open else ">= ") + f"{self.low:g}"
        return ("< " if self.high_open else "<= ") + f"{self.high:g}"


def _positive(kind: str = "float") -> Rule:
    return Rule(kind, low=0.0, low_open=True)


def _nonnegative(kind: str = "float") -> Rule:
    return Rule(kind, low=0.0)


_ON_OFF = Rule("choice", choices=("on", "off"))

#: how a deck spells "auto" for a numeric variable (LAMMPS's if cannot compare a word with a number);
#: ``adpack run --g auto`` passes it as this value
AUTO_VALUE = "-1"


def deck_value(text: str) -> str:
    """The text a deck gets for a user value: ``auto`` becomes :data:`AUTO_VALUE`."""
    return AUTO_VALUE if text == "auto" else text


#: admissible values of the material keywords (model.lmp; physics.md §1). The pair style checks the same
#: ranges (its table in plugin/; tests/python/test_rules_material_ranges.py compares the two).
MATERIAL_RULES: dict[str, Rule] = {
    "E": _positive(),
    "nu": Rule("float", low=-1.0, high=0.5, low_open=True, high_open=True),
    "w": _nonnegative(),
    "e": Rule("float", low=0.0, high=1.0, low_open=True),
    "mu": _nonnegative(),
    "theta": _nonnegative(),
}

#: admissible values of the deck variables (physics.md §1, design.md "Bad input"); a variable missing here
#: is checked only as a number if its default is one.
RULES: dict[str, Rule] = {
    **MATERIAL_RULES,
    # model rules and numerics (model.lmp)
    "twist_limit": _nonnegative(),
    "rolling_damping": _nonnegative(),
    "adhesion": _ON_OFF,
    "sliding": _ON_OFF,
    "rolling": _ON_OFF,
    "twisting": _ON_OFF,
    "damping": Rule("choice", choices=("on", "off", "marshall")),
    "break": Rule("choice", choices=("neck", "pulloff")),
    "events": Rule("choice", choices=("step", "exact")),
    "dt_factor": Rule("float", low=0.0, low_open=True, words=("auto", AUTO_VALUE)),
    "skin_factor": _positive(),
    "stiffness_scale": Rule("float", low=0.0, high=1.0, low_open=True, words=("auto", AUTO_VALUE)),
    "stiffness_similarity": Rule("choice", choices=("quasistatic", "impact")),
    # deposition
    "N": Rule("int", low=1),
    "rp": _positive(),
    "rho": _positive(),
    "U0": _positive(),
    "g": Rule("float", low=0.0, low_open=True, words=("auto", AUTO_VALUE)),  # g = 0 cannot settle a packing
    "L_rp": Rule("float", low=2.0, low_open=True),
    "H_L": _positive(),
    "seed": Rule("int", low=1),
    "size_dist": Rule("choice", choices=("mono", "lognormal", "uniform")),
    "size_sigma": Rule("float", low=1.0, low_open=True),  # a geometric standard deviation: > 1
    "size_cut": _positive(),
    "size_spread": Rule("float", low=0.0, high=1.0, low_open=True, high_open=True),
    "size_classes": Rule("int", low=2),
    "insert_clearance": _positive(),
    "flux_side_rp": _positive(),
    "insert_interval": Rule("float", low=0.0, low_open=True, words=("auto", AUTO_VALUE)),
    "settle_speed": _positive(),
    "settle_periods": _positive(),
    "settle_disp": _positive(),
    "settle_network": _nonnegative("int"),  # windows of the network criterion; 0 = off
    "settle_mobilisation": Rule("float", low=0.0, high=1.0, low_open=True),
    "max_steps": _nonnegative("int"),
    "thermo_every": _nonnegative("int"),
    "dump_every": _nonnegative("int"),
    "restart_every": _nonnegative("int"),
    # collision
    "r1": _positive(),
    "r2": _positive(),
    "V": _positive(),
    "b": Rule("float", low=0.0, high=1.0, high_open=True),
    "gap": _positive(),
    "t_max_factor": _positive(),
    "print_every": _nonnegative("int"),
    # pulloff
    "delta0_ratio": Rule("float", low=-1.0, low_open=True),
    "v_pull": _nonnegative(),
    "pull_ratio": _positive(),
    "end_ratio": _positive(),
    "samples": Rule("int", low=1),
}


#: rules that differ in one scene: the collision deck chooses the tangential effects itself by default
SCENE_RULES: dict[str, dict[str, Rule]] = {
    "collision": {name: Rule("choice", choices=("on", "off", "auto")) for name in ("sliding", "rolling", "twisting")},
}


#: rules of the LIGGGHTS decks (inputs/liggghts/) that differ from or add to RULES
LIGGGHTS_RULES: dict[str, Rule] = {
    "r": _positive(),
    "dt": _positive(),
    "steps": Rule("int", low=1),
    "delta0": Rule("float"),  # start overlap [m]; negative = a gap
    "v_pull": _positive(),  # no automatic speed in this deck: 0 would never break the contact
    "seed": Rule("int", low=10001, prime=True),  # LIGGGHTS stops without a readable message otherwise
    "insertion": Rule("choice", choices=("create", "rate")),
    "model": Rule("text"),  # the collision and pull-off decks' model string and settings
    "settings": Rule("text"),
}


def is_prime(n: int) -> bool:
    """Whether ``n`` is a prime (LIGGGHTS's random seeds must be)."""
    if n < 2:
        return False
    k = 2
    while k * k <= n:
        if n % k == 0:
            return False
        k += 1
    return True


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _engine(engine: Engine | str | None) -> Engine:
    from .engine import LAMMPS, engine_named  # engine builds on this module

    if engine is None:
        return LAMMPS
    return engine_named(engine) if isinstance(engine, str) else engine


def deck_path(scene: str, engine: Engine | str | None = None) -> Path:
    """Path of the deck of ``scene`` for ``engine`` (default LAMMPS); :class:`ParameterError` for a scene it has
    no deck of."""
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
    """Raise :class:`ParameterError` for the first parameter of ``values`` that ``engine``'s deck of ``scene``
    (default LAMMPS) does not have, or that it does not admit."""
    engine = _engine(engine)
    known = deck_variables(scene, engine)
    for name, text in values.items():
        if name not in known:
            raise ParameterError(
                f"unknown parameter --{name} for scene {scene} with --engine {engine.name} "
                f"(its parameters: {', '.join(sorted(known))})"
            )
        rule = engine.rule(scene, name)
        if rule is not None:
            rule.check(name, text)
        elif _is_number(known[name]) and not (_is_number(text) and math.isfinite(float(text))):
            raise ParameterError(f"--{name} {text}: must be a finite number")


def injection_speed_for(Ad: float, w: float, rho: float, rp: float) -> float:
    """U0 that gives adhesion number ``Ad``: U0 = sqrt(w / (2 rho_p Ad R)), R = rp / 2.

    Raises :class:`ParameterError` unless Ad > 0, w > 0, rho > 0 and rp > 0.
    """
    if not (math.isfinite(Ad) and Ad > 0):
        raise ParameterError(f"--Ad {Ad:g}: must be > 0 (Ad = w/(2 rho U0^2 R))")
    if not w > 0:
        raise ParameterError(f"--Ad {Ad:g} needs w > 0 (w = {w:g}: without adhesion Ad = 0 for every U0)")
    if not (rho > 0 and rp > 0):
        raise ParameterError(f"--Ad {Ad:g} needs rho > 0 and rp > 0 (rho = {rho:g}, rp = {rp:g})")
    return formulas.injection_speed(Ad, w, rho, rp)
