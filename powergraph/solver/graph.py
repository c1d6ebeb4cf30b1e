"""The architecture as a networkx DiGraph (edges feeder → consumer) and its consistency checks."""

from __future__ import annotations

import networkx as nx

from powergraph.errors import GraphError, Loc, Problem
from powergraph.nodes.base import NODE_TYPES, Node
from powergraph.schema.architecture import ArchitectureBase
from powergraph.schema.hints import did_you_mean
from powergraph.schema.nodes import FedParams


def make_nodes(arch: ArchitectureBase) -> dict[str, Node]:
    """One node object per architecture entry."""
    return {name: NODE_TYPES[params.type](name, params) for name, params in arch.nodes.items()}


def _problem(arch: ArchitectureBase, message: str, loc: Loc) -> Problem:
    if arch.source is not None:
        return arch.source.problem(message, loc)
    return Problem(message, loc)


def _describe(node: Node) -> str:
    return f"'{node.name}' ({node.type_name})"


def build_graph(arch: ArchitectureBase, nodes: dict[str, Node] | None = None) -> nx.DiGraph:
    """The power graph with ``share`` on each edge, after every check; raises :class:`GraphError`.

    Checks: feeders exist; sources have no feeders and every other node has; feeder and consumer
    domains match; the graph is acyclic (so every node reaches a source).
    """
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
            loc: Loc = (*node.loc, "from") if isinstance(params.feeders, str) else (
                *node.loc, "from", feeder)
            if feeder not in nodes:
                problems.append(_problem(
                    arch, f"unknown feeder '{feeder}'{did_you_mean(feeder, nodes)}", loc))
                continue
            if feeder == name:
                problems.append(_problem(arch, f"'{name}' cannot feed itself", loc))
                continue
            source = nodes[feeder]
            if source.output_domain is None:
                problems.append(_problem(
                    arch, f"{_describe(source)} is a consumer and feeds nothing", loc))
                continue
            if source.output_domain != node.input_domain:
                problems.append(_problem(
                    arch,
                    f"{_describe(node)} takes {node.input_domain} power but {_describe(source)} "
                    f"delivers {source.output_domain} power; put a converter between them", loc))
                continue
            graph.add_edge(feeder, name, share=share)
    if problems:
        raise GraphError(problems)
    try:
        cycle = nx.find_cycle(graph)
    except nx.NetworkXNoCycle:
        return graph
    path = " → ".join([edge[0] for edge in cycle] + [cycle[0][0]])
    problems = [_problem(arch, f"power cannot flow in a loop: {path}", (*nodes[v].loc, "from"))
                for _, v in cycle]
    raise GraphError(problems)


def check_graph(arch: ArchitectureBase) -> list[Problem]:
    """The problems :func:`build_graph` would raise, as a list."""
    try:
        build_graph(arch)
    except GraphError as exc:
        return exc.problems
    return []
