"""Rigid motions: ``transform`` (compose, invert, apply, convert)."""

from __future__ import annotations

from ..rigid import RigidTransform
from . import _parse
from ._format import _Out
from ._options import _common
from ._parse import ParseError

# Each kind: how many numbers, how to read them, how to write a motion as them.
_KINDS = {
    "matrix": (16, lambda v: RigidTransform.from_matrix([v[0:4], v[4:8], v[8:12], v[12:16]]), None),
    "exp": (6, RigidTransform.from_exp_coords, lambda t: t.as_exp_coords()),
    "dualquat": (8, lambda v: RigidTransform.from_dual_quat(v, scalar_first=True), lambda t: t.as_dual_quat(scalar_first=True)),
    "pose7": (7, RigidTransform.from_pose7, lambda t: t.as_pose7()),
}
_HELP_KINDS = (
    "matrix: 16 numbers row by row; exp: rx,ry,rz,vx,vy,vz (rotation first); "
    "dualquat: real w,x,y,z then dual w,x,y,z; pose7: x,y,z,qx,qy,qz,qw (ROS Pose)"
)


def _read(kind: str, text: str) -> RigidTransform:
    n, make, _ = _KINDS[kind]
    return make(_parse.parse_reals(text, n, f"a {kind}"))


def cmd_transform(args):
    if not args.values:
        raise ParseError(f"expected one or more motions as --from {args.src} values ({_HELP_KINDS})")
    t = _read(args.src, args.values[0])
    for v in args.values[1:]:  # a chain A B C is A*B*C: C acts first
        t = t * _read(args.src, v)
    if args.invert:
        t = t.inv()
    out = _Out(args)
    if args.apply:
        for p in args.apply:
            out.vector("point", t.apply(_parse.parse_vector(p, 3, "a 3D point x,y,z")))
        out.emit(force_list=len(args.apply) > 1)
        return
    if args.dst == "matrix":
        out.matrix("matrix", t.as_matrix())
    else:
        out.vector(args.dst, _KINDS[args.dst][2](t))
    out.emit()


def transform_arguments(p) -> None:
    p.add_argument("values", nargs="*", metavar="T", help="motions, composed left to right (the last acts first)")
    p.add_argument("--from", dest="src", choices=tuple(_KINDS), default="pose7", help="how the motions are given " + f"({_HELP_KINDS})")
    p.add_argument("--to", dest="dst", choices=tuple(_KINDS), default="matrix", help="how to print the result (default matrix)")
    p.add_argument("--invert", action="store_true", help="print the inverse motion")
    p.add_argument("--apply", nargs="+", metavar="P", help="move the points x,y,z instead of printing the motion")
    _common(p, degrees=False, order=False)
