"""``rotkit tour``: the lecture notes, section by section, computed live.

Every worked example of the notes "Complex and Quaternions" (§2–§12) is
recomputed with rotkit's public API and printed next to what the notes print.
Where the notes are wrong or rounded, the correction from ERRATA.md is shown as
"the notes print X; the exact value is Y because Z". The expected values below
are ERRATA.md's, digit for digit; an example passes when rotkit agrees with
them to the digits ERRATA prints (half a unit in the last place). The exit
status is 0 only if every example passes.
"""

from __future__ import annotations

import math
import os
import sys
import warnings
from collections.abc import Sequence

import numpy as np

import rotkit as rk  # the examples use the public API, as a reader would

from .exceptions import OutOfRangeError

__all__ = ["run", "agrees"]

D = math.radians


def agrees(computed: float, expected: str) -> bool:
    """Whether ``computed`` rounds to ``expected`` at the digits ``expected`` shows.

    ``"2.7320508"`` allows ±0.5e-7 (plus a hair for binary rounding of the half)."""
    digits = len(expected.split(".")[1]) if "." in expected else 0
    tol = 0.5 * 10.0 ** (-digits) * (1 + 1e-9)
    return bool(np.isfinite(computed)) and abs(float(computed) - float(expected)) <= tol


def _dec(expected: Sequence[str]) -> int:
    return max(len(e.split(".")[1]) if "." in e else 0 for e in expected)


def _num(x: float, d: int) -> str:
    return f"{round(float(x), d) + 0.0:.{d}f}"


def _alg(vals: Sequence[float], d: int, units: Sequence[str]) -> str:
    """``a + bi - cj + dk`` with ``d`` decimals (display only)."""
    out = ""
    for i, (v, u) in enumerate(zip(vals, units)):
        s = _num(v, d)
        neg = s.startswith("-")
        mag = s[1:] if neg else s
        if i == 0:
            out = ("−" if neg else "") + mag + u
        else:
            out += (" − " if neg else " + ") + mag + u
    return out


def _show(kind: str, vals: Sequence[float], d: int) -> str:
    if kind == "quat":
        return _alg(vals, d, ("", "i", "j", "k"))
    if kind == "complex":
        return _alg(vals, d, ("", "i"))
    if kind == "real":
        return _num(vals[0], d).replace("-", "−")
    if kind == "deg" and len(vals) == 1:
        return _num(vals[0], d).replace("-", "−") + "°"
    if kind == "deg":
        return "(" + ", ".join(_num(v, d).replace("-", "−") + "°" for v in vals) + ")"
    return "(" + ", ".join(_num(v, d).replace("-", "−") for v in vals) + ")"


