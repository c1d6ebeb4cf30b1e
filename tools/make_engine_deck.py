#!/usr/bin/env python3
"""Make an engine offtake deck for powergraph with pyCycle (OpenMDAO's cycle-analysis library).

This script is a tool, not part of powergraph: it runs in its own environment, because pyCycle
needs numpy < 2.4 and powergraph must not pin numpy (see tools/README.md)::

    python3 -m venv /work/pycycle-venv
    /work/pycycle-venv/bin/pip install "numpy<2.4" om-pycycle
    /work/pycycle-venv/bin/python tools/make_engine_deck.py \
        --example PATH/TO/pyCycle/example_cycles/high_bypass_turbofan.py \
        --output library/engine_decks/cfm56_pycycle.yaml

The engine is the ``HBTF`` cycle of pyCycle's ``high_bypass_turbofan`` example, imported from
that file (the example is not copied here): designed at 35 000 ft, M 0.8, Fn 5 900 lbf,
T4 2 857 °R with the example's design values, then run off-design at fixed net thrust (the
example's ``percent_thrust`` throttle mode with PC = 1 and Fn_max set to the target thrust) on
a grid of altitude × Mach × net thrust per engine. At each converged point OpenMDAO's analytic
total derivatives (``compute_totals``, through the Newton-converged cycle) give

- d W_fuel / d HPX: extra fuel flow per HP-shaft power offtake, reported in kg/h per kW
  (= kg/kWh, powergraph's ``shaft_sfc_kg_per_kWh``), and
- d W_fuel / d W_cust: extra fuel flow per customer bleed flow, (kg/s)/(kg/s)
  (powergraph's ``bleed_fuel_ratio``), along the customer-bleed fraction ``hpc.cust:frac_W``
  (the bleed flow changes the core flow at fixed thrust: both totals are taken along frac_W
  and divided).

The derivatives are taken about the example's nominal offtakes (HPX 250 hp, customer bleed 4.45 %
of the HPC inflow at its mid-compressor port, frac_P 0.5); a secant check at one point is
written to the provenance. Points that do not converge (or lie outside the engine's envelope:
more thrust than T4 allows) are written as ``null`` and powergraph flags them as outside the
deck. The output is a powergraph engine deck (format ``powergraph-engine-deck/1``, see
docs/engine_decks.md) plus a CSV of every pyCycle point with its raw figures.
"""

from __future__ import annotations

import argparse
import csv
import datetime as _dt
import importlib.util
import json
import math
import platform
import shlex
import subprocess
import sys
import time
from pathlib import Path

LBF_TO_N = 4.4482216152605
FT_TO_M = 0.3048
LBM_TO_KG = 0.45359237
HP_TO_W = 745.69987158227022

# The grid: altitude (ft) × Mach × net thrust per engine (lbf). Mach 0 is run at 0.001 (pyCycle's
# flight conditions need a non-zero Mach; the example does the same) and stored as 0.
GRIDS = {
    "full": ([0.0, 20000.0, 35000.0], [0.0, 0.25, 0.6, 0.8],
             [1500.0, 3000.0, 5500.0, 9000.0, 20000.0]),
    "quick": ([35000.0], [0.8], [5500.0]),
}
# thrust beyond the engine's envelope at altitude (T4 limit): not attempted
MAX_THRUST_LBF = {0.0: 1e9, 20000.0: 12000.0, 35000.0: 6500.0}
MACH_ZERO = 0.001
OD_MAXITER = 20

# the nominal offtakes about which the sensitivities are taken (the example's values)
HPX_HP = 250.0
CUST_FRAC_W = 0.0445


def load_hbtf(example: Path):
    """Import the ``HBTF`` cycle class from pyCycle's high_bypass_turbofan example file."""
    spec = importlib.util.spec_from_file_location("pycycle_hbtf_example", example)
    if spec is None or spec.loader is None:
        raise SystemExit(f"{example}: cannot import")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # the example's __main__ block does not run
    return module.HBTF


