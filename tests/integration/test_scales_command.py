"""The command jkr/marshall/scales (issue 29 item 1): it evaluates plugin/core for a scene, sets the timestep and
exports the law's numbers as variables (docs/jkr_marshall_scales.md).

- its numbers are the independent oracles' (hard_oracle: (2.3), (9.5), (9.6), 12.5; physics.md 9.3's V_cr) and
  the pair style's own advice for the same spheres;
- it sets LAMMPS's timestep to its dt and replaces a deck's index variable of a name it owns;
- in every unit style it gives the SI scene's numbers (masses and moduli converted as the pair style does);
- bad input stops with a message naming the keyword and its value, before any variable or the timestep is set.
"""

from __future__ import annotations

import math

import pytest
from hard_oracle import time_scales
from scene import DENSITY, POISSON, RADIUS, YOUNG, effective_modulus, sphere_mass
from unit_styles import SI, STYLES, UnitStyle

W = 0.03
E_REST = 0.7
EXPORTED = ("dt", "dt_advised", "F_C", "delta_C", "v_star", "t_star", "t_hertz", "T_jkr", "T_rayleigh", "V_cr",
            "stiffness_scale", "dt_factor", "E_eff", "E_m", "w_m")  # fmt: skip


def _words(style: UnitStyle = SI, speed: float = 0.5, extra: str = "") -> str:
    """The command for two equal 1 um spheres of the typical material at `speed`, in `style`'s units."""
    w = W / (style.energy / style.length**2)
    return (
        f"jkr/marshall/scales E {YOUNG / style.pressure!r} nu {POISSON!r} w {w!r} e {E_REST!r} mu 0.3 theta 0.01 "
        f"pair_radius {RADIUS / 2 / style.length!r} pair_mass {sphere_mass() / 2 / style.mass!r} "
        f"smallest_radius {RADIUS / style.length!r} density {DENSITY / (style.mass / style.length**3)!r} "
        f"impact_speed {speed / style.speed!r} {extra}"
    ).rstrip()


def _script(command: str, style: UnitStyle = SI, before: str = "") -> str:
    prints = " ".join(f"{name}=$(v_{name}:%.17g)" for name in EXPORTED)
    return "\n".join(
        [
            f"units {style.name}",
            "atom_style sphere",
            "region box block 0 1 0 1 0 1",
            "create_box 1 box",
            "plugin load ${plugin}",
            before,
            command,
            f'print "exported: {prints} rules=${{stiffness_rule}},${{dt_rule}} timestep=$(dt:%.17g)"',
        ]
    )


def _exported(lammps, workdir, command: str, style: UnitStyle = SI, before: str = "") -> dict[str, object]:
    output = lammps.run(_script(command, style, before) + "\n", workdir).output
    line = next(x for x in output.splitlines() if x.startswith("exported: "))
    values: dict[str, object] = {}
    for word in line.split()[1:]:
        name, value = word.split("=")
        values[name] = value.split(",") if name == "rules" else float(value)
    return values


def test_the_numbers_are_the_oracles_and_the_timestep_is_set(lammps, tmp_path):
    got = _exported(lammps, tmp_path, _words(speed=0.5))
    oracle = time_scales(sphere_mass() / 2, RADIUS / 2, YOUNG, POISSON, W, 0.5, RADIUS, DENSITY)
    assert got["t_hertz"] == pytest.approx(oracle.hertz, rel=1e-12)
    assert got["T_jkr"] == pytest.approx(oracle.jkr, rel=1e-6)  # the oracle's 6.31300 t* has six digits
    assert got["T_rayleigh"] == pytest.approx(oracle.rayleigh, rel=1e-12)
    assert got["dt"] == pytest.approx(oracle.deck_timestep(0.02), rel=1e-12)  # t_c binds at 0.5 m/s
    assert got["dt"] == got["dt_advised"] == pytest.approx(oracle.advised_timestep(), rel=1e-12)
    # the command sets LAMMPS's timestep to its dt (exactly; LAMMPS's formula parser reads the variable's
    # 17 digits back to within an ulp or two)
    assert got["timestep"] == pytest.approx(got["dt"], rel=1e-15)
    E = effective_modulus()
    R, m = RADIUS / 2, sphere_mass() / 2
    F_C = 1.5 * math.pi * W * R
    delta_C = (27 * math.pi**2 / 64 * W**2 * R / E**2) ** (1 / 3)
    v_star = math.sqrt(F_C * delta_C / m)
    assert (got["F_C"], got["delta_C"], got["v_star"]) == pytest.approx((F_C, delta_C, v_star), rel=1e-12)
    assert got["t_star"] == pytest.approx(delta_C / v_star, rel=1e-12)
    assert got["V_cr"] == pytest.approx(3.3628 * v_star, rel=1e-12)  # e = 0.7, physics.md 9.3
    assert got["E_eff"] == pytest.approx(E, rel=1e-14) and got["E_m"] == YOUNG and got["w_m"] == W
    assert got["rules"] == ["given", "given"] and got["stiffness_scale"] == 1 and got["dt_factor"] == 0.02


