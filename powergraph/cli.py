"""The ``powergraph`` command line.

Bad input ends with exit status 1 and one ``FILE:LINE:COL: error: dotted.path: message`` line per
problem on standard error, never a traceback (set ``POWERGRAPH_DEBUG=1`` to see one for a bug).
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import sys
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import click
import numpy as np

F = TypeVar("F", bound=Callable[..., Any])


def _fail(lines: list[str]) -> None:
    for line in lines:
        click.echo(line, err=True)
    sys.exit(1)


def guarded(func: F) -> F:
    """Turn every error into located one-line messages and exit status 1."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        from powergraph.errors import InputError, ModelError, PowergraphError

        try:
            # Overflows and invalid values are detected and reported as located problems; the
            # numpy/scipy warnings would only add unlocated lines.
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                return func(*args, **kwargs)
        except InputError as exc:
            _fail([p.format() for p in exc.problems])
        except ModelError as exc:
            _fail([f"<input>:1:1: error: {exc}"])
        except PowergraphError as exc:
            _fail([f"<input>:1:1: error: <root>: {exc}"])
        except (KeyboardInterrupt, BrokenPipeError):
            sys.exit(130)
        except Exception as exc:  # a bug: still one line, no traceback
            if os.environ.get("POWERGRAPH_DEBUG"):
                raise
            _fail([f"<input>:1:1: error: <root>: internal error ({type(exc).__name__}: {exc}); "
                   "please report it (POWERGRAPH_DEBUG=1 shows the traceback)"])

    return wrapper  # type: ignore[return-value]


def _check_window(ctx: click.Context, param: click.Parameter, value: float) -> float:
    if not value > 0:
        raise click.BadParameter("the window must be > 0 s")
    return value


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="powergraph")
def main() -> None:
    """powergraph: a virtual iron bird for aircraft system architectures."""


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@guarded
def validate(files: tuple[str, ...]) -> None:
    """Check architecture files; exit 0 when all are valid."""
    import powergraph as pg

    failures: list[str] = []
    for file in files:
        try:
            arch = pg.load(file)
        except pg.InputError as exc:
            failures.extend(p.format() for p in exc.problems)
            continue
        click.echo(f"{file}: ok ({len(arch.nodes)} nodes)")
    if failures:
        _fail(failures)


@main.command()
@guarded
def schema() -> None:
    """Print the JSON Schema (draft 2020-12) of an architecture file."""
    from powergraph.schema.jsonschema import architecture_json_schema

    click.echo(json.dumps(architecture_json_schema(), indent=2))


def _solve_json(arch: Any, result: Any, window_s: float) -> dict[str, Any]:
    import powergraph as pg
    from powergraph.analysis.report import solve_summary

    try:
        with np.errstate(all="ignore"):
            return solve_summary(arch, result, window_s)
    except pg.ModelError as exc:
        raise pg.locate(arch, exc) from None


@main.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--json", "as_json", is_flag=True, help="print the criteria as JSON")
@click.option("--out", type=click.Path(dir_okay=False),
              help="write the time series and criteria: .csv, .parquet or .nc, by extension")
@click.option("--everything", is_flag=True,
              help="with a .csv --out: every quantity (losses, currents...), not only each power")
@click.option("--violations", "violations", type=click.Choice(["summary", "all"]),
              default="summary", show_default=True,
              help="limits exceeded: one line per node and kind, or every interval")
@guarded
def solve(file: str, window_s: float, as_json: bool, out: str | None, everything: bool,
          violations: str) -> None:
    """Nominal inverse run: per-node criteria and fuel."""
    import powergraph as pg
    from powergraph.analysis.export import export
    from powergraph.analysis.report import criteria_table

    arch = pg.load(file)
    result = pg.solve(arch)
    summary = _solve_json(arch, result, window_s)
    if out:
        export(result, Path(out), window_s, everything)
    if as_json:
        click.echo(json.dumps(summary, indent=2))
    else:
        click.echo(criteria_table(summary, result, violations))


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--json", "as_json", is_flag=True, help="print {\"runs\": [solve JSON, ...]}")
@click.option("--nodes", "all_nodes", is_flag=True, help="show every node, not only the sources")
@guarded
def compare(files: tuple[str, ...], window_s: float, as_json: bool, all_nodes: bool) -> None:
    """Solve several architectures and show them side by side."""
    import powergraph as pg
    from powergraph.analysis.report import comparison_table

    archs = [pg.load(f) for f in files]
    runs = [_solve_json(a, pg.solve(a), window_s) for a in archs]
    if as_json:
        click.echo(json.dumps({"runs": runs}, indent=2))
    else:
        click.echo(comparison_table(runs, nodes=all_nodes))


