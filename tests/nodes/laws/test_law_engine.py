"""Engine fuel law against hand numbers (tolerance 1e-12 relative)."""

from __future__ import annotations

import numpy as np
import pytest

from powergraph.nodes.laws.engine import fuel_flow_kg_per_s

RTOL = 1e-12


def test_shaft_offtake_by_hand():
    # 100 kW at 0.14 kg/kWh = 14 kg/h = 14/3600 kg/s
    assert fuel_flow_kg_per_s(100e3, 0.14) == pytest.approx(14.0 / 3600.0, rel=RTOL)


def test_bleed_by_hand():
    # 70 kg/h of fuel per kg/s of bleed (REFERENCES: 66–75) → ratio 70/3600; 1.5 kg/s → 105 kg/h;
    # plus 50 kW at 0.14 kg/kWh = 7 kg/h: 112 kg/h
    m = fuel_flow_kg_per_s(50e3, 0.14, bleed_kg_per_s=1.5, bleed_fuel_ratio=70.0 / 3600.0)
    assert m * 3600.0 == pytest.approx(112.0, rel=RTOL)


def test_negative_shaft_power_is_a_credit():
    assert fuel_flow_kg_per_s(-100e3, 0.14) == pytest.approx(-14.0 / 3600.0, rel=RTOL)


def test_vectorised_and_broadcast():
    p = np.array([0.0, 50e3, 100e3])
    sfc = np.array([[0.12], [0.14]])
    m = fuel_flow_kg_per_s(p, sfc)
    assert m.shape == (2, 3)
    np.testing.assert_allclose(m * 3600, [[0.0, 6.0, 12.0], [0.0, 7.0, 14.0]], rtol=RTOL)


def test_validation():
    with pytest.raises(ValueError, match="shaft_sfc_kg_per_kWh"):
        fuel_flow_kg_per_s(1.0, -0.1)
    with pytest.raises(ValueError, match="bleed_fuel_ratio"):
        fuel_flow_kg_per_s(1.0, 0.1, 1.0, -0.01)
