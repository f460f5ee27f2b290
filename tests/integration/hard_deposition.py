"""The seed's deposition (inputs/deposition.lmp: N spheres injected one after another at height H = 4L with
speed U0 over a periodic L x L plane, L = 20 r_p, adhesive wall at z = 0, gravity) on a fixed schedule,
written so that it can be killed and continued from a restart file.

Same scene, model and numerics as the deck: the input includes inputs/model.lmp (material, effects, time step
rule, skin) and uses the deck's injection rule (one particle every insert_clearance * 2 r_p / U0 through
fix deposit with a one-atom molecule). The difference: instead of the deck's adaptive settling loop it runs a
fixed number of steps, t_insert_end + t_fall + hold (hold = `hold_periods` JKR periods T0), so a run killed
mid-way and continued with `run ... upto` from its last restart ends at the same step as an uninterrupted one.

    start_script(...)   fresh run, `restart` every restart_every steps, final dumps
    resume_script(...)  read_restart of a restart file, the same fixes (same IDs: fix deposit and the wall
                        fix recover their state from the restart), run to the same final step
    run_killed(...)     starts a run, kills it (SIGKILL) once `kill_after` restart files exist, resumes
    packing_statistics  phi (slab 0.3h-0.8h) and mean geometric Z (slab) with the adpack package
"""

from __future__ import annotations

import math
import os
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from conftest import REPO

INPUTS = REPO / "inputs"


@dataclass
class Deposition:
    N: int = 1000
    seed: int = 58213
    rp: float = 1e-6
    rho: float = 2500.0
    U0: float = 0.5
    g: float = 9.81
    L_rp: float = 20.0
    H_L: float = 4.0
    insert_clearance: float = 1.0
    hold_periods: float = 300.0  # JKR periods after the last particle has landed
    restart_every: int = 0  # steps; 0: no restart files


def _scene_lines(d: Deposition) -> list[str]:
    """Variables of the scene and of model.lmp's interface (the deck's definitions)."""
    return [
        f"variable inputs string {INPUTS}",
        f"variable N equal {d.N}",
        f"variable rp equal {d.rp!r}",
        f"variable rho index {d.rho!r}",
        f"variable U0 equal {d.U0!r}",
        f"variable g equal {d.g!r}",
        f"variable L equal {d.L_rp!r}*{d.rp!r}",
        f"variable H equal {d.H_L!r}*v_L",
        "variable d equal 2*${rp}",
        "variable zhi equal v_H+v_d",
        "variable U equal sqrt(${U0}^2+2*${g}*v_H)",
        "variable m_p equal 4/3*PI*${rp}^3*${rho}",
        "variable R_eff equal 0.5*${rp}",
        "variable m_eff equal 0.5*v_m_p",
        "variable r_min equal ${rp}",
        "variable V_impact equal v_U",
    ]


def _schedule_lines(d: Deposition) -> list[str]:
    """Injection interval and the fixed end step (after include model.lmp: needs dt and T_jkr)."""
    return [
        f"variable M_insert equal round({d.insert_clearance!r}*v_d/(${{U0}}*dt))",
        "variable dt_insert equal v_M_insert*dt",
        "variable t_fall equal 2*(v_H-${rp})/(sqrt(${U0}^2+2*${g}*(v_H-${rp}))+${U0})",
        "variable t_insert_end equal (${N}-1)*v_dt_insert",
        f"variable end_step equal round((v_t_insert_end+v_t_fall+{d.hold_periods!r}*v_T_jkr)/dt)",
    ]


def _fix_lines(d: Deposition) -> list[str]:
    return [
        "fix plane all wall/jkr/marshall zplane 0 NULL ${material_keywords} ${model_keywords}",
        "fix top all wall/reflect zhi EDGE",
        "fix gravity all gravity ${g} vector 0 0 -1",
        "fix integrate all nve/sphere",
        "molecule particle particle.mol",
        "region inlet block 0 ${L} 0 ${L} ${H} ${H} units box",
        f"fix inject all deposit ${{N}} 0 ${{M_insert}} {d.seed} region inlet mol particle "
        "near $(2.05*v_rp) attempt 100 vz -${U0} -${U0} id next units box",
        "compute_modify thermo_temp dynamic/dof yes",
        "thermo_style custom step time atoms f_inject ke cpuremain",
        "thermo_modify flush yes lost error norm no",
        "thermo 20000",
    ]


def _final_lines() -> list[str]:
    return [
        "run ${end_step} upto",
        "dump final all custom 1 final_atoms.dump id type x y z radius vx vy vz",
        "dump_modify final sort id format float %.17g",
        "run 0 post no",
        'print "adpack hard deposition: finished at step $(step), $(f_inject) injected"',
    ]


def particle_molecule(d: Deposition) -> str:
    """The one-atom template in LAMMPS's classic molecule text format (read by every supported LAMMPS)."""
    mass = 4.0 / 3.0 * math.pi * d.rp**3 * d.rho
    return (
        f"# adpack hard-case deposition particle\n\n1 atoms\n\nCoords\n\n1 0.0 0.0 0.0\n\nTypes\n\n1 1\n\n"
        f"Diameters\n\n1 {2 * d.rp!r}\n\nMasses\n\n1 {mass!r}\n"
    )


