"""``adpack run``: placeholder until the decks issue lands."""

from __future__ import annotations

import argparse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scene")


def main(args: argparse.Namespace) -> int:
    raise SystemExit("adpack run: not implemented yet")
