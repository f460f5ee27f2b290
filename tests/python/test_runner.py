"""``adpack run`` without LAMMPS: parameters from the decks, the Ad -> U0 derivation, bad input, progress.

Every bad input must stop with a message naming the keyword and the value, exit code 2, and nothing
created on disk. The LAMMPS runs of the decks are in tests/integration/test_decks.py.
"""

from __future__ import annotations

import math
import shlex
from pathlib import Path

import pytest
from adpack import cli, engine, scenes
from adpack.progress import RunProgress


def run_cli(*argv: str) -> int:
    return cli.main(["run", *argv])


# --- the decks are the source of the parameters and defaults -----------------------------------------


def test_deposition_defaults_are_the_seed_table_ii_values_and_the_calibrated_set():
    defaults = engine.deck_variables("deposition")
    seed_table = {
        "N": 1000,
        "rp": 1e-6,
        "rho": 2500,
        "U0": 0.5,
        "L_rp": 20,
        "H_L": 4,
        "w": 0.03,
        "mu": 0.3,
    }
    for name, value in seed_table.items():
        assert float(defaults[name]) == pytest.approx(value, rel=1e-12), name
    # fitted on Table I (docs/notes/reproduction-findings.md, finding 10), and the assumptions of physics.md §10
    calibrated = {"E": 3e8, "theta": 0.1, "rolling_damping": 1.0, "nu": 0.3, "e": 0.7}
    assert {name: float(defaults[name]) for name in calibrated} == calibrated
    assert "inputs" not in defaults and "plugin" not in defaults  # set by the runner itself
    # the two-sphere scenes keep the worked-example material their oracles are written for
    for scene in ("collision", "pulloff"):
        other = engine.deck_variables(scene)
        assert (float(other["E"]), float(other["theta"]), float(other["rolling_damping"])) == (1e9, 0.01, 0.0), scene
    # and the LIGGGHTS twin of the deposition deck has the same calibrated set
    liggghts = engine.deck_variables("deposition", "liggghts")
    assert {name: float(liggghts[name]) for name in calibrated} == calibrated


def test_every_scene_has_the_shared_model_parameters():
    for scene in engine.SCENE_DECKS:
        names = engine.deck_variables(scene)
        for shared in ("E", "nu", "w", "e", "mu", "theta", "adhesion", "damping", "dt_factor", "skin_factor"):
            assert shared in names, (scene, shared)


# --- Ad -> U0 ----------------------------------------------------------------------------------------------


def test_adhesion_number_of_the_seed_default_case():
    # w = 30 mJ/m^2, rho = 2500, U0 = 0.5 m/s, rp = 1 um: Ad = 0.03 / (2 * 2500 * 0.25 * 5e-7) = 48
    assert scenes.adhesion_number(0.03, 2500, 0.5, 1e-6) == pytest.approx(48.0, rel=1e-12)


@pytest.mark.parametrize("Ad", [0.05, 1.0, 48.0, 3.7e3])
def test_injection_speed_inverts_the_adhesion_number(Ad):
    U0 = scenes.injection_speed_for(Ad, 0.02, 2500, 5e-6)
    assert scenes.adhesion_number(0.02, 2500, U0, 5e-6) == pytest.approx(Ad, rel=1e-12)


def test_Ad_flag_derives_U0_from_the_runs_own_rp_w_rho(capsys, tmp_path):
    # Ad = 12 with the defaults w = 0.03, rho = 2500, rp = 1e-6: U0 = sqrt(0.03/(2*2500*12*5e-7)) = 1 m/s
    assert run_cli("deposition", "--Ad", "12", "--out", str(tmp_path / "a"), "--dry-run") == 0
    command = shlex.split(capsys.readouterr().out.splitlines()[0])
    U0 = float(command[command.index("U0") + 1])
    assert U0 == pytest.approx(1.0, rel=1e-10)
    # with other rp and w given on the command line, those enter: U0 = sqrt(0.01/(2*2500*12*5e-6)) = sqrt(1/30)
    assert (
        run_cli("deposition", "--Ad", "12", "--rp", "1e-5", "--w", "0.01", "--out", str(tmp_path / "b"), "--dry-run")
        == 0
    )
    command = shlex.split(capsys.readouterr().out.splitlines()[0])
    assert float(command[command.index("U0") + 1]) == pytest.approx(math.sqrt(1 / 30), rel=1e-10)
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


