"""The LIGGGHTS decks of inputs/liggghts run as a user runs them (from any folder, -var inputs), on the
templated fast path, and give the law's numbers: the pull-off deck reaches -F_C and breaks at -delta_C;
the collision deck with w = 0 rebounds with e (9.7); a small deposition (20 spheres, H = L) inserts all,
settles, leaves no overlap beyond 5 % of rp and a run folder that `adpack analyze` reads, contacts included;
the deposition deck resolves stiffness_scale and dt_factor auto as the core does and has the LAMMPS
deposition deck's numbers at the same settings."""

import json
import os
import re
import subprocess

import numpy as np
import pytest
from conftest import BUILD, REPO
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
    # the displacement rule admits floor(settle_quantile N) movers (none here) and counts them every window,
    # in agreement with the window's largest move (as inputs/deposition.lmp)
    assert (params["settle_quantile"], params["movers_admitted"]) == (1e-4, 0)
    windows = re.findall(r"largest window-mean move (\S+) rp, (\d+) of (\d+) moved more than (\S+) rp", result.output)
    assert windows and int(windows[0][1]) > 0  # the first window: spheres still landing
    for largest, movers, total, limit in windows:
        assert int(total) == n and float(limit) == params["settle_disp"]
        assert (int(movers) == 0) == (float(largest) < params["settle_disp"])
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
    # the contact dump of the LAMMPS deck's quantities: every row a live contact, necks included, and the
    # network coordination from it
    lines = (tmp_path / "final_contacts.dump").read_text().splitlines()
    rows = np.array([[float(v) for v in line.split()] for line in lines[lines.index(next(
        x for x in lines if x.startswith("ITEM: ENTRIES"))) + 1:]])  # fmt: skip
    assert rows.shape[1] == 10 and len(rows) >= 1
    assert set(np.unique(rows[:, 8])) <= {1.0, 2.0} and np.all(rows[:, 6] > 0)  # state, contact radius a
    # the compressed ones are exactly the overlapping pairs (the necked ones lie beyond r_i + r_j)
    overlapping = {(i + 1, j + 1) for i in range(n) for j in range(i + 1, n) if dist[i, j] < 2e-6}
    compressed = {tuple(sorted((int(a), int(b)))) for a, b, state in rows[:, [0, 1, 8]] if state == 1}
    assert compressed == overlapping and len(overlapping) >= 1
    assert np.all((rows[:, 9] >= 0) & (rows[:, 9] <= 1))  # mobilisation
    assert summary["Z_network_mean"] > 0


def deposition_params(liggghts, folder, values: dict) -> dict:
    """The deposition deck's params.json for ``values`` (10 steps: it writes params.json before it runs)."""
    variables = {"N": 3, "H_L": 1, "max_steps": 10, "inputs": str(INPUTS), **values}
    lines = [f"variable {k} index {v}" for k, v in variables.items()]
    liggghts.run("\n".join(lines) + "\n" + (INPUTS / "deposition.liggghts").read_text(), folder, check=False)
    return json.loads((folder / "params.json").read_text())


@pytest.mark.parametrize(
    ("stiffness_scale", "dt_factor", "expected"), [("-1", "-1", 0.02), ("1", "-1", 0.05), ("0.1", "-1", 0.02),
                                                   ("1", "0.03", 0.03)]
)  # fmt: skip
def test_deposition_auto_rules_are_the_cores(liggghts, tmp_path, stiffness_scale, dt_factor, expected):
    # the deck's defaults (-1 = auto) go to jkr/marshall/scales: at the defaults the impacts stick (U = 0.505 m/s
    # below V_cr of the physical material), so stiffness_scale 0.01 and the rule's 0.02; the physical material
    # bounces-safe 0.05; a given value is kept. dt is that factor times min(t_c, T0, 10 T_R) of the model.
    got = deposition_params(liggghts, tmp_path / "run", {"stiffness_scale": stiffness_scale, "dt_factor": dt_factor})
    assert got["stiffness_scale"] == (0.01 if stiffness_scale == "-1" else float(stiffness_scale))
    assert got["stiffness_rule"] == ("auto" if stiffness_scale == "-1" else "given")
    assert got["dt_factor"] == expected and got["dt_rule"] == ("auto" if dt_factor == "-1" else "given")
    assert got["dt"] == pytest.approx(got["dt_advised"] * expected / 0.02, rel=1e-12)
    assert got["V_cr"] > got["U"] if stiffness_scale == "-1" else True


def test_deposition_has_the_lammps_decks_numbers(liggghts, tmp_path):
    """The same settings in both decks give the same law's numbers and the same schedule: both decks ask the
    core (jkr/marshall/scales) and apply the same insertion and settling rules."""
    ours = deposition_params(liggghts, tmp_path / "liggghts", {})
    folder = tmp_path / "lammps"
    folder.mkdir()
    command = [str((BUILD / "lmp").resolve()), "-in", str(REPO / "inputs" / "deposition.lmp"), "-var", "inputs",
               str(REPO / "inputs"), "-var", "plugin", str((BUILD / "adpackplugin.so").resolve())]  # fmt: skip
    for name, value in {"N": 3, "H_L": 1, "max_steps": 1}.items():
        command += ["-var", name, str(value)]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    subprocess.run(command, cwd=folder, env=env, capture_output=True, text=True, timeout=600)
    theirs = json.loads((folder / "params.json").read_text())
    exact = ("stiffness_scale", "dt_factor", "stiffness_rule", "dt_rule", "M_insert", "check_steps", "window_steps",
             "settle_checks", "insert_rule", "g_rule")  # fmt: skip
    for name in exact:
        assert ours[name] == theirs[name], name
    close = ("dt", "dt_advised", "F_C", "delta_C", "v_star", "t_hertz", "T_jkr", "T_rayleigh", "V_cr", "E_model",
             "w_model", "mu_model", "g", "U", "Ad", "dt_insert", "t_fall", "t_settle", "L", "H")  # fmt: skip
    for name in close:
        assert ours[name] == pytest.approx(theirs[name], rel=1e-9), name
