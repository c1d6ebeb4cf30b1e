"""Dispatch from a node's efficiency description to the efficiency laws."""

from __future__ import annotations

import numpy as np

from powergraph.nodes.laws.efficiency import (
    PowerFlow,
    constant_efficiency,
    efficiency_map,
    loss_polynomial,
)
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
