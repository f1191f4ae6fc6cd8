"""Large-sample accuracy of rotkit and scipy against an 80-bit (x87 long double) reference.

benchmarks/accuracy.py measures against mpmath at 50 digits, which allows a few hundred
samples per cell; the max error over so few samples moves by tenths of an eps from one
draw to the next, so "rotkit's max is no worse than scipy's" is then a coin toss between
two libraries that round about equally. Here each cell has 10⁵ samples, and the
reference is numpy's longdouble (64-bit significand: 2^-11 of a float64 eps, far below
what is measured), so the maxima settle to a few hundredths of an eps.

The measures are those of accuracy.py: quaternions max |q ∓ q_ref| (sign fitted),
matrices max |M − M_ref|, apply |Mv − (Mv)_ref| / |v|, rotation vectors relative,
Euler angles as the rotation they give against the exact input. In units of the output
dtype's epsilon. `accuracy.py` appends this table to docs/accuracy.md.
"""

from __future__ import annotations

import warnings

import numpy as np
from scipy.spatial.transform import Rotation as SR

import rotkit as rk

L = np.longdouble
EPS = {"f64": L(2.0) ** -52, "f32": L(2.0) ** -23}
DT = {"f64": np.float64, "f32": np.float32}
TB = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
PROPER = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = [s for base in TB + PROPER for s in (base, base.lower())]


def available() -> bool:
    return np.finfo(L).nmant >= 63


# ------------------------------------------------------------------ reference (xyzw, long double)
def unit(q):
    q = q.astype(L)
    return q / np.sqrt((q * q).sum(-1))[..., None]


def mul(a, b):
    x1, y1, z1, w1 = np.moveaxis(a, -1, 0)
    x2, y2, z2, w2 = np.moveaxis(b, -1, 0)
    return np.stack([w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2], -1)


def matrix(q):
    x, y, z, w = np.moveaxis(unit(q), -1, 0)
    return np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                     2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                     2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1).reshape(q.shape[:-1] + (3, 3))


def quat_of_matrix(m):
    """Quaternion of orthogonal long-double matrices, from the largest of w, x, y, z."""
    tr = m[:, 0, 0] + m[:, 1, 1] + m[:, 2, 2]
    c = np.stack([1 + tr, 1 + 2 * m[:, 0, 0] - tr, 1 + 2 * m[:, 1, 1] - tr, 1 + 2 * m[:, 2, 2] - tr], 1)
    k = np.argmax(c, 1)
    q = np.empty((len(m), 4), dtype=L)
    d = lambda i, j: m[:, i, j]  # noqa: E731
    cand = {
        0: [d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1), c[:, 0]],
        1: [c[:, 1], d(0, 1) + d(1, 0), d(0, 2) + d(2, 0), d(2, 1) - d(1, 2)],
        2: [d(0, 1) + d(1, 0), c[:, 2], d(1, 2) + d(2, 1), d(0, 2) - d(2, 0)],
        3: [d(0, 2) + d(2, 0), d(1, 2) + d(2, 1), c[:, 3], d(1, 0) - d(0, 1)],
    }
    for i, comps in cand.items():
        sel = k == i
        q[sel] = np.stack([x[sel] for x in comps], 1)
    return unit(q)


def polar(m):
    """Orthogonal polar factor by Newton–Schulz in long double (inputs near orthogonal)."""
    x = m.astype(L)
    eye = np.eye(3, dtype=L)
    for _ in range(6):
        x = x @ (3 * eye - np.swapaxes(x, -1, -2) @ x) / 2
    return x


def from_euler(seq, ang):
    ang = ang.astype(L)
    r = np.zeros(ang.shape[:-1] + (4,), dtype=L)
    r[..., 3] = 1
    for i, ax in enumerate(seq.lower()):
        e = np.zeros_like(r)
        e[..., 3] = np.cos(ang[..., i] / 2)
        e[..., "xyz".index(ax)] = np.sin(ang[..., i] / 2)
        r = mul(r, e) if seq.isupper() else mul(e, r)
    return r


def rotvec(q):
    q = unit(q)
    q = np.where((q[:, 3] < 0)[:, None], -q, q)
    n = np.sqrt((q[:, :3] ** 2).sum(1))
    s = np.where(n > 0, 2 * np.arctan2(n, q[:, 3]) / np.where(n > 0, n, 1), 2)
    return q[:, :3] * s[:, None]


def from_rotvec(v):
    v = v.astype(L)
    th = np.sqrt((v * v).sum(1))
    s = np.where(th > 0, np.sin(th / 2) / np.where(th > 0, th, 1), L(0.5))
    return np.concatenate([v * s[:, None], np.cos(th / 2)[:, None]], 1)


def slerp(a, b, t):
    a, b = unit(a), unit(b)
    d = mul(a * [-1, -1, -1, 1], b)
    d = np.where((d[:, 3] < 0)[:, None], -d, d)
    n = np.sqrt((d[:, :3] ** 2).sum(1))
    half = np.arctan2(n, d[:, 3])
    s = np.where(n > 0, np.sin(t * half) / np.where(n > 0, n, 1), t)
    return mul(a, np.concatenate([d[:, :3] * s[:, None], np.cos(t * half)[:, None]], 1))


# ------------------------------------------------------------------ measures
def e_quat(q, ref, eps):
    q = q.astype(L)
    return np.minimum(np.abs(q - ref).max(-1), np.abs(q + ref).max(-1)) / eps


def e_mat(m, ref, eps):
    return np.abs(m.astype(L) - ref).reshape(len(m), -1).max(-1) / eps


