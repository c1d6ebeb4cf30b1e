"""Every physical limit a node knows is a violation: one small architecture per limit kind that
crosses it by a hand-computed amount and one that stays within it."""

from __future__ import annotations

import numpy as np
import pytest

import powergraph as pg
from powergraph.nodes.limits import LimitCheck, format_quantity
from powergraph.solver.violations import check_violations

GPM = 3.785411784e-3 / 60  # m³/s
P_SYS = 20.7e6  # Pa


def head(name: str, stop_s: float = 10, step_s: float = 0.1) -> str:
    return (f"format: powergraph/1\nname: {name}\n"
            f"time: {{start_s: 0, stop_s: {stop_s}, step_s: {step_s}}}\nnodes:\n")


def solve(write, text: str):
    return pg.solve(pg.load(write(text)))


def kinds(result) -> list[tuple[str, str]]:
    return sorted({(v.node, v.kind) for v in result.violations})


# ------------------------------------------------------------------------ servo load pressure

SERVO = head("servo") + """\
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.15, speed_rad_per_s: 387}
  edp: {type: b767_edp, from: eng}
  green: {type: hydraulic_system, from: edp}
  aileron:
    type: servo_actuator
    from: green
    piston_area_m2: 1.5e-3
    lever_arm_m: 0.1
    profile: {position_rad: {sine: {amplitude: 0.1, frequency_Hz: 0.5}}, hinge_moment_Nm: MOMENT}
"""


def test_servo_load_pressure_above_supply_is_a_violation(write):
    # ΔP = τ/(A·r) = 60 000 N·m / (1.5e-3 m² · 0.1 m) = 400 MPa on a 20.7 MPa system, all flight
    result = solve(write, SERVO.replace("MOMENT", "60000"))
    (v,) = result.violations
    assert (v.node, v.kind, v.unit, v.sense) == ("aileron", "load_pressure", "Pa", "max")
    assert (v.start_s, v.stop_s) == (0.0, 10.0)
    assert v.worst == pytest.approx(400e6, rel=1e-12) and v.limit == P_SYS
    assert v.margin == pytest.approx(P_SYS - 400e6, rel=1e-12)
    assert v.message == "load pressure 400 MPa needed, 20.7 MPa supplied (margin −379 MPa)"
    np.testing.assert_array_equal(result.variable("aileron", "pressure_limit_exceeded"), 1.0)


def test_servo_within_its_supply_pressure_is_silent(write):
    # 3000 N·m: ΔP = 20 MPa < 20.7 MPa
    result = solve(write, SERVO.replace("MOMENT", "3000"))
    assert result.violations == []
    np.testing.assert_allclose(result.variable("aileron", "pressure_margin_Pa"), 0.7e6, rtol=1e-9)


def test_servo_intervals_follow_the_hinge_moment(write):
    # τ = 60 kN·m·sin(2π·0.25·t): |ΔP| > 20.7 MPa where |sin| > 20.7/400 = 0.05175, i.e. all
    # but 0.033 s either side of each zero (t = 0, 2, 4... s): on the 0.1 s grid the runs
    # 0.1–1.9 s, 2.1–3.9 s... (ten), each worst at its peak (t = 1, 3, ... s)
    text = SERVO.replace("MOMENT", "{sine: {amplitude: 60000, frequency_Hz: 0.25}}")
    result = solve(write, text)
    spans = [(v.start_s, v.stop_s, v.worst_s) for v in result.violations]
    expected = [(2 * k + 0.1, 2 * k + 1.9, 2 * k + 1.0) for k in range(5)]
    np.testing.assert_allclose(spans, expected, atol=1e-9)
    (s,) = result.violation_summary()
    assert (s.intervals, s.kind) == (5, "load_pressure")
    assert s.duration_s == pytest.approx(5 * 19 * 0.1)


# --------------------------------------------------------------------------- EHA pump pressure

EHA = head("eha") + """\
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.15}
  gen: {type: generator, from: eng, kind: dc, voltage_V: 270, efficiency: 0.9}
  eha:
    type: eha
    from: gen
    piston_area_m2: 1.0e-3
    lever_arm_m: 0.1
    pump_efficiency: 0.85
    motor_efficiency: 0.9
    electronics_efficiency: 0.95
    max_pressure_Pa: 34.5e6
    profile: {position_rad: 0.05, hinge_moment_Nm: MOMENT}
"""


def test_eha_pressure_above_its_maximum_is_a_violation(write):
    # held surface: ΔP = 4000 / (1e-3 · 0.1) = 40 MPa > 34.5 MPa by 5.5 MPa
    (v,) = solve(write, EHA.replace("MOMENT", "4000")).violations
    assert (v.kind, v.worst, v.limit) == ("load_pressure", pytest.approx(40e6), 34.5e6)
    assert v.margin == pytest.approx(-5.5e6)
    assert v.message == "load pressure 40 MPa needed, pump maximum 34.5 MPa (margin −5.5 MPa)"


