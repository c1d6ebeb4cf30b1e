"""One self-contained HTML page of one or several solved architectures (and Monte Carlo runs).

The page has no external resource: its CSS is inline and its figures (from
:mod:`powergraph.analysis.plots`, hence the ``plot`` extra) are embedded as base64 PNG, so it can be
mailed, archived or opened offline. It holds, per architecture, the criteria table of
:func:`powergraph.analysis.report.solve_summary`, the extra fuel, the limits exceeded and the
figures; a comparison table when there are several architectures; and, per Monte Carlo run, the
statistics of the criteria with the histogram, band and convergence figures.
"""

from __future__ import annotations

import base64
import html
import io
import struct
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from powergraph.analysis.report import solve_summary
from powergraph.errors import ModelError
from powergraph.schema.architecture import ArchitectureBase
from powergraph.solver.result import Result

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from powergraph.analysis.statistics import MonteCarloResult

__all__ = ["render_report", "write_report"]

#: Most node-power figures per architecture with ``node_plots="auto"``.
AUTO_NODE_PLOTS = 8

_CSS = """
:root { --ink: #1d2733; --muted: #5c6773; --rule: #d8dde3; --band: #f4f6f8; --accent: #1f4e79; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans",
       sans-serif; color: var(--ink); background: #fff; }
main { max-width: 1240px; margin: 0 auto; padding: 24px 28px 60px; }
header { border-bottom: 3px solid var(--accent); margin-bottom: 18px; padding-bottom: 10px; }
h1 { font-size: 26px; margin: 0 0 4px; }
h2 { font-size: 21px; margin: 36px 0 6px; padding-top: 8px; border-top: 1px solid var(--rule); }
h3 { font-size: 16px; margin: 22px 0 8px; color: var(--accent); }
p { margin: 6px 0; }
.muted, figcaption, .note { color: var(--muted); }
.note { font-size: 13px; }
nav { background: var(--band); border-radius: 6px; padding: 10px 16px; font-size: 14px; }
nav a { color: var(--accent); text-decoration: none; margin-right: 18px; white-space: nowrap; }
nav a:hover { text-decoration: underline; }
.cards { display: flex; flex-wrap: wrap; gap: 10px; margin: 10px 0 4px; }
.card { background: var(--band); border-radius: 6px; padding: 8px 14px; min-width: 150px; }
.card b { display: block; font-size: 19px; font-variant-numeric: tabular-nums; }
.card span { color: var(--muted); font-size: 12.5px; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; font-size: 13.5px; margin: 4px 0 8px; }
th, td { padding: 4px 10px; border-bottom: 1px solid var(--rule); text-align: left;
         white-space: nowrap; }
th { background: var(--band); font-weight: 600; }
table.nodes thead tr:first-child th { border-bottom: 2px solid var(--rule); text-align: center; }
table.nodes td:nth-child(3n+2), table.nodes thead tr:last-child th:nth-child(3n+1) {
  border-left: 2px solid var(--rule); }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
tbody tr:nth-child(even) td { background: #fafbfc; }
tr.group td { background: #eef2f6 !important; font-weight: 600; }
.delta { color: var(--muted); font-size: 12px; margin-left: 4px; }
.delta.up { color: #a03a2c; } .delta.down { color: #2e7d4f; }
ul.violations { margin: 4px 0; padding-left: 20px; }
ul.violations li { color: #8a2a1d; }
.ok { color: #2e7d4f; }
.figures { display: flex; flex-direction: column; gap: 22px; }
figure { margin: 0; }
figure img { display: block; width: auto; max-width: 100%; height: auto;
             border: 1px solid var(--rule); border-radius: 4px; }
figcaption { font-size: 13px; margin-top: 4px; }
footer { margin-top: 40px; color: var(--muted); font-size: 12.5px; }
@media print { nav { display: none; } h2 { break-before: page; } figure { break-inside: avoid; } }
"""


# ----------------------------------------------------------------------------- formatting


def _e(text: Any) -> str:
    return html.escape(str(text), quote=True)


def _watts(value: float) -> str:
    return f"{value:,.1f}"


def _kilojoules(value_J: float) -> str:
    return f"{value_J / 1e3:,.2f}"


def _kg(value: float) -> str:
    return f"{value:.4g}"


def _delta(value: float, reference: float) -> str:
    if reference == 0 or value == reference:
        return ""
    change = (value - reference) / abs(reference)
    if abs(change) < 5e-4:
        return ""
    cls = "up" if change > 0 else "down"
    return f'<span class="delta {cls}">{change:+.1%}</span>'