def test_auto_resolves_and_replaces_the_decks_index_variables(lammps, tmp_path):
    # the decks define stiffness_scale and dt_factor as index variables (-1 = auto); the command replaces them
    before = "variable stiffness_scale index -1\nvariable dt_factor index -1"
    got = _exported(
        lammps, tmp_path, _words(speed=0.5, extra="stiffness_scale ${stiffness_scale} dt_factor ${dt_factor}"),
        before=before,
    )  # fmt: skip
    # 0.5 m/s <= V_cr = 0.530 m/s: the impacts stick, lambda = 0.01 and the rule's 0.02
    assert got["rules"] == ["auto", "auto"] and got["stiffness_scale"] == 0.01 and got["dt_factor"] == 0.02
    assert got["E_m"] == pytest.approx(0.01 * YOUNG, rel=1e-15)
    assert got["w_m"] == pytest.approx(W * 0.01**0.4, rel=1e-15)
    physical = time_scales(sphere_mass() / 2, RADIUS / 2, YOUNG, POISSON, W, 0.5, RADIUS, DENSITY)
    assert got["t_star"] * 0.01**0.4 == pytest.approx(physical.jkr / 6.31300, rel=1e-6)  # t* ~ lambda^(-2/5)
    bouncing = _exported(lammps, tmp_path / "b", _words(speed=0.6, extra="stiffness_scale auto dt_factor auto"))
    assert bouncing["stiffness_scale"] == 1 and bouncing["dt_factor"] == 0.05
    assert bouncing["dt"] == pytest.approx(2.5 * bouncing["dt_advised"], rel=1e-14)


@pytest.mark.parametrize("style", STYLES, ids=[s.name for s in STYLES])
def test_every_unit_style_gives_the_si_numbers(lammps, tmp_path, style):
    si = _exported(lammps, tmp_path / "si", _words(SI))
    got = _exported(lammps, tmp_path / style.name, _words(style), style)
    units = {"dt": style.time, "t_hertz": style.time, "T_jkr": style.time, "T_rayleigh": style.time,
             "F_C": style.force, "delta_C": style.length, "v_star": style.speed, "V_cr": style.speed,
             "E_eff": style.pressure}  # fmt: skip
    for name, unit in units.items():
        assert got[name] * unit == pytest.approx(si[name], rel=1e-6), f"{style.name}: {name}"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ("pair_radius -5e-7", "jkr/marshall/scales: pair_radius = -5e-7 must be > 0"),
        ("density nan", "jkr/marshall/scales: density = nan must be > 0 (the particle density)"),
        ("dt_factor 0", "jkr/marshall/scales: dt_factor = 0 must be > 0"),
        ("stiffness_scale 1.5", "jkr/marshall/scales: stiffness_scale = 1.5 must be in (0, 1]"),
        ("e 1.2", "jkr/marshall/scales: e = 1.2 is out of range (needs 0 < e <= 1)"),
        ("damping sometimes", "jkr/marshall/scales: keyword damping expects on, off or marshall, not 'sometimes'"),
        ("stick_radius 1e-6", "jkr/marshall/scales: stick_radius and stick_mass go together"),
        ("stiffness_scale auto break pulloff", "which is known for break neck only"),
        ("radius 1e-6", "jkr/marshall/scales: unknown keyword 'radius'"),
        ("E 1e300", "for these inputs"),  # each input is fine, a product of them overflows
    ],
)
def test_bad_input_stops_naming_the_keyword_and_sets_nothing(lammps, tmp_path, change, message):
    before = "variable dt_factor index 0.02\ntimestep 1e-3"
    script = _script(_words(extra=change), before=before)
    script += '\nprint "after: dt_factor=${dt_factor} timestep=$(dt)"'
    result = lammps.run(script + "\n", tmp_path, check=False)
    assert result.returncode != 0, result.output[-2000:]
    assert message in result.output
    assert "exported:" not in result.output and "after:" not in result.output


def test_missing_impact_speed_and_material_are_named(lammps, tmp_path):
    words = _words()
    without_speed = words[: words.index(" impact_speed")]
    result = lammps.run(_script(without_speed) + "\n", tmp_path / "speed", check=False)
    assert result.returncode != 0 and "jkr/marshall/scales: missing keyword impact_speed" in result.output
    without_theta = words.replace(" theta 0.01", "")
    result = lammps.run(_script(without_theta) + "\n", tmp_path / "theta", check=False)
    assert "jkr/marshall/scales: missing material keyword theta (needs E, nu, w, e, mu, theta)" in result.output


def test_electron_units_are_refused_by_name(lammps, tmp_path):
    script = _script(_words()).replace("units si", "units electron")
    result = lammps.run(script + "\n", tmp_path, check=False)
    assert result.returncode != 0
    assert "jkr/marshall/scales does not support units electron" in result.output
