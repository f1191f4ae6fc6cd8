"""Accuracy of rotkit and scipy against an mpmath reference at 50 digits, in one run.

`make accuracy` runs this and writes docs/accuracy.md. tests/test_accuracy.py imports
the same machinery on a smaller fixed sample and asserts the targets of issue 7.

Every conversion is measured in both directions (quat, matrix, rotvec, Euler in all 24
conventions, MRP), plus apply, compose and slerp, in float64 and float32, on these
input sets: uniform random rotations; angles 1e-15..1e-3 rad; angles within 1e-12..1e-3
of π; middle Euler angle within 1e-15..1e-3 of the gimbal lock; matrices perturbed off
orthogonality by 1e-12..1e-3, and by 1e-16..1e-12 (reference: the mpmath polar factor); quaternions with
norms 1e-150 and 1e150.

Errors are in units of the output dtype's machine epsilon:
- quaternions: max |q − ±q_ref| over components (the sign that fits), so q and −q agree;
- Euler angles: compared as rotations (non-unique at the lock): the quaternion distance
  between the mpmath rotation of the returned angles and the exact input rotation;
- matrices: max |M − M_ref|; vectors (apply, rotvec, mrp): |x − x_ref| / |x_ref|
  (absolute when x_ref is 0, or for apply, relative to |v|).
The reference for a reader (as_*) is computed from the float quaternion both libraries
were given (normalized in mpmath), so the input rounding is charged to both alike.
scipy computes float32 input in float64; its float32 results are rounded to float32
(what a float32 user keeps), so in float32 scipy is a float64 code path.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import mpmath as mp
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import rotkit as rk  # noqa: E402
from scipy.spatial.transform import Rotation as SR  # noqa: E402

mp.mp.dps = 50

TB = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
PROPER = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = [s for base in TB + PROPER for s in (base, base.lower())]
AX = {"x": 0, "y": 1, "z": 2}

# ============================================================ mpmath reference (w, x, y, z)


def m_normalize(q):
    n = mp.sqrt(sum(c * c for c in q))
    return [c / n for c in q]


def m_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]


def m_conj(q):
    return [q[0], -q[1], -q[2], -q[3]]


def m_matrix(q):
    w, x, y, z = m_normalize(q)
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]


def m_quat_of_orthogonal(m):
    """Quaternion of an exactly orthogonal mp matrix (largest-component branch)."""
    tr = m[0][0] + m[1][1] + m[2][2]
    cands = [1 + tr, 1 + 2 * m[0][0] - tr, 1 + 2 * m[1][1] - tr, 1 + 2 * m[2][2] - tr]
    i = max(range(4), key=lambda k: cands[k])
    if i == 0:
        q = [1 + tr, m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]]
    elif i == 1:
        q = [m[2][1] - m[1][2], cands[1], m[0][1] + m[1][0], m[0][2] + m[2][0]]
    elif i == 2:
        q = [m[0][2] - m[2][0], m[0][1] + m[1][0], cands[2], m[1][2] + m[2][1]]
    else:
        q = [m[1][0] - m[0][1], m[0][2] + m[2][0], m[1][2] + m[2][1], cands[3]]
    return m_normalize(q)


def m_polar(m):
    """The orthogonal polar factor by Newton's iteration X <- (X + X^-T)/2 at 50 digits."""
    x = mp.matrix(m)
    for _ in range(60):
        nxt = (x + (x ** -1).T) / 2
        if mp.mnorm(nxt - x, 1) < mp.mpf(10) ** -45:
            x = nxt
            break
        x = nxt
    return [[x[i, j] for j in range(3)] for i in range(3)]


def m_canonical(q):
    return q if q[0] > 0 or (q[0] == 0 and next((c for c in q[1:] if c != 0), 1) > 0) else [-c for c in q]


