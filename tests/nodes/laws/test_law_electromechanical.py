"""DC motor and inverse EMA laws against the Modelica DCPM data and a closed-form inverse."""

from __future__ import annotations

import numpy as np
import pytest

from powergraph.nodes.laws.electromechanical import (
    EmaState,
    dc_motor_voltage,
    ema_input_power,
    ema_inverse,
)


def test_dc_motor_voltage_by_hand():
    # U = R I + L dI/dt + k ω = 0.5·10 + 0.02·100 + 0.1·200 = 5 + 2 + 20 = 27 V
    assert dc_motor_voltage(10.0, 100.0, 200.0, 0.5, 0.02, 0.1) == pytest.approx(27.0, rel=1e-14)
    u = dc_motor_voltage(np.array([[1.0, 2.0]]), 0.0, np.array([[0.0], [10.0]]), 1.0, 0.0, 1.0)
    np.testing.assert_allclose(u, [[1.0, 2.0], [11.0, 12.0]], rtol=1e-15)


# ---------------------------------------------------------------------------------------------
# Modelica Standard Library DcPermanentMagnetData (REFERENCES.md, "Motor reference")


def test_modelica_dcpm_nominal_steady_state():
    """MSL DCPM defaults at nominal steady state, to 0.1 %.

    Ra 0.05 Ω, La 1.5 mH, Jr 0.15 kg·m², ψ = k = 0.6366 V·s/rad, load 63.66 N·m, N = 1, η_g = 1.
    Constant speed ω = 95 V / ψ (a position ramp, φ̈ = 0, so neither inertia nor L acts):
    I = 63.66/0.6366 = 100 A, back-EMF k·ω = 95 V, U = 0.05·100 + 95 = 100 V,
    P_el = U·I = 10 kW, P_mech = τ·ω = 9.5 kW, speed ≈ 1425 rpm, η = 95 %.
    """
    k = 0.6366
    omega = 95.0 / k
    t = np.linspace(0.0, 2.0, 201)
    s = ema_inverse(
        t,
        omega * t,
        np.full_like(t, omega),
        np.zeros_like(t),
        np.full_like(t, 63.66),
        resistance_ohm=0.05,
        inductance_H=1.5e-3,
        torque_constant_Nm_per_A=k,
        inertia_kgm2=0.15,
        gear_ratio=1.0,
        gear_efficiency=1.0,
        electronics_efficiency=1.0,
    )
    rel = 1e-3
    np.testing.assert_allclose(s.current_A, 100.0, rtol=rel)
    np.testing.assert_allclose(s.voltage_V - 0.05 * s.current_A, 95.0, rtol=rel)  # back-EMF
    np.testing.assert_allclose(s.motor_speed_rad_per_s * 60 / (2 * np.pi), 1425.0, rtol=rel)
    np.testing.assert_allclose(s.voltage_V, 100.0, rtol=rel)
    np.testing.assert_allclose(s.motor_power_W, 10e3, rtol=rel)
    np.testing.assert_allclose(s.input_power_W, 10e3, rtol=rel)
    np.testing.assert_allclose(s.surface_power_W, 9.5e3, rtol=rel)
    np.testing.assert_allclose(s.surface_power_W / s.motor_power_W, 0.95, rtol=rel)
    np.testing.assert_allclose(s.current_rate_A_per_s, 0.0, atol=1e-9)
    np.testing.assert_array_equal(s.dissipated_W, 0.0)


# ---------------------------------------------------------------------------------------------
# Closed-form inverse EMA reference

MOTOR = {
    "resistance_ohm": 0.5,
    "inductance_H": 0.02,
    "torque_constant_Nm_per_A": 0.1,
    "inertia_kgm2": 2e-4,
    "viscous_Nms_per_rad": 2e-4,
    "gear_ratio": 80.0,
    "surface_inertia_kgm2": 1.5,
    "electronics_efficiency": 0.92,
}
AMP_RAD, FREQ_HZ, M0_NM, M1_NM, THETA_RAD = 0.2, 2.0, 30.0, 60.0, 0.7
STEP_S = 1e-3
TOL = 5e-3  # 0.5 % of the RMS of the compared quantity


