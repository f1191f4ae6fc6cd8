"""``str(Quaternion)``: the algebraic form ``w + xi + yj + zk``, printed as NumPy prints.

Each component is rounded by NumPy's print options (``np.get_printoptions()``, so
``np.printoptions(...)`` contexts apply): ``precision`` digits after the point in the
default ``floatmode='maxprec'`` (trailing zeros dropped, so ``4.000000000000005``
prints as ``4``), ``'fixed'`` keeps them, ``'unique'`` prints the shortest repr and
``'maxprec_equal'`` gives the four components of one quaternion the same number of
digits. A component prints in scientific notation when its magnitude is below 1e-4
(and not zero) or from 1e8 up, as NumPy does for an array of that one value, unless
``suppress=True``. The decision is made per component rather than for the whole array
as NumPy's does, because the components of the algebraic form are read one by one.
``nanstr`` and ``infstr`` name the special values.

A sign is shown only for digits that survive the rounding: ``-1e-12`` with
``suppress=True`` prints as ``+ 0``, never ``- 0``.

A batch prints as nested brackets, one quaternion after another on a line while the
line fits ``linewidth``, else one per line. A batch of more than ``threshold``
components (``4 * len`` for a 1-D batch, the size of the ``(..., 4)`` array as for
NumPy) is summarized: ``edgeitems`` quaternions at each end of every axis, ``...``
between.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

import numpy as np

__all__ = ["algebraic", "batch"]


def _digits(text: str) -> int:
    """The number of digits after the point in a formatted mantissa."""
    mant = text.split("e")[0]
    return len(mant.split(".")[1]) if "." in mant else 0


_Trim = Literal["k", ".", "0", "-"]


def _text(a, scientific: bool, precision, unique: bool, trim: _Trim) -> str:
    """A non-negative finite magnitude ``a`` as NumPy's float formatters write it."""
    if scientific:
        return np.format_float_scientific(a, precision=precision, unique=unique, trim=trim)
    return np.format_float_positional(a, precision=precision, unique=unique, fractional=True, trim=trim)


def _parts(row: np.ndarray, opts: Mapping[str, Any]) -> list[tuple[bool, str]]:
    """(shows a minus sign, text of the magnitude) for each component of ``row``."""
    p, mode, suppress = opts["precision"], opts["floatmode"], opts["suppress"]
    styles: dict[str, tuple[bool, int | None, _Trim]] = {"unique": (True, None, "-"), "fixed": (False, p, "k")}
    unique, precision, trim = styles.get(mode, (True, p, "-"))
    texts, sci = [], []
    for v in row:
        a = abs(v)
        sci.append(not suppress and np.isfinite(a) and a != 0 and (a < 1e-4 or a >= 1e8))
        if np.isnan(v):
            texts.append(opts["nanstr"])
        elif np.isinf(v):
            texts.append(opts["infstr"])
        else:
            texts.append(_text(a, sci[-1], precision, unique, trim))
    if mode == "maxprec_equal":
        finite = [i for i, v in enumerate(row) if np.isfinite(v)]
        d = max((_digits(texts[i]) for i in finite), default=0)
        for i in finite:
            texts[i] = _text(abs(row[i]), sci[i], d, False, "k" if d else "-")
    # A minus sign only where a digit survives the rounding (-1e-12 is "+ 0" with
    # suppress=True), and for -inf.
    return [
        (bool(v < 0) and (np.isinf(v) or any(c in "123456789" for c in t.split("e")[0])), t)
        for v, t in zip(row, texts)
    ]


def algebraic(row: np.ndarray, opts: Mapping[str, Any] | None = None) -> str:
    """The algebraic form of one quaternion ``row = (w, x, y, z)``."""
    o: Mapping[str, Any] = np.get_printoptions() if opts is None else opts
    (wn, wt), *rest = _parts(row, o)
    s = ("-" if wn else "") + wt
    for (neg, text), unit in zip(rest, "ijk"):
        s += (" - " if neg else " + ") + text + unit
    return s


def batch(arr: np.ndarray) -> str:
    """A batch ``(..., 4)`` (at least one batch axis) in nested brackets."""
    opts = np.get_printoptions()
    summarize = arr.size > opts["threshold"]
    return _block(arr, 0, summarize, opts)


def _indices(n: int, summarize: bool, edge: int) -> list:
    if summarize and n > 2 * edge:
        return list(range(edge)) + [None] + list(range(n - edge, n))
    return list(range(n))


def _block(arr: np.ndarray, depth: int, summarize: bool, opts: Mapping[str, Any], tail: int = 0) -> str:
    """``arr`` in brackets, its first line starting after ``depth`` characters (the
    brackets and spaces before it) and its last followed by ``tail`` more (commas and
    closing brackets), which count towards ``linewidth``."""
    idx = _indices(arr.shape[0], summarize, opts["edgeitems"])
    if arr.ndim == 2:
        items = ["..." if i is None else algebraic(arr[i], opts) for i in idx]
        line = "[" + ", ".join(items) + "]"
        if depth + len(line) + tail <= opts["linewidth"]:
            return line
        return "[" + (",\n" + " " * (depth + 1)).join(items) + "]"
    last = len(idx) - 1
    items = [
        "..." if i is None else _block(arr[i], depth + 1, summarize, opts, tail + 1 if n == last else 1)
        for n, i in enumerate(idx)
    ]
    # Blank lines between the blocks of the third batch axis and beyond, as NumPy.
    sep = "," + "\n" * (arr.ndim - 2) + " " * (depth + 1)
    return "[" + sep.join(items) + "]"
