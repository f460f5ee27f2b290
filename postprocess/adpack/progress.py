"""Follow a LAMMPS or LIGGGHTS run from its screen output: thermo rows, the deck's plan line, errors; show progress.

The decks print ``adpack plan: t_insert_end = ... t_fall = ... t_settle = ... N = ...`` once (deposition)
and thermo rows with the columns ``Step Time Atoms ...``. From them this module estimates the remaining
wall time with a two-term cost model, wall = c_step * steps + c_particle * particle-steps (a per-step
overhead plus the per-particle work), fitted by least squares to the thermo intervals seen so far. The
remaining steps and particle-steps follow from the plan: n(t) = 1 + (N - 1) t / t_insert_end until all
are in, then N, up to t_insert_end + t_fall + 2 t_settle (the earliest a settle test can pass).
"""

from __future__ import annotations

import re
import sys
import time as wallclock
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TextIO

_PLAN = re.compile(r"^adpack plan:(.*)$")
_PLAN_ITEM = re.compile(r"(\w+)\s*=\s*(\S+)")
_ERROR = re.compile(r"^(ERROR|ERROR on proc \d+):")


def _floats(tokens: list[str]) -> list[float] | None:
    try:
        return [float(t) for t in tokens]
    except ValueError:
        return None


@dataclass
class RunProgress:
    """State of a running scene, updated line by line with :meth:`feed`."""

    plan: dict[str, float] = field(default_factory=dict)
    columns: list[str] = field(default_factory=list)
    step: int | None = None
    sim_time: float | None = None
    atoms: int | None = None
    inserted: int | None = None
    errors: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    particle_steps: float = 0.0  # sum over thermo intervals of atoms x steps (trapezoid)
    clock: Callable[[], float] = wallclock.monotonic  # wall clock (replaceable in tests)
    started: float | None = None
    dt: float | None = None  # time step, from consecutive thermo rows
    # normal equations of the cost fit: sums of s*s, s*p, p*p, s*w, p*w over intervals
    # (s steps, p particle-steps, w wall)
    _fit: list[float] = field(default_factory=lambda: [0.0] * 5)
    _last_wall: float | None = None

    def __post_init__(self) -> None:
        if self.started is None:
            self.started = self.clock()

    def feed(self, line: str) -> bool:
        """Digest one line of LAMMPS output; return True if it was a thermo row."""
        text = line.strip()
        if not text:
            return False
        if _ERROR.match(text):
            self.errors.append(text)
            return False
        if text.startswith("WARNING"):
            self.warnings.append(text)
            return False
        plan = _PLAN.match(text)
        if plan:
            for key, value in _PLAN_ITEM.findall(plan.group(1)):
                try:
                    self.plan[key] = float(value)
                except ValueError:
                    pass
            return False
        tokens = text.split()
        if tokens[0] == "Step":
            self.columns = tokens
            return False
        if not self.columns or len(tokens) != len(self.columns):
            return False
        values = _floats(tokens)
        if values is None:
            return False
        row = dict(zip(self.columns, values))
        step = int(row["Step"])
        atoms = int(row["Atoms"]) if "Atoms" in row else None
        now = self.clock()
        if self.step is not None and step > self.step and atoms is not None and self.atoms is not None:
            steps = float(step - self.step)
            work = 0.5 * (atoms + self.atoms) * steps
            self.particle_steps += work
            if self._last_wall is not None:
                self._add_interval(steps, work, now - self._last_wall)
            if "Time" in row and self.sim_time is not None and row["Time"] > self.sim_time:
                self.dt = (row["Time"] - self.sim_time) / steps
        self._last_wall = now
        self.step = step
        self.sim_time = row.get("Time", self.sim_time)
        self.atoms = atoms
        if "f_inject" in row:
            self.inserted = int(row["f_inject"])
        return True

    def _add_interval(self, steps: float, work: float, wall: float) -> None:
        fit = self._fit
        fit[0] += steps * steps
        fit[1] += steps * work
        fit[2] += work * work
        fit[3] += steps * wall
        fit[4] += work * wall

    def cost_model(self) -> tuple[float, float] | None:
        """(wall seconds per step, wall seconds per particle-step), least squares, both >= 0."""
        ss, sp, pp, sw, pw = self._fit
        if ss <= 0:
            return None
        det = ss * pp - sp * sp
        if det > 1e-12 * ss * pp:
            per_step = (sw * pp - pw * sp) / det
            per_particle = (pw * ss - sw * sp) / det
            if per_step >= 0 and per_particle >= 0:
                return per_step, per_particle
        # degenerate or negative: one term only, whichever fits better
        only_particle = pw / pp if pp > 0 else 0.0
        only_step = sw / ss
        return (0.0, only_particle) if pp > 0 and only_particle * pw >= only_step * sw else (only_step, 0.0)

    def elapsed(self) -> float:
        """Wall seconds since the run started."""
        return self.clock() - self.started

    def eta(self) -> float | None:
        """Estimated wall seconds left, or None if the plan or the progress is not known yet."""
        needed = ("t_insert_end", "t_fall", "t_settle", "N")
        if self.sim_time is None or not all(k in self.plan for k in needed) or self.sim_time <= 0:
            return None
        n_total = self.plan["N"]
        t_insert_end = self.plan["t_insert_end"]
        t_end = t_insert_end + self.plan["t_fall"] + 2.0 * self.plan["t_settle"]

        def work(t: float) -> float:  # integral of n(t') dt' from 0 to t
            if t_insert_end <= 0 or n_total <= 1:
                return n_total * t
            ramp_end = min(t, t_insert_end)
            slope = (n_total - 1) / t_insert_end
            done = ramp_end + 0.5 * slope * ramp_end**2
            return done + n_total * max(0.0, t - t_insert_end)

        model = self.cost_model()
        if model is None or self.dt is None or self.dt <= 0:
            return None
        t_stop = max(t_end, self.sim_time)
        remaining_steps = (t_stop - self.sim_time) / self.dt
        remaining_work = (work(t_stop) - work(self.sim_time)) / self.dt
        return model[0] * remaining_steps + model[1] * remaining_work

    def summary(self, scene: str) -> str:
        """One line: inserted particles, simulated time, step, elapsed and remaining wall time."""
        parts = [f"adpack run {scene}:"]
        if self.inserted is not None and "N" in self.plan:
            parts.append(f"{self.inserted}/{int(self.plan['N'])} inserted")
        elif self.atoms is not None:
            parts.append(f"{self.atoms} particles")
        if self.sim_time is not None:
            parts.append(f"t = {self.sim_time:.4g} s")
        if self.step is not None:
            parts.append(f"step {self.step}")
        parts.append(f"elapsed {_clock(self.elapsed())}")
        eta = self.eta()
        if eta is not None:
            parts.append(f"ETA {_clock(eta)}")
        return " | ".join(parts)