def _need_matplotlib() -> None:
    try:
        import matplotlib  # noqa: F401
    except ModuleNotFoundError:
        from powergraph.errors import PowergraphError

        raise PowergraphError("figures need matplotlib: pip install 'powergraph[plot]'") from None


def _phase_option(values: tuple[str, ...]) -> list[tuple[str, float, float]]:
    from powergraph.errors import ModelError

    phases = []
    for i, text in enumerate(values):
        name, _, span = text.partition("=")
        start, _, stop = span.partition(":")
        try:
            phases.append((name, float(start), float(stop)))
        except ValueError:
            raise ModelError(f"--phase takes NAME=START:STOP (seconds), not '{text}'",
                             ("phase", i)) from None
    return phases


@main.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--kind", type=click.Choice(["node", "domain", "graph", "sankey"]), default="node",
              show_default=True, help="node power, power by consumer group, architecture, energy flow")
@click.option("--node", help="node of --kind node (default: the first source)")
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--phase", "phases", multiple=True, metavar="NAME=START:STOP",
              help="a flight phase to shade, s (repeatable; default: the mission's phases)")
@click.option("--out", required=True, type=click.Path(dir_okay=False),
              help="FILE.png, FILE.svg or FILE.pdf")
@guarded
def plot(file: str, kind: str, node: str | None, window_s: float, phases: tuple[str, ...],
         out: str) -> None:
    """Draw one figure of the nominal run."""
    _need_matplotlib()
    import powergraph as pg
    from powergraph.analysis import plots

    arch = pg.load(file)
    result = pg.solve(arch)
    spans = _phase_option(phases) if phases else arch.phases()
    if kind == "node":
        fig = plots.node_power(result, node or result.sources[0], window_s, phases=spans)
    elif kind == "domain":
        fig = plots.power_by_domain(result, groups="domain", phases=spans)
    elif kind == "graph":
        fig = plots.architecture_graph(result, window_s=window_s)
    else:
        fig = plots.sankey(result)
    click.echo(str(plots.save(fig, out)))


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--out", "-o", required=True, type=click.Path(dir_okay=False),
              help="the HTML page to write")
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--node", "nodes", multiple=True,
              help="nodes with a power figure (default: sources and consumers)")
@click.option("--samples", type=click.IntRange(min=1),
              help="add a Monte Carlo run of each file with this many samples")
@click.option("--seed", type=int, default=1, show_default=True, help="seed of the Monte Carlo runs")
@click.option("--uncertain/--nominal", "uncertain", default=None,
              help="override the files' uncertain: switch for the Monte Carlo runs")
@guarded
def report(files: tuple[str, ...], out: str, window_s: float, nodes: tuple[str, ...],
           samples: int | None, seed: int, uncertain: bool | None) -> None:
    """One self-contained HTML page: tables, comparison, figures (and Monte Carlo)."""
    _need_matplotlib()
    import powergraph as pg
    from powergraph.analysis.html_report import write_report

    archs = [pg.load(f) for f in files]
    runs = [(a, pg.solve(a)) for a in archs]
    mcs = ([pg.monte_carlo(a, samples=samples, seed=seed, window_s=window_s, uncertain=uncertain)
            for a in archs] if samples else None)
    path = write_report(Path(out), runs, window_s, mcs, node_plots=list(nodes) or "auto")
    click.echo(str(path))


