r"""The numbers the LAMMPS decks derive from their variables, computed in Python before anything runs.

``adpack run`` bounds the values it accepts by what the scene makes of them (:mod:`adpack.scene_bounds`):
the time step, the step counts the deck hands to LAMMPS's commands, the largest overlap of an impact. Those
follow from the decks' own arithmetic: ``inputs/model.lmp`` (reduced stiffness auto, dt_factor auto, the JKR
scales of physics.md (2.3), the time scales (9.5), (9.6) and the Rayleigh time of §12.5, the time step) and
the scene decks (the deposition's injection interval, fall time, settle windows and step limit; the collision's
check chunks; the pull-off's step count). This module repeats that arithmetic, rounding where the decks round
(a ``${name}`` of an equal-style variable is its value printed with 15 significant digits, LAMMPS's
``round()`` rounds halves up, the automatic g is printed with 10 digits).

It is a copy, and :func:`scene_numbers` is its one entry point: when a host command computes these numbers
(design.md, "Host numerics"), that function reads them from the host instead. Until then
``tests/integration/test_deck_numbers.py`` compares every number here with the params.json the decks write.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from . import formulas
from .scenes import AUTO_VALUE, deck_value, deck_variables


def _round(x: float) -> float:
    """LAMMPS's ``round()`` (variable.cpp MYROUND): halves up."""
    return math.ceil(x) if x - math.floor(x) >= 0.5 else math.floor(x)


def _r(x: float) -> float:
    """A deck variable as the deck uses it: LAMMPS hands an equal-style variable to a formula (``v_name``) and
    to a command (``${name}``) as its value printed with 15 significant digits (variable.cpp ``retrieve``)."""
    return float(f"{x:.15g}")


#: the segments of V_cr / v* against e that inputs/model.lmp interpolates for stiffness_scale auto (physics.md
#: 9.3, break at -delta_C): (e from, V_cr/v* there, segment width as the deck writes it, V_cr/v* at its end)
_VCR_SEGMENTS = ((0.3, 13.0107, 0.2, 6.0572), (0.5, 6.0572, 0.2, 3.3628), (0.7, 3.3628, 0.1, 2.5457),
                 (0.8, 2.5457, 0.1, 1.9040), (0.9, 1.9040, 0.05, 1.6264), (0.95, 1.6264, 0.04, 1.4184),
                 (0.99, 1.4184, 0.01, 1.3678))  # fmt: skip

#: the JKR oscillation period in units of t* (physics.md 9.6)
_T0_OVER_T_STAR = 6.31300
#: the Hertz contact time's constant (physics.md 9.5)
_HERTZ_TIME_CONSTANT = 2.868265699195333
#: a scene without adhesion has no JKR period: the decks' stand-in
_NO_PERIOD = 1e300


def _critical_speed_ratio(e: float) -> float:
    e_c = 0.3 if e < 0.3 else e
    for start, value, width, end in _VCR_SEGMENTS:
        if e_c < start + width or start == 0.99:
            return _r(value + (e_c - start) / width * (end - value))
    raise AssertionError("unreachable")


@dataclass(frozen=True)
class ModelNumbers:
    """What ``inputs/model.lmp`` derives (SI): the chosen stiffness scale and dt factor, the model material's
    JKR scales and time scales, and the time step LAMMPS runs (``timestep``)."""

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

    @property
    def advice_ratio(self) -> float:
        """dt over the advised min(t_c/50, T0/50, T_R/5) of physics.md 12.5, for the deck's own pair: the deck's
        dt = dt_factor min(t_c, T0, 10 T_R) makes it dt_factor / 0.02 (the pair style reports the same ratio
        for a scene of equal spheres, plugin/core/timestep_advice.hpp)."""
        return self.dt_factor / formulas.RESOLVED_DT_FACTOR

    def hertz_overlap(self, R: float, m_eff: float, speed: float) -> float:
        """Largest overlap of an undamped Hertz impact at ``speed``, (15 m* V^2 / (16 E* sqrt R))^(2/5)."""
        return (15.0 * m_eff * speed**2 / (16.0 * self.E_eff * math.sqrt(R))) ** 0.4


