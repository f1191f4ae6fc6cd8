"""scipy's own ``Rotation`` test suite, run against ``rotkit.Rotation``.

See ``loader.py`` for what is rewritten and ``tests/scipy_excluded.txt`` for the
tests left out (scipy internals only), each with its reason.
"""

from loader import load_into

load_into(globals())