def closed_form(t, gear_efficiency, regeneration, p=MOTOR):
    """The inverse EMA of a sine stroke against a sine hinge moment, by hand.

    Profile, ω = 2πf:
        φ = A sin ωt,  φ̇ = Aω cos ωt,  φ̈ = −Aω² sin ωt,  φ⃛ = −Aω³ cos ωt
        τ_load = M0 + M1 sin(ωt + θ),  dτ_load/dt = M1 ω cos(ωt + θ)
    Surface and gear (c piecewise constant, switching where τ_s·φ̇ changes sign):
        τ_s = J_s φ̈ + τ_load,   dτ_s/dt = J_s φ⃛ + dτ_load/dt
        c = 1/(N η_g) where τ_s φ̇ ≥ 0, else η_g/N;   τ_g = c τ_s
    Motor:
        τ_m = J_m N φ̈ + b N φ̇ + c τ_s,   dτ_m/dt = J_m N φ⃛ + b N φ̈ + c dτ_s/dt (away from switches)
        I = τ_m/k,   dI/dt = (dτ_m/dt)/k,   U = R I + L dI/dt + k N φ̇,   P_m = U I
    Electronics:
        P_in = P_m/η_pe (P_m ≥ 0);  P_m η_pe (P_m < 0, regeneration);  0 (P_m < 0, otherwise,
        then P_diss = −P_m).
    For η_g = 1, c = 1/N everywhere and I is smooth (a sum of sinusoids at ω).
    """
    w = 2 * np.pi * FREQ_HZ
    phi = AMP_RAD * np.sin(w * t)
    d1 = AMP_RAD * w * np.cos(w * t)
    d2 = -AMP_RAD * w**2 * np.sin(w * t)
    d3 = -AMP_RAD * w**3 * np.cos(w * t)
    tau = M0_NM + M1_NM * np.sin(w * t + THETA_RAD)
    dtau = M1_NM * w * np.cos(w * t + THETA_RAD)
    js, jm, b = p["surface_inertia_kgm2"], p["inertia_kgm2"], p["viscous_Nms_per_rad"]
    n, k = p["gear_ratio"], p["torque_constant_Nm_per_A"]
    r, ind, eta_pe = p["resistance_ohm"], p["inductance_H"], p["electronics_efficiency"]
    tau_s = js * d2 + tau
    dtau_s = js * d3 + dtau
    driving = tau_s * d1 >= 0
    c = np.where(driving, 1 / (n * gear_efficiency), gear_efficiency / n)
    tau_m = jm * n * d2 + b * n * d1 + c * tau_s
    dtau_m = jm * n * d3 + b * n * d2 + c * dtau_s
    i = tau_m / k
    di = dtau_m / k
    u = r * i + ind * di + k * n * d1
    pm = u * i
    if regeneration:
        p_in = np.where(pm >= 0, pm / eta_pe, pm * eta_pe)
        diss = np.zeros_like(pm)
    else:
        p_in = np.where(pm >= 0, pm / eta_pe, 0.0)
        diss = np.where(pm >= 0, 0.0, -pm)
    ref = {
        "surface_torque_Nm": tau_s,
        "gear_torque_Nm": c * tau_s,
        "motor_torque_Nm": tau_m,
        "motor_speed_rad_per_s": n * d1,
        "current_A": i,
        "current_rate_A_per_s": di,
        "voltage_V": u,
        "motor_power_W": pm,
        "surface_power_W": tau_s * d1,
        "input_power_W": p_in,
        "dissipated_W": diss,
    }
    return (phi, d1, d2, tau), driving, ref


def run(t, gear_efficiency, regeneration, profile, p=MOTOR):
    phi, d1, d2, tau = profile
    return ema_inverse(
        t, phi, d1, d2, tau, gear_efficiency=gear_efficiency, regeneration=regeneration, **p
    )


def away_from_switches(driving, margin=3):
    """Mask of samples at least ``margin`` samples away from any change of the gear branch."""
    keep = np.ones(driving.shape, dtype=bool)
    for j in np.flatnonzero(driving[1:] != driving[:-1]):
        keep[max(j - margin + 1, 0) : j + margin + 1] = False
    return keep


def assert_rms_close(name, actual, expected, keep):
    a, e = actual[keep], expected[keep]
    rms = np.sqrt(np.mean(e**2))
    if rms == 0.0:
        np.testing.assert_allclose(a, 0.0, atol=1e-9, err_msg=name)
        return
    err = np.max(np.abs(a - e)) / rms
    assert err <= TOL, f"{name}: max error {err:.2e} of RMS {rms:.4g} exceeds {TOL}"