# --- bad input: a clear message, exit code 2, nothing created -----------------------------------------------


@pytest.mark.parametrize(
    "argv, message",
    [
        (["crystal"], "unknown scene 'crystal'"),
        (["deposition", "--Ad", "-1"], "--Ad -1: must be > 0"),
        (["deposition", "--Ad", "0"], "--Ad 0: must be > 0"),
        (["deposition", "--Ad", "1", "--U0", "0.5"], "either --Ad or --U0"),
        (["deposition", "--Ad", "1", "--w", "0"], "needs w > 0"),
        (["collision", "--Ad", "1"], "--Ad applies to the deposition scene only"),
        (["deposition", "--rp", "-1e-6"], "--rp -1e-6: must be > 0"),
        (["deposition", "--rp", "big"], "--rp big: must be a number"),
        (["deposition", "--N", "-3"], "--N -3: must be >= 1"),
        (["deposition", "--N", "2.5"], "--N 2.5: must be an integer"),
        (["deposition", "--nu", "0.5"], "--nu 0.5: must be in (-1, 0.5)"),
        (["deposition", "--e", "0"], "--e 0: must be in (0, 1]"),
        (["deposition", "--rolling", "maybe"], "--rolling maybe: must be one of on, off"),
        (["deposition", "--porosity", "0.4"], "unknown parameter --porosity for scene deposition"),
        (["collision", "--N", "10"], "unknown parameter --N for scene collision"),
        (["collision", "--b", "1"], "--b 1: must be in [0, 1)"),
        (["collision", "--omega1z", "nan"], "--omega1z nan: must be a finite number"),  # the deck's if failed on it
        (["collision", "--omega2y", "inf"], "--omega2y inf: must be a finite number"),
        (["deposition", "--N"], "--N needs a value"),
        (["deposition", "--N", "5", "--N", "6"], "--N given twice"),
        (["deposition", "--inputs", "x"], "--inputs is set by adpack run itself"),
        (["deposition", "--np", "0"], "--np 0: must be >= 1"),
        (["deposition", "stray"], "unexpected argument 'stray'"),
        (["deposition", "--g", "strong"], "--g strong: must be a number or auto"),
        (["deposition", "--g", "-2"], "--g -2: must be > 0"),
        (["deposition", "--g", "0"], "--g 0: must be > 0"),  # the deck divides by g (the Froude number)
        (["deposition", "--stiffness_scale", "0"], "--stiffness_scale 0: must be in (0, 1]"),
        (["deposition", "--settle_mobilisation", "1.5"], "--settle_mobilisation 1.5: must be in (0, 1]"),
        (["deposition", "--settle_quantile", "0.5"], "--settle_quantile 0.5: must be in [0, 0.01]"),
        (["deposition", "--settle_network", "-1"], "--settle_network -1: must be >= 0"),
        (["deposition", "--settle_network", "2.5"], "--settle_network 2.5: must be an integer"),
        (["collision", "--stiffness_scale", "2"], "--stiffness_scale 2: must be in (0, 1]"),
        (
            ["deposition", "--stiffness_scale", "0.1", "--fidelity", "physical"],
            "--fidelity physical runs stiffness_scale 1",
        ),
        (["deposition", "--dt_factor", "0"], "--dt_factor 0: must be > 0"),
        (["deposition", "--dt_factor", "fine"], "--dt_factor fine: must be a number or auto"),
        (
            ["deposition", "--dt_factor", "0.05", "--fidelity", "physical"],
            "--fidelity physical runs dt_factor 0.02",
        ),
        (
            ["deposition", "--dt_factor", "auto", "--fidelity", "physical"],
            "--fidelity physical runs dt_factor 0.02, not --dt_factor auto",
        ),
    ],
)
def test_bad_arguments_stop_before_anything_runs(argv, message, capsys, tmp_path):
    out = tmp_path / "run"
    assert run_cli(*argv, "--out", str(out)) == 2
    err = capsys.readouterr().err
    assert message in err
    assert not out.exists()


def test_missing_lammps_is_reported_with_the_fix(capsys, tmp_path):
    assert run_cli("collision", "--lmp", str(tmp_path / "no-lmp"), "--out", str(tmp_path / "run")) == 2
    assert "run `bash scripts/setup.sh`" in capsys.readouterr().err


