"""Search the A320-size aircraft's design space (examples/a320_space.yaml) with NSGA-II.

Per surface group servo controls, EHAs or EMAs; bleed or electric packs; the IDG rating; no
limit violated; objectives: the systems' fuel (offtakes, drag, mass, APU) and their mass.
Writes the front (optimize_a320/front.csv, one architecture file per Pareto design in
optimize_a320/designs/) and the figure docs/images/optimize_a320.png (docs/optimize.md).

    python examples/optimize_a320.py            # about two minutes on two cores
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import powergraph as pg

HERE = Path(__file__).resolve().parent


def main(out: str = "optimize_a320", workers: int = 2) -> None:
    start = time.perf_counter()
    result = pg.optimize(HERE / "a320_space.yaml", workers=workers, out=out, resume=True,
                         progress=True)
    print(result.text())
    print(f"\n{len(result.designs)} designs evaluated in {time.perf_counter() - start:.0f} s "
          f"({workers} workers); front in {out}/front.csv, designs in {out}/designs/")
    feasible = [d for d in result.designs if d.feasible]
    print(f"{len(feasible)} feasible of {len(result.designs)}; the infeasible ones:")
    for d in result.designs:
        if not d.feasible:
            print("  " + ", ".join(f"{k}={v}" for k, v in d.values.items())
                  + f": {'; '.join(d.outcome.kinds) or d.outcome.error}")
    image = HERE.parent / "docs" / "images" / "optimize_a320.png"
    image.parent.mkdir(parents=True, exist_ok=True)
    result.plot(image, "fuel_kg", "system_mass_kg")
    print(f"figure: {image}")


if __name__ == "__main__":
    main(*(sys.argv[1:2] or []))