def e_vec(v, ref, eps, scale=None):
    d = np.sqrt(((v.astype(L) - ref) ** 2).sum(-1))
    s = np.sqrt((ref * ref).sum(-1)) if scale is None else scale
    return d / np.where(s > 0, s, 1) / eps


# ------------------------------------------------------------------ inputs (float64 xyzw)
def sets(n, g):
    def around(ang):
        ax = g.normal(size=(n, 3))
        ax /= np.linalg.norm(ax, axis=1, keepdims=True)
        return np.concatenate([np.sin(ang / 2)[:, None] * ax, np.cos(ang / 2)[:, None]], 1)

    q = g.normal(size=(n, 4))
    return {
        "random": q / np.linalg.norm(q, axis=1, keepdims=True),
        "small angle": around(10 ** g.uniform(-15, -3, n)),
        "near pi": around(np.pi - 10 ** g.uniform(-12, -3, n)),
    }


def measure(n=100_000, seed=23, euler_every=4):
    """{(op, set): {(lib, dt): (max, p99.99)}}. Euler: every `euler_every`-th sample per sequence."""
    g = np.random.default_rng(seed)
    res = {}

    def add(op, name, lib, dt, e):
        e = np.asarray(e, dtype=L)
        res.setdefault((op, name), {})[(lib, dt)] = (float(e.max()), float(np.quantile(e.astype(float), 0.9999)))

    for name, q64 in sets(n, g).items():
        other = sets(n, g)[name]
        v64 = g.normal(size=(n, 3))
        t64 = g.uniform(size=n)
        for dt in ("f64", "f32"):
            eps, D = EPS[dt], DT[dt]
            q, p, v, t = q64.astype(D), other.astype(D), v64.astype(D), t64.astype(D)
            qs = (q * g.uniform(0.5, 2.0, n).astype(D)[:, None]).astype(D)  # for from_quat
            for lib, R in (("rotkit", rk.Rotation), ("scipy", SR)):
                r, s = R.from_quat(q), R.from_quat(p)
                # scipy computes float32 input in float64 and returns float64: round its
                # results to the input dtype, which is what a float32 user keeps.
                o = lambda a: np.asarray(a).astype(D)  # noqa: E731
                # Readers: the reference is the exact rotation of the stored (given) quaternion.
                add("compose", name, lib, dt, e_quat(o((r * s).as_quat()), unit(mul(unit(q), unit(p))), eps))
                add("apply", name, lib, dt, e_vec(o(r.apply(v)), np.einsum("nij,nj->ni", matrix(q), v.astype(L)), eps,
                                                  np.sqrt((v.astype(L) ** 2).sum(1))))
                add("as_matrix", name, lib, dt, e_mat(o(r.as_matrix()), matrix(q), eps))
                add("as_rotvec", name, lib, dt, e_vec(o(r.as_rotvec()), rotvec(q), eps))
                add("slerp", name, lib, dt, e_quat(o(_slerp(lib, r, s, t)), slerp(q, p, t.astype(L)), eps))
                # Constructors: the reference is the exact rotation of the given data.
                add("from_quat", name, lib, dt, e_quat(o(R.from_quat(qs).as_quat()), unit(qs), eps))
                m = matrix(q).astype(D)
                add("from_matrix", name, lib, dt, e_quat(o(R.from_matrix(m).as_quat()), quat_of_matrix(polar(m)), eps))
                rv = rotvec(q).astype(D)
                add("from_rotvec", name, lib, dt, e_quat(o(R.from_rotvec(rv).as_quat()), unit(from_rotvec(rv)), eps))
                errs = []
                for k, seq in enumerate(SEQS):
                    sub = slice(k % euler_every, None, euler_every)
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        ang = r[sub].as_euler(seq) if lib == "rotkit" else s.__class__.from_quat(q[sub]).as_euler(seq)
                    errs.append(e_quat(unit(from_euler(seq, o(ang).astype(L))), unit(q[sub]), eps))
                add("as_euler (24 seqs)", name, lib, dt, np.concatenate(errs))
    return res


def _slerp(lib, r, s, t):
    if lib == "rotkit":
        return r.slerp(s, t).as_quat()
    # scipy has no elementwise slerp: how its users write one.
    return (r * SR.from_rotvec((r.inv() * s).as_rotvec() * t[:, None])).as_quat()


def report(res, n, secs):
    lines = [
        "",
        "## Large samples against an 80-bit reference",
        "",
        f"`benchmarks/accuracy_large.py`: {n} samples per cell (a quarter of them per Euler "
        f"convention), numpy longdouble reference (64-bit significand), in {secs:.0f} s. "
        "max / 99.99th percentile, in eps of the output dtype. **bold**: rotkit's max above scipy's. "
        "rotkit computes float32 in float64 and rounds once; scipy returns float64 for float32 input, "
        "and its results are rounded to float32 here.",
        "",
        "| operation | input set | rotkit f64 | scipy f64 | rotkit f32 | scipy f32 |",
        "|---|---|---|---|---|---|",
    ]
    f = lambda x: f"{x:.3g}"  # noqa: E731
    for (op, name), c in res.items():
        cells = []
        for dt in ("f64", "f32"):
            (rm, rq), (sm, sq) = c[("rotkit", dt)], c[("scipy", dt)]
            cell = f"{f(rm)} / {f(rq)}"
            cells += [f"**{cell}**" if rm > sm else cell, f"{f(sm)} / {f(sq)}"]
        lines.append(f"| {op} | {name} | " + " | ".join(cells) + " |")
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    import time

    t0 = time.time()
    r = measure()
    print(report(r, 100_000, time.time() - t0))