def _parse_set(values: tuple[str, ...]) -> dict[str, list[Any]]:
    import yaml

    parameters: dict[str, list[Any]] = {}
    for item in values:
        path, sep, listed = item.partition("=")
        if not sep or not path or not listed:
            raise click.BadParameter(f"'{item}': write PATH=V1,V2,... e.g. nodes.gen.efficiency=0.9,0.95",
                                     param_hint="--set")
        parameters[path.strip()] = [yaml.safe_load(v) for v in listed.split(",")]
    return parameters


@main.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--set", "settings", multiple=True, required=True,
              help="PATH=V1,V2,...: a parameter and its values (repeatable)")
@click.option("--listed", is_flag=True,
              help="take the i-th value of every --set together (default: every combination)")
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--json", "as_json", is_flag=True, help="print the cases as JSON records")
@click.option("--out", type=click.Path(dir_okay=False), help="write the table: .csv or .parquet")
@guarded
def sweep(file: str, settings: tuple[str, ...], listed: bool, window_s: float, as_json: bool,
          out: str | None) -> None:
    """Parameter sweep: one solve per case, one row per case."""
    import powergraph as pg
    from powergraph.analysis.report import sweep_table
    from powergraph.analysis.study import sweep_records

    arch = pg.load(file)
    records = sweep_records(arch, _parse_set(settings), mode="listed" if listed else "factorial",
                            window_s=window_s)
    if out:
        import pandas as pd

        frame = pd.DataFrame.from_records(records)
        if out.endswith(".parquet"):
            frame.to_parquet(out, index=False)
        else:
            frame.to_csv(out, index=False)
    if as_json:
        click.echo(json.dumps({"cases": records}, indent=2))
    else:
        click.echo(sweep_table(records, list(_parse_set(settings))))


def _source_names(arch: Any) -> list[str]:
    from powergraph.nodes.base import NODE_TYPES

    return [n for n, p in arch.nodes.items() if NODE_TYPES[p.type].role == "source"]


def _montecarlo_table(summary: dict[str, Any], level: float) -> str:
    from powergraph.analysis.report import _table

    lines = [f"{summary['samples']} samples, seed {summary['seed']}, sampler {summary['sampler']}, "
             f"uncertain parameters: {len(summary['parameters'])}", ""]
    header = ["node", "criterion", "mean", "std", "p2.5", "p50", "p97.5"]
    rows = []
    for node, table in summary["nodes"].items():
        for key, label, scale in (("average_W", "average W", 1.0), ("peak_W", "peak W", 1.0),
                                  ("energy_J", "energy kJ", 1e3)):
            s = table[key]
            rows.append([node, label, *(f"{s[k] / scale:,.2f}" for k in
                                        ("mean", "std", "p2_5", "p50", "p97_5"))])
    for engine, s in summary["fuel_kg"].items():
        rows.append([f"fuel {engine}", "kg", *(f"{s[k]:.5g}" for k in
                                               ("mean", "std", "p2_5", "p50", "p97_5"))])
    lines.append(_table(header, rows, "<<>>>>>"))
    sensitivity = summary.get("sensitivity")
    if sensitivity:
        lines += ["", "Sobol indices of the peak power (S1 first order, ST total):"]
        sens_rows = []
        for node, table in sensitivity.items():
            for parameter, idx in table["peak_W"].items():
                sens_rows.append([node, parameter, f"{idx['S1']:.3f}", f"{idx['ST']:.3f}"])
        lines.append(_table(["node", "parameter", "S1", "ST"], sens_rows, "<<>>"))
    exceed = {k: v for k, v in summary["rating_exceedance_probability"].items() if v > 0}
    if exceed:
        lines += ["", "probability that a rating is exceeded: " + ", ".join(
            f"{k} {100 * v:.1f} %" for k, v in exceed.items())]
    return "\n".join(lines)


@main.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--samples", type=click.IntRange(min=1), required=True, help="number of samples")
@click.option("--seed", type=int, required=True, help="seed: same seed, same numbers")
@click.option("--workers", type=click.IntRange(min=1), default=1, show_default=True,
              help="worker processes on this machine (Dask workers with --scheduler local)")
