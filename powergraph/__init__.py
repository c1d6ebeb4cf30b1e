"""powergraph: a virtual iron bird.

Aircraft system architectures as YAML graphs, solved inversely from each consumer's operation
profile back to engine shaft power, bleed and fuel.

>>> import powergraph as pg
>>> arch = pg.load("architectures/ema_demo.yaml")
>>> result = pg.solve(arch)
>>> result.criteria(window_s=1.0)["gen"]["peak_W"]  # doctest: +SKIP
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from powergraph import nodes as _nodes  # noqa: F401  (registers the node types)
from powergraph.errors import (
    GraphError,
    InputError,
    ModelError,
    PowergraphError,
    Problem,
    SchemaError,
    SignalError,
    SolverError,
    YamlError,
)
from powergraph.schema.architecture import ArchitectureBase as Architecture
from powergraph.schema.load import load_architecture
from powergraph.solver.graph import check_graph
from powergraph.solver.result import Result
from powergraph.solver.solve import solve as _solve

__version__ = "0.1.0"

__all__ = [
    "Architecture",
    "GraphError",
    "InputError",
    "ModelError",
    "PowergraphError",
    "Problem",
    "Result",
    "SchemaError",
    "SignalError",
    "SolverError",
    "YamlError",
    "load",
    "solve",
]


def load(path: str | Path) -> Architecture:
    """Read, validate and check an architecture file.

    Raises
    ------
    InputError
        With one located :class:`Problem` per issue (YAML, schema, signals, graph).
    """
    arch = load_architecture(path)
    problems = check_graph(arch)
    if problems:
        raise GraphError(problems)
    return arch


def locate(arch: Architecture, error: ModelError) -> InputError:
    """A solve-time :class:`ModelError` as a located :class:`InputError`."""
    source = arch.source
    if source is None:
        return InputError([Problem(error.message, error.loc)])
    return InputError([source.problem(error.message, error.loc)])


def solve(arch: Architecture, **options: Any) -> Result:
    """The nominal inverse run of ``arch`` (see :func:`powergraph.solver.solve`)."""
    try:
        return _solve(arch, **options)
    except ModelError as exc:
        raise locate(arch, exc) from None
