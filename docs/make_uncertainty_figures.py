"""Monte Carlo spreads of the three shipped aircraft with their library uncertainty models.

Writes ``docs/images/montecarlo_fuel.png`` (histograms of the offtake fuel) and
``docs/images/montecarlo_offtake_band.png`` (the 95 % band of the total power taken at the
engines and APU over the flight, with the nominal run), and prints the table of
``docs/uncertainty.md`` (mean, std and 95 % interval of the offtake fuel and of the peak of the
total offtake, and the parameters the fuel depends on most).

    PYTHONPATH=. python docs/make_uncertainty_figures.py [--samples 200] [--workers 2]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
AIRCRAFT = {"A320 conventional": "a320_conventional", "787-like more-electric": "more_electric",
            "all-electric": "all_electric"}


def _rank(a: np.ndarray) -> np.ndarray:
    return np.argsort(np.argsort(a)).astype(float)


def spreads(name: str, samples: int, workers: int) -> dict:
    import powergraph as pg
    from powergraph.solver.criteria import node_criteria

    arch = pg.load(ROOT / "architectures" / f"{name}.yaml")
    from powergraph.solver.solve import Network

    nominal = pg.solve(arch)
    sources = set(nominal.engines)  # engines and APUs (a battery is storage, not offtake)
    # the total offtake: what the nodes fed by the engines draw (shaft and bleed alike)
    network = Network(arch)
    direct = [n for n, feeders in network.feeders.items() if set(feeders) & sources]
    assert all(set(network.feeders[n]) <= sources for n in direct), "mixed feeders"
    mc = pg.monte_carlo(arch, samples=samples, seed=1, workers=workers, uncertain=True,
                        bands=direct)
    t = nominal.time
    total = np.zeros((samples, t.size))
    for node in direct:
        total += mc.run.bands[node]
    peak = node_criteria(t, total, 1.0)["peak_W"]
    nominal_total = sum(nominal.power(n) for n in direct)
    fuel = mc.fuel_kg()
    # what the spread comes from: rank correlation of the fuel with each parameter
    values = mc.parameter_values
    ranks = _rank(fuel)
    corr = []
    for j, pname in enumerate(mc.parameter_names):
        column = values[:, j]
        if np.ptp(column) > 0:
            corr.append((float(np.corrcoef(_rank(column), ranks)[0, 1]), pname))
    corr.sort(key=lambda c: -abs(c[0]))
    return {"t": t, "fuel": fuel, "peak": peak, "band": np.percentile(total, [2.5, 50, 97.5], axis=0),
            "nominal_total": nominal_total, "nominal_fuel": nominal.fuel_kg()["total"],
            "nominal_peak": float(node_criteria(t, nominal_total, 1.0)["peak_W"]),
            "parameters": len(mc.parameter_names), "top": corr[:4], "samples": samples}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results = {label: spreads(name, args.samples, args.workers)
               for label, name in AIRCRAFT.items()}
    images = ROOT / "docs" / "images"
    images.mkdir(parents=True, exist_ok=True)

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6), constrained_layout=True)
    for ax, (label, r) in zip(axes, results.items(), strict=True):
        ax.hist(r["fuel"], bins=25, color="tab:blue", alpha=0.8)
        ax.axvline(r["nominal_fuel"], color="k", lw=1.2, label="nominal")
        lo, hi = np.percentile(r["fuel"], [2.5, 97.5])
        ax.axvspan(lo, hi, color="tab:orange", alpha=0.15, label="95 %")
        ax.set_title(label)
        ax.set_xlabel("systems fuel (all causes), kg")
        ax.legend(fontsize=8)
    axes[0].set_ylabel(f"samples (of {args.samples})")
    fig.savefig(images / "montecarlo_fuel.png", dpi=110)

    fig, axes = plt.subplots(3, 1, figsize=(11, 8.5), sharex=True, constrained_layout=True)
    for ax, (label, r) in zip(axes, results.items(), strict=True):
        hours = r["t"] / 3600.0
        lower, median, upper = (b / 1e3 for b in r["band"])
        ax.fill_between(hours, lower, upper, color="tab:orange", alpha=0.35, lw=0,
                        label="95 % band")
        ax.plot(hours, median, color="tab:red", lw=0.5, ls="--", label="median")
        ax.plot(hours, r["nominal_total"] / 1e3, color="k", lw=0.6, label="nominal")
        ax.set_ylabel("total offtake, kW")
        ax.set_title(label, fontsize=10)
        ax.legend(fontsize=8, loc="upper right")
    axes[-1].set_xlabel("time, h")
    fig.savefig(images / "montecarlo_offtake_band.png", dpi=110)

    print("| aircraft | parameters | fuel mean ± std, kg | 95 % interval, kg | "
          "nominal, kg | total peak mean ± std, kW | 95 % interval, kW | nominal, kW |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for label, r in results.items():
        f, p = r["fuel"], r["peak"] / 1e3
        print(f"| {label} | {r['parameters']} | {f.mean():.1f} ± {f.std(ddof=1):.1f} | "
              f"{np.percentile(f, 2.5):.1f} – {np.percentile(f, 97.5):.1f} | "
              f"{r['nominal_fuel']:.1f} | {p.mean():.1f} ± {p.std(ddof=1):.1f} | "
              f"{np.percentile(p, 2.5):.1f} – {np.percentile(p, 97.5):.1f} | "
              f"{r['nominal_peak'] / 1e3:.1f} |")
    print()
    for label, r in results.items():
        top = ", ".join(f"{name} ({c:+.2f})" for c, name in r["top"])
        print(f"- {label}: {top}")


if __name__ == "__main__":
    main()
