"""The shipped pyCycle engine deck: it reproduces its pyCycle points and the REFERENCES.md table.

``library/engine_decks/cfm56_pycycle.yaml`` was made by ``tools/make_engine_deck.py`` (pyCycle
high_bypass_turbofan); ``cfm56_pycycle.csv`` beside it holds every pyCycle point at full
precision. The deck stores the sensitivities rounded to 6 (shaft, kg/kWh) and 7 (bleed ratio)
decimals, so "exactly at the grid points" means within half a unit of that last decimal.
"""

from __future__ import annotations

import csv

import numpy as np
import pytest

from powergraph.nodes.laws.engine_deck import deck_interpolate
from powergraph.schema.engine_deck import builtin_deck_dir, load_engine_deck

LB_N = 4.4482216152605
FT_M = 0.3048

DECK = load_engine_deck("cfm56_pycycle")
AXES, TABLES = DECK.arrays()
with (builtin_deck_dir() / "cfm56_pycycle.csv").open() as _f:
    POINTS = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(_f)]


def at(alt_ft: float, mach: float, thrust_lbf: float, table: str) -> tuple[float, bool]:
    # in SI units rounded as the deck's axes are (1e-3 m, 1e-3 N)
    value, outside = deck_interpolate(AXES, TABLES[table], [round(alt_ft * FT_M, 3), mach,
                                                           round(thrust_lbf * LB_N, 3)])
    return float(value), bool(outside)


def test_provenance_is_complete() -> None:
    prov = DECK.provenance
    for key in ("tool", "versions", "model", "model_source", "design", "off_design",
                "sensitivities", "date", "command"):
        assert prov.get(key), f"provenance.{key} missing"
    assert prov["versions"]["om-pycycle"].startswith("4.4")
    # every number in the tables is one pyCycle point of the CSV, and the other way round
    assert prov["points"] == len(POINTS) == int(np.sum(~np.isnan(TABLES["shaft_sfc_kg_per_kWh"])))
    assert np.array_equal(np.isnan(TABLES["shaft_sfc_kg_per_kWh"]),
                          np.isnan(TABLES["bleed_fuel_ratio"]))


def test_derivatives_match_finite_differences() -> None:
    """tools/make_engine_deck.py's secant check at cruise (+100 kW, +0.5 kg/s), when the run
    wrote it (a run cut short does not): the derivatives agree with it within 5 %."""
    check = DECK.provenance.get("secant_check")
    if check is None:
        pytest.skip("this deck's run was cut short before its secant check")
    assert check["shaft_secant_kg_per_kWh_0_to_100kW"] == pytest.approx(
        check["shaft_derivative_kg_per_kWh"], rel=0.05)
    assert check["bleed_secant_ratio_plus_0.5kg_per_s"] == pytest.approx(
        check["bleed_derivative_ratio"], rel=0.05)


@pytest.mark.parametrize("row", POINTS, ids=lambda r: f"{r['altitude_ft']:.0f}ft-M{r['mach']}-"
                         f"{r['thrust_lbf']:.0f}lbf")
def test_reproduces_its_pycycle_points_at_the_grid_points(row) -> None:
    # the deck's axes hold the grid in SI units rounded to 1e-3 (m, N): query at those values
    point = [float(axis[np.argmin(np.abs(axis - value))]) for axis, value in
             zip(AXES, (row["altitude_m"], row["mach"], row["thrust_N"]), strict=True)]
    assert np.allclose(point, [row["altitude_m"], row["mach"], row["thrust_N"]], atol=1e-3)
    sfc, outside = deck_interpolate(AXES, TABLES["shaft_sfc_kg_per_kWh"], point)
    ratio, outside_bleed = deck_interpolate(AXES, TABLES["bleed_fuel_ratio"], point)
    assert not outside and not outside_bleed
    assert abs(sfc - row["shaft_sfc_kg_per_kWh"]) <= 5e-7
    assert abs(ratio - row["bleed_fuel_ratio"]) <= 5e-8


