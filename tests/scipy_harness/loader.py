"""Load scipy's own Rotation test module with rotkit swapped in.

The test file ships inside scipy's wheel
(``scipy/spatial/transform/tests/test_rotation.py``). It is read from the
installed scipy at test time, never copied into this repository. Three kinds
of line are rewritten, each by an exact match so that a new scipy that moves
them fails loudly here instead of silently testing scipy itself. Each
rewrite keeps the line count, so tracebacks point at scipy's real lines:

- ``from scipy.spatial.transform import Rotation, Slerp`` -> rotkit's classes (tests/scipy_harness/_shims.py);
- the imports of scipy's private Cython / array-API backend modules -> ``None``
  (only ``test_cython_backend_selection`` used them; it is excluded);
- ``permutations`` returns a list (pytest deprecates iterators in parametrize);
- ``make_xp_test_case``/``make_xp_pytest_marks``, which look the tested function
  up in scipy's array-API capability table (rotkit's are not in it) -> no-ops.
  They only generate skip/xfail marks for non-NumPy namespaces, which never run here.

scipy's assertion helpers (``xp_assert_close`` ...) are kept: they are test
utilities that compare NumPy arrays, not the code under test.
"""

from __future__ import annotations

import pathlib

import scipy

EXCLUDED_FILE = pathlib.Path(__file__).resolve().parent.parent / "scipy_excluded.txt"

SOURCE = pathlib.Path(scipy.__file__).parent / "spatial" / "transform" / "tests" / "test_rotation.py"

# (exact text in scipy's file, replacement)
_REWRITES = [
    ("from scipy.spatial.transform import Rotation, Slerp\n", "from _shims import Rotation, Slerp\n"),
    ("import scipy.spatial.transform._rotation_cy as cython_backend\n", "cython_backend = None\n"),
    ("import scipy.spatial.transform._rotation_xp as xp_backend\n", "xp_backend = None\n"),
    (
        "import scipy._lib.array_api_extra as xpx\n",
        "import scipy._lib.array_api_extra as xpx; "
        "from _shims import make_xp_test_case, make_xp_pytest_marks, permutations\n",
    ),
]


def patched_source() -> str:
    src = SOURCE.read_text()
    for old, new in _REWRITES:
        n = src.count(old)
        if n != 1 or new.count("\n") != old.count("\n"):
            raise RuntimeError(f"scipy test file changed: expected {old!r} once in {SOURCE}, found it {n} times")
        src = src.replace(old, new)
    return src


def excluded() -> dict[str, str]:
    """Test names left out, with their one-line reasons, from tests/scipy_excluded.txt."""
    out = {}
    for line in EXCLUDED_FILE.read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, _, reason = line.partition(" ")
        if not reason.strip():
            raise RuntimeError(f"{EXCLUDED_FILE}: {name} has no reason")
        out[name] = reason.strip()
    return out


def load_into(namespace: dict) -> None:
    """Executes the patched scipy test module in ``namespace`` and drops the excluded tests."""
    code = compile(patched_source(), str(SOURCE), "exec")
    exec(code, namespace)
    for name in excluded():
        if name not in namespace:
            raise RuntimeError(f"scipy_excluded.txt names {name}, which scipy's test file does not define")
        del namespace[name]
