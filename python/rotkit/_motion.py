"""What the rigid-motion classes share as containers of their rows.

``RigidTransform`` and ``RigidTransform2D`` each hold ``_pose``, an array ``(..., k)``
of motions (``k`` = ``_ROW``: 7 in space, 4 in the plane). Their batch shape, length,
iteration and indexing are the same code, here; each class says how to wrap rows as
its own instance (``_from_rows``). Arrays in, arrays out: no formula.
"""

from __future__ import annotations

import numpy as np

__all__ = ["MotionRows"]


class MotionRows:
    """The container side of a batch of rigid motions stored as ``_pose`` rows."""

    __slots__ = ()
    _ROW: int
    _pose: np.ndarray

    @staticmethod
    def _from_rows(rows: np.ndarray):
        raise NotImplementedError  # each class wraps its own rows

    @property
    def single(self) -> bool:
        """Whether this is one motion rather than an array of them.

        Examples
        --------
        >>> import rotkit as rk
        >>> rk.RigidTransform.identity().single, rk.RigidTransform.identity(1).single
        (True, False)
        """
        return self._pose.ndim == 1

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape, ``()`` for a single motion.

        Examples
        --------
        >>> import rotkit as rk
        >>> rk.RigidTransform.identity(shape=(2, 3)).shape
        (2, 3)
        """
        return self._pose.shape[:-1]

    def __len__(self) -> int:
        """The length of the first batch axis.

        Returns
        -------
        int

        Raises
        ------
        TypeError
            For a single motion.

        Examples
        --------
        >>> import rotkit as rk
        >>> len(rk.RigidTransform.identity(4)), len(rk.RigidTransform2D.identity(3))
        (4, 3)
        """
        if self._pose.ndim == 1:
            raise TypeError("Single transform has no len")
        return self._pose.shape[0]

    def __getitem__(self, indexer):
        """The motions at an index, slice or mask of the batch axes (a copy).

        Parameters
        ----------
        indexer : int, slice, array_like of int or bool, or tuple of them
            Indices into the batch axes, as for a NumPy array of the batch shape.

        Returns
        -------
        RigidTransform or RigidTransform2D
            Of the class indexed.

        Raises
        ------
        TypeError
            For a single motion.

        Examples
        --------
        >>> import rotkit as rk
        >>> tf = rk.RigidTransform.from_translation([[0, 0, 0], [1, 0, 0], [2, 0, 0]])
        >>> tf[1:].translation
        array([[1., 0., 0.],
               [2., 0., 0.]])
        """
        if self._pose.ndim == 1:
            raise TypeError("Single transform is not subscriptable.")
        if isinstance(indexer, tuple):
            indexer = indexer + (slice(None),)
        p = self._pose[indexer]
        if p.ndim == 0 or p.shape[-1] != self._ROW:
            raise IndexError(f"index {indexer!r} does not select whole transforms")
        return self._from_rows(np.array(p, copy=True, order="C"))

    def __iter__(self):
        """Iterate over the first batch axis.

        Yields
        ------
        RigidTransform or RigidTransform2D
            ``self[0]``, ``self[1]``, ...

        Raises
        ------
        TypeError
            For a single motion.

        Examples
        --------
        >>> import rotkit as rk
        >>> [float(t.translation[0]) for t in rk.RigidTransform.from_translation([[1, 0, 0], [2, 0, 0]])]
        [1.0, 2.0]
        """
        if self._pose.ndim == 1:
            raise TypeError("Single transform is not iterable.")
        for i in range(self._pose.shape[0]):
            yield self[i]