@pytest.mark.parametrize("regeneration", [False, True])
@pytest.mark.parametrize("gear_efficiency", [1.0, 0.75])
def test_ema_closed_form_sine(gear_efficiency, regeneration):
    t = np.arange(0.0, 1.0 + STEP_S / 2, STEP_S)
    profile, driving, ref = closed_form(t, gear_efficiency, regeneration)
    s = run(t, gear_efficiency, regeneration, profile)
    assert isinstance(s, EmaState)
    assert set(s._fields) == set(ref)
    if gear_efficiency == 1.0:
        keep = np.ones(t.shape, dtype=bool)  # I is smooth: compare everywhere, ends included
    else:
        keep = away_from_switches(driving)
        n_switch = np.count_nonzero(driving[1:] != driving[:-1])
        assert n_switch >= 4  # the case really exercises the branch switch...
        assert keep.mean() > 0.9  # ...and still compares most of the record
    for name, expected in ref.items():
        actual = getattr(s, name)
        assert actual.shape == t.shape, name
        assert np.all(np.isfinite(actual)), name
        assert_rms_close(name, actual, expected, keep)
    # the algebraic (non-differentiated) quantities are exact to round-off everywhere
    for name in ("surface_torque_Nm", "gear_torque_Nm", "motor_torque_Nm", "current_A"):
        scale = np.max(np.abs(ref[name]))
        np.testing.assert_allclose(getattr(s, name), ref[name], rtol=0, atol=1e-12 * scale)
    # the case exercises both signs of motor power (motoring and back-driven)
    assert (ref["motor_power_W"] > 0).any() and (ref["motor_power_W"] < 0).any()
    if regeneration:
        assert (s.input_power_W < 0).any()
        np.testing.assert_array_equal(s.dissipated_W, 0.0)
    else:
        assert np.all(s.input_power_W >= 0) and (s.dissipated_W > 0).any()


@pytest.mark.parametrize("regeneration", [False, True])
@pytest.mark.parametrize("gear_efficiency", [1.0, 0.75])
@pytest.mark.parametrize("grid", ["uniform", "non-uniform"])
def test_ema_input_power_is_bitwise_the_full_model(gear_efficiency, regeneration, grid):
    """The solve's fast path (power only) gives exactly the full state's input power, also with
    per-sample parameters and a Monte Carlo current transform."""
    t = np.arange(0.0, 1.0 + STEP_S / 2, STEP_S)
    if grid == "non-uniform":
        t = t + 2e-4 * np.sin(7.0 * t)
    profile, _, ref = closed_form(t, gear_efficiency, regeneration)
    _, d1, d2, tau = profile
    cases = [
        ({}, None),
        ({"torque_constant_Nm_per_A": np.array([[0.08], [0.1]])}, None),
        ({"surface_inertia_kgm2": 0.0, "viscous_Nms_per_rad": 0.0},
         lambda i: np.array([[1.0], [1.1]]) * i + np.array([[0.0], [0.5]])),
    ]
    for override, transform in cases:
        kw = dict(MOTOR, gear_efficiency=gear_efficiency, regeneration=regeneration,
                  current_transform=transform) | override
        full = ema_inverse(t, profile[0], d1, d2, tau, **kw)
        fast = ema_input_power(t, d1, d2, tau, **kw)
        assert fast.shape == full.input_power_W.shape
        np.testing.assert_array_equal(fast, full.input_power_W)
    # and it is the closed form (the comparison of test_ema_closed_form_sine, smooth case)
    if gear_efficiency == 1.0 and grid == "uniform":
        fast = ema_input_power(t, d1, d2, tau, gear_efficiency=1.0, regeneration=regeneration,
                               **MOTOR)
        assert_rms_close("input_power_W", fast, ref["input_power_W"], np.ones(t.shape, bool))


def test_ema_gear_branch_switch_makes_current_discontinuous():
    t = np.arange(0.0, 1.0 + STEP_S / 2, STEP_S)
    profile, driving, _ = closed_form(t, 0.75, False)
    s = run(t, 0.75, False, profile)
    j = np.flatnonzero(driving[1:] != driving[:-1])
    jumps = np.abs(np.diff(s.current_A))
    # the jump at a switch is (1/(N η_g) − η_g/N)·|τ_s|/k, far above the smooth step change
    assert jumps[j].max() > 5 * np.median(jumps)


def test_ema_monte_carlo_broadcast_matches_per_sample_runs():
    t = np.arange(0.0, 0.5 + STEP_S / 2, STEP_S)
    profile, _, _ = closed_form(t, 0.8, True)
    ks = np.array([0.08, 0.1, 0.12])
    p = dict(MOTOR, torque_constant_Nm_per_A=ks[:, None])
    s = run(t, 0.8, True, profile, p)
    assert s.current_A.shape == (3, t.size)
    for m, k in enumerate(ks):
        one = run(t, 0.8, True, profile, dict(MOTOR, torque_constant_Nm_per_A=k))
        for name in EmaState._fields:
            np.testing.assert_allclose(getattr(s, name)[m], getattr(one, name), rtol=1e-13)


