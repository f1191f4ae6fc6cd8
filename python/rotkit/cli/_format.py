"""Output formatting for the ``rotkit`` command line: text and JSON.

Rounding here is for display only; every number comes from rotkit's API.
"""

from __future__ import annotations

import json
from collections.abc import Sequence

import numpy as np

from ..quaternion import Quaternion


def _clean(x: float, prec: int | None) -> float:
    # Rounding for display only; + 0.0 turns -0.0 into 0.0 so nothing prints as "-0".
    return round(float(x), 10 if prec is None else prec) + 0.0


def _fmt_real(x: float, prec: int | None) -> str:
    x = _clean(x, prec)
    if prec is not None:
        return f"{x:.{prec}f}"
    s = f"{x:.10f}".rstrip("0").rstrip(".")
    return "0" if s in ("", "-0") else s


def _fmt_quat(q: Sequence[float], prec: int | None) -> str:
    c = [_clean(v, prec) for v in q]
    # format(), not str(): the CLI writes its own digits, whatever NumPy's print options are.
    return Quaternion(*c).format(prec)


def _fmt_vec(v: Sequence[float], prec: int | None) -> str:
    return ", ".join(_fmt_real(x, prec) for x in v)


def _fmt_complex(z: complex, prec: int | None) -> str:
    re_, im = _clean(z.real, prec), _clean(z.imag, prec)
    sign = "-" if im < 0 else "+"
    return f"{_fmt_real(re_, prec)} {sign} {_fmt_real(abs(im), prec)}i"


def _fmt_matrix(m, prec: int | None) -> str:
    cells = [[_fmt_real(x, prec) for x in row] for row in np.asarray(m)]
    w = max(len(c) for row in cells for c in row)
    return "\n".join("[" + "  ".join(c.rjust(w) for c in row) + "]" for row in cells)


def _json_num(x: float, prec: int | None):
    x = float(x)
    return round(x, prec) + 0.0 if prec is not None else x


def _quat_out(q_wxyz, order: str) -> list[float]:
    q = [float(c) for c in q_wxyz]
    return q if order == "wxyz" else [q[1], q[2], q[3], q[0]]


class _Out:
    """Collects results and prints them as text or as one JSON document."""

    def __init__(self, args) -> None:
        self.fmt = args.format
        self.prec = args.precision
        self.order = getattr(args, "order", "wxyz")
        self.records: list[dict] = []
        self.lines: list[str] = []

    def quat(self, q_wxyz, label: str = "", **extra):
        self.records.append({**extra, "quat": [_json_num(c, self.prec) for c in _quat_out(q_wxyz, self.order)], "order": self.order})
        self.lines.append(label + _fmt_quat(q_wxyz, self.prec))

    def real(self, name: str, x: float):
        self.records.append({name: _json_num(x, self.prec)})
        self.lines.append(_fmt_real(x, self.prec))

    def vector(self, name: str, v, label: str = "", **extra):
        self.records.append({**extra, name: [_json_num(c, self.prec) for c in v]})
        self.lines.append(label + _fmt_vec(v, self.prec))

    def complex(self, z: complex):
        self.records.append({"complex": [_json_num(z.real, self.prec), _json_num(z.imag, self.prec)]})
        self.lines.append(_fmt_complex(z, self.prec))

    def matrix(self, name: str, m):
        self.records.append({name: [[_json_num(x, self.prec) for x in row] for row in np.asarray(m)]})
        self.lines.append(_fmt_matrix(m, self.prec))

    def record(self, rec: dict, text: str):
        self.records.append(rec)
        self.lines.append(text)

    def emit(self, force_list: bool = False):
        if self.fmt == "json":
            doc = self.records if (force_list or len(self.records) != 1) else self.records[0]
            print(json.dumps(doc))
        else:
            multiline = any("\n" in s for s in self.lines)
            print(("\n\n" if multiline else "\n").join(self.lines))
