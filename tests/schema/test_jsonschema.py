"""The editor schema (``powergraph schema``): valid files pass (override files and system
instances included), misspelt fields and out-of-range values fail at the field; checked with the
jsonschema library, with ``check-jsonschema`` and with yaml-language-server's completions."""

from __future__ import annotations

import json
import os
import queue
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from powergraph.nodes import NODE_TYPES
from powergraph.schema.jsonschema import architecture_json_schema
from powergraph.schema.library import builtin_library_dir, load_library
from powergraph.schema.yamlload import parse_yaml

jsonschema = pytest.importorskip("jsonschema")

ROOT = Path(__file__).resolve().parents[2]
ARCHITECTURES = sorted(ROOT.glob("architectures/**/*.yaml"))
SHIPPED = [p for p in ARCHITECTURES if "missions" not in p.parts
           and yaml.safe_load(p.read_text()).get("format") == "powergraph/1"]
assert len(SHIPPED) >= 5

BASE = """\
format: powergraph/1
name: small
time: {start_s: 0, stop_s: 10, step_s: 1}
nodes:
  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}
  gen: {type: generator, from: eng, kind: ac, voltage_V: 115, frequency_Hz: 400, efficiency: 0.9}
  atru: {type: atru_787, from: gen}
  hvdc: {type: bus, from: atru}
  ail: {type: aileron_ema, from: hvdc, profile: {position_rad: 0.1, hinge_moment_Nm: 100}}
"""
OVERRIDE = """\
format: powergraph/1
name: better ATRU
extends: base.yaml
nodes:
  atru: {efficiency: 0.95}
"""


@pytest.fixture(scope="module")
def schema() -> dict[str, Any]:
    return architecture_json_schema()


@pytest.fixture(scope="module")
def validator(schema: dict[str, Any]) -> Any:
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def load(text: str) -> Any:
    """YAML as powergraph (and editors, YAML 1.2) read it: 3.2e5 is a number."""
    return parse_yaml(text, "<test>")[0]


def errors(validator: Any, text: str) -> list[tuple[str, str]]:
    """(JSON path, message) of every error, deepest first."""
    found = sorted(validator.iter_errors(load(text)),
                   key=lambda e: -len(list(e.absolute_path)))
    return [(".".join(str(p) for p in e.absolute_path), e.message) for e in found]


def test_no_openapi_keywords(schema: dict[str, Any]) -> None:
    text = json.dumps(schema)
    assert '"discriminator"' not in text and '"mapping"' not in text
    assert '"oneOf"' not in text  # unions as anyOf: a value fitting two branches is fine
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_every_type_and_preset_is_offered(schema: dict[str, Any]) -> None:
    offered = set(schema["$defs"]["node"]["properties"]["type"]["enum"])
    library = load_library([builtin_library_dir()])
    assert offered == set(NODE_TYPES) | set(library.presets)
    assert set(schema["$defs"]["system_instance"]["properties"]["system"]["enum"]) == set(
        library.systems)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_files_pass(validator: Any, path: Path) -> None:
    assert errors(validator, path.read_text()) == []


@pytest.mark.parametrize("text", [
    BASE,
    OVERRIDE,
    OVERRIDE.replace("atru: {efficiency: 0.95}", "atru: {type: atru_787, efficiency: 0.96}"),
    OVERRIDE + "  ail: {gear: {efficiency: 0.85}, profile: {position_rad: {sine: {amplitude: 0.2}}}}\n",
    OVERRIDE + "  ail: null\n  new: {type: load, from: hvdc, profile: {power_W: 10}}\n",
    OVERRIDE.replace("nodes:", "time: {step_s: 0.5}\nnodes:"),
    OVERRIDE.replace("extends: base.yaml\n", "extends: base.yaml\nuncertain: true\n"),
    BASE + "  fcs:\n    system: primary_flight_controls_electric\n"
           "    inputs: {supply_a: hvdc, supply_b: hvdc, supply_c: hvdc}\n"
           "    set: {aileron_left: {surface_inertia_kgm2: 1.5}}\n",
    BASE.replace("efficiency: 0.9}", "efficiency: {map: {load_fraction: [0, 1], efficiency: [0.8, 0.9]}}, "
                 "rating_W: 1000}"),
], ids=["base", "override", "override-same-type", "override-nested", "override-delete-add",
        "override-time", "override-switch", "system-instance", "efficiency-map"])
def test_valid_files_pass(validator: Any, text: str) -> None:
    assert errors(validator, text) == []