def _png(fig: Figure, dpi: int = 100) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, metadata={"Software": "powergraph"})
    return buffer.getvalue()


def _figure(fig: Figure, caption: str) -> str:
    """A figure as an embedded PNG at its natural size (never upscaled, shrunk to fit)."""
    alt = _e(caption)
    data = _png(fig, round(fig.dpi))
    width, height = struct.unpack(">II", data[16:24])  # the PNG's IHDR chunk
    encoded = base64.b64encode(data).decode("ascii")
    return (f'<figure><img alt="{alt}" width="{width}" height="{height}" '
            f'src="data:image/png;base64,{encoded}"><figcaption>{alt}</figcaption></figure>')


def _table(header: Sequence[tuple[str, bool]], rows: Sequence[Sequence[str]],
           css: str = "") -> str:
    """A table from ``(label, numeric)`` columns and rows of ready (escaped) cells."""
    head = "".join(f'<th class="num">{_e(h)}</th>' if num else f"<th>{_e(h)}</th>"
                   for h, num in header)
    body = []
    for row in rows:
        cells = "".join(f'<td class="num">{c}</td>' if num else f"<td>{c}</td>"
                        for c, (_, num) in zip(row, header, strict=True))
        body.append(f"<tr>{cells}</tr>")
    cls = f' class="{css}"' if css else ""
    return (f'<div class="scroll"><table{cls}><thead><tr>{head}</tr></thead>'
            f"<tbody>{''.join(body)}</tbody></table></div>")


# ----------------------------------------------------------------------------- sections


def _anchor(prefix: str, index: int) -> str:
    return f"{prefix}-{index + 1}"


def _criteria_table(summary: dict[str, Any], result: Result) -> str:
    header = [("node", False), ("type", False), ("role", False), ("average W", True),
              ("peak W", True), ("max W", True), ("min W", True), ("energy kJ", True)]
    rows = []
    for name, c in summary["nodes"].items():
        node = result.nodes[name]
        rows.append([f"<b>{_e(name)}</b>", _e(node.type), _e(node.role),
                     _watts(c["average_W"]), _watts(c["peak_W"]), _watts(c["max_W"]),
                     _watts(c["min_W"]), _kilojoules(c["energy_J"])])
    return _table(header, rows, "criteria")


def _violations(summary: dict[str, Any]) -> str:
    items = summary.get("violation_summary", summary["violations"])
    if not items:
        return '<p class="ok">No limit exceeded: every limit the nodes know held.</p>'
    lines = "".join(
        f"<li><b>{_e(v['node'])}</b> ({_e(v['kind'])}): {_e(v['message'])}</li>" for v in items)
    return f'<ul class="violations">{lines}</ul>'


def _node_plot_list(result: Result, node_plots: str | Sequence[str]) -> list[str]:
    if node_plots == "all":
        return list(result.nodes)
    if node_plots == "auto":
        names = [n for n, r in result.nodes.items() if r.role == "source"]
        names += [n for n, r in result.nodes.items() if r.role == "consumer"]
        return names[:AUTO_NODE_PLOTS]
    if isinstance(node_plots, str):
        raise ModelError(f"node_plots must be 'auto', 'all' or a list of node names, not "
                         f"'{node_plots}'", ("node_plots",))
    names = list(node_plots)
    for n in names:
        result.power(n)  # "no node ...; did you mean" for a misspelt name
    return names


def _fuel_by_cause(summary: dict[str, Any]) -> str:
    """The extra fuel by cause (Scholz et al.): flight total and per phase, with the notes."""
    penalty = summary.get("fuel_penalty_kg", {})
    causes = [c for c in penalty if c != "total"]
    header = [("", False), *((f"{c} kg", True) for c in causes), ("total kg", True)]
    rows = [["<b>flight</b>", *(_kg(penalty[c]) for c in [*causes, "total"])]]
    rows += [[_e(phase), *(_kg(t[c]) for c in [*causes, "total"])]
             for phase, t in summary.get("fuel_penalty_by_phase", {}).items()]
    notes = "".join(f'<p class="note">{_e(n)}</p>' for n in summary.get("notes", []))
    return ("<h4>By cause</h4>" + _table(header, rows)
            + f'<p class="note">System mass {summary.get("system_mass_kg", 0.0):,.0f} kg. Drag: '
            "momentum drag of outside air taken on board; mass: carrying the systems' mass "
            "(Breguet); both priced by the engines' TSFC (Scholz et al.).</p>" + notes)


