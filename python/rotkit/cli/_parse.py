"""Text → numbers for the command line.

Accepted forms (see ``rotkit --help``):

* comma- or space-separated reals: ``"1,2,3,4"``, ``"1 2 3 4"``;
* algebraic quaternions: ``"1 + 2i + 3j + 4k"``, ``"-2i+7j+2k"``, ``"k"``;
* complex numbers: ``"3+2i"``, ``"2 - 2i"``, ``"-i"`` (``j`` is accepted as in Python: ``"3+2j"``);
* ``-`` or no value at all: read items from stdin, one per line.

Every failure raises :class:`ParseError` with a one-line message that says what
was expected and what came in; the CLI turns it into exit status 2.
Parsing only reads numbers: the math is done by rotkit's public API.
"""

from __future__ import annotations

import math
import re
import sys
from collections.abc import Iterable, Sequence

__all__ = [
    "ParseError",
    "parse_reals",
    "parse_quat",
    "parse_complex",
    "parse_vector",
    "parse_euler_kind",
    "looks_like_data",
    "read_items",
]


class ParseError(ValueError):
    """Input text that is not in any accepted form."""


_NUM = r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
# One signed term of an algebraic quaternion: an optional coefficient and an optional unit.
_TERM = re.compile(rf"\s*([+-])?\s*({_NUM})?\s*\*?\s*([ijk])?\s*")
_UNITS = {"": 0, "i": 1, "j": 2, "k": 3}
_SPLIT = re.compile(r"[,\s;]+")


def _real(tok: str, what: str) -> float:
    try:
        x = float(tok)
    except ValueError:
        raise ParseError(f"expected {what}, got {tok!r}") from None
    if not math.isfinite(x):
        raise ParseError(f"expected finite numbers for {what}, got {tok!r}")
    return x


def parse_reals(text: str, n: int | None = None, what: str = "numbers") -> list[float]:
    """``"1,2,3"`` or ``"1 2 3"`` as a list of floats; exactly ``n`` of them if given."""
    toks = [t for t in _SPLIT.split(text.strip()) if t]
    if not toks:
        raise ParseError(f"expected {what}, got an empty value")
    vals = [_real(t, what) for t in toks]
    if n is not None and len(vals) != n:
        raise ParseError(f"expected {what} ({n} comma-separated numbers), got {len(vals)} in {text!r}")
    return vals


def _algebraic(text: str, units: str, what: str) -> list[float]:
    """Parse ``a + bi + cj + dk`` (only the letters in ``units``) into coefficients."""
    s = text.strip()
    comps = [0.0] * 4
    seen = set()
    pos, first = 0, True
    while pos < len(s):
        m = _TERM.match(s, pos)
        if m is None:  # (the pattern can match the empty string, so it never is)
            raise ParseError(f"expected {what}, could not read {s[pos:]!r} in {text!r}")
        sign, num, unit = m.group(1), m.group(2), m.group(3) or ""
        bad_tail = m.end() < len(s) and s[m.end()] not in "+-"
        if m.end() == pos or bad_tail or (num is None and not unit) or (not first and sign is None):
            raise ParseError(f"expected {what}, could not read {s[pos:]!r} in {text!r}")
        if unit and unit not in units:
            raise ParseError(f"expected {what}, got the unit {unit!r} in {text!r}")
        if unit in seen:
            raise ParseError(f"expected {what} with each unit once, got {unit or 'the real part'!r} twice in {text!r}")
        seen.add(unit)
        c = float(num) if num is not None else 1.0
        comps[_UNITS[unit]] = -c if sign == "-" else c
        pos, first = m.end(), False
    if not seen:
        raise ParseError(f"expected {what}, got an empty value")
    if not all(math.isfinite(c) for c in comps):
        raise ParseError(f"expected finite numbers for {what}, got {text!r}")
    return comps


def _is_algebraic(text: str) -> bool:
    return bool(re.search(r"[ijk]", text))


def parse_quat(text: str, order: str = "wxyz") -> list[float]:
    """A quaternion as ``[w, x, y, z]``.

    Comma form is read in ``order`` (``wxyz`` as in the notes, or ``xyzw`` as in
    scipy/ROS); the algebraic form names its units and needs no order."""
    if _is_algebraic(text):
        return _algebraic(text, "ijk", 'a quaternion such as "1 + 2i + 3j + 4k"')
    v = parse_reals(text, 4, f"a quaternion as {order[0]},{order[1]},{order[2]},{order[3]}")
    return v if order == "wxyz" else [v[3], v[0], v[1], v[2]]


def parse_complex(text: str) -> complex:
    """``"3+2i"``, ``"2 - 2i"``, ``"-i"``, ``"3+2j"`` or a pair ``"3,2"`` (re, im)."""
    what = 'a complex number such as "3+2i" or "3,2"'
    t = text.strip()
    if re.search(r"[ij]", t):
        c = _algebraic(t.replace("j", "i"), "i", what)
        return complex(c[0], c[1])
    vals = parse_reals(t, None, what)
    if len(vals) == 1:
        return complex(vals[0], 0.0)
    if len(vals) == 2:
        return complex(vals[0], vals[1])
    raise ParseError(f"expected {what}, got {len(vals)} numbers in {text!r}")


def parse_vector(text: str, n: int = 3, what: str = "a 3-vector such as 2,-1,2") -> list[float]:
    """``n`` reals; for 3-vectors a pure quaternion ``"-2i + 7j + 2k"`` is accepted too."""
    if n == 3 and _is_algebraic(text):
        c = _algebraic(text, "ijk", what)
        if c[0] != 0.0:
            raise ParseError(f"expected {what} (a pure quaternion has no real part), got {text!r}")
        return c[1:]
    return parse_reals(text, n, what)


def parse_euler_kind(kind: str) -> str:
    """``"euler:ZYX"`` → ``"ZYX"``, checking the sequence: 3 letters of xyz, all upper
    (intrinsic) or all lower (extrinsic), no axis twice in a row."""
    seq = kind.split(":", 1)[1] if ":" in kind else ""
    ok = (
        len(seq) == 3
        and (seq.isupper() or seq.islower())
        and set(seq.lower()) <= set("xyz")
        and seq[0].lower() != seq[1].lower()
        and seq[1].lower() != seq[2].lower()
    )
    if not ok:
        raise ParseError(
            "expected euler:SEQ with SEQ three of x, y, z, upper case intrinsic (euler:ZYX) or lower case "
            f"extrinsic (euler:xyz), no axis twice in a row; got {kind!r}"
        )
    return seq


def looks_like_data(tok: str) -> bool:
    """Whether a token that starts with ``-`` is a (negative) value rather than an option."""
    return bool(re.match(r"^-(?:\d|\.\d|[ijk](?:$|[\s+\-,*\d]))", tok))


def read_items(values: Sequence[str], stdin: Iterable[str] | None = None) -> list[str]:
    """The positional values, or the lines of stdin when there are none or one is ``-``.

    Blank lines and lines starting with ``#`` are skipped."""
    if values and "-" not in values:
        return list(values)
    src = sys.stdin if stdin is None else stdin
    out: list[str] = []
    for v in values or ["-"]:
        if v != "-":
            out.append(v)
            continue
        for line in src:
            line = line.strip()
            if line and not line.startswith("#"):
                out.append(line)
    if not out:
        raise ParseError("expected values as arguments or on stdin (one per line), got none")
    return out
