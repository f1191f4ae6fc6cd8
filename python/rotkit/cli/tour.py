"""``tour``: the notes' worked examples computed live (``rotkit._tour``)."""

from __future__ import annotations

from .._tour import run


def cmd_tour(args):
    return run(section=args.section, color=args.color)


def tour_arguments(p) -> None:
    p.add_argument("--section", type=int, metavar="N", help="only section N (2..12)")
    p.add_argument("--color", choices=("auto", "always", "never"), default="auto", help="colour the verdicts (auto: when stdout is a terminal)")