def start_script(d: Deposition) -> str:
    lines = [
        "units si",
        "atom_style sphere",
        "atom_modify map array",
        "dimension 3",
        "boundary p p f",
        "processors * * 1",
        *_scene_lines(d),
        "region box block 0 ${L} 0 ${L} 0 ${zhi}",
        "create_box 1 box",
        "include ${inputs}/model.lmp",
        *_schedule_lines(d),
        *_fix_lines(d),
    ]
    if d.restart_every:
        lines.append(f"restart {d.restart_every} restart.*")
    lines += _final_lines()
    return "\n".join(lines) + "\n"


def resume_script(d: Deposition, restart_file: str) -> str:
    lines = [
        "plugin load ${plugin}",  # the styles in the restart file live in the plugin
        f"read_restart {restart_file}",
        *_scene_lines(d),
        "include ${inputs}/model.lmp",
        *_schedule_lines(d),
        *_fix_lines(d),
    ]
    if d.restart_every:
        lines.append(f"restart {d.restart_every} restart.*")
    lines += _final_lines()
    return "\n".join(lines) + "\n"


def _command(lammps, np_: int) -> tuple[list[str], dict]:
    cmd = [str(lammps.lmp), "-in", "in.lmp", "-var", "plugin", str(lammps.plugin)]
    if np_ > 1:
        cmd = [shutil.which("mpirun") or "mpirun", "--oversubscribe", "-np", str(np_)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return cmd, env


def launch(lammps, script: str, workdir: Path, d: Deposition, np_: int = 1) -> subprocess.Popen:
    """Starts lmp on `script` in workdir (returns at once)."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "particle.mol").write_text(particle_molecule(d))
    (workdir / "in.lmp").write_text(script)
    cmd, env = _command(lammps, np_)
    out = open(workdir / "screen.txt", "w")
    return subprocess.Popen(cmd, cwd=workdir, env=env, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)


def restart_files(workdir: Path) -> list[Path]:
    """restart.<step> files, by step."""
    files = [p for p in workdir.glob("restart.*") if p.suffix[1:].isdigit()]
    return sorted(files, key=lambda p: int(p.suffix[1:]))


def run_killed(lammps, d: Deposition, workdir: Path, kill_after: int, timeout: float = 3600) -> dict:
    """Fresh run killed (SIGKILL to its process group) as soon as `kill_after` restart files exist, then
    continued from the newest restart file. Returns the steps involved."""
    proc = launch(lammps, start_script(d), workdir, d)
    start = time.time()
    while len(restart_files(workdir)) < kill_after:
        if proc.poll() is not None:
            raise RuntimeError(
                f"deposition ended (exit {proc.returncode}) before {kill_after} restart files: "
                f"{(workdir / 'screen.txt').read_text()[-2000:]}"
            )
        if time.time() - start > timeout:
            os.killpg(proc.pid, signal.SIGKILL)
            raise RuntimeError("timeout waiting for restart files")
        time.sleep(0.2)
    # the newest file may still be being written when we look: kill, then continue from the last complete one
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    files = restart_files(workdir)
    killed_after = int(files[-1].suffix[1:])
    resume_from = files[-2] if len(files) >= 2 else files[-1]
    # keep the interrupted run's log and screen
    for name in ("log.lammps", "screen.txt"):
        if (workdir / name).exists():
            (workdir / name).rename(workdir / f"killed.{name}")
    proc = launch(lammps, resume_script(d, resume_from.name), workdir, d)
    proc.wait(timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(
            f"resumed deposition failed (exit {proc.returncode}): {(workdir / 'screen.txt').read_text()[-3000:]}"
        )
    return {
        "restart_files_at_kill": len(files),
        "newest_restart_step": killed_after,
        "resumed_from_step": int(resume_from.suffix[1:]),
    }


def run_plain(lammps, d: Deposition, workdir: Path, timeout: float = 3600) -> subprocess.Popen:
    return launch(lammps, start_script(d), workdir, d)


def end_step(workdir: Path) -> int:
    text = (workdir / "screen.txt").read_text()
    line = [row for row in text.splitlines() if row.startswith("adpack hard deposition: finished at step")][-1]
    return int(line.split("step")[1].split(",")[0])


def packing_statistics(workdir: Path) -> dict:
    """phi in the slab 0.3h-0.8h and the mean geometric coordination number of the spheres whose centres lie
    in that slab (adpack.analysis; the seed's definitions, §3.1)."""
    from adpack.analysis.coordination import geometric_coordination, slab_selection
    from adpack.analysis.packing import analyse_packing
    from adpack.readers.atoms import iter_atom_frames

    frame = list(iter_atom_frames(workdir / "final_atoms.dump"))[-1]
    packing = analyse_packing(frame)
    z = geometric_coordination(frame)
    in_slab = slab_selection(frame, packing.slab_lower, packing.slab_upper)
    speeds = np.linalg.norm(frame.velocities, axis=1) if frame.velocities is not None else np.zeros(1)
    return {
        "n_atoms": int(frame.n_atoms),
        "h_rp": packing.h / frame.radii.mean(),
        "phi": packing.phi_slab,
        "Z_mean": float(z[in_slab].mean()),
        "Z_mean_all": float(z.mean()),
        "max_speed": float(speeds.max()),
        "finite": bool(np.isfinite(frame.positions).all()),
    }
