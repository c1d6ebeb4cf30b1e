"""Trade studies: variants of an architecture made by script, parameter sweeps, one result table.

A variant changes the architecture as its file would (the same validation, the same located
errors), by dotted paths::

    fast = pg.variant(arch, set={"nodes.gen.efficiency": 0.95}, name="better generator")
    ema = pg.variant(arch, replace={"nodes.spoiler_1": {"type": "spoiler_ema", "from": "dc_bus"}})
    table = pg.sweep(arch, {"nodes.gen.efficiency": [0.9, 0.95],
                            "nodes.tru.losses.fixed_W": [100, 200]})     # 4 cases, full factorial

The table is a pandas DataFrame: one row per case, the swept values and every node's criteria as
columns (``gen.peak_W``...) and the fuel (``fuel_kg.total``). A DataFrame, not an xarray Dataset,
because a trade study is a list of cases with heterogeneous columns that engineers sort, filter,
plot and export to spreadsheets; sweeps over listed cases are not a grid that xarray's labelled
dimensions would describe (:func:`sweep_dataset` gives the gridded view of a full-factorial one).
"""

from __future__ import annotations

import copy
import itertools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from powergraph.analysis.criteria import CRITERIA
from powergraph.errors import InputError, Problem
from powergraph.schema.architecture import ArchitectureBase
from powergraph.schema.checks import check_architecture
from powergraph.schema.hints import did_you_mean
from powergraph.schema.load import Source, validate_source
from powergraph.schema.yamlload import SourceMap
from powergraph.solver.graph import check_graph
from powergraph.solver.solve import solve


def _split_path(data: dict[str, Any], path: str) -> tuple[Any, ...]:
    """``nodes.fcs.left.gear.ratio`` → ("nodes", "fcs.left", "gear", "ratio") (node names may hold
    dots: the longest existing node name wins)."""
    parts = path.split(".")
    if parts[0] != "nodes" or len(parts) < 2:
        return tuple(parts)
    nodes = data.get("nodes", {})
    for end in range(len(parts), 1, -1):
        name = ".".join(parts[1:end])
        if name in nodes:
            return ("nodes", name, *parts[end:])
    return ("nodes", parts[1], *parts[2:])


def _set(data: dict[str, Any], loc: tuple[Any, ...], value: Any, path: str) -> None:
    target = data
    for i, key in enumerate(loc[:-1]):
        if not isinstance(target, dict):
            raise InputError([Problem(f"cannot set '{path}': '{'.'.join(map(str, loc[:i]))}' is "
                                      "not a mapping", loc)])
        if key not in target:
            if i == 1 and loc[0] == "nodes":
                raise InputError([Problem(f"no node '{key}'{did_you_mean(str(key), target)}", loc)])
            target[key] = {}
        target = target[key]
    if not isinstance(target, dict):
        raise InputError([Problem(f"cannot set '{path}': its parent is not a mapping", loc)])
    if value is None:
        target.pop(loc[-1], None)
    else:
        target[loc[-1]] = copy.deepcopy(value)


def variant(arch: ArchitectureBase, *, set: Mapping[str, Any] | None = None,
            replace: Mapping[str, Any] | None = None, name: str | None = None) -> ArchitectureBase:
    """A validated copy of ``arch`` with fields set (dotted paths, ``None`` removes) and nodes
    replaced whole (``{"nodes.gen": {...}}``, ``None`` removes the node).

    Raises
    ------
    InputError
        When the variant is not a valid architecture (located in the original files where the
        problem is in unchanged parts).
    """
    source = arch.source
    if source is None:
        data = arch.model_dump(by_alias=True, exclude_none=True)
        source = Source("<variant>", data, SourceMap())
    data = copy.deepcopy(source.data)
    for path, value in (replace or {}).items():
        loc = _split_path(data, path)
        if len(loc) != 2 or loc[0] != "nodes":
            raise InputError([Problem(f"replace takes node paths 'nodes.<name>', not '{path}'", loc)])
        if value is None:
            data["nodes"].pop(loc[1], None)
        else:
            data["nodes"][loc[1]] = copy.deepcopy(value)
    for path, value in (set or {}).items():
        _set(data, _split_path(data, path), value, path)
    if name is not None:
        data["name"] = name
    new_source = Source(source.file, data, source.smap, list(source.files), dict(source.presets),
                        dict(source.systems))
    new_source.presets_available = getattr(source, "presets_available", {})  # type: ignore[attr-defined]
    new = validate_source(new_source)
    problems = check_architecture(new) + check_graph(new)
    if problems:
        raise InputError(problems)
    return new


