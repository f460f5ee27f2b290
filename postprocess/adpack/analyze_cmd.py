"""``adpack analyze``: placeholder until the analysis issue lands."""

from __future__ import annotations

import argparse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("run_dirs", nargs="*")


def main(args: argparse.Namespace) -> int:
    raise SystemExit("adpack analyze: not implemented yet")