def _architecture_section(index: int, arch: ArchitectureBase, result: Result, window_s: float,
                          node_plots: str | Sequence[str], figures: bool) -> tuple[str, dict[str, Any]]:
    from powergraph.analysis import plots

    summary = solve_summary(arch, result, window_s)
    t = summary["time"]
    fuel = summary["fuel_kg"]
    sources = [n for n, r in result.nodes.items() if r.role == "source"]
    cards = [(f"{_kg(fuel['total'])} kg", "extra fuel (offtakes, drag, mass, APU)")]
    for n in sources:
        c = summary["nodes"][n]
        cards.append((f"{_watts(c['peak_W'])} W", f"{n}: peak power (T = {window_s:g} s)"))
        cards.append((f"{_watts(c['average_W'])} W", f"{n}: average power"))
    cards.append((str(len(summary.get("violation_summary", summary["violations"]))),
                  "limits exceeded"))
    parts = [
        f'<section id="{_anchor("arch", index)}">',
        f"<h2>{_e(arch.name)}</h2>",
    ]
    if arch.description:
        parts.append(f"<p>{_e(arch.description)}</p>")
    source = f" · file <code>{_e(arch.path)}</code>" if arch.path else ""
    parts.append(f'<p class="muted">{t["stop_s"] - t["start_s"]:g} s from {t["start_s"]:g} s, '
                 f'{t["points"]:,} points (step {t["step_s"]:g} s) · peak window T = '
                 f"{window_s:g} s · {len(result.nodes)} nodes{source}</p>")
    parts.append('<div class="cards">' + "".join(
        f"<div class=\"card\"><b>{_e(v)}</b><span>{_e(k)}</span></div>" for v, k in cards)
        + "</div>")
    parts.append("<h3>Criteria</h3>")
    parts.append(_criteria_table(summary, result))
    parts.append('<p class="note">Power of a node: what it draws from its feeders (for a source, '
                 "what it delivers). Peak: the largest moving average over the window T.</p>")
    parts.append("<h3>Extra fuel</h3>")
    parts.append(_table([("engine", False), ("extra fuel kg", True)],
                        [[_e(k) if k != "total" else "<b>total</b>", _kg(v)]
                         for k, v in fuel.items()]))
    parts.append(_fuel_by_cause(summary))
    parts.append("<h3>Limits exceeded</h3>")
    parts.append(_violations(summary))
    if figures:
        parts.append("<h3>Figures</h3>")
        parts.append('<div class="figures">')
        parts.append(_figure(plots.architecture_graph(result, window_s=window_s),
                             f"{arch.name}: architecture, node area ∝ energy"))
        parts.append(_figure(plots.sankey(result),
                             f"{arch.name}: energy flow over the flight, losses at each converter"))
        phases = arch.phases()
        parts.append(_figure(plots.power_by_domain(result, phases=phases),
                             f"{arch.name}: power drawn at the sources by consumer group"))
        for n in _node_plot_list(result, node_plots):
            parts.append(_figure(plots.node_power(result, n, window_s, phases=phases),
                                 f"{arch.name}: power of {n} with its moving average, average "
                                 "and peak"))
        parts.append("</div>")
    parts.append("</section>")
    return "\n".join(parts), summary


def _totals(result: Result, window_s: float) -> dict[str, float]:
    """Architecture-level figures: the sources' total power and its criteria."""
    import numpy as np

    from powergraph.analysis.criteria import node_criteria

    t = result.time
    total = sum((np.broadcast_to(result.power(n), t.shape) for n in result.sources),
                np.zeros(t.shape))
    c = node_criteria(t, total, window_s)
    return {k: float(v) for k, v in c.items()}