def test_is_linear_between_its_points() -> None:
    """Midway between two thrusts of one (altitude, Mach) line the deck gives their mean."""
    rows = {(r["altitude_ft"], r["mach"], r["thrust_lbf"]): r for r in POINTS}
    for (alt, mach, lo), hi in [((35000.0, 0.8, 3000.0), 5500.0), ((0.0, 0.25, 5500.0), 9000.0)]:
        mid, outside = at(alt, mach, (lo + hi) / 2, "shaft_sfc_kg_per_kWh")
        expected = (rows[alt, mach, lo]["shaft_sfc_kg_per_kWh"]
                    + rows[alt, mach, hi]["shaft_sfc_kg_per_kWh"]) / 2
        assert mid == pytest.approx(expected, abs=5e-7) and not outside


# shared/REFERENCES.md, "Engine offtake sensitivities by operating point" (pyCycle
# high_bypass_turbofan, om-pycycle 4.4, off-design at fixed net thrust): point, shaft kg/h per kW,
# bleed kg/h per kg/s (low, high: the range over ports and offtake levels).
REFERENCES = [
    ("cruise 35 kft M 0.80", 35000.0, 0.80, 5500.0, 0.150, (66.0, 71.0)),
    ("cruise 35 kft M 0.78", 35000.0, 0.78, 4500.0, 0.160, (57.0, 59.0)),
    ("climb 20 kft M 0.6", 20000.0, 0.60, 9000.0, 0.159, (64.0, 67.0)),
    ("descent 20 kft M 0.6", 20000.0, 0.60, 1500.0, 0.186, (39.0, 59.0)),
    ("take-off SL M 0.25", 0.0, 0.25, 20000.0, 0.178, (62.0, 64.0)),
    ("approach SL M 0.25", 0.0, 0.25, 3000.0, 0.207, (37.0, 61.0)),
    ("ground idle SL static", 0.0, 0.0, 2000.0, 0.229, (34.0, 38.0)),
]
NOT_COVERED = {"ground idle SL static"}
"""Points the shipped deck has no pyCycle data around: its Mach 0 line was not run (the run was
cut short, docs/engine_decks.md); there the deck takes the M 0.25 line and flags the point."""
SHAFT_BAND = 0.12
"""The deck's shaft sensitivity agrees with the REFERENCES figure within ±12 %: the figures there
are secants over 0–250 hp at the same engine; the deck's are derivatives at 250 hp."""
BLEED_BAND = 0.20
"""The deck's bleed sensitivity lies within the REFERENCES range widened by ±20 %: the deck bleeds
at the example's mid-compressor port (frac_P 0.5) at 4.45 % of the core flow; the REFERENCES
range spans the ports and bleed levels."""


@pytest.mark.parametrize("name, alt, mach, thrust, shaft, bleed", REFERENCES,
                         ids=[r[0] for r in REFERENCES])
def test_agrees_with_the_references_table(name, alt, mach, thrust, shaft, bleed) -> None:
    sfc, outside = at(alt, mach, thrust, "shaft_sfc_kg_per_kWh")
    ratio, _ = at(alt, mach, thrust, "bleed_fuel_ratio")
    assert outside == (name in NOT_COVERED), f"{name}: out of range {outside}"
    assert sfc == pytest.approx(shaft, rel=SHAFT_BAND), name
    low, high = bleed
    assert (1 - BLEED_BAND) * low <= ratio * 3600 <= (1 + BLEED_BAND) * high, name


def test_penalty_per_kw_rises_as_thrust_falls() -> None:
    """The table's physics (REFERENCES.md): more fuel per kW at low thrust than in cruise."""
    cruise, _ = at(35000.0, 0.8, 5500.0, "shaft_sfc_kg_per_kWh")
    descent, _ = at(20000.0, 0.6, 1500.0, "shaft_sfc_kg_per_kWh")
    approach, _ = at(0.0, 0.25, 3000.0, "shaft_sfc_kg_per_kWh")
    low, _ = at(0.0, 0.25, 1500.0, "shaft_sfc_kg_per_kWh")
    assert low > approach > descent > cruise
    assert 1.15 <= descent / cruise <= 1.35 and 1.35 <= approach / cruise <= 1.6