@pytest.mark.parametrize(("text", "path", "message"), [
    (BASE.replace("from: hvdc, profile", "from: hvdc, bogus_field: 1, profile"), "nodes.ail",
     "'bogus_field' was unexpected"),
    (BASE.replace("from: hvdc, profile", "from: hvdc, gear: {efficency: 0.9}, profile"),
     "nodes.ail.gear", "'efficency' was unexpected"),
    (BASE.replace("efficiency: 0.9}", "efficiency: 1.2}"), "nodes.gen.efficiency",
     "1.2 is greater than the maximum of 1"),
    (BASE.replace("atru: {type: atru_787, from: gen}", "atru: {type: atru_787, from: gen, efficiency: 0}"),
     "nodes.atru.efficiency", "less than or equal to the minimum of 0"),
    (BASE.replace("from: hvdc, profile", "from: hvdc, gear: {efficiency: 1.5}, profile"),
     "nodes.ail.gear.efficiency", "1.5 is greater than the maximum of 1"),
    (BASE.replace(", profile: {position_rad: 0.1, hinge_moment_Nm: 100}", ""), "nodes.ail",
     "'profile' is a required property"),
    (BASE.replace("type: engine,", "type: engin,"), "nodes.eng.type", "'engin' is not one of"),
    (BASE.replace("  eng: {type: engine,", "  eng: {"), "nodes.eng", "'type' is a required property"),
    (BASE.replace("  eng:", "  eng-1:"), "nodes", "does not match"),
    (OVERRIDE.replace("efficiency: 0.95", "efficency: 0.95"), "nodes.atru",
     "'efficency' was unexpected"),
    (OVERRIDE.replace("efficiency: 0.95", "efficiency: 1.2"), "nodes.atru.efficiency",
     "greater than the maximum of 1"),
    (OVERRIDE + "  ail: {gear: {efficency: 0.9}}\n", "nodes.ail.gear", "'efficency' was unexpected"),
    (BASE + "  fcs: {system: primary_flight_controls_electric, input: {}}\n", "nodes.fcs",
     "'input' was unexpected"),
    (BASE.replace("  eng: {type: engine, shaft_sfc_kg_per_kWh: 0.14}",
                  "  eng: {type: engine, from: gen, shaft_sfc_kg_per_kWh: 0.14}"),
     "nodes.eng", "'from' was unexpected"),
], ids=["bogus-field", "misspelt-nested", "efficiency-range", "preset-range", "nested-range",
        "missing-profile", "unknown-type", "missing-type", "bad-name", "override-typo",
        "override-range", "override-nested-typo", "instance-typo", "source-from"])
def test_broken_files_fail_at_the_field(validator: Any, text: str, path: str, message: str) -> None:
    found = errors(validator, text)
    assert found, "accepted"
    assert any(p == path and message in m for p, m in found), found


# ----------------------------------------------------------------------------- check-jsonschema
def _check_jsonschema() -> str:
    exe = Path(sys.executable).with_name("check-jsonschema")
    found = str(exe) if exe.exists() else shutil.which("check-jsonschema")
    if not found:
        pytest.skip("check-jsonschema is not installed (pip install check-jsonschema)")
    return found