def _comparison(summaries: list[dict[str, Any]], results: list[Result], window_s: float) -> str:
    names = [s["architecture"] for s in summaries]
    totals = [_totals(r, window_s) for r in results]

    def row(label: str, values: list[float], fmt: Any) -> list[str]:
        return [label] + [fmt(v) + (_delta(v, values[0]) if i else "")
                          for i, v in enumerate(values)]

    key_rows = [
        row("<b>extra fuel total</b> kg", [s["fuel_kg"]["total"] for s in summaries], _kg),
        row("energy delivered by the sources kJ", [t["energy_J"] for t in totals], _kilojoules),
        row("average power of the sources W", [t["average_W"] for t in totals], _watts),
        row(f"peak of the sources' total power W (T = {window_s:g} s)",
            [t["peak_W"] for t in totals], _watts),
        row("maximum of the sources' total power W", [t["max_W"] for t in totals], _watts),
        ["limits exceeded"] + [str(len(s.get("violation_summary", s["violations"])))
                               for s in summaries],
    ]
    key = _table([("quantity", False)] + [(n, True) for n in names], key_rows, "comparison")

    order: list[str] = []
    for role in ("source", "converter", "consumer"):
        for r in results:
            order.extend(n for n, nr in r.nodes.items() if nr.role == role and n not in order)
    criteria = (("average_W", "average W", _watts), ("peak_W", "peak W", _watts),
                ("energy_J", "energy kJ", _kilojoules))
    group_head = "".join(f'<th class="num" colspan="{len(criteria)}">{_e(n)}</th>' for n in names)
    sub_head = "".join(f'<th class="num">{_e(label)}</th>' for _ in names for _, label, _ in criteria)
    body = []
    for node in order:
        cells = [f"<td><b>{_e(node)}</b></td>"]
        for s in summaries:
            c = s["nodes"].get(node)
            for k, _, fmt in criteria:
                cells.append(f'<td class="num">{fmt(c[k])}</td>' if c is not None
                             else '<td class="num muted">—</td>')
        body.append(f"<tr>{''.join(cells)}</tr>")
    nodes = (f'<div class="scroll"><table class="comparison nodes"><thead><tr><th rowspan="2">node'
             f"</th>{group_head}</tr><tr>{sub_head}</tr></thead><tbody>{''.join(body)}"
             "</tbody></table></div>")
    return ('<section id="comparison"><h2>Comparison</h2>'
            f'<p class="note">Relative differences are against the first architecture, '
            f"{_e(names[0])}.</p>" + key
            + "<h3>Nodes</h3>"
            + '<p class="note">Nodes of the same name side by side; — where an architecture has '
            "no such node.</p>" + nodes + "</section>")


def _montecarlo_section(index: int, mc: MonteCarloResult, figures: bool) -> str:
    from powergraph.analysis import plots
    from powergraph.analysis.statistics import SUMMARY_CRITERIA

    summary = mc.summary()
    nominal = mc.nominal.criteria(window_s=mc.run.plan.window_s)
    name = mc.nominal.architecture
    parts = [f'<section id="{_anchor("mc", index)}">', f"<h2>Monte Carlo — {_e(name)}</h2>"]
    parameters = ", ".join(summary["parameters"]) or "none (no uncertainty switched on)"
    parts.append(f'<p class="muted">{summary["samples"]:,} samples, seed {summary["seed"]}, '
                 f'{_e(summary["sampler"])} sampler, peak window T = {summary["window_s"]:g} s · '
                 f"uncertain parameters: {_e(parameters)}</p>")
    header = [("node", False), ("criterion", False), ("nominal", True), ("mean", True),
              ("std", True), ("2.5 %", True), ("median", True), ("97.5 %", True)]
    rows: list[list[str]] = []
    units = {"average_W": ("average W", 1.0), "peak_W": ("peak W", 1.0),
             "energy_J": ("energy kJ", 1e3)}
    for node, table in summary["nodes"].items():
        for key in SUMMARY_CRITERIA:
            label, scale = units.get(key, (key, 1.0))
            st = table[key]
            rows.append([f"<b>{_e(node)}</b>", _e(label),
                         *(f"{v / scale:,.2f}" for v in (float(nominal[node][key]), st["mean"],
                                                          st["std"], st["p2_5"], st["p50"],
                                                          st["p97_5"]))])
    for engine, st in summary["fuel_kg"].items():
        rows.append([f"<b>{_e(engine)}</b>", "extra fuel kg", _kg(float(mc.nominal.fuel_kg()[engine])),
                     *(_kg(st[k]) for k in ("mean", "std", "p2_5", "p50", "p97_5"))])
    parts.append("<h3>Statistics of the criteria</h3>")
    parts.append(_table(header, rows, "statistics"))
    exceed = summary["rating_exceedance_probability"]
    if exceed:
        parts.append("<h3>Probability of exceeding a rating</h3>")
        parts.append(_table([("node", False), ("probability", True)],
                            [[_e(n), f"{p:.1%}"] for n, p in exceed.items()]))
    if figures:
        sources = mc.nominal.sources
        consumers = [n for n, r in mc.nominal.nodes.items() if r.role == "consumer"]
        main = sources[0] if sources else mc.nodes[0]
        parts.append("<h3>Figures</h3>")
        parts.append('<div class="figures">')
        for node in [main, *consumers[:3]]:
            parts.append(_figure(plots.montecarlo_histogram(mc, node, "peak_W"),
                                 f"{name}: distribution of the peak power of {node} with the "
                                 "fitted normal"))
        parts.append(_figure(plots.montecarlo_convergence(mc, main, "peak_W"),
                             f"{name}: convergence of the mean peak power of {main}"))
        banded = [n for n in sources if n in mc.run.bands] or list(mc.run.bands)[:1]
        for node in banded[:2]:
            parts.append(_figure(plots.montecarlo_band(mc, node),
                                 f"{name}: power of {node}, nominal run within the "
                                 f"{100 * mc.level:g} % band of the samples"))
        parts.append("</div>")
    parts.append("</section>")
    return "\n".join(parts)


