"""Optional compiled loops (numba) of the Monte Carlo path: the criteria's sliding sums, the AC
cable law, efficiency maps, pressure-regulated pumps and the converters' loss factors over
(samples × time) blocks, each in one pass over memory.

A Monte Carlo chunk of the A320 holds 13 samples × 79 201 points per array (8 MB): every numpy
pass streams it from the last-level cache or memory, and the AC cable law made about twenty-five
such passes, an efficiency map about fifteen (with ``np.interp``'s search), a loss factor three
and a node's moving-average peak six (the doubling sums). The peak's loop works on blocks whose
buffers stay in the first-level cache (2.3× numpy's passes for a 10-step window, 4.5× for 100).
Like :mod:`powergraph.accel` these loops are used when numba is installed and
``POWERGRAPH_NUMBA`` is not ``0``; numpy stays the reference and each loop performs the numpy
path's floating-point operations in the same order, so that the results are bitwise numpy's (no
fast-math, no fused multiply-add; tested in ``tests/test_accel_mc.py``).

numba vectorises a loop only where every index is the loop's own (``a[j + k]`` keeps a
negative-index test that stops it): shifted operands are views (``a[k:][j]``), 2.2× faster.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from powergraph import accel

__all__ = ["ac_cable", "ac_cable_power", "available", "efficiency_map", "forward_losses",
           "fuel_flow", "pneumatic_transfer", "pump",
           "scaled_losses", "trapezoid", "window_peaks"]

_KERNELS: dict[str, Any] = {}


def available() -> bool:
    """Whether the compiled loops can be used (numba importable, not switched off)."""
    return accel.available()


def _kernel(name: str) -> Callable[..., Any]:
    if name not in _KERNELS:
        _KERNELS.update(_compile())
    return _KERNELS[name]


def _compile() -> dict[str, Any]:
    from powergraph import _mc_kernels as k

    return {name: getattr(k, name) for name in (
        "trapezoid_rows", "window_peaks", "pump_rows", "efficiency_map_rows", "ac_cable_rows",
        "ac_cable_power_rows", "scaled_losses_rows", "forward_losses_rows", "fuel_flow_rows",
        "pneumatic_transfer_rows")}


def read_only(a: np.ndarray) -> np.ndarray:
    """A read-only view of ``a`` (no copy): numba compiles a loop once per argument type, and a
    writable array is another type than a read-only one (a broadcast view): an input passed
    read-only always compiles once (window_peaks: 2.7 s of a cold cache's compilation)."""
    if not a.flags.writeable:
        return a
    view = a.view()
    view.flags.writeable = False
    return view


def window_peaks(rows: np.ndarray, width: int, step_s: float
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per row of ``rows`` (R, n) on a uniform grid of step h, in one pass: the largest energy
    of a window of ``width`` steps (h/2 times the largest sliding sum of the pair sums
    P_k + P_(k+1) by the doubling of :func:`powergraph.solver.criteria._sliding_sums`), the
    maximum, the minimum, the sum Σ_k P_k and whether the row is finite. For a finite row the
    four are bitwise those of the numpy path (the same additions in the same trees: the sum as
    ``np.add.reduce``; extremes are exact in any order); for another, the caller takes numpy's
    (NaN and inf rules). Blocks whose windows cannot hold the largest energy (a bound from
    their highest point) are not summed."""
    rows = read_only(np.ascontiguousarray(rows, dtype=np.float64))
    count = rows.shape[0]
    peak, high, low, total = (np.empty(count) for _ in range(4))
    finite = np.empty(count, dtype=np.bool_)
    _kernel("window_peaks")(rows, int(width), 0.5 * float(step_s), peak, high, low, total,
                            finite)
    return peak, high, low, total, finite


class AcCableRows:
    """The fields of :class:`powergraph.nodes.laws.distribution.AcCableFlow` formed in one pass
    (plus ``bad``, the flat index of the first point without a load-end voltage, or −1)."""

    FIELDS = ("current_A", "input_W", "loss_W", "input_var", "reactive_loss_var",
              "voltage_drop_V", "load_voltage_V", "drop_fraction")

    def __init__(self, shape: tuple[int, ...]) -> None:
        self.current_A, self.input_W, self.loss_W, self.input_var, self.reactive_loss_var, \
            self.voltage_drop_V, self.load_voltage_V, self.drop_fraction = \
            (np.empty(shape) for _ in self.FIELDS)
        self.bad = -1

    def reshape(self, shape: tuple[int, ...]) -> AcCableRows:
        for name in self.FIELDS:
            setattr(self, name, getattr(self, name).reshape(shape))
        return self


def ac_cable(p_out: np.ndarray, q_out: np.ndarray, vs: np.ndarray, r: float, x: float,
             phases: int) -> AcCableRows:
    """:func:`powergraph.nodes.laws.distribution.ac_cable_flow` (``limit=True``) elementwise in
    one pass, with the numpy law's operations in its order (bitwise its values)."""
    shape = np.broadcast_shapes(np.shape(p_out), np.shape(q_out), np.shape(vs))
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])

    def rows(a: np.ndarray) -> np.ndarray:  # a view (stride 0 where broadcast), not a copy
        return np.broadcast_to(np.asarray(a, dtype=np.float64), shape).reshape(flat)

    out = AcCableRows(flat)
    out.bad = int(_kernel("ac_cable_rows")(
        rows(p_out), rows(q_out), rows(vs), float(r), float(x), float(phases), True,
        out.input_W, out.loss_W, out.input_var, out.reactive_loss_var, out.current_A,
        out.voltage_drop_V, out.load_voltage_V, out.drop_fraction))
    return out.reshape(shape)


