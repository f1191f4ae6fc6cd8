"""Which random generator ``Rotation.random`` and ``Rotation2D.random`` draw from.

scipy 1.17 is moving ``Rotation.random`` from ``random_state=`` to ``rng=`` (SPEC 7,
``scipy._lib._util._transition_to_rng``) and, meanwhile, reads its argument in one of
two ways, which rotkit follows so that seeded code gives the same rotations:

- ``rng=`` by keyword goes through ``np.random.default_rng``: an int seeds a new
  ``Generator`` (PCG64), a ``Generator`` is used as it is, ``None`` draws fresh
  entropy from the OS.
- ``random_state=`` by keyword, or the second argument by position, keeps the legacy
  meaning: an int seeds a new ``np.random.RandomState`` (MT19937), a ``RandomState``
  or ``Generator`` is used as it is, and ``None`` (or the ``np.random`` module) is
  NumPy's global ``RandomState``, the one ``np.random.seed`` seeds.
- Neither given: the global ``RandomState`` too, so that ``np.random.seed(0)`` makes
  the draws repeatable, as in scipy.

Giving more than one of them is a TypeError.
"""

from __future__ import annotations

import inspect
import numbers

import numpy as np

__all__ = ["NOT_GIVEN", "generator", "scipy_signature"]


class _NotGiven:
    """The default of the ``rng`` arguments, told apart from an explicit ``None``."""

    def __repr__(self) -> str:
        return "None"


NOT_GIVEN = _NotGiven()


def _legacy(seed, name: str):
    """scipy's ``check_random_state``: the generator a legacy ``random_state`` names."""
    if seed is None or seed is np.random:
        return np.random.mtrand._rand
    if isinstance(seed, (numbers.Integral, np.integer)):
        return np.random.RandomState(int(seed))
    if isinstance(seed, (np.random.RandomState, np.random.Generator)):
        return seed
    raise ValueError(
        f"{name} must be None, an int, a numpy.random.RandomState or a numpy.random.Generator, got {seed!r} "
        "(rng= by keyword takes anything numpy.random.default_rng accepts)"
    )


def generator(where: str, positional=NOT_GIVEN, rng=NOT_GIVEN, random_state=NOT_GIVEN):
    """The ``Generator`` or ``RandomState`` to draw from, from the second positional
    argument, ``rng=`` or ``random_state=`` (at most one given) of ``where``."""
    given = [a is not NOT_GIVEN for a in (positional, rng, random_state)]
    if sum(given) > 1:
        raise TypeError(f"{where}() got multiple values for argument now known as `rng`. Specify one of `rng` or `random_state`.")
    if rng is not NOT_GIVEN:
        return np.random.default_rng(rng)
    if positional is not NOT_GIVEN:
        return _legacy(positional, "rng (given by position)")
    if random_state is not NOT_GIVEN:
        return _legacy(random_state, "random_state")
    return _legacy(None, "random_state")


def scipy_signature(count: str, extra: tuple = (), *, for_classmethod: bool = False):
    """A decorator that gives a ``random`` written with positional-only ``_count, _rng``
    and keyword-only ``count, rng, …, random_state`` (so that a positional ``rng`` can
    be told from a keyword one) the signature users call it by:
    ``(count=None, rng=None, *, extra…, random_state=None)`` (after ``cls`` for a
    classmethod, which binding drops again)."""
    P = inspect.Parameter
    params = [P("cls", P.POSITIONAL_ONLY)] if for_classmethod else []
    params += [P(count, P.POSITIONAL_OR_KEYWORD, default=None), P("rng", P.POSITIONAL_OR_KEYWORD, default=None)]
    params += [P(name, P.KEYWORD_ONLY, default=None) for name in extra + ("random_state",)]

    def decorate(fn):
        ret = fn.__annotations__.get("return", P.empty)
        fn.__signature__ = inspect.Signature(params, return_annotation=ret.strip("'\"") if isinstance(ret, str) else ret)
        return fn

    return decorate
