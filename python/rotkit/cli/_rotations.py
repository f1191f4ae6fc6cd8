"""Rotations read from text as a kind (quat, matrix, rotvec, axis-angle, mrp,
euler:SEQ) and printed as a kind: shared by convert, rotate, compose and plot."""

from __future__ import annotations

import math
import sys
import warnings

import numpy as np

from ..rotation import Rotation
from . import _parse
from ._format import _fmt_real, _fmt_vec, _json_num, _Out
from ._parse import ParseError

_KINDS = "quat, matrix, rotvec, axis-angle, mrp or euler:SEQ"


def _rotation_from(kind: str, text: str, args):
    """One rotkit.Rotation read from ``text`` as ``kind``."""
    kind_l = kind.lower()
    if kind_l == "quat":
        return Rotation.from_quat(_parse.parse_quat(text, args.order), scalar_first=True)
    if kind_l == "matrix":
        m = _parse.parse_reals(text, 9, "a 3x3 matrix as 9 numbers, row by row")
        return Rotation.from_matrix(np.reshape(m, (3, 3)))
    if kind_l == "rotvec":
        return Rotation.from_rotvec(_parse.parse_vector(text, 3, "a rotation vector x,y,z"), degrees=args.degrees)
    if kind_l == "mrp":
        return Rotation.from_mrp(_parse.parse_vector(text, 3, "modified Rodrigues parameters x,y,z"))
    if kind_l in ("axis-angle", "axis_angle", "axisangle"):
        v = _parse.parse_reals(text, 4, "an axis and an angle as x,y,z,angle")
        # A one-axis Davenport rotation is exactly "angle about this axis"; the API
        # normalizes the axis and rejects a zero one.
        return Rotation.from_davenport([v[:3]], "extrinsic", v[3], degrees=args.degrees)
    if kind_l.startswith("euler"):
        seq = _parse.parse_euler_kind(kind)
        return Rotation.from_euler(seq, _parse.parse_reals(text, 3, f"three Euler angles for {seq}"), degrees=args.degrees)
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
            f"{label}axis {_fmt_vec([float(c) for c in axis], out.prec)}  angle {_fmt_real(shown, out.prec)}",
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
