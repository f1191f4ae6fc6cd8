"""scipy's test_rigid_transform.py, run against ``rotkit.RigidTransform``.

See ``loader.py`` for what is rewritten and ``tests/scipy_excluded.txt`` for the
tests left out (scipy internals only), each with its reason.
"""

import pathlib
import sys

# loader.py and _shims.py sit next to this file (also under --import-mode=importlib).
sys.path.insert(0, str(pathlib.Path(__file__).parent))

from loader import load_into  # noqa: E402

load_into(globals(), "test_rigid_transform.py")
