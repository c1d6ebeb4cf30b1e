"""What the laws need to know about a time grid: whether it is uniform, and its step.

A solve evaluates hundreds of laws on one read-only grid; :func:`grid_info` examines a grid once
and returns the cached answer while the same read-only array comes back (a writable array may
change between calls, so it is examined every time).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

__all__ = ["GridInfo", "grid_info"]

FloatArray = NDArray[np.float64]

#: A grid is uniform when every point lies within this many ulps (of the largest |t|) of
#: ``t[0] + k·h``, ``h = (t[-1] − t[0]) / (n − 1)``: then a law may use ``k·h`` for ``t[k] − t[0]``
#: and its results differ from those computed with the grid's own values by round-off only.
UNIFORM_ULPS = 64.0


class GridInfo(NamedTuple):
    """Facts about a 1-D strictly increasing grid ``t`` of ``n`` points."""

    uniform: bool
    """Whether ``t[k] = t[0] + k·step_s`` to round-off (see :data:`UNIFORM_ULPS`)."""
    step_s: float
    """The mean step ``(t[-1] − t[0]) / (n − 1)`` [s] (0 for a single point)."""


_LAST: list[tuple[FloatArray, GridInfo]] = []  # the last read-only grid examined


def grid_info(t: FloatArray) -> GridInfo:
    """Whether the (checked, 1-D, strictly increasing) grid ``t`` is uniform, and its step.

    Cost: a few passes over ``t`` the first time; nothing while the same read-only grid comes
    back.
    """
    if _LAST and _LAST[0][0] is t and not t.flags.writeable:
        return _LAST[0][1]
    n = t.shape[-1]
    if n < 2:
        info = GridInfo(True, 0.0)
    else:
        step = float(t[-1] - t[0]) / (n - 1)
        scale = max(abs(float(t[0])), abs(float(t[-1])), step)
        ideal = np.arange(n, dtype=float)
        ideal *= step
        ideal += float(t[0])
        deviation = float(np.max(np.abs(np.subtract(t, ideal, out=ideal))))
        info = GridInfo(deviation <= UNIFORM_ULPS * float(np.finfo(float).eps) * scale, step)
    if not t.flags.writeable:
        _LAST[:] = [(t, info)]
    return info