def test_ema_current_transform_monte_carlo_uncertainty():
    """I' = α·I + ΔI (one α, ΔI per sample): U = R I' + L dI'/dt + k ω, P_m = U I' (closed form)."""
    t = np.arange(0.0, 1.0 + STEP_S / 2, STEP_S)
    profile, _, ref = closed_form(t, 1.0, True)
    alpha = np.array([[1.0], [1.1]])
    delta = np.array([[0.0], [0.5]])
    s = ema_inverse(
        t,
        *profile,
        gear_efficiency=1.0,
        regeneration=True,
        current_transform=lambda i: alpha * i + delta,
        **MOTOR,
    )
    assert s.current_A.shape == s.input_power_W.shape == s.motor_torque_Nm.shape == (2, t.size)
    i = alpha * ref["current_A"] + delta
    di = alpha * ref["current_rate_A_per_s"]
    u = (
        MOTOR["resistance_ohm"] * i
        + MOTOR["inductance_H"] * di
        + ref["voltage_V"]
        - (
            MOTOR["resistance_ohm"] * ref["current_A"]
            + MOTOR["inductance_H"] * ref["current_rate_A_per_s"]
        )
    )
    keep = np.ones(t.shape, dtype=bool)
    for m in range(2):
        assert_rms_close("current_A", s.current_A[m], i[m], keep)
        assert_rms_close("voltage_V", s.voltage_V[m], u[m], keep)
        assert_rms_close("motor_power_W", s.motor_power_W[m], u[m] * i[m], keep)
        np.testing.assert_array_equal(s.motor_torque_Nm[m], s.motor_torque_Nm[0])
    # sample 0 is the nominal run
    assert_rms_close("input_power_W", s.input_power_W[0], ref["input_power_W"], keep)


def test_ema_accepts_read_only_broadcast_views_and_does_not_write():
    t = np.linspace(0.0, 1.0, 11)
    zero = np.broadcast_to(0.0, t.shape)
    held = np.broadcast_to(100.0, t.shape)
    s = ema_inverse(t, zero, zero, zero, held, gear_efficiency=0.9, **MOTOR)
    # holding 100 N·m at rest: driving branch, I = 100/(80·0.9)/0.1 A, U = R I, P_in = R I²/η_pe
    i = 100.0 / (80 * 0.9) / 0.1
    np.testing.assert_allclose(s.current_A, i, rtol=1e-14)
    np.testing.assert_allclose(s.voltage_V, 0.5 * i, rtol=1e-12)
    np.testing.assert_allclose(s.input_power_W, 0.5 * i**2 / 0.92, rtol=1e-12)
    assert s.current_A.flags.writeable
    assert np.all(held == 100.0)


def test_ema_short_grids():
    for n in (1, 2):
        t = np.arange(n, dtype=float)
        s = ema_inverse(t, t, np.ones(n), np.zeros(n), np.ones(n), gear_efficiency=1.0, **MOTOR)
        assert s.current_rate_A_per_s.shape == (n,)
        np.testing.assert_allclose(s.current_rate_A_per_s, 0.0, atol=1e-12)


@pytest.mark.parametrize(
    ("override", "match"),
    [
        ({"gear_efficiency": 1.2}, "gear_efficiency"),
        ({"gear_efficiency": 0.0}, "gear_efficiency"),
        ({"electronics_efficiency": 0.0}, "electronics_efficiency"),
        ({"torque_constant_Nm_per_A": 0.0}, "torque_constant_Nm_per_A"),
        ({"gear_ratio": -1.0}, "gear_ratio"),
        ({"resistance_ohm": -0.1}, "resistance_ohm"),
        ({"inertia_kgm2": np.nan}, "inertia_kgm2"),
    ],
)
def test_ema_parameter_validation(override, match):
    t = np.linspace(0.0, 1.0, 5)
    kw = dict(MOTOR, gear_efficiency=0.9) | override
    with pytest.raises(ValueError, match=match):
        ema_inverse(t, t, t, t, t, **kw)


def test_ema_time_grid_validation():
    with pytest.raises(ValueError, match="strictly increasing"):
        ema_inverse([0.0, 1.0, 1.0], 0, 0, 0, 0, gear_efficiency=1.0, **MOTOR)
    with pytest.raises(ValueError, match=r"time axis|broadcast"):
        ema_inverse(np.linspace(0, 1, 5), 0, np.zeros(4), 0, 0, gear_efficiency=1.0, **MOTOR)


def test_ema_electronics_by_hand():
    """The one electronics convention of the inverse and the direct EMA models (rtol 1e-15)."""
    from powergraph.nodes.laws.electromechanical import ema_electronics

    p_m = np.array([90.0, 0.0, -100.0])
    p_in, dissipated = ema_electronics(p_m, 0.9, regeneration=False)
    np.testing.assert_allclose(p_in, [100.0, 0.0, 0.0], rtol=1e-15)
    np.testing.assert_allclose(dissipated, [0.0, 0.0, 100.0], rtol=1e-15)
    p_in, dissipated = ema_electronics(p_m, 0.9, regeneration=True)
    np.testing.assert_allclose(p_in, [100.0, 0.0, -90.0], rtol=1e-15)
    assert not dissipated.any()
    np.testing.assert_array_equal(p_m, [90.0, 0.0, -100.0])  # the motor power is left alone
