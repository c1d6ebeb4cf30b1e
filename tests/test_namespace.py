"""The public namespace: `pg` exports its API and subpackages only; `python -m powergraph` runs."""

from __future__ import annotations

import json
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

import powergraph as pg
from powergraph import progress
from powergraph.cli import main

ROOT = Path(__file__).resolve().parents[1]


def test_pg_namespace_is_the_api():
    submodules = {m.name for m in pkgutil.iter_modules(pg.__path__)}
    public = {n for n in dir(pg) if not n.startswith("_")}
    assert public - submodules == set(pg.__all__)
    for name in pg.__all__:
        assert getattr(pg, name) is not None
    assert "Any" not in public and "Path" not in public and "annotations" not in public


def test_python_dash_m_powergraph(write):
    path = write("""\
        format: powergraph/1
        name: m
        time: {start_s: 0, stop_s: 1, step_s: 0.5}
        nodes:
          eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
          gen: {type: generator, from: eng, voltage_V: 270, efficiency: 0.9}
          l1: {type: load, from: gen, profile: {power_W: 900}}
        """)
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    run = subprocess.run([sys.executable, "-m", "powergraph", "solve", str(path), "--json"],
                         capture_output=True, text=True, env=env, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["nodes"]["eng"]["peak_W"] == pytest.approx(1000.0)
    usage = subprocess.run([sys.executable, "-m", "powergraph", "--help"], capture_output=True,
                           text=True, env=env, timeout=120)
    assert usage.returncode == 0 and usage.stdout.startswith("Usage: powergraph ")


@pytest.fixture
def basic(write):
    return write("""\
        format: powergraph/1
        name: basic
        time: {start_s: 0, stop_s: 10, step_s: 0.1}
        nodes:
          eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
          gen: {type: generator, from: eng, voltage_V: 270, efficiency: 0.9}
          l1: {type: load, from: gen, profile: {power_W: 900}}
        """)


def test_progress_on_request_on_stderr_only(basic, monkeypatch):
    monkeypatch.setattr(progress, "DELAY_S", 0.0)  # every step counts as long
    monkeypatch.setitem(progress._state, "enabled", False)  # restored after the test
    result = CliRunner().invoke(main, ["solve", str(basic), "--json", "--progress"])
    assert result.exit_code == 0, result.output
    json.loads(result.stdout)  # standard output stays JSON
    assert "loading " in result.stderr and "solving basic (3 nodes, 101 points)" in result.stderr
    assert result.stderr.rstrip().endswith(" s")
    quiet = CliRunner().invoke(main, ["solve", str(basic), "--json"])  # not a terminal
    assert quiet.exit_code == 0 and quiet.stderr == ""
    off = CliRunner().invoke(main, ["solve", str(basic), "--json", "--no-progress"])
    assert off.stderr == ""


def test_short_steps_print_nothing(basic, monkeypatch):
    monkeypatch.setitem(progress._state, "enabled", False)
    result = CliRunner().invoke(main, ["validate", str(basic), "--progress"])
    assert result.exit_code == 0 and result.stderr == ""  # well under progress.DELAY_S


def test_progress_stage_nests_and_times(monkeypatch, capsys):
    monkeypatch.setattr(progress, "DELAY_S", 0.0)
    progress.configure(True)
    try:
        with progress.stage("outer"), progress.stage("inner"):
            pass
    finally:
        progress.configure(False)
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("outer: ")
