"""The parameter rules of the scenes: which values a deck variable admits, and the U0 of an adhesion number.

This module says what a deck cannot: which values are admissible (:class:`Rule`, :data:`RULES`), so that bad
input stops before the program starts, and the U0 of a requested adhesion number Ad = w / (2 rho_p U0^2 R),
R = rp / 2 (design.md; seed section 3; the formula is :mod:`adpack.formulas`). The decks, their variables and
the rules of one engine's decks are :mod:`adpack.engine`'s, which builds on this module (the imports run one
way: engine -> scenes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from . import formulas
from .formulas import adhesion_number as adhesion_number  # re-exported for the scenes' users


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
            words = [word for word in self.words if not is_number(word)]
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


def positive(kind: str = "float") -> Rule:
    """The rule of a number > 0 (``kind`` "float" or "int")."""
    return Rule(kind, low=0.0, low_open=True)


def nonnegative(kind: str = "float") -> Rule:
    """The rule of a number >= 0."""
    return Rule(kind, low=0.0)


#: the rule of an on/off switch
ON_OFF = Rule("choice", choices=("on", "off"))

#: how a deck spells "auto" for a numeric variable (LAMMPS's if cannot compare a word with a number);
#: ``adpack run --g auto`` passes it as this value
AUTO_VALUE = "-1"


def deck_value(text: str) -> str:
    """The text a deck gets for a user value: ``auto`` becomes :data:`AUTO_VALUE`."""
    return AUTO_VALUE if text == "auto" else text


#: admissible values of the material keywords (model.lmp; physics.md §1). The pair style checks the same
#: ranges (its table in plugin/; tests/python/test_rules_material_ranges.py compares the two).
MATERIAL_RULES: dict[str, Rule] = {
    "E": positive(),
    "nu": Rule("float", low=-1.0, high=0.5, low_open=True, high_open=True),
    "w": nonnegative(),
    "e": Rule("float", low=0.0, high=1.0, low_open=True),
    "mu": nonnegative(),
    "theta": nonnegative(),
}

#: admissible values of the deck variables (physics.md §1, design.md "Bad input"); a variable missing here
#: is checked only as a number if its default is one.
RULES: dict[str, Rule] = {
    **MATERIAL_RULES,
    # model rules and numerics (model.lmp)
    "twist_limit": nonnegative(),
    "rolling_damping": nonnegative(),
    "adhesion": ON_OFF,
    "sliding": ON_OFF,
    "rolling": ON_OFF,
    "twisting": ON_OFF,
    "damping": Rule("choice", choices=("on", "off", "marshall")),
    "break": Rule("choice", choices=("neck", "pulloff")),
    "events": Rule("choice", choices=("step", "exact")),
    "dt_factor": Rule("float", low=0.0, low_open=True, words=("auto", AUTO_VALUE)),
    "skin_factor": positive(),
    "stiffness_scale": Rule("float", low=0.0, high=1.0, low_open=True, words=("auto", AUTO_VALUE)),
    "stiffness_similarity": Rule("choice", choices=("quasistatic", "impact")),
    # deposition
    "N": Rule("int", low=1),
    "rp": positive(),
    "rho": positive(),
    "U0": positive(),
    "g": Rule("float", low=0.0, low_open=True, words=("auto", AUTO_VALUE)),  # g = 0 cannot settle a packing
    "L_rp": Rule("float", low=2.0, low_open=True),
    "H_L": positive(),
    "seed": Rule("int", low=1),
    "size_dist": Rule("choice", choices=("mono", "lognormal", "uniform")),
    "size_sigma": Rule("float", low=1.0, low_open=True),  # a geometric standard deviation: > 1
    "size_cut": positive(),
    "size_spread": Rule("float", low=0.0, high=1.0, low_open=True, high_open=True),
    "size_classes": Rule("int", low=2),
    "insert_clearance": positive(),
    "flux_side_rp": positive(),
    "insert_interval": Rule("float", low=0.0, low_open=True, words=("auto", AUTO_VALUE)),
    "settle_speed": positive(),
    "settle_periods": positive(),
    "settle_disp": positive(),
    # the displacement rule's share of admitted movers: above 1 % the rule would stop watching the packing
    "settle_quantile": Rule("float", low=0.0, high=0.01),
    "settle_network": nonnegative("int"),  # windows of the network criterion; 0 = off
    "settle_mobilisation": Rule("float", low=0.0, high=1.0, low_open=True),
    "max_steps": nonnegative("int"),
    "thermo_every": nonnegative("int"),
    "dump_every": nonnegative("int"),
    "restart_every": nonnegative("int"),
    # collision
    "r1": positive(),
    "r2": positive(),
    "V": positive(),
    "b": Rule("float", low=0.0, high=1.0, high_open=True),
    "gap": positive(),
    "t_max_factor": positive(),
    "print_every": nonnegative("int"),
    # pulloff
    "delta0_ratio": Rule("float", low=-1.0, low_open=True),
    "v_pull": nonnegative(),
    "pull_ratio": positive(),
    "end_ratio": positive(),
    "samples": Rule("int", low=1),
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


def is_number(text: str) -> bool:
    """Whether ``text`` reads as a float."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def check_value(name: str, text: str, rule: Rule | None, default: str) -> None:
    """Raise :class:`ParameterError` unless ``text`` is an admissible value of parameter ``name``: by ``rule``, or
    without one as a finite number if the deck's ``default`` is a number (any text otherwise)."""
    if rule is not None:
        rule.check(name, text)
    elif is_number(default) and not (is_number(text) and math.isfinite(float(text))):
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
