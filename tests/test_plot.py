"""rotkit.plot renders with Agg; the artists carry the expected data (scipy as the oracle)."""

import sys

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")  # the optional extra rotkit[plot]
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import rotkit as rk  # noqa: E402
from rotkit import plot  # noqa: E402
from scipy.spatial.transform import Rotation as SR  # noqa: E402
from scipy.spatial.transform import Slerp  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _lines(ax, prefix):
    return {l.get_gid(): l for l in ax.get_lines() if (l.get_gid() or "").startswith(prefix)}


def _ends(line):
    xs, ys, zs = line.get_data_3d()
    return np.array([xs[0], ys[0], zs[0]]), np.array([xs[-1], ys[-1], zs[-1]])


def test_frames_axis_endpoints_are_matrix_columns():
    angles = [[68, 122, 248], [10, -20, 30]]
    R = rk.Rotation.from_euler("ZYX", angles, degrees=True)
    M = SR.from_euler("ZYX", angles, degrees=True).as_matrix()
    origins = np.array([[0, 0, 0], [3, 0, 1]], dtype=float)
    ax = plot.frames(R, origins=origins, length=2.0)
    lines = _lines(ax, "frame")
    assert len(lines) == 6
    for i in range(2):
        for k, name in enumerate("xyz"):
            start, end = _ends(lines[f"frame{i}-{name}"])
            np.testing.assert_allclose(start, origins[i])
            np.testing.assert_allclose(end, origins[i] + 2.0 * M[i][:, k], atol=1e-12)
    ax.figure.canvas.draw()


def test_frames_takes_ax_and_a_single_rotation():
    fig = plt.figure()
    given = fig.add_subplot(projection="3d")
    ax = plot.frames(rk.Rotation.identity(), ax=given)
    assert ax is given
    np.testing.assert_allclose(_ends(_lines(ax, "frame")["frame0-z"])[1], [0, 0, 1])


def test_frames_rejects_non_rotations():
    with pytest.raises(TypeError, match="rotations must be a rotkit.Rotation"):
        plot.frames([1, 0, 0, 0])


def test_path_trace_is_the_slerp_of_the_body_axis():
    q0, q1 = [0, 0, 0, 1], [0.5, 0.5, 0.5, 0.5]
    r0, r1 = rk.Rotation.from_quat(q0), rk.Rotation.from_quat(q1)
    ax = plot.path(r0, r1, n=5, axis="y", trace_points=50)
    xs, ys, zs = _lines(ax, "trace")["trace"].get_data_3d()
    ref = Slerp([0, 1], SR.from_quat([q0, q1]))(np.linspace(0, 1, 50)).apply([0, 1, 0])
    np.testing.assert_allclose(np.c_[xs, ys, zs], ref, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(ref, axis=1), 1.0)  # on the unit sphere
    frames = _lines(ax, "path")
    assert len(frames) == 5 * 3
    start, end = _ends(frames["path4-x"])
    np.testing.assert_allclose(start, [0, 0, 1], atol=1e-12)   # the y axis turned by q1 is z
    np.testing.assert_allclose(end - start, 0.25 * SR.from_quat(q1).as_matrix()[:, 0], atol=1e-12)


def test_path_checks_its_arguments():
    r = rk.Rotation.identity()
    with pytest.raises(ValueError, match="axis"):
        plot.path(r, r, axis="w")
    with pytest.raises(ValueError, match="n must be at least 2"):
        plot.path(r, r, n=1)


def test_complex_plane_points_are_successive_multiplications_by_i():
    ax = plot.complex_plane(3 + 2j, turns=4, theta=np.deg2rad(30))
    pts = {c.get_gid(): c.get_offsets() for c in ax.collections}
    np.testing.assert_allclose(pts["turns"], [[3, 2], [-2, 3], [-3, -2], [2, -3], [3, 2]], atol=1e-12)
    z = (3 + 2j) * np.exp(1j * np.deg2rad(30))
    np.testing.assert_allclose(pts["theta"], [[z.real, z.imag]], atol=1e-12)


def test_gimbal_lock_euler_jumps_while_quaternion_is_smooth():
    ax = plot.gimbal_lock("ZYX", n=241)
    e = {g: l.get_ydata() for g, l in _lines(ax, "euler").items()}
    q = np.array([l.get_ydata() for g, l in sorted(_lines(ax.quat_ax, "quat").items())])
    mid = ax.get_lines()[0].get_xdata()
    # the oracle: scipy's read-back of the same rotations
    angles = np.c_[np.full_like(mid, 30), mid, np.full_like(mid, 20)]
    with pytest.warns(UserWarning):
        ref = SR.from_euler("ZYX", angles, degrees=True).as_euler("ZYX", degrees=True)
    lock = np.abs(mid - 90) < 1e-9
    np.testing.assert_allclose(np.c_[e["euler0"], e["euler1"], e["euler2"]][~lock], ref[~lock], atol=1e-8)
    assert np.max(np.abs(np.diff(e["euler0"]))) > 90          # yaw jumps at the lock
    assert np.max(e["euler1"]) == pytest.approx(90, abs=1e-9)  # pitch folds back at 90°
    assert np.max(np.abs(np.diff(q, axis=1))) < 0.01           # quaternion steps stay tiny
    ax.figure.canvas.draw()


def test_gimbal_lock_proper_euler_locks_at_zero():
    ax = plot.gimbal_lock("zxz")
    mid = ax.get_lines()[0].get_xdata()
    assert mid.min() < 0 < mid.max()


def test_missing_matplotlib_gives_a_clear_import_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    with pytest.raises(ImportError, match=r"rotkit\[plot\]"):
        plot.complex_plane(1j)


def test_cli_plot_writes_a_png(tmp_path):
    import subprocess
    from pathlib import Path
    exe = Path(sys.executable).with_name("rotkit")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "rotkit.cli"]
    for what, extra in (("frames", ["1,0,0,0", "0.5,0.5,0.5,0.5", "--spread"]), ("path", ["1,0,0,0", "0,0,0,1"]),
                        ("complex", ["3+2i", "--angle", "30", "--degrees"]), ("gimbal", ["--seq", "XYZ"])):
        out = tmp_path / f"{what}.png"
        p = subprocess.run(cmd + ["plot", what, *extra, "-o", str(out), "--dpi", "40"], capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