_LIGGGHTS_COUNT = re.compile(r"^adpack deposition \(LIGGGHTS\): N = (\d+)")
_LIGGGHTS_STEP = re.compile(r"^adpack deposition \(LIGGGHTS\): dt = (\S+) s")


class LiggghtsProgress(RunProgress):
    """:class:`RunProgress` for the LIGGGHTS decks (inputs/liggghts/): their thermo rows have no ``Time``
    column and the deposition deck prints no plan line, but it prints N and dt first ("adpack deposition
    (LIGGGHTS): N = ...", "... dt = ... s"); from them the simulated time is step x dt and the particles in
    the box are the ones inserted. No ETA (no plan)."""

    def feed(self, line: str) -> bool:
        text = line.strip()
        count = _LIGGGHTS_COUNT.match(text)
        if count:
            self.plan["N"] = float(count.group(1))
            return False
        step = _LIGGGHTS_STEP.match(text)
        if step:
            try:
                self.dt = float(step.group(1))
            except ValueError:
                pass
            return False
        if not super().feed(line):
            return False
        if self.dt is not None and self.step is not None:
            self.sim_time = self.step * self.dt
        if "N" in self.plan and self.atoms is not None:
            self.inserted = self.atoms
        return True


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class ProgressDisplay:
    """Shows :class:`RunProgress` on a stream: one rewritten line on a terminal, periodic lines otherwise."""

    def __init__(self, scene: str, stream: TextIO | None = None, period: float | None = None):
        self.scene = scene
        self.stream = stream if stream is not None else sys.stderr
        self.tty = self.stream.isatty()
        self.period = period if period is not None else (0.5 if self.tty else 30.0)
        self._last = 0.0
        self._width = 0

    def update(self, progress: RunProgress, force: bool = False) -> None:
        now = wallclock.monotonic()
        if not force and now - self._last < self.period:
            return
        self._last = now
        line = progress.summary(self.scene)
        if self.tty:
            pad = max(0, self._width - len(line))
            self.stream.write("\r" + line + " " * pad)
            self._width = len(line)
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def close(self, progress: RunProgress, final_line: bool = True) -> None:
        """End the display: the last state once more (unless ``final_line`` is False), and a newline on a terminal."""
        if final_line:
            self.update(progress, force=True)
        if self.tty and (final_line or self._width):
            self.stream.write("\n")
            self.stream.flush()
