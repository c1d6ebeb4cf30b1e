"""Summaries of a solve for the CLI: the JSON of INTERFACE.md, text tables, CSV time series."""

from __future__ import annotations

from typing import Any

from powergraph.analysis.breakdown import domain_criteria, phase_criteria
from powergraph.analysis.criteria import CRITERIA as CRITERIA_KEYS
from powergraph.schema.architecture import ArchitectureBase
from powergraph.solver.penalties import CAUSES as PENALTY_CAUSES
from powergraph.solver.result import Result


def solve_summary(arch: ArchitectureBase, result: Result, window_s: float) -> dict[str, Any]:
    """``{"architecture", "time", "window_s", "nodes", "fuel_kg", "violations",
    "violation_summary"}`` (and more) of a nominal run: ``violations`` lists every interval a limit
    is exceeded, ``violation_summary`` the same grouped per node and kind."""
    criteria = result.criteria(window_s=window_s)
    return {
        "architecture": arch.name,
        "time": {"start_s": arch.time.start_s, "stop_s": arch.time.stop,
                 "step_s": arch.time.step_s, "points": arch.time.points},
        "window_s": window_s,
        "nodes": {name: {k: float(criteria[name][k]) for k in CRITERIA_KEYS}
                  for name in result.nodes},
        "types": {name: r.type for name, r in result.nodes.items()},
        "roles": {name: r.role for name, r in result.nodes.items()},
        "fuel_kg": {k: float(v) for k, v in result.fuel_kg().items()},
        **fuel_penalty_summary(result),
        "domains": {domain: {k: float(v[k]) for k in CRITERIA_KEYS}
                    for domain, v in domain_criteria(result, window_s).items()},
        **({"phases": {phase: {node: {k: float(c[k]) for k in CRITERIA_KEYS}
                               for node, c in table.items()}
                       for phase, table in phase_criteria(result, window_s).items()}}
           if result.phases else {}),
        "violations": [v.as_dict() for v in result.violations],
        "violation_summary": [s.as_dict() for s in result.violation_summary()],
    }


def fuel_penalty_summary(result: Result) -> dict[str, Any]:
    """``fuel_penalty_kg`` (by cause, summing to ``fuel_kg.total``), per engine, per phase, the
    system mass and the notes (what drag and mass pricing lacks)."""
    def floats(table: dict[str, Any]) -> dict[str, float]:
        return {k: float(v) for k, v in table.items()}

    out: dict[str, Any] = {
        "fuel_penalty_kg": floats(result.fuel_penalty_kg()),
        "fuel_penalty_by_engine": {e: floats(t) for e, t in result.fuel_penalty_by_engine().items()},
        "system_mass_kg": float(result.system_mass_kg),
        "notes": list(result.notes),
    }
    if result.phases:
        out["fuel_penalty_by_phase"] = {p: floats(t)
                                        for p, t in result.fuel_penalty_by_phase().items()}
    return out


def fuel_penalty_lines(summary: dict[str, Any]) -> list[str]:
    """The fuel by cause as text: one line of causes, one per phase, the notes."""
    penalty = summary.get("fuel_penalty_kg")
    if not penalty:
        return []
    total = penalty["total"]

    def causes(table: dict[str, float]) -> str:
        return ", ".join(f"{c} {table[c]:.4g} kg" + (f" ({100 * table[c] / total:.0f} %)"
                                                     if total and table is penalty else "")
                         for c in PENALTY_CAUSES)

    lines = [f"fuel by cause: {causes(penalty)}; total {total:.4g} kg "
             f"(system mass {summary.get('system_mass_kg', 0.0):,.0f} kg)"]
    for phase, table in summary.get("fuel_penalty_by_phase", {}).items():
        lines.append(f"  {phase}: {causes(table)}")
    lines.extend(f"note: {n}" for n in summary.get("notes", []))
    return lines


def _table(header: list[str], rows: list[list[str]], align: str) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(header)]

    def line(cells: list[str]) -> str:
        return "  ".join(c.ljust(w) if a == "<" else c.rjust(w)
                         for c, w, a in zip(cells, widths, align, strict=True)).rstrip()

    rule = "  ".join("-" * w for w in widths)
    return "\n".join([line(header), rule, *(line(r) for r in rows)])


def criteria_table(summary: dict[str, Any], result: Result, violations: str = "summary") -> str:
    """The criteria of one run as a readable text table (kW, MJ, kg); the limits exceeded per
    node and kind (``violations="summary"``) or every interval (``"all"``)."""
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
    lines.append("extra fuel: " + ", ".join(f"{k} {v:.4g} kg" for k, v in fuel.items()))
    lines.extend(fuel_penalty_lines(summary))
    lines.extend(violation_lines(summary, result, violations))
    return "\n".join(lines)


