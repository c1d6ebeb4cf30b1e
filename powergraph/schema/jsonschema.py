"""JSON Schema (draft 2020-12) of architecture files, for editors (YAML language server)."""

from __future__ import annotations

from typing import Any

from powergraph.schema.architecture import architecture_model
from powergraph.schema.library import builtin_library_dir, load_presets

SCHEMA_ID = "https://powergraph.invalid/schema/architecture-1.json"


def architecture_json_schema() -> dict[str, Any]:
    """The schema of an architecture file; node ``type`` also accepts the shipped presets."""
    schema = architecture_model().model_json_schema(by_alias=True, mode="validation")
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "powergraph architecture (format powergraph/1)"
    presets = sorted(load_presets([builtin_library_dir()]))
    if presets:
        # A preset node is "type: <preset>" plus overrides: accept it without the type's schema.
        nodes = schema["properties"]["nodes"]
        nodes["additionalProperties"] = {
            "anyOf": [
                nodes["additionalProperties"],
                {"type": "object", "required": ["type"],
                 "properties": {"type": {"enum": presets,
                                         "description": "a library preset"}}},
            ]
        }
    return schema
