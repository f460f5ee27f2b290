r"""Bounds on the values ``adpack run`` accepts, derived from the scene: a run either goes or is refused here.

Every scene parameter has its own range (:mod:`adpack.scenes`), but values that pass one by one can still make
LAMMPS fail after the start with a message that names none of them (issue 25: ``--E 1e30`` gave "Integer ...
out of range (fix_deposit.cpp:65)", ``--N 100000000`` "Invalid run command N value", ``--U0 1e30`` "Lost
atoms" after an ETA of 6 million hours, ``--dt_factor 5`` only "Lost atoms"). So before anything runs the
scene's derived numbers (:func:`adpack.deck_numbers.scene_numbers`) are held against:

LAMMPS's integers (hard)
    ``run N``, ``fix deposit``'s N and M, ``fix ave/atom``'s Nevery and Nfreq, ``thermo N``, ``dump`` and
    ``restart`` intervals are read as a 32-bit signed int (``utils::inumeric``, ``run`` checks
    ``MAXSMALLINT`` = 2^31 - 1); the step counter is a 64-bit ``bigint`` (``run`` stops with "Too many
    timesteps" beyond ``MAXBIGINT`` = 2^63 - 1). LAMMPS 4 Jul 2026, ``src/run.cpp``, ``src/lmptype.h``.
The spheres must fit the box (hard)
    N spheres of radius rp over the plane L x L take at least the height N (4/3) pi rp^3 / (0.7405 L^2) even
    at the densest packing; above the space H - rp below the injection plane they cannot all be inserted.
The time step against the advice (soft)
    dt over the advised min(t_c/50, T0/50, T_R/5) of physics.md 12.5 at most :data:`ADVICE_LIMIT`. The
    deposition deck runs 2.5x on purpose (``dt_factor auto`` for the physical material, measured at the packing
    scale); docs/hard_cases.md case 7 measured a dense adhesive packing that runs on at 7.8x and stops within
    6 steps at 31x (the overlap beyond a radius). 10x leaves a factor 3 below that failure and admits every
    ratio that was measured to run; between 2.5x and 10x the pair style's warning (echoed by ``adpack run``)
    stays the user's cue.
The largest overlap (soft)
    The undamped Hertz overlap of the scene's impact, (15 m* V^2 / (16 E* sqrt R))^(2/5), below the smaller
    radius: the pair style stops a run whose overlap exceeds it, and the per-step move V dt is a fixed
    fraction of that overlap (2.9 dt_factor), so beyond it the spheres also jump through each other and the
    wall ("Lost atoms").

A hard bound is never overridden (LAMMPS cannot run the value); a soft one is with ``adpack run --force``.
The messages name the parameters given on the command line that enter the number, their values and the bound.
Only the LAMMPS decks are bounded (the LIGGGHTS decks have other variables).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from .deck_numbers import SceneNumbers, scene_numbers

#: largest argument of a LAMMPS command that reads a 32-bit int (MAXSMALLINT)
LAMMPS_INT_MAX = 2**31 - 1
#: largest LAMMPS step number (MAXBIGINT)
LAMMPS_BIGINT_MAX = 2**63 - 1
#: refuse a time step above this many times the advice of physics.md 12.5 (unless --force)
ADVICE_LIMIT = 10.0
#: the densest packing of equal spheres, pi / (3 sqrt 2)
DENSEST_PACKING = math.pi / (3 * math.sqrt(2))


class BoundError(ValueError):
    """A value the scene cannot run; the message names the parameters, their values and the bound.

    ``forceable`` is True for a soft bound (``adpack run --force`` overrides it)."""

    def __init__(self, message: str, forceable: bool = False):
        super().__init__(message)
        self.forceable = forceable


#: the parameters that enter the time step (model.lmp) and the impact speed
_TIMESTEP = ("dt_factor", "stiffness_scale", "E", "nu", "w", "e", "rho", "adhesion")
_DEPOSITION_SPEED = ("U0", "g", "H_L", "L_rp", "rp")
_INSERTION = ("insert_interval", "insert_clearance", "flux_side_rp", "L_rp", "U0", "rp")
_SETTLE = ("settle_periods", "stiffness_scale")

#: scene -> command value -> (what it is, the parameters that enter it)
_COMMANDS: dict[str, dict[str, tuple[str, tuple[str, ...]]]] = {
    "deposition": {
        "N": ("fix deposit's particle count", ("N",)),
        "M_insert": ("fix deposit's insertion interval M_insert", (*_INSERTION, *_TIMESTEP, *_DEPOSITION_SPEED)),
        "chunk": ("an insertion chunk (run N)", ("N", "max_steps", *_INSERTION, *_TIMESTEP, *_DEPOSITION_SPEED)),
        "sample_steps": ("the settle sampling interval (fix ave/atom Nevery)", (*_SETTLE, *_TIMESTEP, "U0", "rp")),
        "check_steps": ("a settle check (run N)", (*_SETTLE, *_TIMESTEP, "U0", "rp")),
        "window_steps": ("a settle window (fix ave/atom Nfreq)", (*_SETTLE, *_TIMESTEP, "U0", "rp")),
        "thermo_steps": ("the thermo interval", ("thermo_every", "N", *_INSERTION, *_TIMESTEP)),
    },
    "collision": {
        "approach": ("the approach (run N)", ("gap", "V", *_TIMESTEP, "r1", "r2")),
        "check_steps": ("a contact check (run N)", ("V", "b", *_TIMESTEP, "r1", "r2")),
        "print_steps": ("the collision.txt interval (fix print N)", ("print_every", "V", *_TIMESTEP)),
        "thermo_steps": ("the thermo interval", ("V", "b", *_TIMESTEP)),
    },
    "pulloff": {
        "every": ("a pull step (run N)", ("v_pull", "pull_ratio", "samples", *_TIMESTEP, "r1", "r2")),
        "thermo_steps": ("the thermo interval", ("v_pull", "pull_ratio", *_TIMESTEP, "r1", "r2")),
    },
}
_TOTAL: dict[str, tuple[str, ...]] = {
    "deposition": ("max_steps", "N", *_INSERTION, *_SETTLE, *_TIMESTEP),
    "collision": ("t_max_factor", "gap", "V", *_TIMESTEP),
    "pulloff": ("v_pull", "pull_ratio", "delta0_ratio", "end_ratio", *_TIMESTEP),
}
_SPEED: dict[str, tuple[str, ...]] = {
    "deposition": ("U0", "g", "H_L", "E", "stiffness_scale", "rp", "rho"),
    "collision": ("V", "b", "E", "stiffness_scale", "r1", "r2", "rho"),
}
#: deck variables that are integer arguments of LAMMPS commands as given
_INTEGER_VARIABLES = ("N", "seed", "thermo_every", "dump_every", "restart_every", "print_every", "samples")


@dataclass(frozen=True)
class Bounds:
    """What :func:`check` found: the scene's numbers and the soft bounds that ``force`` overrode."""

    numbers: SceneNumbers | None
    overridden: tuple[str, ...] = ()