class _Tour:
    def __init__(self, stream, color: bool):
        self.s = stream
        self.color = color
        self.passed = 0
        self.failed: list[str] = []
        enc = (getattr(stream, "encoding", None) or "ascii").lower()
        self.unicode = "utf" in enc
        self.current = ""

    # -------------------------------------------------------------- printing
    def _c(self, code: str, text: str) -> str:
        return f"\033[{code}m{text}\033[0m" if self.color else text

    def _p(self, text: str = "") -> None:
        if not self.unicode:
            text = (
                text.replace("−", "-").replace("°", " deg").replace("·", "*").replace("⁻¹", "^-1")
                .replace("θ", "theta").replace("φ", "phi").replace("ψ", "psi").replace("≠", "!=")
                .replace("²", "^2").replace("×", "x").replace("→", "->").replace("✓", "ok").replace("✗", "FAIL")
                .replace("─", "-").replace("…", "...").replace("ᵀ", "^T").replace("′", "'").replace("″", "''")
                .replace("§", "S").replace("₁", "1").replace("₂", "2").replace("₃", "3").replace("ⁿ", "^n")
                .replace("Σ", "sum").replace("√½", "sqrt(1/2)")
            )
            text = text.encode("ascii", "replace").decode("ascii")
        print(text, file=self.s)

    def section(self, num: str, title: str) -> None:
        self.current = num
        self._p()
        self._p(self._c("1", f"§{num}  {title}"))
        self._p(self._c("2", "─" * min(72, len(title) + 6)))

    def say(self, text: str) -> None:
        self._p(f"  {text}" if text else "")

    def check(self, label: str, computed, expected: Sequence[str], *, kind: str = "vec",
              notes: str | None = None, erratum: str | None = None) -> bool:
        """Print one example and record whether it matches ERRATA's value."""
        vals = [float(v) for v in np.ravel(np.asarray(computed, dtype=float))]
        if len(vals) != len(expected):
            ok = False
        else:
            ok = all(agrees(c, e) for c, e in zip(vals, expected))
        d = _dec(expected)
        mark = self._c("32", "✓") if ok else self._c("31;1", "✗")
        self._p(f"  {label}")
        if notes is not None:
            self._p(f"      the notes print   {notes}")
        shown = _show(kind, vals, d) if len(vals) == len(expected) else str(vals)
        self._p(f"      rotkit computes   {shown}   {mark}")
        if not ok:
            self._p(self._c("31", f"      expected          {_show(kind, [float(e) for e in expected], d)}"))
            self.failed.append(f"§{self.current} {label}")
        else:
            self.passed += 1
        if erratum:
            self._p(self._c("33", f"      erratum: {erratum}"))
        return ok

    def matrix(self, label: str, m, d: int = 0) -> None:
        self._p(f"  {label}")
        rows = [[_num(x, d).replace("-", "−") for x in row] for row in np.asarray(m)]
        w = max(len(c) for r in rows for c in r)
        for r in rows:
            self._p("      [" + "  ".join(c.rjust(w) for c in r) + "]")


# ============================================================== the sections


def _s2(t: _Tour, rk) -> None:
    t.section("2", "2D complex rotations: multiplying by i turns 90°")
    t.say("Start at 3 + 2i and multiply by i four times (Rotation2D.from_complex(1j)).")
    by_i = rk.Rotation2D.from_complex(1j)
    z = 3 + 2j
    for want in (("-2", "3"), ("-3", "-2"), ("2", "-3"), ("3", "2")):
        w = by_i.apply(z)
        t.check(f"i·({_alg([z.real, z.imag], 0, ('', 'i'))})", [w.real, w.imag], want, kind="complex",
                notes=_alg([float(want[0]), float(want[1])], 0, ("", "i")))
        z = w
    t.say("Back where we started: each multiplication by i is a quarter turn counter-clockwise.")


def _s3(t: _Tour, rk) -> None:
    t.section("3", "Rotating by arbitrary angles")
    t.say("(cos θ + i sin θ)(a + bi) = (a cos θ − b sin θ) + (a sin θ + b cos θ)i, the same as R(θ)·[a, b].")
    r = rk.Rotation2D.from_angle(30, degrees=True)
    w = r.apply(2 - 2j)
    t.check("(2 − 2i) turned 30° (complex product)", [w.real, w.imag], ["2.7320508", "-0.7320508"], kind="complex",
            notes="(2.74, −.74i)",
            erratum="the notes print (2.74, −0.74); the exact value is 2.7320508 − 0.7320508i "
            "because the notes rounded cos 30° to .87 (it is 0.8660254)")
    t.check("R(30°)·[2, −2] (the 2×2 matrix)", r.as_matrix() @ np.array([2.0, -2.0]), ["2.7320508", "-0.7320508"],
            erratum="the notes' expansion of the product is garbled; the matrix product is the same rotation")


