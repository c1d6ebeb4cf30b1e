"""Limit checks into violations: the intervals where a node's limited quantity exceeds its limit.

Each :class:`~powergraph.nodes.limits.LimitCheck` is reduced over the solved arrays: where the
limit is a number, one max (or min) reduction decides whether anything is exceeded at all (the
usual case ends there); otherwise the excess over the limit is formed once, reduced over the
Monte Carlo samples (a point is in violation when any sample exceeds), split into runs of
consecutive grid points, and each run gives one :class:`Violation` with its own worst point.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from powergraph.nodes.limits import LimitCheck, describe, extrema
from powergraph.solver.result import Violation

Array = np.ndarray
# relative tolerance on the limit: a quantity at its limit to round-off is not a violation
LIMIT_RTOL = 1e-9


def runs(mask: Array) -> tuple[Array, Array]:
    """Start and stop (exclusive) indices of the runs of true values of a 1-D mask."""
    padded = np.concatenate([[False], mask, [False]])
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    return edges[::2], edges[1::2]


def _constant(limit: Any) -> float | None:
    """The limit as one number when it is one (a float or a broadcast of one value)."""
    if isinstance(limit, (int, float)):
        return float(limit)
    low, high = extrema(limit)
    return low if low == high else None


def check_violations(node: str, check: LimitCheck, time: Array,
                     shape: tuple[int, ...]) -> list[Violation]:
    """The violations of one check (empty when its limit holds everywhere)."""
    maximum = check.sense == "max"
    limit = _constant(check.limit)
    if limit is not None and check.where is None:  # one reduction decides, no temporary
        low, high = extrema(check.value)
        tolerance = LIMIT_RTOL * abs(limit)
        if (high <= limit + tolerance) if maximum else (low >= limit - tolerance):
            return []
    value = np.broadcast_to(np.asarray(check.value, dtype=float), shape).reshape(-1, time.size)
    bound = np.broadcast_to(np.asarray(check.limit, dtype=float), shape).reshape(-1, time.size)
    excess = value - bound if maximum else bound - value
    excess = excess - LIMIT_RTOL * np.abs(bound)
    if check.where is not None:
        where = np.broadcast_to(check.where, shape).reshape(-1, time.size)
        excess = np.where(where, excess, -np.inf)
    worst_row = np.argmax(excess, axis=0) if excess.shape[0] > 1 else None
    per_time = excess.max(axis=0) if worst_row is not None else excess[0]
    mask = per_time > 0
    if not mask.any():
        return []
    out = []
    starts, stops = runs(mask)
    for a, b in zip(starts.tolist(), stops.tolist(), strict=True):
        k = a + int(np.argmax(per_time[a:b]))
        j = int(worst_row[k]) if worst_row is not None else 0
        worst, at = float(value[j, k]), float(bound[j, k])
        out.append(Violation(node, check.kind, describe(check, worst, at), float(time[a]),
                             float(time[b - 1]), worst, limit=at, unit=check.unit,
                             worst_s=float(time[k]), quantity=check.quantity,
                             sense=check.sense))
    return out
