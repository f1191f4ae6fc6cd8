"""2D rotations: ``rotate2d``."""

from __future__ import annotations

import re

from ..so2 import Rotation2D
from . import _parse
from ._format import _Out
from ._options import _common
from ._parse import ParseError


def cmd_rotate2d(args):
    if (args.angle is None) == (args.complex is None):
        raise ParseError("expected exactly one of --angle A or --complex Z (such as --complex 0.8+0.6i)")
    if args.angle is not None:
        r = Rotation2D.from_angle(_parse.parse_reals(args.angle, 1, "one angle")[0], degrees=args.degrees)
    else:
        r = Rotation2D.from_complex(_parse.parse_complex(args.complex))
    items = _parse.read_items(args.points)
    out = _Out(args)
    for s in items:
        if re.search(r"[ij]", s):
            out.complex(complex(r.apply(_parse.parse_complex(s))))
        else:
            out.vector("point", r.apply(_parse.parse_reals(s, 2, "a 2D point x,y or a complex number such as 2-2i")))
    out.emit(force_list=len(items) > 1 or not args.points or "-" in args.points)


def rotate2d_arguments(p) -> None:
    p.add_argument("points", nargs="*", metavar="P", help="points x,y or complex a+bi; '-' or none: stdin")
    p.set_defaults(_values="points")
    p.add_argument("--angle", metavar="A", help="the angle (counter-clockwise)")
    p.add_argument("--complex", metavar="Z", help="a complex number; the rotation is z/|z|")
    _common(p, order=False)
