"""Bad input stops LAMMPS with an error naming the keyword and the value (core/settings.hpp, plugin/lammps)."""

import pytest
from scene import RADIUS, header, material_words


def scene(
    pair_style="pair_style jkr/marshall",
    pair_coeff=None,
    atom_style="sphere",
    comm="comm_modify vel yes",
    box_x=8 * RADIUS,
    boundary="f f f",
    ntypes=1,
    wall="",
) -> str:
    text = header((0.0, box_x, 0.0, 8 * RADIUS, 0.0, 8 * RADIUS), ntypes=ntypes, boundary=boundary)
    text = text.replace("atom_style sphere", f"atom_style {atom_style}").replace("comm_modify vel yes", comm)
    text += f"create_atoms 1 single {box_x / 2!r} {2 * RADIUS!r} {2 * RADIUS!r}\n"
    if atom_style == "sphere":
        text += f"set type 1 diameter {2 * RADIUS!r}\nset type 1 density 2500\n"
    else:
        text += "mass * 1e-14\n"
    text += pair_style + "\n"
    text += (pair_coeff if pair_coeff is not None else f"pair_coeff * * {material_words()}") + "\n"
    text += wall + "\n"
    text += f"neighbor {0.2 * RADIUS!r} bin\ntimestep 1e-10\nrun 1\n"
    return text


CASES = {
    # material values out of range: pair_coeff names the keyword and echoes the value as typed
    "E negative": (dict(pair_coeff="pair_coeff * * E -1e9 nu 0.3 w 0.03 e 0.5 mu 0.3 theta 0.01"), ["E = -1e9"]),
    "E zero": (dict(pair_coeff="pair_coeff * * E 0 nu 0.3 w 0.03 e 0.5 mu 0.3 theta 0.01"), ["E = 0"]),
    "nu 0.5": (dict(pair_coeff="pair_coeff * * E 1e9 nu 0.5 w 0.03 e 0.5 mu 0.3 theta 0.01"), ["nu = 0.5"]),
    "nu -1": (dict(pair_coeff="pair_coeff * * E 1e9 nu -1 w 0.03 e 0.5 mu 0.3 theta 0.01"), ["nu = -1"]),
    "w negative": (dict(pair_coeff="pair_coeff * * E 1e9 nu 0.3 w -0.01 e 0.5 mu 0.3 theta 0.01"), ["w = -0.01"]),
    "e zero": (dict(pair_coeff="pair_coeff * * E 1e9 nu 0.3 w 0.03 e 0 mu 0.3 theta 0.01"), ["e = 0"]),
    "e above one": (dict(pair_coeff="pair_coeff * * E 1e9 nu 0.3 w 0.03 e 1.2 mu 0.3 theta 0.01"), ["e = 1.2"]),
    "mu negative": (dict(pair_coeff="pair_coeff * * E 1e9 nu 0.3 w 0.03 e 0.5 mu -0.3 theta 0.01"), ["mu = -0.3"]),
    "theta negative": (
        dict(pair_coeff="pair_coeff * * E 1e9 nu 0.3 w 0.03 e 0.5 mu 0.3 theta -0.01"),
        ["theta = -0.01"],
    ),
    "missing keyword": (
        dict(pair_coeff="pair_coeff * * E 1e9 nu 0.3 w 0.03 e 0.5 mu 0.3"),
        ["missing material keyword theta"],
    ),
    "unknown coeff keyword": (
        dict(pair_coeff=f"pair_coeff * * {material_words()} gamma 0.1"),
        ["unknown keyword 'gamma'"],
    ),
    "unknown style keyword": (dict(pair_style="pair_style jkr/marshall cohesion on"), ["unknown keyword 'cohesion'"]),
    "bad effect value": (dict(pair_style="pair_style jkr/marshall rolling maybe"), ["rolling", "'maybe'"]),
    "stiffness scale zero": (
        dict(pair_style="pair_style jkr/marshall stiffness_scale 0"),
        ["stiffness_scale = 0", "(0, 1]"],
    ),
    "stiffness scale above one": (
        dict(pair_style="pair_style jkr/marshall stiffness_scale 1.5"),
        ["stiffness_scale = 1.5"],
    ),
    "wall stiffness scale": (
        dict(wall=f"fix wall all wall/jkr/marshall zplane 0 NULL {material_words()} stiffness_scale -1"),
        ["fix wall/jkr/marshall", "stiffness_scale = -1"],
    ),
    "bad break rule": (dict(pair_style="pair_style jkr/marshall break never"), ["break", "'never'"]),
    "negative rolling damping": (
        dict(pair_style="pair_style jkr/marshall rolling_damping -0.5"),
        ["rolling_damping = -0.5", ">= 0"],
    ),
    "wall rolling damping": (
        dict(wall=f"fix wall all wall/jkr/marshall zplane 0 NULL {material_words()} rolling_damping x"),
        ["fix wall/jkr/marshall", "rolling_damping", "'x'"],
    ),
    "bad impact speed": (dict(pair_style="pair_style jkr/marshall impact_speed -1"), ["impact_speed = -1"]),
    # LAMMPS's own message; 4 Jul 2026 adds the pair ("2 2: is not set"), 4 Feb 2025 does not
    "missing type pair": (
        dict(ntypes=2, pair_coeff=f"pair_coeff 1 1 {material_words()}"),
        ["All pair coeffs are not set"],
    ),
    "atom style atomic": (dict(atom_style="atomic"), ["atom_style sphere", "atom_style atomic", "radius"]),
    "ghost velocities off": (dict(comm="comm_modify vel no"), ["comm_modify vel yes", "vel no"]),
    "periodic box too short": (
        dict(box_x=2.0 * RADIUS, boundary="p f f"),
        ["periodic box length in x = 2e-06", "cutoff"],
    ),
    "wall value": (
        dict(
            wall="fix wall all wall/jkr/marshall zplane 0 NULL E 1e9 nu 0.3 w 0.03 e 0.5 mu 0.3 "
            "theta 0.01 twist_limit -2"
        ),
        ["twist_limit = -2"],
    ),
    "wall material": (
        dict(wall="fix wall all wall/jkr/marshall zplane 0 NULL E 1e9 nu 0.7 w 0.03 e 0.5 mu 0.3 theta 0.01"),
        ["fix wall/jkr/marshall", "nu = 0.7"],
    ),
    "wall unknown keyword": (
        dict(wall=f"fix wall all wall/jkr/marshall zplane 0 NULL {material_words()} wiggle 1"),
        ["unknown keyword 'wiggle'"],
    ),
    "wall in periodic z": (
        dict(boundary="f f p", wall=f"fix wall all wall/jkr/marshall zplane 0 NULL {material_words()}"),
        ["periodic in z"],
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_input_is_reported(lammps, tmp_path, case):
    kwargs, expected = CASES[case]
    result = lammps.run(scene(**kwargs), tmp_path, check=False)
    assert result.returncode != 0, f"{case}: LAMMPS must stop"
    errors = [line for line in result.output.splitlines() if "ERROR" in line]
    assert errors, f"{case}: no ERROR line in\n{result.output[-2000:]}"
    text = result.output[result.output.index("ERROR") :]
    for fragment in expected:
        assert fragment in text, f"{case}: '{fragment}' not in the error:\n{text[:1000]}"


def test_good_input_runs(lammps, tmp_path):
    """The base scene of these cases is valid: only the one bad word makes it fail."""
    result = lammps.run(scene(wall=f"fix wall all wall/jkr/marshall zplane 0 NULL {material_words()}"), tmp_path)
    assert result.returncode == 0
