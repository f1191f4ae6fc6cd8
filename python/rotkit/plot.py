"""Pictures of rotations (matplotlib, the optional extra ``rotkit[plot]``).

* :func:`frames` — the x/y/z axes of one or many rotations in 3D;
* :func:`path` — a slerp path as moving frames and as the trace of a body axis on the unit sphere;
* :func:`complex_plane` — the notes' §2 figure: a point, its successive multiplications by i, a turn by θ;
* :func:`gimbal_lock` — Euler angles jump at the middle angle's singular value while the quaternion stays smooth.

Each takes ``ax=`` to draw into an existing Axes and returns the Axes. matplotlib
is imported only when a function is called. The rotations are computed by
rotkit's public API; this module only draws.
"""

from __future__ import annotations

import math

import numpy as np

from .exceptions import OutOfRangeError, RotkitError, SequenceError
from .rotation import Rotation
from .so2 import Rotation2D

__all__ = ["frames", "path", "complex_plane", "gimbal_lock"]

_MISSING = "rotkit.plot needs matplotlib: install it with  pip install 'rotkit[plot]'  (or pip install matplotlib)"
AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")  # x, y, z


def _plt():
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - exercised by the test with matplotlib hidden
        raise ImportError(_MISSING) from e
    return plt


def _axes(ax, projection=None):
    plt = _plt()
    if ax is not None:
        return ax
    fig = plt.figure(figsize=(5.5, 5.5))
    return fig.add_subplot(projection=projection) if projection else fig.add_subplot()


def _as_rotations(rotations):
    if not isinstance(rotations, Rotation):
        raise TypeError(f"rotations must be a rotkit.Rotation, got {type(rotations).__name__}")
    return Rotation.concatenate([rotations]) if rotations.single else rotations


def _equal_3d(ax, lim: float, center=(0.0, 0.0, 0.0)) -> None:
    cx, cy, cz = center
    ax.set_xlim(cx - lim, cx + lim)
    ax.set_ylim(cy - lim, cy + lim)
    ax.set_zlim(cz - lim, cz + lim)
    try:
        ax.set_box_aspect((1, 1, 1))
    except AttributeError:  # matplotlib < 3.3
        pass
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")


def frames(rotations, ax=None, origins=None, length: float = 1.0, labels=None, world: bool = True, title=None):
    """Draw the body axes (the columns of the rotation matrices) of rotations.

    Parameters
    ----------
    rotations : rotkit.Rotation, single or a batch of N
    ax : a 3D matplotlib Axes, optional
    origins : array_like, shape (N, 3) or (3,), optional
        Where each frame sits (default: all at the origin).
    length : float
        Length of each axis arrow.
    labels : list of str, optional
        A label per rotation, written at the tip of its x axis.
    world : bool
        Also draw the world axes as thin grey lines.

    Returns
    -------
    The Axes. Each frame adds three ``Line3D`` artists with ``gid`` ``"frame{n}-{x|y|z}"``
    whose end points are ``origin`` and ``origin + length * R[:, k]``.
    """
    R = _as_rotations(rotations)
    ax = _axes(ax, "3d")
    mats = R.as_matrix()
    n = len(R)
    o = np.zeros((n, 3)) if origins is None else np.broadcast_to(np.asarray(origins, dtype=float), (n, 3))
    if world:
        for k in range(3):
            e = np.zeros(3)
            e[k] = 1.2 * length
            ax.plot([0, e[0]], [0, e[1]], [0, e[2]], color="0.6", lw=0.8, ls=":", gid=f"world-{'xyz'[k]}")
    for i in range(n):
        for k, name in enumerate("xyz"):
            tip = o[i] + length * mats[i][:, k]
            ax.plot([o[i][0], tip[0]], [o[i][1], tip[1]], [o[i][2], tip[2]], color=AXIS_COLORS[k], lw=2.2,
                    gid=f"frame{i}-{name}", label=name if i == 0 else None)
        if labels is not None:
            tip = o[i] + 1.08 * length * mats[i][:, 0]
            ax.text(tip[0], tip[1], tip[2], str(labels[i]), fontsize=8)
    center = (o.min(axis=0) + o.max(axis=0)) / 2 if n else np.zeros(3)
    half = float(np.max(o.max(axis=0) - o.min(axis=0)) / 2 + 1.2 * length) if n else 1.2 * length
    _equal_3d(ax, half, center)
    ax.legend(loc="upper left", fontsize=8)
    if title is not None:
        ax.set_title(title)
    return ax