def build_problem(hbtf):
    import openmdao.api as om
    import pycycle.api as pyc

    class DeckCycle(pyc.MPCycle):
        """The example's design point and one off-design point at fixed net thrust."""

        def setup(self):
            self.pyc_add_pnt("DESIGN", hbtf(thermo_method="CEA"))
            # the example's design-point inputs (MPhbtf.setup)
            for name, value in [("inlet.MN", 0.751), ("fan.MN", 0.4578), ("splitter.BPR", 5.105),
                                ("splitter.MN1", 0.3104), ("splitter.MN2", 0.4518),
                                ("duct4.MN", 0.3121), ("lpc.MN", 0.3059), ("duct6.MN", 0.3563),
                                ("hpc.MN", 0.2442), ("bld3.MN", 0.3000), ("burner.MN", 0.1025),
                                ("hpt.MN", 0.3650), ("duct11.MN", 0.3063), ("lpt.MN", 0.4127),
                                ("duct13.MN", 0.4463), ("byp_bld.MN", 0.4489),
                                ("duct15.MN", 0.4589)]:
                self.set_input_defaults(f"DESIGN.{name}", value)
            self.set_input_defaults("DESIGN.LP_Nmech", 4666.1, units="rpm")
            self.set_input_defaults("DESIGN.HP_Nmech", 14705.7, units="rpm")
            for name, value in [("inlet.ram_recovery", 0.9990), ("duct4.dPqP", 0.0048),
                                ("duct6.dPqP", 0.0101), ("burner.dPqP", 0.0540),
                                ("duct11.dPqP", 0.0051), ("duct13.dPqP", 0.0107),
                                ("duct15.dPqP", 0.0149), ("core_nozz.Cv", 0.9933),
                                ("byp_bld.bypBld:frac_W", 0.005), ("byp_nozz.Cv", 0.9939),
                                ("hpc.cool1:frac_W", 0.050708), ("hpc.cool1:frac_P", 0.5),
                                ("hpc.cool1:frac_work", 0.5), ("hpc.cool2:frac_W", 0.020274),
                                ("hpc.cool2:frac_P", 0.55), ("hpc.cool2:frac_work", 0.5),
                                ("bld3.cool3:frac_W", 0.067214), ("bld3.cool4:frac_W", 0.101256),
                                ("hpc.cust:frac_P", 0.5), ("hpc.cust:frac_work", 0.5),
                                ("hpt.cool3:frac_P", 1.0), ("hpt.cool4:frac_P", 0.0),
                                ("lpt.cool1:frac_P", 1.0), ("lpt.cool2:frac_P", 0.0)]:
                self.pyc_add_cycle_param(name, value)
            # the offtakes are set per point (not cycle parameters) so that the off-design
            # derivatives do not resize the engine
            self.set_input_defaults("DESIGN.hp_shaft.HPX", HPX_HP, units="hp")
            self.set_input_defaults("DESIGN.hpc.cust:frac_W", CUST_FRAC_W)
            self.pyc_add_pnt("OD", hbtf(design=False, thermo_method="CEA",
                                        throttle_mode="percent_thrust"))
            self.set_input_defaults("OD.fc.MN", 0.8)
            self.set_input_defaults("OD.fc.alt", 35000.0, units="ft")
            self.set_input_defaults("OD.fc.dTs", 0.0, units="degR")
            self.set_input_defaults("OD.hp_shaft.HPX", HPX_HP, units="hp")
            self.set_input_defaults("OD.hpc.cust:frac_W", CUST_FRAC_W)
            self.pyc_use_default_des_od_conns()
            self.pyc_connect_des_od("core_nozz.Throat:stat:area", "balance.rhs:W")
            self.pyc_connect_des_od("byp_nozz.Throat:stat:area", "balance.rhs:BPR")
            super().setup()

    prob = om.Problem(reports=False)
    prob.model = DeckCycle()
    prob.setup()
    # the example's design values
    for name, value in [("fan.PR", 1.685), ("fan.eff", 0.8948), ("lpc.PR", 1.935),
                        ("lpc.eff", 0.9243), ("hpc.PR", 9.369), ("hpc.eff", 0.8707),
                        ("hpt.eff", 0.8888), ("lpt.eff", 0.8996)]:
        prob.set_val(f"DESIGN.{name}", value)
    prob.set_val("DESIGN.fc.alt", 35000.0, units="ft")
    prob.set_val("DESIGN.fc.MN", 0.8)
    prob.set_val("DESIGN.T4_MAX", 2857.0, units="degR")
    prob.set_val("DESIGN.Fn_DES", 5900.0, units="lbf")
    prob.set_val("OD.PC", 1.0)
    prob["DESIGN.balance.FAR"] = 0.025
    prob["DESIGN.balance.W"] = 100.0
    prob["DESIGN.balance.lpt_PR"] = 4.0
    prob["DESIGN.balance.hpt_PR"] = 3.0
    prob["DESIGN.fc.balance.Pt"] = 5.2
    prob["DESIGN.fc.balance.Tt"] = 440.0
    prob["OD.balance.FAR"] = 0.02467
    prob["OD.balance.W"] = 300.0
    prob["OD.balance.BPR"] = 5.105
    prob["OD.balance.lp_Nmech"] = 5000.0
    prob["OD.balance.hp_Nmech"] = 15000.0
    prob["OD.hpt.PR"] = 3.0
    prob["OD.lpt.PR"] = 4.0
    for c in ("fan", "lpc", "hpc"):
        prob[f"OD.{c}.map.RlineMap"] = 2.0
    prob.set_solver_print(level=-1)
    # a warm-started off-design point converges in well under 20 Newton iterations; one that
    # needs more is beyond the engine's envelope or the continuation step: fail it fast
    prob.model.OD.nonlinear_solver.options["maxiter"] = OD_MAXITER
    return prob