def _given_text(names: tuple[str, ...], given: Mapping[str, str]) -> str:
    shown = [f"--{name} {given[name]}" for name in dict.fromkeys(names) if name in given]
    return ", ".join(shown) if shown else "the deck's defaults"


def check(scene: str, assignments: Mapping[str, str], given: Mapping[str, str], force: bool = False) -> Bounds:
    """Hold the numbers of ``scene``'s LAMMPS deck for ``assignments`` against the bounds of the module docstring.

    Parameters
    ----------
    scene : str
        deposition, collision or pulloff.
    assignments : mapping
        The ``-var`` values of the run (validated one by one already).
    given : mapping
        The values as the user gave them (for the messages): parameter name -> text.
    force : bool
        Run beyond the soft bounds (their messages are returned in ``overridden``).

    Raises
    ------
    BoundError
        At the first hard bound crossed, or a soft one without ``force``.
    """
    for name in _INTEGER_VARIABLES:
        if name in assignments and float(assignments[name]) > LAMMPS_INT_MAX:
            raise BoundError(
                f"--{name} {given.get(name, assignments[name])}: more than LAMMPS takes for a command's integer "
                f"argument ({LAMMPS_INT_MAX}, a 32-bit int)"
            )
    if scene not in _COMMANDS:
        return Bounds(None)
    try:
        numbers = scene_numbers(scene, assignments)
    except (OverflowError, ZeroDivisionError, ValueError) as exc:
        raise BoundError(
            f"{_given_text((*_TIMESTEP, *_SPEED.get(scene, ())), given)}: the deck's arithmetic of the time step "
            f"fails ({exc}): the values are too far out of range for the scene"
        ) from None
    if not (math.isfinite(numbers.model.dt) and numbers.model.dt > 0):
        raise BoundError(
            f"{_given_text(_TIMESTEP, given)}: the deck's time step is {numbers.model.dt:g} s: the values are too "
            "far out of range for the scene"
        )

    if scene == "deposition":
        _check_fit(numbers, given)
    soft = []
    ratio = numbers.model.advice_ratio
    if ratio > ADVICE_LIMIT:
        dt_factor_limit = numbers.model.dt_factor * ADVICE_LIMIT / ratio
        soft.append(
            f"{_given_text(('dt_factor',), given)}: the time step {numbers.model.dt:.4g} s is {ratio:.4g} times the "
            f"advised min(t_c/50, T0/50, T_R/5) of physics.md 12.5, more than the {ADVICE_LIMIT:g} times adpack run "
            f"allows (a dense packing stopped within 6 steps at 31 times, docs/hard_cases.md case 7): use "
            f"dt_factor <= {dt_factor_limit:.3g}"
        )
    if scene in _SPEED:
        overlap = numbers.model.hertz_overlap(numbers.R_eff, numbers.m_eff, numbers.impact_speed)
        if not overlap < numbers.r_min:
            soft.append(
                f"{_given_text(_SPEED[scene], given)}: at the impact speed {numbers.impact_speed:.4g} m/s two spheres "
                f"would overlap by {overlap:.4g} m (Hertz, (15 m* V^2/(16 E* sqrt R))^(2/5)), more than their radius "
                f"{numbers.r_min:.4g} m: the contact law cannot resolve such an impact (the pair style stops at an "
                "overlap beyond the smaller radius)"
            )
    if soft and not force:
        raise BoundError(soft[0], forceable=True)
    for key, (what, drivers) in _COMMANDS[scene].items():
        value = numbers.commands[key]
        if not value <= LAMMPS_INT_MAX:
            raise BoundError(
                f"{_given_text(drivers, given)}: {what} would be {value:.6g} steps (time step "
                f"{numbers.model.dt:.4g} s), more than a LAMMPS command takes ({LAMMPS_INT_MAX}, a 32-bit int)"
            )
    if not numbers.total_steps <= LAMMPS_BIGINT_MAX:
        raise BoundError(
            f"{_given_text(_TOTAL[scene], given)}: the run may take {numbers.total_steps:.6g} steps, more than LAMMPS "
            f"counts ({LAMMPS_BIGINT_MAX}, a 64-bit int)"
        )

    return Bounds(numbers, tuple(soft))


def _check_fit(numbers: SceneNumbers, given: Mapping[str, str]) -> None:
    N, rp = numbers.commands["N"], numbers.r_min
    L, H = numbers.values["L"], numbers.values["H"]
    height = N * 4.0 / 3.0 * math.pi * rp**3 / (DENSEST_PACKING * L**2)
    room = H - rp
    if height > room:
        raise BoundError(
            f"{_given_text(('N', 'L_rp', 'H_L', 'rp'), given)}: {N:.0f} spheres of radius {rp:g} m over the "
            f"{L:.4g} m x {L:.4g} m plane pile up to {height:.4g} m even at the densest packing "
            f"({DENSEST_PACKING:.4f}), more than the {room:.4g} m below the injection plane: they cannot all be "
            "inserted (raise H_L or L_rp, or lower N)"
        )
