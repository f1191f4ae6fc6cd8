"""What scipy's Rotation test module imports, as the harness substitutes it (see loader.py)."""

import builtins
import itertools

from rotkit import RigidTransform, Rotation  # noqa: F401  (RigidTransform: imported by the patched test file)

try:
    from rotkit import Slerp
except ImportError:  # rotkit.Slerp is written in python/rotkit/_interp.py

    class Slerp:
        def __init__(self, *args, **kwargs):
            raise NotImplementedError("rotkit.Slerp is not available yet")


try:
    from rotkit import RotationSpline
except ImportError:  # rotkit.RotationSpline is written in python/rotkit/_interp.py

    class RotationSpline:
        def __init__(self, *args, **kwargs):
            raise NotImplementedError("rotkit.RotationSpline is not available yet")


def make_xp_test_case(*funcs, capabilities_table=None):
    """No marks: scipy's marks only skip/xfail non-NumPy namespaces, and look the
    tested function up in scipy's capability table, where rotkit's are not."""
    return lambda func: func


def make_xp_pytest_marks(*funcs, capabilities_table=None):
    return []


def permutations(iterable, r=None):
    """As a list: the pytest in this venv deprecates iterators in parametrize
    (an error under filterwarnings=error); the values are the same."""
    return list(itertools.permutations(iterable, r))


def zip(*iterables):
    """As a list, for the same reason as `permutations`."""
    return list(builtins.zip(*iterables))


__all__ = ["Rotation", "RotationSpline", "Slerp", "make_xp_test_case", "make_xp_pytest_marks", "permutations", "zip"]