def residual_norm(prob) -> float:
    od = prob.model.OD
    od.run_apply_nonlinear()
    return float(od._residuals.get_norm())


def solve_point(prob, alt_ft: float, mach: float, thrust_lbf: float) -> dict | None:
    """Run the off-design point; return its figures or None if it does not converge."""
    prob.set_val("OD.fc.alt", alt_ft, units="ft")
    prob.set_val("OD.fc.MN", mach if mach > 0 else MACH_ZERO)
    prob.set_val("OD.Fn_max", thrust_lbf, units="lbf")
    try:
        prob.run_model()
    except Exception as exc:  # an AnalysisError or a thermo failure: no point
        print(f"  failed: {exc}", flush=True)
        return None
    fn = float(prob.get_val("OD.perf.Fn", units="lbf")[0])
    norm = residual_norm(prob)
    if not (math.isfinite(norm) and abs(fn - thrust_lbf) < 1e-4 * thrust_lbf and norm < 1e-5):
        print(f"  not converged: Fn {fn:.1f} lbf, residual norm {norm:.2e}", flush=True)
        return None
    totals = prob.compute_totals(of=["OD.perf.Wfuel", "OD.hpc.cust:stat:W"],
                                 wrt=["OD.hp_shaft.HPX", "OD.hpc.cust:frac_W"])
    # compute_totals works in the variables' own units: Wfuel lbm/s, HPX hp, W lbm/s
    dwf_dhpx = float(totals["OD.perf.Wfuel", "OD.hp_shaft.HPX"][0, 0])  # lbm/s per hp
    dwf_dfrac = float(totals["OD.perf.Wfuel", "OD.hpc.cust:frac_W"][0, 0])
    dwc_dfrac = float(totals["OD.hpc.cust:stat:W", "OD.hpc.cust:frac_W"][0, 0])
    sfc_kg_per_kWh = dwf_dhpx * LBM_TO_KG / HP_TO_W * 3.6e6
    bleed_ratio = dwf_dfrac / dwc_dfrac
    return {
        "altitude_ft": alt_ft, "mach": mach, "thrust_lbf": thrust_lbf,
        "altitude_m": alt_ft * FT_TO_M, "thrust_N": thrust_lbf * LBF_TO_N,
        "mach_run": mach if mach > 0 else MACH_ZERO,
        "shaft_sfc_kg_per_kWh": sfc_kg_per_kWh,
        "bleed_fuel_ratio": bleed_ratio,
        "fuel_kg_per_s": float(prob.get_val("OD.perf.Wfuel", units="kg/s")[0]),
        "tsfc_kg_per_N_s": float(prob.get_val("OD.perf.Wfuel", units="kg/s")[0])
        / (thrust_lbf * LBF_TO_N),
        "hp_speed_rpm": float(prob.get_val("OD.HP_Nmech", units="rpm")[0]),
        "lp_speed_rpm": float(prob.get_val("OD.LP_Nmech", units="rpm")[0]),
        "T4_K": float(prob.get_val("OD.burner.Fl_O:tot:T", units="degK")[0]),
        "bleed_kg_per_s": float(prob.get_val("OD.hpc.cust:stat:W", units="kg/s")[0]),
        "bleed_pressure_Pa": float(prob.get_val("OD.hpc.cust:tot:P", units="Pa")[0]),
        "bleed_temperature_K": float(prob.get_val("OD.hpc.cust:tot:T", units="degK")[0]),
        "residual_norm": norm,
    }


