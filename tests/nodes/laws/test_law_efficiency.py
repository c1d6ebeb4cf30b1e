"""Efficiency and loss laws against hand-computed values (1e-12 relative unless stated)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from powergraph.nodes.laws.efficiency import (
    PowerFlow,
    constant_efficiency,
    efficiency_map,
    loss_polynomial,
)

RTOL = 1e-12


def identity_error(out, flow: PowerFlow) -> np.ndarray:
    """|P_in − (P_out + P_loss + P_diss)| normalised by the largest magnitude involved."""
    out = np.asarray(out, dtype=float)
    scale = np.maximum.reduce(
        [np.abs(out), np.abs(flow.input_W), np.abs(flow.loss_W), np.abs(flow.dissipated_W)]
    )
    err = np.abs(flow.input_W - (out + flow.loss_W + flow.dissipated_W))
    return np.where(scale > 0, err / np.where(scale > 0, scale, 1.0), err)


# ------------------------------------------------------------------------------ constant η


def test_constant_efficiency_by_hand():
    out = np.array([900.0, 0.0, -1000.0])
    f = constant_efficiency(out, 0.9)
    # 900/0.9 = 1000 W drawn, 100 W lost;
    # -1000 W back-fed to a one-way node: 0 drawn, 1000 W dissipated
    np.testing.assert_allclose(f.input_W, [1000.0, 0.0, 0.0], rtol=RTOL)
    np.testing.assert_allclose(f.loss_W, [100.0, 0.0, 0.0], rtol=RTOL, atol=1e-12)
    np.testing.assert_allclose(f.dissipated_W, [0.0, 0.0, 1000.0], rtol=RTOL)


def test_constant_efficiency_bidirectional_by_hand():
    f = constant_efficiency([-1000.0, 900.0], 0.9, bidirectional=True)
    # back-flow: P_in = -1000*0.9 = -900 W returned upstream, loss 1000*(1-0.9) = 100 W
    np.testing.assert_allclose(f.input_W, [-900.0, 1000.0], rtol=RTOL)
    np.testing.assert_allclose(f.loss_W, [100.0, 100.0], rtol=1e-10)
    np.testing.assert_array_equal(f.dissipated_W, [0.0, 0.0])


def test_constant_efficiency_scalar_in_ndarray_out_and_broadcast():
    f = constant_efficiency(500.0, 0.5)
    assert isinstance(f.input_W, np.ndarray) and f.input_W.shape == ()
    assert f.input_W == pytest.approx(1000.0, rel=RTOL)
    # Monte Carlo: one η per sample (leading axis) against a time history (last axis)
    eta = np.array([[0.5], [1.0]])
    g = constant_efficiency(np.array([100.0, 200.0, 300.0]), eta)
    assert g.input_W.shape == (2, 3)
    np.testing.assert_allclose(g.input_W, [[200.0, 400.0, 600.0], [100.0, 200.0, 300.0]])


@pytest.mark.parametrize("eta", [0.0, -0.1, 1.01, np.nan, [0.9, 1.2]])
def test_constant_efficiency_rejects_bad_eta(eta):
    with pytest.raises(ValueError, match=r"\(0, 1\]"):
        constant_efficiency(1.0, eta)


# ------------------------------------------------------------------------------ polynomial


def test_loss_polynomial_by_hand():
    # a = 50 W, b = 0.02, c = 1e-5 /W; P_out = 1000 W: loss = 50 + 20 + 10 = 80 W
    f = loss_polynomial([1000.0, 0.0, -1000.0], 50.0, 0.02, 1e-5)
    np.testing.assert_allclose(f.input_W, [1080.0, 50.0, 0.0], rtol=RTOL)
    np.testing.assert_allclose(f.loss_W, [80.0, 50.0, 0.0], rtol=RTOL)
    np.testing.assert_allclose(f.dissipated_W, [0.0, 0.0, 1000.0], rtol=RTOL)


def test_loss_polynomial_bidirectional_by_hand():
    # back-flow 1000 W: losses 80 W are taken from it, -920 W reach upstream
    # back-flow 20 W with a 50 W fixed loss: the node still draws 50 + 0.4 + 0.004 - 20 = 30.404 W
    f = loss_polynomial([-1000.0, -20.0], 50.0, 0.02, 1e-5, bidirectional=True)
    np.testing.assert_allclose(f.input_W, [-920.0, 30.404], rtol=RTOL)
    np.testing.assert_allclose(f.loss_W, [80.0, 50.404], rtol=RTOL)
    np.testing.assert_array_equal(f.dissipated_W, [0.0, 0.0])


def test_loss_polynomial_rejects_negative_coefficients():
    with pytest.raises(ValueError, match="fixed_W"):
        loss_polynomial(1.0, fixed_W=-1.0)
    with pytest.raises(ValueError, match="quadratic_per_W"):
        loss_polynomial(1.0, quadratic_per_W=-1e-6)


# ------------------------------------------------------------------------------ map


LF = [0.0, 0.5, 1.0]
ETA = [0.80, 0.90, 0.95]


def test_efficiency_map_by_hand():
    # rating 10 kW; |P|/rating = 0.25 → η = 0.85; 0.75 → 0.925; 2.0 clamps at 0.95;
    # back-flow uses η at |P|
    out = np.array([2500.0, 7500.0, 20000.0, -2500.0])
    f = efficiency_map(out, 10_000.0, LF, ETA)
    np.testing.assert_allclose(f.input_W, [2500 / 0.85, 7500 / 0.925, 20000 / 0.95, 0.0], rtol=RTOL)
    np.testing.assert_allclose(f.dissipated_W, [0.0, 0.0, 0.0, 2500.0], rtol=RTOL)
    g = efficiency_map(-2500.0, 10_000.0, LF, ETA, bidirectional=True)
    assert g.input_W == pytest.approx(-2500 * 0.85, rel=RTOL)
    assert g.loss_W == pytest.approx(2500 * 0.15, rel=1e-10)


def test_efficiency_map_at_one_stays_at_most_one():
    f = efficiency_map(np.linspace(0, 1e4, 1001), 1e4, [0.0, 0.3, 1.0], [0.7, 1.0, 1.0])
    assert np.all(f.input_W >= np.linspace(0, 1e4, 1001))
    assert np.all(f.loss_W >= 0)


@pytest.mark.parametrize(
    ("lf", "eta", "rating", "match"),
    [
        ([0.0, 1.0], [0.9, 1.1], 1.0, r"\(0, 1\]"),
        ([0.0, 1.0], [0.0, 0.9], 1.0, r"\(0, 1\]"),
        ([0.0, 0.5, 0.5], [0.8, 0.9, 0.9], 1.0, "strictly increasing"),
        ([1.0, 0.5], [0.8, 0.9], 1.0, "strictly increasing"),
        ([0.0, 1.0], [0.9], 1.0, "2 points"),
        ([], [], 1.0, "empty"),
        ([0.0, 1.0], [0.8, 0.9], 0.0, "rating_W"),
    ],
)
def test_efficiency_map_validation(lf, eta, rating, match):
    with pytest.raises(ValueError, match=match):
        efficiency_map(1.0, rating, lf, eta)


# ------------------------------------------------------------------------------ properties

powers = st.floats(min_value=-1e8, max_value=1e8, allow_nan=False, allow_infinity=False)
etas = st.floats(min_value=1e-3, max_value=1.0, exclude_min=False)
coefs = st.floats(min_value=0.0, max_value=1e3)
laws = st.sampled_from(["constant", "polynomial", "map"])


def flow_of(law, out, eta, a, b, c, bidir):
    if law == "constant":
        return constant_efficiency(out, eta, bidirectional=bidir)
    if law == "polynomial":
        return loss_polynomial(out, a, b / 1e3, c / 1e9, bidirectional=bidir)
    return efficiency_map(out, 1e5, [0.0, 0.2, 1.0], [eta, min(1.0, eta + 0.1), 0.95], bidir)


@given(
    law=laws,
    out=st.lists(powers, min_size=1, max_size=8),
    eta=etas,
    a=coefs,
    b=coefs,
    c=coefs,
    bidir=st.booleans(),
)
def test_energy_identity_and_signs(law, out, eta, a, b, c, bidir):
    out = np.array(out)
    f = flow_of(law, out, eta, a, b, c, bidir)
    assert f.input_W.shape == f.loss_W.shape == f.dissipated_W.shape == out.shape
    # identity to round-off (a few ulp of the largest term)
    assert np.all(identity_error(out, f) <= 8 * np.finfo(float).eps)
    assert np.all(f.loss_W >= 0)
    assert np.all(f.dissipated_W >= 0)
    fwd = out >= 0
    assert np.all(f.input_W[fwd] >= out[fwd])
    assert np.all(f.dissipated_W[fwd] == 0)
    if bidir:
        assert np.all(f.dissipated_W == 0)
    else:
        assert np.all(f.input_W[~fwd] == 0)
        np.testing.assert_array_equal(f.dissipated_W[~fwd], -out[~fwd])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0, 1e7, allow_subnormal=False), min_size=1, max_size=50),
       st.sampled_from([0.0, 150.0]), st.sampled_from([0.0, 0.01, 0.3]),
       st.sampled_from([0.0, 1e-6]))
def test_loss_polynomial_forward_path_is_the_general_one_bitwise(values, a, b, c):
    p = np.array(values)
    fast = loss_polynomial(p, a, b, c)
    general = loss_polynomial(p, np.array([a]), np.array([b]), np.array([c]))  # arrays: general
    for x, y in zip(fast, general, strict=True):
        np.testing.assert_array_equal(np.broadcast_to(x, p.shape), y)
