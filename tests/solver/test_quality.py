"""Power quality: solved voltages against MIL-STD-704F defaults or the user's limits."""

from __future__ import annotations

import numpy as np
import pytest

import powergraph as pg

NETWORK = """\
format: powergraph/1
name: a long 28 VDC feeder
time: {start_s: 0, stop_s: 10, step_s: 1}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, kind: dc, voltage_V: 28, efficiency: 1}
  cab: {type: cable, from: gen, resistance_ohm: 0.05}
  bus: {type: bus, from: cab}
  ld:
    type: load
    from: bus
    profile: {current_A: {table: {time_s: [0, 10], value: [20, 200]}, interpolation: linear}}
"""


def test_bus_and_load_voltages_against_the_28_vdc_limits(write):
    result = pg.solve(pg.load(write(NETWORK)))
    v = result.variable("bus", "voltage_V")
    np.testing.assert_allclose(v, 28 - 0.05 * (20 + 18 * result.time), rtol=1e-9)
    low = v < 22.0  # from I > 120 A: t > 5.56 s
    quality = [x for x in result.violations if x.kind == "power_quality"]
    assert {x.node for x in quality} == {"bus", "ld"}
    bus = next(x for x in quality if x.node == "bus")
    assert bus.start_s == result.time[low][0] and bus.stop_s == 10
    assert bus.worst == pytest.approx(v.min(), rel=1e-12)
    assert "below the 22 V limit (22 to 29 V)" in bus.message and "28 VDC" in bus.message


def test_the_users_limits_and_none(write):
    text = NETWORK.replace("bus: {type: bus, from: cab}",
                           "bus: {type: bus, from: cab, voltage_limits_V: {low: 17.5, high: 29}}")
    text = text.replace("    from: bus\n", "    from: bus\n    voltage_limits_V: none\n")
    result = pg.solve(pg.load(write(text)))
    assert [x for x in result.violations if x.kind == "power_quality"] == []
    with pytest.raises(pg.InputError, match=r"low .* must be below high"):
        pg.load(write(text.replace("{low: 17.5, high: 29}", "{low: 30, high: 29}"), "b.yaml"))


def test_a_wild_frequency_out_of_range(write):
    text = """\
    format: powergraph/1
    name: VF generator
    time: {start_s: 0, stop_s: 10, step_s: 1}
    nodes:
      eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
      gen:
        type: generator
        from: eng
        voltage_V: 115
        efficiency: 1
        frequency_Hz: {table: {time_s: [0, 10], value: [400, 900]}, interpolation: linear}
      ld: {type: load, from: gen, profile: {power_W: 1000}}
    """
    result = pg.solve(pg.load(write(text)))
    (freq,) = [x for x in result.violations if x.kind == "power_quality"]
    assert freq.node == "gen" and "above the 800 Hz limit" in freq.message
    assert freq.start_s == 9 and freq.worst == 900