def secant_check(prob, point: dict) -> dict:
    """Finite differences at one converged point (+100 kW shaft, +0.5 kg/s bleed)."""
    base = point["fuel_kg_per_s"]
    prob.set_val("OD.hp_shaft.HPX", HPX_HP + 100e3 / HP_TO_W, units="hp")
    prob.run_model()
    shaft = (float(prob.get_val("OD.perf.Wfuel", units="kg/s")[0]) - base) * 3600.0 / 100.0
    prob.set_val("OD.hp_shaft.HPX", HPX_HP, units="hp")
    w_core = point["bleed_kg_per_s"] / CUST_FRAC_W
    prob.set_val("OD.hpc.cust:frac_W", CUST_FRAC_W + 0.5 / w_core)
    prob.run_model()
    dw = float(prob.get_val("OD.hpc.cust:stat:W", units="kg/s")[0]) - point["bleed_kg_per_s"]
    bleed = (float(prob.get_val("OD.perf.Wfuel", units="kg/s")[0]) - base) / dw
    prob.set_val("OD.hpc.cust:frac_W", CUST_FRAC_W)
    prob.run_model()
    return {"point": {k: point[k] for k in ("altitude_ft", "mach", "thrust_lbf")},
            "shaft_secant_kg_per_kWh_0_to_100kW": round(shaft, 5),
            "shaft_derivative_kg_per_kWh": round(point["shaft_sfc_kg_per_kWh"], 5),
            "bleed_secant_ratio_plus_0.5kg_per_s": round(bleed, 6),
            "bleed_derivative_ratio": round(point["bleed_fuel_ratio"], 6)}


def sweep_order(alts, machs, thrusts):
    """The order of the off-design runs: by continuation (each (altitude, Mach) line from its
    cruise-like thrust up, then down, starting from the last line's first point), the lines
    the short-haul mission crosses first, so that a run cut short still covers the mission."""
    priority = [(35000.0, 0.8), (35000.0, 0.6), (20000.0, 0.6), (20000.0, 0.8), (20000.0, 0.25),
                (0.0, 0.25), (0.0, 0.6), (0.0, 0.0), (35000.0, 0.25), (20000.0, 0.0),
                (35000.0, 0.0), (0.0, 0.8)]
    lines = [(alts.index(a), machs.index(m)) for a, m in priority if a in alts and m in machs]
    lines += [(ia, im) for ia in range(len(alts)) for im in range(len(machs))
              if (ia, im) not in lines]
    mid = min(range(len(thrusts)), key=lambda i: abs(thrusts[i] - 5500.0))
    up, down = list(range(mid, len(thrusts))), list(range(mid - 1, -1, -1))
    for ia, im in lines:
        yield ia, im, up, down


