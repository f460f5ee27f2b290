"""LIGGGHTS input text for the adpack tests: the same scenes as tests/integration (scene.py), written in
LIGGGHTS's idiom — atom_style granular, materials from fix property/global, pair_style gran with the
jkr/marshall sub-models, fix wall/gran for the wall."""

from __future__ import annotations

from scene import MU, POISSON, THETA, WORK_OF_ADHESION, YOUNG


def header(box, ntypes: int = 1, processors: str = "") -> str:
    """Box and atom style; `hard_particles yes` lifts LIGGGHTS's SI check E <= 1e9 Pa (not a physics limit)."""
    xlo, xhi, ylo, yhi, zlo, zhi = box
    return f"""units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
{processors}
region box block {xlo!r} {xhi!r} {ylo!r} {yhi!r} {zlo!r} {zhi!r} units box
create_box {ntypes} box
hard_particles yes
"""


def materials(ntypes: int, E=None, nu=None, w=None, e=None, mu=None, theta=None) -> str:
    """fix property/global lines: E and nu per type (lists or one value), the rest per type pair (n x n lists
    or one value for all pairs)."""

    def per_type(value, default):
        value = default if value is None else value
        return value if isinstance(value, list) else [value] * ntypes

    def per_pair(value, default):
        value = default if value is None else value
        if not isinstance(value, list):
            value = [[value] * ntypes for _ in range(ntypes)]
        return [v for row in value for v in row]

    def words(values):
        return " ".join(repr(float(v)) for v in values)

    pair = f"peratomtypepair {ntypes}"
    lines = [
        f"fix m1 all property/global youngsModulus peratomtype {words(per_type(E, YOUNG))}",
        f"fix m2 all property/global poissonsRatio peratomtype {words(per_type(nu, POISSON))}",
        f"fix m3 all property/global coefficientRestitution {pair} {words(per_pair(e, 1.0))}",
        f"fix m4 all property/global coefficientFriction {pair} {words(per_pair(mu, MU))}",
        f"fix m5 all property/global workOfAdhesion {pair} {words(per_pair(w, WORK_OF_ADHESION))}",
        f"fix m6 all property/global criticalRollingAngle {pair} {words(per_pair(theta, THETA))}",
    ]
    return "\n".join(lines) + "\n"


def model(sliding: bool = True, rolling: bool = True, settings: str = "") -> str:
    """The model string of pair_style gran and fix wall/gran, with the jkr/marshall settings."""
    return (
        "model jkr/marshall tangential "
        + ("jkr/marshall" if sliding else "off")
        + " rolling_friction "
        + ("jkr/marshall" if rolling else "off")
        + (" " + settings if settings else "")
    )
