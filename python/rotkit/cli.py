"""``rotkit``: a quaternion and rotation calculator for the command line.

Every number is computed by rotkit's public API (:class:`rotkit.Quaternion`,
:class:`rotkit.Rotation`, :class:`rotkit.Rotation2D`); this module only parses
text, calls the API and prints. Bad input exits with status 2 and one line on
stderr, never a traceback.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
import warnings
from typing import Sequence

import numpy as np

from . import _parse
from ._cli_format import _Out, _fmt_quat, _fmt_real, _fmt_vec, _json_num, _quat_out
from ._parse import ParseError

__all__ = ["main"]

# ====================================================================== argparse plumbing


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


# ====================================================================== formatting: _cli_format.py

# ====================================================================== rotations from text

_KINDS = "quat, matrix, rotvec, axis-angle, mrp or euler:SEQ"


def _rotation_from(kind: str, text: str, args):
    """One rotkit.Rotation read from ``text`` as ``kind``."""
    import rotkit as rk

    kind_l = kind.lower()
    if kind_l == "quat":
        return rk.Rotation.from_quat(_parse.parse_quat(text, args.order), scalar_first=True)
    if kind_l == "matrix":
        m = _parse.parse_reals(text, 9, "a 3x3 matrix as 9 numbers, row by row")
        return rk.Rotation.from_matrix(np.reshape(m, (3, 3)))
    if kind_l == "rotvec":
        return rk.Rotation.from_rotvec(_parse.parse_vector(text, 3, "a rotation vector x,y,z"), degrees=args.degrees)
    if kind_l == "mrp":
        return rk.Rotation.from_mrp(_parse.parse_vector(text, 3, "modified Rodrigues parameters x,y,z"))
    if kind_l in ("axis-angle", "axis_angle", "axisangle"):
        v = _parse.parse_reals(text, 4, "an axis and an angle as x,y,z,angle")
        # A one-axis Davenport rotation is exactly "angle about this axis"; the API
        # normalizes the axis and rejects a zero one.
        return rk.Rotation.from_davenport([v[:3]], "extrinsic", v[3], degrees=args.degrees)
    if kind_l.startswith("euler"):
        seq = _parse.parse_euler_kind(kind)
        return rk.Rotation.from_euler(seq, _parse.parse_reals(text, 3, f"three Euler angles for {seq}"), degrees=args.degrees)
    raise ParseError(f"expected a rotation kind ({_KINDS}), got {kind!r}")


def _check_kind(kind: str) -> str:
    k = kind.lower()
    if k in ("quat", "matrix", "rotvec", "mrp", "axis-angle", "axis_angle", "axisangle"):
        return k
    if k.startswith("euler"):
        _parse.parse_euler_kind(kind)
        return kind
    raise ParseError(f"expected a rotation kind ({_KINDS}), got {kind!r}")


def _emit_rotation(out: _Out, R, kind: str, args, label: str = ""):
    """Print one rotation as ``kind``."""
    k = kind.lower()
    if k == "quat":
        out.quat(R.as_quat(scalar_first=True), label)
    elif k == "matrix":
        out.matrix("matrix", R.as_matrix())
    elif k == "rotvec":
        out.vector("rotvec", R.as_rotvec(degrees=args.degrees), label)
    elif k == "mrp":
        out.vector("mrp", R.as_mrp(), label)
    elif k in ("axis-angle", "axis_angle", "axisangle"):
        angle = float(R.magnitude())
        rv = R.as_rotvec()
        # The identity has no axis; report z by convention (and say so in --help).
        axis = rv / angle if angle > 0 else np.array([0.0, 0.0, 1.0])
        shown = math.degrees(angle) if args.degrees else angle
        out.record(
            {"axis": [_json_num(c, out.prec) for c in axis], "angle": _json_num(shown, out.prec)},
            f"{label}axis {_fmt_vec(axis, out.prec)}  angle {_fmt_real(shown, out.prec)}",
        )
    else:
        seq = _parse.parse_euler_kind(kind)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ang = R.as_euler(seq, degrees=args.degrees)
        locked = any(issubclass(w.category, UserWarning) for w in caught)
        if locked:
            print(
                f"rotkit: note: gimbal lock in {seq} (middle angle at its singular value); the third angle "
                "is set to 0 and only the sum or difference of the outer two is determined",
                file=sys.stderr,
            )
        out.vector("euler", ang, label, seq=seq, gimbal_lock=locked)


# ====================================================================== subcommands


def _quats(items: Sequence[str], order: str):
    import rotkit as rk

    return rk.Quaternion.from_wxyz(np.array([_parse.parse_quat(s, order) for s in items]))


def cmd_mul(args):
    import rotkit as rk

    if args.quats.count("-") > 1:
        raise ParseError("expected at most one '-' (read a batch from stdin) among the factors")
    factors = []
    for tok in args.quats:
        if tok == "-":
            factors.append(_quats(_parse.read_items(["-"]), args.order))
        else:
            factors.append(rk.Quaternion.from_wxyz(_parse.parse_quat(tok, args.order)))
    if len(factors) < 2:
        raise ParseError(f"expected at least two quaternions to multiply, got {len(factors)}")
    prod = factors[0]
    for f in factors[1:]:
        prod = prod * f
    out = _Out(args)
    for q in np.atleast_2d(prod.wxyz):
        out.quat(q)
    out.emit(force_list="-" in args.quats)


def _unary(fn):
    def run(args):
        items = _parse.read_items(args.quats)
        q = _quats(items, args.order)
        out = _Out(args)
        fn(q, out, args)
        out.emit(force_list=len(items) > 1 or not args.quats or "-" in args.quats)

    return run


def _each_quat(q, out):
    for row in q.wxyz:
        out.quat(row)


cmd_conj = _unary(lambda q, out, a: _each_quat(q.conj(), out))
cmd_inv = _unary(lambda q, out, a: _each_quat(q.inv(), out))
cmd_exp = _unary(lambda q, out, a: _each_quat(q.exp(), out))
cmd_log = _unary(lambda q, out, a: _each_quat(q.log(), out))


def _norms(q, out, args):
    for n in np.atleast_1d(q.norm()):
        out.real("norm", n)


cmd_norm = _unary(_norms)


def _matrices(q, out, args):
    mats = q.right_matrix() if args.side == "right" else q.left_matrix()
    for m in mats:
        out.matrix(f"{args.side}_matrix", m)


cmd_matrix = _unary(_matrices)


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
    import rotkit as rk

    R = _rotation_option(args)
    items = _parse.read_items(args.vectors)
    v = np.array([_parse.parse_vector(s) for s in items])
    out = _Out(args)
    if args.steps:
        q = R.as_quaternion()
        if args.inverse:
            q = q.conj()
        for row in v:
            p = rk.Quaternion.from_scalar_vector(0.0, row)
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


def cmd_rotate2d(args):
    import rotkit as rk

    if (args.angle is None) == (args.complex is None):
        raise ParseError("expected exactly one of --angle A or --complex Z (such as --complex 0.8+0.6i)")
    if args.angle is not None:
        r = rk.Rotation2D.from_angle(_parse.parse_reals(args.angle, 1, "one angle")[0], degrees=args.degrees)
    else:
        r = rk.Rotation2D.from_complex(_parse.parse_complex(args.complex))
    items = _parse.read_items(args.points)
    out = _Out(args)
    for s in items:
        if re.search(r"[ij]", s):
            out.complex(complex(r.apply(_parse.parse_complex(s))))
        else:
            out.vector("point", r.apply(_parse.parse_reals(s, 2, "a 2D point x,y or a complex number such as 2-2i")))
    out.emit(force_list=len(items) > 1 or not args.points or "-" in args.points)


def cmd_slerp(args):
    import rotkit as rk

    r0 = rk.Rotation.from_quat(_parse.parse_quat(args.q0, args.order), scalar_first=True)
    r1 = rk.Rotation.from_quat(_parse.parse_quat(args.q1, args.order), scalar_first=True)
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


def cmd_tour(args):
    from ._tour import run

    return run(section=args.section, color=args.color)


def cmd_plot(args):
    from . import plot as rplot

    try:
        import matplotlib
    except ImportError:
        raise ImportError(rplot._MISSING) from None
    if args.output:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import rotkit as rk

    what = args.what
    if what == "frames":
        items = _parse.read_items(args.values)
        src = _check_kind(args.src)
        R = rk.Rotation.concatenate([_rotation_from(src, s, args) for s in items])
        spread = np.arange(len(items))[:, None] * np.array([2.5, 0.0, 0.0]) if args.spread else None
        ax = rplot.frames(R, origins=spread, labels=items if len(items) <= 6 else None)
    elif what == "path":
        if len(args.values) != 2:
            raise ParseError(f"expected two rotations (the ends of the path), got {len(args.values)}")
        src = _check_kind(args.src)
        r0, r1 = (_rotation_from(src, s, args) for s in args.values)
        ax = rplot.path(r0, r1, n=args.n)
    elif what == "complex":
        z = _parse.parse_complex(args.values[0]) if args.values else 3 + 2j
        theta = None
        if args.angle is not None:
            theta = _parse.parse_reals(args.angle, 1, "one angle")[0]
            theta = math.radians(theta) if args.degrees else theta
        ax = rplot.complex_plane(z, turns=args.turns, theta=theta)
    else:
        seq = args.seq
        ax = rplot.gimbal_lock(seq=seq)
    if args.output:
        ax.figure.savefig(args.output, dpi=args.dpi, bbox_inches="tight")
        plt.close(ax.figure)
        print(args.output)
    else:  # pragma: no cover - needs a display
        plt.show()


# ====================================================================== the parser

_TOP_EPILOG = """\
examples:
  rotkit mul 1,2,3,4 0,5,6,0                       # -28 - 19i + 26j - 3k
  rotkit inv "-3.14 + 2.718i + 1.618j - 0.618k"
  rotkit convert --from euler:ZYX --to quat 68 122 248 --degrees
  rotkit rotate --quat 0.6130,0.2304,0.1933,0.7306 2,-1,2
  rotkit rotate2d --angle 30 --degrees 2-2i
  rotkit compose --degrees y:35 z:100
  rotkit tour                                      # the notes' examples, computed live