def test_check_jsonschema_accepts_shipped_and_override_files(tmp_path: Path,
                                                             schema: dict[str, Any]) -> None:
    exe = _check_jsonschema()
    (tmp_path / "schema.json").write_text(json.dumps(schema))
    (tmp_path / "base.yaml").write_text(BASE)
    (tmp_path / "override.yaml").write_text(OVERRIDE)
    files = [str(p) for p in SHIPPED] + [str(tmp_path / "base.yaml"), str(tmp_path / "override.yaml")]
    run = subprocess.run([exe, "--schemafile", str(tmp_path / "schema.json"), *files],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr


def test_check_jsonschema_rejects_broken_files(tmp_path: Path, schema: dict[str, Any]) -> None:
    exe = _check_jsonschema()
    (tmp_path / "schema.json").write_text(json.dumps(schema))
    broken = {
        "bogus.yaml": (BASE.replace("from: hvdc, profile", "from: hvdc, bogus_field: 1, profile"),
                       "$.nodes.ail: Additional properties are not allowed ('bogus_field' was unexpected)"),
        "gear.yaml": (BASE.replace("from: hvdc, profile", "from: hvdc, gear: {efficency: 0.9}, profile"),
                      "$.nodes.ail.gear: Additional properties are not allowed ('efficency' was unexpected)"),
        "range.yaml": (BASE.replace("efficiency: 0.9}", "efficiency: 1.2}"),
                       "$.nodes.gen.efficiency: 1.2 is greater than the maximum of 1"),
        "override.yaml": (OVERRIDE.replace("efficiency: 0.95", "efficency: 0.95"),
                          "$.nodes.atru: Additional properties are not allowed ('efficency' was unexpected)"),
    }
    for name, (text, _) in broken.items():
        (tmp_path / name).write_text(text)
    run = subprocess.run([exe, "--schemafile", str(tmp_path / "schema.json"),
                          *(str(tmp_path / name) for name in broken)],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 1
    for name, (_, expected) in broken.items():  # one line per file and error
        assert f"{tmp_path / name}::{expected}" in run.stdout, run.stdout


# ----------------------------------------------------------------------------- language server
class LanguageServer:
    """A minimal LSP client over stdio (JSON-RPC with Content-Length framing)."""

    def __init__(self, command: list[str], settings: dict[str, Any]):
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.DEVNULL)
        self.settings = settings
        self.messages: queue.Queue[dict[str, Any]] = queue.Queue()
        self.next_id = 0
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        stream = self.process.stdout
        assert stream is not None
        while True:
            headers = {}
            while True:
                line = stream.readline()
                if not line:
                    return
                text = line.decode().strip()
                if not text:
                    break
                key, value = text.split(":", 1)
                headers[key.lower()] = value.strip()
            body = json.loads(stream.read(int(headers["content-length"])))
            if "method" in body and "id" in body:  # a request from the server
                result = None
                if body["method"] == "workspace/configuration":
                    result = [self.settings.get(item.get("section", "")) for item in
                              body["params"]["items"]]
                self._send({"jsonrpc": "2.0", "id": body["id"], "result": result})
            else:
                self.messages.put(body)

    def _send(self, message: dict[str, Any]) -> None:
        data = json.dumps(message).encode()
        assert self.process.stdin is not None
        self.process.stdin.write(b"Content-Length: %d\r\n\r\n" % len(data) + data)
        self.process.stdin.flush()

    def notify(self, method: str, params: dict[str, Any]) -> None:
        self._send({"jsonrpc": "2.0", "method": method, "params": params})

    def request(self, method: str, params: dict[str, Any], timeout_s: float = 60) -> Any:
        self.next_id += 1
        self._send({"jsonrpc": "2.0", "id": self.next_id, "method": method, "params": params})
        end = time.monotonic() + timeout_s
        while time.monotonic() < end:
            try:
                message = self.messages.get(timeout=0.5)
            except queue.Empty:
                continue
            if message.get("id") == self.next_id:
                return message.get("result")
        raise TimeoutError(method)

    def close(self) -> None:
        try:
            self.request("shutdown", {}, timeout_s=10)
            self.notify("exit", {})
            self.process.wait(timeout=10)
        except Exception:
            self.process.kill()
            self.process.wait()


def _labels(result: Any) -> list[str]:
    items = result.get("items", []) if isinstance(result, dict) else (result or [])
    return [item["label"] for item in items]


def test_yaml_language_server_completes_types_and_fields(tmp_path: Path,
                                                         schema: dict[str, Any]) -> None:
    server = shutil.which("yaml-language-server")
    if not server:
        pytest.skip("yaml-language-server is not installed (npm install -g yaml-language-server)")
    schema_path = tmp_path / "powergraph.schema.json"
    schema_path.write_text(json.dumps(schema))
    settings = {"yaml": {"schemas": {schema_path.as_uri(): "*.yaml"}, "validate": True,
                         "completion": True, "hover": True}}
    lsp = LanguageServer([server, "--stdio"], settings)
    try:
        lsp.request("initialize", {"processId": os.getpid(), "rootUri": tmp_path.as_uri(),
                                   "capabilities": {"workspace": {"configuration": True}}})
        lsp.notify("initialized", {})
        lsp.notify("workspace/didChangeConfiguration", {"settings": settings})
        text = ("format: powergraph/1\nname: x\ntime: {start_s: 0, stop_s: 10, step_s: 1}\n"
                "nodes:\n  eng:\n    type: \n  ail:\n    type: aileron_ema\n    \n")
        uri = (tmp_path / "a.yaml").as_uri()
        lsp.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "yaml",
                                                             "version": 1, "text": text}})
        types: list[str] = []
        end = time.monotonic() + 60
        while not types and time.monotonic() < end:  # the schema loads in the background
            types = _labels(lsp.request("textDocument/completion", {
                "textDocument": {"uri": uri}, "position": {"line": 5, "character": 10}}))
            if not types:
                time.sleep(0.5)
        assert {"engine", "ema", "fmu", "aileron_ema", "cfm56_cruise"} <= set(types)
        assert set(types) >= set(NODE_TYPES)
        fields = _labels(lsp.request("textDocument/completion", {
            "textDocument": {"uri": uri}, "position": {"line": 8, "character": 4}}))
        assert {"motor", "gear", "profile", "from", "electronics_efficiency"} <= set(fields)
        # diagnostics as the editor shows them: none on valid files (an override file too)
        docs = {"base": BASE, "override": OVERRIDE,
                "gear": BASE.replace("from: hvdc, profile", "from: hvdc, gear: {efficency: 0.9}, profile"),
                "range": BASE.replace("efficiency: 0.9}", "efficiency: 1.2}")}
        for name, body in docs.items():
            lsp.notify("textDocument/didOpen", {"textDocument": {
                "uri": (tmp_path / f"{name}.yaml").as_uri(), "languageId": "yaml", "version": 1,
                "text": body}})
        seen: dict[str, list[tuple[int, str]]] = {}
        end = time.monotonic() + 60
        while len(seen) < len(docs) and time.monotonic() < end:
            try:
                message = lsp.messages.get(timeout=0.5)
            except queue.Empty:
                continue
            if message.get("method") == "textDocument/publishDiagnostics":
                name = message["params"]["uri"].rsplit("/", 1)[-1].removesuffix(".yaml")
                seen[name] = [(d["range"]["start"]["line"], d["message"])
                              for d in message["params"]["diagnostics"]]
        assert seen["base"] == [] and seen["override"] == []
        assert seen["gear"] == [(8, "Property efficency is not allowed.")]
        assert seen["range"] == [(5, "Value is above the maximum of 1.")]
    finally:
        lsp.close()
