"""The argument parser's plumbing shared by every subcommand: one-line usage errors,
data that starts with a minus sign, and the common options."""

from __future__ import annotations

import argparse
import re


class _UsageError(Exception):
    """A command-line mistake; printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", argparse.RawDescriptionHelpFormatter)
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)
        # Values such as -2,-1,2 or -2i+7j+2k are data, not options (argparse only
        # knows plain negative numbers like -2 or -.5).
        self._negative_number_matcher = re.compile(r"^-(?:\d|\.\d|[ijk](?:$|[\s+\-,*\d]))")

    def error(self, message):  # one line, status 2, no usage block
        raise _UsageError(f"{self.prog}: error: {message} (see {self.prog} --help)")


def _common(p: argparse.ArgumentParser, degrees: bool = True, order: bool = True) -> None:
    g = p.add_argument_group("common options")
    if order:
        g.add_argument(
            "--order",
            choices=("wxyz", "xyzw"),
            default="wxyz",
            help="component order of comma-separated quaternions, in and out (default wxyz, as the notes; "
            "xyzw is scipy's and ROS's). The algebraic form 1 + 2i + 3j + 4k needs no order.",
        )
    if degrees:
        g.add_argument("--degrees", action="store_true", help="angles in and out are in degrees (default radians)")
    g.add_argument("--format", choices=("text", "json"), default="text", help="text for people, json for scripts")
    g.add_argument(
        "--precision",
        type=_precision,
        default=None,
        metavar="N",
        help="N digits after the decimal point (default: rounded to 10 places, trailing zeros dropped)",
    )


def _precision(s: str) -> int:
    try:
        n = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of digits 0..17, got {s!r}") from None
    if not 0 <= n <= 17:
        raise argparse.ArgumentTypeError(f"expected a whole number of digits 0..17, got {n}")
    return n
