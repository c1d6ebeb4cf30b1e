"""The engine-deck interpolation law against hand cases and invariants."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from powergraph.nodes.laws.engine_deck import deck_interpolate

ALT = [0.0, 6000.0, 10000.0]
THRUST = [5000.0, 20000.0]
# f(h, F) = 0.2 - 5e-6 h - 1e-6 F + 1e-10 h F: bilinear, so interpolation reproduces it exactly
TABLE = [[0.2 - 5e-6 * h - 1e-6 * f + 1e-10 * h * f for f in THRUST] for h in ALT]


def exact(h: float, f: float) -> float:
    return 0.2 - 5e-6 * h - 1e-6 * f + 1e-10 * h * f


def test_hand_case_bilinear() -> None:
    # (3000 m, 12 500 N): halfway in altitude and thrust of the first cell; by hand the four
    # corners 0.195, 0.180, 0.168, 0.162 average to 0.176 25 = f(3000, 12500)
    value, outside = deck_interpolate([ALT, THRUST], TABLE, [3000.0, 12500.0])
    corners = [TABLE[0][0], TABLE[0][1], TABLE[1][0], TABLE[1][1]]
    assert value == pytest.approx(sum(corners) / 4, rel=1e-14)
    assert value == pytest.approx(0.17625, rel=1e-12)
    assert not outside


def test_exact_at_grid_points_and_bilinear_between() -> None:
    h = np.array([0.0, 6000.0, 10000.0, 1234.0, 8000.0, 9999.0])
    f = np.array([5000.0, 20000.0, 5000.0, 7777.0, 15000.0, 19999.0])
    value, outside = deck_interpolate([ALT, THRUST], TABLE, [h, f])
    np.testing.assert_allclose(value, [exact(a, b) for a, b in zip(h, f, strict=True)],
                               rtol=1e-13)
    assert not outside.any()
    grid_value, _ = deck_interpolate([ALT, THRUST], TABLE, [np.array(ALT)[:, None],
                                                            np.array(THRUST)[None, :]])
    np.testing.assert_array_equal(grid_value, np.array(TABLE))  # bitwise at the grid points


def test_clamped_outside_the_axes_and_flagged() -> None:
    h = np.array([-500.0, 12000.0, 5000.0])
    f = np.array([10000.0, 10000.0, 30000.0])
    value, outside = deck_interpolate([ALT, THRUST], TABLE, [h, f])
    np.testing.assert_allclose(value, [exact(0, 10000), exact(10000, 10000), exact(5000, 20000)],
                               rtol=1e-13)
    assert outside.all()


def test_missing_corner_uses_the_valid_ones_and_is_flagged() -> None:
    table = np.array(TABLE)
    table[2, 1] = np.nan  # no data at 10 000 m, 20 000 N (beyond the engine's thrust there)
    # inside the untouched cell: ordinary interpolation, not flagged
    value, outside = deck_interpolate([ALT, THRUST], table, [3000.0, 12500.0])
    assert value == pytest.approx(exact(3000, 12500), rel=1e-13) and not outside
    # on the edge at 10 000 m, halfway in thrust: only the 5 000 N corner is valid
    value, outside = deck_interpolate([ALT, THRUST], table, [10000.0, 12500.0])
    assert value == pytest.approx(table[2, 0], rel=1e-14) and outside
    # exactly on a valid grid point next to the hole: exact, not flagged (zero weight)
    value, outside = deck_interpolate([ALT, THRUST], table, [10000.0, 5000.0])
    assert value == table[2, 0] and not outside
    # in the cell of the hole: the three valid corners renormalised
    value, outside = deck_interpolate([ALT, THRUST], table, [8000.0, 12500.0])
    w = {(1, 0): 0.25, (1, 1): 0.25, (2, 0): 0.25}
    assert value == pytest.approx(sum(v * table[k] for k, v in w.items()) / 0.75, rel=1e-13)
    assert outside


def test_all_corners_missing_takes_the_nearest_data() -> None:
    table = np.full((3, 3), np.nan)
    table[0, 0], table[2, 0] = 1.0, 2.0
    axes = [[0.0, 1.0, 2.0], [0.0, 10.0, 20.0]]
    # (2, 20): the cell's corners (1..2, 10..20) are all empty; nearest data (2, 0) in scaled
    # coordinates (distance 1) rather than (0, 0) (distance sqrt 2)
    value, outside = deck_interpolate(axes, table, [np.array([2.0, 0.4, np.nan]),
                                                    np.array([20.0, 18.0, 5.0])])
    assert value[0] == 2.0 and value[1] == 1.0 and np.isnan(value[2])
    assert outside.all()
    scalar, flagged = deck_interpolate(axes, table, [2.0, 20.0])  # a 0-d query too
    assert scalar.shape == () and scalar == 2.0 and flagged


def test_single_value_axis_is_constant_along_it() -> None:
    value, outside = deck_interpolate([[10668.0], [0.6, 0.8]], [[0.16, 0.14]],
                                      [np.array([10668.0, 0.0]), np.array([0.7, 0.7])])
    np.testing.assert_allclose(value, [0.15, 0.15], rtol=1e-14)
    assert outside.tolist() == [False, True]


def test_three_axes_broadcast_over_samples_and_time() -> None:
    axes = [[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]]
    table = np.arange(8.0).reshape(2, 2, 2)  # f = 4x + 2y + z, trilinear
    x = np.linspace(0, 1, 7)
    y = np.full((3, 1), 0.5)
    value, outside = deck_interpolate(axes, table, [x, y, 0.25])
    assert value.shape == (3, 7) and outside.shape == (3, 7)
    np.testing.assert_allclose(value, np.broadcast_to(4 * x + 1.0 + 0.25, (3, 7)), rtol=1e-14)


@pytest.mark.parametrize("axes, table, points, message", [
    ([[0.0, 1.0]], [1.0, 2.0, 3.0], [0.5], "values along axis 0"),
    ([[0.0, 0.0]], [1.0, 2.0], [0.5], "strictly increasing"),
    ([[0.0, 1.0]], [1.0, 2.0], [0.5, 0.5], "coordinates"),
    ([[0.0, np.inf]], [1.0, 2.0], [0.5], "finite"),
])
def test_refuses_bad_tables(axes, table, points, message) -> None:
    with pytest.raises(ValueError, match=message):
        deck_interpolate(axes, table, points)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.05, 0.4), min_size=6, max_size=6),
       st.floats(-2000.0, 14000.0), st.floats(0.0, 30000.0))
def test_value_within_the_corner_range(values, h, f) -> None:
    """Multilinear interpolation is a convex combination: never outside the table's range."""
    table = np.array(values).reshape(3, 2)
    value, outside = deck_interpolate([ALT, THRUST], table, [h, f])
    assert table.min() - 1e-15 <= value <= table.max() + 1e-15
    assert bool(outside) == (not (ALT[0] <= h <= ALT[-1] and THRUST[0] <= f <= THRUST[-1]))


