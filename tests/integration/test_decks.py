"""The decks of inputs/ run as they are, through ``adpack run``, with the real LAMMPS and plugin.

Small but complete scenes (about a minute in all on 2 cores):
- deposition of 100 particles (H = L instead of 4 L to shorten the fall; every other value the seed's):
  all injected, all inside the box, no overlap above 5 % of rp, the settle criterion met, dumps readable;
- deck variables reach LAMMPS: rp = 5 um gives L = 100 um and H = 100 um in params.json, log and dump;
- the gravity criterion warning and the step-limit stop;
- collision: the w = 0 restitution equals e (D2), head-on without spin runs without the tangential effects;
- pull-off: the tensile peak -F_C at -3^(-2/3) delta_C and the break at -delta_C (D1);
- a LAMMPS error is passed on with its ERROR line.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from adpack import cli
from adpack.readers import read_last_atom_frame, read_last_contact_frame

REPO_INPUTS = Path(__file__).resolve().parents[2] / "inputs"


def adpack_run(capsys, scene: str, out: Path, lammps, *params: str) -> tuple[int, str, str]:
    """Run ``adpack run scene --out out params...`` with the test's LAMMPS and plugin."""
    code = cli.main(
        ["run", scene, "--out", str(out), "--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin), *params]
    )
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def read_json(path: Path) -> dict:
    return json.loads(path.read_text())


# --- deposition ------------------------------------------------------------------------------------------------

N_SMALL = 100


@pytest.fixture(scope="module")
def small_deposition(lammps, tmp_path_factory):
    out = tmp_path_factory.mktemp("deposition") / "run"
    tools = ["--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin)]
    code = cli.main(["run", "deposition", "--N", str(N_SMALL), "--H_L", "1", "--out", str(out), *tools])
    return code, out


def test_small_deposition_completes_with_its_run_folder(small_deposition):
    code, out = small_deposition
    assert code == 0, (out / "screen.txt").read_text()[-3000:]
    for name in (
        "params.json",
        "command.txt",
        "log.lammps",
        "final_atoms.dump",
        "final_contacts.dump",
        "final.restart",
        "run.json",
    ):
        assert (out / name).is_file(), name
    assert "-var N 100" in (out / "command.txt").read_text()
    run = read_json(out / "run.json")
    assert run["returncode"] == 0 and run["particle_steps"] > 0


def test_small_deposition_params_are_the_decks_derived_values(small_deposition):
    _, out = small_deposition
    p = read_json(out / "params.json")
    assert (p["N"], p["rp"], p["rho"], p["U0"], p["w"]) == (100, 1e-6, 2500, 0.5, 0.03)
    assert p["L"] == pytest.approx(20 * p["rp"], rel=1e-9)
    assert p["H"] == pytest.approx(1 * p["L"], rel=1e-9)
    # seed section 2.2: U = sqrt(U0^2 + 2 g H), dU = (U - U0)/U0
    assert p["dU"] == pytest.approx(math.sqrt(p["U0"] ** 2 + 2 * p["g"] * p["H"]) / p["U0"] - 1, rel=1e-6)
    # g = auto: the largest g with dU <= 1 % and p_g/p_i <= 1 % (seed 2.2, 3.1), never below 9.81
    assert p["g_rule"] == "auto"
    g_criteria = min(p["U0"] ** 2 * (1.01**2 - 1) / (2 * p["H"]), 0.01 * 3 * p["U0"] ** 2 / (16 * p["rp"]))
    assert p["g"] == pytest.approx(max(9.81, g_criteria), rel=1e-8)
    assert p["g"] > 9.81 and p["dU"] == pytest.approx(0.01, rel=1e-6) and p["pg_pi"] < 0.01
    assert p["Ad"] == pytest.approx(p["w"] / (2 * p["rho"] * p["U0"] ** 2 * 0.5 * p["rp"]), rel=1e-9)
    # time step: 0.02 min(t_c, T0, 10 T_R); in flight: fall time / interval particles of volume 4/3 pi rp^3
    assert p["dt"] == pytest.approx(0.02 * min(p["t_hertz"], p["T_jkr"], 10 * p["T_rayleigh"]), rel=1e-8, abs=0)
    assert p["dt_insert"] == pytest.approx(2 * p["rp"] / p["U0"], rel=1e-3)
    assert p["n_flight"] == pytest.approx(p["t_fall"] / p["dt_insert"], rel=1e-8)
    volume = 4 / 3 * math.pi * p["rp"] ** 3
    assert p["phi_flight"] == pytest.approx(p["n_flight"] * volume / (p["L"] ** 2 * p["H"]), rel=1e-8)
    assert p["skin"] == pytest.approx(0.2 * p["rp"], rel=1e-12)


def test_small_deposition_final_state_is_a_settled_adhesive_packing(small_deposition):
    _, out = small_deposition
    p = read_json(out / "params.json")
    atoms = read_last_atom_frame(out / "final_atoms.dump")
    assert len(atoms.ids) == N_SMALL and sorted(atoms.ids) == list(range(1, N_SMALL + 1))
    assert np.allclose(atoms.radii, p["rp"], rtol=1e-12)
    x = atoms.positions
    L, rp = p["L"], p["rp"]
    assert np.all((x[:, :2] >= 0) & (x[:, :2] <= L))
    # above the plane (contact with the wall at z = 0 costs at most a small overlap) and below the inlet
    assert x[:, 2].min() > 0.95 * rp and x[:, 2].max() < p["H"]
    # no overlap above 5 % of rp (minimum image in the periodic x and y)
    d = x[:, None, :] - x[None, :, :]
    d[..., :2] -= L * np.round(d[..., :2] / L)
    dist = np.sqrt((d**2).sum(-1))
    np.fill_diagonal(dist, np.inf)
    assert dist.min() > 2 * rp - 0.05 * rp
    # adhesive packing at Ad = 48: nothing is left floating; every particle rests on the plane or on
    # at least one living contact (necks included)
    contacts = read_last_contact_frame(out / "final_contacts.dump")
    alive = contacts.quantities["state"] > 0
    assert alive.sum() > N_SMALL / 2
    touching = set(contacts.id_i[alive]) | set(contacts.id_j[alive])
    on_plane = set(atoms.ids[x[:, 2] < rp + 0.01 * rp])
    assert touching | on_plane == set(range(1, N_SMALL + 1))
    # the geometric contact count c_contact agrees with centre distances < r_i + r_j
    expected = (dist < 2 * rp).sum(axis=1)
    assert np.array_equal(atoms.columns["c_contact"].astype(int), expected)
    # the dumped overlap is r_i + r_j - distance, with the deck's distance column
    assert np.allclose(contacts.quantities["overlap"], 2 * rp - contacts.columns["dist"], atol=1e-6 * rp)


def test_small_deposition_met_its_settle_criterion(small_deposition):
    _, out = small_deposition
    p = read_json(out / "params.json")
    log = (out / "log.lammps").read_text()
    assert f"adpack deposition: all {N_SMALL} particles injected" in log
    settled = re.search(
        r"settled \((speed|displacement|network) criterion\) at step (\d+), t = (\S+) s: "
        r"(?:contact network frozen and no contact mobilised above \S+ \(largest (\S+)\) at \d+ checks; )?"
        r"max speed (\S+) m/s(, largest window-mean move (\S+) rp)?",
        log,
    )
    assert settled, log[-2000:]
    reason, t_settled = settled.group(1), float(settled.group(3))
    if reason == "displacement":
        assert float(settled.group(7)) < p["settle_disp"]
    elif reason == "speed":
        assert float(settled.group(5)) < p["settle_speed"] * p["U0"]
    else:
        # the network criterion's claims, checked on the final dumps (they are written at the settling check):
        # no contact at a limit, and every particle touches another one or the wall
        assert float(settled.group(4)) < p["settle_mobilisation"]
        contacts = read_last_contact_frame(out / "final_contacts.dump")
        assert np.max(contacts.columns["mobilisation"]) < p["settle_mobilisation"]
        atoms = read_last_atom_frame(out / "final_atoms.dump")
        alive = contacts.alive()
        touched = np.zeros(N_SMALL + 1, dtype=bool)
        touched[contacts.id_i[alive]] = touched[contacts.id_j[alive]] = True
        on_wall = atoms.positions[:, 2] <= p["rp"] + p["delta_C"]
        assert np.all(touched[atoms.ids.astype(int)] | on_wall)
    # it cannot settle before the last particle has landed
    assert t_settled > (N_SMALL - 1) * p["dt_insert"] + p["t_fall"]


WINDOW_LINE = re.compile(
    r"window (\d+) ends at t = \S+ s: largest window-mean move (\S+) rp, (\d+) of (\d+) moved more than (\S+) rp"
)
SETTLED_STEP = re.compile(r"settled \((\w+) criterion\) at step (\d+)")


def test_the_displacement_rule_counts_its_movers_and_admits_settle_quantile_of_n(small_deposition, lammps, tmp_path):
    _, out = small_deposition
    p = read_json(out / "params.json")
    assert p["settle_quantile"] == 1e-4 and p["movers_admitted"] == 0  # floor(1e-4 * 100): the largest-move rule
    windows = WINDOW_LINE.findall((out / "log.lammps").read_text())
    assert windows
    for _, largest, movers, n, limit in windows:
        # the window's two reductions agree: nobody moved beyond the limit exactly when the largest move is below
        assert int(n) == N_SMALL and float(limit) == p["settle_disp"]
        assert (int(movers) == 0) == (float(largest) < p["settle_disp"])
    # the first window is compared with the positions at its start: spheres still landing move beyond the limit
    assert int(windows[0][2]) > 0
    reason, step = SETTLED_STEP.search((out / "log.lammps").read_text()).groups()
    # the same bed with one mover in a hundred admitted: the rule is weaker, so it settles no later, and if by
    # displacement then with at most that one mover in its last window
    loose = tmp_path / "loose"
    tools = ["--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin)]
    args = ["run", "deposition", "--N", str(N_SMALL), "--H_L", "1", "--settle_quantile", "0.01", "--out", str(loose)]
    assert cli.main([*args, *tools]) == 0
    assert read_json(loose / "params.json")["movers_admitted"] == 1
    log = (loose / "log.lammps").read_text()
    loose_reason, loose_step = SETTLED_STEP.search(log).groups()
    assert int(loose_step) <= int(step)
    if loose_reason == "displacement":
        assert "(1 admitted)" in log and int(WINDOW_LINE.findall(log)[-1][2]) <= 1


@pytest.mark.parametrize("L_rp", [20, 40, 57])
def test_insertion_keeps_a_constant_flux_per_area_whatever_the_box(lammps, tmp_path, capsys, L_rp):
    # auto: one particle per (20 rp)^2 of plane per 2 rp / U0, so a plane (L_rp/20)^2 times larger gets as
    # many times more particles in the same time (the cost of a bed of given height grows like N, not N^2)
    out = tmp_path / "run"
    code, _, err = adpack_run(capsys, "deposition", out, lammps, "--N", "5", "--L_rp", str(L_rp), "--max_steps", "1")
    assert code == 3, err  # the step limit: only the deck's derived values are wanted
    p = read_json(out / "params.json")
    assert p["insert_rule"] == "constant_flux" and p["flux_side_rp"] == 20
    wanted = 2 * p["rp"] / p["U0"] * (20 / L_rp) ** 2
    assert p["M_insert"] == round(wanted / p["dt"])
    assert p["dt_insert"] == pytest.approx(p["M_insert"] * p["dt"], rel=1e-9)
    assert p["insert_flux"] == pytest.approx(1 / (p["dt_insert"] * p["L"] ** 2), rel=1e-9)
    # the flux per area is the L = 20 rp one, to the rounding of the interval to whole steps
    assert p["insert_flux"] * (20 * p["rp"]) ** 2 * 2 * p["rp"] / p["U0"] == pytest.approx(1.0, abs=0.5 / p["M_insert"])


def test_insertion_interval_can_still_be_given(lammps, tmp_path, capsys):
    out = tmp_path / "run"
    code, _, err = adpack_run(
        capsys, "deposition", out, lammps, "--N", "5", "--L_rp", "40", "--insert_interval", "8e-6", "--max_steps", "1"
    )
    assert code == 3, err
    p = read_json(out / "params.json")
    assert p["insert_rule"] == "given" and p["M_insert"] == round(8e-6 / p["dt"])


def test_deck_variables_reach_lammps(lammps, tmp_path, capsys):
    out = tmp_path / "run"
    # w and U0 chosen so that the particles stick at once (Ad = 133; at U0 = 0.5 m/s and w = 0.03 a
    # 5 um sphere bounces off the bare plane: V_cr ~ rp^(-5/6))
    code, _, err = adpack_run(
        capsys,
        "deposition",
        out,
        lammps,
        "--N",
        "3",
        "--rp",
        "5e-6",
        "--H_L",
        "1",
        "--w",
        "0.15",
        "--U0",
        "0.3",
        "--settle_periods",
        "100",
    )
    assert code == 0, err
    p = read_json(out / "params.json")
    assert p["rp"] == 5e-6 and p["L"] == pytest.approx(1e-4) and p["H"] == pytest.approx(1e-4)
    log = (out / "log.lammps").read_text()
    assert "L = 0.0001 m, H = 0.0001 m" in log
    atoms = read_last_atom_frame(out / "final_atoms.dump")
    assert atoms.box.hi[0] == pytest.approx(1e-4) and atoms.box.hi[2] == pytest.approx(1e-4 + 1e-5)
    assert np.allclose(atoms.radii, 5e-6)


def test_gravity_warning_and_step_limit(lammps, tmp_path, capsys):
    # U0 = 0.05 m/s from H = 4 L = 80 um: U = sqrt(0.05^2 + 2 g H) = 0.0638 m/s, dU = 27.6 % > 4 %
    out = tmp_path / "run"
    code, stdout, err = adpack_run(capsys, "deposition", out, lammps, "--N", "5", "--U0", "0.05", "--max_steps", "3000")
    assert code == 3
    assert re.search(r"WARNING: adpack deposition: dU = \(U - U0\)/U0 = 27\.\d %", stdout)
    assert "ERROR: adpack deposition: step limit 3000 reached" in err
    assert (out / "final_atoms.dump").is_file()  # the current state is still written


def test_lammps_errors_are_passed_on(lammps, tmp_path, capsys):
    fake_plugin = tmp_path / "not-a-plugin.so"
    fake_plugin.write_text("")
    code = cli.main(
        ["run", "collision", "--out", str(tmp_path / "run"), "--lmp", str(lammps.lmp), "--plugin", str(fake_plugin)]
    )
    err = capsys.readouterr().err
    assert code != 0
    # the first style of the plugin the decks use is its command (LAMMPS says above why the open failed)
    assert "ERROR: Unknown command: jkr/marshall/scales" in err


# --- collision -----------------------------------------------------------------------------------------------


def test_collision_without_adhesion_returns_the_requested_restitution(lammps, tmp_path, capsys):
    out = tmp_path / "run"
    code, stdout, err = adpack_run(capsys, "collision", out, lammps, "--w", "0", "--e", "0.5", "--V", "1")
    assert code == 0, err
    result = read_json(out / "result.json")
    assert result["stuck"] == 0
    assert result["e_n"] == pytest.approx(0.5, abs=0.01)  # D2: alpha_exact(e) gives e for a Hertz impact
    log = (out / "log.lammps").read_text()
    assert "sliding off rolling off twisting off" in log  # head-on, no spin: only what it needs


def test_adhesive_head_on_collision_sticks_below_and_bounces_above_the_critical_speed(lammps, tmp_path, capsys):
    # e = 0.7, alpha_exact: V_cr = 3.3628 v* (physics.md 9.3), v* = 0.15751 m/s -> 0.5297 m/s
    slow, fast = tmp_path / "slow", tmp_path / "fast"
    assert adpack_run(capsys, "collision", slow, lammps, "--V", "0.45")[0] == 0
    assert adpack_run(capsys, "collision", fast, lammps, "--V", "0.62")[0] == 0
    assert read_json(slow / "result.json")["stuck"] == 1
    assert read_json(fast / "result.json")["stuck"] == 0
    assert 0 < read_json(fast / "result.json")["e_n"] < 0.7


def test_oblique_spinning_collision_turns_the_tangential_effects_on(lammps, tmp_path, capsys):
    out = tmp_path / "run"
    code, _, err = adpack_run(capsys, "collision", out, lammps, "--V", "1", "--b", "0.5", "--omega1z", "1e5")
    assert code == 0, err
    assert "sliding on rolling on twisting on" in (out / "log.lammps").read_text()
    result = read_json(out / "result.json")
    assert result["stuck"] == 0 and result["vt_final"] > 0


# --- pull-off --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("rule, break_ratio", [("neck", -1.0), ("pulloff", -(3 ** (-2 / 3)))])
def test_pulloff_curve_peaks_at_minus_F_C_and_breaks_where_the_rule_says(lammps, tmp_path, capsys, rule, break_ratio):
    out = tmp_path / rule
    code, _, err = adpack_run(capsys, "pulloff", out, lammps, "--break", rule)
    assert code == 0, err
    result = read_json(out / "result.json")
    # (9.8): the largest tension -F_C sits at delta = -3^(-2/3) delta_C = -0.480750 delta_C
    assert result["F_min_over_F_C"] == pytest.approx(-1.0, abs=2e-3)
    assert result["delta_at_F_min_over_delta_C"] == pytest.approx(-0.480750, abs=0.01)
    # D1: the last contact sample lies within one sampling interval of the break point
    assert result["broken"] == 1
    assert result["delta_last_over_delta_C"] == pytest.approx(break_ratio, abs=0.01)
    curve = np.loadtxt(out / "pulloff.txt")
    assert curve.shape[1] == 5 and len(curve) > 1000
    assert curve[0, 2] == pytest.approx(0.0, abs=0.01 * read_json(out / "params.json")["F_C"])  # starts at F = 0


def test_two_ranks_run_under_mpirun_and_agree_with_one(lammps, tmp_path, capsys):
    serial, parallel = tmp_path / "np1", tmp_path / "np2"
    assert adpack_run(capsys, "collision", serial, lammps, "--V", "1", "--b", "0.3")[0] == 0
    code, _, err = adpack_run(capsys, "collision", parallel, lammps, "--V", "1", "--b", "0.3", "--np", "2")
    assert code == 0, err
    command = (parallel / "command.txt").read_text()
    assert "mpirun -np 2" in command
    one, two = read_json(serial / "result.json"), read_json(parallel / "result.json")
    assert two["e_n"] == pytest.approx(one["e_n"], rel=1e-9)
    assert two["vt_final"] == pytest.approx(one["vt_final"], rel=1e-6)


# --- size distributions (issue 27 item 4) ------------------------------------------------------------------------


def _class_radii(rp: float, kind: str, count: int, width: float) -> list[float]:
    """The deck's class radii: centres of `count` equal intervals of ln(r/rp) in [-width, width] (lognormal,
    width = size_cut ln size_sigma) or of r/rp - 1 in [-width, width] (uniform, width = size_spread)."""
    centres = [-width + (k + 0.5) * 2 * width / count for k in range(count)]
    return [rp * (math.exp(u) if kind == "lognormal" else 1 + u) for u in centres]


def test_a_uniform_size_distribution_is_inserted_as_its_classes(lammps, tmp_path, capsys):
    out = tmp_path / "run"
    code, _, err = adpack_run(
        capsys, "deposition", out, lammps, "--N", "200", "--L_rp", "40", "--H_L", "1", "--size_dist", "uniform",
        "--size_spread", "0.3", "--size_classes", "8",
    )  # fmt: skip
    assert code == 0, err
    p = read_json(out / "params.json")
    radii = _class_radii(p["rp"], "uniform", 8, 0.3)
    assert p["size_dist"] == "uniform" and p["size_count"] == 8
    assert p["r_min"] == pytest.approx(radii[0], rel=1e-9) and p["r_max"] == pytest.approx(radii[-1], rel=1e-9)
    table = np.loadtxt(out / "size_classes.txt")
    assert np.allclose(table[:, 1], radii, rtol=1e-12) and np.allclose(table[:, 2], 1 / 8, rtol=1e-12)
    # every sphere has a class radius; the counts are those of 200 draws of 1/8 each (chi^2, 7 dof, p > 1e-3)
    atoms = read_last_atom_frame(out / "final_atoms.dump")
    which = np.argmin(np.abs(atoms.radii[:, None] - np.array(radii)[None, :]), axis=1)
    assert np.allclose(atoms.radii, np.array(radii)[which], rtol=1e-12)
    counts = np.bincount(which, minlength=8)
    assert np.sum((counts - 25.0) ** 2 / 25.0) < 24.3
    # the time step is the smallest pair's, stiffness auto is decided on the largest pair (which bounces first)
    small_R, small_m = 0.5 * radii[0], 0.5 * 4 / 3 * math.pi * radii[0] ** 3 * p["rho"]
    E = p["E_model"] / (2 * (1 - p["nu"] ** 2))
    t_c = 2.868265699195333 * (small_m**2 / (small_R * E**2 * p["U"])) ** 0.2
    assert p["t_hertz"] == pytest.approx(t_c, rel=1e-8)
    assert p["R_stick"] == pytest.approx(0.5 * radii[-1], rel=1e-9)
    log = (out / "log.lammps").read_text()
    E_phys = p["E"] / (2 * (1 - p["nu"] ** 2))
    R, m = 0.5 * radii[-1], 0.5 * 4 / 3 * math.pi * radii[-1] ** 3 * p["rho"]
    F_C, d_C = 1.5 * math.pi * p["w"] * R, (27 * math.pi**2 / 64 * p["w"] ** 2 * R / E_phys**2) ** (1 / 3)
    v_cr = 3.3628 * math.sqrt(F_C * d_C / m)  # e = 0.7 (physics.md 9.3)
    assert f"critical sticking speed of the physical material {v_cr:.4g} m/s" in log
    # the analysis reports the sizes: Z per class, Ad of rp and of the Sauter radius
    assert cli.main(["analyze", str(out), "--no-figures"]) == 0
    a = read_json(out / "analysis.json")
    assert a["sizes"]["polydisperse"] and len(a["sizes"]["classes"]) == 8
    assert sum(c["n_spheres"] for c in a["sizes"]["classes"]) == 200
    r = atoms.radii
    assert a["sizes"]["sauter_radius"] == pytest.approx(np.sum(r**3) / np.sum(r**2), rel=1e-12)
    assert a["Ad_sauter"] == pytest.approx(a["Ad"] * p["rp"] / a["sizes"]["sauter_radius"], rel=1e-9)


@pytest.mark.parametrize(
    "arguments, message",
    [
        (["--size_dist", "lognormal", "--size_sigma", "1"], "--size_sigma 1: must be > 1"),
        (["--size_dist", "uniform", "--size_spread", "1.2"], "--size_spread 1.2: must be in (0, 1)"),
        (["--size_dist", "gamma"], "--size_dist gamma: must be one of mono, lognormal, uniform"),
        (["--size_dist", "lognormal", "--size_classes", "1"], "--size_classes 1: must be >= 2"),
    ],
)
def test_a_wrong_size_distribution_is_refused_by_the_cli(lammps, tmp_path, capsys, arguments, message):
    code, _, err = adpack_run(capsys, "deposition", tmp_path / "run", lammps, "--N", "5", *arguments)
    assert code == 2 and message in err
    assert not (tmp_path / "run").exists()


def test_the_deck_refuses_a_distribution_that_cannot_be_inserted(lammps, tmp_path):
    # lmp -in directly (no CLI checks): sigma <= 1, and a largest sphere the plane cannot place
    base = REPO_INPUTS / "deposition.lmp"
    for variables, message in (
        ({"size_dist": "lognormal", "size_sigma": 0.9}, "size_sigma = 0.9 must be > 1"),
        ({"size_dist": "lognormal", "size_sigma": 3.0, "L_rp": 8}, "needs a plane of at least 4.1 r_max"),
    ):
        work = tmp_path / str(len(variables)) / str(variables.get("L_rp", 0))
        result = lammps.run(
            base.read_text(), work, check=False, variables={"inputs": str(REPO_INPUTS), "N": 5, **variables}
        )
        assert result.returncode == 2, result.output[-2000:]
        assert message in result.output
