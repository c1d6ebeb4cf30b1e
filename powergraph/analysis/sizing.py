"""Sizing: each component's rating from the architecture's own demand, and its mass from the rating.

The mass models (``library/mass_models.yaml``, format ``powergraph-mass-models/1``) give, per
component class, the node types it covers, what its rating is and the sizing rules. A rule
``{window_s: T, overload: k}`` says the rating must cover the largest moving average of the
demand over T seconds divided by k (a generator: 100 % over 30 min, 150 % over 5 min, 200 % over
5 s); the rating is the largest over the rules times ``1 + margin``:

    rating = (1 + margin) · max_rules peak_T(P) / k

and the mass m = fixed_kg + kg_per_kW·rating (batteries per Wh; cables from their copper
cross-section A = ρ_e/R' and length: m = ρ_Cu·A·L·phases·insulation). A sized component's
mass follows its size: the model replaces the node's ``mass_kg`` (the shipped presets carry the
model's mass at their installed rating), unless ``keep_mass`` keeps the given figures.

The demand is that of the nominal run of the architecture, and of each sizing case given
(``cases``: variants of it, e.g. one generator out and the other carrying its bus): each rule
takes the largest peak over the runs, so that a rating covers the redundancy cases too. A node
without demand in any run (standby) keeps its rating. The sized architecture, with
``rating_W`` and ``mass_kg`` set, feeds the mass penalty (:mod:`powergraph.solver.penalties`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, ValidationError

from powergraph.analysis.criteria import peak
from powergraph.errors import InputError, Problem
from powergraph.schema.architecture import ArchitectureBase
from powergraph.schema.base import Strict
from powergraph.schema.library import builtin_library_dir
from powergraph.schema.yamlload import read_yaml

MASS_MODELS_FORMAT = "powergraph-mass-models/1"
DEFAULT_MARGIN = 0.25


class Rule(Strict):
    """The rating covers peak_T(P)/overload: the largest moving average over window_s."""

    window_s: PositiveFloat
    overload: float = Field(1.0, ge=1.0, description="allowed multiple of the rating over window_s")


class MassModel(Strict):
    """Mass of one component class from its rating."""

    description: str = ""
    types: list[str] = Field(min_length=1, description="node types of the class")
    rating: Literal["rating_W", "shaft_power_W", "input_W", "energy_Wh", "conductor"]
    rules: list[Rule] = Field(default_factory=list)
    fixed_kg: NonNegativeFloat = 0.0
    kg_per_kW: NonNegativeFloat = 0.0
    kg_per_Wh: NonNegativeFloat = 0.0
    copper_density_kg_per_m3: PositiveFloat = 8960.0
    copper_resistivity_ohm_m: PositiveFloat = 1.72e-8
    insulation_factor: float = Field(1.3, ge=1.0)
    uncertainty: NonNegativeFloat = Field(0.3, description="relative 1-sigma spread of the class")
    references: dict[str, str] = Field(default_factory=dict)

    def mass_kg(self, rating: float) -> float:
        """m = fixed + kg_per_kW·P/1000 (power ratings) or kg_per_Wh·E (energy)."""
        if self.rating == "energy_Wh":
            return self.fixed_kg + self.kg_per_Wh * rating
        return self.fixed_kg + self.kg_per_kW * rating / 1e3


class MassModels(Strict):
    format: Literal["powergraph-mass-models/1"]
    description: str = ""
    classes: dict[str, MassModel]

    def for_type(self, node_type: str) -> tuple[str, MassModel] | None:
        for name, model in self.classes.items():
            if node_type in model.types:
                return name, model
        return None


def load_mass_models(path: str | Path | None = None) -> MassModels:
    """The mass models of ``path`` (default: the shipped ``library/mass_models.yaml``)."""
    path = Path(path) if path is not None else builtin_library_dir() / "mass_models.yaml"
    data, smap = read_yaml(path)
    try:
        return MassModels.model_validate(data)
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            loc = tuple(err["loc"])
            pos = smap.locate(loc) or (str(path), 1, 1)
            problems.append(Problem(err["msg"], loc, *pos))
        raise InputError(problems) from None


@dataclass
class SizedNode:
    """One sized component. ``rating`` is in W (energy_Wh: Wh; conductor: m² of copper)."""

    node: str
    type: str
    klass: str
    basis: str
    installed: float | None  # the rating it had (None: none given)
    demand: float  # the governing peak_T/overload of the run
    rule: str  # which rule governs, e.g. "300 s / 1.5"
    rating: float  # sized: (1 + margin)·demand (or the installed one: standby, energy, cable)
    mass_kg: float  # from the sized rating (or given)
    installed_mass_kg: float  # from the installed rating (or given)
    given_mass: bool  # the node's own mass_kg was kept
    note: str = ""


@dataclass
class Sizing:
    """The sized components, the sized architecture and the system mass."""

    architecture: ArchitectureBase
    sized: ArchitectureBase
    nodes: list[SizedNode]
    margin: dict[str, float]
    unsized: list[str] = field(default_factory=list)  # node types without a mass model

    @property
    def mass_kg(self) -> float:
        """Σ mass of the sized architecture, kg (the nodes with a mass)."""
        return float(sum(getattr(p, "mass_kg", None) or 0.0 for p in self.sized.nodes.values()))

    def mass_by_class(self, installed: bool = False) -> dict[str, float]:
        out: dict[str, float] = {}
        for n in self.nodes:
            out[n.klass] = out.get(n.klass, 0.0) + (n.installed_mass_kg if installed else n.mass_kg)
        return out

    def summary(self) -> dict[str, Any]:
        return {
            "architecture": self.architecture.name,
            "margin": self.margin,
            "mass_kg": self.mass_kg,
            "mass_by_class_kg": self.mass_by_class(),
            "installed_mass_by_class_kg": self.mass_by_class(installed=True),
            "nodes": {n.node: {"type": n.type, "class": n.klass, "basis": n.basis,
                               "installed": n.installed, "demand": n.demand, "rule": n.rule,
                               "rating": n.rating, "mass_kg": n.mass_kg,
                               "installed_mass_kg": n.installed_mass_kg,
                               "given_mass": n.given_mass, "note": n.note}
                      for n in self.nodes},
            "unsized_types": self.unsized,
        }

    def table(self) -> str:
        from powergraph.analysis.report import _table

        rows = []
        for n in self.nodes:
            unit, scale = {"energy_Wh": ("kWh", 1e3), "conductor": ("mm²", 1e-6)}.get(
                n.basis, ("kW", 1e3))
            rows.append([n.node, n.klass,
                         "" if n.installed is None else f"{n.installed / scale:,.1f} {unit}",
                         f"{n.demand / scale:,.1f} {unit}", n.rule,
                         f"{n.rating / scale:,.1f} {unit}", f"{n.mass_kg:,.1f}",
                         f"{n.installed_mass_kg:,.1f}", n.note])
        header = ["node", "class", "installed", "demand", "governing", "sized", "mass kg",
                  "installed mass kg", "note"]
        lines = [f"{self.architecture.name}: sized with margin "
                 + ", ".join(f"{k} {v:g}" for k, v in self.margin.items()), "",
                 _table(header, rows, "<<>>>>>><"), ""]
        lines.append("mass by class, kg (sized / installed): " + ", ".join(
            f"{k} {v:,.0f} / {self.mass_by_class(True)[k]:,.0f}"
            for k, v in self.mass_by_class().items()))
        lines.append(f"system mass of the sized architecture: {self.mass_kg:,.0f} kg")
        if self.unsized:
            lines.append("no mass model (give mass_kg): " + ", ".join(self.unsized))
        return "\n".join(lines)

    def overrides(self) -> dict[str, Any]:
        """The sized ``rating_W`` and ``mass_kg`` as the ``nodes:`` of a file that extends the
        original: plain nodes directly, nodes of system instances through ``set:``."""
        nodes: dict[str, Any] = {}
        for n in self.nodes:
            values: dict[str, Any] = {"mass_kg": round(n.mass_kg, 3)}
            if n.basis == "rating_W" and n.rating > 0:
                values["rating_W"] = round(n.rating, 1)
            *instances, leaf = n.node.split(".")
            entry = nodes
            for instance in instances:
                entry = entry.setdefault(instance, {}).setdefault("set", {})
            entry[leaf] = values
        return nodes

    def write(self, path: str | Path) -> None:
        """Write the sized architecture: a file that ``extends`` the original and sets each
        sized node's ``rating_W`` and ``mass_kg``."""
        import os

        import yaml

        original = self.architecture.path
        if original is None:
            raise InputError([Problem("writing a sized architecture needs one loaded from a "
                                      "file (it extends it)", ())])
        path = Path(path)
        data = {
            "format": "powergraph/1",
            "name": self.sized.name,
            "description": (f"{self.architecture.name} with ratings and masses from "
                            "`powergraph size` (library/mass_models.yaml), margins "
                            + ", ".join(f"{k} {v:g}" for k, v in self.margin.items())),
            "extends": os.path.relpath(Path(original).resolve(), path.resolve().parent),
            "nodes": self.overrides(),
        }
        path.write_text("# written by `powergraph size`\n"
                        + yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100))


