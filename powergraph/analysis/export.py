"""Exports of a solve: time series and criteria as CSV, Parquet or NetCDF, by file extension.

- ``.csv``: ``time_s,<node>_W,...`` (each node's power; with ``everything=True`` also
  ``<node>.input_W``, ``<node>.loss_W``, flow variables such as ``<node>.current_A``), and the
  criteria beside it in ``<stem>.criteria.csv`` (``node,type,average_W,peak_W,max_W,min_W,energy_J``).
- ``.parquet`` (pyarrow): the same two tables, every quantity included, units in column names.
- ``.nc`` (xarray, NetCDF 3 through scipy; no compiled NetCDF library needed): one dataset with
  a ``time`` coordinate [s], one variable per node and quantity with a ``units`` attribute, and the
  criteria on a ``node`` dimension.

All read back with pandas (``read_csv``, ``read_parquet``) and xarray (``open_dataset``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from powergraph.analysis.criteria import CRITERIA
from powergraph.errors import InputError, Problem
from powergraph.solver.result import Result

FORMATS = (".csv", ".parquet", ".nc")


def _unit(name: str) -> str:
    """The SI unit in a quantity's suffix (``current_A`` → ``A``); "1" when dimensionless."""
    for suffix, unit in (("_W", "W"), ("_V", "V"), ("_A", "A"), ("_Nm", "N m"),
                         ("_rad_per_s", "rad/s"), ("_kg_per_s", "kg/s"), ("_m3_per_s", "m3/s"),
                         ("_Pa", "Pa"), ("_K", "K"), ("_Hz", "Hz"), ("_J", "J"), ("_J_per_kg", "J/kg"),
                         ("_rad", "rad"), ("_s", "s"), ("_kg", "kg")):
        if name.endswith(suffix):
            return unit
    return "1"


def time_series(result: Result, everything: bool = False) -> dict[str, np.ndarray]:
    """Column name → array over time (nominal results: 1-D)."""
    n = result.time.size
    columns: dict[str, np.ndarray] = {"time_s": result.time}
    for name, node in result.nodes.items():
        columns[f"{name}_W"] = np.broadcast_to(node.power_W, (n,))
        if not everything:
            continue
        for key in ("input_W", "output_W", "loss_W", "dissipated_W"):
            columns[f"{name}.{key}"] = np.broadcast_to(getattr(node, key), (n,))
        for key, values in node.variables.items():
            columns[f"{name}.{key}"] = np.broadcast_to(values, (n,))
    return columns


def criteria_table(result: Result, window_s: float) -> dict[str, list[Any]]:
    """Column name → values, one row per node."""
    table = result.criteria(window_s)
    out: dict[str, list[Any]] = {"node": list(table),
                                 "type": [result.nodes[n].type for n in table]}
    for key in CRITERIA:
        out[key] = [float(table[n][key]) for n in table]
    return out


def criteria_path(path: Path) -> Path:
    return path.with_name(f"{path.stem}.criteria{path.suffix}")


def export(result: Result, path: Path, window_s: float = 1.0, everything: bool = False) -> list[Path]:
    """Write ``result`` to ``path`` in the format its extension names; returns the files written."""
    suffix = path.suffix.lower()
    path.parent.mkdir(parents=True, exist_ok=True)
    if suffix == ".csv":
        series = time_series(result, everything)
        data = np.column_stack(list(series.values()))
        np.savetxt(path, data, delimiter=",", header=",".join(series), comments="", fmt="%.9g")
        crit = criteria_table(result, window_s)
        with criteria_path(path).open("w") as handle:
            handle.write(",".join(crit) + "\n")
            for row in zip(*crit.values(), strict=True):
                handle.write(",".join(f"{v:.12g}" if isinstance(v, float) else str(v)
                                      for v in row) + "\n")
        return [path, criteria_path(path)]
    if suffix == ".parquet":
        import pandas as pd

        pd.DataFrame(time_series(result, True)).to_parquet(path, index=False)
        pd.DataFrame(criteria_table(result, window_s)).to_parquet(criteria_path(path), index=False)
        return [path, criteria_path(path)]
    if suffix == ".nc":
        import xarray as xr

        variables: dict[str, Any] = {}
        for column, values in time_series(result, True).items():
            if column == "time_s":
                continue
            variables[column] = xr.Variable(("time",), np.asarray(values, dtype=float),
                                            attrs={"units": _unit(column)})
        crit = criteria_table(result, window_s)
        for key in CRITERIA:
            variables[f"criteria.{key}"] = xr.Variable(("node",), np.asarray(crit[key]),
                                                       attrs={"units": _unit(key)})
        ds = xr.Dataset(variables, coords={
            "time": ("time", result.time, {"units": "s"}),
            "node": ("node", np.asarray(crit["node"], dtype=str)),
            "node_type": ("node", np.asarray(crit["type"], dtype=str)),
        }, attrs={"architecture": result.architecture, "window_s": window_s,
                  "source": "powergraph"})
        ds.to_netcdf(path, engine="scipy")
        return [path]
    raise InputError([Problem(f"cannot write '{path.name}': choose a .csv, .parquet or .nc file",
                              ("out",))])
