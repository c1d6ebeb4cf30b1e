"""Figures of a solve and of a Monte Carlo run (matplotlib, the ``plot`` extra).

Every function returns a :class:`matplotlib.figure.Figure` built without pyplot: no global figure
registry, no GUI backend (rendering goes through Agg for PNG and the SVG backend for SVG), so the
functions are safe in scripts, servers and tests; in Jupyter a returned figure displays as usual.
matplotlib is imported inside the functions so that ``import powergraph`` stays light.

Figures of a nominal run: :func:`node_power` (the paper's figures 9 and 10), :func:`power_by_domain`
(stacked source power by consumer group), :func:`architecture_graph` and :func:`sankey` (energy
flow). Of a Monte Carlo run: :func:`montecarlo_histogram` (figure 13), :func:`montecarlo_band`
(figure 14) and :func:`montecarlo_convergence`. :func:`save` writes PNG, SVG or PDF by extension.

Artists that tests (or a caller) may want to find carry a ``gid``: ``"power"``, ``"filtered"``,
``"average"``, ``"peak"``, ``"stack:<group>"``, ``"sources"``, ``"node:<name>"``...; plotted values
are in the unit written in the axis label (``[W]``, ``[kW]``...).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from itertools import pairwise
from pathlib import Path
from typing import TYPE_CHECKING, Any

import networkx as nx
import numpy as np

from powergraph.analysis.criteria import filtered_power
from powergraph.analysis.palette import (
    LOSS_COLOUR,
    OVERLAY_COLOURS,
    TYPE_COLOURS,
    type_colours,
)
from powergraph.errors import ModelError
from powergraph.schema.hints import did_you_mean
from powergraph.solver.result import Result

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from powergraph.analysis.statistics import MonteCarloResult
    from powergraph.schema.architecture import ArchitectureBase

__all__ = [
    "architecture_graph",
    "montecarlo_band",
    "montecarlo_convergence",
    "montecarlo_histogram",
    "node_power",
    "power_by_domain",
    "sankey",
    "save",
]

#: Above this many points a trajectory is drawn from a min/max envelope (spikes kept).
MAX_DRAWN_POINTS = 20_000

# One palette for every figure (powergraph.analysis.palette), plotly ones included.
ROLE_NAMES = {"source": "source", "converter": "converter", "consumer": "consumer"}


# ----------------------------------------------------------------------------- helpers


def _figure(width_in: float, height_in: float) -> Figure:
    from matplotlib.figure import Figure

    return Figure(figsize=(width_in, height_in), dpi=100, layout="constrained")


def save(fig: Figure, path: str | Path, dpi: int = 100) -> Path:
    """Write ``fig`` to ``path``: PNG, SVG or PDF chosen by the extension; returns the path."""
    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    if fmt not in ("png", "svg", "pdf"):
        raise ModelError(f"cannot save a figure as '{path.suffix or path.name}': "
                         "use a .png, .svg or .pdf file name", ("path",))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format=fmt, dpi=dpi, metadata=_metadata(fmt))
    return path


def _metadata(fmt: str) -> dict[str, Any] | None:
    # Reproducible files: no creation date in SVG or PDF; PNG gets a plain software tag.
    if fmt == "svg":
        return {"Date": None}
    if fmt == "pdf":
        return {"CreationDate": None}
    return {"Software": "powergraph"}


def power_unit(max_abs_W: float) -> tuple[str, float]:
    """A readable power unit for values up to ``max_abs_W``: ``("W", 1)``, ``("kW", 1e3)``..."""
    for unit, scale in (("GW", 1e9), ("MW", 1e6), ("kW", 1e3)):
        if max_abs_W >= scale:
            return unit, scale
    return "W", 1.0


def energy_unit(max_abs_J: float) -> tuple[str, float]:
    """A readable energy unit for values up to ``max_abs_J``: J, kJ, MJ or GJ."""
    for unit, scale in (("GJ", 1e9), ("MJ", 1e6), ("kJ", 1e3)):
        if max_abs_J >= scale:
            return unit, scale
    return "J", 1.0


def _time_unit(duration_s: float) -> tuple[str, float]:
    if duration_s > 3 * 3600:
        return "h", 3600.0
    if duration_s > 1800:
        return "min", 60.0
    return "s", 1.0


def _fmt(value: float, unit: str) -> str:
    """``"244.9 W"``, ``"2.04 kJ"``: three or four significant digits."""
    a = abs(value)
    digits = 0 if a >= 1000 else 1 if a >= 10 else 2 if a >= 1 else 3
    return f"{value:,.{digits}f} {unit}"


def _fuel(kg: float) -> str:
    if abs(kg) >= 1.0:
        return f"{kg:,.3g} kg"
    if abs(kg) >= 1e-3:
        return f"{kg * 1e3:.3g} g"
    return f"{kg * 1e6:.3g} mg"


def _nominal(result: Result, what: str) -> Result:
    if not isinstance(result, Result):
        raise ModelError(f"{what} needs a powergraph Result (pg.solve(arch)), "
                         f"not {type(result).__name__}", ("result",))
    if result.sample_shape:
        raise ModelError(f"{what} draws a nominal run; this result holds samples "
                         f"{result.sample_shape} (use pg.solve(arch))", ("result",))
    return result


def _series(result: Result, values: Any) -> np.ndarray:
    return np.asarray(np.broadcast_to(values, result.time.shape), dtype=float)


def _check_node(name: str, nodes: Sequence[str] | Mapping[str, Any]) -> None:
    if name not in nodes:
        raise ModelError(f"no node '{name}'{did_you_mean(name, nodes)}", ("node",))


def _envelope(t: np.ndarray, y: np.ndarray, max_points: int = MAX_DRAWN_POINTS
              ) -> tuple[np.ndarray, np.ndarray]:
    """``(t, y)`` or, for long series, its min/max envelope per bin (spikes stay visible)."""
    n = t.size
    if n <= max_points:
        return t, y
    bins = max_points // 2
    edges = np.linspace(0, n, bins + 1).astype(int)
    starts = edges[:-1]
    lo = np.minimum.reduceat(y, starts)
    hi = np.maximum.reduceat(y, starts)
    tt = np.repeat(t[starts], 2)
    yy = np.column_stack([lo, hi]).ravel()
    return tt, yy


def _stride(n: int, max_points: int = MAX_DRAWN_POINTS) -> slice:
    return slice(None, None, max(1, -(-n // max_points)))


def _legend_above(ax: Axes, ncols: int) -> None:
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=ncols, frameon=False,
              fontsize=8.5, handlelength=2.2, borderaxespad=0.3)


def _style(ax: Axes) -> None:
    ax.grid(True, color="#dddddd", linewidth=0.6)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


# ----------------------------------------------------------------------------- power over time


def node_power(result: Result, node: str, window_s: float = 1.0,
               phases: Sequence[tuple[str, float, float]] | None = None) -> Figure:
    """A node's power P(t), its moving average P̄_T(t), and lines at its average and peak power.

    The paper's figures 9 and 10: the peak P̂_T is the largest moving average over the window T
    (``result.criteria(window_s)[node]["peak_W"]``), marked where it occurs.

    Parameters
    ----------
    result : Result
        A nominal run (``pg.solve(arch)``).
    node : str
        Node name.
    window_s : float
        Moving-average window T [s].
    phases : sequence of (name, start_s, stop_s), optional
        Flight phases drawn as shaded, labelled spans (e.g. ``arch.phases()``).
    """
    result = _nominal(result, "node_power")
    _check_node(node, result.nodes)
    t = result.time
    p = _series(result, result.power(node))
    filtered = filtered_power(t, p, window_s)
    crit = result.criteria(window_s=window_s)[node]
    average, peak = float(crit["average_W"]), float(crit["peak_W"])
    unit, scale = power_unit(float(max(np.max(np.abs(p)), abs(peak), 1e-300)))
    tunit, tscale = _time_unit(float(t[-1] - t[0]))

    fig = _figure(9.0, 4.2)
    ax = fig.add_subplot()
    tt, pp = _envelope(t, p)
    ax.plot(tt / tscale, pp / scale, color=OVERLAY_COLOURS["power"], linewidth=0.7, label="P(t)", gid="power")
    s = _stride(t.size)
    ax.plot(t[s] / tscale, filtered[s] / scale, color=OVERLAY_COLOURS["filtered"], linewidth=1.6,
            label=f"moving average $\\bar{{P}}_T(t)$, T = {window_s:g} s", gid="filtered")
    ax.axhline(average / scale, color=OVERLAY_COLOURS["average"], linestyle="--", linewidth=1.3,
               label=f"average = {_fmt(average / scale, unit)}", gid="average")
    ax.axhline(peak / scale, color=OVERLAY_COLOURS["peak"], linestyle="-.", linewidth=1.3,
               label=f"peak $\\hat{{P}}_T$ = {_fmt(peak / scale, unit)}", gid="peak")
    after = t >= t[0] + window_s - 1e-9 * max(1.0, abs(float(t[-1])))
    if np.any(after):
        k = int(np.flatnonzero(after)[np.argmax(filtered[after])])
        ax.plot([t[k] / tscale], [filtered[k] / scale], marker="o", color=OVERLAY_COLOURS["peak"],
                markersize=5, linestyle="none", gid="peak_marker")
        late = t[k] > t[0] + 0.75 * (t[-1] - t[0])
        ax.annotate(f"$\\hat{{P}}_T$ at t = {t[k] / tscale:.4g} {tunit}",
                    (t[k] / tscale, peak / scale), xytext=(-6 if late else 6, 5),
                    textcoords="offset points", fontsize=8, color=OVERLAY_COLOURS["peak"],
                    ha="right" if late else "left", va="bottom")
    ax.set_xlim(t[0] / tscale, t[-1] / tscale)
    ax.set_xlabel(f"time [{tunit}]")
    ax.set_ylabel(f"power [{unit}]")
    lo = min(0.0, float(np.min(p)), float(np.min(filtered))) / scale
    hi = max(0.0, float(np.max(p)), peak) / scale
    span = (hi - lo) or abs(hi) or 1.0
    ax.set_ylim(lo - (0.04 * span if lo < 0 else 0.0), hi + 0.1 * span)
    fig.suptitle(f"Power of {node} ({result.nodes[node].type}) — {result.architecture}")
    _style(ax)
    _legend_above(ax, ncols=4)
    _phases(fig, ax, phases, tscale)
    return fig


def _groups(result: Result, groups: Mapping[str, str] | None) -> dict[str, list[tuple[str, str]]]:
    """Group → [(node, "input" | "loss")]: consumers by type, converter losses together."""
    groups = dict(groups or {})
    for name in groups:
        _check_node(name, result.nodes)
        if result.nodes[name].role == "source":
            raise ModelError(f"'{name}' is a source: group consumers (or converters, for their "
                             "losses), not sources", ("groups", name))
    out: dict[str, list[tuple[str, str]]] = {}
    for name, r in result.nodes.items():
        if r.role == "consumer":
            out.setdefault(groups.get(name, r.type), []).append((name, "input"))
    for name, r in result.nodes.items():
        if r.role == "converter":
            out.setdefault(groups.get(name, "conversion losses"), []).append((name, "loss"))
    return out


def domain_groups(result: Result) -> dict[str, str]:
    """Consumer → the domain it is fed with ("electrical", "hydraulic", "pneumatic"...); the
    losses of each converter go with the domain it delivers."""
    from powergraph.nodes.base import domain_family

    out = {}
    for name, r in result.nodes.items():
        if r.role == "consumer" and r.input_domain:
            out[name] = domain_family(r.input_domain)
        elif r.role == "converter" and r.output_domains:
            out[name] = domain_family(r.output_domains[0]) + " losses"
    return out


def power_by_domain(
    result: Result,
    groups: Mapping[str, str] | str | None = None,
    phases: Sequence[tuple[str, float, float]] | None = None,
) -> Figure:
    """Stacked power drawn at the sources over time, by consumer group, with the losses on top.

    Σ source power = Σ consumer input + Σ converter losses (and dissipated surplus) − unserved
    demand, so the stack of the groups (consumers by node type unless ``groups`` maps a node to a
    group; converters' losses under ``"conversion losses"``) reaches the line of the sources'
    total at every time step. Demand that no source met (``result.unserved_W``) shows hatched
    between the sources' total and the top of the stack.

    Parameters
    ----------
    groups : mapping of str to str, or "domain", optional
        Node → group name, e.g. ``{"galley": "cabin", "lights": "cabin"}``. A converter mapped to
        a group adds its losses to that group. ``"domain"``: by domain (:func:`domain_groups`).
    phases : sequence of (name, start_s, stop_s), optional
        Flight phases drawn as shaded, labelled spans (e.g. ``arch.phases()`` of a mission).
    """
    result = _nominal(result, "power_by_domain")
    t = result.time
    mapping = domain_groups(result) if isinstance(groups, str) else groups
    parts = _groups(result, mapping)
    series: dict[str, np.ndarray] = {}
    for group, members in parts.items():
        total = np.zeros(t.shape)
        for name, what in members:
            r = result.nodes[name]
            total += _series(result, r.input_W if what == "input" else
                             np.asarray(r.loss_W) + np.asarray(r.dissipated_W))
        series[group] = total
    losses = [g for g, m in parts.items() if all(w == "loss" for _, w in m)]
    consumers = sorted((g for g in series if g not in losses),
                       key=lambda g: -float(np.trapezoid(series[g], t)))
    order = consumers + [g for g in losses if np.any(series[g] != 0)]
    from powergraph.analysis.breakdown import domain_power

    # the one account of the offtake: Σ of the sources' power (shaft + bleed) = total by domain
    sources = _series(result, domain_power(result)["total"])
    unserved = sum((_series(result, u) for u in result.unserved_W.values()), np.zeros(t.shape))

    stack = np.cumsum(np.array([series[g] for g in order]), axis=0) if order else np.zeros((0, t.size))
    top = stack[-1] if order else np.zeros(t.shape)
    unit, scale = power_unit(float(max(np.max(np.abs(sources)), np.max(np.abs(top)), 1e-300)))
    tunit, tscale = _time_unit(float(t[-1] - t[0]))

    fig = _figure(10.0, 4.6)
    ax = fig.add_subplot()
    colours = type_colours(order)
    s = _stride(t.size)
    ts = t[s] / tscale
    below = np.zeros(t.shape)
    for i, group in enumerate(order):
        is_loss = group in losses
        colour = LOSS_COLOUR if is_loss and group == "conversion losses" else colours[group]
        energy = float(np.trapezoid(series[group], t))
        eunit, escale = energy_unit(abs(energy))
        ax.fill_between(ts, below[s] / scale, stack[i][s] / scale, color=colour,
                        alpha=0.55 if is_loss else 0.8, linewidth=0,
                        hatch="///" if is_loss else None, edgecolor="white" if is_loss else None,
                        label=f"{group} ({_fmt(energy / escale, eunit)})", gid=f"stack:{group}")
        below = stack[i]
    if np.any(np.abs(unserved) > 1e-9 * max(1.0, float(np.max(np.abs(top))))):
        ax.fill_between(ts, sources[s] / scale, top[s] / scale, facecolor="none",
                        edgecolor="#333333", hatch="xx", linewidth=0, label="unserved demand",
                        gid="unserved")
    delivered = float(np.trapezoid(sources, t))
    dunit, dscale = energy_unit(abs(delivered))
    ax.plot(ts, sources[s] / scale, color="black", linewidth=1.1, gid="sources",
            label=f"sources total ({_fmt(delivered / dscale, dunit)})")
    ax.set_xlim(t[0] / tscale, t[-1] / tscale)
    ax.set_ylim(bottom=min(0.0, float(np.min(stack)) / scale * 1.05 if order else 0.0))
    ax.set_xlabel(f"time [{tunit}]")
    ax.set_ylabel(f"power at the sources [{unit}]")
    ax.set_title(f"Power drawn at the sources by consumer group — {result.architecture}")
    _style(ax)
    handles, labels = ax.get_legend_handles_labels()
    ax.legend(handles[::-1], labels[::-1], loc="upper left", bbox_to_anchor=(1.01, 1.0),
              frameon=False, fontsize=8.5, title="energy over the flight", title_fontsize=8.5)
    _phases(fig, ax, phases, tscale)
    return fig


def _phases(fig: Figure, ax: Axes, phases: Sequence[tuple[str, float, float]] | None,
            tscale: float) -> None:
    """Shaded spans with their names; names too wide for their span turn upright or, when they
    would still overlap a neighbour, are left out (the span stays)."""
    if not phases:
        return
    trans = ax.get_xaxis_transform()
    labels = []
    for i, phase in enumerate(phases):
        try:
            name, start, stop = phase
            start, stop = float(start), float(stop)
        except (TypeError, ValueError):
            raise ModelError(f"a phase must be (name, start_s, stop_s), got {phase!r}",
                             ("phases", i)) from None
        if not stop > start:
            raise ModelError(f"phase '{name}': stop_s ({stop:g}) must be after start_s "
                             f"({start:g})", ("phases", i))
        ax.axvspan(start / tscale, stop / tscale, color="#000000", alpha=0.04 if i % 2 else 0.09,
                   linewidth=0, zorder=0, gid=f"phase:{name}")
        ax.axvline(start / tscale, color="#999999", linewidth=0.6, linestyle=":", zorder=0.5)
        text = ax.text((start + stop) / 2 / tscale, 0.985, str(name), transform=trans,
                       ha="center", va="top", fontsize=8, color="#444444", clip_on=True,
                       zorder=5, gid=f"phase_label:{name}",
                       bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "alpha": 0.7,
                             "linewidth": 0})
        labels.append((text, start / tscale, stop / tscale))
    _fit_labels(fig, ax, labels)


def _fit_labels(fig: Figure, ax: Axes, labels: list[Any]) -> None:
    fig.draw_without_rendering()  # lays the figure out: text extents in display units
    changed = False
    for text, start, stop in labels:
        (x0, _), (x1, _) = ax.transData.transform([(start, 0.0), (stop, 0.0)])
        if text.get_window_extent().width > 0.95 * abs(x1 - x0):
            text.set_rotation(90)
            text.set_fontsize(7.5)
            changed = True
    if changed:
        fig.draw_without_rendering()
    shown = None
    for text, _, _ in labels:
        box = text.get_window_extent()
        if shown is not None and box.x0 < shown.x1 + 1:
            text.set_visible(False)
        else:
            shown = box


# ----------------------------------------------------------------------------- layered layout


@dataclass
class _Layout:
    """Layers of items (real nodes, ``~`` dummies on long edges, ``!`` loss sinks), ordered."""

    layers: list[list[str]]
    layer_of: dict[str, int]
    chains: dict[tuple[str, str], list[str]]  # real edge → its items u, dummies..., v
    pred: dict[str, list[str]] = field(default_factory=dict)
    succ: dict[str, list[str]] = field(default_factory=dict)


def _layer_numbers(graph: nx.DiGraph, roles: Mapping[str, str]) -> dict[str, int]:
    """Topological generation of each node; consumers (and dead ends) in the last layer."""
    layer = {n: i for i, generation in enumerate(nx.topological_generations(graph))
             for n in generation}
    last = max(layer.values(), default=0)
    for n in graph.nodes:
        if roles.get(n) == "consumer":
            layer[n] = last
    return layer


def _layout(graph: nx.DiGraph, roles: Mapping[str, str],
            extra: Sequence[tuple[str, str]] = ()) -> _Layout:
    """Sugiyama-style layers: dummies on long edges, barycentre ordering against crossings.

    ``extra`` are (node, sink) pairs whose sink goes in the layer right after the node (losses).
    """
    layer_of = _layer_numbers(graph, roles)
    edges = list(graph.edges)
    for node, sink in extra:
        layer_of[sink] = layer_of[node] + 1
        edges.append((node, sink))
    pred: dict[str, list[str]] = {n: [] for n in layer_of}
    succ: dict[str, list[str]] = {n: [] for n in layer_of}
    chains: dict[tuple[str, str], list[str]] = {}
    for u, v in edges:
        chain = [u]
        for k in range(layer_of[u] + 1, layer_of[v]):
            dummy = f"~{u}~{v}~{k}"
            layer_of[dummy] = k
            pred[dummy], succ[dummy] = [], []
            chain.append(dummy)
        chain.append(v)
        for a, b in pairwise(chain):
            succ[a].append(b)
            pred[b].append(a)
        chains[(u, v)] = chain
    count = max(layer_of.values(), default=0) + 1
    layers: list[list[str]] = [[] for _ in range(count)]
    for n in sorted(layer_of, key=lambda n: (n.startswith(("~", "!")), n)):
        layers[layer_of[n]].append(n)
    layers = _order(layers, pred, succ)
    return _Layout(layers, layer_of, chains, pred, succ)


def _crossings(layers: list[list[str]], succ: Mapping[str, list[str]]) -> int:
    total = 0
    for i in range(len(layers) - 1):
        here = {n: j for j, n in enumerate(layers[i])}
        there = {n: j for j, n in enumerate(layers[i + 1])}
        pairs = [(here[a], there[b]) for a in layers[i] for b in succ[a] if b in there]
        for x, (a1, b1) in enumerate(pairs):
            for a2, b2 in pairs[x + 1:]:
                if (a1 - a2) * (b1 - b2) < 0:
                    total += 1
    return total


def _order(layers: list[list[str]], pred: Mapping[str, list[str]],
           succ: Mapping[str, list[str]], sweeps: int = 8) -> list[list[str]]:
    pos = {n: float(j) for layer in layers for j, n in enumerate(layer)}
    best = [list(layer) for layer in layers]
    best_count = _crossings(best, succ)
    for sweep in range(sweeps):
        down = sweep % 2 == 0
        indices = range(1, len(layers)) if down else range(len(layers) - 2, -1, -1)
        neighbours = pred if down else succ
        for i in indices:
            def key(n: str, neighbours: Mapping[str, list[str]] = neighbours
                    ) -> tuple[float, bool, float]:
                near = [pos[m] for m in neighbours[n]]
                return (sum(near) / len(near) if near else pos[n], n.startswith("!"), pos[n])

            layers[i].sort(key=key)
            for j, n in enumerate(layers[i]):
                pos[n] = float(j)
        count = _crossings(layers, succ)
        if count < best_count:
            best, best_count = [list(layer) for layer in layers], count
    return best


def _place(layout: _Layout, size: Mapping[str, float], weight: Mapping[tuple[str, str], float],
           pad: float, height: float, iterations: int = 40) -> dict[str, float]:
    """Top coordinate (downwards) of every item: centred on its neighbours, order kept."""
    y: dict[str, float] = {}
    for layer in layout.layers:
        total = sum(size[n] for n in layer) + pad * (len(layer) - 1)
        top = (height - total) / 2
        for n in layer:
            y[n] = top
            top += size[n] + pad

    def centre(n: str) -> float:
        return y[n] + size[n] / 2

    def resolve(layer: list[str]) -> None:
        for a, b in pairwise(layer):
            y[b] = max(y[b], y[a] + size[a] + pad)
        if layer and y[layer[-1]] + size[layer[-1]] > height:
            y[layer[-1]] = height - size[layer[-1]]
            for a, b in zip(layer[-2::-1], layer[::-1], strict=False):
                y[a] = min(y[a], y[b] - pad - size[a])
        if layer and y[layer[0]] < 0:
            y[layer[0]] = 0.0
            for a, b in pairwise(layer):
                y[b] = max(y[b], y[a] + size[a] + pad)

    for it in range(iterations):
        alpha = 0.9**it
        for forward in (True, False):
            indices = range(1, len(layout.layers)) if forward else range(len(layout.layers) - 2, -1, -1)
            for i in indices:
                for n in layout.layers[i]:
                    links = ([(m, weight.get((m, n), 1.0)) for m in layout.pred[n]] if forward
                             else [(m, weight.get((n, m), 1.0)) for m in layout.succ[n]])
                    w = sum(max(v, 1e-12) for _, v in links)
                    if links:
                        target = sum(centre(m) * max(v, 1e-12) for m, v in links) / w
                        y[n] += (target - centre(n)) * alpha
                resolve(layout.layers[i])
    return y


def _graph_of(source: Result | ArchitectureBase) -> tuple[nx.DiGraph, dict[str, str], dict[str, str],
                                                           dict[tuple[str, str], float]]:
    """Graph, node types, node roles and feeder shares of a Result or an architecture."""
    if isinstance(source, Result):
        graph = nx.DiGraph()
        graph.add_nodes_from(source.nodes)
        graph.add_edges_from(source.edges)
        types = {n: r.type for n, r in source.nodes.items()}
        roles = {n: r.role for n, r in source.nodes.items()}
        shares: dict[tuple[str, str], float] = {}
        for (u, v), flow in source.edges.items():
            feeders = [e for e in source.edges if e[1] == v]
            if len(feeders) > 1:
                total = sum(float(np.sum(np.abs(source.edges[e]))) for e in feeders)
                shares[(u, v)] = float(np.sum(np.abs(flow))) / total if total else 1 / len(feeders)
        return graph, types, roles, shares
    from powergraph.nodes.base import NODE_TYPES
    from powergraph.solver.graph import build_graph

    graph = build_graph(source)
    types = {n: p.type for n, p in source.nodes.items()}
    roles = {n: NODE_TYPES[p.type].role for n, p in source.nodes.items()}
    shares = {(u, v): float(d["share"]) for u, v, d in graph.edges(data=True)
              if graph.in_degree(v) > 1}
    return graph, types, roles, shares


def _curve(x0: float, y0: float, x1: float, y1: float, points: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """A cubic Bézier from (x0, y0) to (x1, y1) leaving and arriving horizontally."""
    s = np.linspace(0.0, 1.0, points)
    xm = (x0 + x1) / 2
    bx = (1 - s) ** 3 * x0 + 3 * (1 - s) ** 2 * s * xm + 3 * (1 - s) * s**2 * xm + s**3 * x1
    by = (1 - s) ** 3 * y0 + 3 * (1 - s) ** 2 * s * y0 + 3 * (1 - s) * s**2 * y1 + s**3 * y1
    return bx, by


# ----------------------------------------------------------------------------- architecture graph


def architecture_graph(result_or_arch: Result | ArchitectureBase,
                       energy: Mapping[str, float] | None = None,
                       window_s: float = 1.0) -> Figure:
    """The architecture drawn left to right: sources left, consumers right, coloured by type.

    Layers are the topological generations of the graph (consumers all in the last one); node
    areas are proportional to the energy through each node (``energy``, J, or the criteria of a
    result); shares of nodes with several feeders label their feeding edges.

    Parameters
    ----------
    result_or_arch : Result or Architecture
        A nominal run (node sizes from its energies) or an architecture (uniform sizes unless
        ``energy`` is given).
    energy : mapping of str to float, optional
        Energy through each node [J]; overrides the result's.
    window_s : float
        Window of the criteria when the energies come from a result (does not change them).
    """
    source = result_or_arch
    if isinstance(source, Result):
        _nominal(source, "architecture_graph")
    graph, types, roles, shares = _graph_of(source)
    name = source.architecture if isinstance(source, Result) else source.name
    if energy is None and isinstance(source, Result):
        criteria = source.criteria(window_s=window_s)
        energy = {n: float(c["energy_J"]) for n, c in criteria.items()}
    if energy is not None:
        for n in energy:
            _check_node(n, types)

    layout = _layout(graph, roles)
    size = {n: (0.25 if n.startswith("~") else 1.0) for n in layout.layer_of}
    y = _place(layout, size, {}, pad=0.9, height=max(
        sum(size[n] for n in layer) + 0.9 * (len(layer) - 1) for layer in layout.layers))
    centre = {n: y[n] + size[n] / 2 for n in y}
    x = {n: float(layout.layer_of[n]) for n in layout.layer_of}
    height = max(centre.values(), default=0.0) + 1.0
    columns = len(layout.layers)

    fig = _figure(min(15.0, max(5.5, 1.65 * columns + 2.2)), min(12.0, max(3.2, 0.8 * height + 1.6)))
    ax = fig.add_subplot()
    rank = {"source": 0, "converter": 1, "consumer": 2}
    colours = type_colours(sorted(set(types.values()), key=lambda t: (
        rank.get(_role_of(t, types, roles), 3), t not in TYPE_COLOURS, t)))
    e_max = max((abs(v) for v in (energy or {}).values()), default=0.0)
    smin, smax = 180.0, 2600.0

    def area(n: str) -> float:
        if not energy or e_max <= 0:
            return 900.0
        return smin + (smax - smin) * max(float(energy.get(n, 0.0)), 0.0) / e_max

    for (u, v), chain in layout.chains.items():
        xs: list[float] = []
        ys: list[float] = []
        for a, b in pairwise(chain):
            bx, by = _curve(x[a], centre[a], x[b], centre[b])
            xs.extend(bx)
            ys.extend(by)
        ax.plot(xs, ys, color="#8a8a8a", linewidth=1.3, zorder=1, gid=f"edge:{u}->{v}",
                solid_capstyle="round")
        a, b = chain[-2], chain[-1]
        bx, by = _curve(x[a], centre[a], x[b], centre[b], points=41)
        ax.annotate("", xy=(bx[22], by[22]), xytext=(bx[19], by[19]), zorder=1.5,
                    arrowprops={"arrowstyle": "-|>", "color": "#6a6a6a", "lw": 1.2,
                                "mutation_scale": 13, "shrinkA": 0, "shrinkB": 0})
        if (u, v) in shares:
            ax.text(bx[27], by[27], f"{shares[(u, v)]:.0%}", fontsize=8, color="#444444",
                    ha="right", va="bottom", zorder=3,
                    bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "linewidth": 0,
                          "alpha": 0.85})

    real = [n for n in layout.layer_of if n in types]
    for n in real:
        ax.scatter([x[n]], [centre[n]], s=area(n), color=colours[types[n]], zorder=2,
                   edgecolors="white", linewidths=1.5, gid=f"node:{n}")
        radius_pt = np.sqrt(area(n)) / 2
        detail = types[n]
        if energy is not None and n in energy:  # each node in its own unit: no "0.000 GJ"
            nunit, nscale = energy_unit(abs(float(energy[n])))
            detail += f" · {_fmt(float(energy[n]) / nscale, nunit)}"
        ax.annotate(f"$\\bf{{{_tex(n)}}}$\n{detail}", (x[n], centre[n]),
                    xytext=(0, -radius_pt - 3), textcoords="offset points", ha="center",
                    va="top", fontsize=8.5, color="#222222", zorder=4, linespacing=1.15,
                    bbox={"boxstyle": "round,pad=0.12", "facecolor": "white", "alpha": 0.8,
                          "linewidth": 0})

    from matplotlib.lines import Line2D

    handles = [Line2D([], [], marker="o", linestyle="none", markersize=8, color=colours[t],
                      label=f"{t} ({_role_of(t, types, roles)})")
               for t in colours]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False,
              fontsize=8.5, title="node type (role)", title_fontsize=8.5)
    ax.set_xlim(-0.5, columns - 0.5)
    ax.set_ylim(height + 0.3, -0.9)
    ax.set_axis_off()
    title = f"Architecture — {name}"
    if energy is not None:
        title += "\nnode area ∝ energy through the node"
    ax.set_title(title, fontsize=11)
    ax.text(0.0, -0.02, "power flows left to right: sources → converters → consumers",
            transform=ax.transAxes, fontsize=8, color="#666666", va="top")
    return fig


def _tex(text: str) -> str:
    """Escape a node name for a mathtext bold label."""
    out = text
    for ch in "\\{}$_^%&#~":
        out = out.replace(ch, "\\" + ch)
    return out.replace(" ", "\\ ")


def _role_of(node_type: str, types: Mapping[str, str], roles: Mapping[str, str]) -> str:
    for n, t in types.items():
        if t == node_type:
            return ROLE_NAMES.get(roles[n], roles[n])
    return ""


# ----------------------------------------------------------------------------- sankey


def sankey(result: Result, min_fraction: float = 1e-3) -> Figure:
    """Energy flow over the flight, from the sources (engines with their extra fuel) to each
    consumer, with the losses branching off at each converter; band widths ∝ energy.

    A layered flow diagram (the layers of :func:`architecture_graph`): each node is a bar as tall
    as the energy through it, each edge a band as wide as the net energy it carries
    (∫ P dt, counted from 0 when the net flow is backwards), and each converter's losses and
    dissipated surplus a red band to a loss bar just right of it. Losses below ``min_fraction``
    of the largest flow are left out (buses are lossless).
    """
    result = _nominal(result, "sankey")
    t = result.time
    graph, types, roles, _ = _graph_of(result)

    def integral(values: Any) -> float:
        return float(np.trapezoid(_series(result, values), t))

    link: dict[tuple[str, str], float] = {e: max(integral(f), 0.0) for e, f in result.edges.items()}
    loss = {n: max(integral(np.asarray(r.loss_W) + np.asarray(r.dissipated_W)), 0.0)
            for n, r in result.nodes.items() if r.role != "consumer"}
    biggest = max([*link.values(), *loss.values(), 0.0])
    sinks = [(n, f"!{n}") for n, e in loss.items() if e > min_fraction * biggest and e > 0]
    for n, sink in sinks:
        link[(n, sink)] = loss[n]
    layout = _layout(graph, roles, sinks)

    value: dict[str, float] = {}
    for n in layout.layer_of:
        if n.startswith("~"):
            u, v = n[1:].split("~")[:2]
            value[n] = link[(u, v)]
        elif n.startswith("!"):
            value[n] = loss[n[1:]]
        else:
            into = sum(e for (_, b), e in link.items() if b == n)
            out = sum(e for (a, _), e in link.items() if a == n)
            value[n] = max(into, out)
    segment = {}
    for (u, v), chain in layout.chains.items():
        for a, b in pairwise(chain):
            segment[(a, b)] = link[(u, v)]

    height, pad = 1.0, 0.05
    most = max(len(layer) for layer in layout.layers)
    if most > 8:
        pad = 0.4 / most
    sums = [sum(value[n] for n in layer) for layer in layout.layers]
    ky = min((height - pad * (len(layer) - 1)) / s
             for layer, s in zip(layout.layers, sums, strict=True) if s > 0) if any(sums) else 1.0
    min_h = 0.004
    size = {n: max(value[n] * ky, min_h) for n in value}
    y = _place(layout, size, segment, pad=pad, height=height)

    columns = len(layout.layers)
    fig = _figure(min(15.0, max(7.0, 1.75 * columns + 1.4)), min(10.0, max(5.0, 0.5 * most + 3.4)))
    ax = fig.add_subplot()
    from matplotlib.patches import PathPatch, Rectangle
    from matplotlib.path import Path as MplPath

    colours = type_colours(sorted(set(types.values()), key=lambda t: (t not in TYPE_COLOURS, t)))
    bar = 0.07
    x = {n: float(layout.layer_of[n]) for n in layout.layer_of}
    # Where each band leaves and enters: stacked in the order of the other ends.
    out_at: dict[tuple[str, str], float] = {}
    in_at: dict[tuple[str, str], float] = {}
    for n in layout.layer_of:
        outs = sorted(layout.succ[n], key=lambda m: (m.startswith("!"), y[m]))
        top = y[n]
        for m in outs:
            out_at[(n, m)] = top
            top += segment[(n, m)] * ky
        ins = sorted(layout.pred[n], key=lambda m: y[m])
        top = y[n]
        for m in ins:
            in_at[(m, n)] = top
            top += segment[(m, n)] * ky

    for (u, v), chain in layout.chains.items():
        w = link[(u, v)] * ky
        if w <= 0:
            continue
        top_x: list[float] = []
        top_y: list[float] = []
        for a, b in pairwise(chain):
            x0 = x[a] + (0.0 if a.startswith("~") else bar)
            cx, cy = _curve(x0, out_at[(a, b)], x[b], in_at[(a, b)])
            top_x.extend(cx)
            top_y.extend(cy)
        xs = np.r_[top_x, top_x[::-1], top_x[0]]
        ys = np.r_[top_y, np.asarray(top_y[::-1]) + w, top_y[0]]
        codes = [MplPath.MOVETO] + [MplPath.LINETO] * (xs.size - 2) + [MplPath.CLOSEPOLY]
        is_loss = v.startswith("!")
        colour = LOSS_COLOUR if is_loss else colours[types[u]]
        ax.add_patch(PathPatch(MplPath(np.column_stack([xs, ys]), codes), facecolor=colour,
                               edgecolor="none", alpha=0.55 if is_loss else 0.35, zorder=1,
                               gid=f"band:{u}->{v}"))

    unit, scale = energy_unit(max(value.values(), default=0.0))
    fuel = result.fuel_kg()
    from powergraph.analysis.breakdown import domain_criteria, source_criteria

    parts = {n: {"shaft_J": float(c["shaft_W"]["energy_J"]), "bleed_J": float(c["bleed_W"]["energy_J"])}
             for n, c in source_criteria(result).items()}
    last = columns - 1
    for n in layout.layer_of:
        if n.startswith("~"):
            continue
        is_loss = n.startswith("!")
        colour = LOSS_COLOUR if is_loss else colours[types[n]]
        ax.add_patch(Rectangle((x[n], y[n]), bar, size[n], facecolor=colour, edgecolor="none",
                               zorder=2, gid=f"node:{n}"))
        nunit, nscale = energy_unit(abs(value[n]))  # each bar in its own unit
        if is_loss:
            label = f"losses {n[1:]}\n{_fmt(value[n] / nscale, nunit)}"
        else:
            label = f"$\\bf{{{_tex(n)}}}$\n{_fmt(value[n] / nscale, nunit)}"
            if n in parts and parts[n]["bleed_J"] > 0:
                label += (f"\nshaft {_fmt(parts[n]['shaft_J'] / nscale, nunit)}"
                          f" + bleed {_fmt(parts[n]['bleed_J'] / nscale, nunit)}")
            if n in result.engines:
                label += f"\nfuel +{_fuel(float(fuel[n]))}"
        right = layout.layer_of[n] == last or not layout.succ[n]
        ax.text(x[n] + bar + 0.03 if right or layout.layer_of[n] == 0 else x[n] - 0.03,
                y[n] + size[n] / 2, label, ha="left" if right or layout.layer_of[n] == 0 else "right",
                va="center", fontsize=8.5, color="#555555" if is_loss else "#222222",
                zorder=3, linespacing=1.15,
                bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "alpha": 0.75,
                      "linewidth": 0})
    bottom = max((y[n] + size[n] for n in y), default=height)
    ax.set_xlim(-0.15, last + 0.85)
    ax.set_ylim(max(bottom, height) + 0.03, -0.03)
    ax.set_axis_off()
    # the one account of the offtake (breakdown.domain_power): the sources' energies sum to it
    total = float(domain_criteria(result)["total"]["energy_J"])
    ax.set_title(f"Energy flow over the flight — {result.architecture}\n"
                 f"sources deliver {_fmt(total / scale, unit)}, extra fuel {_fuel(float(fuel['total']))}"
                 f" · band width ∝ energy", fontsize=10.5)
    return fig


# ----------------------------------------------------------------------------- Monte Carlo


def _criterion_unit(key: str, values: np.ndarray) -> tuple[str, float, str]:
    """Unit, scale and quantity name of a criterion from its key's suffix."""
    big = float(np.max(np.abs(values))) if values.size else 0.0
    if key.endswith("_J"):
        unit, scale = energy_unit(big)
        return unit, scale, "energy"
    if key.endswith("_W"):
        unit, scale = power_unit(big)
        return unit, scale, "power"
    return "-", 1.0, key


_LABELS = {"average_W": "average power", "peak_W": "peak power $\\hat{P}_T$", "max_W": "maximum power",
           "min_W": "minimum power", "energy_J": "energy"}


def montecarlo_histogram(mc: MonteCarloResult, node: str, criterion: str = "peak_W") -> Figure:
    """Histogram of a criterion over the samples with the fitted normal density (figure 13)."""
    x = np.asarray(mc.criterion(node, criterion), dtype=float)
    fit = mc.normal_fit(node, criterion)
    nominal = float(mc.nominal.criteria(window_s=mc.run.plan.window_s)[node][criterion])
    unit, scale, _ = _criterion_unit(criterion, np.r_[x, nominal])
    fig = _figure(8.0, 4.4)
    ax = fig.add_subplot()
    xs = x / scale
    label = _LABELS.get(criterion, criterion)
    if fit.std > 0:
        bins = int(np.clip(np.sqrt(x.size) * 1.5, 10, 50))
        ax.hist(xs, bins=bins, density=True, color=OVERLAY_COLOURS["power"], edgecolor="white", linewidth=0.6,
                label=f"{x.size} samples", gid="histogram")
        lo = min(xs.min(), (fit.mean - 4 * fit.std) / scale)
        hi = max(xs.max(), (fit.mean + 4 * fit.std) / scale)
        grid = np.linspace(lo, hi, 400)
        m, s = fit.mean / scale, fit.std / scale
        pdf = np.exp(-0.5 * ((grid - m) / s) ** 2) / (s * np.sqrt(2 * np.pi))
        ax.plot(grid, pdf, color=OVERLAY_COLOURS["filtered"], linewidth=1.8, gid="normal_fit",
                label=f"normal fit μ = {_fmt(m, unit)}, σ = {_fmt(s, unit)}\n"
                      f"(Kolmogorov–Smirnov p = {fit.p_value:.2f})")
        for q, text in ((-1.96, "μ − 1.96σ"), (1.96, "μ + 1.96σ")):
            ax.axvline(m + q * s, color=OVERLAY_COLOURS["filtered"], linestyle=":", linewidth=1.0)
            ax.text(m + q * s, 0.97, text, transform=ax.get_xaxis_transform(), fontsize=8,
                    ha="center", va="top", color=OVERLAY_COLOURS["filtered"],
                    bbox={"facecolor": "white", "alpha": 0.8, "linewidth": 0, "pad": 1})
        ax.set_ylabel(f"probability density [1/{unit}]")
    else:
        ax.hist(xs, bins=1, color=OVERLAY_COLOURS["power"], label=f"{x.size} samples (no spread)",
                gid="histogram")
        ax.set_ylabel("samples")
    ax.axvline(nominal / scale, color=OVERLAY_COLOURS["peak"], linestyle="--", linewidth=1.4, gid="nominal",
               label=f"nominal run {_fmt(nominal / scale, unit)}")
    ax.set_xlabel(f"{label} of {node} [{unit}]")
    window = f", T = {mc.run.plan.window_s:g} s" if criterion == "peak_W" else ""
    ax.set_title(f"{label} of {node}{window} — {mc.nominal.architecture}, Monte Carlo")
    _style(ax)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False, fontsize=8.5)
    return fig


