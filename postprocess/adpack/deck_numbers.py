r"""The numbers the LAMMPS decks derive from their variables, known in Python before anything runs.

``adpack run`` bounds the values it accepts by what the scene makes of them (:mod:`adpack.scene_bounds`):
the time step, the step counts the deck hands to LAMMPS's commands, the largest overlap of an impact. The law's
numbers (reduced stiffness auto, dt_factor auto, the JKR scales of physics.md (2.3), the time scales (9.5),
(9.6) and the Rayleigh time of §12.5, the time step, the settling period, the body-force factor, the largest
Hertz overlap) are the core's: :func:`model_numbers` runs the host command the decks call,
``jkr/marshall/scales`` (docs/jkr_marshall_scales.md), in a dry LAMMPS run of the checkout's build, with the
keywords ``inputs/model.lmp`` gives it, and reads the variables it defines (design.md, "Host numerics": one
source). What stays here is the scenes' own arithmetic, which holds no formula of the law: the deposition's
gravity rule, injection interval, fall time and step counts, the collision's check chunks, the pull-off's step
count, rounding where the decks round (a ``${name}`` of an equal-style variable is its value printed with 15
significant digits, LAMMPS's ``round()`` rounds halves up, the automatic g is printed with 10 digits).
``tests/integration/test_deck_numbers.py`` compares every number here with the params.json the decks write.
"""

from __future__ import annotations

import functools
import math
import os
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from . import formulas
from .engine import REPO_ROOT, deck_variables
from .scenes import AUTO_VALUE, deck_value


class HostUnavailable(RuntimeError):
    """The LAMMPS build that evaluates the core (``build/lmp`` and the plugin) is missing or failed to start."""


class HostRefused(ValueError):
    """jkr/marshall/scales refused the values (its message names the keyword and the value)."""


def _round(x: float) -> float:
    """LAMMPS's ``round()`` (variable.cpp MYROUND): halves up."""
    return math.ceil(x) if x - math.floor(x) >= 0.5 else math.floor(x)


def _r(x: float) -> float:
    """A deck variable as the deck uses it: LAMMPS hands an equal-style variable to a formula (``v_name``) and
    to a command (``${name}``) as its value printed with 15 significant digits (variable.cpp ``retrieve``)."""
    return float(f"{x:.15g}")


#: the variables of jkr/marshall/scales that :class:`ModelNumbers` holds (docs/jkr_marshall_scales.md)
_HOST_VARIABLES = ("stiffness_scale", "dt_factor", "E_eff", "F_C", "delta_C", "v_star", "t_hertz", "T_jkr",
                   "T_rayleigh", "dt", "dt_advised", "T_rocking", "force_scale", "delta_hertz", "R_eff",
                   "m_eff")  # fmt: skip
#: the prefix of the dry run's output lines
_MARK = "adpack-deck-numbers"
#: the model keywords model.lmp passes on as the deck's variables of the same names
_EFFECT_KEYWORDS = ("adhesion", "damping", "sliding", "rolling", "twisting", "break", "twist_limit",
                    "stiffness_similarity", "rolling_damping")  # fmt: skip
_MATERIAL_KEYWORDS = ("E", "nu", "w", "e", "mu", "theta")


@dataclass(frozen=True)
class ModelNumbers:
    """What ``jkr/marshall/scales`` gives ``inputs/model.lmp`` (SI): the chosen stiffness scale and dt factor,
    the model material's JKR scales and time scales, the time step LAMMPS runs (``timestep``) and its advice,
    the settling period, the body-force factor, and the largest Hertz overlap of the stiffest pair's impact."""

    stiffness_scale: float
    dt_factor: float
    E_eff: float
    F_C: float
    delta_C: float
    v_star: float
    t_hertz: float
    T_jkr: float
    T_rayleigh: float
    dt: float
    dt_advised: float
    T_rocking: float
    force_scale: float
    delta_hertz: float
    R_eff: float
    m_eff: float

    @property
    def advice_ratio(self) -> float:
        """dt over the advised min(t_c/50, T0/50, T_R/5) of physics.md 12.5, for the deck's own pair: the deck's
        dt = dt_factor min(t_c, T0, 10 T_R) makes it dt_factor / 0.02 (the pair style reports the same ratio
        for a scene of equal spheres, plugin/core/timestep_advice.hpp)."""
        return self.dt_factor / formulas.RESOLVED_DT_FACTOR

    def hertz_overlap(self, R: float, m_eff: float, speed: float) -> float:
        """Largest overlap of an undamped Hertz impact of the stiffest pair ``R``, ``m_eff`` at ``speed``: the
        host's ``delta_hertz`` (core ``hertz_max_overlap``), computed for the scene's own pair and impact speed;
        ValueError for another pair."""
        if not (math.isclose(R, self.R_eff, rel_tol=1e-12) and math.isclose(m_eff, self.m_eff, rel_tol=1e-12)):
            raise ValueError(
                f"the host computed the overlap of R = {self.R_eff:g}, m* = {self.m_eff:g}, not {R:g}, {m_eff:g}"
            )
        del speed  # the scene's impact speed, given to the host
        return self.delta_hertz


