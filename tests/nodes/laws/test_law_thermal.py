"""Thermal laws (winding temperature, ice protection) against closed forms and hand values."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from powergraph.nodes.laws.thermal import (
    COPPER_ALPHA_PER_K,
    ice_protection_power,
    winding_resistance,
    winding_temperature,
    winding_temperature_constant_current,
)

# aileron-motor-like winding: R_ref 0.4 Ω at 20 °C, C = 400 J/K, R_th = 0.5 K/W, ambient 15 °C
W = {"resistance_ohm": 0.4, "alpha_per_K": COPPER_ALPHA_PER_K, "reference_temperature_K": 293.15,
     "capacity_J_per_K": 400.0, "resistance_K_per_W": 0.5}


def test_winding_resistance_by_hand():
    # 0.4·(1 + 0.00393·(373.15 − 293.15)) = 0.4·1.3144 = 0.52576 Ω
    assert winding_resistance(0.4, 0.00393, 373.15, 293.15) == pytest.approx(0.52576, rel=1e-13)
    np.testing.assert_allclose(winding_resistance(0.4, 0.00393, [293.15, 193.15], 293.15),
                               [0.4, 0.4 * (1 - 0.393)], rtol=1e-13)


def test_closed_form_by_hand():
    # I = 20 A: g = 1/0.5 − 0.00393·0.4·400 = 1.3712 W/K; τ = 400/1.3712 = 291.715 s;
    # T∞ = (0.4·(1 − 0.00393·293.15)·400 + 288.15/0.5)/1.3712 = 551.96727/1.3712 = 402.5432 K
    t_inf = (0.4 * (1 - 0.00393 * 293.15) * 400 + 288.15 / 0.5) / 1.3712
    assert t_inf == pytest.approx(402.5432, abs=1e-4)
    # at T∞ the copper loss equals the heat rejected: R(T∞)·I² = (T∞ − T_amb)/R_th
    assert winding_resistance(0.4, 0.00393, t_inf, 293.15) * 400 == pytest.approx(
        (t_inf - 288.15) / 0.5, rel=1e-12)
    t = np.array([0.0, 291.715, 1e6])
    temp = winding_temperature_constant_current(t, 20.0, ambient_temperature_K=288.15,
                                                initial_temperature_K=288.15, **W)
    assert temp[0] == pytest.approx(288.15, rel=1e-15)
    assert temp[1] == pytest.approx(t_inf + (288.15 - t_inf) / math.e, abs=1e-4)  # one τ
    assert temp[2] == pytest.approx(t_inf, rel=1e-12)


def test_integration_matches_closed_form_constant_current():
    # default solve_ivp tolerances (rtol = atol = 1e-6): measured |ΔT| = 2e-9 K; bound 1e-7 K
    t = np.linspace(0.0, 600.0, 601)
    exact = winding_temperature_constant_current(t, 20.0, ambient_temperature_K=288.15,
                                                 initial_temperature_K=250.0, **W)
    temp = winding_temperature(t, np.full(t.size, 20.0), ambient_temperature_K=288.15,
                               initial_temperature_K=250.0, **W)
    np.testing.assert_allclose(temp, exact, rtol=0, atol=1e-7)
    # samples: two currents at once (leading axis), each its own closed form
    current = np.array([[10.0], [30.0]]) * np.ones(t.size)
    temps = winding_temperature(t, current, ambient_temperature_K=288.15,
                                initial_temperature_K=np.array([288.15, 300.0]), **W)
    for k, (i, t0) in enumerate([(10.0, 288.15), (30.0, 300.0)]):
        ref = winding_temperature_constant_current(t, i, ambient_temperature_K=288.15,
                                                   initial_temperature_K=t0, **W)
        np.testing.assert_allclose(temps[k], ref, rtol=0, atol=1e-6)


def test_runaway_and_neutral_branches():
    # g = 0 at I² = 1/(R_th·α·R_ref): the temperature rises linearly at (R(T0)·I² − (T0−Ta)/R_th)/C
    i = math.sqrt(1 / (0.5 * 0.00393 * 0.4))
    t = np.array([0.0, 100.0])
    temp = winding_temperature_constant_current(t, i, ambient_temperature_K=288.15,
                                                initial_temperature_K=288.15, **W)
    slope = winding_resistance(0.4, 0.00393, 288.15, 293.15) * i * i / 400.0
    assert temp[1] == pytest.approx(288.15 + slope * 100.0, rel=1e-12)
    ode = winding_temperature(np.linspace(0, 100, 101), np.full(101, i),
                              ambient_temperature_K=288.15, initial_temperature_K=288.15, **W)
    assert ode[-1] == pytest.approx(temp[1], abs=1e-6)


def test_time_varying_current_against_scipy_with_exact_current():
    # I(t) = 30·sin(2π·0.05·t), ambient ramping 288 → 250 K. The law follows the C2 spline of
    # the sampled I (h = 0.01 s); compared with solve_ivp on the exact I(t) at rtol 1e-11:
    # measured 7.5e-12 K with the default tolerances; bound 1e-8 K.
    t = np.linspace(0.0, 200.0, 20001)
    current = 30.0 * np.sin(2 * np.pi * 0.05 * t)
    ambient = np.linspace(288.0, 250.0, t.size)
    temp = winding_temperature(t, current, ambient_temperature_K=ambient,
                               initial_temperature_K=288.0, **W)

    def rhs(time, y):
        i = 30.0 * np.sin(2 * np.pi * 0.05 * time)
        amb = 288.0 - 38.0 * time / 200.0
        r = 0.4 * (1 + COPPER_ALPHA_PER_K * (y - 293.15))
        return (r * i * i - (y - amb) / 0.5) / 400.0

    ref = solve_ivp(rhs, (0.0, 200.0), [288.0], t_eval=t, rtol=1e-11, atol=1e-11, max_step=0.1)
    np.testing.assert_allclose(temp, ref.y[0], rtol=0, atol=1e-8)
    # energy: C·(T_end − T_0) = ∫ copper loss − ∫ heat rejected (trapezoid, rel. 1e-6)
    r_t = winding_resistance(0.4, COPPER_ALPHA_PER_K, temp, 293.15)
    net = np.trapezoid(r_t * current**2 - (temp - ambient) / 0.5, t)
    assert 400.0 * (temp[-1] - temp[0]) == pytest.approx(net, rel=1e-6)


def test_sampled_ripple_against_the_continuous_current():
    # A 15-min hold with a 0.3 Hz torque ripple, sampled at 0.1 s (a mission grid). Reference:
    # the integrating-factor solution T = e^(−K)·(T0 + ∫e^K·s dt), K = ∫(1/R_th − α·R_ref·I²)/C,
    # on a 20× finer grid with the exact I(t) (its own error < 1e-5 K). Default tolerances:
    # measured 2.4e-3 K (bound 5e-3 K) for a 52 K rise; rtol = atol = 1e-10: 1.3e-4 K (bound
    # 3e-4 K), the limit the 0.1 s sampling of I leaves.
    from scipy.integrate import cumulative_trapezoid

    def current(t):
        return (500 + 800 * np.sin(2 * np.pi * 0.3 * t)) / 144 / 0.35

    fine = np.linspace(0.0, 900.0, 180001)
    i2 = current(fine) ** 2
    k = cumulative_trapezoid((2.0 - 0.4 * COPPER_ALPHA_PER_K * i2) / 400.0, fine, initial=0.0)
    source = (0.4 * (1 - COPPER_ALPHA_PER_K * 293.15) * i2 + 288.15 * 2.0) / 400.0
    ref = (np.exp(-k) * (288.15 + cumulative_trapezoid(np.exp(k) * source, fine, initial=0.0)))[::20]
    t = fine[::20]
    temp = winding_temperature(t, current(t), ambient_temperature_K=288.15,
                               initial_temperature_K=288.15, **W)
    assert temp[-1] - 288.15 == pytest.approx(51.9, abs=0.1)
    np.testing.assert_allclose(temp, ref, rtol=0, atol=5e-3)
    tight = winding_temperature(t, current(t), ambient_temperature_K=288.15,
                                initial_temperature_K=288.15, rtol=1e-10, atol=1e-10, **W)
    np.testing.assert_allclose(tight, ref, rtol=0, atol=3e-4)


def test_winding_validation():
    with pytest.raises(ValueError, match="heat capacity"):
        winding_temperature([0, 1], [1, 1], **(W | {"capacity_J_per_K": 0.0}),
                            ambient_temperature_K=288, initial_temperature_K=288)
    with pytest.raises(ValueError, match="strictly increasing"):
        winding_temperature([0, 0], [1, 1], **W, ambient_temperature_K=288,
                            initial_temperature_K=288)


def test_ice_protection_continuous_by_hand():
    # anti-icing: 20 kW/m² × 2.5 m² = 50 kW while on
    t = np.arange(0.0, 10.0, 1.0)
    on = (t >= 3) & (t < 7)
    s = ice_protection_power(t, on, 20000.0, 2.5)
    np.testing.assert_array_equal(s.power_W, np.where(on, 50000.0, 0.0))
    np.testing.assert_array_equal(s.active_zone, on.astype(float))


def test_ice_protection_cyclic_by_hand():
    # 4 zones of 1 m² at 30 kW/m², 10 s each every 60 s; parting strip 20 kW/m² × 0.5 m² = 10 kW.
    # On from t = 5 s, off in [100, 110), on again from 110 s (the cycle restarts there).
    t = np.arange(0.0, 131.0, 1.0)
    on = (t >= 5) & ~((t >= 100) & (t < 110))
    s = ice_protection_power(t, on, 30000.0, 4.0, zones=4, heat_s=10.0, period_s=60.0,
                             parting_strip_W=20000.0 * 0.5)
    p = dict(zip(t.tolist(), s.power_W.tolist(), strict=True))
    z = dict(zip(t.tolist(), s.active_zone.tolist(), strict=True))
    assert p[0.0] == 0.0 and z[0.0] == 0.0                    # off
    assert p[5.0] == 40000.0 and z[5.0] == 1.0                # zone 1 + strip
    assert z[14.0] == 1.0 and z[15.0] == 2.0 and z[44.0] == 4.0
    assert p[45.0] == 10000.0 and z[45.0] == 0.0              # dwell: the strip only
    assert p[64.0] == 10000.0 and z[65.0] == 1.0              # next cycle at 5 + 60 s
    assert p[100.0] == 0.0 and p[109.0] == 0.0                # off
    assert z[110.0] == 1.0 and z[120.0] == 2.0                # restarted at switch-on
    # mean over one period: q·A·heat/period + strip = 30000·4·10/60 + 10000 = 30 kW
    assert np.mean(s.power_W[5:65]) == pytest.approx(30000.0, rel=1e-12)


def test_ice_protection_validation():
    with pytest.raises(ValueError, match="needs zones, heat_s and period_s"):
        ice_protection_power([0, 1], [1, 1], 1.0, 1.0, zones=2)
    with pytest.raises(ValueError, match="exceeds period_s"):
        ice_protection_power([0, 1], [1, 1], 1.0, 1.0, zones=4, heat_s=10, period_s=30)
    with pytest.raises(ValueError, match=">= 0"):
        ice_protection_power([0, 1], [1, 1], -1.0, 1.0)
