"""Fixtures and markers that scipy's own conftest gives its Rotation tests, NumPy only."""

import numpy as np
import pytest
from scipy._lib._array_api import array_namespace


def pytest_configure(config):
    # Marks scipy's tests carry; they only select non-NumPy namespaces, which never run here.
    config.addinivalue_line("markers", "skip_xp_backends: scipy array-API backend skip (NumPy only here)")
    config.addinivalue_line("markers", "xfail_xp_backends: scipy array-API backend xfail (NumPy only here)")
    config.addinivalue_line("markers", "array_api_backends: scipy array-API backend selection")
    config.addinivalue_line("markers", "fail_slow: scipy slow-test marker")
    config.addinivalue_line("markers", "thread_unsafe: scipy thread-safety marker")


@pytest.fixture
def xp():
    """scipy parametrizes ``xp`` over array-API namespaces; rotkit is NumPy-native, so only NumPy."""
    return array_namespace(np.empty(0))
