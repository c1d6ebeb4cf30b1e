"""The reductions over the time grid against hand numbers and invariants (tolerances stated)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from powergraph.errors import ModelError
from powergraph.nodes.laws.engine import fuel_flow_kg_per_s
from powergraph.schema.architecture import FUEL_CAUSES
from powergraph.solver import reductions

RTOL = 1e-12
finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)


def test_integral_by_hand():
    # a ramp 0 → 10 W over 4 s on a non-uniform grid: 20 J (the trapezoid rule is exact)
    t = np.array([0.0, 0.5, 2.0, 4.0])
    assert reductions.integral(t, 2.5 * t) == pytest.approx(20.0, rel=RTOL)
    # rows: a constant 3 W (12 J) and a triangle 0 → 8 → 0 W over 4 s (16 J)
    t = np.array([0.0, 2.0, 4.0])
    np.testing.assert_allclose(reductions.integral(t, [[3.0, 3.0, 3.0], [0.0, 8.0, 0.0]]),
                               [12.0, 16.0], rtol=RTOL)


def test_integral_is_numpys_trapezoid_bitwise_on_both_sides_of_the_compiled_size():
    rng = np.random.default_rng(1)
    for points in (101, reductions.COMPILED_MIN_SIZE // 4 + 3):
        t = np.cumsum(rng.uniform(0.1, 1.0, points))
        y = rng.normal(size=(4, points))  # 4·points elements: below, then above the threshold
        assert np.array_equal(reductions.integral(t, y), np.trapezoid(y, t, axis=-1))


@settings(max_examples=60, deadline=None)
@given(power=finite, duration=st.floats(1e-3, 1e5), points=st.integers(2, 400))
def test_energy_of_a_constant_power_is_p_times_t(power, duration, points):
    t = np.linspace(0.0, duration, points)
    energy = reductions.integral(t, np.full(points, power))
    assert energy == pytest.approx(power * duration, rel=1e-12, abs=1e-9 * abs(power) + 1e-300)


@settings(max_examples=40, deadline=None)
@given(values=st.lists(finite, min_size=3, max_size=60), split=st.floats(0.0, 1.0))
def test_spans_add_up_to_the_whole_flight(values, split):
    """∫ over [t0, τ] + ∫ over [τ, te] = ∫ over the flight, and the running integral ends at it,
    to round-off (1e-9 of the integral of |y|)."""
    y = np.array(values)
    t = np.arange(y.size, dtype=float) ** 1.3  # non-uniform
    c = reductions.cumulative_integral(t, y)
    tau = t[0] + split * (t[-1] - t[0])
    whole = reductions.integral(t, y)
    scale = reductions.integral(t, np.abs(y)) + 1e-300
    parts = reductions.integral_between(t, c, None, tau) + reductions.integral_between(t, c, tau)
    assert abs(parts - whole) <= 1e-9 * scale
    assert abs(c[-1] - whole) <= 1e-9 * scale
    assert c[0] == 0.0


def test_integral_between_interpolates_the_running_integral():
    # y = 2 W on [0, 1] s then 4 W on [1, 2] s as a piecewise-linear history: C = [0, 3, 7] J
    t = np.array([0.0, 1.0, 2.0])
    c = reductions.cumulative_integral(t, [2.0, 4.0, 4.0])
    np.testing.assert_allclose(c, [0.0, 3.0, 7.0], rtol=RTOL)
    assert reductions.integral_between(t, c, 0.5, 1.5) == pytest.approx(3.5, rel=RTOL)
    assert reductions.integral_between(t, c, -5.0, 9.0) == pytest.approx(7.0, rel=RTOL)  # clamped


def test_fuel_burnt_by_hand():
    t = np.linspace(0.0, 3600.0, 361)
    # constant 100 kW for one hour at 0.14 kg/kWh: 14 kg; a ramp 0 → 100 kW: 7 kg (trapezoid exact)
    m_const = fuel_flow_kg_per_s(np.full_like(t, 100e3), 0.14)
    m_ramp = fuel_flow_kg_per_s(100e3 * t / 3600.0, 0.14)
    burnt = reductions.fuel_burnt_kg(t, np.stack([m_const, m_ramp]))
    np.testing.assert_allclose(burnt, [14.0, 7.0], rtol=RTOL)
    assert reductions.fuel_burnt_kg([0.0], [1.0]) == 0.0
    # a constant flow broadcast over three samples: 1 kg/s for 3600 s each
    assert np.array_equal(reductions.fuel_burnt_kg(t, 1.0, (3,)), np.full(3, 3600.0))
    with pytest.raises(ValueError, match="one-dimensional"):
        reductions.fuel_burnt_kg([[0.0, 1.0]], [1.0, 1.0])


@settings(max_examples=40, deadline=None)
@given(levels=st.lists(st.floats(0.0, 10.0), min_size=len(FUEL_CAUSES),
                       max_size=len(FUEL_CAUSES)),
       present=st.lists(st.booleans(), min_size=len(FUEL_CAUSES), max_size=len(FUEL_CAUSES)))
def test_fuel_by_cause_sums_to_the_total(levels, present):
    t = np.linspace(0.0, 100.0, 51)
    flows = {c: level * (1.0 + np.sin(t / 7.0)) for c, level, on in
             zip(FUEL_CAUSES, levels, present, strict=True) if on}
    table = reductions.fuel_by_cause_kg(t, flows)
    assert list(table) == [*FUEL_CAUSES, "total"]
    for cause in FUEL_CAUSES:
        expected = reductions.integral(t, flows[cause]) if cause in flows else 0.0
        assert table[cause] == expected  # the same integral, bitwise
        assert isinstance(table[cause], float)
    whole = reductions.integral(t, sum((flows[c] for c in flows), np.zeros_like(t)))
    assert table["total"] == pytest.approx(float(whole), rel=1e-12, abs=1e-12)


def test_fuel_by_cause_over_samples_keeps_the_sample_axis():
    t = np.linspace(0.0, 10.0, 11)
    table = reductions.fuel_by_cause_kg(t, {"shaft": np.array([[1.0], [2.0]])}, (2,))
    np.testing.assert_allclose(table["shaft"], [10.0, 20.0], rtol=RTOL)
    assert table["bleed"] == 0.0
    np.testing.assert_allclose(table["total"], [10.0, 20.0], rtol=RTOL)


def test_total_sums_in_order_from_zero():
    assert reductions.total([]) == 0.0
    assert reductions.total([1e16, 1.0, -1e16]) == 0.0  # left to right: (1e16 + 1) − 1e16
    np.testing.assert_array_equal(reductions.total([np.array([1.0, 2.0]), 3.0]), [4.0, 5.0])


def test_criteria_by_hand():
    # 1 kW for 10 s with a 5 kW spike on [4, 5] s: E = 10 kJ + the spike's triangle sides and top
    t = np.arange(11.0)
    p = np.full(11, 1e3)
    p[4:6] = 5e3
    table = reductions.criteria(t, p, window_s=2.0)
    energy = 1e3 * 10 + 4e3 * (0.5 + 1.0 + 0.5)  # the excess 4 kW: ramps up, on, down
    assert table["energy_J"] == pytest.approx(energy, rel=RTOL)
    assert table["average_W"] == pytest.approx(energy / 10.0, rel=RTOL)
    assert table["max_W"] == 5e3 and table["min_W"] == 1e3
    assert table["peak_W"] == pytest.approx((1e3 * 2 + 4e3 * 1.5) / 2.0, rel=RTOL)  # [4, 6] s
    assert all(isinstance(v, float) for v in table.values())
    rows = reductions.criteria(t, np.stack([p, 2 * p]), window_s=2.0)
    np.testing.assert_allclose(rows["energy_J"], [energy, 2 * energy], rtol=RTOL)
    with pytest.raises(ModelError, match="window"):
        reductions.criteria(t, p, window_s=20.0)


def test_per_sample_columns_are_copies():
    table = {"a": 1.0, "b": np.array([2.0, 3.0])}
    out = reductions.per_sample(table, 2)
    np.testing.assert_array_equal(out["a"], [1.0, 1.0])
    out["b"][0] = 9.0
    assert table["b"][0] == 2.0
    assert list(reductions.per_sample(table, 2, ["b"])) == ["b"]


def test_exceeds():
    out = np.array([[1.0, 5.0, 2.0], [1.0, 2.0, 3.0]])
    np.testing.assert_array_equal(reductions.exceeds(out, 4.0), [True, False])
    assert not reductions.exceeds(np.array([4.0, 4.0]), 4.0)  # at the rating is not above it


def test_integral_of_one_row_broadcast_over_samples_is_the_row_integral():
    """A flow the same in every sample (stride 0 over the samples) is integrated once: the
    numbers of integrating every row, compiled or not."""
    import numpy as np

    from powergraph.solver import reductions

    t = np.arange(79_201) * 0.1
    row = 1e-2 + 1e-3 * np.sin(t / 30.0)
    block = np.broadcast_to(row, (13, t.size))
    once = reductions.integral(t, block)
    assert once.shape == (13,)
    np.testing.assert_array_equal(once, np.trapezoid(block, t, axis=-1))  # numpy's, row by row
    rows = np.ascontiguousarray(block)  # (np.array would copy it samples-innermost)
    np.testing.assert_array_equal(once, reductions.integral(t, rows))
