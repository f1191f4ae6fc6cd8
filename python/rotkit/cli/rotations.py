"""3D rotations: ``convert``, ``rotate``, ``slerp``, ``compose``."""

from __future__ import annotations

import re

import numpy as np

from ..quaternion import Quaternion
from ..rotation import Rotation
from . import _parse
from ._format import _fmt_quat, _fmt_real, _fmt_vec, _json_num, _Out, _quat_out
from ._options import _common
from ._parse import ParseError
from ._rotations import _KINDS, _check_kind, _emit_rotation, _rotation_from


def cmd_convert(args):
    src = _check_kind(args.src)
    dst = _check_kind(args.dst)
    vals = args.values
    # `68 122 248` is one value of three numbers; `1,0,0 0,1,0` are two values.
    if vals and "-" not in vals and all(re.fullmatch(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", v) for v in vals):
        vals = [",".join(vals)]
    items = _parse.read_items(vals)
    out = _Out(args)
    for text in items:
        _emit_rotation(out, _rotation_from(src, text, args), dst, args)
    out.emit(force_list=len(items) > 1 or not args.values or "-" in args.values)


def _rotation_option(args):
    """The rotation given by --quat / --matrix / --rotvec / --axis + --angle / --euler + --angles."""
    given = [n for n in ("quat", "matrix", "rotvec", "axis", "euler") if getattr(args, n) is not None]
    if len(given) != 1:
        raise ParseError(
            "expected exactly one rotation: --quat Q, --matrix M, --rotvec V, --axis X,Y,Z --angle A, "
            f"or --euler SEQ --angles A,B,C; got {len(given)}"
        )
    kind = given[0]
    if kind == "axis":
        if args.angle is None:
            raise ParseError("expected --angle A together with --axis X,Y,Z")
        axis = _parse.parse_vector(args.axis, 3, "an axis x,y,z")
        angle = _parse.parse_reals(args.angle, 1, "one angle")[0]
        return _rotation_from("axis-angle", ",".join(map(repr, axis + [angle])), args)
    if kind == "euler":
        if args.angles is None:
            raise ParseError("expected --angles A,B,C together with --euler SEQ")
        return _rotation_from(f"euler:{args.euler}", args.angles, args)
    if args.angle is not None or args.angles is not None:
        raise ParseError("--angle goes with --axis and --angles with --euler")
    return _rotation_from(kind, getattr(args, kind), args)


def cmd_rotate(args):
    R = _rotation_option(args)
    items = _parse.read_items(args.vectors)
    v = np.array([_parse.parse_vector(s) for s in items])
    out = _Out(args)
    if args.steps:
        q = R.as_quaternion()
        if args.inverse:
            q = q.conj()
        for row in v:
            p = Quaternion.from_scalar_vector(0.0, row)
            qv = q * p
            r = qv * q.conj()
            out.record(
                {
                    "q": [_json_num(c, out.prec) for c in _quat_out(q.wxyz, out.order)],
                    "q_v": [_json_num(c, out.prec) for c in _quat_out(qv.wxyz, out.order)],
                    "q_v_qconj": [_json_num(c, out.prec) for c in _quat_out(r.wxyz, out.order)],
                    "vector": [_json_num(c, out.prec) for c in r.vector],
                    "order": out.order,
                },
                f"q         = {_fmt_quat(q.wxyz, out.prec)}\n"
                f"v         = {_fmt_quat(p.wxyz, out.prec)}\n"
                f"q v       = {_fmt_quat(qv.wxyz, out.prec)}\n"
                f"q v q*    = {_fmt_quat(r.wxyz, out.prec)}\n"
                f"rotated v = {_fmt_vec(r.vector, out.prec)}",
            )
    else:
        for row in np.atleast_2d(R.apply(v, inverse=args.inverse)):
            out.vector("vector", row)
    out.emit(force_list=len(items) > 1 or not args.vectors or "-" in args.vectors)


def cmd_slerp(args):
    r0 = Rotation.from_quat(_parse.parse_quat(args.q0, args.order), scalar_first=True)
    r1 = Rotation.from_quat(_parse.parse_quat(args.q1, args.order), scalar_first=True)
    if args.n is not None:
        if args.n < 2:
            raise ParseError(f"expected --n of at least 2 (the two ends), got {args.n}")
        ts = np.linspace(0.0, 1.0, args.n)
    else:
        ts = np.array(_parse.parse_reals(args.t, None, "interpolation parameters t such as 0,0.5,1"))
    qs = r0.slerp(r1, ts).as_quat(scalar_first=True)
    out = _Out(args)
    for t, q in zip(ts, qs):
        out.quat(q, label=f"t={_fmt_real(t, None)}  ", t=float(t))
    out.emit(force_list=len(ts) > 1)


_ELEMENTARY = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def _chain_link(tok: str, args):
    kind, sep, rest = tok.partition(":")
    if not sep:
        raise ParseError(f"expected KIND:VALUES such as z:90, quat:1,0,0,0 or euler:ZYX:68,122,248; got {tok!r}")
    k = kind.lower()
    if k in _ELEMENTARY:
        angle = _parse.parse_reals(rest, 1, f"one angle about {k}")[0]
        return _rotation_from("axis-angle", ",".join(map(repr, list(_ELEMENTARY[k]) + [angle])), args)
    if k == "euler":
        seq, sep2, angles = rest.partition(":")
        if not sep2:
            raise ParseError(f"expected euler:SEQ:A,B,C, got {tok!r}")
        return _rotation_from(f"euler:{seq}", angles, args)
    return _rotation_from(_check_kind(kind), rest, args)


def cmd_compose(args):
    if not args.chain:
        raise ParseError("expected at least one rotation such as z:100 y:35")
    links = [_chain_link(t, args) for t in args.chain]
    R = links[0]
    for link in links[1:]:
        R = R * link
    dst = _check_kind(args.dst)
    out = _Out(args)
    _emit_rotation(out, R, dst, args)
    out.emit()


# ---------------------------------------------------------------- arguments


def convert_arguments(p) -> None:
    p.add_argument("--from", dest="src", required=True, metavar="KIND", help=_KINDS)
    p.add_argument("--to", dest="dst", required=True, metavar="KIND", help=_KINDS)
    p.add_argument("values", nargs="*", metavar="VALUE", help="the rotations; '-' or none: stdin, one per line")
    p.set_defaults(_values="values")
    _common(p)


def rotate_arguments(p) -> None:
    p.add_argument("vectors", nargs="*", metavar="V", help="vectors x,y,z or -2i+7j+2k; '-' or none: stdin")
    p.set_defaults(_values="vectors")
    p.add_argument("--quat", metavar="Q", help="the rotation as a quaternion (normalized)")
    p.add_argument("--matrix", metavar="M", help="the rotation as 9 numbers, row by row")
    p.add_argument("--rotvec", metavar="V", help="the rotation as a rotation vector")
    p.add_argument("--axis", metavar="X,Y,Z", help="the rotation axis (with --angle)")
    p.add_argument("--angle", metavar="A", help="the angle about --axis")
    p.add_argument("--euler", metavar="SEQ", help="an Euler sequence such as ZYX (with --angles)")
    p.add_argument("--angles", metavar="A,B,C", help="the angles of --euler")
    p.add_argument("--inverse", action="store_true", help="apply the inverse rotation")
    p.add_argument("--steps", action="store_true", help="show q, q v and q v q* as the notes do in section 11")
    _common(p)


def slerp_arguments(p) -> None:
    p.add_argument("q0", metavar="Q0")
    p.add_argument("q1", metavar="Q1")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--t", default="0.5", metavar="T[,T...]", help="interpolation parameters (default 0.5)")
    g.add_argument("--n", type=int, metavar="N", help="N evenly spaced t from 0 to 1")
    _common(p, degrees=False)


def compose_arguments(p) -> None:
    p.add_argument("chain", nargs="*", metavar="LINK")
    p.set_defaults(_values="chain")
    p.add_argument("--to", dest="dst", default="quat", metavar="KIND", help=f"output kind ({_KINDS}); default quat")
    _common(p)
