"""``python -m rotkit.cli``, the same as the ``rotkit`` command."""

import sys

from . import main

sys.exit(main())
