"""Dispatch from a node's efficiency description to the efficiency laws."""

from __future__ import annotations

import numpy as np

from powergraph.nodes.laws.efficiency import (
    PowerFlow,
    constant_efficiency,
    efficiency_map,
    loss_polynomial,
)
from powergraph.nodes.limits import LimitCheck, extrema, map_range_checks
from powergraph.schema.efficiency import EfficiencyMap, EfficiencyParams


def input_power(params: EfficiencyParams, output_W: np.ndarray) -> PowerFlow:
    """P_in, losses and dissipated surplus for ``output_W`` per the node's efficiency or losses."""
    if params.losses is not None:
        loss = params.losses
        return loss_polynomial(output_W, loss.fixed_W, loss.proportional, loss.quadratic_per_W,
                               bidirectional=params.bidirectional)
    if isinstance(params.efficiency, EfficiencyMap):
        assert params.rating_W is not None  # enforced by the schema
        spec = params.efficiency.map
        return efficiency_map(output_W, params.rating_W, spec.load_fraction, spec.efficiency,
                              bidirectional=params.bidirectional)
    assert params.efficiency is not None
    return constant_efficiency(output_W, params.efficiency, bidirectional=params.bidirectional)


def efficiency_map_checks(params: object, output_W: np.ndarray) -> list[LimitCheck]:
    """An efficiency map used outside its load fractions (held at its end values there).

    The load fraction is |P_out| / rating_W; points where the node carries no power are not
    checked (η does not matter at P_out = 0).
    """
    efficiency = getattr(params, "efficiency", None)
    rating = getattr(params, "rating_W", None)
    if not isinstance(efficiency, EfficiencyMap) or rating is None:
        return []
    first, last = efficiency.map.load_fraction[0], efficiency.map.load_fraction[-1]
    low, high = extrema(output_W)
    if max(high, -low) <= last * rating and (low >= first * rating or first == 0.0):
        return []  # the common case: two reductions, no temporary
    fraction = np.abs(output_W) / rating
    where = np.asarray(output_W) != 0 if low <= 0.0 <= high else None
    return map_range_checks("load fraction", fraction, first, last, "efficiency map", where)
