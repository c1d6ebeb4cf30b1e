"""Deterministic control-surface histories for a whole flight: manoeuvres plus turbulence.

A flight of several hours needs surface angle and hinge moment profiles for every actuator, which
no one writes by hand. :func:`surface_history` makes them from the mission's phases and a seed:

- **manoeuvres**: pulses of a C2 quintic smoothstep shape (rise, hold, return), at a rate and size
  per phase and surface (table :data:`ACTIVITY`), with random sign, size and timing from the seed;
- **turbulence corrections**: seeded Gaussian knots every ``1/TURBULENCE_KNOT_HZ`` s joined by a
  not-a-knot cubic spline (C2), scaled per phase;
- **spoilers**: roll spoilers follow the aileron above a dead band; the speed brake opens in the
  descent; ground spoilers deploy on landing. Angles are signed as in type documentation
  (spoilers negative, up to −35°);
- **hinge moment** the actuator must supply: an aerodynamic spring scaled by dynamic pressure,
  τ = k_h·(q/q_ref)·φ + τ_0, q = 0.7·p·M² from the mission's ISA pressure and Mach.

Every output is twice continuously differentiable, so the inverse models get exact first and second
derivatives. The same (surface, seed, mission) always gives the same history.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from powergraph.signals.grid import per_grid

DEG = math.pi / 180.0
TURBULENCE_KNOT_HZ = 1.0
Q_REF_PA = 0.7 * 23_842.0 * 0.78**2  # cruise at FL350, M 0.78: the reference dynamic pressure


@dataclass(frozen=True)
class Activity:
    """Per phase: manoeuvres per minute, their size [deg], length [s], turbulence std [deg]."""

    per_minute: float
    size_deg: float
    length_s: float
    turbulence_deg: float


_GROUND = Activity(0.0, 0.0, 1.0, 0.0)
# Engineering estimates of typical transport-aircraft activity (not measured data).
ACTIVITY: dict[str, dict[str, Activity]] = {
    "aileron": {"taxi": _GROUND, "takeoff": Activity(1.0, 4, 3, 0.8),
                "climb": Activity(0.6, 6, 8, 0.5), "cruise": Activity(0.1, 4, 10, 0.25),
                "descent": Activity(0.4, 6, 8, 0.5), "approach": Activity(2.0, 8, 4, 1.2),
                "landing": Activity(3.0, 5, 2, 1.5)},
    "elevator": {"taxi": _GROUND, "takeoff": Activity(1.0, 3, 4, 0.5),
                 "climb": Activity(0.5, 2, 6, 0.3), "cruise": Activity(0.1, 1, 8, 0.15),
                 "descent": Activity(0.4, 2, 6, 0.3), "approach": Activity(1.5, 3, 4, 0.8),
                 "landing": Activity(2.0, 4, 3, 1.0)},
    "rudder": {"taxi": _GROUND, "takeoff": Activity(2.0, 3, 3, 0.6),
               "climb": Activity(0.2, 1, 6, 0.2), "cruise": Activity(0.05, 1, 8, 0.1),
               "descent": Activity(0.2, 1, 6, 0.2), "approach": Activity(1.0, 3, 4, 0.6),
               "landing": Activity(3.0, 4, 2, 1.0)},
}


def phase_kind(name: str) -> str:
    """The activity class of a phase name (taxi_out → taxi, initial_climb → climb...)."""
    lowered = name.lower()
    for kind in ("taxi", "takeoff", "climb", "cruise", "descent", "approach", "landing"):
        if kind in lowered or (kind == "takeoff" and "take_off" in lowered):
            return kind
    return "cruise"


def _smoothstep(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """S(x) = 6x⁵ − 15x⁴ + 10x³ clamped to [0, 1], with S' and S'' (C2)."""
    x = np.clip(x, 0.0, 1.0)
    inside = (x > 0) & (x < 1)
    s = x**3 * (x * (6 * x - 15) + 10)
    ds = np.where(inside, 30 * x**2 * (x - 1) ** 2, 0.0)
    dds = np.where(inside, 60 * x * (x - 1) * (2 * x - 1), 0.0)
    return s, ds, dds


def _pulse(t: np.ndarray, start: float, rise: float, hold: float, size: float,
           out: tuple[np.ndarray, np.ndarray, np.ndarray]) -> None:
    """Add size·(S((t−start)/rise) − S((t−start−rise−hold)/rise)) and its derivatives to out
    (``t`` increasing: the pulse's support start ≤ t ≤ start + 2·rise + hold is a slice)."""
    window = slice(int(np.searchsorted(t, start, side="left")),
                   int(np.searchsorted(t, start + 2 * rise + hold, side="right")))
    if window.start >= window.stop:
        return
    tw = t[window]
    up, dup, ddup = _smoothstep((tw - start) / rise)
    down, ddown, dddown = _smoothstep((tw - start - rise - hold) / rise)
    out[0][window] += size * (up - down)
    out[1][window] += size * (dup - ddown) / rise
    out[2][window] += size * (ddup - dddown) / rise**2