def path(r0, r1, n: int = 9, ax=None, axis: str = "x", trace_points: int = 100, title=None):
    """The slerp path from ``r0`` to ``r1`` (``Rotation.slerp``).

    Draws the unit sphere, the trace of the body ``axis`` (``'x'``, ``'y'`` or
    ``'z'``) over ``trace_points`` steps (``Line3D`` with ``gid="trace"``), and
    ``n`` small frames along the path, each placed at the tip of the traced axis
    (``gid="path{i}-{x|y|z}"``).

    Returns
    -------
    The Axes.
    """
    for name, r in (("r0", r0), ("r1", r1)):
        if not isinstance(r, Rotation) or not r.single:
            raise TypeError(f"{name} must be a single rotkit.Rotation, got {type(r).__name__}")
    if axis not in ("x", "y", "z"):
        raise RotkitError(f"axis must be 'x', 'y' or 'z', got {axis!r}")
    if int(n) < 2:
        raise OutOfRangeError(f"n must be at least 2 (the two ends), got {n}")
    ax = _axes(ax, "3d")
    k = "xyz".index(axis)
    e = np.zeros(3)
    e[k] = 1.0

    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="0.85", lw=0.5)

    ts = np.linspace(0.0, 1.0, int(trace_points))
    trace = r0.slerp(r1, ts).apply(e)
    ax.plot(trace[:, 0], trace[:, 1], trace[:, 2], color="k", lw=2, gid="trace", label=f"body {axis} axis")

    tf = np.linspace(0.0, 1.0, int(n))
    Rs = r0.slerp(r1, tf)
    mats = Rs.as_matrix()
    tips = Rs.apply(e)
    for i in range(len(tf)):
        for j, name in enumerate("xyz"):
            end = tips[i] + 0.25 * mats[i][:, j]
            ax.plot([tips[i][0], end[0]], [tips[i][1], end[1]], [tips[i][2], end[2]], color=AXIS_COLORS[j], lw=1.5,
                    gid=f"path{i}-{name}")
    ax.scatter(*tips[[0, -1]].T, color=["tab:orange", "tab:purple"], s=30, depthshade=False, gid="ends")
    ax.text(*(1.12 * tips[0]), "t=0", fontsize=8)
    ax.text(*(1.12 * tips[-1]), "t=1", fontsize=8)
    _equal_3d(ax, 1.3)
    ax.view_init(elev=25, azim=30)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(title or f"slerp path: {int(n)} frames, trace of the body {axis} axis")
    return ax


def complex_plane(z=3 + 2j, turns: int = 4, theta=None, ax=None, title=None):
    """The notes' §2 figure: ``z`` and ``i z, i² z, …`` (``turns`` quarter turns), and
    optionally ``z`` turned by ``theta`` radians (``e^{iθ} z``, drawn with its arc).

    The points are in a ``PathCollection`` with ``gid="turns"`` whose offsets are
    ``z, iz, i²z, …`` in order; the turned point has ``gid="theta"``.

    Returns
    -------
    The Axes.
    """
    z = complex(z)
    if int(turns) < 0:
        raise OutOfRangeError(f"turns must be a non-negative integer, got {turns}")
    ax = _axes(ax)
    by_i = Rotation2D.from_complex(1j)
    pts = [z]
    for _ in range(int(turns)):
        pts.append(complex(by_i.apply(pts[-1])))
    xy = np.array([[p.real, p.imag] for p in pts])
    r = abs(z)
    circle = np.linspace(0, 2 * np.pi, 200)
    ax.plot(r * np.cos(circle), r * np.sin(circle), color="0.85", lw=1, gid="circle")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.axvline(0, color="0.5", lw=0.8)
    for a, b in zip(xy[:-1], xy[1:]):
        ax.annotate("", xy=b, xytext=a, arrowprops=dict(arrowstyle="->", color="tab:blue", lw=1.2,
                                                          connectionstyle="arc3,rad=0.35"))
    ax.scatter(xy[:, 0], xy[:, 1], color="tab:blue", zorder=3, gid="turns")
    for n, p in enumerate(pts[: 4 if turns >= 4 else len(pts)]):
        lab = "z" if n == 0 else ("iz" if n == 1 else f"i$^{n}$z")
        ax.annotate(f"{lab} = {_fmt_c(p)}", (p.real, p.imag), textcoords="offset points", xytext=(6, 6), fontsize=9)
    if theta is not None:
        zt = complex(Rotation2D.from_angle(float(theta)).apply(z))
        arc = Rotation2D.from_angle(np.linspace(0.0, float(theta), 50)).apply(z * 0.6)
        ax.plot(arc.real, arc.imag, color="tab:orange", lw=1.5, gid="theta-arc")
        ax.plot([0, z.real], [0, z.imag], color="tab:blue", lw=0.8, ls="--")
        ax.plot([0, zt.real], [0, zt.imag], color="tab:orange", lw=0.8, ls="--")
        ax.scatter([zt.real], [zt.imag], color="tab:orange", marker="D", zorder=3, gid="theta")
        ax.annotate(f"$e^{{i\\theta}}z$ = {_fmt_c(zt)}  (θ = {math.degrees(theta):.4g}°)", (zt.real, zt.imag),
                    textcoords="offset points", xytext=(6, -12), fontsize=9, color="tab:orange")
    lim = 1.35 * r if r > 0 else 1.0
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel("real")
    ax.set_ylabel("imaginary")
    ax.set_title(title or "multiplying by i turns 90° counter-clockwise")
    return ax