input forms:
  quaternions   1,2,3,4 (in --order, default w,x,y,z)  or  "1 + 2i + 3j + 4k", "-2i+7j+2k"
  complex       3+2i, "2 - 2i", -i  (or a pair re,im such as 3,2)
  vectors       2,-1,2  or a pure quaternion -2i+7j+2k
  stdin         give '-' (or no value) to read one item per line

Each subcommand has its own --help. Bad input exits with status 2."""


def _sub(subs, name, help_, example, func, **kw):
    p = subs.add_parser(name, help=help_, description=help_, epilog="example:\n  " + example, **kw)
    p.set_defaults(func=func, cmd=name)
    return p


def build_parser() -> argparse.ArgumentParser:
    top = _Parser(
        prog="rotkit",
        description="A calculator for quaternions, rotations and 2D complex rotations (Hamilton product, ij = k).",
        epilog=_TOP_EPILOG,
    )
    import rotkit as rk

    top.add_argument("--version", action="version", version=f"rotkit {rk.__version__}")
    subs = top.add_subparsers(title="commands", metavar="COMMAND", parser_class=_Parser)

    q_help = "quaternions (1,2,3,4 or '1 + 2i + 3j + 4k'); '-' or none: read stdin, one per line"

    p = _sub(subs, "mul", "Hamilton product of two or more quaternions, left to right", "rotkit mul 1,2,3,4 0,5,6,0   # -28 - 19i + 26j - 3k", cmd_mul)
    p.add_argument("quats", nargs="*", metavar="Q", help="the factors; one of them may be '-' to multiply a batch read from stdin")
    p.set_defaults(_values="quats")
    _common(p, degrees=False)

    for name, help_, ex, fn in (
        ("conj", "the conjugate q* = w - xi - yj - zk", "rotkit conj 1,2,3,4   # 1 - 2i - 3j - 4k", cmd_conj),
        ("inv", "the inverse q* / |q|^2 (the notes' q*/|q| is a typo, see docs/errata.md)", 'rotkit inv "-3.14 + 2.718i + 1.618j - 0.618k"', cmd_inv),
        ("norm", "the norm |q| = sqrt(q q*)", "rotkit norm 1,2,3,4   # 5.4772255751", cmd_norm),
        ("exp", "the exponential e^q", "rotkit exp 0,0,0.7853981634,0   # cos 45deg + sin 45deg j", cmd_exp),
        ("log", "the principal logarithm ln|q| + atan2(|v|, w) v/|v|", "rotkit log 0.7071067812,0,0.7071067812,0", cmd_log),
    ):
        p = _sub(subs, name, help_, ex, fn)
        p.add_argument("quats", nargs="*", metavar="Q", help=q_help)
        p.set_defaults(_values="quats")
        _common(p, degrees=False)

    p = _sub(subs, "matrix", "the 4x4 matrix of multiplication by q: left L(q) p = q p, right R(q) p = p q", "rotkit matrix 3,-7,2,-2   # the notes' section 8 matrix", cmd_matrix)
    p.add_argument("quats", nargs="*", metavar="Q", help=q_help)
    p.set_defaults(_values="quats")
    p.add_argument("--side", choices=("left", "right"), default="left", help="left (default): L(q) @ p == q*p; right: R(q) @ p == p*q")
    _common(p, degrees=False)

    p = _sub(
        subs,
        "convert",
        f"convert rotations between {_KINDS} (all 24 Euler conventions: upper case intrinsic, lower case extrinsic)",
        "rotkit convert --from euler:ZYX --to quat 68 122 248 --degrees\n  rotkit convert --from quat --to euler:ZYX --degrees 0.1807,0.6067,-0.1807,-0.7527\n"
        "  axis-angle is x,y,z,angle; matrix is 9 numbers row by row; the identity's axis prints as 0,0,1",
        cmd_convert,
    )
    p.add_argument("--from", dest="src", required=True, metavar="KIND", help=_KINDS)
    p.add_argument("--to", dest="dst", required=True, metavar="KIND", help=_KINDS)
    p.add_argument("values", nargs="*", metavar="VALUE", help="the rotations; '-' or none: stdin, one per line")
    p.set_defaults(_values="values")
    _common(p)

    p = _sub(
        subs,
        "rotate",
        "turn 3D vectors by a rotation (q v q*), active",
        "rotkit rotate --quat 0.6130,0.2304,0.1933,0.7306 2,-1,2\n  rotkit rotate --axis 0,1,0 --angle 40 --degrees --steps -2i+7j+2k",
        cmd_rotate,
    )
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

    p = _sub(
        subs,
        "rotate2d",
        "turn 2D points by an angle or a complex number (e^{i theta} z)",
        "rotkit rotate2d --angle 30 --degrees 2,-2     # 2.7320508076, -0.7320508076\n  rotkit rotate2d --complex i 3+2i            # -2 + 3i",
        cmd_rotate2d,
    )
    p.add_argument("points", nargs="*", metavar="P", help="points x,y or complex a+bi; '-' or none: stdin")
    p.set_defaults(_values="points")
    p.add_argument("--angle", metavar="A", help="the angle (counter-clockwise)")
    p.add_argument("--complex", metavar="Z", help="a complex number; the rotation is z/|z|")
    _common(p, order=False)

    p = _sub(subs, "slerp", "spherical linear interpolation between two rotations (shorter arc)", "rotkit slerp 1,0,0,0 0,0,0,1 --t 0,0.5,1", cmd_slerp)
    p.add_argument("q0", metavar="Q0")
    p.add_argument("q1", metavar="Q1")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--t", default="0.5", metavar="T[,T...]", help="interpolation parameters (default 0.5)")
    g.add_argument("--n", type=int, metavar="N", help="N evenly spaced t from 0 to 1")
    _common(p, degrees=False)

    p = _sub(
        subs,
        "compose",
        "compose a chain of rotations A B C = A*B*C (C acts first), each KIND:VALUES",
        "rotkit compose --degrees y:35 z:100      # the notes' section 11 example 2\n"
        "  links: x:A y:A z:A  axis-angle:X,Y,Z,A  euler:SEQ:A,B,C  quat:Q  rotvec:V  matrix:M  mrp:P",
        cmd_compose,
    )
    p.add_argument("chain", nargs="*", metavar="LINK")
    p.set_defaults(_values="chain")
    p.add_argument("--to", dest="dst", default="quat", metavar="KIND", help=f"output kind ({_KINDS}); default quat")
    _common(p)

    p = _sub(subs, "tour", "walk through the notes section by section, computing every example live", "rotkit tour --section 9", cmd_tour)
    p.add_argument("--section", type=int, metavar="N", help="only section N (2..12)")
    p.add_argument("--color", choices=("auto", "always", "never"), default="auto", help="colour the verdicts (auto: when stdout is a terminal)")

    p = _sub(
        subs,
        "plot",
        "draw frames, a slerp path, the complex plane of section 2, or gimbal lock (needs rotkit[plot])",
        "rotkit plot frames 1,0,0,0 0.9238795,0,0,0.3826834 -o frames.png\n"
        "  rotkit plot path 1,0,0,0 0.5,0.5,0.5,0.5 -o path.png\n"
        "  rotkit plot complex 3+2i --angle 30 --degrees -o complex.png\n"
        "  rotkit plot gimbal --seq ZYX -o gimbal.png",
        cmd_plot,
    )
    p.add_argument("what", choices=("frames", "path", "complex", "gimbal"))
    p.add_argument("values", nargs="*", metavar="VALUE", help="frames: rotations; path: two rotations; complex: the point z")
    p.set_defaults(_values="values")
    p.add_argument("--from", dest="src", default="quat", metavar="KIND", help=f"kind of the rotations ({_KINDS}); default quat")
    p.add_argument("-o", "--output", metavar="FILE", help="save to FILE (png, svg, pdf) instead of showing a window")
    p.add_argument("--n", type=int, default=9, help="path: number of frames along the path (default 9)")
    p.add_argument("--turns", type=int, default=4, help="complex: how many times to multiply by i (default 4)")
    p.add_argument("--angle", metavar="A", help="complex: also turn z by this angle")
    p.add_argument("--seq", default="ZYX", help="gimbal: the Euler sequence (default ZYX)")
    p.add_argument("--spread", action="store_true", help="frames: place the frames side by side instead of at the origin")
    p.add_argument("--dpi", type=int, default=120)
    _common(p)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        parser = build_parser()
        args, extra = parser.parse_known_args(argv)
        # argparse fills a list positional only once, so in `plot frames --from quat Q1 Q2`
        # Q1 and Q2 come back as extras: give them to the command's list of values.
        dest = getattr(args, "_values", None)
        bad = [e for e in extra if e.startswith("-") and not _parse.looks_like_data(e)]
        if extra and (dest is None or bad):
            parser.error(f"unrecognized arguments: {' '.join(bad or extra)}")
        if extra:
            setattr(args, dest, list(getattr(args, dest) or []) + extra)
        if not hasattr(args, "func"):
            parser.print_help()
            return 2
        rc = args.func(args)
        return int(rc or 0)
    except _UsageError as e:
        print(str(e), file=sys.stderr)
        return 2
    except (ParseError, ValueError, TypeError, ZeroDivisionError) as e:
        prog = "rotkit " + getattr(locals().get("args"), "cmd", "") if "args" in locals() else "rotkit"
        msg = " ".join(str(e).split())  # one line
        print(f"{prog.strip()}: error: {msg}", file=sys.stderr)
        return 2
    except ImportError as e:
        print(f"rotkit: error: {' '.join(str(e).split())}", file=sys.stderr)
        return 1
    except BrokenPipeError:  # e.g. `rotkit tour | head`
        try:
            sys.stdout.close()
        except Exception:
            pass
        return 0
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
