"""Load scipy's own Rotation test modules with rotkit swapped in.

The test files ship inside scipy's wheel (``scipy/spatial/transform/tests/``:
``test_rotation.py``, ``test_rotation_groups.py``, ``test_rotation_spline.py``,
``test_rigid_transform.py``).
They are read from the installed scipy at test time, never copied into this
repository. A few lines are rewritten, each by an exact match so that a new scipy that moves
them fails loudly here instead of silently testing scipy itself. Each
rewrite keeps the line count, so tracebacks point at scipy's real lines:

- ``from scipy.spatial.transform import Rotation, Slerp`` (and the groups' and spline's imports) -> rotkit's
  classes (tests/scipy_harness/_shims.py);
- the imports of scipy's private Cython / array-API backend modules -> ``None``
  (only ``test_cython_backend_selection`` used them; it is excluded);
- ``permutations`` and ``zip`` return lists (pytest deprecates iterators in parametrize);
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

TESTS_DIR = pathlib.Path(scipy.__file__).parent / "spatial" / "transform" / "tests"

# file -> [(exact text in scipy's file, replacement of as many lines)]
SUITES = {
    "test_rotation.py": [
        ("from scipy.spatial.transform import Rotation, Slerp\n", "from _shims import Rotation, Slerp\n"),
        ("import scipy.spatial.transform._rotation_cy as cython_backend\n", "cython_backend = None\n"),
        ("import scipy.spatial.transform._rotation_xp as xp_backend\n", "xp_backend = None\n"),
        (
            "import scipy._lib.array_api_extra as xpx\n",
            "import scipy._lib.array_api_extra as xpx; "
            "from _shims import make_xp_test_case, make_xp_pytest_marks, permutations\n",
        ),
    ],
    "test_rotation_groups.py": [
        ("from scipy.spatial.transform import Rotation\n", "from _shims import Rotation, zip\n"),
    ],
    # Its imports of scipy's private spline helpers stay: only the tests of those
    # helpers use them, and they are excluded.
    "test_rotation_spline.py": [
        ("from scipy.spatial.transform import Rotation, RotationSpline\n", "from _shims import Rotation, RotationSpline\n"),
    ],
    # scipy's private normalize_dual_quaternion is tested by the one test that is
    # excluded; the name stays importable (as scipy's own helper, not rotkit's).
    "test_rigid_transform.py": [
        ("from scipy.spatial.transform import Rotation, RigidTransform\n", "from _shims import Rotation, RigidTransform\n"),
        ("import scipy._lib.array_api_extra as xpx\n", "import scipy._lib.array_api_extra as xpx; from _shims import make_xp_test_case\n"),
    ],
}


def patched_source(name: str) -> str:
    src = (TESTS_DIR / name).read_text()
    for old, new in SUITES[name]:
        n = src.count(old)
        if n != 1 or new.count("\n") != old.count("\n"):
            raise RuntimeError(f"scipy test file changed: expected {old!r} once in {TESTS_DIR / name}, found it {n} times")
        src = src.replace(old, new)
    return src


def excluded(name: str) -> dict[str, str]:
    """Tests of scipy's file ``name`` left out, with their one-line reasons, from
    tests/scipy_excluded.txt (lines ``<file>::<test> <reason>``)."""
    out = {}
    for line in EXCLUDED_FILE.read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        key, _, reason = line.partition(" ")
        file, _, test = key.partition("::")
        if not test or not reason.strip():
            raise RuntimeError(f"{EXCLUDED_FILE}: {line!r} is not '<file>::<test> <reason>'")
        if file == name:
            out[test] = reason.strip()
    return out


def load_into(namespace: dict, name: str) -> None:
    """Executes scipy's test file ``name``, patched, in ``namespace`` and drops the excluded tests."""
    code = compile(patched_source(name), str(TESTS_DIR / name), "exec")
    exec(code, namespace)
    for test in excluded(name):
        if test not in namespace:
            raise RuntimeError(f"scipy_excluded.txt names {name}::{test}, which scipy's file does not define")
        del namespace[test]