def _fmt_c(p: complex) -> str:
    return f"{p.real:.3g} {'-' if p.imag < 0 else '+'} {abs(p.imag):.3g}i"


def gimbal_lock(seq: str = "ZYX", ax=None, n: int = 241, degrees_span: float = 60.0, title=None):
    """Gimbal lock in an Euler sequence, shown along a smooth path of rotations.

    The path is ``from_euler(seq, [30°, m(t), 20°])`` with the middle angle ``m``
    sweeping through its singular value (±90° for Tait–Bryan sequences, 0° for
    proper Euler ones) by ``±degrees_span/2``. On ``ax`` (left scale, degrees) the
    angles read back with ``as_euler`` jump by 180° and pitch folds back at the
    lock: there only the sum or difference of the outer angles is defined, since
    the outer axes line up. On a twin axis (right scale) the same rotations'
    quaternion components move smoothly (sign kept continuous).

    Lines have ``gid`` ``"euler0..2"`` and ``"quat-w|x|y|z"``; the twin Axes is
    ``ax.quat_ax``. Returns the (left) Axes.
    """
    if not isinstance(seq, str) or len(seq) != 3:
        raise SequenceError(f"seq must be three letters of xyz such as 'ZYX', got {seq!r}")
    proper = seq[0].lower() == seq[2].lower()
    lock = 0.0 if proper else 90.0
    m = np.linspace(lock - degrees_span / 2, lock + degrees_span / 2, int(n))
    angles = np.stack([np.full_like(m, 30.0), m, np.full_like(m, 20.0)], axis=-1)
    R = Rotation.from_euler(seq, angles, degrees=True)
    back = R.as_euler(seq, degrees=True, suppress_warnings=True)
    q = R.as_quat(scalar_first=True)
    # Make the sign continuous along the path (q and -q are the same rotation).
    flips = np.cumsum(np.r_[0, (np.einsum("ij,ij->i", q[1:], q[:-1]) < 0).astype(int)]) % 2
    q = q * np.where(flips, -1.0, 1.0)[:, None]

    ax = _axes(ax)
    t = m  # plot against the middle angle that was put in
    names = [f"{seq[0]} (1st)", f"{seq[1]} (2nd, middle)", f"{seq[2]} (3rd)"]
    for j, (c, nm) in enumerate(zip(AXIS_COLORS, names)):
        ax.plot(t, back[:, j], color=c, lw=2, gid=f"euler{j}", label=f"as_euler: {nm}")
    ax.axvline(lock, color="0.4", ls=":", lw=1)
    ax.set_xlabel(f"middle angle put into from_euler('{seq}', [30°, ·, 20°]) (degrees)")
    ax.set_ylabel("Euler angles read back (degrees)")
    ax.set_ylim(-200, 200)
    qa = ax.twinx()
    for j, nm in enumerate("wxyz"):
        qa.plot(t, q[:, j], color=("k", *AXIS_COLORS)[j], lw=1.2, ls="--", gid=f"quat-{nm}", label=f"quaternion {nm}")
    qa.set_ylim(-1.05, 1.05)
    qa.set_ylabel("quaternion components (dashed)")
    ax.quat_ax = qa
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = qa.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="lower left", fontsize=7, ncol=2)
    ax.annotate(f"middle = {lock:g}°: the 1st and 3rd axes line up;\nonly their sum/difference is defined",
                (lock, 150), xytext=(8, 0), textcoords="offset points", fontsize=8)
    ax.set_title(title or f"gimbal lock in '{seq}': Euler angles jump, the quaternion path is smooth")
    return ax
