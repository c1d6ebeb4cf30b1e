"""Battery laws against hand and closed-form values (tolerance stated per test)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from powergraph.nodes.laws.battery import (
    battery_current,
    open_circuit_voltage,
    soc_rate_per_s,
    terminal_voltage,
)


def test_open_circuit_voltage_interpolates_and_clamps():
    soc = np.array([-0.1, 0.0, 0.25, 0.5, 0.9, 1.0, 1.2])
    v = open_circuit_voltage(soc, [0.0, 0.5, 1.0], [24.0, 26.0, 29.0])
    # 0.25 → 25 V; 0.9 → 26 + 0.8·3 = 28.4 V; outside the table: held at the ends
    np.testing.assert_allclose(v, [24.0, 24.0, 25.0, 26.0, 28.4, 29.0, 29.0], rtol=1e-14)


@pytest.mark.parametrize(
    ("x", "v", "match"),
    [([0.0, 0.5, 0.5], [1.0, 2.0, 3.0], "strictly increasing"), ([0.0, 1.0], [1.0], "points")],
)
def test_open_circuit_voltage_validation(x, v, match):
    with pytest.raises(ValueError, match=match):
        open_circuit_voltage(0.5, x, v)


def test_quadratic_root_by_hand():
    # V = 28 V, R = 0.05 Ω, P = 1000 W: R I² − V I + P = 0,
    # I = (28 − sqrt(784 − 200)) / 0.1 = (28 − 24.166091947189145) / 0.1 = 38.33908052810855 A
    i, limited = battery_current(1000.0, 28.0, 0.05)
    assert i == pytest.approx(38.33908052810855, rel=1e-13)
    assert not limited
    u = terminal_voltage(28.0, i, 0.05)
    assert u * i == pytest.approx(1000.0, rel=1e-13)  # the terminal power is the requested one
    # charging: P = −1000 W → I = (28 − sqrt(784 + 200)) / 0.1 = −33.6862914… A (negative)
    i_c, lim_c = battery_current(-1000.0, 28.0, 0.05)
    assert i_c == pytest.approx((28.0 - np.sqrt(984.0)) / 0.1, rel=1e-13)
    assert i_c < 0 and not lim_c
    assert terminal_voltage(28.0, i_c, 0.05) * i_c == pytest.approx(-1000.0, rel=1e-13)


def test_small_power_has_no_cancellation():
    # RP ≪ V²: the naive (V − sqrt(V² − 4RP))/(2R) loses digits; I → P/V (1 + RP/V² + …)
    i, _ = battery_current(1e-6, 270.0, 0.01)
    p_over_v = 1e-6 / 270.0
    assert i == pytest.approx(p_over_v * (1 + 0.01 * 1e-6 / 270.0**2), rel=1e-14)


def test_zero_resistance_limit():
    i, limited = battery_current(np.array([2800.0, 0.0, -560.0]), 28.0, 0.0)
    np.testing.assert_allclose(i, [100.0, 0.0, -20.0], rtol=1e-15)
    assert not limited.any()


def test_clipping_flag():
    # P_max = V²/(4R) = 784/0.2 = 3920 W, reached at I = V/(2R) = 280 A, U = 14 V
    p = np.array([[1000.0, 3920.0, 5000.0], [-5000.0, 3919.0, 1e9]])
    i, limited = battery_current(p, 28.0, 0.05)
    np.testing.assert_array_equal(limited, [[False, False, True], [False, False, True]])
    assert i[0, 2] == pytest.approx(280.0, rel=1e-14) and i[1, 2] == pytest.approx(280.0, rel=1e-14)
    assert i[0, 1] == pytest.approx(280.0, rel=1e-14)  # exactly at P_max: the double root
    assert terminal_voltage(28.0, i[0, 2], 0.05) == pytest.approx(14.0, rel=1e-14)
    assert np.all(i <= 280.0)


def test_broadcast_monte_carlo_resistance():
    r = np.array([[0.0], [0.05]])
    i, limited = battery_current(np.array([1000.0, 2000.0]), 28.0, r)
    assert i.shape == limited.shape == (2, 2)
    np.testing.assert_allclose(i[0], [1000 / 28, 2000 / 28], rtol=1e-15)


def test_validation():
    with pytest.raises(ValueError, match="ocv_V"):
        battery_current(1.0, 0.0, 0.1)
    with pytest.raises(ValueError, match="resistance_ohm"):
        battery_current(1.0, 28.0, -0.1)
    with pytest.raises(ValueError, match="capacity_As"):
        soc_rate_per_s(1.0, 0.0)


def test_soc_constant_power_constant_ocv_closed_form():
    """Constant P, OCV and R: I is constant, SOC(t) = SOC0 − I·t/Q (by hand below).

    V = 28 V, R = 0.05 Ω, P = 1000 W → I = 38.33908052810855 A; Q = 40 A·h = 144 000 A·s;
    after 1800 s: SOC = 0.9 − 38.339…·1800/144000 = 0.9 − 0.479238506601357 = 0.420761493398643.
    Integrated here with the trapezoidal rule of dSOC/dt (exact for a constant rate), to 1e-12.
    """
    t = np.linspace(0.0, 1800.0, 1801)
    q = 40 * 3600.0
    soc0 = 0.9
    i, _ = battery_current(np.full_like(t, 1000.0), 28.0, 0.05)
    rate = soc_rate_per_s(i, q)
    soc = soc0 + np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t))])
    assert soc[-1] == pytest.approx(0.420761493398643, abs=1e-12)
    np.testing.assert_allclose(soc, soc0 - 38.33908052810855 * t / q, atol=1e-12)


def test_soc_constant_power_linear_ocv_closed_form():
    """R = 0, OCV = V0 + a·SOC, constant P: energy balance Q·OCV·dSOC = −P·dt integrates to

    V0·SOC + a·SOC²/2 = V0·SOC0 + a·SOC0²/2 − P·t/Q =: C(t),  SOC(t) = (−V0 + sqrt(V0² + 2a·C))/a.

    The laws are integrated with solve_ivp (rtol 1e-11) and compared to 1e-8 absolute.
    """
    v0, a, q, p, soc0 = 24.0, 5.0, 100 * 3600.0, 1500.0, 1.0

    def rhs(_t, y):
        ocv = open_circuit_voltage(y, [0.0, 1.0], [v0, v0 + a])
        i, _ = battery_current(p, ocv, 0.0)
        return soc_rate_per_s(i, q)

    t = np.linspace(0.0, 3000.0, 31)
    sol = solve_ivp(rhs, (0.0, 3000.0), [soc0], t_eval=t, rtol=1e-11, atol=1e-13)
    c = v0 * soc0 + a * soc0**2 / 2 - p * t / q
    exact = (-v0 + np.sqrt(v0**2 + 2 * a * c)) / a
    np.testing.assert_allclose(sol.y[0], exact, atol=1e-8)
    assert 0.4 < exact[-1] < 0.6  # a real discharge happened, inside the table