def _s4(t: _Tour, rk) -> None:
    t.section("4", "e^{iθ} = cos θ + i sin θ")
    t.say("e^{iθ} = Σ (iθ)ⁿ/n! = cos θ + i sin θ (the notes' Taylor series is garbled). For θ = 30°:")
    c = rk.Rotation2D.from_angle(30, degrees=True).as_complex()
    t.check("Rotation2D.from_angle(30°) as a complex number", [c.real, c.imag], ["0.8660254", "0.5000000"], kind="complex")
    e = rk.Quaternion(0, D(30)).exp()
    t.check("Quaternion(0, θ).exp(): the same series in the quaternions", [e.w, e.x], ["0.8660254", "0.5000000"],
            kind="complex", erratum="the notes' series is garbled; e^{iθ} = Σ (iθ)ⁿ/n! = cos θ + i sin θ")


def _s5(t: _Tour, rk) -> None:
    t.section("5", "Matrices for complex numbers")
    m = rk.complex_matrix(1j)
    t.matrix("i as a matrix, complex_matrix(1j):", m)
    t.check("i·i as matrices (the entries of complex_matrix(1j) @ complex_matrix(1j))", m @ m, ["-1", "0", "0", "-1"],
            notes="−1·I", erratum="the notes say \"prove this by showing i² = 1\"; i² = −1, and the matrix product "
            "they show, −I, is right")
    z = rk.Rotation2D.from_angle(80, degrees=True).as_complex()
    w = rk.complex_matrix(z) @ np.array([-1.14, 2.5])
    t.check("(−1.14 + 2.5i) turned 80° with complex matrices", w, ["-2.6599783", "-0.6885604"], kind="complex",
            notes="(−2.64, −.69)",
            erratum="the notes print (−2.64, −0.69); the exact value is −2.6599783 − 0.6885604i "
            "because the notes' arithmetic was rounded along the way")


def _s6(t: _Tour, rk) -> None:
    t.section("6", "The complex conjugate")
    t.say("A complex number is a quaternion with no j, k part, so Quaternion does the arithmetic.")
    c = rk.Quaternion(35.3, 2.718)
    p = c * c.conj()
    t.check("(35.3 + 2.718i)(35.3 − 2.718i)", [p.w, p.x], ["1253.477524", "0.000000"], kind="complex",
            notes="1253.48 (correct to the digits shown)")


def _s7(t: _Tour, rk) -> None:
    Q = rk.Quaternion
    t.section("7", "Quaternions: i² = j² = k² = ijk = −1")
    i, j, k, one = Q.i, Q.j, Q.k, Q.one
    table = {"i": i, "j": j, "k": k}
    want = {  # the notes' multiplication table, row times column
        ("i", "i"): "-1", ("i", "j"): "k", ("i", "k"): "-j",
        ("j", "i"): "-k", ("j", "j"): "-1", ("j", "k"): "i",
        ("k", "i"): "j", ("k", "j"): "-i", ("k", "k"): "-1",
    }
    unit = {"1": one, "i": i, "j": j, "k": k}
    for (a, b), w in want.items():
        sign = -1.0 if w.startswith("-") else 1.0
        ref = (unit[w.lstrip("-")] * sign).wxyz
        t.check(f"{a}·{b} = {w.replace('-', '−')}", (table[a] * table[b]).wxyz, [f"{x:.0f}" for x in ref], kind="quat")
    t.check("i·j·k", (i * j * k).wxyz, ["-1", "0", "0", "0"], kind="quat")

    t.section("7.1", "Quaternion representations")
    q = Q(1, 2, 3, 4)
    t.say(f"algebraic: {q}    ordered set (a, b, c, d) = (scalar, i, j, k): {tuple(float(x) for x in q.wxyz)}")
    t.say("erratum: the notes write the ordered set as (scalar, i, k); it is (scalar, i, j, k).")

    t.section("7.2", "Quaternion multiplication")
    q1, q2 = Q(1, 2, 3, 4), Q(0, 5, 6, 0)
    t.check("q₁q₂ = (1, 2, 3, 4)(0, 5, 6, 0)", (q1 * q2).wxyz, ["-28", "-19", "26", "-3"], kind="quat",
            notes="(−28, −19, 26, −3)",
            erratum="the term-by-term expansion has typos (ckhj, −bkj, dfj, −dgi, −dhi); the ordered-set result is right")
    pv = Q(0, 2, 3, 4) * Q(0, 5, 6, 0)  # pure quaternions: v₁v₂ = (−v₁·v₂, v₁ × v₂)
    t.check("v₁ × v₂ (the vector part of the pure product v₁v₂)", pv.vector, ["-24", "20", "-3"], notes="(−24, 20, −3)")
    t.check("v₁ · v₂ (minus its scalar part)", [-pv.w], ["28"], kind="real")
    t.check("q₂q₁ ≠ q₁q₂ (not commutative)", (q2 * q1).wxyz, ["-28", "29", "-14", "3"], kind="quat")
    q3 = Q(3, -7, 2, -2)
    diff = ((q1 * q2) * q3 - q1 * (q2 * q3)).wxyz
    t.check("(q₁q₂)q₃ − q₁(q₂q₃) (associative)", diff, ["0", "0", "0", "0"], kind="quat")