def ac_cable_power(p_out: np.ndarray, q_out: np.ndarray, vs: np.ndarray, r: float, x: float,
                   phases: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(P_in, P_loss, Q_in, Q_loss) of :func:`ac_cable` (``limit=True``: a negative
    discriminant taken as 0), bitwise its values, without writing the current, the voltages
    and the drop: four histories written instead of eight (a Monte Carlo block, which reads the
    powers only)."""
    shape = np.broadcast_shapes(np.shape(p_out), np.shape(q_out), np.shape(vs))
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])

    def rows(a: np.ndarray) -> np.ndarray:  # a view (stride 0 where broadcast), not a copy
        return np.broadcast_to(np.asarray(a, dtype=np.float64), shape).reshape(flat)

    out = [np.empty(flat) for _ in range(4)]
    _kernel("ac_cable_power_rows")(rows(p_out), rows(q_out), rows(vs), float(r), float(x),
                                   float(phases), *out)
    p_in, loss, q_in, q_loss = (a.reshape(shape) for a in out)
    return p_in, loss, q_in, q_loss


def forward_losses(p_out: np.ndarray, a: float, b: float, c: float
                   ) -> tuple[np.ndarray, np.ndarray] | None:
    """(P_in, P_loss) of :func:`powergraph.nodes.laws.efficiency.loss_polynomial` where every
    P_out is >= 0 and finite (its ``_forward_losses``: (a + b·|P|) + (c·P)·P, a zero
    coefficient's term left out), in one pass: bitwise its values; None where some P_out is
    negative or not finite (the law's general path then)."""
    shape = np.shape(p_out)
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])
    rows = np.broadcast_to(np.asarray(p_out, dtype=np.float64), shape).reshape(flat)
    p_in, loss = np.empty(flat), np.empty(flat)
    if not _kernel("forward_losses_rows")(rows, float(a), float(b), float(c), b != 0.0,
                                          c != 0.0, p_in, loss):
        return None
    return p_in.reshape(shape), loss.reshape(shape)


def fuel_flow(shaft_power_W: np.ndarray, sfc: np.ndarray, bleed_kg_per_s: np.ndarray,
              ratio: np.ndarray, j_per_kwh: float) -> np.ndarray:
    """:func:`powergraph.nodes.laws.engine.fuel_flow_kg_per_s` (validated sensitivities) over a
    (samples × time) block in one pass, its operations in its order: bitwise numpy's."""
    shape = np.broadcast_shapes(np.shape(shaft_power_W), np.shape(sfc), np.shape(bleed_kg_per_s),
                                np.shape(ratio))
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])

    def rows(a: np.ndarray) -> np.ndarray:  # a view (stride 0 where broadcast), not a copy
        return np.broadcast_to(np.asarray(a, dtype=np.float64), shape).reshape(flat)

    out = np.empty(flat)
    _kernel("fuel_flow_rows")(rows(shaft_power_W), rows(sfc), rows(bleed_kg_per_s), rows(ratio),
                              float(j_per_kwh), out)
    return out.reshape(shape)


