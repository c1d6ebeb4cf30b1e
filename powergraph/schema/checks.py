"""Consistency checks on a validated architecture that pydantic cannot do field by field.

Each check is a separate function returning located problems (graph checks live in the solver).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from pydantic import BaseModel

from powergraph.errors import Loc, Problem
from powergraph.schema.architecture import ArchitectureBase
from powergraph.schema.signals import CsvSignal, SineSignal, TableSignal, coverage_problem

SIGNAL_TYPES = (SineSignal, TableSignal, CsvSignal)


def iter_signals(model: BaseModel, loc: Loc = ()) -> Iterator[tuple[Loc, Any]]:
    """Every non-constant signal inside ``model`` with its location (field aliases as in files)."""
    for name, field in type(model).model_fields.items():
        value = getattr(model, name)
        key = field.alias or name
        yield from _iter_value(value, (*loc, key))


def _iter_value(value: Any, loc: Loc) -> Iterator[tuple[Loc, Any]]:
    if isinstance(value, SIGNAL_TYPES):
        yield loc, value
    elif isinstance(value, BaseModel):
        yield from iter_signals(value, loc)
    elif isinstance(value, dict):
        for k, v in value.items():
            yield from _iter_value(v, (*loc, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _iter_value(v, (*loc, i))


def check_signal_coverage(arch: ArchitectureBase) -> list[Problem]:
    """Tables and CSV columns with ``extrapolation: error`` must cover the whole time grid."""
    problems = []
    for name, node in arch.nodes.items():
        for loc, signal in iter_signals(node, ("nodes", name)):
            message = coverage_problem(signal, arch.time.start_s, arch.time.stop_s)
            if message:
                problems.append(arch.source.problem(message, loc) if arch.source else
                                Problem(message, loc))
    return problems


def check_architecture(arch: ArchitectureBase) -> list[Problem]:
    """All schema-level consistency checks."""
    return check_signal_coverage(arch)