def _host_tools() -> tuple[Path, Path]:
    """The checkout's LAMMPS and plugin (``$ADPACK_LMP``, ``$ADPACK_PLUGIN``, else ``build/``): the core of this
    checkout, whatever program a run is given."""
    lmp = Path(os.environ.get("ADPACK_LMP", REPO_ROOT / "build" / "lmp"))
    plugin = Path(os.environ.get("ADPACK_PLUGIN", REPO_ROOT / "build" / "adpackplugin.so"))
    for what, path in (("LAMMPS (lmp)", lmp), ("the adpack plugin", plugin)):
        if not path.exists():
            raise HostUnavailable(
                f"{what} not found at {path}: the bounds of adpack run evaluate the core through it "
                "(run `bash scripts/setup.sh`)"
            )
    return lmp, plugin


def _number_word(value: float | str) -> str:
    return f"{value:.17g}" if isinstance(value, float) else str(value)


@functools.lru_cache(maxsize=512)
def _scales(words: tuple[str, ...]) -> tuple[float, ...]:
    lmp, plugin = _host_tools()
    script = "\n".join(
        [
            "units si",
            f"plugin load {plugin}",
            "jkr/marshall/scales " + " ".join(words),
            *(f'print "{_MARK} {name} $(v_{name}:%.17g)"' for name in _HOST_VARIABLES),
            "",
        ]
    )
    env = dict(os.environ)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    try:
        done = subprocess.run(
            [str(lmp), "-log", "none", "-echo", "none", "-nocite"],
            input=script, capture_output=True, text=True, env=env, timeout=120, cwd=REPO_ROOT,
        )  # fmt: skip
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise HostUnavailable(f"{lmp} did not run jkr/marshall/scales: {exc}") from None
    values = {}
    for line in done.stdout.splitlines():
        if line.startswith(_MARK + " "):
            _, name, value = line.split()
            values[name] = float(value)
    if len(values) == len(_HOST_VARIABLES):
        return tuple(values[name] for name in _HOST_VARIABLES)
    for line in (done.stdout + "\n" + done.stderr).splitlines():
        if "ERROR" in line and "jkr/marshall/scales" in line:
            raise HostRefused(line.split("jkr/marshall/scales:", 1)[-1].strip())
    raise HostUnavailable(f"{lmp} did not run jkr/marshall/scales (exit {done.returncode}): {done.stdout[-500:]}")


def model_numbers(
    v: Mapping[str, float | str],
    r_min: float,
    V_impact: float,
    pair: tuple[float, float] | None = None,
) -> ModelNumbers:
    """What ``inputs/model.lmp``'s call of jkr/marshall/scales gives for the deck variables ``v``.

    Parameters
    ----------
    v : mapping
        Every deck variable (name -> number or word), defaults filled in; auto is :data:`adpack.scenes.AUTO_VALUE`.
    r_min, V_impact : float
        The including deck's smallest radius and impact speed (as its variables of those names hold them).
    pair : (R_eff, m_eff), optional
        The stiffest pair where it is not two spheres of radius ``r_min`` (a deck of two given spheres).

    Raises
    ------
    HostRefused
        The command refused the values (ValueError).
    HostUnavailable
        No LAMMPS build to ask.
    """
    words = [f"{name} {_number_word(v[name])}" for name in (*_MATERIAL_KEYWORDS, *_EFFECT_KEYWORDS)]
    words += [f"stiffness_scale {_number_word(v['stiffness_scale'])}", f"dt_factor {_number_word(v['dt_factor'])}"]
    words += [f"impact_speed {V_impact:.17g}", f"smallest_radius {r_min:.17g}", f"density {_number_word(v['rho'])}"]
    if pair is not None:
        words += [f"pair_radius {pair[0]:.17g}", f"pair_mass {pair[1]:.17g}"]
    return ModelNumbers(*_scales(tuple(" ".join(words).split())))


