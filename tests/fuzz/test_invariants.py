"""Invariants over random valid architectures (hypothesis, bounded and derandomized).

The generator extends the one of ``tests/solver/test_properties.py`` (copied, not imported):
engines, optional gearboxes, generators (constant efficiency, loss polynomial or efficiency map),
buses shared by several feeders, second-level buses, converters (optionally bidirectional) and
loads (constant, sine, linear table, current, negative powers), optionally with uncertainty
blocks. Invariants:

- energy balance at every time step (``result.energy_balance_W()``);
- every node draws at least what its consumers draw from it (losses >= 0), and what a feeder
  delivers is what its consumers draw through their edges;
- scaling every demand by k scales a linear-efficiency network by k;
- the results do not depend on the order of the nodes (or of the feeders) in the file: bitwise;
- ``pg.solve`` is deterministic: bitwise, loaded twice, solved twice;
- ``pg.monte_carlo`` gives bitwise-identical samples and criteria for any ``chunk_size`` and for
  ``workers=1`` vs ``workers=2``.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import powergraph as pg

SETTINGS = dict(deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
CRITERIA = ("average_W", "peak_W", "max_W", "min_W", "energy_J")


def _shares(draw: Any, feeders: list[str]) -> str | dict[str, float]:
    if len(feeders) == 1:
        return feeders[0]
    weights = [draw(st.floats(0.1, 1.0)) for _ in feeders]
    total = sum(weights)
    shares = [w / total for w in weights]
    shares[-1] = 1.0 - sum(shares[:-1])
    return dict(zip(feeders, shares, strict=True))


@st.composite
def architectures(draw: Any, linear: bool = False, uncertain: bool = False) -> dict[str, Any]:
    """A random valid tree-like network; ``linear``: every node's input is proportional to its
    output (constant efficiencies, proportional losses, non-negative demands)."""
    nodes: dict[str, dict[str, Any]] = {}
    gens = []
    for i in range(draw(st.integers(1, 3))):
        nodes[f"eng_{i}"] = {"type": "engine", "shaft_sfc_kg_per_kWh": draw(st.floats(0.1, 0.2))}
        shaft = f"eng_{i}"
        if draw(st.booleans()):
            gearbox: dict[str, Any] = {"type": "gearbox", "from": shaft, "ratio": draw(st.floats(0.2, 5.0))}
            if linear or draw(st.booleans()):
                gearbox["efficiency"] = draw(st.floats(0.8, 1.0))
            else:
                gearbox["losses"] = {"fixed_W": draw(st.floats(0, 100)),
                                     "quadratic_per_W": draw(st.floats(0, 1e-6))}
            nodes[f"gbx_{i}"] = gearbox
            shaft = f"gbx_{i}"
        gen: dict[str, Any] = {"type": "generator", "from": shaft, "voltage_V": 270}
        kind = draw(st.sampled_from(["efficiency", "losses", "map"]))
        if kind == "efficiency":
            gen["efficiency"] = draw(st.floats(0.5, 1.0))
        elif kind == "losses" or linear:
            gen["losses"] = {"proportional": draw(st.floats(0, 0.2))}
            if not linear:
                gen["losses"].update(fixed_W=draw(st.floats(0, 500)),
                                     quadratic_per_W=draw(st.floats(0, 1e-5)))
        else:
            gen["rating_W"] = draw(st.floats(5_000, 50_000))
            gen["efficiency"] = {"map": {"load_fraction": [0.0, 0.5, 1.0],
                                         "efficiency": sorted(draw(st.floats(0.5, 0.95)) for _ in range(3))}}
        nodes[f"gen_{i}"] = gen
        gens.append(f"gen_{i}")
    buses = []
    for j in range(draw(st.integers(1, 3))):
        feeders = draw(st.lists(st.sampled_from(gens), min_size=1, max_size=len(gens), unique=True))
        nodes[f"bus_{j}"] = {"type": "bus", "from": _shares(draw, feeders)}
        buses.append(f"bus_{j}")
    if draw(st.booleans()):
        nodes["sub_bus"] = {"type": "bus", "from": draw(st.sampled_from(buses))}
        buses.append("sub_bus")
    for k in range(draw(st.integers(1, 6))):
        feeder = draw(st.sampled_from(buses))
        if draw(st.booleans()):
            conv: dict[str, Any] = {"type": "converter", "from": feeder, "voltage_V": 28}
            if linear or draw(st.booleans()):
                conv["efficiency"] = draw(st.floats(0.6, 1.0))
            else:
                conv["losses"] = {"fixed_W": draw(st.floats(0, 150)), "proportional": draw(st.floats(0, 0.1))}
            if draw(st.booleans()):
                conv["bidirectional"] = True
            nodes[f"conv_{k}"] = conv
            feeder = f"conv_{k}"
        form = draw(st.sampled_from(["constant", "sine", "table", "current"]))
        low = 0.0 if linear else -1000.0
        if form == "constant":
            profile: dict[str, Any] = {"power_W": draw(st.floats(low, 10_000))}
        elif form == "sine":
            amplitude = draw(st.floats(0, 2000))
            profile = {"power_W": {"sine": {
                "amplitude": amplitude, "frequency_Hz": draw(st.floats(0.01, 1.0)),
                "offset": amplitude + draw(st.floats(0, 5000)) + (0 if linear else draw(st.floats(-3000, 0)))}}}
        elif form == "table":
            values = [draw(st.floats(low, 8000)) for _ in range(4)]
            profile = {"power_W": {"table": {"time_s": [0.0, 3.0, 7.0, 10.0], "value": values},
                                   "interpolation": "linear"}}
        else:
            profile = {"current_A": draw(st.floats(0, 50))}
        load: dict[str, Any] = {"type": "load", "from": feeder, "profile": profile}
        if uncertain and draw(st.booleans()):
            load["uncertainty"] = {"alpha": {"dist": "normal", "mean": 1.0, "std": draw(st.floats(0.01, 0.2))},
                                   "delta": {"dist": "uniform", "low": -10.0, "high": 10.0}}
        nodes[f"load_{k}"] = load
    if not linear and draw(st.integers(0, 2)) == 0:
        # A 28 VDC island: a DC generator and a battery sharing a bus (the battery may reach its
        # SOC limit and hand its share to the generator: a dynamic node and a reconfiguration).
        nodes["eng_dc"] = {"type": "engine", "shaft_sfc_kg_per_kWh": 0.15}
        nodes["gen_dc"] = {"type": "generator", "from": "eng_dc", "kind": "dc", "voltage_V": 28,
                           "efficiency": draw(st.floats(0.7, 1.0))}
        nodes["bat"] = {"type": "battery", "voltage_V": 28, "capacity_Ah": draw(st.floats(0.005, 2.0)),
                        "open_circuit_voltage_V": 26.0, "resistance_ohm": draw(st.floats(0.001, 0.05)),
                        "soc_initial": draw(st.floats(0.5, 0.95)), "soc_min": 0.3}
        share = draw(st.floats(0.1, 0.9))
        nodes["dc_bus"] = {"type": "bus", "from": {"gen_dc": share, "bat": 1.0 - share}}
        nodes["dc_load"] = {"type": "load", "from": "dc_bus",
                            "profile": {"power_W": draw(st.floats(-200, 1500))}}
    if uncertain and not any("uncertainty" in n for n in nodes.values()):
        nodes["load_0"]["uncertainty"] = {"alpha": {"dist": "truncnormal", "mean": 1.0, "std": 0.1,
                                                    "low": 0.8, "high": 1.2}}
    return {"format": "powergraph/1", "name": "random", "uncertain": uncertain,
            "time": {"start_s": 0, "stop_s": 10, "step_s": 0.1}, "nodes": nodes}


def load(data: dict[str, Any], folder: Path, name: str = "a.yaml") -> pg.Architecture:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return pg.load(path)


def solve(data: dict[str, Any], folder: Path, name: str = "a.yaml") -> pg.Result:
    return pg.solve(load(data, folder, name))


def scale_of(result: pg.Result) -> float:
    return max(1.0, max(float(np.abs(result.power(n)).max()) for n in result.nodes))


def assert_identical(a: pg.Result, b: pg.Result) -> None:
    """Bitwise: every array of every node, every edge, fuel and criteria."""
    assert set(a.nodes) == set(b.nodes)
    np.testing.assert_array_equal(a.time, b.time)
    for name, ra in a.nodes.items():
        rb = b.nodes[name]
        for field in ("input_W", "output_W", "loss_W", "dissipated_W"):
            np.testing.assert_array_equal(getattr(ra, field), getattr(rb, field), err_msg=f"{name}.{field}")
        assert set(ra.variables) == set(rb.variables)
        for var, value in ra.variables.items():
            np.testing.assert_array_equal(value, rb.variables[var], err_msg=f"{name}.{var}")
    assert set(a.edges) == set(b.edges)
    for edge, value in a.edges.items():
        np.testing.assert_array_equal(value, b.edges[edge], err_msg=str(edge))
    assert a.fuel_kg() == b.fuel_kg()
    ca, cb = a.criteria(1.0), b.criteria(1.0)
    assert ca == cb
    assert [(v.node, v.kind, v.start_s, v.stop_s, v.worst) for v in a.violations] == \
        [(v.node, v.kind, v.start_s, v.stop_s, v.worst) for v in b.violations]


# --------------------------------------------------------------------------- physics


@settings(max_examples=100, **SETTINGS)
@given(architectures())
def test_energy_balance_at_every_time_step(tmp_path_factory, data):
    result = solve(data, tmp_path_factory.mktemp("arch"))
    balance = result.energy_balance_W()
    assert balance.shape == result.time.shape
    assert np.abs(balance).max() <= 1e-10 * scale_of(result)


@settings(max_examples=100, **SETTINGS)
@given(architectures())
def test_feeders_draw_at_least_what_their_consumers_draw(tmp_path_factory, data):
    result = solve(data, tmp_path_factory.mktemp("arch"))
    tol = 1e-9 * scale_of(result)
    for name, r in result.nodes.items():
        assert np.all(np.asarray(r.loss_W) >= 0), name
        assert np.all(np.asarray(r.dissipated_W) >= 0), name
        drawn = [result.edges[e] for e in result.edges if e[0] == name]
        if drawn:  # what the node delivers is what its consumers draw from it
            np.testing.assert_allclose(r.output_W, np.sum(drawn, axis=0), rtol=1e-12, atol=tol)
        if r.role == "converter":  # and it draws at least that (losses >= 0), whatever the direction
            assert np.all(np.asarray(r.input_W) >= np.asarray(r.output_W) - tol), name
            np.testing.assert_allclose(r.input_W, np.asarray(r.output_W) + r.loss_W + r.dissipated_W,
                                       rtol=1e-12, atol=tol)


@settings(max_examples=60, **SETTINGS)
@given(architectures(linear=True), st.floats(0.1, 10.0))
def test_scaling_every_demand_scales_a_linear_network(tmp_path_factory, data, k):
    base = solve(data, tmp_path_factory.mktemp("arch"))
    scaled_data = copy.deepcopy(data)
    for node in scaled_data["nodes"].values():
        if node["type"] != "load":
            continue
        profile = node["profile"]
        if "current_A" in profile:
            profile["current_A"] *= k
            continue
        p = profile["power_W"]
        if isinstance(p, (int, float)):
            profile["power_W"] = p * k
        elif "sine" in p:
            p["sine"] = {key: (v * k if key in ("amplitude", "offset") else v) for key, v in p["sine"].items()}
        else:
            p["table"]["value"] = [v * k for v in p["table"]["value"]]
    scaled = solve(scaled_data, tmp_path_factory.mktemp("arch"))
    for name in base.nodes:
        np.testing.assert_allclose(scaled.power(name), k * base.power(name), rtol=1e-9, atol=1e-6)
    fuel, fuel_k = base.fuel_kg(), scaled.fuel_kg()
    for engine in fuel:
        assert fuel_k[engine] == np.float64(fuel_k[engine])
        np.testing.assert_allclose(fuel_k[engine], k * fuel[engine], rtol=1e-9, atol=1e-15)


# --------------------------------------------------------------------------- determinism


@settings(max_examples=80, **SETTINGS)
@given(architectures(), st.randoms(use_true_random=False))
def test_results_do_not_depend_on_the_order_of_nodes(tmp_path_factory, data, rnd):
    shuffled = copy.deepcopy(data)
    names = list(shuffled["nodes"])
    rnd.shuffle(names)
    shuffled["nodes"] = {n: shuffled["nodes"][n] for n in names}
    for node in shuffled["nodes"].values():  # and of the feeders of shared buses, and of keys
        if isinstance(node.get("from"), dict):
            feeders = list(node["from"].items())
            rnd.shuffle(feeders)
            node["from"] = dict(feeders)
        keys = list(node)
        rnd.shuffle(keys)
        node_items = {key: node[key] for key in keys}
        node.clear()
        node.update(node_items)
    folder = tmp_path_factory.mktemp("arch")
    a = solve(data, folder, "a.yaml")
    b = solve(shuffled, folder, "b.yaml")
    assert_identical(a, b)


@settings(max_examples=30, **SETTINGS)
@given(architectures())
def test_solve_is_deterministic(tmp_path_factory, data):
    folder = tmp_path_factory.mktemp("arch")
    arch = load(data, folder)
    first = pg.solve(arch)
    assert_identical(first, pg.solve(arch))
    assert_identical(first, pg.solve(load(data, folder, "again.yaml")))


def assert_same_monte_carlo(a: Any, b: Any) -> None:
    np.testing.assert_array_equal(a.parameter_values, b.parameter_values)
    assert a.parameter_names == b.parameter_names and a.nodes == b.nodes
    for node in a.nodes:
        for key in CRITERIA:
            if key in ("max_W", "min_W"):
                continue
            np.testing.assert_array_equal(a.criterion(node, key), b.criterion(node, key),
                                          err_msg=f"{node}.{key}")
    np.testing.assert_array_equal(a.fuel_kg(), b.fuel_kg())
    assert set(a.run.bands) == set(b.run.bands)
    for node, band in a.run.bands.items():
        np.testing.assert_array_equal(band, b.run.bands[node], err_msg=node)


@settings(max_examples=25, **SETTINGS)
@given(architectures(uncertain=True), st.integers(5, 24), st.integers(0, 2**31 - 1),
       st.sampled_from(["random", "lhs", "sobol"]), st.data())
def test_monte_carlo_does_not_depend_on_the_chunk_size(tmp_path_factory, data, samples, seed,
                                                       sampler, more):
    arch = load(data, tmp_path_factory.mktemp("arch"))
    sizes = more.draw(st.lists(st.integers(1, samples), min_size=2, max_size=2, unique=True))
    runs = [pg.monte_carlo(arch, samples, seed, sampler=sampler, chunk_size=c) for c in [samples, *sizes]]
    for other in runs[1:]:
        assert_same_monte_carlo(runs[0], other)
    assert np.ptp(runs[0].parameter_values, axis=0).max() > 0  # the samples do differ


@settings(max_examples=4, **SETTINGS)
@given(architectures(uncertain=True), st.integers(0, 2**31 - 1))
def test_monte_carlo_does_not_depend_on_the_worker_count(tmp_path_factory, data, seed):
    arch = load(data, tmp_path_factory.mktemp("arch"))
    one = pg.monte_carlo(arch, 16, seed, chunk_size=16, workers=1)
    two = pg.monte_carlo(arch, 16, seed, chunk_size=3, workers=2)
    assert_same_monte_carlo(one, two)