def montecarlo_band(mc: MonteCarloResult, node: str, level: float | None = None,
                    window_s: float | None = None,
                    zoom: tuple[float, float] | bool = True) -> Figure:
    """The nominal power of a node over time within the band of the samples (figure 14).

    The band holds ``level`` of the samples at each time (quantiles ``(1 ∓ level)/2``). With
    ``window_s``, every trajectory is first replaced by its moving average P̄_T. A band is often
    thin at the scale of the flight: a second panel zooms on ``zoom = (start_s, stop_s)`` or, by
    default, on a tenth of the flight around the widest part of the band (``zoom=False``: none).
    """
    level = mc.level if level is None else level
    t = mc.time
    nominal = np.asarray(np.broadcast_to(mc.nominal.power(node), t.shape), dtype=float)
    if window_s is None:
        lower, median, upper = mc.band(node, level)
    else:
        if node not in mc.run.bands:
            mc.band(node, level)  # the error naming the collected bands
        q = [(1 - level) / 2, 0.5, (1 + level) / 2]
        filtered = filtered_power(t, np.asarray(mc.run.bands[node], dtype=float), window_s)
        lower, median, upper = np.quantile(filtered, q, axis=0)
        nominal = filtered_power(t, nominal, window_s)
    unit, scale = power_unit(float(max(np.max(np.abs(upper)), np.max(np.abs(nominal)), 1e-300)))
    tunit, tscale = _time_unit(float(t[-1] - t[0]))
    window: tuple[float, float] | None = None
    if zoom is True:
        k = int(np.argmax(upper - lower))
        half = 0.05 * float(t[-1] - t[0])
        a = min(max(float(t[k]) - half, float(t[0])), float(t[-1]) - 2 * half)
        window = (a, a + 2 * half)
    elif zoom is not False:
        window = (float(zoom[0]), float(zoom[1]))
        if not window[1] > window[0]:
            raise ModelError(f"zoom: stop ({window[1]:g} s) must be after start ({window[0]:g} s)",
                             ("zoom",))
    fig = _figure(9.0, 6.4 if window else 4.2)
    axes = fig.subplots(2, 1, height_ratios=[1.0, 1.0]) if window else [fig.add_subplot()]
    what = "power" if window_s is None else f"moving average of the power, T = {window_s:g} s"
    for i, ax in enumerate(axes):
        if i == 0:
            s = _stride(t.size)
            lo_t, hi_t = float(t[0]), float(t[-1])
        else:
            assert window is not None
            lo_t, hi_t = window
            inside = np.flatnonzero((t >= lo_t) & (t <= hi_t))
            s = slice(int(inside[0]), int(inside[-1]) + 1) if inside.size else slice(0, 0)
        ts = t[s] / tscale
        ax.fill_between(ts, lower[s] / scale, upper[s] / scale, color="#f0b27a", alpha=0.7,
                        linewidth=0, label=f"{100 * level:g} % band of {mc.samples} samples",
                        gid="band" if i == 0 else "band_zoom")
        ax.plot(ts, median[s] / scale, color="#b9770e", linewidth=0.9, linestyle="--",
                label="median of the samples", gid="median" if i == 0 else "median_zoom")
        ax.plot(ts, nominal[s] / scale, color=OVERLAY_COLOURS["filtered"], linewidth=1.0, label="nominal run",
                gid="nominal" if i == 0 else "nominal_zoom")
        ax.set_xlim(lo_t / tscale, hi_t / tscale)
        ax.set_xlabel(f"time [{tunit}]")
        ax.set_ylabel(f"{'power' if window_s is None else 'moving average'} [{unit}]")
        _style(ax)
        if i == 1:
            ax.set_title(f"zoom on {lo_t / tscale:.4g}–{hi_t / tscale:.4g} {tunit}", fontsize=9.5)
            axes[0].axvspan(lo_t / tscale, hi_t / tscale, color="#000000", alpha=0.06,
                            linewidth=0, zorder=0)
    fig.suptitle(f"{what[0].upper() + what[1:]} of {node} — {mc.nominal.architecture}, Monte Carlo")
    _legend_above(axes[0], ncols=3)
    return fig