def violation_lines(summary: dict[str, Any], result: Result, violations: str = "summary",
                    ) -> list[str]:
    """The "limits exceeded" block of the text output: one line per node and kind
    ("summary"), or one per interval ("all"); nothing when every limit holds."""
    if not summary["violations"]:
        return []

    def who(node: str) -> str:
        kind = result.nodes[node].type if node in result.nodes else ""
        return f"{kind} {node}" if kind else node

    grouped = summary.get("violation_summary", [])
    lines = ["", f"limits exceeded ({len(grouped)} by node and kind, "
             f"{len(summary['violations'])} intervals):"]
    if violations == "all":
        for v in summary["violations"]:
            span = (f"t = {v['start_s']:g} s" if v["start_s"] == v["stop_s"]
                    else f"{v['start_s']:g}–{v['stop_s']:g} s")
            lines.append(f"  {who(v['node'])}: {v['message']} ({span})")
    else:
        lines.extend(f"  {who(s['node'])}: {s['message']}" for s in grouped)
        lines.append("  (every interval: powergraph solve --violations all)")
    return lines


def comparison_table(runs: list[dict[str, Any]], nodes: bool = False) -> str:
    """Several runs side by side: fuel, power at the engines by domain, the sources (and, with
    ``nodes``, every node); the JSON output has every node of every run."""
    names = [r["architecture"] for r in runs]
    header = ["quantity", *names]
    rows: list[list[str]] = []

    def cell(value: float | None, scale: float = 1.0, fmt: str = ",.1f") -> str:
        return "" if value is None else format(value / scale, fmt)

    rows.append(["extra fuel kg", *(cell(r["fuel_kg"]["total"], 1, ".2f") for r in runs)])
    for cause in PENALTY_CAUSES:
        rows.append([f"  of which {cause} kg",
                     *(cell(r.get("fuel_penalty_kg", {}).get(cause), 1, ".2f") for r in runs)])
    rows.append(["system mass kg", *(cell(r.get("system_mass_kg"), 1, ",.0f") for r in runs)])
    domains: list[str] = []
    for r in runs:
        domains.extend(d for d in r.get("domains", {}) if d not in domains)
    for domain in domains:
        for key, label in (("average_W", "average kW"), ("peak_W", "peak kW")):
            rows.append([f"at the engines: {domain} {label}",
                         *(cell(r.get("domains", {}).get(domain, {}).get(key), 1e3) for r in runs)])
    shown: list[str] = []
    for r in runs:
        for node in r["nodes"]:
            kind = r.get("types", {}).get(node)
            if node not in shown and (nodes or kind in (None, "engine", "apu", "battery")):
                if nodes or r.get("roles", {}).get(node) == "source":
                    shown.append(node)
    for node in shown:
        for key, label, scale in (("average_W", "average kW", 1e3), ("peak_W", "peak kW", 1e3),
                                  ("energy_J", "energy MJ", 1e6)):
            rows.append([f"{node} {label}",
                         *(cell(r["nodes"][node][key], scale) if node in r["nodes"] else ""
                           for r in runs)])
    rows.append(["limits exceeded", *(str(len(r.get("violation_summary", r.get("violations", []))))
                                      for r in runs)])
    return _table(header, rows, "<" + ">" * len(names))


def sweep_table(records: list[dict[str, Any]], parameters: list[str]) -> str:
    """A sweep's cases with the sources' peak power and the fuel."""
    if not records:
        return "no cases"
    engines = [k[len("fuel_kg."):] for k in records[0] if k.startswith("fuel_kg.")
               and k != "fuel_kg.total"]
    causes = [c for c in PENALTY_CAUSES if f"fuel_penalty_kg.{c}" in records[0]]
    header = [*parameters, *(f"{e} peak W" for e in engines), "extra fuel kg",
              *(f"{c} kg" for c in causes), "violations"]
    rows = []
    for r in records:
        rows.append([str(r[p]) for p in parameters]
                    + [f"{r.get(f'{e}.peak_W', float('nan')):,.1f}" for e in engines]
                    + [f"{r['fuel_kg.total']:.5g}"]
                    + [f"{r[f'fuel_penalty_kg.{c}']:.4g}" for c in causes]
                    + [str(r["violations"])])
    return _table(header, rows, "<" * len(parameters) + ">" * (len(engines) + len(causes) + 2))
