"""Consistency checks on a validated architecture that pydantic cannot do field by field.

Each check is a separate function returning located problems (graph checks live in the solver).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from pydantic import BaseModel

from powergraph.errors import Loc, Problem
from powergraph.schema.architecture import ArchitectureBase
from powergraph.schema.hints import did_you_mean
from powergraph.schema.signals import (
    CsvSignal,
    FlightControlSignal,
    PhaseSignal,
    SineSignal,
    TableSignal,
    coverage_problem,
)

SIGNAL_TYPES = (SineSignal, TableSignal, CsvSignal, PhaseSignal, FlightControlSignal)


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


def architecture_signals(arch: ArchitectureBase) -> Iterator[tuple[Loc, Any]]:
    """Every non-constant signal of the nodes and of the ``aircraft:`` block, located."""
    for name, node in arch.nodes.items():
        yield from iter_signals(node, ("nodes", name))
    aircraft = getattr(arch, "aircraft", None)
    if aircraft is not None:
        yield from iter_signals(aircraft, ("aircraft",))


def check_signal_coverage(arch: ArchitectureBase) -> list[Problem]:
    """Tables and CSV columns with ``extrapolation: error`` must cover the whole time grid."""
    problems = []
    for loc, signal in architecture_signals(arch):
        message = coverage_problem(signal, arch.time.start_s, arch.time.stop)
        if message:
            problems.append(arch.source.problem(message, loc) if arch.source else
                            Problem(message, loc))
    return problems


def _problem(arch: ArchitectureBase, message: str, loc: Loc) -> Problem:
    return arch.source.problem(message, loc) if arch.source else Problem(message, loc)


def bind_phases(arch: ArchitectureBase) -> list[Problem]:
    """Attach the mission's phases to every ``{phase: ...}`` signal; unknown phases are problems."""
    phases = arch.phases()
    names = [name for name, _, _ in phases]
    problems = []
    for loc, signal in architecture_signals(arch):
        if isinstance(signal, FlightControlSignal):
            if arch.mission is None:
                problems.append(_problem(arch, "a {flight_controls: ...} signal needs a "
                                               "mission: add 'mission:' to the architecture", loc))
            signal.bind(arch.mission, arch.time.start_s)
            continue
        if not isinstance(signal, PhaseSignal):
            continue
        if not phases:
            problems.append(_problem(arch, "a {phase: ...} signal needs a mission: add "
                                           "'mission:' to the architecture", loc))
            continue
        for phase in signal.phase:
            if phase not in names:
                problems.append(_problem(
                    arch, f"no phase '{phase}' in the mission{did_you_mean(phase, names)} "
                          f"(phases: {', '.join(names)})", (*loc, "phase", phase)))
        if signal.default is None:
            missing = [n for n in names if n not in signal.phase]
            if missing:
                problems.append(_problem(
                    arch, f"no value for phase(s) {', '.join(missing)}: list them or give "
                          "'default'", (*loc, "phase")))
        signal.bind(phases)
    return problems


def check_architecture(arch: ArchitectureBase) -> list[Problem]:
    """All schema-level consistency checks (and binding of phase signals to the mission)."""
    return check_signal_coverage(arch) + bind_phases(arch)