def git_commit(path: Path) -> str | None:
    try:
        return subprocess.run(["git", "-C", str(path.parent), "rev-parse", "HEAD"], check=True,
                              capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--example", type=Path, required=True,
                        help="path to pyCycle's example_cycles/high_bypass_turbofan.py")
    parser.add_argument("--example-source", default=None,
                        help="where the example came from (repository@commit), for provenance")
    parser.add_argument("--output", type=Path, required=True, help="the deck YAML to write")
    parser.add_argument("--points-csv", type=Path, default=None,
                        help="CSV of the raw pyCycle points (default: OUTPUT with .csv)")
    parser.add_argument("--grid", choices=sorted(GRIDS), default="full")
    parser.add_argument("--name", default="cfm56_pycycle")
    parser.add_argument("--resume", action="store_true",
                        help="keep the points already in the CSV (a run cut short) and run the "
                             "others; the first point is rerun as the continuation's start")
    parser.add_argument("--no-secant-check", dest="secant_check", action="store_false",
                        help="skip the finite-difference check of the derivatives at cruise")
    args = parser.parse_args(argv)

    import numpy
    import openmdao
    import pycycle

    started = time.time()
    alts, machs, thrusts = GRIDS[args.grid]
    command = " ".join(shlex.quote(a) for a in ["tools/make_engine_deck.py", *sys.argv[1:]])
    versions = {"om-pycycle": pycycle.__version__, "openmdao": openmdao.__version__,
                "numpy": numpy.__version__, "python": platform.python_version()}
    points: dict[tuple[int, int, int], dict] = {}

    def write(check: dict | None, complete: bool) -> None:
        write_deck(args, (alts, machs, thrusts), points, check, complete, versions, command,
                   time.time() - started)

    csv_path = args.points_csv or args.output.with_suffix(".csv")
    if args.resume and csv_path.is_file():
        with csv_path.open() as handle:
            for row in csv.DictReader(handle):
                key = (alts.index(float(row["altitude_ft"])), machs.index(float(row["mach"])),
                       thrusts.index(float(row["thrust_lbf"])))
                points[key] = {k: float(v) for k, v in row.items()}
        print(f"resuming: {len(points)} points kept from {csv_path}", flush=True)
    prob = build_problem(load_hbtf(args.example))
    previous = None  # the state of the previous line's first converged point
    for ia, im, up, down in sweep_order(alts, machs, thrusts):
        first = None
        for direction in (up, down):
            start = first if first is not None else previous
            if start is not None:
                prob.model._outputs.set_val(start)
            for it in direction:
                alt, mach, thrust = alts[ia], machs[im], thrusts[it]
                if thrust > MAX_THRUST_LBF.get(alt, 1e9):
                    continue
                if (ia, im, it) in points and (first is not None or previous is not None):
                    continue  # resumed: kept from the CSV
                t0 = time.time()
                print(f"alt {alt:7.0f} ft  M {mach:4.2f}  Fn {thrust:7.0f} lbf", flush=True)
                point = solve_point(prob, alt, mach, thrust)
                if point is None:
                    if start is not None:  # go on from the last good state
                        prob.model._outputs.set_val(start)
                    continue
                start = prob.model._outputs.asarray(copy=True)
                if first is None:
                    first = start
                points[(ia, im, it)] = point
                print(f"  {point['shaft_sfc_kg_per_kWh']:.4f} kg/kWh, bleed ratio "
                      f"{point['bleed_fuel_ratio']:.5f} ({point['bleed_fuel_ratio'] * 3600:.1f} "
                      f"kg/h per kg/s), Wf {point['fuel_kg_per_s'] * 3600:.1f} kg/h, "
                      f"{time.time() - t0:.1f} s", flush=True)
                write(None, complete=False)  # a run cut short still leaves a deck
        if first is not None:
            previous = first
    check = None
    cruise = next((k for k, p in points.items() if p["altitude_ft"] == 35000.0
                   and p["mach"] == 0.8 and p["thrust_lbf"] == 5500.0), None)
    if cruise is not None and args.secant_check:
        prob.set_val("OD.fc.alt", 35000.0, units="ft")
        prob.set_val("OD.fc.MN", 0.8)
        prob.set_val("OD.Fn_max", 5500.0, units="lbf")
        prob.run_model()
        check = secant_check(prob, points[cruise])
    write(check, complete=True)
    print(json.dumps({"points": len(points), "run_time_s": round(time.time() - started, 1),
                      "secant_check": check}, indent=1))
    return 0