def model_numbers(
    v: Mapping[str, float | str], R_eff: float, m_eff: float, r_min: float, V_impact: float
) -> ModelNumbers:
    """The numbers of ``inputs/model.lmp`` for the deck variables ``v`` and the including deck's pair.

    Parameters
    ----------
    v : mapping
        Every deck variable (name -> number or word), defaults filled in; auto is :data:`adpack.scenes.AUTO_VALUE`.
    R_eff, m_eff, r_min, V_impact : float
        The including deck's stiffest pair: effective radius, reduced mass, smallest radius, impact speed (as
        the deck's variables of those names hold them).
    """
    E, nu, w, e, rho = (float(v[name]) for name in ("E", "nu", "w", "e", "rho"))
    adhesive = v["adhesion"] == "on" and w > 0
    scale = float(v["stiffness_scale"])
    if scale == float(AUTO_VALUE):
        if not adhesive:
            scale = 1.0
        else:
            E_phys_eff = _r(E / (2 * (1 - nu**2)))
            F_C_phys = _r(1.5 * math.pi * w * R_eff)
            dC_phys = _r((27 * math.pi**2 / 64) ** (1 / 3) * (w**2 * R_eff / E_phys_eff**2) ** (1 / 3))
            v_star_phys = _r(math.sqrt(F_C_phys * dC_phys / m_eff))
            V_cr = _r(_critical_speed_ratio(e) * v_star_phys)
            scale = 0.01 if V_impact <= V_cr else 1.0
    dt_factor = float(v["dt_factor"])
    if dt_factor == float(AUTO_VALUE):
        dt_factor = formulas.auto_dt_factor(scale)
    E_m = _r(E * scale)
    w_m = _r(w * scale**0.4)
    G = _r(E_m / (2 * (1 + nu)))
    E_eff = _r(E_m / (2 * (1 - nu**2)))
    F_C = delta_C = v_star = 0.0
    T_jkr = _NO_PERIOD
    if adhesive:
        F_C = _r(1.5 * math.pi * w_m * R_eff)
        a0 = _r((9 * math.pi * w_m * R_eff**2 / (2 * E_eff)) ** (1 / 3))
        delta_C = _r(a0**2 / (2 * 6 ** (1 / 3) * R_eff))
        t_star = _r(math.sqrt(m_eff * delta_C / F_C))
        v_star = _r(math.sqrt(F_C * delta_C / m_eff))
        T_jkr = _r(_T0_OVER_T_STAR * t_star)
    t_hertz = _r(_HERTZ_TIME_CONSTANT * (m_eff**2 / (R_eff * E_eff**2 * V_impact)) ** (1 / 5))
    T_rayleigh = _r(math.pi * r_min * math.sqrt(rho / G) / (0.1631 * nu + 0.8766))
    t_normal = _r(t_hertz if t_hertz < T_jkr else T_jkr)
    t_min = _r(t_normal if t_normal < 10 * T_rayleigh else 10 * T_rayleigh)
    dt = _r(dt_factor * t_min)  # timestep ${dt}; the thermo keyword dt is this value
    return ModelNumbers(scale, dt_factor, E_eff, F_C, delta_C, v_star, t_hertz, T_jkr, T_rayleigh, dt)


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
    m_p = _r(4 / 3 * math.pi * rp**3 * rho)
    R_eff, m_eff = _r(0.5 * rp), _r(0.5 * m_p)
    model = model_numbers(v, R_eff, m_eff, rp, U)
    dt = model.dt
    interval = _number(v, "insert_interval")
    if interval == float(AUTO_VALUE):
        clearance, side, L_rp = (_number(v, name) for name in ("insert_clearance", "flux_side_rp", "L_rp"))
        interval = _r(clearance * d / U0 * (side / L_rp) ** 2)
    M_insert = max(1.0, _round(interval / dt))
    dt_insert = _r(M_insert * dt)
    t_fall = _r(2 * (H - rp) / (math.sqrt(U0**2 + 2 * g * (H - rp)) + U0))
    t_insert_end = _r((N - 1) * dt_insert)
    if model.T_jkr > 1e299:
        t_settle = _r(_number(v, "settle_periods") * 2 * model.t_hertz * model.stiffness_scale**0.4)
    else:
        t_settle = _r(_number(v, "settle_periods") * model.T_jkr * model.stiffness_scale**0.4)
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
    model = model_numbers(v, R_eff, m_eff, r_min, V_n)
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
    model = model_numbers(v, R_eff, m_eff, r_min, 1e-6)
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

    The one place the bounds get the decks' numbers from; a host command that computes them will be read here.
    """
    return _SCENES[scene](deck_values(scene, assignments))
