"""Tests of powergraph.solver.criteria against hand-computed and brute-force references.

Tolerances are stated where they are used. The moving-average kernel differences a cumulative
energy, so its round-off is about ``eps · |E|max / T``: property tests use that bound
(:func:`_tol`) on top of a relative ``1e-9``.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.integrate import quad

from powergraph.errors import ModelError
from powergraph.solver import criteria
from powergraph.solver.criteria import (
    average,
    cumulative_energy,
    energy,
    energy_at,
    filtered_power,
    moving_average,
    node_criteria,
    peak,
)

EPS = float(np.finfo(np.float64).eps)
KEYS = {"average_W", "peak_W", "max_W", "min_W", "energy_J"}


# ----------------------------------------------------------------------------- references


def window_energy(t: np.ndarray, p: np.ndarray, a: float, b: float) -> float:
    """Exact ∫_a^b of the linear interpolant: trapezoid over every breakpoint in [a, b]."""
    inner = t[(t > a) & (t < b)]
    x = np.concatenate([[a], inner, [b]])
    return float(np.trapezoid(np.interp(x, t, p), x))


def brute_moving_average(t: np.ndarray, p: np.ndarray, T: float) -> tuple[np.ndarray, np.ndarray]:
    """Evaluation times t0 + T and the grid points after it (1e-9 relative tolerance)."""
    start = t[0] + T
    close = np.abs(t - start) <= 1e-9 * max(1.0, abs(start))
    after = t[(t > start) & ~close]
    t_out = np.concatenate([t[close][:1] if close.any() else [start], after])
    return t_out, np.array([window_energy(t, p, x - T, x) / T for x in t_out])


def _tol(t: np.ndarray, p: np.ndarray, T: float) -> float:
    """Round-off bound for moving averages [W]: relative 1e-9 plus the cancellation term."""
    scale = float(np.max(np.abs(p))) + 1.0
    duration = float(t[-1] - t[0])
    return 1e-9 * scale + 1e3 * EPS * scale * (duration + abs(t[0]) + abs(t[-1])) / T


# ----------------------------------------------------------------------------- strategies


@st.composite
def series(draw, uniform: bool | None = None, max_points: int = 40):
    """A (t, p) pair: strictly increasing grid (steps 0.01..10 s), powers in ±1 kW."""
    n = draw(st.integers(2, max_points))
    t0 = draw(st.floats(-100.0, 100.0))
    if uniform is None:
        uniform = draw(st.booleans())
    if uniform:
        h = draw(st.floats(0.01, 10.0))
        t = t0 + h * np.arange(n)
    else:
        steps = draw(arrays(np.float64, n - 1, elements=st.floats(0.01, 10.0)))
        t = t0 + np.concatenate([[0.0], np.cumsum(steps)])
    p = draw(arrays(np.float64, n, elements=st.floats(-1e3, 1e3)))
    return t, p


windows = st.floats(1e-3, 1.0)  # as a fraction of the flight duration


# ----------------------------------------------------------------------------- closed forms


def test_constant_power():
    t = np.linspace(0.0, 100.0, 1001)
    p = np.full(t.size, 250.0)
    # Exact in exact arithmetic; 1e-12 relative covers the running sum's round-off.
    np.testing.assert_allclose(cumulative_energy(t, p), 250.0 * t, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(energy(t, p), 25_000.0, rtol=1e-13)
    np.testing.assert_allclose(average(t, p), 250.0, rtol=1e-13)
    for T in (0.1, 1.0, 3.7, 55.55, 100.0):
        np.testing.assert_allclose(peak(t, p, T), 250.0, rtol=1e-11)
        _, pbar = moving_average(t, p, T)
        np.testing.assert_allclose(pbar, 250.0, rtol=1e-11)
        np.testing.assert_allclose(filtered_power(t, p, T), 250.0, rtol=1e-11)
    c = node_criteria(t, p, 1.0)
    assert set(c) == KEYS
    assert c["max_W"] == 250.0 and c["min_W"] == 250.0
    np.testing.assert_allclose(c["energy_J"], 25_000.0, rtol=1e-13)


@pytest.mark.parametrize("slope", [3.0, -3.0])
def test_ramp_closed_form(slope):
    # P = a + b·t on a non-uniform grid: the linear interpolant is P itself, so every result is
    # exact up to round-off (1e-12 relative).
    a, b = 500.0, slope
    rng = np.random.default_rng(3)
    t = np.concatenate([[0.0], np.sort(rng.uniform(0.0, 50.0, 200)), [50.0]])
    p = a + b * t
    E = a * t + b * t**2 / 2
    np.testing.assert_allclose(cumulative_energy(t, p), E, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(energy(t, p), E[-1], rtol=1e-12)
    tau = rng.uniform(0.0, 50.0, 37)
    np.testing.assert_allclose(energy_at(t, p, tau), a * tau + b * tau**2 / 2, rtol=1e-12)

    T = 2.345  # not a grid spacing
    t_out, pbar = moving_average(t, p, T)
    assert t_out[0] == pytest.approx(T, abs=1e-12)
    np.testing.assert_array_equal(t_out[1:], t[t > T])
    np.testing.assert_allclose(pbar, a + b * (t_out - T / 2), rtol=1e-11)
    expected_peak = a + b * (50.0 - T / 2) if b > 0 else a + b * T / 2
    np.testing.assert_allclose(peak(t, p, T), expected_peak, rtol=1e-11)

    # Partial windows before t0 + T: the average since t0, a + b·t/2 (and P0 at t0).
    filt = filtered_power(t, p, T)
    early = t < T
    np.testing.assert_allclose(filt[early], a + b * t[early] / 2, rtol=1e-11)
    np.testing.assert_allclose(filt[~early], a + b * (t[~early] - T / 2), rtol=1e-11)
    assert filt[0] == p[0]


def test_spike_shorter_than_window_adds_its_energy_over_T():
    # Baseline 100 W on a 0.01 s grid over 10 s; the samples 5.00..5.10 s (11 points) at 1100 W.
    # Excess energy of the interpolant, by hand: plateau 0.10 s · 1000 W = 100 J, plus two ramps
    # (4.99..5.00 and 5.10..5.11 s) of ½ · 0.01 s · 1000 W = 5 J each: 110 J.
    t = np.linspace(0.0, 10.0, 1001)
    p = np.full(t.size, 100.0)
    p[500:511] = 1100.0
    spike_J = 110.0
    c = node_criteria(t, p, 1.0)
    np.testing.assert_allclose(c["peak_W"], 100.0 + spike_J / 1.0, rtol=1e-12)  # 210 W, not 1100
    np.testing.assert_allclose(peak(t, p, 2.0), 100.0 + spike_J / 2.0, rtol=1e-12)
    np.testing.assert_allclose(peak(t, p, 0.777), 100.0 + spike_J / 0.777, rtol=1e-12)
    assert c["max_W"] == 1100.0 and c["min_W"] == 100.0
    np.testing.assert_allclose(c["energy_J"], 100.0 * 10.0 + spike_J, rtol=1e-13)
    np.testing.assert_allclose(c["average_W"], 100.0 + spike_J / 10.0, rtol=1e-13)
    # A window shorter than the plateau fits inside it: the peak is the spike's height.
    np.testing.assert_allclose(peak(t, p, 0.05), 1100.0, rtol=1e-12)


def test_sine_moving_average_maximum():
    # P = c + A·sin(2πft): P̄_T(t) = c + A·sinc(fT)·sin(2πf(t − T/2)), max c + A·|sinc(fT)|
    # (numpy's normalised sinc). Linear interpolation on h = 1 ms changes a window integral by
    # at most A·(2πf)²·h²/12 ≈ 2e-7·A and sampling the maximum on the grid by at most
    # ½·A·(2πf)²·(h/2)² ≈ 3e-7·A: tolerance 2e-6·A.
    A, c, f = 1000.0, 500.0, 0.25
    t = np.linspace(0.0, 20.0, 20_001)
    p = c + A * np.sin(2 * np.pi * f * t)
    for T in (0.7, 0.7305, 3.1):
        expected = c + A * abs(np.sinc(f * T))
        np.testing.assert_allclose(peak(t, p, T), expected, atol=2e-6 * A)
        t_out, pbar = moving_average(t, p, T)
        analytic = c + A * np.sinc(f * T) * np.sin(2 * np.pi * f * (t_out - T / 2))
        np.testing.assert_allclose(pbar, analytic, atol=1e-6 * A)


# ----------------------------------------------------------------------------- windows


def test_whole_flight_window_is_exactly_the_average():
    t = np.linspace(0.0, 3600.0, 36_001)
    p = 1e4 + 3e3 * np.sin(t / 7.0) + np.random.default_rng(0).normal(0, 500, t.size)
    avg = average(t, p)
    assert peak(t, p, 3600.0) == avg
    assert peak(t, p, t[-1] - t[0]) == avg
    assert peak(t, p, 3600.0 * (1 + 4 * EPS)) == avg  # round-off above the duration is accepted
    assert node_criteria(t, p, 3600.0)["peak_W"] == node_criteria(t, p, 3600.0)["average_W"]
    t_out, pbar = moving_average(t, p, 3600.0)
    assert t_out.tolist() == [3600.0]
    assert pbar.tolist() == [float(avg)]
    np.testing.assert_allclose(filtered_power(t, p, 3600.0)[-1], avg, rtol=1e-12)


def test_non_uniform_grid_window_not_a_step_multiple_against_quad():
    # Brute force: scipy quad of np.interp with every breakpoint given, 1e-13 tolerances;
    # compared at 1e-10 relative (the result is an exact integral, so this is round-off only).
    rng = np.random.default_rng(7)
    t = np.concatenate([[0.0], np.sort(rng.uniform(0.0, 30.0, 58)), [30.0]])
    p = rng.uniform(-200.0, 800.0, t.size)
    T = 2.345
    t_out, pbar = moving_average(t, p, T)

    def integral(a: float, b: float) -> float:
        inner = t[(t > a) & (t < b)]
        value, _ = quad(
            lambda x: np.interp(x, t, p), a, b, points=inner, epsabs=1e-13, epsrel=1e-13, limit=500
        )
        return value

    reference = np.array([integral(x - T, x) for x in t_out]) / T
    assert t_out[0] == pytest.approx(T) and np.all(np.diff(t_out) > 0)
    np.testing.assert_array_equal(t_out[1:], t[t > T])
    np.testing.assert_allclose(pbar, reference, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(peak(t, p, T), reference.max(), rtol=1e-10)
    tau = rng.uniform(0.0, 30.0, 20)
    ref_tau = [integral(0.0, x) for x in tau]
    np.testing.assert_allclose(energy_at(t, p, tau), ref_tau, rtol=1e-10, atol=1e-9)


@pytest.mark.parametrize(
    "make_grid",
    [
        lambda: np.arange(0.0, 100.0001, 0.1),
        lambda: np.linspace(0.0, 100.0, 1001),
        lambda: np.concatenate([[0.0], np.cumsum(np.full(1000, 0.1))]),  # drifting round-off
        lambda: 3600.0 + np.linspace(0.0, 100.0, 1001),
    ],
)
def test_step_multiple_window_is_found_despite_round_off(make_grid):
    t = make_grid()
    p = np.random.default_rng(1).uniform(0.0, 1.0, t.size)
    for m in (1, 3, 10, 7):
        T = m * 0.1
        t_out, pbar = moving_average(t, p, T)
        assert t_out.size == t.size - m  # no extra, no duplicated point
        np.testing.assert_array_equal(t_out, t[m:])
        ref = np.array([window_energy(t, p, t[j - m], t[j]) for j in range(m, t.size)]) / T
        np.testing.assert_allclose(pbar, ref, rtol=1e-9)


def test_uniform_grid_window_not_a_step_multiple():
    t = np.linspace(0.0, 10.0, 101)
    p = np.random.default_rng(2).uniform(-1.0, 1.0, t.size)
    T = 0.25
    t_out, pbar = moving_average(t, p, T)
    assert t_out.size == t.size - 3 + 1
    assert t_out[0] == pytest.approx(0.25)
    _, ref = brute_moving_average(t, p, T)
    np.testing.assert_allclose(pbar, ref, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf"), 12.0, 10.001, "abc", None])
@pytest.mark.parametrize("func", [peak, moving_average, filtered_power, node_criteria])
def test_bad_window_raises_model_error(func, bad):
    t = np.linspace(0.0, 10.0, 101)
    p = np.ones(t.size)
    with pytest.raises(ModelError) as info:
        func(t, p, bad)
    assert info.value.loc == ("window_s",)
    assert "window" in info.value.message and "10 s" in info.value.message  # the duration
    if bad in (12.0, 10.001):
        assert f"{bad:g} s" in info.value.message


def test_bad_inputs_raise_model_error():
    with pytest.raises(ModelError):
        energy([0.0, 1.0, 1.0], [1.0, 2.0, 3.0])  # not strictly increasing
    with pytest.raises(ModelError):
        energy([0.0], [1.0])  # one point
    with pytest.raises(ModelError):
        energy([0.0, 1.0], [[1.0, 2.0, 3.0]])  # time not on the last axis
    with pytest.raises(ModelError) as info:
        energy_at([0.0, 1.0], [1.0, 2.0], [1.5])
    assert info.value.loc == ("tau",)


# ----------------------------------------------------------------------------- shapes


def test_leading_axes_match_row_by_row():
    rng = np.random.default_rng(5)
    t = np.concatenate([[0.0], np.sort(rng.uniform(0.0, 20.0, 150)), [20.0]])
    p = rng.normal(100.0, 30.0, (2, 3, t.size))
    tau = rng.uniform(0.0, 20.0, 9)
    for T in (1.0, 1.2345):
        c = node_criteria(t, p, T)
        t_out, pbar = moving_average(t, p, T)
        filt = filtered_power(t, p, T)
        assert all(v.shape == (2, 3) for v in c.values())
        assert pbar.shape == (2, 3, t_out.size) and filt.shape == p.shape
        for i in range(2):
            for j in range(3):
                row = p[i, j]
                # Every reduction runs the same operations on a row whatever the batch around
                # it (no BLAS): identical, bitwise.
                rc = node_criteria(t, row, T)
                for key in KEYS:
                    assert c[key][i, j] == rc[key]
                np.testing.assert_array_equal(pbar[i, j], moving_average(t, row, T)[1])
                np.testing.assert_array_equal(filt[i, j], filtered_power(t, row, T))
                np.testing.assert_array_equal(cumulative_energy(t, p)[i, j], cumulative_energy(t, row))
                np.testing.assert_array_equal(energy_at(t, p, tau)[i, j], energy_at(t, row, tau))


def test_one_dimensional_power_gives_zero_dimensional_arrays():
    t = np.linspace(0.0, 1.0, 11)
    c = node_criteria(t, np.arange(11.0), 0.5)
    assert all(isinstance(v, np.ndarray) and v.shape == () for v in c.values())
    assert isinstance(peak(t, np.arange(11.0), 1.0), np.ndarray)
    assert energy_at(t, np.arange(11.0), 0.5).shape == ()
    assert energy_at(t, np.ones((4, 11)), [[0.1, 0.2], [0.3, 0.4]]).shape == (4, 2, 2)


def test_blocking_and_batch_split_do_not_change_any_number(monkeypatch):
    # Monte Carlo runs must give the same numbers whatever the chunking: bitwise.
    rng = np.random.default_rng(11)
    t = np.linspace(0.0, 50.0, 501)
    p = rng.normal(0.0, 1.0, (7, t.size))
    windows_s = (1.0, 1.23, 50.0)
    expected = {T: node_criteria(t, p, T) for T in windows_s}
    split = {T: [node_criteria(t, p[:3], T), node_criteria(t, p[3:], T)] for T in windows_s}
    monkeypatch.setattr(criteria, "_BLOCK_BYTES", 2 * 8 * t.size)  # 2 rows per block
    for T, value in expected.items():
        blocked = node_criteria(t, p, T)
        for key in KEYS:
            np.testing.assert_array_equal(blocked[key], value[key])
            joined = np.concatenate([split[T][0][key], split[T][1][key]])
            np.testing.assert_array_equal(joined, value[key])
    np.testing.assert_array_equal(energy(t, p), expected[1.0]["energy_J"])
    np.testing.assert_array_equal(average(t, p), expected[1.0]["average_W"])
    np.testing.assert_array_equal(peak(t, p, 1.23), expected[1.23]["peak_W"])
    assert peak(t, p[:0], 1.0).shape == (0,)
    assert node_criteria(t, p[:0], 1.0)["max_W"].shape == (0,)


def test_energy_at_grid_points_is_the_cumulative_energy():
    rng = np.random.default_rng(4)
    t = np.concatenate([[0.0], np.sort(rng.uniform(0.0, 5.0, 40)), [5.0]])
    p = rng.normal(0.0, 1.0, (3, t.size))
    np.testing.assert_array_equal(energy_at(t, p, t), cumulative_energy(t, p))
    np.testing.assert_array_equal(energy_at(t, p, t[::-1]), cumulative_energy(t, p)[:, ::-1])


# ----------------------------------------------------------------------------- properties


@settings(deadline=None, max_examples=150)
@given(series(), windows)
def test_property_bounds(data, fraction):
    t, p = data
    T = fraction * (t[-1] - t[0])
    c = node_criteria(t, p, T)
    tol = _tol(t, p, T)
    assert c["min_W"] - tol <= c["average_W"] <= c["max_W"] + tol
    assert c["min_W"] - tol <= c["peak_W"] <= c["max_W"] + tol
    _, pbar = moving_average(t, p, T)
    assert np.all(pbar >= c["min_W"] - tol) and np.all(pbar <= c["max_W"] + tol)
    assert c["peak_W"] == pbar.max()


@settings(deadline=None, max_examples=150)
@given(series(), windows)
def test_property_against_exact_reference(data, fraction):
    t, p = data
    T = fraction * (t[-1] - t[0])
    t_out, pbar = moving_average(t, p, T)
    ref_t, ref = brute_moving_average(t, p, T)
    assume(t_out.size == ref_t.size)  # the reference's own grid-point test may differ
    tol = _tol(t, p, T)
    np.testing.assert_allclose(t_out, ref_t, rtol=0, atol=1e-9 * (1 + abs(t[-1])))
    np.testing.assert_allclose(pbar, ref, rtol=0, atol=tol)
    np.testing.assert_allclose(peak(t, p, T), ref.max(), rtol=0, atol=tol)
    # filtered_power is the same moving average on the grid points t >= t0 + T.
    extra = int(not np.any(t == t_out[0]))  # t0 + T itself is not a grid point
    on_grid = pbar.size - extra
    filt = filtered_power(t, p, T)
    np.testing.assert_allclose(filt[t.size - on_grid :], pbar[extra:], rtol=0, atol=tol)


@settings(deadline=None, max_examples=100)
@given(series(), st.floats(0.0, 1.0))
def test_property_energy_at(data, fraction):
    t, p = data
    tau = t[0] + fraction * (t[-1] - t[0])
    ref = window_energy(t, p, t[0], tau) if tau > t[0] else 0.0
    scale = (np.max(np.abs(p)) + 1.0) * (t[-1] - t[0])
    np.testing.assert_allclose(energy_at(t, p, tau), ref, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(energy(t, p), cumulative_energy(t, p)[-1], rtol=0, atol=1e-12 * scale)


@settings(deadline=None, max_examples=150)
@given(series(), windows, st.floats(0.01, 100.0), st.floats(-1e3, 1e3))
def test_property_scaling_and_shift(data, fraction, k, c):
    # Linear in P for k > 0, and a constant offset passes through: exact in exact arithmetic.
    t, p = data
    T = fraction * (t[-1] - t[0])
    base = peak(t, p, T)
    tol = _tol(t, p, T)
    np.testing.assert_allclose(peak(t, k * p, T), k * base, rtol=0, atol=k * tol)
    np.testing.assert_allclose(peak(t, p + c, T), base + c, rtol=0, atol=_tol(t, p + c, T))


@settings(deadline=None, max_examples=150)
@given(series(), st.integers(1, 6))
def test_property_partition_windows(data, k):
    # T = D/k splits the flight into k windows whose average is the flight average, so the peak
    # (their maximum or more) is ≥ the average when those windows are evaluated: always for
    # k ≤ 2 (they end at t0 + T and te), and on a uniform grid whose step divides T. (The peak
    # is NOT ≥ the average in general, nor monotone in T.)
    t, p = data
    n = t.size
    uniform = np.allclose(np.diff(t), t[1] - t[0], rtol=1e-9, atol=0)
    assume(k <= 2 or (uniform and (n - 1) % k == 0))
    D = t[-1] - t[0]
    c = node_criteria(t, p, D / k)
    tol = _tol(t, p, D / k)
    assert c["peak_W"] >= c["average_W"] - tol
    if k == 1:
        assert c["peak_W"] == c["average_W"]


@settings(deadline=None, max_examples=100)
@given(series(uniform=True), st.integers(1, 39))
def test_property_time_reversal_on_uniform_grid(data, m):
    # With T a multiple of a uniform step the windows are all grid-aligned windows, a set that
    # reversing time maps onto itself.
    t, p = data
    assume(m < t.size)
    T = m * (t[1] - t[0])
    np.testing.assert_allclose(peak(t, p[::-1], T), peak(t, p, T), rtol=0, atol=_tol(t, p, T))


def test_peak_is_not_monotone_and_can_be_below_the_average():
    # Power at both ends only: every window of 0.6·D misses one end, so the peak is below the
    # average and rises when the window grows to the whole flight.
    t = np.linspace(0.0, 10.0, 1001)
    p = np.where((t <= 1.0) | (t >= 9.0), 1.0, 0.0)
    assert peak(t, p, 6.0) < average(t, p)
    assert peak(t, p, 6.0) < peak(t, p, 10.0)


# ----------------------------------------------------------------------------- fast paths


@pytest.mark.parametrize("steps", [1, 2, 3, 7, 10, 64, 97, 127, 600])
def test_whole_step_windows_by_doubling_match_the_running_sum(monkeypatch, steps):
    """A uniform grid and T = w·h: sliding sums by doubling (w ≲ 100) against the running-sum
    path and the exact reference; the energy by the uniform formula against np.trapezoid."""
    rng = np.random.default_rng(steps)
    t = 2.0 + 0.1 * np.arange(1201)
    p = rng.normal(1e3, 300.0, (3, t.size))
    T = steps * 0.1
    fast = node_criteria(t, p, T)
    monkeypatch.setattr(criteria, "_MAX_DOUBLINGS", 0)  # force the running sum
    slow = node_criteria(t, p, T)
    tol = _tol(t, p, T)
    for key in ("peak_W", "average_W", "energy_J"):
        np.testing.assert_allclose(fast[key], slow[key], rtol=1e-12, atol=tol)
    np.testing.assert_allclose(fast["energy_J"], np.trapezoid(p, t, axis=-1), rtol=1e-13)
    for row in range(3):
        _, ref = brute_moving_average(t, p[row], T)
        np.testing.assert_allclose(fast["peak_W"][row], ref.max(), rtol=0, atol=tol)


def test_constant_rows_in_closed_form():
    t = np.linspace(0.0, 10.0, 101)
    p = np.broadcast_to(np.array([[250.0], [-3.0]]), (2, t.size))  # stride 0 along time
    c = node_criteria(t, p, 1.0)
    materialized = node_criteria(t, np.array(p), 1.0)
    np.testing.assert_array_equal(c["max_W"], [250.0, -3.0])
    np.testing.assert_array_equal(c["peak_W"], [250.0, -3.0])
    np.testing.assert_array_equal(c["energy_J"], [2500.0, -30.0])
    for key in KEYS:
        np.testing.assert_allclose(c[key], materialized[key], rtol=1e-14)
    whole = node_criteria(t, p, 10.0)
    np.testing.assert_array_equal(whole["peak_W"], whole["average_W"])
