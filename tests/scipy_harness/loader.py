"""Load scipy's own Rotation test module with rotkit swapped in.

The test file ships inside scipy's wheel
(``scipy/spatial/transform/tests/test_rotation.py``). It is read from the
installed scipy at test time, never copied into this repository. Three kinds
of line are rewritten, each by an exact match so that a new scipy that moves
them fails loudly here instead of silently testing scipy itself:

- ``from scipy.spatial.transform import Rotation, Slerp`` -> rotkit's classes;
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

_HEADER = '''
# ---- rotkit harness: the classes under test and neutralised scipy internals ----
from rotkit import Rotation
try:
    from rotkit import Slerp
except ImportError:  # rotkit.Slerp is written in python/rotkit/_interp.py
    class Slerp:
        def __init__(self, *args, **kwargs):
            raise NotImplementedError("rotkit.Slerp is not available yet")
cython_backend = None
xp_backend = None
'''

_SHIMS = '''
# ---- rotkit harness: array-API capability marks are for non-NumPy namespaces only ----
def make_xp_test_case(*funcs, capabilities_table=None):
    return lambda func: func


def make_xp_pytest_marks(*funcs, capabilities_table=None):
    return []


# The file passes `permutations("xyz")` (an iterator) to parametrize, which the
# pytest in this venv deprecates (an error under filterwarnings=error); the same
# values as a list.
import itertools as _itertools


def permutations(iterable, r=None):
    return list(_itertools.permutations(iterable, r))
'''

# (exact text in scipy's file, replacement)
_REWRITES = [
    ("from scipy.spatial.transform import Rotation, Slerp\n", _HEADER),
    ("import scipy.spatial.transform._rotation_cy as cython_backend\n", ""),
    ("import scipy.spatial.transform._rotation_xp as xp_backend\n", ""),
    ("    make_xp_test_case,\n", ""),
    ("    make_xp_pytest_marks,\n", ""),
    ("import scipy._lib.array_api_extra as xpx\n", "import scipy._lib.array_api_extra as xpx\n" + _SHIMS),
]


def patched_source() -> str:
    src = SOURCE.read_text()
    for old, new in _REWRITES:
        n = src.count(old)
        if n != 1:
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
