"""Writing results atomically: JSON and CSV via a temporary file and a rename.

A reader (or a crashed run) never sees a half-written ``analysis.json``: the
text goes to a temporary file in the same folder, which is renamed over the
target only when complete.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np


def to_json_ready(value: Any) -> Any:
    """Convert numpy values, tuples and non-finite floats (to None) for strict JSON."""
    if isinstance(value, dict):
        return {str(k): to_json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_json_ready(v) for v in value]
    if isinstance(value, np.ndarray):
        return to_json_ready(value.tolist())
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.floating, float)):
        number = float(value)
        return number if math.isfinite(number) else None
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, Path):
        return str(value)
    return value


def default_file_mode() -> int:
    """Permissions of a newly created file under the current umask (mkstemp itself uses 0600)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def write_text_atomic(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` to ``path`` through a temporary file in the same folder and a rename."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
        os.chmod(temporary, default_file_mode())
        os.replace(temporary, target)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise
    return target


def write_json_atomic(path: str | os.PathLike, data: dict) -> Path:
    """Write ``data`` as strict JSON (NaN and inf become null) atomically."""
    return write_text_atomic(path, json.dumps(to_json_ready(data), indent=2, allow_nan=False) + "\n")


def write_csv_atomic(path: str | os.PathLike, header: Sequence[str], rows: Sequence[Sequence[Any]]) -> Path:
    """Write a small CSV table atomically (None and NaN as empty fields)."""

    def field(value: Any) -> str:
        value = to_json_ready(value)
        return "" if value is None else str(value)

    lines = [",".join(header)] + [",".join(field(v) for v in row) for row in rows]
    return write_text_atomic(path, "\n".join(lines) + "\n")