def _s8(t: _Tour, rk) -> None:
    Q = rk.Quaternion
    t.section("8", "Matrix representation for quaternions")
    q1, q2 = Q(3, -7, 2, -2), Q(-23, 0, 24, 8)
    L = q1.left_matrix()
    t.matrix("L(3, −7, 2, −2) = q1.left_matrix():", L)
    t.check("L(q₁)·(−23, 0, 24, 8)", L @ q2.wxyz, ["-101", "225", "82", "-98"], notes="(−101, 225, 82, −98)")
    t.check("the same as the product q₁q₂", (q1 * q2).wxyz, ["-101", "225", "82", "-98"], kind="quat")
    t.check("R(q₂)·q₁ (right-multiplication matrix)", q2.right_matrix() @ q1.wxyz, ["-101", "225", "82", "-98"])

    t.section("8.1", "The matrices of i, j, k")
    notes = {
        "i": [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, -1], [0, 0, 1, 0]],
        "j": [[0, 0, -1, 0], [0, 0, 0, 1], [1, 0, 0, 0], [0, -1, 0, 0]],
        "k": [[0, 0, 0, -1], [0, 0, -1, 0], [0, 1, 0, 0], [1, 0, 0, 0]],
    }
    mats = {u: getattr(Q, u).left_matrix() for u in "ijk"}
    for u in "ijk":
        t.check(f"{u}.left_matrix() equals the notes' matrix (entries)", mats[u].ravel(),
                [str(x) for x in np.ravel(notes[u])])
    minus_i = [str(x) for x in (-np.eye(4)).ravel().astype(int)]
    for name, m in (("i²", mats["i"] @ mats["i"]), ("j²", mats["j"] @ mats["j"]), ("k²", mats["k"] @ mats["k"]),
                    ("ijk", mats["i"] @ mats["j"] @ mats["k"])):
        t.check(f"{name} as 4×4 matrices = −I (entries)", m.ravel(), minus_i)


def _s9(t: _Tour, rk) -> None:
    t.section("9", "Conjugates and inverses")
    q = rk.Quaternion(-3.14, 2.718, 1.618, -0.618)
    t.check("q = (−3.14, 2.718, 1.618, −0.618): q*", q.conj().wxyz, ["-3.140", "-2.718", "-1.618", "0.618"], kind="quat",
            notes="(−3.14, −2.718, −1.618, .618)")
    qq = q * q.conj()
    t.check("qq* = |q|²", qq.wxyz, ["20.2469720", "0.0000000", "0.0000000", "0.0000000"], kind="quat",
            notes="(20.25, 0, 0, 0)",
            erratum="the notes print 20.25; the exact value is 20.2469720 because the squares were rounded")
    t.check("q⁻¹ = q*/|q|² (q.inv())", q.inv().wxyz, ["-0.15508492", "-0.13424230", "-0.07991318", "0.03052308"],
            kind="quat", notes="q*/√20.25 = q*/|q|",
            erratum="the notes print q⁻¹ = q*/|q|; the inverse is q*/|q|² because qq* = |q|², not |q|")
    t.check("check: q·q.inv()", (q * q.inv()).wxyz, ["1.0000000", "0.0000000", "0.0000000", "0.0000000"], kind="quat")
    wrong = q * (q.conj() / q.norm())
    t.check("the notes' formula instead: q·(q*/|q|)", wrong.wxyz, ["4.4997", "0.0000", "0.0000", "0.0000"], kind="quat",
            erratum="dividing by |q| as printed gives qq⁻¹ = 4.4997 (= |q|), not 1")


