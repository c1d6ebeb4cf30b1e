"""JSON Schema (draft 2020-12) of architecture files, for editors (YAML language server)."""

from __future__ import annotations

from typing import Any

from powergraph.schema.architecture import architecture_model
from powergraph.schema.library import builtin_library_dir, load_presets


def architecture_json_schema() -> dict[str, Any]:
    """The schema of an architecture file; node ``type`` also accepts the shipped presets."""
    schema = architecture_model().model_json_schema(by_alias=True, mode="validation")
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "powergraph architecture (format powergraph/1)"
    nodes = schema["properties"]["nodes"]
    nodes["additionalProperties"] = False  # node names must be identifiers
    presets = sorted(load_presets([builtin_library_dir()]))
    if presets:
        # A preset node is "type: <preset>" plus overrides: accept it without the type's schema.
        (pattern,) = nodes["patternProperties"]
        by_type = nodes["patternProperties"][pattern]
        nodes["patternProperties"][pattern] = {
            "anyOf": [
                by_type,
                {"type": "object", "required": ["type"],
                 "properties": {"type": {"enum": presets, "description": "a library preset"}}},
            ]
        }
    return schema