def test_output_that_is_not_utf8_still_ends_with_the_programs_error(capsys, tmp_path):
    # LIGGGHTS prints stray bytes after some errors; the run must report the program's ERROR line, not a
    # decoding traceback
    fake = tmp_path / "fake-lmp"
    fake.write_bytes(
        b"#!/bin/sh\nprintf 'step 1\\n\\264\\377 garbage\\nERROR: Invalid Boolean syntax in if command\\n'\n"
    )
    fake.chmod(0o755)
    plugin = tmp_path / "plugin.so"
    plugin.write_text("")
    out = tmp_path / "run"
    assert run_cli("collision", "--lmp", str(fake), "--plugin", str(plugin), "--out", str(out)) == 1
    screen = (out / "screen.txt").read_text()
    assert "\ufffd" in screen and "ERROR: Invalid Boolean syntax" in screen
    captured = capsys.readouterr()
    assert "Invalid Boolean syntax" in captured.out + captured.err


def test_every_warning_the_program_prints_is_echoed_once(capsys, tmp_path):
    # before: only "WARNING: adpack" lines were echoed; the pair style's time-step warning stayed in screen.txt
    fake = tmp_path / "fake-lmp"
    fake.write_text(
        "#!/bin/sh\n"
        "echo 'WARNING: jkr/marshall: timestep 1e-06 s exceeds the advised min(t_c/50, T0/50, T_R/5)'\n"
        "echo 'WARNING: Particle deposition was unsuccessful (src/fix_deposit.cpp:650)'\n"
        "echo 'WARNING: Particle deposition was unsuccessful (src/fix_deposit.cpp:650)'\n"
        "echo 'WARNING: adpack deposition: dU = 27.6 % exceeds the 4 %'\n"
    )
    fake.chmod(0o755)
    plugin = tmp_path / "plugin.so"
    plugin.write_text("")
    assert run_cli("collision", "--lmp", str(fake), "--plugin", str(plugin), "--out", str(tmp_path / "run")) == 0
    out = capsys.readouterr().out.splitlines()
    assert [line for line in out if line.startswith("WARNING")] == [
        "WARNING: jkr/marshall: timestep 1e-06 s exceeds the advised min(t_c/50, T0/50, T_R/5)",
        "WARNING: Particle deposition was unsuccessful (src/fix_deposit.cpp:650) (printed 2 times)",
        "WARNING: adpack deposition: dU = 27.6 % exceeds the 4 %",
    ]


def test_an_existing_non_empty_run_folder_is_never_reused(capsys, tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "log.lammps").write_text("an earlier run\n")
    assert run_cli("collision", "--out", str(out), "--dry-run") == 2
    assert "exists and is not empty" in capsys.readouterr().err
    assert (out / "log.lammps").read_text() == "an earlier run\n"


def test_command_passes_each_parameter_as_a_deck_variable(capsys, tmp_path):
    assert run_cli("collision", "--V", "1.5", "--omega1z=-1e5", "--out", str(tmp_path / "r"), "--dry-run") == 0
    command = shlex.split(capsys.readouterr().out.splitlines()[0])
    pairs = {command[i + 1]: command[i + 2] for i, word in enumerate(command[:-2]) if word == "-var"}
    assert pairs["V"] == "1.5" and pairs["omega1z"] == "-1e5"
    assert Path(pairs["inputs"]) == engine.inputs_dir()
    assert Path(command[command.index("-in") + 1]) == engine.inputs_dir() / "collision.lmp"


# --- progress from the thermo stream -------------------------------------------------------------------------


def _thermo(step: int, time: float, atoms: int) -> str:
    return f"  {step}  {time:.8g}  {atoms}  {atoms}  0.5  1e-5  0\n"


