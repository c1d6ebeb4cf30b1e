"""Shared fixtures: small architectures written to temporary files."""

from __future__ import annotations

import textwrap
from collections.abc import Callable
from pathlib import Path

import pytest

BASIC = """\
format: powergraph/1
name: basic
time: {start_s: 0, stop_s: 10, step_s: 0.1}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, voltage_V: 270, efficiency: 0.9}
  bus: {type: bus, from: gen}
  l1: {type: load, from: bus, profile: {power_W: 1000}}
"""


@pytest.fixture
def write(tmp_path: Path) -> Callable[..., Path]:
    """``write(text, name="a.yaml")`` → path of a file holding the dedented text."""

    def _write(text: str, name: str = "a.yaml") -> Path:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))
        return path

    return _write
