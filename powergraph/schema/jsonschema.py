"""JSON Schema (draft 2020-12) of architecture files, for editors (YAML language server)."""

from __future__ import annotations

from typing import Any

from powergraph.schema.architecture import architecture_model
from powergraph.schema.library import builtin_library_dir, load_library
from powergraph.schema.nodes import NODE_NAME_PATTERN


def architecture_json_schema() -> dict[str, Any]:
    """The schema of an architecture file as written: node types, library presets and systems."""
    schema = architecture_model().model_json_schema(by_alias=True, mode="validation")
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "powergraph architecture (format powergraph/1)"
    nodes = schema["properties"]["nodes"]
    nodes["additionalProperties"] = False  # node names must be identifiers
    (pattern,) = nodes["patternProperties"]
    by_type = nodes["patternProperties"].pop(pattern)
    library = load_library([builtin_library_dir()])
    choices: list[dict[str, Any]] = [by_type]
    if library.presets:
        # A preset node is "type: <preset>" plus overrides: accept it without the type's schema.
        choices.append({"type": "object", "required": ["type"],
                        "properties": {"type": {"enum": sorted(library.presets),
                                                "description": "a library preset"}}})
    choices.append({
        "type": "object", "required": ["system"], "additionalProperties": False,
        "description": "an instance of a library system: its nodes are named <instance>.<node>",
        "properties": {
            "system": {"type": "string", "description": "a library system",
                       **({"enum": sorted(library.systems)} if library.systems else {})},
            "description": {"type": "string"},
            "inputs": {"type": "object", "additionalProperties": {"type": "string"},
                       "description": "input port → feeding node"},
            "set": {"type": "object", "additionalProperties": {"type": "object"},
                    "description": "system node → fields merged over it"},
            "replace": {"type": "object", "additionalProperties": {"type": "string"},
                        "description": "type or preset → the type or preset used instead"},
        },
    })
    nodes["patternProperties"][NODE_NAME_PATTERN] = {"anyOf": choices}
    # As written: a mission may be a file; a file that `extends` another may leave out what the
    # base gives (time, nodes...).
    props = schema["properties"]
    props["mission"] = {"anyOf": [props["mission"], {"type": "string",
                                                     "description": "a mission file"}]}
    schema["required"] = ["format", "name"]
    schema["anyOf"] = [{"required": ["extends"]}, {"required": ["time", "nodes"]}]
    return schema