def m_rotvec(q):
    w, x, y, z = m_canonical(m_normalize(q))
    n = mp.sqrt(x * x + y * y + z * z)
    if n == 0:
        return [mp.mpf(0)] * 3
    s = 2 * mp.atan2(n, w) / n
    return [s * x, s * y, s * z]


def m_from_rotvec(v):
    th = mp.sqrt(sum(c * c for c in v))
    if th == 0:
        return [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    s = mp.sin(th / 2) / th
    return [mp.cos(th / 2), s * v[0], s * v[1], s * v[2]]


def m_mrp(q):
    w, x, y, z = m_canonical(m_normalize(q))
    return [x / (1 + w), y / (1 + w), z / (1 + w)]


def m_from_mrp(p):
    s = sum(c * c for c in p)
    return [(1 - s) / (1 + s)] + [2 * c / (1 + s) for c in p]


def m_elem(axis, a):
    q = [mp.cos(a / 2), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    q[1 + axis] = mp.sin(a / 2)
    return q


def m_from_euler(seq, angles):
    q = [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    intrinsic = seq.isupper()
    for c, a in zip(seq.lower(), angles):
        e = m_elem(AX[c], a)
        q = m_mul(q, e) if intrinsic else m_mul(e, q)
    return q


def m_as_euler(seq, q):
    """Euler angles of q in mp, only to make from_euler inputs: scipy's float64 angles as a
    start, refined by Gauss-Newton on from_euler(angles) = q at 50 digits."""
    import warnings

    with warnings.catch_warnings():  # a start point only; the lock warning does not matter
        warnings.simplefilter("ignore")
        ang = SR.from_quat([float(q[1]), float(q[2]), float(q[3]), float(q[0])]).as_euler(seq)
    ang = [mp.mpf(float(a)) for a in ang]
    for _ in range(30):  # Newton refinement of from_euler(ang) = q in mp
        qq = m_from_euler(seq, ang)
        if m_dot(qq, q) < 0:
            qq = [-c for c in qq]
        r = [qq[t] - q[t] for t in range(4)]
        if max(abs(c) for c in r) < mp.mpf(10) ** -40:
            break
        h = mp.mpf(10) ** -25
        J = mp.matrix(4, 3)
        for col in range(3):
            a2 = list(ang)
            a2[col] += h
            q2 = m_from_euler(seq, a2)
            if m_dot(q2, q) < 0:
                q2 = [-c for c in q2]
            for t in range(4):
                J[t, col] = (q2[t] - qq[t]) / h
        try:
            d = mp.lu_solve(J.T * J, J.T * mp.matrix(r))
        except ZeroDivisionError:
            break
        ang = [ang[c] - d[c] for c in range(3)]
    return ang


def m_dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def m_apply(q, v):
    p = m_mul(m_mul(m_normalize(q), [mp.mpf(0)] + list(v)), m_conj(m_normalize(q)))
    return p[1:]


def m_slerp(a, b, t):
    a, b = m_normalize(a), m_normalize(b)
    d = m_mul(m_conj(a), b)
    d = m_canonical(d)
    n = mp.sqrt(d[1] ** 2 + d[2] ** 2 + d[3] ** 2)
    if n == 0:
        return a
    half = mp.atan2(n, d[0])
    s = mp.sin(t * half) / n
    p = [mp.cos(t * half), s * d[1], s * d[2], s * d[3]]
    return m_mul(a, p)


# ============================================================ error measures


def mpv(a):
    return [mp.mpf(float(x)) for x in np.ravel(a)]


def err_quat(q_wxyz, ref, eps):
    """max |q - ±ref| / eps, sign chosen to fit."""
    q = mpv(q_wxyz)
    e1 = max(abs(a - b) for a, b in zip(q, ref))
    e2 = max(abs(a + b) for a, b in zip(q, ref))
    return float(min(e1, e2) / eps)


def err_mat(m, ref, eps):
    mm = mpv(m)
    return float(max(abs(mm[3 * i + j] - ref[i][j]) for i in range(3) for j in range(3)) / eps)


def err_vec(v, ref, eps, scale=None):
    vv = mpv(v)
    d = mp.sqrt(sum((a - b) ** 2 for a, b in zip(vv, ref)))
    s = scale if scale is not None else mp.sqrt(sum(b * b for b in ref))
    return float(d / (s if s != 0 else 1) / eps)


# ============================================================ input sets (float64 quaternions, w x y z)


def rand_axis(g, n):
    a = g.normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def quats_from_angles(g, ang):
    n = rand_axis(g, len(ang))
    return np.concatenate([np.cos(ang / 2)[:, None], np.sin(ang / 2)[:, None] * n], axis=1)


def make_sets(n, seed=7):
    g = np.random.default_rng(seed)
    q = g.normal(size=(n, 4))
    sets = {"random": q / np.linalg.norm(q, axis=1, keepdims=True)}
    sets["small angle"] = quats_from_angles(g, 10 ** g.uniform(-15, -3, n))
    sets["near pi"] = quats_from_angles(g, np.pi - 10 ** g.uniform(-12, -3, n))
    return sets


def gimbal_angles(g, seq, n):
    """Angles for `seq` whose middle angle is 1e-15..1e-3 from a lock."""
    d = 10 ** g.uniform(-15, -3, n) * g.choice([-1, 1], n)
    if seq[0].lower() == seq[2].lower():
        lock = g.choice([0.0, np.pi], n)
        mid = np.where(lock == 0, np.abs(d), np.pi - np.abs(d))
    else:
        mid = g.choice([-1, 1], n) * (np.pi / 2 - np.abs(d))
    return np.stack([g.uniform(-np.pi, np.pi, n), mid, g.uniform(-np.pi, np.pi, n)], axis=1)


def gimbal_quats(g, seq, n):
    a = gimbal_angles(g, seq, n)
    return np.array([[float(c) for c in m_from_euler(seq, [mp.mpf(float(x)) for x in row])] for row in a])


def to_xyzw(q):
    return np.ascontiguousarray(q[..., [1, 2, 3, 0]])


def wxyz(q):
    return q[..., [3, 0, 1, 2]]


# ============================================================ one measurement


class Cell:
    def __init__(self):
        self.e = {("rotkit", "f64"): [], ("scipy", "f64"): [], ("rotkit", "f32"): [], ("scipy", "f32"): []}
        self.worst = {}

    def add(self, lib, dt, errs, tag=None):
        self.e[(lib, dt)].extend(errs)
        if tag is not None and errs:
            w = max(errs)
            if w >= self.worst.get((lib, dt), (-1, None))[0]:
                self.worst[(lib, dt)] = (w, tag)

    def stats(self, lib, dt):
        a = np.array(self.e[(lib, dt)], dtype=float)
        return (float(a.max()), float(np.median(a))) if a.size else (float("nan"), float("nan"))


DT = {"f64": np.float64, "f32": np.float32}
EPS = {"f64": mp.mpf(2) ** -52, "f32": mp.mpf(2) ** -23}


def libs(q_wxyz, dt):
    """(name, rotation) for both libraries, each built by its own `from_quat` from the same
    float quaternions (so each normalizes them its own way, as a user's code would).
    The readers assume a unit quaternion; an earlier version gave rotkit the raw input
    (`normalize=False`) and scipy a normalized one, which charged rotkit alone with the
    input's norm error."""
    x = to_xyzw(q_wxyz).astype(DT[dt])
    return [("rotkit", rk.Rotation.from_quat(x)), ("scipy", SR.from_quat(x.astype(np.float64)))]


def out(a, dt):
    return np.asarray(a).astype(DT[dt])


def measure(sets, n_euler, seed=11, ops=None):
    """Returns {(op, set): Cell}."""
    g = np.random.default_rng(seed)
    res = {}

    def cell(op, name):
        return res.setdefault((op, name), Cell())

    want = (lambda op: True) if ops is None else (lambda op: op in ops)
    for name, q64 in sets.items():
        for dt in ("f64", "f32"):
            eps = EPS[dt]
            q = q64.astype(DT[dt])  # the float input both libraries get
            mq = [m_normalize(mpv(r)) for r in q]
            n = len(q)
            R = libs(q, dt)
            # ---- readers
            if want("as_matrix"):
                ref = [m_matrix(r) for r in mq]
                for lib, r in R:
                    m = out(r.as_matrix(), dt).reshape(n, 9)
                    cell("as_matrix", name).add(lib, dt, [err_mat(m[i], ref[i], eps) for i in range(n)])
            if want("as_rotvec"):
                ref = [m_rotvec(r) for r in mq]
                for lib, r in R:
                    v = out(r.as_rotvec(), dt)
                    cell("as_rotvec", name).add(lib, dt, [err_vec(v[i], ref[i], eps) for i in range(n)])
            if want("as_mrp"):
                ref = [m_mrp(r) for r in mq]
                for lib, r in R:
                    v = out(r.as_mrp(), dt)
                    cell("as_mrp", name).add(lib, dt, [err_vec(v[i], ref[i], eps) for i in range(n)])
            # ---- constructors: input = mp value rounded to dt, reference = mp of that input
            if want("from_quat"):
                for scale in ([1.0] if name != "random" else [1.0, 1e-150, 1e150]):
                    qs = (q64 * scale).astype(DT[dt]) if dt == "f64" or scale == 1.0 else None
                    if qs is None:
                        continue  # 1e±150 is not a float32
                    ref = [m_normalize(mpv(r)) for r in qs]
                    label = name if scale == 1.0 else f"norm {scale:.0e}"
                    for lib, fn in (("rotkit", rk.Rotation.from_quat), ("scipy", SR.from_quat)):
                        got = wxyz(out(fn(to_xyzw(qs)).as_quat(), dt))
                        cell("from_quat", label).add(lib, dt, [err_quat(got[i], ref[i], eps) for i in range(n)])
            if want("from_matrix"):
                mats = np.array([[[float(c) for c in row] for row in m_matrix(r)] for r in mq]).astype(DT[dt])
                variants = [(name, mats)]
                if name == "random":
                    pert = 10 ** g.uniform(-12, -3, n)
                    noisy = (mats.astype(np.float64) + pert[:, None, None] * g.normal(size=(n, 3, 3))).astype(DT[dt])
                    variants.append(("perturbed 1e-12..1e-3", noisy))
                    # Below scipy's 1e-12 orthogonality check, where a matrix is read as
                    # is and the perturbation shows up linearly (issue 7's set stops at 1e-12).
                    pert = 10 ** g.uniform(-16, -12, n)
                    tiny = (mats.astype(np.float64) + pert[:, None, None] * g.normal(size=(n, 3, 3))).astype(DT[dt])
                    variants.append(("perturbed 1e-16..1e-12", tiny))
                for label, ms in variants:
                    ref = [m_quat_of_orthogonal(m_polar([[mp.mpf(float(c)) for c in row] for row in m])) for m in ms]
                    for lib, fn in (("rotkit", rk.Rotation.from_matrix), ("scipy", SR.from_matrix)):
                        got = wxyz(out(fn(ms).as_quat(), dt))
                        cell("from_matrix", label).add(lib, dt, [err_quat(got[i], ref[i], eps) for i in range(n)])
            if want("from_rotvec"):
                vs = np.array([[float(c) for c in m_rotvec(r)] for r in mq]).astype(DT[dt])
                ref = [m_from_rotvec(mpv(v)) for v in vs]
                for lib, fn in (("rotkit", rk.Rotation.from_rotvec), ("scipy", SR.from_rotvec)):
                    got = wxyz(out(fn(vs).as_quat(), dt))
                    cell("from_rotvec", name).add(lib, dt, [err_quat(got[i], ref[i], eps) for i in range(n)])
            if want("from_mrp"):
                ps = np.array([[float(c) for c in m_mrp(r)] for r in mq]).astype(DT[dt])
                ref = [m_from_mrp(mpv(p)) for p in ps]
                for lib, fn in (("rotkit", rk.Rotation.from_mrp), ("scipy", SR.from_mrp)):
                    got = wxyz(out(fn(ps).as_quat(), dt))
                    cell("from_mrp", name).add(lib, dt, [err_quat(got[i], ref[i], eps) for i in range(n)])
            # ---- operations
            if want("apply"):
                v = g.normal(size=(n, 3)).astype(DT[dt])
                ref = [m_apply(mq[i], mpv(v[i])) for i in range(n)]
                for lib, r in R:
                    got = out(r.apply(v if lib == "rotkit" else v.astype(np.float64)), dt)
                    cell("apply", name).add(
                        lib, dt, [err_vec(got[i], ref[i], eps, mp.sqrt(sum(c * c for c in mpv(v[i])))) for i in range(n)]
                    )
            if want("compose"):
                q2 = make_sets(n, seed=int(g.integers(1 << 30)))["random"].astype(DT[dt])
                mq2 = [m_normalize(mpv(r)) for r in q2]
                ref = [m_mul(mq[i], mq2[i]) for i in range(n)]
                R2 = dict(libs(q2, dt))
                for lib, r in R:
                    got = wxyz(out((r * R2[lib]).as_quat(), dt))
                    cell("compose", name).add(lib, dt, [err_quat(got[i], ref[i], eps) for i in range(n)])
            if want("slerp"):
                # from a random rotation a to b = a·q (q from this set), at random t
                a = make_sets(n, seed=int(g.integers(1 << 30)))["random"]
                b = np.array([[float(c) for c in m_mul(mpv(a[i]), mq[i])] for i in range(n)]).astype(DT[dt])
                a = a.astype(DT[dt])
                t = g.uniform(0, 1, n).astype(DT[dt])
                ref = [m_slerp(mpv(a[i]), mpv(b[i]), mp.mpf(float(t[i]))) for i in range(n)]
                ra, rb = dict(libs(a, dt)), dict(libs(b, dt))
                got = wxyz(out(ra["rotkit"].slerp(rb["rotkit"], t).as_quat(), dt))
                cell("slerp", name).add("rotkit", dt, [err_quat(got[i], ref[i], eps) for i in range(n)])
                # scipy's Slerp is a·exp(t·log(a⁻¹b)) through rotation vectors; vectorized here.
                sa, sb = ra["scipy"], rb["scipy"]
                sg = sa * SR.from_rotvec(t.astype(np.float64)[:, None] * (sa.inv() * sb).as_rotvec())
                got = wxyz(out(sg.as_quat(), dt))
                cell("slerp", name).add("scipy", dt, [err_quat(got[i], ref[i], eps) for i in range(n)])
            # ---- Euler, all 24 conventions
            if want("as_euler") or want("from_euler") or want("euler round trip"):
                ne = min(n_euler, n)
                for seq in SEQS:
                    if name == "random":
                        qsets = [("random", q[:ne])]
                    elif name == "small angle":
                        qsets = [("small angle", q[:ne]), ("gimbal lock", gimbal_quats(g, seq, ne).astype(DT[dt]))]
                    else:
                        qsets = [(name, q[:ne])]
                    for label, qe in qsets:
                        mqe = [m_normalize(mpv(r)) for r in qe]
                        Re = libs(qe, dt)
                        for lib, r in Re:
                            with np.errstate(all="ignore"):
                                import warnings

                                with warnings.catch_warnings():
                                    warnings.simplefilter("ignore")
                                    ang = out(r.as_euler(seq), dt)
                                    back = (rk.Rotation if lib == "rotkit" else SR).from_euler(seq, ang if lib == "rotkit" else ang.astype(np.float64))
                            if want("as_euler"):
                                errs = [err_quat(m_from_euler(seq, mpv(ang[i])), mqe[i], eps) for i in range(ne)]
                                cell("as_euler (24 seqs)", label).add(lib, dt, errs, seq)
                            if want("euler round trip"):
                                bq = wxyz(out(back.as_quat(), dt))
                                errs = [err_quat(bq[i], mqe[i], eps) for i in range(ne)]
                                cell("euler round trip", label).add(lib, dt, errs, seq)
                        if want("from_euler"):
                            angs = np.array([[float(c) for c in m_as_euler(seq, r)] for r in mqe]).astype(DT[dt])
                            ref = [m_from_euler(seq, mpv(a)) for a in angs]
                            for lib, fn in (("rotkit", rk.Rotation.from_euler), ("scipy", SR.from_euler)):
                                got = wxyz(out(fn(seq, angs if lib == "rotkit" else angs.astype(np.float64)).as_quat(), dt))
                                cell("from_euler (24 seqs)", label).add(lib, dt, [err_quat(got[i], ref[i], eps) for i in range(ne)], seq)
    return res


def fmt(x):
    return "—" if x != x else (f"{x:.2g}" if x < 100 else f"{x:.3g}")


def report(res, n, n_euler, secs):
    lines = [
        "# Accuracy: rotkit and scipy against mpmath (50 digits)",
        "",
        f"Written by `make accuracy` (benchmarks/accuracy.py): {n} samples per input set "
        f"({n_euler} per set and convention for Euler), scipy {__import__('scipy').__version__}, "
        f"numpy {np.__version__}, in {secs:.0f} s.",
        "",
        "Errors are max / median in units of the output dtype's machine epsilon "
        "(2.2e-16 for float64, 1.2e-7 for float32). Quaternions are compared up to sign; "
        "Euler angles are compared as rotations (the quaternion of the returned angles against "
        "the exact input). scipy computes float32 input in float64; its results are rounded to float32. "
        "See the docstring of benchmarks/accuracy.py for the exact measures. "
        "**bold**: rotkit's max error is above scipy's in that cell.",
        "",
        "| operation | input set | rotkit f64 | scipy f64 | rotkit f32 | scipy f32 | worst seq (rotkit f64) |",
        "|---|---|---|---|---|---|---|",
    ]
    for (op, name), c in res.items():
        cells = []
        for dt in ("f64", "f32"):
            rm, rmed = c.stats("rotkit", dt)
            sm, smed = c.stats("scipy", dt)
            bad = rm > sm and rm == rm and sm == sm
            r = f"{fmt(rm)} / {fmt(rmed)}"
            cells += [f"**{r}**" if bad else r, f"{fmt(sm)} / {fmt(smed)}"]
        w = c.worst.get(("rotkit", "f64"), (None, ""))[1]
        lines.append(f"| {op} | {name} | " + " | ".join(cells) + f" | {w} |")
    lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=300, help="samples per input set")
    ap.add_argument("--n-euler", type=int, default=24, help="samples per set and Euler convention")
    ap.add_argument("--n-large", type=int, default=100_000, help="samples per cell of the 80-bit table")
    ap.add_argument("-o", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "accuracy.md"))
    a = ap.parse_args()
    t0 = time.time()
    res = measure(make_sets(a.n), a.n_euler)
    text = report(res, a.n, a.n_euler, time.time() - t0)
    import accuracy_large  # noqa: E402  (benchmarks/, next to this file)

    if accuracy_large.available():
        t1 = time.time()
        text += accuracy_large.report(accuracy_large.measure(a.n_large), a.n_large, time.time() - t1)
    os.makedirs(os.path.dirname(os.path.abspath(a.o)), exist_ok=True)
    with open(a.o, "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
