"""SIGINT and SIGTERM for ``adpack run`` and ``adpack study``: stop the processes they started, then themselves.

Without this, SIGTERM ended the Python process at once and left its LAMMPS (or its ``adpack run`` children and
their LAMMPS) running, and Ctrl-C ended ``adpack run`` with a KeyboardInterrupt traceback and no run.json.
While a :class:`SignalForwarder` is active, the first SIGINT or SIGTERM is recorded and forwarded as SIGTERM to
every child registered with :meth:`~SignalForwarder.add` (``mpirun`` passes it on to its ranks); a child that has
not ended :data:`GRACE_SECONDS` later, or at a second signal, is killed with its descendants. The command then
sees :attr:`~SignalForwarder.received`, writes its record and exits with 128 + the signal number, printing
one line.
"""

from __future__ import annotations

import os
import signal
import subprocess
import threading
from pathlib import Path
from types import FrameType

#: seconds a child has to end after the forwarded SIGTERM before it is killed
GRACE_SECONDS = 10.0

HANDLED = (signal.SIGINT, signal.SIGTERM)


class Interrupted(Exception):
    """The command was stopped by a signal; ``signum`` is the signal, ``message`` the one line to print."""

    def __init__(self, signum: int, message: str = ""):
        self.signum = signum
        super().__init__(message or f"interrupted by {signal_name(signum)}")

    @property
    def exit_code(self) -> int:
        """128 + the signal number, as a shell reports a process ended by that signal."""
        return 128 + self.signum


def signal_name(signum: int) -> str:
    """``SIGTERM`` for 15."""
    try:
        return signal.Signals(signum).name
    except ValueError:
        return f"signal {signum}"


def descendants(pid: int) -> list[int]:
    """Every process below ``pid`` in the process tree (Linux ``/proc``; empty elsewhere)."""
    parents: dict[int, list[int]] = {}
    for entry in Path("/proc").glob("[0-9]*"):
        try:
            text = (entry / "stat").read_text()
        except OSError:
            continue
        fields = text[text.rindex(")") + 2 :].split()
        parents.setdefault(int(fields[1]), []).append(int(entry.name))
    found, queue = [], [pid]
    while queue:
        for child in parents.get(queue.pop(), []):
            found.append(child)
            queue.append(child)
    return found


def kill_tree(process: subprocess.Popen) -> None:
    """SIGKILL ``process`` and every process below it."""
    for pid in [*descendants(process.pid), process.pid]:
        try:
            os.kill(pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass


class SignalForwarder:
    """Records SIGINT/SIGTERM while active (a context manager) and stops the registered child processes.

    Outside the main thread (where Python cannot install handlers) it installs none and only keeps the list.
    """

    def __init__(self, grace: float = GRACE_SECONDS):
        self.grace = grace
        self.received: int | None = None
        self._children: list[subprocess.Popen] = []
        self._lock = threading.Lock()
        self._previous: dict[int, object] = {}
        self._timer: threading.Timer | None = None

    def __enter__(self) -> SignalForwarder:
        if threading.current_thread() is threading.main_thread():
            for signum in HANDLED:
                self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc_info) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)  # type: ignore[arg-type]
        self._previous.clear()
        if self._timer is not None:
            self._timer.cancel()

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        first = self.received is None
        if first:
            self.received = signum
            self._timer = threading.Timer(self.grace, self._kill_all)
            self._timer.daemon = True
            self._timer.start()
            self._terminate_all()
        else:
            self._kill_all()

    def _terminate_all(self) -> None:
        with self._lock:
            children = list(self._children)
        for child in children:
            if child.poll() is None:
                try:
                    child.send_signal(signal.SIGTERM)
                except ProcessLookupError:
                    pass

    def _kill_all(self) -> None:
        with self._lock:
            children = list(self._children)
        for child in children:
            if child.poll() is None:
                kill_tree(child)

    def add(self, child: subprocess.Popen) -> None:
        """Register a started child; if a signal came already, it is stopped at once."""
        with self._lock:
            self._children.append(child)
        if self.received is not None:
            self._terminate_all()

    def discard(self, child: subprocess.Popen) -> None:
        """Forget a child that has ended."""
        with self._lock:
            if child in self._children:
                self._children.remove(child)