def montecarlo_convergence(mc: MonteCarloResult, node: str, criterion: str = "peak_W") -> Figure:
    """Running mean of a criterion ± 1.96 standard errors against the number of samples."""
    n, mean, stderr = mc.convergence(node, criterion)
    unit, scale, _ = _criterion_unit(criterion, mean)
    fig = _figure(8.0, 4.0)
    ax = fig.add_subplot()
    ax.fill_between(n, (mean - 1.96 * stderr) / scale, (mean + 1.96 * stderr) / scale,
                    color=OVERLAY_COLOURS["power"], alpha=0.6, linewidth=0, gid="interval",
                    label="95 % confidence interval of the mean (± 1.96 standard errors)")
    ax.plot(n, mean / scale, color=OVERLAY_COLOURS["filtered"], linewidth=1.4, label="running mean",
            gid="mean")
    final, half = float(mean[-1]), float(1.96 * stderr[-1])
    ax.axhline(final / scale, color="#555555", linestyle=":", linewidth=1.0, gid="final",
               label=f"after {n[-1]} samples: {_fmt(final / scale, unit)} "
                     f"± {_fmt(half / scale, unit)}")
    if n.size > 1:
        ax.set_xscale("log")
        ax.set_xlim(1, n[-1])
        # the first few running means are far off: scale the axis on the samples from the 10th
        tail = slice(min(9, n.size - 1), None)
        lo = float(np.min(mean[tail] - 1.96 * stderr[tail])) / scale
        hi = float(np.max(mean[tail] + 1.96 * stderr[tail])) / scale
        margin = 0.15 * max(hi - lo, 1e-12 * max(abs(hi), 1.0))
        ax.set_ylim(lo - margin, hi + margin)
    label = _LABELS.get(criterion, criterion)
    ax.set_xlabel("number of samples")
    ax.set_ylabel(f"mean {label} [{unit}]")
    fig.suptitle(f"Convergence of the mean {label} of {node} — {mc.nominal.architecture}")
    _style(ax)
    _legend_above(ax, ncols=2)
    return fig
