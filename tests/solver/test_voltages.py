"""Solved voltages of DC networks behind cables, against an independent Newton solve of the same
circuit equations (Kirchhoff's current law at every bus, Ohm's law in every cable) with scipy.

The reference knows nothing of the solver's sweep: unknowns are the bus voltages, the residuals
the current balance at each bus, solved per time point by ``scipy.optimize.root`` at 1e-14.
Agreement is asked to 1e-6 relative (the sweep stops at 1e-10).
"""

from __future__ import annotations

import numpy as np
import pytest

import powergraph as pg
from powergraph.nodes.base import SolveContext
from powergraph.solver.solve import Network, solve_network
from powergraph.solver.voltages import TOLERANCE

optimize = pytest.importorskip("scipy.optimize")

RTOL = 1e-6

SERIES = """\
format: powergraph/1
name: two cables in series
time: {start_s: 0, stop_s: 10, step_s: 0.5}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, kind: dc, voltage_V: 28, efficiency: 0.9}
  cab_1: {type: cable, from: gen, resistance_ohm: R1}
  bus_1: {type: bus, from: cab_1}
  p_1:
    type: load
    from: bus_1
    profile: {power_W: {table: {time_s: [0, 10], value: [200, 600]}, interpolation: linear}}
  cab_2: {type: cable, from: bus_1, resistance_ohm: R2}
  bus_2: {type: bus, from: cab_2}
  i_2:
    type: load
    from: bus_2
    profile: {current_A: {table: {time_s: [0, 10], value: [5, 15]}, interpolation: linear}}
  z_2:
    type: load
    from: bus_2
    profile: {resistance_ohm: 2.5}
  p_2: {type: load, from: bus_2, profile: {power_W: 150}}
"""


def reference_series(t: np.ndarray, r1: float, r2: float) -> dict[str, np.ndarray]:
    """Newton solve of the two-cable circuit: unknowns V1, V2; KCL at bus 1 and bus 2."""
    v1s, v2s = [], []
    guess = np.array([28.0, 28.0])
    for tk in t:
        p1 = 200 + 40 * tk
        i2 = 5 + tk

        def kcl(v: np.ndarray, p1: float = p1, i2: float = i2) -> np.ndarray:
            v1, v2 = v
            i_cab_1, i_cab_2 = (28 - v1) / r1, (v1 - v2) / r2
            return np.array([i_cab_1 - p1 / v1 - i_cab_2,
                             i_cab_2 - (i2 + v2 / 2.5 + 150 / v2)])

        sol = optimize.root(kcl, guess, method="hybr", tol=1e-13)
        assert np.abs(kcl(sol.x)).max() < 1e-9  # amperes
        guess = sol.x
        v1s.append(sol.x[0])
        v2s.append(sol.x[1])
    v1, v2 = np.array(v1s), np.array(v2s)
    i_cab_1, i_cab_2 = (28 - v1) / r1, (v1 - v2) / r2
    return {"v1": v1, "v2": v2, "i1": i_cab_1, "i2": i_cab_2,
            "p_gen": 28 * i_cab_1, "p_i2": v2 * (5 + t), "p_z2": v2**2 / 2.5}


@pytest.mark.parametrize(("r1", "r2"), [(0.01, 0.02), (0.002, 0.004), (0.03, 0.001)])
def test_two_cables_in_series_against_newton(write, r1, r2):
    arch = pg.load(write(SERIES.replace("R1", str(r1)).replace("R2", str(r2))))
    result = pg.solve(arch)
    ref = reference_series(result.time, r1, r2)
    var = result.variable
    np.testing.assert_allclose(var("bus_1", "voltage_V"), ref["v1"], rtol=RTOL)
    np.testing.assert_allclose(var("p_1", "voltage_V"), ref["v1"], rtol=RTOL)
    np.testing.assert_allclose(var("cab_2", "voltage_V"), ref["v1"], rtol=RTOL)
    np.testing.assert_allclose(var("bus_2", "voltage_V"), ref["v2"], rtol=RTOL)
    np.testing.assert_allclose(var("z_2", "voltage_V"), ref["v2"], rtol=RTOL)
    np.testing.assert_allclose(var("cab_1", "current_A"), ref["i1"], rtol=RTOL)
    np.testing.assert_allclose(var("cab_2", "current_A"), ref["i2"], rtol=RTOL)
    np.testing.assert_allclose(var("cab_2", "load_voltage_V"), ref["v2"], rtol=RTOL)
    np.testing.assert_allclose(result.power("i_2"), ref["p_i2"], rtol=RTOL)
    np.testing.assert_allclose(result.power("z_2"), ref["p_z2"], rtol=RTOL)
    np.testing.assert_allclose(result.power("cab_1"), ref["p_gen"], rtol=RTOL)
    np.testing.assert_allclose(result.power("gen"), ref["p_gen"] / 0.9, rtol=RTOL)
    np.testing.assert_allclose(var("gen", "voltage_V"), 28.0, rtol=0)  # regulated
    assert np.abs(result.energy_balance_W()).max() <= 1e-9 * 2000


ONE_CABLE = """\
format: powergraph/1
name: 20 % drop on 28 V
time: {start_s: 0, stop_s: 4, step_s: 1}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, kind: dc, voltage_V: 28, efficiency: 1}
  cab: {type: cable, from: gen, resistance_ohm: 0.1}
  ld: {type: load, from: cab, profile: PROFILE}
"""