def test_eha_within_its_maximum_is_silent(write):
    assert solve(write, EHA.replace("MOMENT", "-3000")).violations == []  # |ΔP| = 30 MPa


# --------------------------------------------------------------------------- motor pump flow

ACMP = head("acmp") + """\
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.15}
  gen: {type: generator, from: eng, voltage_V: 115, efficiency: 0.9}
  acmp: {type: b767_acmp, from: gen}
  sink: {type: brakes, from: acmp, volume_m3: 1.0e-3, leakage_m3_per_s: FLOW,
         profile: {command: 0}}
"""


def test_motor_pump_flow_above_its_rated_flow(write):
    # 8 gpm = 5.047e-4 m³/s > 7 gpm = 4.42e-4 m³/s; 8 gpm · 20.7 MPa = 10.45 kW > 9.1 kW rating
    result = solve(write, ACMP.replace("FLOW", repr(8 * GPM)))
    assert kinds(result) == [("acmp", "flow"), ("acmp", "rating")]
    flow = next(v for v in result.violations if v.kind == "flow")
    assert (flow.worst, flow.limit, flow.unit) == (pytest.approx(8 * GPM), 4.42e-4, "m3/s")
    assert flow.message.startswith("delivered flow 0.505 L/s needed, rated flow 0.442 L/s")
    rating = next(v for v in result.violations if v.kind == "rating")
    assert rating.worst == pytest.approx(8 * GPM * P_SYS) and rating.limit == 9100


def test_motor_pump_within_its_rated_flow_is_silent(write):
    assert solve(write, ACMP.replace("FLOW", repr(6 * GPM))).violations == []


# ------------------------------------------------------------------ efficiency map out of range

MAP = head("map") + """\
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.15}
  gen:
    type: generator
    from: eng
    voltage_V: 115
    rating_W: 10000
    efficiency: {map: {load_fraction: [0.1, 0.5, 1.0], efficiency: [0.7, 0.85, 0.9]}}
  load: {type: load, from: gen, profile: {power_W: LOAD}}
"""


def test_efficiency_map_below_its_first_point(write):
    # 100 W on a 10 kW map: load fraction 0.01, 0.09 below the first point 0.1 (η held at 0.7)
    result = solve(write, MAP.replace("LOAD", "100"))
    (v,) = result.violations
    assert (v.kind, v.sense, v.unit) == ("map_below_range", "min", "")
    assert (v.worst, v.limit, v.margin) == (pytest.approx(0.01), 0.1, pytest.approx(-0.09))
    assert v.message == ("load fraction 0.01, below the efficiency map's first point 0.1 by "
                         "0.09: held at its first value")
    np.testing.assert_allclose(result.power("gen"), 100 / 0.7, rtol=1e-12)


def test_efficiency_map_above_its_last_point(write):
    # 12 kW: load fraction 1.2 > 1.0 by 0.2, and over the 10 kW rating
    result = solve(write, MAP.replace("LOAD", "12000"))
    assert kinds(result) == [("gen", "map_above_range"), ("gen", "rating")]
    above = next(v for v in result.violations if v.kind == "map_above_range")
    assert (above.worst, above.limit) == (pytest.approx(1.2), 1.0)


def test_efficiency_map_within_range_or_idle_is_silent(write):
    assert solve(write, MAP.replace("LOAD", "5000")).violations == []
    # no power at all: η does not matter; from 0 to 1 kW (0.1) to 0: inside wherever non-zero
    table = "{table: {time_s: [0, 4, 5, 6, 10], value: [0, 0, 1000, 0, 0]}, interpolation: linear}"
    result = solve(write, MAP.replace("LOAD", table))
    below = [v for v in result.violations if v.kind == "map_below_range"]
    # 4.1–4.9 s and 5.1–5.9 s carry 100–900 W: fractions 0.01–0.09, below 0.1
    assert [(v.start_s, v.stop_s) for v in below] == [pytest.approx((4.1, 4.9)),
                                                      pytest.approx((5.1, 5.9))]
    assert below[0].worst == pytest.approx(0.01)
    assert solve(write, MAP.replace("LOAD", "0")).violations == []


# --------------------------------------------------------------- bleed consumer supply pressure

PACK = head("pack") + """\
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.15, bleed_pressure_Pa: BLEED, bleed_temperature_K: 450}
  pack: {type: a320_ecs_pack, from: eng, mass_flow_kg_per_s: 0.5}
"""


