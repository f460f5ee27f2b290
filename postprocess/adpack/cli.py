"""The ``adpack`` command line: a thin layer over the library.

Each sub-command lives in its own module, which provides ``add_arguments(parser)``
and ``main(args) -> int``.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from types import ModuleType

from . import analyze_cmd, runner
from .study import command as study_command

#: sub-command name -> (module implementing it, one-line help)
SUBCOMMANDS: dict[str, tuple[ModuleType, str]] = {
    "run": (runner, "run a scene (deposition, collision, pulloff) in LAMMPS"),
    "analyze": (analyze_cmd, "analyse a run folder or dumps: numbers and figures"),
    "study": (study_command, "sweep the deposition scene over cases x seeds: resumable, table and figure"),
}


def build_parser() -> argparse.ArgumentParser:
    """Return the top-level parser with one sub-parser per sub-command."""
    parser = argparse.ArgumentParser(prog="adpack", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (module, help_text) in SUBCOMMANDS.items():
        module.add_arguments(sub.add_parser(name, help=help_text, description=help_text))
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``adpack`` command; returns the process exit code."""
    args, extra = build_parser().parse_known_args(argv)
    module = SUBCOMMANDS[args.command][0]
    if extra and not getattr(module, "ACCEPTS_EXTRA", False):
        print(f"adpack {args.command}: unknown arguments: {' '.join(extra)}", file=sys.stderr)
        return 2
    args.extra = extra
    return int(module.main(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
