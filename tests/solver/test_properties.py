"""Invariants over random valid architectures (hypothesis)."""

from __future__ import annotations

import numpy as np
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import powergraph as pg


@st.composite
def architectures(draw, linear: bool = False):
    """A random tree of engines → generators → buses → converters → loads (+ shared buses)."""
    nodes: dict[str, dict] = {}
    n_eng = draw(st.integers(1, 3))
    gens = []
    for i in range(n_eng):
        nodes[f"eng_{i}"] = {"type": "engine", "shaft_sfc_kg_per_kWh": draw(st.floats(0.1, 0.2))}
        gen = {"type": "generator", "from": f"eng_{i}", "voltage_V": 270,
               "efficiency": draw(st.floats(0.5, 1.0))}
        if not linear and draw(st.booleans()):
            gen.pop("efficiency")
            gen["losses"] = {"fixed_W": draw(st.floats(0, 500)),
                             "proportional": draw(st.floats(0, 0.2)),
                             "quadratic_per_W": draw(st.floats(0, 1e-5))}
        nodes[f"gen_{i}"] = gen
        gens.append(f"gen_{i}")
    buses = []
    for j in range(draw(st.integers(1, 3))):
        feeders = draw(st.lists(st.sampled_from(gens), min_size=1, max_size=len(gens), unique=True))
        if len(feeders) == 1:
            src: str | dict = feeders[0]
        else:
            weights = [draw(st.floats(0.1, 1.0)) for _ in feeders]
            total = sum(weights)
            shares = [w / total for w in weights]
            shares[-1] = 1.0 - sum(shares[:-1])
            src = dict(zip(feeders, shares, strict=True))
        nodes[f"bus_{j}"] = {"type": "bus", "from": src}
        buses.append(f"bus_{j}")
    for k in range(draw(st.integers(1, 6))):
        feeder = draw(st.sampled_from(buses))
        if draw(st.booleans()):
            nodes[f"conv_{k}"] = {"type": "converter", "from": feeder, "voltage_V": 28,
                                  "efficiency": draw(st.floats(0.6, 1.0))}
            feeder = f"conv_{k}"
        amplitude = draw(st.floats(0, 2000))
        power = {"sine": {"amplitude": amplitude, "frequency_Hz": draw(st.floats(0.01, 1.0)),
                          "offset": amplitude + draw(st.floats(0, 5000))}}
        if draw(st.booleans()):
            power = draw(st.floats(-1000 if not linear else 0, 10000))
        nodes[f"load_{k}"] = {"type": "load", "from": feeder, "profile": {"power_W": power}}
    return {"format": "powergraph/1", "name": "random",
            "time": {"start_s": 0, "stop_s": 10, "step_s": 0.1}, "nodes": nodes}


def solve(data: dict, tmp_path_factory) -> pg.Result:
    path = tmp_path_factory.mktemp("arch") / "a.yaml"
    path.write_text(yaml.safe_dump(data))
    return pg.solve(pg.load(path))


SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


@SETTINGS
@given(architectures())
def test_energy_balance_every_step(tmp_path_factory, data):
    result = solve(data, tmp_path_factory)
    scale = max(1.0, max(np.abs(result.power(n)).max() for n in result.nodes))
    assert np.abs(result.energy_balance_W()).max() <= 1e-10 * scale


@SETTINGS
@given(architectures())
def test_losses_non_negative(tmp_path_factory, data):
    result = solve(data, tmp_path_factory)
    for r in result.nodes.values():
        assert np.all(np.asarray(r.loss_W) >= 0) and np.all(np.asarray(r.dissipated_W) >= 0)
        if r.role == "converter":
            forward = r.output_W >= 0
            assert np.all(r.input_W[forward] >= r.output_W[forward] - 1e-9)


@SETTINGS
@given(architectures(linear=True), st.floats(0.1, 10.0))
def test_linear_networks_scale(tmp_path_factory, data, k):
    base = solve(data, tmp_path_factory)
    for node in data["nodes"].values():
        if node["type"] == "load":
            p = node["profile"]["power_W"]
            node["profile"]["power_W"] = (p * k if not isinstance(p, dict) else
                                          {"sine": {key: (v * k if key in ("amplitude", "offset") else v)
                                                    for key, v in p["sine"].items()}})
    scaled = solve(data, tmp_path_factory)
    for name in base.nodes:
        np.testing.assert_allclose(scaled.power(name), k * base.power(name), rtol=1e-9, atol=1e-6)