class FakeClock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def test_progress_counts_particle_steps_and_predicts_the_remaining_work():
    clock = FakeClock()
    progress = RunProgress(clock=clock)
    progress.feed("adpack plan: t_insert_end = 1.0 t_fall = 0.0 t_settle = 0.0 N = 101 step_limit = 10\n")
    progress.feed("   Step  Time  Atoms  f_inject  c_vmax  c_zmax  CPULeft\n")
    dt = 1e-3
    cost_per_step, cost_per_particle_step = 2e-6, 1e-7
    previous = None
    # particles arrive as n = 1 + 100 t; a row every 100 steps; the wall clock advances by exactly
    # cost_per_step * steps + cost_per_particle_step * particle-steps
    for k in range(6):
        step = 100 * k
        atoms = 1 + round(100 * step * dt)
        if previous is not None:
            clock.now += cost_per_step * 100 + cost_per_particle_step * 0.5 * (atoms + previous) * 100
        progress.feed(_thermo(step, step * dt, atoms))
        previous = atoms
    assert (progress.step, progress.atoms, progress.inserted) == (500, 51, 51)
    exact = sum(0.5 * ((1 + 10 * k) + (1 + 10 * (k + 1))) * 100 for k in range(5))
    assert progress.particle_steps == pytest.approx(exact)
    assert progress.dt == pytest.approx(dt)
    per_step, per_particle = progress.cost_model()
    assert per_step == pytest.approx(cost_per_step, rel=1e-6)
    assert per_particle == pytest.approx(cost_per_particle_step, rel=1e-6)
    # remaining to t = 1: 500 steps and the integral of (1 + 100 t) dt from 0.5 to 1, over dt
    remaining_particle_steps = ((1.0 + 50.0) - (0.5 + 12.5)) / dt
    expected = cost_per_step * 500 + cost_per_particle_step * remaining_particle_steps
    assert progress.eta() == pytest.approx(expected, rel=1e-6)
    assert "51/101 inserted" in progress.summary("deposition")


def test_progress_collects_lammps_errors():
    progress = RunProgress()
    progress.feed("ERROR: Unrecognized pair style 'jkr/marshall' (src/force.cpp:279)\n")
    progress.feed("ERROR on proc 1: Lost atoms: original 10 current 9\n")
    assert progress.errors == [
        "ERROR: Unrecognized pair style 'jkr/marshall' (src/force.cpp:279)",
        "ERROR on proc 1: Lost atoms: original 10 current 9",
    ]


def test_fidelity_physical_runs_the_unscaled_material(capsys, tmp_path):
    out = tmp_path / "run"
    tools = ("--lmp", "/bin/true", "--plugin", "/bin/true")
    assert run_cli("deposition", "--fidelity", "physical", "--dry-run", "--out", str(out), *tools) == 0
    command = shlex.split(capsys.readouterr().out.splitlines()[0])
    assert command[command.index("stiffness_scale") + 1] == "1"
    assert command[command.index("dt_factor") + 1] == "0.02"  # and the time step of physics.md 12.5
    # an explicit value equal to the physical one is not a conflict
    assert run_cli("deposition", "--fidelity", "physical", "--dt_factor", "0.020", "--dry-run", "--out", str(out),
                   *tools) == 0  # fmt: skip
    capsys.readouterr()
    assert run_cli("deposition", "--dry-run", "--out", str(out), *tools) == 0
    shown = capsys.readouterr().out
    assert "stiffness_scale" not in shown and "dt_factor" not in shown  # fast: the deck's own defaults (auto)
    assert engine.deck_variables("deposition")["stiffness_scale"] == scenes.AUTO_VALUE
    assert engine.deck_variables("deposition")["dt_factor"] == scenes.AUTO_VALUE
    # --g auto and --stiffness_scale auto reach the deck as its spelling of auto
    assert (
        run_cli("deposition", "--g", "auto", "--stiffness_scale", "auto", "--dry-run", "--out", str(out), *tools) == 0
    )
    command = shlex.split(capsys.readouterr().out.splitlines()[0])
    assert command[command.index("g") + 1] == command[command.index("stiffness_scale") + 1] == "-1"


@pytest.mark.parametrize("scene", ["deposition", "collision", "pulloff"])
def test_list_params_puts_every_default_in_one_column(scene, capsys):
    assert run_cli(scene, "--list-params") == 0
    lines = [line for line in capsys.readouterr().out.splitlines() if line.startswith("--")]
    assert len(lines) == len(engine.deck_variables(scene))
    # the default of each parameter starts at the same column, also after the longest name
    starts = {len(line) - len(line[len(line.split()[0]) :].lstrip()) for line in lines}
    assert len(starts) == 1, lines