def pneumatic_transfer(p_out: np.ndarray, w_in: np.ndarray, w_out: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(ṁ, P_in, P_loss) of :func:`powergraph.nodes.laws.pneumatic.pneumatic_transfer` (checked
    specific works) over a (samples × time) block in one pass, its operations: bitwise."""
    shape = np.broadcast_shapes(np.shape(p_out), np.shape(w_in), np.shape(w_out))
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])

    def rows(a: np.ndarray) -> np.ndarray:  # a view (stride 0 where broadcast), not a copy
        return np.broadcast_to(np.asarray(a, dtype=np.float64), shape).reshape(flat)

    out = [np.empty(flat) for _ in range(3)]
    _kernel("pneumatic_transfer_rows")(rows(p_out), rows(w_in), rows(w_out), *out)
    flow, p_in, loss = (a.reshape(shape) for a in out)
    return flow, p_in, loss


def scaled_losses(input_W: np.ndarray, loss_W: np.ndarray,
                  factor: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(P_in + (λ − 1)·P_loss, P_loss + (λ − 1)·P_loss) for (S, n) histories and λ of shape
    (S,) or (S, 1), in one pass: the operations of ``solver.solve._scaled_losses``, bitwise."""
    shape = np.broadcast_shapes(np.shape(input_W), np.shape(loss_W))
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])

    def rows(a: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(np.broadcast_to(a, shape), dtype=np.float64).reshape(flat)

    lam = np.ascontiguousarray(np.broadcast_to(np.asarray(factor, dtype=np.float64),
                                               (*shape[:-1], 1)).reshape(flat[0]))
    out_input, out_loss = np.empty(flat), np.empty(flat)
    _kernel("scaled_losses_rows")(rows(input_W), rows(loss_W), lam, out_input, out_loss)
    return out_input.reshape(shape), out_loss.reshape(shape)


def efficiency_map(p_out: np.ndarray, rating_W: float, load_fraction: np.ndarray,
                   efficiency: np.ndarray, bidirectional: bool
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(P_in, P_loss, P_diss) of :func:`powergraph.nodes.laws.efficiency.efficiency_map` for a
    validated map, in one pass with numpy's operations (``np.interp`` as numpy computes it):
    bitwise the numpy law."""
    shape = np.shape(p_out)
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])
    rows = np.broadcast_to(np.asarray(p_out, dtype=np.float64), shape).reshape(flat)
    x = np.ascontiguousarray(load_fraction, dtype=np.float64)
    y = np.ascontiguousarray(efficiency, dtype=np.float64)
    slopes = (y[1:] - y[:-1]) / (x[1:] - x[:-1])  # numpy's own slopes, in its order
    out = [np.empty(flat) for _ in range(3)]
    _kernel("efficiency_map_rows")(rows, float(rating_W), x, y, slopes, float(y.min()),
                                   float(y.max()), bool(bidirectional), *out)
    p_in, loss, dissipated = (a.reshape(shape) for a in out)
    return p_in, loss, dissipated


def pump(p_out: np.ndarray, pressure_Pa: np.ndarray | float, volumetric_efficiency: float,
         mechanical_efficiency: float, motor_efficiency: float, fixed_loss_W: float
         ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(P_in, P_loss, P_diss, Q, Q_d) of :func:`powergraph.nodes.laws.hydraulic.pump_input_power`
    for validated constant efficiencies and fixed loss (the pressure may be a history that
    broadcasts), in one pass with its operations: bitwise the numpy law."""
    shape = np.shape(p_out)
    flat = (int(np.prod(shape[:-1], dtype=np.int64)), shape[-1])

    def rows(a: np.ndarray | float) -> np.ndarray:  # a view (stride 0 where broadcast)
        return np.broadcast_to(np.asarray(a, dtype=np.float64), shape).reshape(flat)

    out = [np.empty(flat) for _ in range(5)]
    eta_drive = float(np.float64(mechanical_efficiency) * np.float64(motor_efficiency))
    _kernel("pump_rows")(rows(p_out), rows(pressure_Pa), float(volumetric_efficiency), eta_drive,
                         float(fixed_loss_W), *out)
    p_in, loss, dissipated, flow, displaced = (a.reshape(shape) for a in out)
    return p_in, loss, dissipated, flow, displaced


def trapezoid(y: np.ndarray, time_s: np.ndarray) -> np.ndarray:
    """``np.trapezoid(y, time_s, axis=-1)`` for rows (..., n): the same terms
    d_k·(y_(k+1) + y_k)/2 summed by numpy's pairwise summation, formed as they are summed
    instead of in three temporaries (bitwise numpy's)."""
    y = np.asarray(y, dtype=np.float64)
    lead = y.shape[:-1]
    rows = y.reshape(-1, y.shape[-1]) if y.ndim != 2 else y
    d = np.ascontiguousarray(np.diff(np.asarray(time_s, dtype=np.float64)))
    out = np.empty(rows.shape[0])
    _kernel("trapezoid_rows")(rows, d, out)
    return out.reshape(lead)
