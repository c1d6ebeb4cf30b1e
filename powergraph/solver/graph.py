"""The architecture as a networkx DiGraph (edges feeder → consumer) and its consistency checks."""

from __future__ import annotations

from typing import TYPE_CHECKING

from powergraph.errors import GraphError, Loc, Problem
from powergraph.nodes.base import NODE_TYPES, Node
from powergraph.schema.architecture import ArchitectureBase
from powergraph.schema.hints import did_you_mean
from powergraph.schema.nodes import FedParams

if TYPE_CHECKING:
    import networkx as nx

VOLTAGE_TOLERANCE = 0.15  # a consumer rated U accepts a feeder within ±15 % of U


def make_nodes(arch: ArchitectureBase) -> dict[str, Node]:
    """One node object per architecture entry."""
    return {name: NODE_TYPES[params.type](name, params) for name, params in arch.nodes.items()}


def _problem(arch: ArchitectureBase, message: str, loc: Loc) -> Problem:
    if arch.source is not None:
        return arch.source.problem(message, loc)
    return Problem(message, loc)


def _describe(node: Node) -> str:
    return f"'{node.name}' ({node.type_name})"


def _from_loc(node: Node, feeder: str) -> Loc:
    params = node.params
    assert isinstance(params, FedParams)
    return (*node.loc, "from") if isinstance(params.feeders, str) else (*node.loc, "from", feeder)


def _words(domains: tuple[str, ...]) -> str:
    if set(domains) == {"electrical_ac", "electrical_dc"}:
        return "electrical"
    return " or ".join(f"{d[len('electrical_'):].upper()} electrical" if d.startswith("electrical_")
                       else d for d in domains)


def build_graph(arch: ArchitectureBase, nodes: dict[str, Node] | None = None) -> nx.DiGraph:
    """The power graph, after every check; raises :class:`GraphError` with located problems.

    Edges carry ``share`` (a number or a signal) and ``domain``; nodes carry ``input_domain``,
    ``output_domains`` and ``voltage_V`` (nominal). Checks: feeders exist; the graph is acyclic
    (so every node reaches a source); each feeder delivers a domain its consumer takes (hydraulic
    power cannot feed an electrical bus, AC cannot feed a DC load); all feeders of a node deliver
    the same domain; a consumer rated for a supply voltage is fed at that voltage.
    """
    import networkx as nx  # imported here: keeps `import powergraph` fast

    nodes = nodes or make_nodes(arch)
    graph = nx.DiGraph()
    problems: list[Problem] = []
    for name in sorted(nodes):
        graph.add_node(name)
    for name, node in nodes.items():
        params = node.params
        if not isinstance(params, FedParams):
            continue
        for feeder, share in params.shares.items():
            loc = _from_loc(node, feeder)
            if feeder not in nodes:
                problems.append(_problem(
                    arch, f"unknown feeder '{feeder}'{did_you_mean(feeder, nodes)}", loc))
            elif feeder == name:
                problems.append(_problem(arch, f"'{name}' cannot feed itself", loc))
            elif nodes[feeder].role == "consumer":
                problems.append(_problem(
                    arch, f"{_describe(nodes[feeder])} is a consumer and feeds nothing", loc))
            else:
                graph.add_edge(feeder, name, share=share)
    if problems:
        raise GraphError(problems)
    if nx.is_directed_acyclic_graph(graph):
        _check_domains(arch, nodes, graph)
        return graph
    cycle = nx.find_cycle(graph)
    path = " → ".join([edge[0] for edge in cycle] + [cycle[0][0]])
    raise GraphError([_problem(arch, f"power cannot flow in a loop: {path}", (*nodes[v].loc, "from"))
                      for _, v in cycle])


def _check_domains(arch: ArchitectureBase, nodes: dict[str, Node], graph: nx.DiGraph) -> None:
    import networkx as nx

    problems: list[Problem] = []
    failed: set[str] = set()  # nodes already reported: do not report their consumers again
    # Lexicographic tie-breaking: results do not depend on the order of nodes in the file.
    order = list(nx.lexicographical_topological_sort(graph))
    graph.graph["order"] = order
    for name in order:
        node = nodes[name]
        accepted = node.input_domains()
        received: str | None = None
        voltage: float | None = None
        for feeder in sorted(graph.predecessors(name)):
            if feeder in failed:
                failed.add(name)
                continue
            offered = graph.nodes[feeder].get("output_domains", ())
            common = [d for d in offered if d in accepted]
            loc = _from_loc(node, feeder)
            if not common:
                problems.append(_problem(
                    arch, f"{_describe(node)} takes {_words(accepted)} power but "
                          f"{_describe(nodes[feeder])} delivers {_words(offered)} power; "
                          "put a converter between them", loc))
                failed.add(name)
                continue
            domain = common[0]
            graph.edges[feeder, name]["domain"] = domain
            if received is not None and domain != received:
                problems.append(_problem(
                    arch, f"the feeders of '{name}' deliver different kinds of power "
                          f"({_words((received,))} and {_words((domain,))})", loc))
            received = received or domain
            feeder_voltage = graph.nodes[feeder].get("voltage_V")
            if voltage is None:
                voltage = feeder_voltage
            rated = node.rated_voltage_V()
            if rated is not None and feeder_voltage is not None and \
                    abs(feeder_voltage - rated) > VOLTAGE_TOLERANCE * rated:
                problems.append(_problem(
                    arch, f"{_describe(node)} is rated for {rated:g} V but "
                          f"{_describe(nodes[feeder])} supplies {feeder_voltage:g} V; "
                          "put a converter between them", loc))
        graph.nodes[name]["input_domain"] = received
        graph.nodes[name]["output_domains"] = node.output_domains(received)
        graph.nodes[name]["voltage_V"] = node.nominal_voltage_V(voltage)
    if problems:
        raise GraphError(problems)


def check_graph(arch: ArchitectureBase) -> list[Problem]:
    """The problems :func:`build_graph` would raise, as a list."""
    try:
        build_graph(arch)
    except GraphError as exc:
        return exc.problems
    return []
