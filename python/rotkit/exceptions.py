"""Warnings rotkit raises."""


class GimbalLockWarning(UserWarning):
    """Euler or Davenport angles were asked for a rotation at gimbal lock.

    The middle angle is within 1e-7 rad of its singular value, so only the sum or
    difference of the outer angles is determined."""
