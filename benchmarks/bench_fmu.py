"""What an FMU node costs per communication step (not a pytest test).

Builds the test FMU of ``tests/nodes/fmu_models.py`` (FMI 3.0 with pythonfmu3, FMI 2.0 with
pythonfmu when installed) into a temporary folder, solves an architecture with one FMU node on
a grid of ``--points`` points (0.1 s step) and prints, as the best of ``--repeat`` runs, the
co-simulation time per step (set inputs, get output, doStep), the same for a ``load`` node with
the same profile, and the cost of a Monte Carlo run (the FMU is stepped once, not per sample).

Usage::

    PYTHONPATH=. python3 benchmarks/bench_fmu.py [--points 72001] [--repeat 3] [--samples 200]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "nodes"))

ARCH = """\
format: powergraph/1
name: fmu benchmark
time: {{start_s: 0, stop_s: {stop}, step_s: 0.1}}
uncertain: true
nodes:
  eng: {{type: engine, shaft_sfc_kg_per_kWh: 0.14}}
  gen: {{type: generator, from: eng, kind: dc, voltage_V: 270, efficiency: 0.9}}
  fan: {node}
"""
FMU_NODE = ("{type: fmu, from: gen, fmu: %s, parameters: {k_gain: 0.04}, inputs: {speed_cmd: "
            "{sine: {amplitude: 100, frequency_Hz: 0.05, offset: 300}}}, output: {current_A: I_motor}, "
            "uncertainty: {alpha: {dist: normal, mean: 1, std: 0.05}}}")
LOAD_NODE = ("{type: load, from: gen, profile: {current_A: {sine: {amplitude: 4, frequency_Hz: 0.05, "
             "offset: 12}}}, uncertainty: {alpha: {dist: normal, mean: 1, std: 0.05}}}")


def best(fn, repeat: int) -> float:  # type: ignore[no-untyped-def]
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=72001)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--samples", type=int, default=200)
    args = parser.parse_args()

    from fmu_models import build_fmu

    import powergraph as pg
    from powergraph.nodes import fmu as fmu_node

    stop = (args.points - 1) * 0.1
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        versions = [("3.0", "Fan")]
        try:
            import pythonfmu  # noqa: F401

            versions.append(("2.0", "Fan2"))
        except ImportError:
            pass
        (folder / "load.yaml").write_text(ARCH.format(stop=stop, node=LOAD_NODE))
        load_arch = pg.load(folder / "load.yaml")
        t_load = best(lambda: pg.solve(load_arch), args.repeat)
        print(f"grid: {args.points} points; load node solve: {t_load * 1e3:.1f} ms "
              f"({t_load / args.points * 1e6:.3f} µs/point)")
        for version, name in versions:
            build_fmu(folder, version, name=name, output="I_motor", unit="A")
            path = folder / f"{name}.yaml"
            path.write_text(ARCH.format(stop=stop, node=FMU_NODE % f"{name}.fmu"))
            arch = pg.load(path)

            def cold() -> None:
                fmu_node._HISTORIES.clear()
                pg.solve(arch)  # noqa: B023

            t_cold = best(cold, args.repeat)
            t_warm = best(lambda: pg.solve(arch), args.repeat)  # noqa: B023
            per_step = (t_cold - t_warm) / (args.points - 1)
            print(f"FMI {version} (python FMU, fmpy): solve {t_cold:.2f} s, "
                  f"{per_step * 1e6:.1f} µs per step; cached history: {t_warm * 1e3:.1f} ms")
            fmu_node._HISTORIES.clear()
            start = time.perf_counter()
            pg.monte_carlo(arch, samples=args.samples, seed=1)
            t_mc = time.perf_counter() - start
            print(f"  monte carlo {args.samples} samples: {t_mc:.2f} s (FMU stepped once)")


if __name__ == "__main__":
    main()