def _manoeuvres(t: np.ndarray, phases: list[tuple[str, float, float]], table: dict[str, Activity],
                rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    out = (np.zeros(t.shape), np.zeros(t.shape), np.zeros(t.shape))
    for name, start, stop in phases:
        act = table[phase_kind(name)]
        if act.per_minute <= 0:
            continue
        count = rng.poisson(act.per_minute * (stop - start) / 60.0)
        times = np.sort(rng.uniform(start, stop, count))
        for t0 in times:
            size = act.size_deg * DEG * rng.uniform(0.4, 1.0) * rng.choice([-1.0, 1.0])
            rise = act.length_s * rng.uniform(0.15, 0.3)
            hold = act.length_s * rng.uniform(0.2, 0.6)
            _pulse(t, float(t0), rise, hold, size, out)
    return out


def _turbulence(t: np.ndarray, phases: list[tuple[str, float, float]], table: dict[str, Activity],
                rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A uniform cubic B-spline (C2, local support) with seeded Gaussian coefficients."""
    h = 1.0 / TURBULENCE_KNOT_HZ
    start, stop = float(t[0]), float(t[-1])
    knots = start + h * np.arange(-3, int(np.ceil((stop - start) / h)) + 4)
    centres = knots[2:-2]  # where each coefficient acts most
    level = np.zeros(centres.size)
    for name, p0, p1 in phases:
        level[(centres >= p0) & (centres < p1)] = table[phase_kind(name)].turbulence_deg * DEG
    # Neighbouring cubic B-splines overlap; 1/0.48 restores the coefficients' standard deviation.
    coefficients = level * rng.standard_normal(centres.size) / 0.48
    return uniform_cubic_bspline(t, start, h, coefficients[: knots.size - 4])


def uniform_cubic_bspline(t: np.ndarray, start: float, step: float, coefficients: np.ndarray
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Value and first two derivatives of the cubic B-spline with uniform knots
    ``start + step·(j − 3)`` and ``coefficients`` c_j, on ``t`` within its base interval.

    On the knot interval i (u = (t − knot_i)/step in [0, 1)) the four non-zero uniform basis
    functions give s = Σ_r c_{i−3+r}·B_r(u), B_0 = (1 − u)³/6, B_1 = (3u³ − 6u² + 4)/6,
    B_2 = (−3u³ + 3u² + 3u + 1)/6, B_3 = u³/6; s' and s'' from B_r' / step and B_r'' / step²
    (scipy's BSpline gives the same to round-off, without its import cost).
    """
    c = np.asarray(coefficients, dtype=float)
    x = (np.asarray(t, dtype=float) - start) / step
    cell = np.clip(np.floor(x).astype(np.intp), 0, c.size - 4)
    u = x - cell
    c0, c1, c2, c3 = c[cell], c[cell + 1], c[cell + 2], c[cell + 3]
    v = 1.0 - u
    u2 = u * u
    u3 = u2 * u
    value = (c0 * v**3 + c1 * (3 * u3 - 6 * u2 + 4) + c2 * (-3 * u3 + 3 * u2 + 3 * u + 1)
             + c3 * u3) / 6.0
    d1 = (-c0 * v * v + c1 * (3 * u2 - 4 * u) + c2 * (-3 * u2 + 2 * u + 1) + c3 * u2) / (2 * step)
    d2 = (c0 * v + c1 * (3 * u - 2) + c2 * (1 - 3 * u) + c3 * u) / step**2
    return value, d1, d2


def surface_history(time_s: np.ndarray, phases: list[tuple[str, float, float]], surface: str,
                    seed: int, scale: float = 1.0,
                    side: str = "both") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Surface angle φ(t) [rad] and its two derivatives for one surface over the mission.

    Parameters
    ----------
    time_s : numpy.ndarray
        Time grid, s (1-D, increasing).
    phases : list of (name, start_s, stop_s)
        The mission's phases (see :meth:`powergraph.schema.mission.Mission.boundaries`).
    surface : {"aileron", "elevator", "rudder", "spoiler"}
        Which activity table; ``spoiler`` is derived from an aileron history of the same seed.
    seed : int
        Seed of the manoeuvre timing, sizes and turbulence.
    scale : float
        Multiplies the whole history (e.g. −1 for the opposite wing's aileron).
    side : {"both", "left", "right"}
        Spoilers only: roll spoilers rise on the wing whose aileron goes up (the left aileron
        follows the history, the right one its opposite); ``both``: on either roll.
    """
    t = np.asarray(time_s, dtype=float)
    key = ("surface history", tuple(phases), surface, seed, float(scale), side)
    # a solve asks for one history several times (an actuator's position and hinge moment, the
    # spoilers' aileron history): once per read-only grid
    if t.flags.writeable:
        return _history(t, phases, surface, seed, scale, side)
    return per_grid(t, key, lambda: _read_only(_history(t, phases, surface, seed, scale, side)))


def _read_only(arrays: tuple[np.ndarray, np.ndarray, np.ndarray]
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    for a in arrays:
        a.flags.writeable = False
    return arrays


def _history(t: np.ndarray, phases: list[tuple[str, float, float]], surface: str, seed: int,
             scale: float, side: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if surface == "spoiler":
        return _spoiler(t, phases, seed, scale, side)
    if surface not in ACTIVITY:
        raise ValueError(f"unknown surface '{surface}' (aileron, elevator, rudder or spoiler)")
    rng = np.random.default_rng([seed, sorted(ACTIVITY).index(surface)])
    m = _manoeuvres(t, phases, ACTIVITY[surface], rng)
    n = _turbulence(t, phases, ACTIVITY[surface], rng)
    return scale * (m[0] + n[0]), scale * (m[1] + n[1]), scale * (m[2] + n[2])


def _spoiler(t: np.ndarray, phases: list[tuple[str, float, float]], seed: int,
             scale: float, side: str = "both") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Roll spoiler: −2·(|a| − 5°) above a 5° aileron dead band (smoothed, C2), plus the speed
    brake (−20° for a third of the descent) and the ground spoilers (−35° after touchdown), the
    sum saturated smoothly at the 35° travel."""
    a, da, dda = surface_history(t, phases, "aileron", seed)
    band = 5 * DEG
    width = 1 * DEG  # C2 blend of the dead band over ±1°
    # e: the up-going deflection that raises this wing's roll spoilers (aileron positive down;
    # the left aileron follows the history a, the right one −a)
    sign = {"both": np.sign(a), "left": -np.ones_like(a), "right": np.ones_like(a)}[side]
    e = sign * a
    x = (e - band) / width + 0.5
    s, ds, dds = _smoothstep(x)
    excess = e - band
    # f(a) = S(x)·excess: product rule, with d|a|/dt = sign·da
    dabs, ddabs = sign * da, sign * dda
    value = -2 * s * excess
    d1 = -2 * (ds / width * dabs * excess + s * dabs)
    d2 = -2 * (dds / width**2 * dabs**2 * excess + 2 * ds / width * dabs**2 + s * ddabs
               + ds / width * ddabs * excess)
    out = (value, d1, d2)
    for name, start, stop in phases:
        kind = phase_kind(name)
        if kind == "descent":
            length = (stop - start) / 3
            _pulse(t, start + length / 2, 5.0, length, -20 * DEG, out)
        elif kind == "landing":
            _pulse(t, start + 2.0, 1.5, max(stop - start - 10.0, 1.0), -35 * DEG, out)
    # Smooth saturation at the 35° travel (C∞): v → L·tanh(v/L), by the chain rule.
    limit = 35 * DEG
    th = np.tanh(out[0] / limit)
    sech2 = 1.0 - th**2
    value = limit * th
    d1 = sech2 * out[1]
    d2 = sech2 * out[2] - 2.0 * th * sech2 * out[1] ** 2 / limit
    return scale * value, scale * d1, scale * d2


def dynamic_pressure_Pa(pressure_Pa: np.ndarray, mach: np.ndarray) -> np.ndarray:
    """q = ½ρV² = (γ/2)·p·M² = 0.7·p·M² for air, Pa."""
    return 0.7 * np.asarray(pressure_Pa) * np.asarray(mach) ** 2


def hinge_moment_value(phi: np.ndarray, q_Pa: np.ndarray, stiffness_Nm_per_rad: float,
                       bias_Nm: float = 0.0) -> np.ndarray:
    """τ = (q/q_ref)·(k_h·φ + τ_0), N·m: the value of :func:`hinge_moment` alone."""
    ratio = np.asarray(q_Pa) / Q_REF_PA
    return ratio * (stiffness_Nm_per_rad * phi + bias_Nm)


def hinge_moment(angle: tuple[np.ndarray, np.ndarray, np.ndarray], q_Pa: np.ndarray,
                 stiffness_Nm_per_rad: float, bias_Nm: float = 0.0,
                 time_s: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hinge moment the actuator supplies, τ = k_h·(q/q_ref)·φ + τ_0·(q/q_ref), N·m.

    The derivatives use the product rule with dq/dt from the grid (q varies slowly: phases).
    """
    phi, dphi, ddphi = angle
    ratio = np.asarray(q_Pa) / Q_REF_PA
    if time_s is not None and ratio.size > 2:
        dratio = np.gradient(ratio, time_s)
        ddratio = np.gradient(dratio, time_s)
    else:
        dratio = ddratio = np.zeros_like(ratio)
    k = stiffness_Nm_per_rad
    value = hinge_moment_value(phi, q_Pa, k, bias_Nm)
    d1 = dratio * (k * phi + bias_Nm) + ratio * k * dphi
    d2 = ddratio * (k * phi + bias_Nm) + 2 * dratio * k * dphi + ratio * k * ddphi
    return value, d1, d2