@dataclass(frozen=True)
class SceneNumbers:
    """The numbers of one scene that :mod:`adpack.scene_bounds` bounds.

    Attributes
    ----------
    model : ModelNumbers
    R_eff, m_eff, r_min, impact_speed : float
        The stiffest pair and its impact speed (the deck's ``V_impact``).
    commands : dict
        Integer arguments the deck gives LAMMPS commands that read a 32-bit int (``run N``, ``fix deposit``'s
        N and M, ``fix ave/atom``'s Nevery and Nfreq, ``thermo N``): name -> value.
    total_steps : float
        The largest step count the run can reach (LAMMPS's step counter is a 64-bit int).
    values : dict
        Other derived values the bounds use (deposition: ``L``, ``H``, ``dt_insert``).
    """

    model: ModelNumbers
    R_eff: float
    m_eff: float
    r_min: float
    impact_speed: float
    commands: dict[str, float]
    total_steps: float
    values: dict[str, float]


def _number(v: Mapping[str, float | str], name: str) -> float:
    return float(v[name])


def _deposition(v: Mapping[str, float | str]) -> SceneNumbers:
    N, rp, rho, U0 = (_number(v, name) for name in ("N", "rp", "rho", "U0"))
    L = _r(_number(v, "L_rp") * rp)
    H = _r(_number(v, "H_L") * L)
    g = _number(v, "g")
    if g == float(AUTO_VALUE):
        g_dU_max = _r(U0**2 * (1.01**2 - 1) / (2 * H))
        g_pg_max = _r(0.01 * 3 * U0**2 / (16 * rp))
        criteria = _r(g_dU_max if g_dU_max < g_pg_max else g_pg_max)
        g = float(f"{criteria if criteria > 9.81 else 9.81:.10g}")
    d = _r(2 * rp)
    U = _r(math.sqrt(U0**2 + 2 * g * H))
    model = model_numbers(v, rp, U)
    R_eff, m_eff = model.R_eff, model.m_eff
    dt = model.dt
    interval = _number(v, "insert_interval")
    if interval == float(AUTO_VALUE):
        clearance, side, L_rp = (_number(v, name) for name in ("insert_clearance", "flux_side_rp", "L_rp"))
        interval = _r(clearance * d / U0 * (side / L_rp) ** 2)
    M_insert = max(1.0, _round(interval / dt))
    dt_insert = _r(M_insert * dt)
    t_fall = _r(2 * (H - rp) / (math.sqrt(U0**2 + 2 * g * (H - rp)) + U0))
    t_insert_end = _r((N - 1) * dt_insert)
    t_settle = _r(_number(v, "settle_periods") * model.T_rocking)
    sample_steps = math.ceil(t_settle / (200 * dt))
    check_steps = 20 * sample_steps
    window_steps = 200 * sample_steps
    max_steps_auto = _round(2 * (t_insert_end + t_fall) / dt) + 20 * 10 * check_steps
    max_steps = _number(v, "max_steps")
    step_limit = max_steps if max_steps != 0 else max_steps_auto
    thermo_every = _number(v, "thermo_every")
    thermo_steps = thermo_every if thermo_every != 0 else 100 + _round(t_insert_end / dt / 200)
    chunk = math.ceil((t_insert_end / dt + 1) / 20)
    chunk = step_limit if chunk > step_limit else chunk
    commands = {
        "N": N,
        "M_insert": M_insert,
        "chunk": chunk,
        "sample_steps": sample_steps,
        "check_steps": check_steps,
        "window_steps": window_steps,
        "thermo_steps": thermo_steps,
    }
    values = {
        "L": L,
        "H": H,
        "g": g,
        "U": U,
        "dt_insert": dt_insert,
        "t_fall": t_fall,
        "t_insert_end": t_insert_end,
        "t_settle": t_settle,
        "max_steps_auto": max_steps_auto,
        "step_limit": step_limit,
    }
    # the insertion loop stops at the first chunk end at or after step_limit, the settle loop likewise with its
    # checks, and the window alignment adds at most one window
    total = step_limit + max(chunk, check_steps) + window_steps
    return SceneNumbers(model, R_eff, m_eff, rp, U, commands, float(total), values)