def _s10(t: _Tour, rk) -> None:
    Q = rk.Quaternion
    t.section("10", "Euler angles → quaternion")
    t.say("e^{θn} = cos θ + sin θ (n₁i + n₂j + n₃k); a rotation by θ about n is e^{(θ/2)n}.")
    t.say("erratum: n_z turns the xy plane (the notes say \"rotates on xz plane\").")
    want = ["0.18071281", "0.60670195", "-0.18071281", "-0.75272738"]
    notes = "0.15 + 0.6i − 0.2j − 0.76k"
    why = ("the notes print 0.15 + 0.6i − 0.2j − 0.76k; the exact value is "
           "0.18071281 + 0.60670195i − 0.18071281j − 0.75272738k because the notes' hand arithmetic went astray "
           "(intrinsic z-y′-x″, scipy's 'ZYX')")
    ez, ey, ex = Q(0, 0, 0, D(68) / 2).exp(), Q(0, 0, D(122) / 2, 0).exp(), Q(0, D(248) / 2, 0, 0).exp()
    t.check("e^{34° n_z} e^{61° n_y} e^{124° n_x} (Quaternion.exp and *)", (ez * ey * ex).wxyz, want, kind="quat",
            notes=notes)
    R = rk.Rotation.from_euler("ZYX", [68, 122, 248], degrees=True)
    t.check("Rotation.from_euler('ZYX', [68, 122, 248], degrees=True)", R.as_quat(scalar_first=True), want,
            kind="quat", erratum=why)


def _s11(t: _Tour, rk) -> None:
    Q = rk.Quaternion
    t.section("11", "Rotating vectors: v_r = q v q*")
    t.say("Example 1: turn v = (−2, 7, 2) by 40° about y (the xz plane).")
    t.say("erratum: the notes write \"n = n_x = [0 1 0]\"; the axis is n_y = (0, 1, 0).")
    q = Q(0, 0, D(40) / 2, 0).exp()
    v = Q(0, -2, 7, 2)
    qv = q * v
    t.check("q v with q = cos 20° + sin 20° j", qv.wxyz, ["-2.3941410", "-1.1953450", "6.5778483", "2.5634255"],
            kind="quat", notes="(−2.4, −1.2, 6.58, 2.56)",
            erratum="the notes round to two digits. ERRATA.md prints the j part as 6.5778484, a last-digit slip: "
            "it is 7 cos 20° = 6.5778483455… (mpmath, 30 digits), which rounds to 6.5778483")
    t.check("q v q*", (qv * q.conj()).wxyz, ["0.00000000", "-0.24651367", "7.00000000", "2.81766411"], kind="quat",
            notes="(0, −.25, 7, 2.82)")
    R = rk.Rotation.from_rotvec([0, 40, 0], degrees=True)
    t.check("Rotation.from_rotvec([0, 40, 0], degrees=True).apply([−2, 7, 2])", R.apply([-2, 7, 2]),
            ["-0.24651367", "7.00000000", "2.81766411"])

    t.say("")
    t.say("Example 2: turn v = (2, −1, 2) by 100° about z (xy plane), then 35° about y (xz plane).")
    q = Q(0, 0, D(35) / 2, 0).exp() * Q(0, 0, 0, D(100) / 2).exp()
    t.check("q = e^{17.5° n_y} e^{50° n_z}", q.wxyz, ["0.61303744", "0.23035401", "0.19328996", "0.73058957"],
            kind="quat", notes="e^{35° n_y} e^{100° n_z} = 0.613 + 0.230i + 0.193j + 0.731k",
            erratum="the notes write e^{35° n_y} e^{100° n_z}; their numbers use the half angles 17.5° and 50°, "
            "which is what makes q v q* turn by 35° and 100°")
    v = Q(0, 2, -1, 2)
    qv = q * v
    t.check("q v", qv.wxyz, ["-1.7285972", "2.3432444", "0.3874337", "0.6091409"], kind="quat",
            notes="(−1.73, 2.34, 0.39, 0.61)",
            erratum="ERRATA.md prints the k part as 0.6091410, a last-digit slip: it is 0.6091409473… "
            "(mpmath, 30 digits), which rounds to 0.6091409")
    t.check("q v q*", (qv * q.conj()).wxyz, ["0.00000000", "1.66937164", "2.14326368", "1.27264257"], kind="quat",
            notes="0 + 1.67i + 2.14j + 1.27k")
    R = rk.Rotation.from_euler("ZYX", [0, 35, 0], degrees=True) * rk.Rotation.from_euler("ZYX", [100, 0, 0], degrees=True)
    t.check("(R_y(35°) * R_z(100°)).apply([2, −1, 2])", R.apply([2, -1, 2]), ["1.66937164", "2.14326368", "1.27264257"])


