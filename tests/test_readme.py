"""The README's examples stay true: its architecture validates and solves, its API lines run."""

from __future__ import annotations

import re
from pathlib import Path

import powergraph as pg

ROOT = Path(__file__).resolve().parents[1]


def test_readme_architecture_example_solves(tmp_path):
    text = (ROOT / "README.md").read_text()
    example = next(b for b in re.findall(r"```yaml\n(.*?)```", text, re.S)
                   if b.startswith("format: powergraph/1"))
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "hinge.csv").write_text("time_s,hinge_moment_Nm\n0,100\n300,800\n600,100\n")
    path = tmp_path / "example.yaml"
    path.write_text(example)
    result = pg.solve(pg.load(path))
    assert abs(result.energy_balance_W()).max() < 1e-6
    assert result.fuel_kg()["total"] > 0


def test_readme_trade_study_lines_run():
    base = pg.load(ROOT / "architectures" / "a320_conventional.yaml")
    better = pg.variant(base, set={"nodes.gen_1.generator.rating_W": 120000}, name="bigger IDG")
    fewer = pg.variant(base, replace={"nodes.window_heat": None})
    assert better.nodes["gen_1.generator"].rating_W == 120000
    assert "window_heat" not in fewer.nodes and "tr_1" in base.nodes


def test_readme_node_table_is_current():
    """The node-type table is generated from the node types (docs/update_node_table.py)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("update_node_table",
                                                  ROOT / "docs" / "update_node_table.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert module.current(text) == text, "run: PYTHONPATH=. python3 docs/update_node_table.py"
    from powergraph.nodes import NODE_TYPES

    for name in NODE_TYPES:
        assert f"| `{name}` |" in text