def _margins(margin: float | Mapping[str, float], models: MassModels) -> dict[str, float]:
    given = {"default": margin} if isinstance(margin, (int, float)) else dict(margin)
    out = {name: float(given.get("default", DEFAULT_MARGIN)) for name in models.classes}
    for key, value in given.items():
        if key != "default" and key not in models.classes:
            raise InputError([Problem(f"no component class '{key}' (classes: "
                                      f"{', '.join(models.classes)})", ("margin", key))])
        if key != "default":
            out[key] = float(value)
    if any(v < 0 for v in out.values()):
        raise InputError([Problem("a margin is >= 0 (0.25: 25 % above the peak)", ("margin",))])
    return out


def size(arch: ArchitectureBase, *, margin: float | Mapping[str, float] = DEFAULT_MARGIN,
         models: MassModels | str | Path | None = None, keep_mass: bool = False,
         cases: Sequence[ArchitectureBase] = ()) -> Sizing:
    """Size every component with a mass model from the nominal run of ``arch``.

    ``margin``: one number for every class, or ``{class: margin, "default": margin}``;
    ``keep_mass``: keep the nodes' own ``mass_kg`` instead of the model's mass at the new size;
    ``cases``: further runs whose peaks the ratings must cover (variants of ``arch``: its nodes
    are matched by name).
    Returns the :class:`Sizing` (its ``sized`` architecture has ``rating_W`` and ``mass_kg`` set).
    """
    from powergraph.analysis.study import variant
    from powergraph.solver.solve import solve

    if not isinstance(models, MassModels):
        models = load_mass_models(models)
    margins = _margins(margin, models)
    results = [solve(arch), *(solve(case) for case in cases)]
    out: list[SizedNode] = []
    unsized: set[str] = set()
    settings: dict[str, Any] = {}
    for name, params in arch.nodes.items():
        found = models.for_type(params.type)
        if found is None:
            if params.type not in ("bus", "engine", "apu", "load", "contactor") and \
                    getattr(params, "mass_kg", None) is None:
                unsized.add(params.type)
            continue
        klass, model = found
        given = getattr(params, "mass_kg", None)
        node = _size_node(name, params, klass, model, margins[klass], results)
        if given is not None:
            node.installed_mass_kg = float(given)
        if given is not None and keep_mass:
            node.mass_kg = float(given)
            node.given_mass = True
        out.append(node)
        if model.rating == "rating_W" and node.rating > 0:
            settings[f"nodes.{name}.rating_W"] = node.rating
        settings[f"nodes.{name}.mass_kg"] = node.mass_kg
    sized = variant(arch, set=settings, name=f"{arch.name} (sized)")
    return Sizing(arch, sized, out, margins, sorted(unsized))