# ----------------------------------------------------------------------------- API


def render_report(
    results: Sequence[tuple[ArchitectureBase, Result]],
    window_s: float = 1.0,
    montecarlo: MonteCarloResult | Sequence[MonteCarloResult] | None = None,
    *,
    title: str = "powergraph report",
    node_plots: str | Sequence[str] = "auto",
    figures: bool = True,
) -> str:
    """The HTML page of solved architectures, as one self-contained string.

    Parameters
    ----------
    results : sequence of (Architecture, Result)
        Nominal runs (``[(arch, pg.solve(arch)), ...]``); with two or more the page starts with a
        comparison table.
    window_s : float
        Peak-power window T [s].
    montecarlo : MonteCarloResult or a sequence of them, optional
        Monte Carlo runs (``pg.monte_carlo``), each reported in its own section.
    title : str
        Page title.
    node_plots : "auto", "all" or a list of node names
        Nodes that get a power figure in each architecture (``"auto"``: the sources and the
        consumers, at most :data:`AUTO_NODE_PLOTS`); a name absent from an architecture is an
        error.
    figures : bool
        False leaves out every figure (tables only; matplotlib is then not needed).
    """
    runs = list(results)
    if not runs:
        raise ModelError("render_report needs at least one (architecture, result) pair",
                         ("results",))
    for i, run in enumerate(runs):
        if (not isinstance(run, tuple) or len(run) != 2 or not isinstance(run[0], ArchitectureBase)
                or not isinstance(run[1], Result)):
            raise ModelError("each entry of results must be an (architecture, result) pair "
                             "from pg.load and pg.solve", ("results", i))
        if run[1].sample_shape:
            raise ModelError(f"results[{i}] holds samples {run[1].sample_shape}; report a "
                             "nominal run (pg.solve) and pass Monte Carlo runs as montecarlo=",
                             ("results", i))
    if montecarlo is None:
        mcs: list[MonteCarloResult] = []
    elif isinstance(montecarlo, Sequence):
        mcs = list(montecarlo)
    else:
        mcs = [montecarlo]

    sections: list[str] = []
    summaries: list[dict[str, Any]] = []
    for i, (arch, result) in enumerate(runs):
        text, summary = _architecture_section(i, arch, result, window_s, node_plots, figures)
        sections.append(text)
        summaries.append(summary)
    nav = []
    if len(runs) > 1:
        nav.append('<a href="#comparison">Comparison</a>')
    nav += [f'<a href="#{_anchor("arch", i)}">{_e(arch.name)}</a>' for i, (arch, _) in enumerate(runs)]
    nav += [f'<a href="#{_anchor("mc", i)}">Monte Carlo — {_e(mc.nominal.architecture)}</a>'
            for i, mc in enumerate(mcs)]
    from powergraph import __version__

    names = ", ".join(arch.name for arch, _ in runs)
    page = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{_e(title)} — {_e(names)}</title>",
        f"<style>{_CSS}</style></head><body><main>",
        f"<header><h1>{_e(title)}</h1>",
        f'<p class="muted">{len(runs)} architecture{"s" if len(runs) > 1 else ""}: {_e(names)} · '
        f"peak window T = {window_s:g} s"
        + (f" · {len(mcs)} Monte Carlo run{'s' if len(mcs) > 1 else ''}" if mcs else "")
        + "</p></header>",
        f"<nav>{''.join(nav)}</nav>",
    ]
    if len(runs) > 1:
        page.append(_comparison(summaries, [r for _, r in runs], window_s))
    page.extend(sections)
    page.extend(_montecarlo_section(i, mc, figures) for i, mc in enumerate(mcs))
    page.append(f"<footer>powergraph {_e(__version__)} · virtual iron bird · units SI: "
                "W, kJ, kg</footer>")
    page.append("</main></body></html>")
    return "\n".join(page) + "\n"


def write_report(
    path: str | Path,
    results: Sequence[tuple[ArchitectureBase, Result]],
    window_s: float = 1.0,
    montecarlo: MonteCarloResult | Sequence[MonteCarloResult] | None = None,
    **options: Any,
) -> Path:
    """Write :func:`render_report` to ``path`` (UTF-8); returns the path."""
    path = Path(path)
    text = render_report(results, window_s, montecarlo, **options)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path
