"""The one definition of "the peak a rating covers" (solver/ratings.py), shared by solve's rating
checks and the sizing: windows by duration, instantaneous without one, and its invariants."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from powergraph.solver.criteria import peak
from powergraph.solver.ratings import CONTINUOUS_WINDOW_S, rated_peak, rating_windows


def test_rating_windows():
    assert rating_windows([None, 300, 5]) == [300, 300, 5]
    assert rating_windows([None]) == [CONTINUOUS_WINDOW_S]
    assert rating_windows([None, 60]) == [60, 60]
    assert rating_windows([]) == []


def test_rated_peak_by_hand():
    t = np.arange(0.0, 601.0)  # 600 s at 1 s
    x = np.where((t >= 100) & (t < 160), 30.0, 10.0)  # a 60 s pulse of 30 over 10
    assert rated_peak(t, x, None) == 30.0  # instantaneous: the plain rating_W check
    # 300 s window over the pulse: (60·30 + 240·10)/300 = 14 (trapezoidal edges: within 0.1)
    assert rated_peak(t, x, 300) == pytest.approx(14.0, abs=0.1)
    assert rated_peak(t, x, 300) == pytest.approx(float(peak(t, x, 300)), rel=1e-12)
    # a window longer than the run is the run: the average
    assert rated_peak(t, x, 10_000) == pytest.approx(float(np.trapezoid(x, t) / 600), rel=1e-9)


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 8), st.integers(1, 8), st.data())
def test_rated_peak_invariants(window, windows, data):
    """Whatever the window, the peak a rating covers is at most the instantaneous maximum (the
    plain rating_W check is the strictest); where windows tile the run, at least its average
    (a sliding maximum over a tiling window covers every tile)."""
    n = window * windows + 1
    x = np.asarray(data.draw(st.lists(st.floats(0, 1e5, allow_nan=False), min_size=n,
                                      max_size=n)))
    t = np.arange(n, dtype=float)
    top = rated_peak(t, x, None)
    mean = float(np.trapezoid(x, t) / t[-1])
    p = rated_peak(t, x, float(window))
    assert p <= top * (1 + 1e-12) + 1e-9
    assert p >= mean * (1 - 1e-12) - 1e-9