def _s12(t: _Tour, rk) -> None:
    t.section("12", "Quaternion → Euler angles, → rotation matrix, and gimbal lock")
    t.say("erratum: the heading says \"to rotation matrices\" but the formula gives roll φ (x), pitch θ (y), yaw ψ (z)")
    t.say("of the z′y′x″ sequence. rotkit reads Euler angles by Bernardes & Viollet (2022), with atan2 throughout.")
    q = rk.Quaternion(0.18071281, 0.60670195, -0.18071281, -0.75272738)
    R = q.to_rotation()
    yaw, pitch, roll = R.as_euler("ZYX", degrees=True)
    t.check("(φ, θ, ψ) of the §10 quaternion", [roll, pitch, yaw], ["68.0000", "58.0000", "-112.0000"], kind="deg",
            erratum="the angles come back as (68°, 58°, −112°), not (248°, 122°, 68°): a pitch outside [−90°, 90°] is "
            "folded back, and (yaw 68°, pitch 122°, roll 248°) is the same rotation")
    same = rk.Rotation.from_euler("ZYX", [68, 122, 248], degrees=True).angle_to(
        rk.Rotation.from_euler("ZYX", [-112, 58, 68], degrees=True))
    t.check("angle between (68°, 122°, 248°) and (−112°, 58°, 68°) as rotations", [math.degrees(same)], ["0.000000"],
            kind="deg")

    t.say("")
    t.say("The notes lack the quaternion → matrix formula. For a unit q = w + xi + yj + zk:")
    t.say("  R = [[1−2(y²+z²), 2(xy−wz), 2(xz+wy)], [2(xy+wz), 1−2(x²+z²), 2(yz−wx)], [2(xz−wy), 2(yz+wx), 1−2(x²+y²)]]")
    M = rk.Rotation.from_euler("ZYX", [68, 122, 248], degrees=True).as_matrix()
    t.matrix("Rotation.from_euler('ZYX', [68, 122, 248], degrees=True).as_matrix():", M, 8)
    # Reference: scipy 1.17.1, an independent implementation, printed to 8 decimals.
    ref = ["-0.19851125", "0.05277733", "-0.97867657", "-0.49133259", "-0.86937152", "0.05277733",
           "-0.84804810", "0.49133259", "0.19851125"]
    t.check("its entries agree with scipy's (row by row)", M.ravel(), ref)

    t.say("")
    t.say("θ = asin(2(q_w q_y − q_x q_z)) loses accuracy near ±90° and fails when rounding pushes the argument")
    t.say("past ±1. A quarter turn about y, q = (√½, 0, √½, 0) in float64:")
    s = 2 ** -0.5
    arg = 2 * (s * s - 0.0 * 0.0)  # the notes' asin argument, on purpose: it rounds to just above 1
    try:
        asin_txt = f"{math.degrees(math.asin(arg)):.6f}°"
    except ValueError:
        asin_txt = "math domain error (NaN in NumPy)"
    t.say(f"  the asin argument is {arg!r}; asin gives {asin_txt}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ang = rk.Rotation.from_quat([s, 0, s, 0], scalar_first=True).as_euler("ZYX", degrees=True)
    t.check("rotkit's pitch for it (atan2 form)", [ang[1]], ["90.000000"], kind="deg",
            erratum="the notes' asin form fails here; the atan2 form (Bernardes & Viollet 2022) stays accurate")

    t.say("")
    t.say("Gimbal lock (§1 says quaternions \"solve\" it): composing and interpolating quaternions has no")
    t.say("singularity, but reading Euler angles back still does. At pitch ±90° the yaw and roll axes line up,")
    t.say("so only yaw − roll is determined: (30°, 90°, 20°) and (40°, 90°, 30°) are the same rotation.")
    a = rk.Rotation.from_euler("ZYX", [30, 90, 20], degrees=True)
    b = rk.Rotation.from_euler("ZYX", [40, 90, 30], degrees=True)
    t.check("angle between them", [math.degrees(a.angle_to(b))], ["0.000000"], kind="deg")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        back = a.as_euler("ZYX", degrees=True)
    warned = any(issubclass(w.category, rk.GimbalLockWarning) for w in caught)
    t.say(f"as_euler('ZYX') {'raises a GimbalLockWarning' if warned else 'did NOT warn'} and sets the third angle to 0:")
    t.check("as_euler at gimbal lock (ψ, θ, φ)", back, ["10.000000", "90.000000", "0.000000"], kind="deg")
    if not warned:
        t.failed.append("§12 as_euler at gimbal lock did not raise GimbalLockWarning")
    mid = a.slerp(b, 0.5)
    t.check("slerp halfway between them stays put (angle to either end)", [math.degrees(mid.angle_to(a))],
            ["0.000000"], kind="deg")
    t.say("erratum: \"quaternions solve gimbal lock\" — they avoid it while you compose and interpolate;")
    t.say("converting to Euler angles still meets it at pitch ±90°, and the library has to handle that case.")


SECTIONS = {2: [_s2], 3: [_s3], 4: [_s4], 5: [_s5], 6: [_s6], 7: [_s7], 8: [_s8], 9: [_s9], 10: [_s10],
            11: [_s11], 12: [_s12]}


def run(section: int | None = None, color: str = "auto", stream=None) -> int:
    """Print the tour; return 0 if every example matches ERRATA.md's value, else 1."""
    s = sys.stdout if stream is None else stream
    use_color = color == "always" or (
        color == "auto" and hasattr(s, "isatty") and s.isatty() and "NO_COLOR" not in os.environ
    )
    t = _Tour(s, use_color)
    if section is not None and section not in SECTIONS:
        raise OutOfRangeError(f"section must be one of {min(SECTIONS)}..{max(SECTIONS)}, got {section}")
    t._p(t._c("1", "rotkit tour: the notes \"Complex and Quaternions\", every worked example computed live"))
    t._p("Each example shows what the notes print, what rotkit computes, and ERRATA.md's correction where it applies.")
    t._p("✓ means rotkit agrees with the corrected value to the digits shown.")
    for num, fns in SECTIONS.items():
        if section is None or num == section:
            for fn in fns:
                fn(t, rk)
    t._p()
    total = t.passed + len(t.failed)
    if t.failed:
        t._p(t._c("31;1", f"{len(t.failed)} of {total} examples do NOT match the corrected values:"))
        for f in t.failed:
            t._p(f"  {f}")
        return 1
    t._p(t._c("32;1", f"All {total} examples match the corrected values (ERRATA.md)."))
    return 0