def write_deck(args, grid, points, check, complete, versions, command, elapsed) -> None:
    """Write the deck YAML and the CSV of raw points."""
    import yaml  # PyYAML, installed in the tool's environment (tools/README.md)

    alts, machs, thrusts = grid

    def table(key: str, digits: int):
        return [[[round(points[(ia, im, it)][key], digits) if (ia, im, it) in points else None
                  for it in range(len(thrusts))] for im in range(len(machs))]
                for ia in range(len(alts))]

    deck = {
        "format": "powergraph-engine-deck/1",
        "name": args.name,
        "description": (
            "CFM56-class high-bypass turbofan (pyCycle high_bypass_turbofan example, 2 spools, "
            "BPR 5.1 at design): extra fuel flow per HP-shaft power offtake and per customer "
            "bleed flow, by altitude, Mach and net thrust per engine, off-design at fixed net "
            "thrust. null: no pyCycle point (beyond the engine's thrust at that altitude, not "
            "converged, or not run); powergraph flags such points as outside the deck."),
        "axes": {
            "altitude_m": [round(a * FT_TO_M, 3) for a in alts],
            "mach": list(machs),
            "thrust_N": [round(f * LBF_TO_N, 3) for f in thrusts],
        },
        "tables": {
            "shaft_sfc_kg_per_kWh": table("shaft_sfc_kg_per_kWh", 6),
            "bleed_fuel_ratio": table("bleed_fuel_ratio", 7),
            "fuel_kg_per_s": table("fuel_kg_per_s", 6),
            "tsfc_kg_per_N_s": table("tsfc_kg_per_N_s", 10),
        },
        "provenance": {
            "tool": "pyCycle (OpenMDAO)",
            "versions": versions,
            "model": ("HBTF of pyCycle's example_cycles/high_bypass_turbofan.py, CEA "
                      "thermodynamics (the example's setting)"),
            "model_source": args.example_source or git_commit(args.example) or str(args.example),
            "design": ("35 000 ft, M 0.8, ISA, Fn 5 900 lbf, T4 2 857 degR, fan PR 1.685, LPC PR "
                       "1.935, HPC PR 9.369, HPX 250 hp, customer bleed frac_W 0.0445 (the "
                       "example's design values)"),
            "off_design": ("ISA, net thrust per engine held at the table's thrust (percent_thrust "
                           "throttle mode, PC 1); Mach 0 run as 0.001; nominal offtakes HPX 250 "
                           "hp and customer bleed 4.45 % of the HPC inflow at the HPC mid port "
                           "(frac_P 0.5, frac_work 0.5)"),
            "sensitivities": ("analytic total derivatives (OpenMDAO compute_totals) at each "
                              "converged point: d Wfuel / d HPX in kg/h per kW; d Wfuel / d "
                              "W_cust along hpc.cust:frac_W"),
            "not_attempted": ("thrust above the engine's envelope: > 12 000 lbf at 20 000 ft, "
                              "> 6 500 lbf at 35 000 ft"),
            "secant_check": check,
            "points": len(points),
            "complete": complete,
            "run_time_s": round(elapsed, 1),
            "date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "command": command,
        },
    }
    args.output.parent.mkdir(parents=True, exist_ok=True)
    header = ("# Generated by tools/make_engine_deck.py (pyCycle); do not edit by hand: rerun the\n"
              "# command in provenance.command (see tools/README.md and docs/engine_decks.md).\n")
    args.output.write_text(header + yaml.safe_dump(deck, sort_keys=False, width=100))
    csv_path = args.points_csv or args.output.with_suffix(".csv")
    fields = list(next(iter(points.values())).keys()) if points else []
    with csv_path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=fields)
        writer.writeheader()
        for key in sorted(points):
            writer.writerow(points[key])


if __name__ == "__main__":
    raise SystemExit(main())
