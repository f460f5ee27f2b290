"""A lock file that says which processes are writing a folder: ``adpack run`` holds one in its run folder and
``adpack study`` in its study folder, so that a second command never touches a folder whose run is alive.

The lock (``run.lock`` or ``study.lock``) is a small JSON file: the holder's PID, the PIDs it started (the
LAMMPS or ``mpirun`` process, updated once it runs), the host and each process's start time (from
``/proc/<pid>/stat``, so that a PID the system has since given to another process does not count). The folder
is *alive* while any of those processes is; a lock whose processes are all gone is *stale* and is taken over
with a message. On a host without ``/proc`` a PID that exists counts as alive.
"""

from __future__ import annotations

import json
import os
import socket
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

RUN_LOCK = "run.lock"
STUDY_LOCK = "study.lock"


class FolderLocked(Exception):
    """The folder is held by a live process; the message names it and the PID."""

    def __init__(self, folder: Path, holder: LockInfo):
        self.folder = folder
        self.holder = holder
        pids = ", ".join(str(pid) for pid in holder.live_pids())
        super().__init__(f"{folder} is in use by a live run (PID {pids}, {folder / holder.name}): left alone")


def process_start_time(pid: int) -> int | None:
    """The start time of process ``pid`` in clock ticks since boot (``/proc/<pid>/stat`` field 22), or None."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    # the command name (field 2) is in parentheses and may hold spaces: count the fields after its ')'
    fields = text[text.rindex(")") + 2 :].split()
    return int(fields[19])


def process_alive(pid: int, start_time: int | None = None) -> bool:
    """Whether process ``pid`` exists (and, if ``start_time`` is known, is the one that started then)."""
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # another user's process: it exists
    if start_time is not None:
        now = process_start_time(pid)
        if now is not None and now != start_time:
            return False
    if Path("/proc").is_dir():
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except (OSError, IndexError):
            return True
        if state == "Z":  # a zombie has exited, it only waits to be reaped
            return False
    return True


@dataclass
class LockInfo:
    """The content of a lock file: the processes that hold the folder."""

    name: str
    host: str
    processes: list[dict] = field(default_factory=list)  # {"pid": int, "start_time": int | None, "role": str}

    def live_pids(self) -> list[int]:
        """The recorded processes that still run (on another host: all of them, nothing can be checked)."""
        if self.host != socket.gethostname():
            return [p["pid"] for p in self.processes]
        return [p["pid"] for p in self.processes if process_alive(int(p["pid"]), p.get("start_time"))]

    def as_json(self) -> str:
        return json.dumps({"host": self.host, "processes": self.processes}, indent=2) + "\n"


def read_lock(folder: Path, name: str = RUN_LOCK) -> LockInfo | None:
    """The lock of ``folder``, or None if it has none (an unreadable lock counts as one of no live process)."""
    path = Path(folder) / name
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        return None
    except (OSError, ValueError):
        return LockInfo(name, socket.gethostname(), [])
    processes = [p for p in data.get("processes", []) if isinstance(p, dict) and isinstance(p.get("pid"), int)]
    return LockInfo(name, str(data.get("host", socket.gethostname())), processes)


def _entry(pid: int, role: str) -> dict:
    return {"pid": pid, "start_time": process_start_time(pid), "role": role}


class FolderLock:
    """The lock this process holds on a folder (:meth:`acquire`); :meth:`add` records a child, :meth:`release`
    removes the file."""

    def __init__(self, folder: Path, name: str, info: LockInfo):
        self.folder = Path(folder)
        self.name = name
        self.info = info

    @property
    def path(self) -> Path:
        return self.folder / self.name

    @classmethod
    def acquire(cls, folder: Path, name: str = RUN_LOCK, stream: TextIO | None = None) -> FolderLock:
        """Lock ``folder`` for this process.

        Raises
        ------
        FolderLocked
            If a live process holds it. A stale lock is taken over, with a line on ``stream``.
        """
        existing = read_lock(folder, name)
        if existing is not None:
            if existing.live_pids():
                raise FolderLocked(Path(folder), existing)
            if stream is not None:
                pids = ", ".join(str(p["pid"]) for p in existing.processes) or "unknown"
                print(
                    f"{Path(folder) / name}: stale lock (PID {pids} no longer running): taking the folder over",
                    file=stream,
                    flush=True,
                )
        lock = cls(folder, name, LockInfo(name, socket.gethostname(), [_entry(os.getpid(), "adpack")]))
        lock._write()
        return lock

    def add(self, pids: Iterable[int], role: str) -> None:
        """Record the processes ``pids`` (e.g. the LAMMPS run) as holders too."""
        self.info.processes.extend(_entry(pid, role) for pid in pids)
        self._write()

    def _write(self) -> None:
        temporary = self.path.with_name(f".{self.name}.{os.getpid()}")
        temporary.write_text(self.info.as_json())
        os.replace(temporary, self.path)

    def release(self) -> None:
        """Remove the lock file (if it is still this process's)."""
        current = read_lock(self.folder, self.name)
        if current is not None and any(p["pid"] == os.getpid() for p in current.processes):
            self.path.unlink(missing_ok=True)