@dataclass(frozen=True)
class Case:
    """One case of a study: its label and the values set."""

    label: str
    values: dict[str, Any]


def cases(parameters: Mapping[str, Sequence[Any]], mode: str = "factorial") -> list[Case]:
    """Cases of a sweep: ``factorial`` (every combination) or ``listed`` (the i-th value of every
    parameter together; all lists of one length)."""
    names = list(parameters)
    if mode == "factorial":
        combos: Iterable[tuple[Any, ...]] = itertools.product(*(parameters[n] for n in names))
    elif mode == "listed":
        lengths = {len(parameters[n]) for n in names}
        if len(lengths) > 1:
            raise InputError([Problem("listed cases need the same number of values for every "
                                      f"parameter (got {sorted(lengths)})", ())])
        combos = zip(*(parameters[n] for n in names), strict=True)
    else:
        raise InputError([Problem(f"unknown sweep mode '{mode}' (factorial or listed)", ())])
    out = []
    for combo in combos:
        values = dict(zip(names, combo, strict=True))
        label = ", ".join(f"{n.split('.')[-2] if n.count('.') > 1 else n}.{n.split('.')[-1]}={v}"
                          for n, v in values.items())
        out.append(Case(label, values))
    return out


def run_case(arch: ArchitectureBase, case: Case, window_s: float) -> dict[str, Any]:
    """Solve one case: a flat record of its values, criteria and fuel."""
    solved = variant(arch, set=case.values)
    result = solve(solved)
    record: dict[str, Any] = {"case": case.label, **case.values}
    for node, table in result.criteria(window_s).items():
        for key in CRITERIA:
            record[f"{node}.{key}"] = float(table[key])
    for engine, kg in result.fuel_kg().items():
        record[f"fuel_kg.{engine}"] = float(kg)
    record["violations"] = len(result.violation_summary())  # per node and kind
    return record


def sweep_records(arch: ArchitectureBase, parameters: Mapping[str, Sequence[Any]], *,
                  mode: str = "factorial", window_s: float = 1.0) -> list[dict[str, Any]]:
    """The records of every case of a sweep (no pandas needed)."""
    return [run_case(arch, case, window_s) for case in cases(parameters, mode)]


def sweep(arch: ArchitectureBase, parameters: Mapping[str, Sequence[Any]], *,
          mode: str = "factorial", window_s: float = 1.0) -> Any:
    """A sweep as a pandas DataFrame, one row per case (see the module docstring)."""
    import pandas as pd

    return pd.DataFrame.from_records(sweep_records(arch, parameters, mode=mode, window_s=window_s))


def compare(archs: Sequence[ArchitectureBase], window_s: float = 1.0) -> Any:
    """Several architectures as one DataFrame, one row per architecture."""
    import pandas as pd

    records = [run_case(a, Case(a.name, {}), window_s) for a in archs]
    frame = pd.DataFrame.from_records(records).rename(columns={"case": "architecture"})
    return frame


def sweep_dataset(frame: Any, parameters: Sequence[str]) -> Any:
    """The gridded xarray view of a full-factorial sweep: one dimension per swept parameter."""
    return frame.drop(columns=["case"]).set_index(list(parameters)).to_xarray()
