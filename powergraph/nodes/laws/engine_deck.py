"""Engine deck law: offtake sensitivities interpolated in a table by operating point.

An engine deck tabulates, on a regular grid of the engine's operating point (altitude, flight
Mach number, net thrust per engine: any of these axes), the extra fuel flow per shaft power
offtake (``shaft_sfc_kg_per_kWh``, kg/h per kW) and per customer bleed flow
(``bleed_fuel_ratio``, (kg/s)/(kg/s)). At solve time the deck is only interpolated; the table
comes from a cycle model run offline (``tools/make_engine_deck.py``, pyCycle) or from a
manufacturer's data (docs/engine_decks.md).

All functions are vectorised: the query coordinates broadcast against each other (time on the
last axis, any leading sample axes pass through).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["DeckCell", "deck_cell", "deck_interpolate", "interpolate_in_cell"]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


def deck_interpolate(
    axes: Sequence[ArrayLike],
    table: ArrayLike,
    points: Sequence[ArrayLike],
) -> tuple[FloatArray, BoolArray]:
    """Multilinear interpolation in a gridded table, clamped at its edges, masked where empty.

    For D axes with grid values a_d[0] < … < a_d[n_d − 1] and a query x = (x_1 … x_D), each
    coordinate is clamped to its axis, x̂_d = min(max(x_d, a_d[0]), a_d[n_d − 1]), and located in
    its cell a_d[i_d] ≤ x̂_d ≤ a_d[i_d + 1] with the fraction t_d = (x̂_d − a_d[i_d]) /
    (a_d[i_d + 1] − a_d[i_d]). The 2^D corners c of the cell carry the weights
    w_c = ∏_d (t_d if c_d = 1 else 1 − t_d), which sum to 1, and

    .. math::

        f(x) = \\frac{\\sum_{c\\,\\mathrm{valid}} w_c\\,f_c}{\\sum_{c\\,\\mathrm{valid}} w_c}

    where a corner is *valid* if the table holds a number there (NaN marks a point the table
    has no data for: outside the engine's envelope, or a point the cycle model did not converge
    at). With every corner valid this is ordinary multilinear interpolation: exact at the grid
    points, linear along each axis between them. The units are the table's.

    A query is *out of range* where any coordinate was clamped (outside the table: the value
    is then held at the edge, constant extrapolation) or where a corner of positive weight is
    NaN (inside the table's box but outside its data: the value is taken from the valid
    corners alone). Where every corner of positive weight is NaN, the value is that of the
    nearest grid point with data (distance in axis coordinates scaled by each axis's span).
    A NaN coordinate gives NaN.

    Parameters
    ----------
    axes : sequence of array_like, 1-D
        The D axes' grid values, each strictly increasing (an axis of a single value is
        allowed: the table is constant along it and any query is clamped to it).
    table : array_like
        f, the tabulated values [table units], shape (n_1, …, n_D); NaN where there is no data.
    points : sequence of array_like
        x_1 … x_D, the query coordinates [axis units], broadcastable against each other.

    Returns
    -------
    values : ndarray
        f(x) [table units], of the broadcast shape of ``points``.
    out_of_range : ndarray of bool
        True where the query lies outside the table's axes or its data (see above).

    Raises
    ------
    ValueError
        If the numbers of axes, table dimensions and coordinates differ, an axis is not strictly
        increasing or not finite, or the table's shape does not match the axes.
    """
    return interpolate_in_cell(deck_cell(axes, points, np.ndim(table)), table)


class DeckCell(NamedTuple):
    """Where a set of query points falls in a deck's grid: what :func:`deck_interpolate` needs
    besides the table, computed once for all the tables on the same axes (a deck's shaft, bleed
    and TSFC tables are read at the same operating point).

    A mission holds its operating point for many grid points at a time (cruise, holds, the steps
    of a thrust schedule): runs of equal consecutive query points are located once, on their
    first point, and ``expand`` (None when there are no such runs) spreads the runs' values back
    to every point. The fields below are per run."""

    grids: list[FloatArray]
    points: list[FloatArray]  # the query coordinates, one value per run, 1-D
    outside: BoolArray  # a coordinate clamped (or NaN)
    corners: list[tuple[NDArray[np.intp], FloatArray, BoolArray]]  # (flat index, weight,
    # weight > 0) per cell corner
    shape: tuple[int, ...]  # the broadcast shape of the query points
    expand: NDArray[np.intp] | None  # run of each query point (flattened), None: one per run


def _runs(xs: Sequence[FloatArray]) -> tuple[list[FloatArray], NDArray[np.intp] | None]:
    """The flattened query points with runs of equal consecutive points kept once (a NaN
    coordinate starts a run of its own), and the run of each point (None: no point repeats)."""
    flat = [x.reshape(-1) for x in xs]
    n = flat[0].size if flat else 0
    if n < 2:
        return flat, None
    changes = np.zeros(n - 1, dtype=bool)
    for x in flat:
        changes |= x[1:] != x[:-1]
    starts = np.flatnonzero(changes)
    if starts.size > n // 2:  # few repeats: locating every point is cheaper than gathering
        return flat, None
    first = np.concatenate(([0], starts + 1))
    expand = np.zeros(n, dtype=np.intp)
    expand[starts + 1] = 1
    np.cumsum(expand, out=expand)
    return [x[first] for x in flat], expand


def deck_cell(axes: Sequence[ArrayLike], points: Sequence[ArrayLike], ndim: int) -> DeckCell:
    """The cell of each query point and its corners' weights (see :func:`deck_interpolate`)
    for a table of ``ndim`` dimensions on ``axes``; raises ValueError as it does."""
    grids = [np.asarray(a, dtype=float) for a in axes]
    if len(grids) != ndim or len(points) != ndim:
        raise ValueError(f"{len(grids)} axes and {len(points)} coordinates for a table of "
                         f"{ndim} dimensions")
    for d, a in enumerate(grids):
        if a.ndim != 1 or a.size < 1 or not np.all(np.isfinite(a)):
            raise ValueError(f"axis {d} must be a non-empty 1-D array of finite numbers")
        if np.any(np.diff(a) <= 0):
            raise ValueError(f"axis {d} must be strictly increasing")
    broadcast = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in points])
    shape = broadcast[0].shape if broadcast else ()
    xs, expand = _runs(broadcast)
    size = xs[0].size if xs else 1
    outside = np.zeros(size, dtype=bool)
    lower: list[NDArray[np.intp]] = []
    frac: list[FloatArray] = []
    for a, x in zip(grids, xs, strict=True):
        outside |= (x < a[0]) | (x > a[-1]) | np.isnan(x)
        clamped = np.clip(x, a[0], a[-1])
        if a.size == 1:
            lower.append(np.zeros(size, dtype=np.intp))
            frac.append(np.zeros(size))
            continue
        i = np.clip(np.searchsorted(a, clamped, side="right") - 1, 0, a.size - 2)
        lower.append(i)
        frac.append((clamped - a[i]) / (a[i + 1] - a[i]))
    sizes = [a.size for a in grids]
    strides = [int(np.prod(sizes[d + 1:], dtype=np.int64)) for d in range(ndim)]
    base = np.zeros(size, dtype=np.intp)
    for d in range(ndim):
        base += lower[d] * strides[d]
    corners: list[tuple[NDArray[np.intp], FloatArray, BoolArray]] = []
    complement = [1.0 - t for t in frac]
    for corner in range(2 ** ndim):
        weight: FloatArray | None = None  # the product of the factors (1·x is x exactly)
        offset = 0
        for d in range(ndim):
            upper = (corner >> d) & 1
            if upper and grids[d].size == 1:
                weight = np.zeros(size)  # a single-value axis has one corner
                continue
            factor = frac[d] if upper else complement[d]
            weight = factor.copy() if weight is None else weight * factor
            offset += upper * strides[d]
        weight = np.ones(size) if weight is None else weight
        corners.append((base + offset if offset else base, weight, weight > 0))
    return DeckCell(grids, list(xs), outside, corners, shape, expand)


def interpolate_in_cell(cell: DeckCell, table: ArrayLike) -> tuple[FloatArray, BoolArray]:
    """:func:`deck_interpolate` of ``table`` at the points of ``cell`` (from :func:`deck_cell`
    on the table's axes)."""
    grids, xs = cell.grids, cell.points
    f = np.asarray(table, dtype=float)
    if f.ndim != len(grids):
        raise ValueError(f"a table of {f.ndim} dimensions for {len(grids)} axes")
    for d, a in enumerate(grids):
        if f.shape[d] != a.size:
            raise ValueError(f"the table has {f.shape[d]} values along axis {d}, its axis "
                             f"{a.size}")
    size = cell.outside.size
    flat_table = f.reshape(-1)
    total = np.zeros(size)
    weight_sum = np.zeros(size)
    missing = np.zeros(size, dtype=bool)
    product = np.empty(size)
    for index, weight, used in cell.corners:
        value = flat_table.take(index)
        counted = used & (value == value)  # a corner of positive weight holding a number
        np.multiply(weight, value, out=product)
        np.add(total, product, out=total, where=counted)  # elsewhere: + 0, exactly
        np.add(weight_sum, weight, out=weight_sum, where=counted)
        missing |= used ^ counted  # used, but NaN
    with np.errstate(invalid="ignore", divide="ignore"):
        values = np.where(weight_sum > 0, total / np.where(weight_sum > 0, weight_sum, 1.0),
                          np.nan)
    empty = (weight_sum <= 0) & np.all([~np.isnan(x) for x in xs], axis=0)
    if np.any(empty):  # no corner with data: the nearest point of the table that has data
        scale = [float(a[-1] - a[0]) or 1.0 for a in grids]
        data = np.argwhere(~np.isnan(f))
        if data.size:
            where = np.flatnonzero(empty)
            query = np.stack([(np.clip(x[where], a[0], a[-1]) - a[0]) / sc
                              for a, x, sc in zip(grids, xs, scale, strict=True)], axis=-1)
            nodes = np.stack([(a[data[:, d]] - a[0]) / sc
                              for d, (a, sc) in enumerate(zip(grids, scale, strict=True))],
                             axis=-1)
            nearest = np.argmin(((query[:, None, :] - nodes[None, :, :]) ** 2).sum(-1), axis=1)
            values[where] = f[tuple(data[nearest].T)]
    outside = cell.outside | missing
    if cell.expand is not None:
        values, outside = values.take(cell.expand), outside.take(cell.expand)
    return values.reshape(cell.shape), outside.reshape(cell.shape)
