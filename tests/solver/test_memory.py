"""The allocator tuning: applied once, and optional."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def _run(code: str, **env: str) -> str:
    import os

    root = Path(__file__).resolve().parents[2]
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, **env}, check=True, cwd=root)
    return out.stdout.strip()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc only")
def test_keep_freed_memory_applies_once_and_can_be_switched_off():
    code = ("from powergraph.solver.memory import keep_freed_memory as k; "
            "print(k(), k())")
    first = _run(code)
    assert first in ("True True", "False False")  # same answer both times (musl: False)
    assert _run(code, POWERGRAPH_KEEP_FREED_MEMORY="0") == "False False"


def test_a_solve_applies_it():
    code = ("import powergraph as pg; from powergraph.solver import memory; "
            "assert memory._state == []; "
            "pg.solve(pg.load('architectures/ema_demo.yaml')); print(memory._state)")
    assert _run(code, POWERGRAPH_KEEP_FREED_MEMORY="0") == "[False]"