@click.option("--scheduler", help="Dask scheduler address tcp://HOST:PORT, or 'local' for a LocalCluster")
@click.option("--sampler", type=click.Choice(["random", "lhs", "sobol", "saltelli"]),
              default="random", show_default=True,
              help="saltelli: SALib's design, adds Sobol sensitivity indices to the output")
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--level", type=click.FloatRange(0, 1, min_open=True, max_open=True), default=0.95,
              show_default=True, help="probability covered by the bands")
@click.option("--json", "as_json", is_flag=True, help="print the statistics as JSON")
@click.option("--band", "band_file", type=click.Path(dir_okay=False),
              help="write the bands over time (CSV: time_s,node,nominal_W,lower_W,median_W,upper_W)")
@click.option("--band-node", "band_nodes", multiple=True,
              help="node to write bands for (repeatable; default: every node but the consumers)")
@click.option("--out", type=click.Path(dir_okay=False),
              help="write every sample's parameters and criteria (CSV); chunks stream to OUT.parts/")
@click.option("--resume", is_flag=True, help="continue a killed run from OUT.parts/")
@click.option("--chunk-size", type=click.IntRange(min=1), help="samples solved at once")
@click.option("--uncertain/--nominal", "uncertain", default=None,
              help="override the architecture's 'uncertain:' switch")
@click.option("--plot", "plot_dir", type=click.Path(file_okay=False),
              help="write histogram, band and convergence figures (PNG) of the --band-node nodes "
                   "(default: the sources) into this folder")
@guarded
def montecarlo(file: str, samples: int, seed: int, workers: int, scheduler: str | None,
               sampler: str, window_s: float, level: float, as_json: bool, band_file: str | None,
               band_nodes: tuple[str, ...], out: str | None, resume: bool, chunk_size: int | None,
               uncertain: bool | None, plot_dir: str | None) -> None:
    """Monte Carlo of the uncertain consumers: criteria distributions and bands."""
    import powergraph as pg

    if resume and not out:
        raise click.UsageError("--resume continues the run streamed to --out FILE: give --out")
    arch = pg.load(file)
    if not (arch.uncertain if uncertain is None else uncertain):
        click.echo("note: the architecture is not uncertain (uncertain: false): every sample is "
                   "the nominal run; add --uncertain to turn the uncertainty blocks on", err=True)
    else:
        from powergraph.solver.sampling import uncertain_parameters

        if not uncertain_parameters(arch):
            click.echo("note: no node carries an uncertainty model (all switched off with "
                       "'enabled: false'): every sample is the nominal run", err=True)
    bands: Any = None
    if band_file:
        bands = list(band_nodes) if band_nodes else "auto"
    if plot_dir:
        _need_matplotlib()
        if bands is None:
            bands = list(band_nodes) if band_nodes else [
                n for n, p in arch.nodes.items() if n in _source_names(arch)]
    mc = pg.monte_carlo(arch, samples=samples, seed=seed, workers=workers, scheduler=scheduler,
                        sampler=sampler, window_s=window_s, level=level, bands=bands,
                        chunk_size=chunk_size, checkpoint=f"{out}.parts" if out else None,
                        resume=resume, uncertain=uncertain, progress=None)
    if out:
        mc.write_samples_csv(Path(out))
        shutil.rmtree(f"{out}.parts", ignore_errors=True)  # complete: the checkpoint is spent
    if band_file:
        mc.write_band_csv(Path(band_file))
    if plot_dir:
        from powergraph.analysis import plots

        for node in (list(band_nodes) or _source_names(arch)):
            for kind, fig in (("histogram", plots.montecarlo_histogram(mc, node, "peak_W")),
                              ("band", plots.montecarlo_band(mc, node)),
                              ("convergence", plots.montecarlo_convergence(mc, node, "peak_W"))):
                click.echo(str(plots.save(fig, Path(plot_dir) / f"{node}_{kind}.png")), err=True)
    summary = mc.summary()
    if as_json:
        click.echo(json.dumps(summary, indent=2))
    else:
        click.echo(_montecarlo_table(summary, level))


if __name__ == "__main__":  # pragma: no cover
    main()