def test_pack_supply_pressure_below_its_minimum(write):
    # 1.5 bar at the pack, 1.8 bar needed: 0.3 bar short
    (v,) = solve(write, PACK.replace("BLEED", "1.5e5")).violations
    assert (v.kind, v.sense, v.worst, v.limit) == ("supply_pressure", "min", 1.5e5, 1.8e5)
    assert v.margin == pytest.approx(-0.3e5)
    assert v.message.startswith("supply pressure 150 kPa, below the minimum 180 kPa")


def test_pack_with_enough_pressure_or_no_flow_is_silent(write):
    assert solve(write, PACK.replace("BLEED", "2.6e5")).violations == []
    text = PACK.replace("BLEED", "1.5e5").replace("mass_flow_kg_per_s: 0.5",
                                                  "mass_flow_kg_per_s: 0")
    assert solve(write, text).violations == []  # a shut pack needs no pressure


# --------------------------------------------------------------------- thermal EMA temperature

THERMAL = """\
format: powergraph/1
name: held aileron
time: {start_s: 0, stop_s: 1200, step_s: 1}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, kind: dc, voltage_V: 270, efficiency: 0.9}
  hot:
    type: thermal_aileron_ema
    from: gen
    thermal: {ambient_temperature_K: 288.15, initial_temperature_K: 288.15,
              max_temperature_K: LIMIT}
    profile: {position_rad: 0.1, hinge_moment_Nm: 1000}
"""


def test_thermal_ema_over_temperature(write):
    result = solve(write, THERMAL.replace("LIMIT", "290"))
    temperature = result.variable("hot", "winding_temperature_K")
    (v,) = result.violations
    first = result.time[np.argmax(temperature > 290)]
    assert (v.kind, v.unit, v.limit, v.stop_s) == ("temperature", "K", 290, 1200.0)
    assert v.start_s == first and v.worst == pytest.approx(temperature.max())
    np.testing.assert_array_equal(result.variable("hot", "over_temperature")[result.time >= first],
                                  1.0)


def test_thermal_ema_below_its_limit_is_silent(write):
    result = solve(write, THERMAL.replace("LIMIT", "453.15"))
    assert result.violations == []


# --------------------------------------------------------------------------- battery limits

BATTERY = head("battery", stop_s=60, step_s=0.5) + """\
  bat:
    type: battery
    voltage_V: 28
    capacity_Ah: 50
    open_circuit_voltage_V: OCV
    resistance_ohm: 0.1
    soc_initial: 0.9
  bus: {type: bus, from: bat}
  load: {type: load, from: bus, profile: {power_W: LOAD}}
"""


def test_battery_demand_above_its_maximum_power(write):
    # P_max = OCV²/(4R) = 26² / 0.4 = 1690 W < 2000 W
    result = solve(write, BATTERY.replace("OCV", "26.0").replace("LOAD", "2000"))
    (v,) = result.violations
    assert (v.kind, v.worst, v.limit) == ("battery_power", 2000, pytest.approx(1690))
    assert v.margin == pytest.approx(-310)


def test_battery_ocv_table_outside_its_soc_range(write):
    # 1000 W for 60 s from 50 A·h barely moves the SOC (0.9 → ~0.885) below the table's 0.95
    ocv = "{soc: [0.95, 1.0], voltage_V: [26.0, 27.0]}"
    result = solve(write, BATTERY.replace("OCV", ocv).replace("LOAD", "1000"))
    (v,) = result.violations
    assert (v.kind, v.quantity, v.limit) == ("map_below_range", "state of charge", 0.95)
    assert (v.start_s, v.stop_s) == (0.0, 60.0)
    assert v.worst == pytest.approx(result.variable("bat", "soc").min())


def test_battery_within_its_limits_is_silent(write):
    ocv = "{soc: [0.0, 1.0], voltage_V: [24.0, 27.0]}"
    assert solve(write, BATTERY.replace("OCV", ocv).replace("LOAD", "1000")).violations == []


# ------------------------------------------------------------------------- check mechanics


def test_check_over_samples_reports_any_sample_and_the_worst():
    time = np.arange(5.0)
    value = np.array([[0.0, 2.0, 0.0, 0.0, 5.0],
                      [0.0, 3.0, 1.5, 0.0, 0.0]])
    check = LimitCheck("k", "thing", "W", value, 1.0, "{quantity} {value} (limit {limit})")
    spans = [(v.start_s, v.stop_s, v.worst, v.worst_s)
             for v in check_violations("n", check, time, value.shape)]
    assert spans == [(1.0, 2.0, 3.0, 1.0), (4.0, 4.0, 5.0, 4.0)]