@pytest.mark.parametrize(("profile", "power"), [
    # each load draws 5.6 V (20 %) through 0.1 Ω at the solution: I = 56 A at 22.4 V
    ("{power_W: 1254.4}", lambda v: 1254.4 + 0 * v),
    ("{current_A: 56}", lambda v: 56 * v),
    ("{resistance_ohm: 0.4}", lambda v: v**2 / 0.4),
])
def test_constant_power_current_impedance_at_a_20_percent_drop(write, profile, power):
    result = pg.solve(pg.load(write(ONE_CABLE.replace("PROFILE", profile))))

    def kcl(v: float) -> float:
        return (28 - v) / 0.1 - power(v) / v

    v_ref = optimize.brentq(kcl, 14.0001, 28, xtol=1e-14, rtol=1e-15)
    assert v_ref == pytest.approx(22.4, rel=1e-12)
    np.testing.assert_allclose(result.variable("ld", "voltage_V"), v_ref, rtol=RTOL)
    np.testing.assert_allclose(result.power("ld"), power(v_ref), rtol=RTOL)
    np.testing.assert_allclose(result.variable("cab", "current_A"), 56, rtol=RTOL)
    np.testing.assert_allclose(result.variable("cab", "drop_fraction"), 0.2, rtol=RTOL)
    np.testing.assert_allclose(result.power("gen"), 28 * 56, rtol=RTOL)
    np.testing.assert_allclose(result.variable("ld", "current_A"), 56, rtol=RTOL)


def test_sweeps_converge_tightly_and_are_counted(write):
    arch = pg.load(write(ONE_CABLE.replace("PROFILE", "{resistance_ohm: 0.4}")))
    network = Network(arch)
    result = solve_network(network, SolveContext(arch.time.grid()))
    assert 1 <= network.voltage_sweeps <= 12
    v = result.variable("ld", "voltage_V")
    i = result.variable("cab", "current_A")
    # the solution satisfies the circuit equations to the sweep's tolerance
    np.testing.assert_allclose(v, 28 - 0.1 * i, rtol=10 * TOLERANCE)
    np.testing.assert_allclose(i, v / 0.4, rtol=10 * TOLERANCE)
    # a network without cables needs no sweep
    plain = pg.load(write(ONE_CABLE.replace("cab: {type: cable, from: gen, resistance_ohm: 0.1}",
                                            "cab: {type: bus, from: gen}")
                          .replace("PROFILE", "{current_A: 10}"), "plain.yaml"))
    network = Network(plain)
    assert network.voltage_plan is None
    np.testing.assert_array_equal(solve_network(network, SolveContext(plain.time.grid()))
                                  .power("ld"), 280.0)


def test_voltage_collapse_is_located_with_its_time(write):
    # V²/(4R) = 1960 W: the constant-power load exceeds it from t = 2 s
    profile = "{power_W: {table: {time_s: [0, 4], value: [1000, 3000]}, interpolation: linear}}"
    with pytest.raises(pg.InputError, match=r"nodes\.cab.*voltage collapse at t = 2 s.*cannot "
                                            r"deliver 2000 W"):
        pg.solve(pg.load(write(ONE_CABLE.replace("PROFILE", profile))))


def test_monte_carlo_samples_solved_per_sample(write):
    text = ONE_CABLE.replace(
        "profile: PROFILE}", "profile: {current_A: 40}, uncertainty: {alpha: {dist: uniform, "
        "low: 0.8, high: 1.2}}}").replace("name: 20 % drop on 28 V", "name: sampled")
    arch = pg.load(write(text))
    ctx = SolveContext(arch.time.grid(), (5,))
    alpha = np.linspace(0.8, 1.2, 5).reshape(5, 1)
    ctx.set_flow_uncertainty("ld", alpha, np.zeros((5, 1)))
    result = solve_network(Network(arch), ctx)
    current = 40 * alpha[:, 0]
    v = result.variable("ld", "voltage_V")
    assert v.shape == (5, 5)
    np.testing.assert_allclose(v, np.broadcast_to((28 - 0.1 * current)[:, None], (5, 5)),
                               rtol=RTOL)
    np.testing.assert_allclose(result.power("gen"), np.broadcast_to(28 * current[:, None], (5, 5)),
                               rtol=RTOL)


TRANSFER = """\
format: powergraph/1
name: bus transfer between two feeders
time: {start_s: 0, stop_s: 10, step_s: 1}
nodes:
  eng_1: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  eng_2: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen_1: {type: generator, from: eng_1, kind: dc, voltage_V: 28, efficiency: 1}
  gen_2: {type: generator, from: eng_2, kind: dc, voltage_V: 28, efficiency: 1}
  feeder_1: {type: cable, from: gen_1, resistance_ohm: 0.01}
  feeder_2: {type: cable, from: gen_2, resistance_ohm: 0.05}
  bus:
    type: bus
    from:
      feeder_1: {table: {time_s: [0, 5, 10], value: [1, 0, 0]}, interpolation: hold}
      feeder_2: {table: {time_s: [0, 5, 10], value: [0, 1, 1]}, interpolation: hold}
  heater: {type: load, from: bus, profile: {resistance_ohm: 0.5}}
"""


def test_bus_transfer_sees_the_feeding_cable(write):
    result = pg.solve(pg.load(write(TRANSFER)))
    r = np.where(result.time < 5, 0.01, 0.05)
    v = 28 * 0.5 / (0.5 + r)  # a resistive divider
    np.testing.assert_allclose(result.variable("heater", "voltage_V"), v, rtol=RTOL)
    np.testing.assert_allclose(result.power("heater"), v**2 / 0.5, rtol=RTOL)
    np.testing.assert_allclose(result.power("gen_2"), np.where(result.time < 5, 0, 28 * v / 0.5),
                               rtol=RTOL, atol=1e-9)
