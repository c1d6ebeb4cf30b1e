"""Battery laws: an open-circuit-voltage source behind an internal resistance (Thevenin model).

Sign convention: current and power are positive when the battery delivers (discharges) and
negative when it is charged. The state of charge (SOC) is dimensionless, 1 = full.

All functions are vectorised: scalar-or-array in, ndarray out, any shapes that broadcast (time on
the last axis, Monte Carlo samples on leading axes); they never write into their inputs. Parameter
problems raise :class:`ValueError`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "BatteryCurrent",
    "battery_current",
    "open_circuit_voltage",
    "soc_rate_per_s",
    "terminal_voltage",
]

FloatArray = NDArray[np.float64]


class BatteryCurrent(NamedTuple):
    """Result of :func:`battery_current`; unpacks as ``current_A, limited = ...``."""

    current_A: FloatArray
    """I, discharge current [A] (negative when charging)."""
    limited: NDArray[np.bool_]
    """True where the requested power exceeded the maximum deliverable V²/(4R) and was clipped."""


def open_circuit_voltage(
    soc: ArrayLike, soc_points: ArrayLike, voltage_points: ArrayLike
) -> FloatArray:
    """Open-circuit voltage from a tabulated OCV(SOC) curve.

    .. math:: V_\\mathrm{oc} = \\operatorname{interp}(\\mathrm{SOC};\\ \\mathrm{SOC}_k, V_k)

    piecewise linear, held constant outside the table (``np.interp`` clamping).

    Parameters
    ----------
    soc : array_like
        State of charge [-], any shape.
    soc_points : array_like, 1-D
        SOC_k, strictly increasing table abscissae [-].
    voltage_points : array_like, 1-D
        V_k, open-circuit voltages [V], same length as ``soc_points``.

    Returns
    -------
    ndarray
        V_oc [V], of the shape of ``soc``.

    Raises
    ------
    ValueError
        If the table is empty, not 1-D, of mismatched lengths, not finite, or ``soc_points`` is
        not strictly increasing.
    """
    x = np.asarray(soc_points, dtype=float)
    v = np.asarray(voltage_points, dtype=float)
    if x.ndim != 1 or v.ndim != 1 or x.size == 0:
        raise ValueError("OCV table: soc_points and voltage_points must be non-empty 1-D lists")
    if x.size != v.size:
        raise ValueError(
            f"OCV table: soc_points has {x.size} points but voltage_points has {v.size}"
        )
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(v))):
        raise ValueError("OCV table: values must be finite")
    if x.size > 1 and not np.all(np.diff(x) > 0.0):
        raise ValueError("OCV table: soc_points must be strictly increasing")
    return np.asarray(np.interp(np.asarray(soc, dtype=float), x, v), dtype=float)


def battery_current(
    power_W: ArrayLike, ocv_V: ArrayLike, resistance_ohm: ArrayLike
) -> BatteryCurrent:
    """Current of an OCV source behind a resistance delivering a given power at its terminals.

    The terminal power P = (V − R·I)·I gives R·I² − V·I + P = 0, whose smaller root (the stable
    operating point, below the maximum-power current V/(2R)) is

    .. math::

        I = \\frac{V - \\sqrt{V^2 - 4RP}}{2R} = \\frac{2P}{V + \\sqrt{V^2 - 4RP}}

    evaluated in the second, cancellation-free form, which also gives the limit I = P/V at R = 0.
    The power is clipped at the maximum deliverable P_max = V²/(4R) (then I = V/(2R)) and
    ``limited`` flags where that happened. P < 0 (charging) gives I < 0 and is never limited.

    Parameters
    ----------
    power_W : array_like
        P, terminal power delivered (positive) or absorbed (negative) [W].
    ocv_V : array_like
        V > 0, open-circuit voltage [V].
    resistance_ohm : array_like
        R ≥ 0, internal resistance [Ω].

    Returns
    -------
    BatteryCurrent
        ``current_A`` [A] and the boolean ``limited``, both of the broadcast shape.

    Raises
    ------
    ValueError
        If an OCV is not > 0 or a resistance is negative (or either is not finite).
    """
    p = np.asarray(power_W, dtype=float)
    v = np.asarray(ocv_V, dtype=float)
    r = np.asarray(resistance_ohm, dtype=float)
    if not np.all(np.isfinite(v)) or not np.all(v > 0.0):
        raise ValueError("ocv_V must be finite and > 0")
    if not np.all(np.isfinite(r)) or not np.all(r >= 0.0):
        raise ValueError("resistance_ohm must be finite and >= 0")
    p, v, r = np.broadcast_arrays(p, v, r)
    limited = 4.0 * r * p > v * v
    disc = np.maximum(v * v - 4.0 * r * p, 0.0)
    r_safe = np.where(r > 0.0, r, 1.0)
    current = np.where(limited, v / (2.0 * r_safe), 2.0 * p / (v + np.sqrt(disc)))
    return BatteryCurrent(np.asarray(current, dtype=float), np.asarray(limited, dtype=bool))


def terminal_voltage(
    ocv_V: ArrayLike, current_A: ArrayLike, resistance_ohm: ArrayLike
) -> FloatArray:
    """Terminal voltage of the battery.

    .. math:: U = V_\\mathrm{oc} - R\\,I

    Parameters
    ----------
    ocv_V : array_like
        V_oc, open-circuit voltage [V].
    current_A : array_like
        I, discharge current [A] (negative when charging).
    resistance_ohm : array_like
        R, internal resistance [Ω].

    Returns
    -------
    ndarray
        U [V], of the broadcast shape.
    """
    return np.asarray(
        np.asarray(ocv_V, dtype=float)
        - np.asarray(resistance_ohm, dtype=float) * np.asarray(current_A, dtype=float),
        dtype=float,
    )


def soc_rate_per_s(current_A: ArrayLike, capacity_As: ArrayLike) -> FloatArray:
    """Rate of change of the state of charge.

    .. math:: \\frac{d\\,\\mathrm{SOC}}{dt} = -\\frac{I}{Q}

    Parameters
    ----------
    current_A : array_like
        I, discharge current [A] (negative when charging).
    capacity_As : array_like
        Q > 0, charge capacity [A·s] (1 A·h = 3600 A·s).

    Returns
    -------
    ndarray
        dSOC/dt [1/s], of the broadcast shape.

    Raises
    ------
    ValueError
        If a capacity is not > 0 or not finite.
    """
    q = np.asarray(capacity_As, dtype=float)
    if not np.all(np.isfinite(q)) or not np.all(q > 0.0):
        raise ValueError("capacity_As must be finite and > 0")
    return np.asarray(-np.asarray(current_A, dtype=float) / q, dtype=float)
