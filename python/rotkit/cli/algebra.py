"""Quaternion algebra: ``mul``, ``conj``, ``inv``, ``norm``, ``exp``, ``log``, ``matrix``."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..quaternion import Quaternion
from . import _parse
from ._format import _Out
from ._options import _common
from ._parse import ParseError


def _quats(items: Sequence[str], order: str):
    return Quaternion.from_wxyz(np.array([_parse.parse_quat(s, order) for s in items]))


def cmd_mul(args):
    if args.quats.count("-") > 1:
        raise ParseError("expected at most one '-' (read a batch from stdin) among the factors")
    factors = []
    for tok in args.quats:
        if tok == "-":
            factors.append(_quats(_parse.read_items(["-"]), args.order))
        else:
            factors.append(Quaternion.from_wxyz(_parse.parse_quat(tok, args.order)))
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


# ---------------------------------------------------------------- arguments

_Q_HELP = "quaternions (1,2,3,4 or '1 + 2i + 3j + 4k'); '-' or none: read stdin, one per line"


def mul_arguments(p) -> None:
    p.add_argument("quats", nargs="*", metavar="Q", help="the factors; one of them may be '-' to multiply a batch read from stdin")
    p.set_defaults(_values="quats")
    _common(p, degrees=False)


def unary_arguments(p) -> None:
    p.add_argument("quats", nargs="*", metavar="Q", help=_Q_HELP)
    p.set_defaults(_values="quats")
    _common(p, degrees=False)


def matrix_arguments(p) -> None:
    p.add_argument("quats", nargs="*", metavar="Q", help=_Q_HELP)
    p.set_defaults(_values="quats")
    p.add_argument("--side", choices=("left", "right"), default="left", help="left (default): L(q) @ p == q*p; right: R(q) @ p == p*q")
    _common(p, degrees=False)