# a table with holes: NaN corners, and a cell with no data at all (nearest-point fallback)
HOLED = np.array([[0.30, np.nan, 0.26], [0.28, np.nan, np.nan], [0.25, 0.24, np.nan]])
HOLED_ALT = [0.0, 6000.0, 10000.0]
HOLED_THRUST = [5000.0, 12000.0, 20000.0]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.sampled_from([-100.0, 0.0, 2500.0, 6000.0, 8000.0, 9500.0,
                                           12000.0, float("nan")]),
                          st.sampled_from([4000.0, 5000.0, 9000.0, 12000.0, 16000.0, 20000.0]),
                          st.integers(1, 6)),
                min_size=1, max_size=12))
def test_runs_of_repeated_points_give_each_point_its_own_value(runs) -> None:
    # a mission holds its operating point for many steps; the deck locates each run once
    # (DeckCell.expand): every point must read bitwise what it reads alone
    h = np.repeat([r[0] for r in runs], [r[2] for r in runs])
    f = np.repeat([r[1] for r in runs], [r[2] for r in runs])
    value, outside = deck_interpolate([HOLED_ALT, HOLED_THRUST], HOLED, [h, f])
    alone = [deck_interpolate([HOLED_ALT, HOLED_THRUST], HOLED, [a, b])
             for a, b in zip(h, f, strict=True)]
    np.testing.assert_array_equal(value, [float(v) for v, _ in alone])
    np.testing.assert_array_equal(outside, [bool(o) for _, o in alone])
    assert value.shape == outside.shape == h.shape


def test_runs_keep_leading_sample_axes() -> None:
    h = np.array([[0.0, 0.0, 0.0, 6000.0], [6000.0, 6000.0, 9500.0, 9500.0]])
    f = np.full((2, 4), 9000.0)
    value, outside = deck_interpolate([HOLED_ALT, HOLED_THRUST], HOLED, [h, f])
    assert value.shape == (2, 4)
    for i in range(2):
        row, row_outside = deck_interpolate([HOLED_ALT, HOLED_THRUST], HOLED, [h[i], f[i]])
        np.testing.assert_array_equal(value[i], row)
        np.testing.assert_array_equal(outside[i], row_outside)