def test_time_varying_limit_and_tolerance():
    time = np.arange(4.0)
    limit = np.array([1.0, 2.0, 3.0, 4.0])
    value = np.array([1.0 + 1e-12, 2.5, 2.0, 4.5])  # at its limit to round-off: not exceeded
    check = LimitCheck("k", "thing", "", value, limit, "{quantity} {margin}")
    out = check_violations("n", check, time, value.shape)
    assert [(v.start_s, v.stop_s, v.limit, v.message) for v in out] == [
        (1.0, 1.0, 2.0, "thing −0.5"), (3.0, 3.0, 4.0, "thing −0.5")]


@pytest.mark.parametrize(("value", "unit", "text"), [
    (400e6, "Pa", "400 MPa"), (-379.3e6, "Pa", "−379 MPa"), (20.7e6, "Pa", "20.7 MPa"),
    (4.42e-4, "m3/s", "0.442 L/s"), (1203.0, "rad/s", "1203 rad/s"), (0.01, "", "0.01"),
    (125e3, "W", "125 kW"), (453.15, "K", "453 K"), (0.0, "W", "0 W")])
def test_format_quantity(value, unit, text):
    assert format_quantity(value, unit) == text


# ---------------------------------------------------------------- EMA motor current and voltage

EMA = head("ema") + """\
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, kind: dc, voltage_V: 270, efficiency: 0.9}
  aileron:
    type: aileron_ema
    from: gen
    motor: {max_current_A: CURRENT, max_voltage_V: VOLTAGE}
    profile: {position_rad: 0.1, hinge_moment_Nm: 1000}
"""
# held load (φ̇ = φ̈ = 0): τ_m = 1000 / (160 · 0.9) = 6.944 N·m, I = 6.944 / 0.35 = 19.84 A,
# U = R·I = 0.4 · 19.84 = 7.937 V
HELD_A = 1000 / (160 * 0.9) / 0.35


def test_ema_current_and_voltage_limits(write):
    result = solve(write, EMA.replace("CURRENT", "15").replace("VOLTAGE", "5"))
    current, voltage = result.violations
    assert (current.kind, current.unit, current.limit) == ("current", "A", 15)
    assert current.worst == pytest.approx(HELD_A, rel=1e-9)
    assert current.message == ("motor current 19.8 A needed, the drive's current limit 15 A "
                               "(margin −4.84 A)")
    assert (voltage.kind, voltage.unit, voltage.limit) == ("voltage", "V", 5)
    assert voltage.worst == pytest.approx(0.4 * HELD_A, rel=1e-9)


def test_ema_within_its_drive_limits_is_silent(write):
    assert solve(write, EMA.replace("CURRENT", "25").replace("VOLTAGE", "270")).violations == []
    # without the limits the histories are not even formed
    result = solve(write, EMA.replace("    motor: {max_current_A: CURRENT, max_voltage_V: VOLTAGE}\n",
                                      ""))
    assert result.violations == [] and result.nodes["aileron"].variables._values is None


# ---------------------------------------------------------------- precooler outlet temperature

PRECOOLER = head("precooler") + """\
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.15, bleed_pressure_Pa: 3.0e5, bleed_temperature_K: 680}
  pc: {type: precooler, from: eng, outlet_temperature_K: 473, effectiveness: EPS,
       coolant_temperature_K: 300}
  pack: {type: ecs_pack, from: pc, mass_flow_kg_per_s: FLOW}
"""


def test_precooler_that_cannot_reach_its_set_point(write):
    # T_out = max(473, 680 − 0.5·(680 − 300)) = 490 K: 17 K above the set point
    result = solve(write, PRECOOLER.replace("EPS", "0.5").replace("FLOW", "0.5"))
    (v,) = result.violations
    assert (v.node, v.kind, v.unit) == ("pc", "outlet_temperature", "K")
    assert (v.worst, v.limit, v.margin) == (pytest.approx(490), 473, pytest.approx(-17))


def test_precooler_reaching_its_set_point_or_without_flow_is_silent(write):
    # 680 − 0.6·380 = 452 K < 473 K: the set point is reached
    assert solve(write, PRECOOLER.replace("EPS", "0.6").replace("FLOW", "0.5")).violations == []
    assert solve(write, PRECOOLER.replace("EPS", "0.5").replace("FLOW", "0")).violations == []


def test_format_quantity_of_a_subnormal_value():
    """Found by hypothesis: 5e-324 W made 10**exponent underflow to 0 (a division by zero)."""
    from powergraph.nodes.limits import format_quantity

    assert format_quantity(5e-324, "W") == "4.94e-324 W"
    assert format_quantity(-5e-324, "W") == "\u22124.94e-324 W"
