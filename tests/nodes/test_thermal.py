"""thermal_ema: winding temperature against the closed form, power increase over the cold ema."""

from __future__ import annotations

import numpy as np
import pytest

import powergraph as pg
from powergraph.nodes.base import SolveContext
from powergraph.nodes.laws.thermal import winding_temperature_constant_current
from powergraph.solver.solve import Network, solve_network

HELD = """\
format: powergraph/1
name: held aileron
time: {start_s: 0, stop_s: 1200, step_s: 1}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, kind: dc, voltage_V: 270, efficiency: 0.9}
  hot:
    type: thermal_aileron_ema
    from: gen
    thermal: {ambient_temperature_K: 288.15, initial_temperature_K: 288.15}
    profile: {position_rad: 0.1, hinge_moment_Nm: 1000}
  cold:
    type: aileron_ema
    from: gen
    profile: {position_rad: 0.1, hinge_moment_Nm: 1000}
"""
# held load (φ̇ = φ̈ = 0): τ_m = 1000/(160·0.9) = 6.9444 N·m, I = τ_m/0.35 = 19.8413 A, U = R·I
CURRENT = 1000 / (160 * 0.9) / 0.35
WINDING = {"resistance_ohm": 0.4, "alpha_per_K": 0.00393, "reference_temperature_K": 293.15,
           "capacity_J_per_K": 400.0, "resistance_K_per_W": 0.5}


def test_held_load_temperature_closed_form_and_power_increase(write):
    result = pg.solve(pg.load(write(HELD)))
    t = result.time
    assert CURRENT == pytest.approx(19.8413, abs=1e-4)
    np.testing.assert_allclose(result.variable("hot", "current_A"), CURRENT, rtol=1e-12)
    # closed form: g = 2 − 0.00393·0.4·I² = 1.38115 W/K, τ = C/g = 289.61 s, T∞ = 399.92 K;
    # after 1200 s = 4.1434 τ: T = 399.924 − 111.774·e^(−4.1434) = 398.151 K
    exact = winding_temperature_constant_current(t, CURRENT, ambient_temperature_K=288.15,
                                                 initial_temperature_K=288.15, **WINDING)
    assert exact[-1] == pytest.approx(398.151, abs=1e-3)
    temperature = result.variable("hot", "winding_temperature_K")
    np.testing.assert_allclose(temperature, exact, rtol=0, atol=1e-6)  # default rtol = atol = 1e-6
    # R(T) = R_ref·(1 + α(T − T_ref)); power = R(T)·I²/η_pe against the cold R_ref·I²/η_pe
    resistance = 0.4 * (1 + 0.00393 * (exact - 293.15))
    np.testing.assert_allclose(result.variable("hot", "winding_resistance_ohm"), resistance,
                               rtol=1e-8)
    cold = result.power("cold")
    np.testing.assert_allclose(cold, 0.4 * CURRENT**2 / 0.95, rtol=1e-12)  # 165.76 W
    assert cold[0] == pytest.approx(165.76, abs=0.01)
    hot = result.power("hot")
    np.testing.assert_allclose(hot, resistance * CURRENT**2 / 0.95, rtol=1e-8)
    np.testing.assert_allclose(hot / cold, 1 + 0.00393 * (temperature - 293.15), rtol=1e-12)
    # starting 5 K below T_ref the winding costs at first 2 % less, after 20 min 41 % more
    assert hot[0] / cold[0] == pytest.approx(1 - 0.00393 * 5, rel=1e-12)
    assert hot[-1] / cold[-1] == pytest.approx(1 + 0.00393 * (398.151 - 293.15), abs=1e-5)
    assert hot[-1] > 1.41 * cold[-1]
    # heat balance: copper loss − heat to ambient = C·dT/dt = g·(T∞ − T) (→ 0 in steady state)
    copper = result.variable("hot", "copper_loss_W")
    rejected = result.variable("hot", "heat_rejected_W")
    g = 2 - 0.00393 * 0.4 * CURRENT**2
    t_inf = (0.4 * (1 - 0.00393 * 293.15) * CURRENT**2 + 288.15 * 2) / g
    np.testing.assert_allclose(copper - rejected, g * (t_inf - temperature), rtol=1e-9, atol=1e-9)
    assert copper[-1] - rejected[-1] == pytest.approx(2.45, abs=0.01)  # 1.3 % of the loss left
    assert np.abs(result.energy_balance_W()).max() <= 1e-9 * 1000


def test_without_temperature_coefficient_it_is_the_ema(write):
    text = HELD.replace("thermal: {ambient_temperature_K: 288.15, initial_temperature_K: 288.15}",
                        "thermal: {alpha_per_K: 0.0}")
    moving = ("profile: {position_rad: {sine: {amplitude: 0.2, frequency_Hz: 0.5}}, "
              "hinge_moment_Nm: {sine: {amplitude: 800, frequency_Hz: 0.5, offset: 100}}}")
    text = text.replace("profile: {position_rad: 0.1, hinge_moment_Nm: 1000}", moving)
    text = text.replace("stop_s: 1200, step_s: 1", "stop_s: 20, step_s: 0.01")
    result = pg.solve(pg.load(write(text)))
    np.testing.assert_allclose(result.power("hot"), result.power("cold"), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(result.variable("hot", "motor_voltage_V"),
                               result.variable("cold", "motor_voltage_V"), rtol=1e-12, atol=1e-12)
    assert np.all(result.variable("hot", "winding_temperature_K")[1:] > 288.15)  # it still heats


def test_ambient_from_the_mission_and_over_temperature(write):
    text = HELD.replace("time: {start_s: 0, stop_s: 1200, step_s: 1}",
                        "time: {start_s: 0, step_s: 1}\nmission:\n  phases:\n"
                        "    - {name: cruise, duration_s: 1200, altitude_m: 10668, mach: 0.78}")
    text = text.replace("thermal: {ambient_temperature_K: 288.15, initial_temperature_K: 288.15}",
                        "thermal: {max_temperature_K: 290}")
    result = pg.solve(pg.load(write(text)))
    t = result.time
    # ambient = ISA static at 10 668 m (218.808 K), also the initial temperature; T∞ = 299.5 K
    exact = winding_temperature_constant_current(t, CURRENT, ambient_temperature_K=218.808,
                                                 initial_temperature_K=218.808, **WINDING)
    temperature = result.variable("hot", "winding_temperature_K")
    np.testing.assert_allclose(temperature, exact, rtol=0, atol=1e-6)
    np.testing.assert_array_equal(result.variable("hot", "over_temperature"), (temperature > 290) * 1.0)
    assert result.variable("hot", "over_temperature")[-1] == 1.0


def test_each_sample_heats_with_its_own_current(write):
    arch = pg.load(write(HELD))
    ctx = SolveContext(arch.time.grid(), (2,))
    ctx.set_flow_uncertainty("hot", np.array([[1.0], [1.2]]), np.array([[0.0], [0.0]]))
    result = solve_network(Network(arch), ctx)
    temperature = result.variable("hot", "winding_temperature_K")
    assert temperature.shape == (2, arch.time.points)
    for k, scale in enumerate([1.0, 1.2]):
        exact = winding_temperature_constant_current(result.time, scale * CURRENT,
                                                     ambient_temperature_K=288.15,
                                                     initial_temperature_K=288.15, **WINDING)
        np.testing.assert_allclose(temperature[k], exact, rtol=0, atol=1e-6)
