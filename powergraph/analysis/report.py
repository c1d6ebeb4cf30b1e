"""Summaries of a solve for the CLI: the JSON of INTERFACE.md, text tables, CSV time series."""

from __future__ import annotations

from typing import Any

from powergraph.analysis.breakdown import domain_criteria, phase_criteria
from powergraph.schema.architecture import ArchitectureBase
from powergraph.solver.result import Result

CRITERIA_KEYS = ("average_W", "peak_W", "max_W", "min_W", "energy_J")


def solve_summary(arch: ArchitectureBase, result: Result, window_s: float) -> dict[str, Any]:
    """``{"architecture", "time", "window_s", "nodes", "fuel_kg", "violations"}`` of a nominal run."""
    criteria = result.criteria(window_s=window_s)
    return {
        "architecture": arch.name,
        "time": {"start_s": arch.time.start_s, "stop_s": arch.time.stop,
                 "step_s": arch.time.step_s, "points": arch.time.points},
        "window_s": window_s,
        "nodes": {name: {k: float(criteria[name][k]) for k in CRITERIA_KEYS}
                  for name in result.nodes},
        "fuel_kg": {k: float(v) for k, v in result.fuel_kg().items()},
        "domains": {domain: {k: float(v[k]) for k in CRITERIA_KEYS}
                    for domain, v in domain_criteria(result, window_s).items()},
        **({"phases": {phase: {node: {k: float(c[k]) for k in CRITERIA_KEYS}
                               for node, c in table.items()}
                       for phase, table in phase_criteria(result, window_s).items()}}
           if result.phases else {}),
        "violations": [
            {"node": v.node, "kind": v.kind, "message": v.message, "start_s": v.start_s,
             "stop_s": v.stop_s, "worst": v.worst}
            for v in result.violations
        ],
    }


def _table(header: list[str], rows: list[list[str]], align: str) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(header)]

    def line(cells: list[str]) -> str:
        return "  ".join(c.ljust(w) if a == "<" else c.rjust(w)
                         for c, w, a in zip(cells, widths, align, strict=True)).rstrip()

    rule = "  ".join("-" * w for w in widths)
    return "\n".join([line(header), rule, *(line(r) for r in rows)])


def criteria_table(summary: dict[str, Any], result: Result) -> str:
    """The criteria of one run as a readable text table (kW, MJ, kg)."""
    t = summary["time"]
    lines = [f"{summary['architecture']}: {t['stop_s'] - t['start_s']:g} s, {t['points']} points "
             f"(step {t['step_s']:g} s), peak window T = {summary['window_s']:g} s", ""]
    header = ["node", "type", "average W", "peak W", "max W", "min W", "energy kJ"]
    rows = []
    for name, c in summary["nodes"].items():
        rows.append([name, result.nodes[name].type,
                     f"{c['average_W']:,.1f}", f"{c['peak_W']:,.1f}",
                     f"{c['max_W']:,.1f}", f"{c['min_W']:,.1f}",
                     f"{c['energy_J'] / 1e3:,.2f}"])
    lines.append(_table(header, rows, "<<>>>>>"))
    lines.append("")
    domains = {k: v for k, v in summary.get("domains", {}).items() if k != "total"}
    if domains:
        lines.append("power taken at the engines by domain: " + ", ".join(
            f"{k} {v['average_W']:,.0f} W average / {v['peak_W']:,.0f} W peak"
            for k, v in domains.items()))
    fuel = summary["fuel_kg"]
    lines.append("fuel for the offtakes: " + ", ".join(
        f"{k} {v:.4g} kg" for k, v in fuel.items()))
    if summary["violations"]:
        lines.append("")
        lines.append("limits exceeded:")
        for v in summary["violations"]:
            lines.append(f"  {v['node']}: {v['message']} ({v['start_s']:g}–{v['stop_s']:g} s)")
    return "\n".join(lines)


def comparison_table(runs: list[dict[str, Any]]) -> str:
    """Sources (engines, batteries...) and fuel of several runs side by side."""
    names = [r["architecture"] for r in runs]
    header = ["quantity", *names]
    rows: list[list[str]] = []
    rows.append(["extra fuel total kg", *(f"{r['fuel_kg']['total']:.4g}" for r in runs)])
    all_nodes: list[str] = []
    for r in runs:
        all_nodes.extend(n for n in r["nodes"] if n not in all_nodes)
    for node in all_nodes:
        for key, label, scale in (("average_W", "average W", 1.0), ("peak_W", "peak W", 1.0),
                                  ("energy_J", "energy kJ", 1e3)):
            cells = []
            for r in runs:
                c = r["nodes"].get(node)
                cells.append("" if c is None else f"{c[key] / scale:,.1f}")
            rows.append([f"{node} {label}", *cells])
    return _table(header, rows, "<" + ">" * len(names))


def sweep_table(records: list[dict[str, Any]], parameters: list[str]) -> str:
    """A sweep's cases with the sources' peak power and the fuel."""
    if not records:
        return "no cases"
    engines = [k[len("fuel_kg."):] for k in records[0] if k.startswith("fuel_kg.")
               and k != "fuel_kg.total"]
    header = [*parameters, *(f"{e} peak W" for e in engines), "extra fuel kg", "violations"]
    rows = []
    for r in records:
        rows.append([str(r[p]) for p in parameters]
                    + [f"{r.get(f'{e}.peak_W', float('nan')):,.1f}" for e in engines]
                    + [f"{r['fuel_kg.total']:.5g}", str(r["violations"])])
    return _table(header, rows, "<" * len(parameters) + ">" * (len(engines) + 2))
