"""Benchmark the solved voltages on the shipped aircraft (not a pytest test).

For each architecture, times the nominal solve (best of ``--repeat``, :func:`time.perf_counter`)
with the network's voltages solved (the default: a backward/forward sweep behind every cable)
and with the sweep switched off (every node at its feeder's regulated voltage, as before the
sweep existed), and prints the sweeps it took, the nodes each sweep evaluates again, the ratio
of the two times and the largest change in any node's power between the two.

Usage::

    PYTHONPATH=. python3 benchmarks/bench_voltages.py [FILE...] [--repeat 3]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import powergraph as pg  # noqa: E402
from powergraph.nodes.base import SolveContext  # noqa: E402
from powergraph.solver.solve import Network, solve_network  # noqa: E402

SHIPPED = ["a320_conventional.yaml", "more_electric.yaml", "all_electric.yaml"]


def timed(arch: pg.Architecture, solved: bool, repeat: int) -> tuple[float, Network, pg.Result]:
    best = float("inf")
    for _ in range(repeat):
        network = Network(arch)
        if not solved:
            network.voltage_plan = None
        ctx = SolveContext(arch.time.grid(), (), mission=arch.mission, keep_signals=False)
        start = time.perf_counter()
        result = solve_network(network, ctx)
        best = min(best, time.perf_counter() - start)
    return best, network, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*",
                        default=[str(ROOT / "architectures" / f) for f in SHIPPED])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print(f"{'architecture':<24} {'points':>7} {'cables':>6} {'loop':>5} {'sweeps':>6} "
          f"{'nominal s':>9} {'solved s':>9} {'ratio':>6} {'max |dP| W':>11}")
    for file in args.files:
        arch = pg.load(file)
        t_nominal, _, nominal = timed(arch, False, args.repeat)
        t_solved, network, solved = timed(arch, True, args.repeat)
        plan = network.voltage_plan
        change = max(float(np.max(np.abs(solved.power(n) - nominal.power(n))))
                     for n in solved.nodes)
        print(f"{Path(file).stem:<24} {arch.time.grid().size:>7} "
              f"{len(plan.cables) if plan else 0:>6} {len(plan.loop) if plan else 0:>5} "
              f"{network.voltage_sweeps:>6} {t_nominal:>9.3f} {t_solved:>9.3f} "
              f"{t_solved / t_nominal:>6.2f} {change:>11.3f}")


if __name__ == "__main__":
    main()
