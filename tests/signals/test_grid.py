"""The one grid check (signals.grid.checked_grid): every stage refuses a bad grid the same way."""

from __future__ import annotations

import numpy as np
import pytest

from powergraph.errors import GridError, ModelError
from powergraph.nodes.laws.electromechanical import ema_input_power
from powergraph.nodes.laws.thermal import winding_temperature
from powergraph.signals import checked_grid, evaluate
from powergraph.solver.criteria import energy

PLANT = dict(resistance_ohm=0.3, inductance_H=1e-3, torque_constant_Nm_per_A=0.31,
             inertia_kgm2=3.1e-4, gear_ratio=150.0, gear_efficiency=0.9,
             electronics_efficiency=0.95)

USERS = {
    "signal": lambda t: evaluate(1.0, t),
    "criterion": lambda t: energy(t, np.ones(np.shape(t)[-1:] or (1,))),
    "ema law": lambda t: ema_input_power(t, 0.0, 0.0, 1.0, **PLANT),
    "thermal law": lambda t: winding_temperature(
        t, 1.0, resistance_ohm=0.3, alpha_per_K=0.0039, reference_temperature_K=293.15,
        capacity_J_per_K=100.0, resistance_K_per_W=0.5, ambient_temperature_K=300.0,
        initial_temperature_K=300.0),
}
BAD = {
    "not increasing": (np.array([0.0, 1.0, 1.0, 2.0]), "strictly increasing"),
    "not finite": (np.array([0.0, np.nan, 2.0]), "non-finite"),
    "not 1-D": (np.zeros((2, 3)), "1-D"),
}


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("bad", BAD)
def test_every_stage_refuses_a_bad_grid_alike(user, bad):
    t, message = BAD[bad]
    with pytest.raises(GridError, match=message) as info:
        USERS[user](t)
    assert isinstance(info.value, ModelError) and isinstance(info.value, ValueError)
    assert info.value.loc == ("time_s",)


def test_checked_grid():
    t = np.linspace(0.0, 1.0, 5)
    assert checked_grid(t) is not None and checked_grid(t).dtype == np.float64
    with pytest.raises(GridError, match="at least 2 points, got 1"):
        checked_grid([0.0], min_points=2)
    assert checked_grid(np.array([]), min_points=0).size == 0
    ro = np.linspace(0.0, 1.0, 5)
    ro.flags.writeable = False
    assert checked_grid(ro) is ro  # a solve's read-only grid passes as it is (checked once)
