"""The ``powergraph`` command line.

Bad input ends with exit status 1 and one ``FILE:LINE:COL: error: dotted.path: message`` line per
problem on standard error, never a traceback (set ``POWERGRAPH_DEBUG=1`` to see one for a bug).
"""

from __future__ import annotations

import functools
import json
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import click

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
    from powergraph.analysis.report import solve_summary

    return solve_summary(arch, result, window_s)


@main.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--json", "as_json", is_flag=True, help="print the criteria as JSON")
@click.option("--out", type=click.Path(dir_okay=False), help="write every node's power over time (CSV)")
@guarded
def solve(file: str, window_s: float, as_json: bool, out: str | None) -> None:
    """Nominal inverse run: per-node criteria and fuel."""
    import powergraph as pg
    from powergraph.analysis.report import criteria_table, write_timeseries

    arch = pg.load(file)
    result = pg.solve(arch)
    summary = _solve_json(arch, result, window_s)
    if out:
        write_timeseries(result, Path(out))
    if as_json:
        click.echo(json.dumps(summary, indent=2))
    else:
        click.echo(criteria_table(summary, result))


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--window", "window_s", default=1.0, show_default=True, callback=_check_window,
              help="window T of the moving-average peak power, s")
@click.option("--json", "as_json", is_flag=True, help="print {\"runs\": [solve JSON, ...]}")
@guarded
def compare(files: tuple[str, ...], window_s: float, as_json: bool) -> None:
    """Solve several architectures and show them side by side."""
    import powergraph as pg
    from powergraph.analysis.report import comparison_table

    archs = [pg.load(f) for f in files]
    runs = [_solve_json(a, pg.solve(a), window_s) for a in archs]
    if as_json:
        click.echo(json.dumps({"runs": runs}, indent=2))
    else:
        click.echo(comparison_table(runs))


if __name__ == "__main__":  # pragma: no cover
    main()
