"""Cable law against hand computations (tolerances stated per test)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from powergraph.nodes.laws.distribution import cable_flow, cable_resistance

RTOL = 1e-12  # the law is closed form: round-off only


def test_dc_cable_by_hand():
    # 28 VDC, 10 m loop of AWG 8 (2.06 mΩ/m) → R = 0.0206 Ω, 1000 W at the load end:
    # 0.0206 I² − 28 I + 1000 = 0 → I = (28 − sqrt(784 − 82.4)) / 0.0412
    #   sqrt(701.6) = 26.4877330...   I = 1.5122669.../0.0412 = 36.7055...
    r = cable_resistance(length_m=10.0, resistance_ohm_per_m=0.00206)
    assert r == pytest.approx(0.0206, rel=RTOL)
    i = (28.0 - math.sqrt(28.0**2 - 4 * 0.0206 * 1000.0)) / (2 * 0.0206)
    assert i == pytest.approx(36.7055, abs=1e-4)
    f = cable_flow(1000.0, 28.0, r)
    assert f.current_A == pytest.approx(i, rel=1e-12)
    assert f.loss_W == pytest.approx(0.0206 * i**2, rel=RTOL)  # ≈ 27.755 W
    assert f.loss_W == pytest.approx(27.755, abs=1e-3)
    assert f.voltage_drop_V == pytest.approx(0.0206 * i, rel=RTOL)  # ≈ 0.7561 V
    assert f.load_voltage_V == pytest.approx(28.0 - 0.0206 * i, rel=RTOL)
    assert f.drop_fraction == pytest.approx(0.0206 * i / 28.0, rel=RTOL)
    assert f.input_W == pytest.approx(28.0 * i, rel=1e-12)  # P_in = V·I at the source end
    assert f.input_W == pytest.approx(1000.0 + f.loss_W, rel=RTOL)
    # the load end receives exactly the demand: U_load·I = P_out
    assert f.load_voltage_V * f.current_A == pytest.approx(1000.0, rel=1e-12)


def test_three_phase_by_hand():
    # 115 V line-to-neutral, 20 m of AWG 1/0 per phase (0.322 mΩ/m) → R = 6.44 mΩ, 60 kW:
    # per phase 20 kW: 0.00644 I² − 115 I + 20000 = 0
    r = 20 * 0.000322
    p_phase = 20000.0
    # ≈ 20000/115·(1 + R·p/V²) = 173.913·1.00974 = 175.64 A
    i = (115.0 - math.sqrt(115.0**2 - 4 * r * p_phase)) / (2 * r)
    assert i == pytest.approx(175.64, abs=0.01)
    f = cable_flow(60000.0, 115.0, r, phases=3)
    assert f.current_A == pytest.approx(i, rel=1e-11)
    assert f.loss_W == pytest.approx(3 * r * i**2, rel=1e-11)  # ≈ 596.0 W
    assert f.voltage_drop_V == pytest.approx(r * i, rel=1e-11)  # ≈ 1.131 V per phase
    assert f.input_W == pytest.approx(3 * 115.0 * i, rel=1e-11)
    # three identical phases: three times the loss of one phase carrying a third of the power
    single = cable_flow(20000.0, 115.0, r)
    assert f.loss_W == pytest.approx(3 * single.loss_W, rel=1e-12)


def test_zero_resistance_and_zero_power():
    f = cable_flow(np.array([0.0, 2800.0, -560.0]), 28.0, 0.0)
    np.testing.assert_allclose(f.current_A, [0.0, 100.0, -20.0], rtol=1e-15)
    np.testing.assert_array_equal(f.loss_W, 0.0)
    np.testing.assert_allclose(f.input_W, [0.0, 2800.0, -560.0], rtol=1e-15)


def test_back_flow_still_loses():
    # −1000 W returned from the load end: 0.0206 I² − 28 I − 1000 = 0, the negative root
    r = 0.0206
    i = (28.0 - math.sqrt(784.0 + 4 * r * 1000.0)) / (2 * r)
    f = cable_flow(-1000.0, 28.0, r)
    assert f.current_A == pytest.approx(i, rel=1e-12) and i < 0
    assert f.loss_W == pytest.approx(r * i * i, rel=1e-12) and f.loss_W > 0
    assert f.input_W == pytest.approx(-1000.0 + f.loss_W, rel=1e-12)  # less comes back upstream
    assert f.load_voltage_V > 28.0


def test_small_power_no_cancellation():
    # R·P ≪ V²: I = P/V·(1 + R·P/V² + ...)
    f = cable_flow(1e-3, 270.0, 0.01)
    assert f.current_A == pytest.approx(1e-3 / 270 * (1 + 0.01 * 1e-3 / 270**2), rel=1e-14)


def test_refuses_beyond_maximum_power():
    # P_max = V²/(4R) = 784 / 0.0824 = 9514.6 W
    with pytest.raises(ValueError, match="cannot deliver 10000 W: at most"):
        cable_flow(np.array([1000.0, 10000.0]), 28.0, 0.0206)
    f = cable_flow(784 / (4 * 0.0206), 28.0, 0.0206)  # exactly at the limit: half the voltage
    assert f.voltage_drop_V == pytest.approx(14.0, rel=1e-12)


def test_broadcast_samples_and_time():
    r = np.array([[0.0], [0.0206]])
    f = cable_flow(np.array([500.0, 1000.0, 1500.0]), np.array([28.0, 28.0, 27.0]), r)
    assert f.current_A.shape == (2, 3)
    np.testing.assert_allclose(f.current_A[0], [500 / 28, 1000 / 28, 1500 / 27], rtol=1e-15)
    np.testing.assert_allclose(f.input_W, np.array([[500.0, 1000.0, 1500.0]]) + f.loss_W, rtol=1e-15)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({}, "give resistance_ohm, or both"), ({"length_m": 3.0}, "both"),
     ({"resistance_ohm": 0.1, "length_m": 3.0}, "either"), ({"resistance_ohm": -1.0}, ">= 0")],
)
def test_resistance_validation(kwargs, match):
    with pytest.raises(ValueError, match=match):
        cable_resistance(**kwargs)


def test_flow_validation():
    with pytest.raises(ValueError, match="phases"):
        cable_flow(1.0, 28.0, 0.1, phases=2)
    with pytest.raises(ValueError, match="voltage"):
        cable_flow(1.0, 0.0, 0.1)
