"""Ratings by duration, each checked with the moving-average peak over its duration."""

from __future__ import annotations

import numpy as np
import pytest

import powergraph as pg
from powergraph.nodes.base import SolveContext
from powergraph.solver.ratings import check_ratings
from powergraph.solver.solve import Network, solve_network

SPIKE = """\
format: powergraph/1
name: a 2 s spike on a rated generator
time: {start_s: 0, stop_s: 1000, step_s: 1}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen:
    type: generator
    from: eng
    kind: dc
    voltage_V: 270
    efficiency: 1
    ratings: [{power_W: 10000}, {power_W: 15000, duration_s: 300}, {power_W: 20000, duration_s: 5}]
  ld:
    type: load
    from: gen
    profile:
      power_W:
        table: {time_s: [0, 100, 101, 103, 104, 1000], value: [8000, 8000, 30000, 30000, 8000, 8000]}
        interpolation: linear
"""


def reference_peak(window: float) -> float:
    """Largest trailing average of the piecewise-linear profile, integrated on a fine grid."""
    t = np.linspace(0, 1000, 1_000_001)
    p = np.interp(t, [0, 100, 101, 103, 104, 1000], [8000, 8000, 30000, 30000, 8000, 8000])
    energy = np.concatenate([[0], np.cumsum((p[1:] + p[:-1]) / 2 * np.diff(t))])
    k = round(window / (t[1] - t[0]))
    return float(np.max((energy[k:] - energy[:-k]) / window))


def test_each_rating_against_its_moving_average(write):
    arch = pg.load(write(SPIKE))
    network = Network(arch)
    result = solve_network(network, SolveContext(arch.time.grid()))
    checks = {c.label: c for c in check_ratings(network, result)}
    assert set(checks) == {"continuous", "5 min", "5 s"}
    # 5 s: (19 000 + 2·30 000 + 19 000 + 8 000)/5 = 21 200 W; 300 s: 8 000 + 66 000/300 = 8 220 W
    assert reference_peak(5) == pytest.approx(21200, rel=1e-6)
    assert checks["5 s"].peak == pytest.approx(reference_peak(5), rel=1e-6)
    assert checks["5 min"].peak == pytest.approx(reference_peak(300), rel=1e-6)
    assert checks["5 min"].peak == pytest.approx(8220, rel=1e-9)
    assert checks["continuous"].window_s == 300  # the longest duration named
    assert checks["5 s"].margin == pytest.approx(20000 - 21200, rel=1e-9)
    assert checks["5 min"].margin == pytest.approx(15000 - 8220, rel=1e-9)
    (violation,) = result.violations
    assert violation.node == "gen" and violation.kind == "rating"
    assert violation.message.startswith("5 s rating: the 5 s moving average reaches 21.2 kW > 20.0 kW")
    assert "margin -1.2 kW" in violation.message
    assert 103 <= violation.start_s <= violation.stop_s <= 106


def test_kva_and_current_ratings(write):
    text = """\
    format: powergraph/1
    name: kVA and current ratings
    time: {start_s: 0, stop_s: 20, step_s: 1}
    nodes:
      eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
      gen: {type: generator, from: eng, voltage_V: 115, efficiency: 1,
            ratings: [{power_VA: 24000}, {power_VA: 36000, duration_s: 5}]}
      feeder: {type: cable, from: gen, phases: 3, resistance_ohm: 0.001,
               ratings: [{current_A: 60}]}
      pump: {type: load, from: feeder, power_factor: 0.8, profile: {power_W: 20000}}
    """
    result = pg.solve(pg.load(write(text)))
    kinds = {(v.node, v.message.split(":")[0]) for v in result.violations}
    # S ≈ 25 kVA > 24 kVA continuously (P alone, 20 kW, would pass); 5 s: within 36 kVA
    assert kinds == {("gen", "continuous rating"), ("feeder", "continuous rating")}
    gen = next(v for v in result.violations if v.node == "gen")
    s = float(result.variable("gen", "apparent_power_VA")[0])
    assert s == pytest.approx(25000, rel=0.01) and gen.worst == pytest.approx(s, rel=1e-12)
    feeder = next(v for v in result.violations if v.node == "feeder")
    assert feeder.worst == pytest.approx(float(result.variable("feeder", "current_A")[0]), rel=1e-12)
    assert "A > 60.0 A" in feeder.message


def test_a_rating_needs_one_quantity(write):
    text = SPIKE.replace("{power_W: 10000}", "{power_W: 10000, current_A: 5}")
    with pytest.raises(pg.InputError, match="exactly one of 'power_W', 'power_VA' and 'current_A'"):
        pg.load(write(text))
