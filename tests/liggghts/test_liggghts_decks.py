"""The LIGGGHTS decks of inputs/liggghts run as a user runs them (from any folder, -var inputs), on the
templated fast path, and give the law's numbers: the pull-off deck reaches -F_C and breaks at -delta_C;
the collision deck with w = 0 rebounds with e (9.7); a small deposition (20 spheres, H = L) inserts all,
settles, leaves no overlap beyond 5 % of rp and a run folder that `adpack analyze` reads."""

import json
import re
import subprocess

import numpy as np
import pytest
from conftest import REPO
from scene import equal_spheres, read_table

INPUTS = REPO / "inputs" / "liggghts"
NOT_WHITELISTED = "not located in any whitelist"


def run_deck(liggghts, name, workdir, variables):
    """The deck's text after lines setting its index variables (what -var NAME VALUE does): the deck is the
    input file itself, so its `jump SELF` loops work."""
    lines = [f"variable {k} index {v}" for k, v in dict(variables, inputs=str(INPUTS)).items()]
    return liggghts.run("\n".join(lines) + "\n" + (INPUTS / name).read_text(), workdir)


def test_pulloff_deck(liggghts, tmp_path):
    result = run_deck(liggghts, "pulloff.liggghts", tmp_path, {})
    assert NOT_WHITELISTED not in result.output
    s = equal_spheres()
    table = read_table(tmp_path / "pulloff.txt")
    force = table[:, 2]
    print(f"pulloff deck: min F / F_C = {force.min() / s.F_C:.6f}")
    assert force.min() / s.F_C == pytest.approx(-1.0, rel=1e-3)
    first_dead = int(np.argmax(force == 0.0))
    assert first_dead > 0 and np.all(force[first_dead:] == 0.0)
    # the printed distance has 9 digits: the break overlap to 1e-2 delta_C
    assert (2e-6 - table[first_dead, 1]) / s.delta_C == pytest.approx(-1.0, abs=0.01)


@pytest.mark.parametrize("e", [0.5, 0.9])
def test_collision_deck_without_adhesion_rebounds_with_e(liggghts, tmp_path, e):
    result = run_deck(liggghts, "collision.liggghts", tmp_path, {"w": 0.0, "e": e, "V": 0.5})
    assert NOT_WHITELISTED not in result.output
    e_n = float(re.search(r"adpack collision: e_n = (\S+)", result.output).group(1))
    print(f"collision deck, w = 0: e_n = {e_n:.6f} (e = {e})")
    assert e_n == pytest.approx(e, rel=1e-3)


def test_small_deposition_settles_and_is_analysed(liggghts, tmp_path):
    n = 20
    result = run_deck(liggghts, "deposition.liggghts", tmp_path, {"N": n, "H_L": 1})
    assert NOT_WHITELISTED not in result.output
    assert "settled (" in result.output, result.output[-2000:]
    params = json.loads((tmp_path / "params.json").read_text())
    assert (params["N"], params["rp"], params["engine"]) == (n, 1e-6, "liggghts")
    assert params["L"] == pytest.approx(20e-6, rel=1e-12) and params["H"] == pytest.approx(20e-6, rel=1e-12)
    from scene import read_last_dump

    atoms = read_last_dump(tmp_path / "final_atoms.dump")  # id type x y z radius vx vy vz
    assert len(atoms) == n and np.array_equal(atoms[:, 0], np.arange(1, n + 1))
    assert np.allclose(atoms[:, 5], 1e-6, rtol=1e-12)
    z = atoms[:, 4]
    assert z.min() > 0.9e-6 and z.max() < 20e-6, "all on the plane or on other spheres, none left in flight"
    # no overlap deeper than 5 % of rp (periodic in x and y)
    L = params["L"]
    d = atoms[:, None, 2:5] - atoms[None, :, 2:5]
    d[..., :2] -= L * np.round(d[..., :2] / L)
    dist = np.linalg.norm(d, axis=2) + np.eye(n)
    assert (2e-6 - dist).max() < 0.05e-6
    proc = subprocess.run(
        [str(REPO / ".venv" / "bin" / "adpack"), "analyze", str(tmp_path), "--no-figures"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    summary = json.loads((tmp_path / "analysis.json").read_text())
    assert summary["n_atoms"] == n and summary["Ad"] == pytest.approx(48, rel=1e-9)


@pytest.mark.parametrize(("stiffness_scale", "dt_factor"), [(1, "-1"), (0.1, "-1"), (1, "0.03")])
def test_deposition_dt_factor_auto_is_the_lammps_decks_rule(liggghts, tmp_path, stiffness_scale, dt_factor):
    # dt_factor -1 (auto, the deck's default) resolves as adpack.formulas.auto_dt_factor does for the LAMMPS
    # deck: 0.02 for a reduced material, 0.05 for the physical one; a given value is kept. dt is that factor
    # times the same t_min, so against a run at 0.02 it scales by the factor's ratio. Ten steps suffice: the
    # deck writes params.json before it runs (and then stops at its step limit).
    from adpack.formulas import auto_dt_factor

    def params(factor, folder):
        lines = [
            f"variable {k} index {v}"
            for k, v in {
                "N": 3,
                "H_L": 1,
                "max_steps": 10,
                "inputs": str(INPUTS),
                "stiffness_scale": stiffness_scale,
                "dt_factor": factor,
            }.items()
        ]
        liggghts.run("\n".join(lines) + "\n" + (INPUTS / "deposition.liggghts").read_text(), folder, check=False)
        return json.loads((folder / "params.json").read_text())

    got = params(dt_factor, tmp_path / "run")
    reference = params("0.02", tmp_path / "reference")
    expected = auto_dt_factor(stiffness_scale) if dt_factor == "-1" else float(dt_factor)
    assert got["dt_factor"] == expected
    assert got["dt_rule"] == ("auto" if dt_factor == "-1" else "given")
    assert got["dt"] == pytest.approx(reference["dt"] * expected / 0.02, rel=1e-12)
