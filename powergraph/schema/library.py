"""Component presets: named, sourced parameter sets that an architecture uses as a node ``type``.

A library file looks like::

    format: powergraph-library/1
    presets:
      cfm56_engine:
        type: engine
        description: CFM56-class turbofan, linear offtake sensitivities in cruise
        shaft_sfc_kg_per_kWh: 0.14
        references:
          shaft_sfc_kg_per_kWh: Scholz et al. 2013, ...

A node ``type: cfm56_engine`` starts from the preset and deep-merges its own fields over it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from powergraph.errors import Problem, SchemaError
from powergraph.schema.yamlload import SourceMap, read_yaml

LIBRARY_FORMAT = "powergraph-library/1"


@dataclass(frozen=True)
class Preset:
    name: str
    body: dict[str, Any]
    source: SourceMap  # positions rooted at the preset body
    file: str


def builtin_library_dir() -> Path:
    """The shipped ``library/`` folder (inside the wheel, or at the repository root)."""
    here = Path(__file__).resolve().parent.parent
    packaged = here / "library"
    return packaged if packaged.is_dir() else here.parent / "library"


def library_files(entries: list[Path]) -> list[Path]:
    """YAML files of the given folders (recursively) and files, in a stable order."""
    files: list[Path] = []
    for entry in entries:
        if entry.is_dir():
            files.extend(sorted(p for p in entry.rglob("*.yaml") if p.is_file()))
        elif entry.is_file():
            files.append(entry)
    return files


@cache
def _read_library_file(path: str, mtime: float) -> tuple[tuple[str, Preset], ...]:
    data, smap = read_yaml(path)
    problems: list[Problem] = []

    def bad(message: str, loc: tuple[Any, ...]) -> None:
        pos = smap.locate(loc) or (path, 1, 1)
        problems.append(Problem(message, loc, *pos))

    if not isinstance(data, dict) or data.get("format") != LIBRARY_FORMAT:
        bad(f"a library file starts with 'format: {LIBRARY_FORMAT}'", ("format",))
        raise SchemaError(problems)
    unknown = set(data) - {"format", "description", "presets", "systems"}
    for key in sorted(unknown, key=str):
        bad(f"unknown top-level key '{key}' (expected format, description, presets)", (key,))
    presets = data.get("presets", {})
    out: list[tuple[str, Preset]] = []
    if not isinstance(presets, dict):
        bad("'presets' must be a mapping of name → node parameters", ("presets",))
    else:
        for name, body in presets.items():
            if not isinstance(body, dict) or "type" not in body:
                bad(f"preset '{name}' must be a mapping with a 'type'", ("presets", name))
                continue
            out.append((str(name), Preset(str(name), body, smap.moved(("presets", name), ()), path)))
    if problems:
        raise SchemaError(problems)
    return tuple(out)


def load_presets(entries: list[Path]) -> dict[str, Preset]:
    """Every preset in the given library folders/files, by name; a name defined twice is an error."""
    presets: dict[str, Preset] = {}
    problems: list[Problem] = []
    for file in library_files(entries):
        for name, preset in _read_library_file(str(file), file.stat().st_mtime):
            if name in presets:
                pos = preset.source.locate(()) or (preset.file, 1, 1)
                problems.append(Problem(
                    f"preset '{name}' is already defined in {presets[name].file}", ("presets", name),
                    *pos))
                continue
            presets[name] = preset
    if problems:
        raise SchemaError(problems)
    return presets