def _two_spheres(v: Mapping[str, float | str]) -> tuple[float, float, float, float]:
    """rsum, R_eff, m_eff and r_min of the collision and pull-off decks' two spheres."""
    r1, r2, rho = (_number(v, name) for name in ("r1", "r2", "rho"))
    rsum = _r(r1 + r2)
    m1 = _r(4 / 3 * math.pi * r1**3 * rho)
    m2 = _r(4 / 3 * math.pi * r2**3 * rho)
    return rsum, _r(r1 * r2 / (r1 + r2)), _r(m1 * m2 / (m1 + m2)), _r(r1 if r1 < r2 else r2)


def _collision(v: Mapping[str, float | str]) -> SceneNumbers:
    V, b, gap = (_number(v, name) for name in ("V", "b", "gap"))
    rsum, R_eff, m_eff, r_min = _two_spheres(v)
    V_n = _r(V * _r(math.sqrt(1 - b**2)))
    # the deck's rule for its effects' auto: off for a head-on impact without spin, else on
    spins = ("omega1x", "omega1y", "omega1z", "omega2x", "omega2y", "omega2z")
    tangential = "off" if b == 0 and all(_number(v, name) == 0 for name in spins) else "on"
    effects = {name: tangential for name in ("sliding", "rolling", "twisting") if v[name] == float(AUTO_VALUE)}
    model = model_numbers({**v, **effects}, r_min, V_n, (R_eff, m_eff))
    dt = model.dt
    t_reach = _r(gap * rsum / V)
    t_long = _r(model.t_hertz if model.t_hertz > model.T_jkr else model.T_jkr)
    if model.T_jkr > 1e299:
        t_long = model.t_hertz
    t_max = _r(t_reach + _number(v, "t_max_factor") * t_long)
    check_steps = math.ceil(2 * t_long / dt)
    max_chunks = math.ceil(t_max / (check_steps * dt))
    print_every = _number(v, "print_every")
    print_steps = print_every if print_every != 0 else math.ceil(t_long / dt / 25)
    approach = math.ceil(2 * t_reach / dt) + check_steps
    commands = {"approach": approach, "check_steps": check_steps, "print_steps": print_steps,
                "thermo_steps": 20 * check_steps}  # fmt: skip
    total = approach + max_chunks * check_steps
    return SceneNumbers(model, R_eff, m_eff, r_min, V_n, commands, float(total), {"t_max": t_max})


def _pulloff(v: Mapping[str, float | str]) -> SceneNumbers:
    _, R_eff, m_eff, r_min = _two_spheres(v)
    model = model_numbers(v, r_min, 1e-6, (R_eff, m_eff))
    v_pull = _number(v, "v_pull")
    speed = v_pull if v_pull != 0 else _r(_number(v, "pull_ratio") * model.v_star)
    delta0 = _r(_number(v, "delta0_ratio") * model.delta_C)
    travel = _r(delta0 + _number(v, "end_ratio") * model.delta_C)
    n_steps = math.ceil(travel / (speed * model.dt)) if speed > 0 and travel > 0 else 0
    every = math.ceil(n_steps / _number(v, "samples"))
    commands = {"every": every, "thermo_steps": math.ceil(n_steps / 20)}
    return SceneNumbers(model, R_eff, m_eff, r_min, 0.0, commands, float(n_steps), {"speed": speed})


_SCENES = {"deposition": _deposition, "collision": _collision, "pulloff": _pulloff}


def deck_values(scene: str, assignments: Mapping[str, str]) -> dict[str, float | str]:
    """Every variable of ``scene``'s LAMMPS deck: the ``assignments`` (as passed with ``-var``) over the
    defaults, numbers as floats, words (on, off, neck ...) as text."""
    values: dict[str, float | str] = {}
    for name, text in {**deck_variables(scene), **assignments}.items():
        text = deck_value(text)
        try:
            values[name] = float(text)
        except ValueError:
            values[name] = text
    return values


def scene_numbers(scene: str, assignments: Mapping[str, str]) -> SceneNumbers:
    """The numbers ``scene``'s LAMMPS deck derives from ``assignments`` (the ``-var`` values over the defaults).

    The one place the bounds get the decks' numbers from (the law's from the host command, :func:`model_numbers`).
    """
    return _SCENES[scene](deck_values(scene, assignments))
