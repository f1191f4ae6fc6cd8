"""`rotkit tour`: every worked example of the notes, checked against ERRATA.md's values."""

import io
import os
import subprocess
import sys
from pathlib import Path

import pytest
import rotkit as rk
from rotkit import _tour


def _script():
    exe = Path(sys.executable).with_name("rotkit")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "rotkit.cli"]


def test_tour_passes_and_shows_the_errata():
    p = subprocess.run(_script() + ["tour"], capture_output=True, text=True, timeout=300,
                       env={**os.environ, "NO_COLOR": "1", "PYTHONIOENCODING": "utf-8"})
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr
    out = p.stdout
    for sec in ["§2", "§3", "§4", "§5", "§6", "§7", "§8", "§9", "§10", "§11", "§12"]:
        assert f"\n{sec} " in out
    # ERRATA.md's corrections, where they apply
    for text in ["2.7320508 − 0.7320508i", "−2.6599783 − 0.6885604i", "1253.477524", "20.2469720",
                 "−0.15508492 − 0.13424230i − 0.07991318j + 0.03052308k", "4.4997",
                 "0.18071281 + 0.60670195i − 0.18071281j − 0.75272738k", "(68.0000°, 58.0000°, −112.0000°)",
                 "1.66937164i + 2.14326368j + 1.27264257k", "− 0.24651367i + 7.00000000j + 2.81766411k",
                 "the notes print", "the exact value is", "because", "GimbalLockWarning"]:
        assert text in out, text
    assert "All " in out and "match the corrected values" in out
    assert "\033[" not in out  # no colour when not a terminal


def test_tour_falls_back_to_ascii():
    buf = io.TextIOWrapper(io.BytesIO(), encoding="ascii")
    assert _tour.run(section=9, color="never", stream=buf) == 0
    buf.flush()
    text = buf.buffer.getvalue().decode("ascii")
    assert "qq* = |q|^2" in text and "-0.15508492" in text


@pytest.mark.parametrize("computed, expected, ok", [
    (2.7320508075688772, "2.7320508", True),
    (2.74, "2.7320508", False),
    (2.7320509, "2.7320508", False),       # off by a unit in the last place
    (20.246972, "20.2469720", True),
    (float("nan"), "0", False),
])
def test_agrees_to_the_printed_digits(computed, expected, ok):
    assert _tour.agrees(computed, expected) is ok


def test_tour_fails_when_rotkit_is_wrong(monkeypatch):
    # Break the inverse the way the notes print it (q*/|q|): the tour must notice.
    monkeypatch.setattr(rk.Quaternion, "inv", lambda self: self.conj() / self.norm())
    buf = io.StringIO()
    assert _tour.run(section=9, color="never", stream=buf) == 1
    assert "do NOT match" in buf.getvalue()


def test_tour_rejects_an_unknown_section():
    with pytest.raises(ValueError, match="section"):
        _tour.run(section=13, stream=io.StringIO())