def _size_node(name: str, params: Any, klass: str, model: MassModel, margin: float,
               results: list[Any]) -> SizedNode:
    if model.rating == "conductor":
        resistance = params.resistance_ohm_per_m
        length = params.length_m
        if resistance is None or length is None or resistance <= 0:
            return SizedNode(name, params.type, klass, "conductor", None, 0.0, "", 0.0,
                             0.0, 0.0, False, "no length_m and resistance_ohm_per_m: no mass")
        area = model.copper_resistivity_ohm_m / resistance  # m²
        mass = (model.copper_density_kg_per_m3 * area * length * params.phases
                * model.insulation_factor)
        return SizedNode(name, params.type, klass, "conductor", area, area, "cross-section",
                         area, mass, mass, False, f"{length:g} m × {params.phases}")
    if model.rating == "energy_Wh":
        energy = params.voltage_V * params.capacity_Ah
        mass = model.mass_kg(energy)
        return SizedNode(name, params.type, klass, "energy_Wh", energy, energy, "capacity",
                         energy, mass, mass, False, "not resized (its capacity as given)")
    demand, rule = 0.0, ""
    for index, result in enumerate(results):
        r = result.nodes.get(name)
        if r is None:  # a case without this node
            continue
        t = result.time
        power = {"rating_W": r.output_W, "input_W": r.input_W}.get(model.rating)
        if power is None:
            power = r.variables[model.rating]
        power = np.asarray(power, dtype=float)
        span = float(t[-1] - t[0])
        for each in model.rules or [Rule(window_s=float(t[1] - t[0]))]:
            value = float(peak(t, power, min(each.window_s, span))) / each.overload
            if value > demand:
                demand, rule = value, (f"{each.window_s:g} s / {each.overload:g}"
                                       + (f" (case {index})" if index else ""))
    installed = getattr(params, "rating_W", None) if model.rating == "rating_W" else None
    rating = (1.0 + margin) * demand
    note = ""
    if demand <= 0:
        rating = installed or 0.0
        note = "no demand in this run (standby): rating kept"
    mass = model.mass_kg(rating)
    installed_mass = model.mass_kg(installed) if installed is not None else mass
    return SizedNode(name, params.type, klass, model.rating, installed, demand, rule, rating,
                     mass, installed_mass, False, note)
