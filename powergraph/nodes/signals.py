"""Evaluation of signals (:mod:`powergraph.schema.signals`) on a time grid, with two derivatives.

The inverse models need a signal ``u(t)`` together with ``du/dt`` and ``d²u/dt²``:
:func:`evaluate` returns all three as a :class:`SignalValue`.

Filtered signals
----------------
``filter: {cutoff_Hz: f_c}`` passes the raw signal through the critically damped low-pass filter
``H(s) = ω²/(s+ω)²``, ``ω = 2π·f_c``, started at steady state. The raw signal is evaluated on a
uniform *fine grid* spanning ``[t[0], t[-1]]`` whose step is at most

- the step of ``t`` (for a uniform ``t`` the fine grid is an integer refinement of ``t``, so the
  output is sampled exactly at ``t`` without interpolation),
- the smallest spacing of the data samples (tables and CSV columns),
- the period of a sine over :data:`POINTS_PER_PERIOD` (100): the filter sees the input as linear
  between fine-grid points, which changes a sine's amplitude by about (2π/100)²/12 ≈ 3e-4,
- the period of the cut-off, ``1/f_c``, over :data:`POINTS_PER_PERIOD`: the filter's own time
  scale is resolved, and the error of ``y''`` (≈ (ω·h)²/12 of the input's curvature, from the
  linear input between fine-grid points) stays near 3e-4,

filtered there (:func:`critically_damped_lowpass`: exact for an input that is linear between the
fine-grid points) and sampled at ``t``. The fine grid never has more than
``max(FINE_GRID_CAP, t.size)`` points (:data:`FINE_GRID_CAP` = 2²¹ ≈ 2.1 million: 16 MB per array,
about 8 arrays at the peak): beyond that the refinement is coarsened (never coarser than ``t``
itself when ``t`` is uniform), so very fine data, a fast sine or a high cut-off over a long interval
is filtered at that resolution. Typical cost for 72 001 points: a few ms to ~0.1 s (at the cap).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Iterator

import numpy as np
from numpy.typing import ArrayLike

from powergraph.errors import ModelError
from powergraph.schema.signals import (
    CsvSignal,
    FlightControlSignal,
    PhaseSignal,
    Signal,
    SineSignal,
    TableSignal,
    coverage_problem,
)

__all__ = [
    "FINE_GRID_CAP",
    "POINTS_PER_PERIOD",
    "SignalValue",
    "critically_damped_lowpass",
    "evaluate",
]

#: Most points of the fine grid a filtered signal is computed on (unless ``t`` has more).
FINE_GRID_CAP = 2**21

#: Fine-grid points per period of a sine and per period 1/f_c of the filter's cut-off.
POINTS_PER_PERIOD = 100

# A grid whose steps differ by less than this fraction of the mean step counts as uniform.
_UNIFORM_RTOL = 1e-6


class SignalValue:
    """A signal and its first two time derivatives on a time grid.

    Attributes
    ----------
    value : numpy.ndarray
        u(t), in the unit of the signal; shape ``t.shape``.
    d1 : numpy.ndarray
        du/dt, in the unit of the signal per second [1/s].
    d2 : numpy.ndarray
        d²u/dt², in the unit of the signal per second squared [1/s²].

    The derivatives are computed on first access when the evaluation gave a way to do so (most
    consumers only need the value). For constant signals the arrays are read-only broadcast
    views; never write into any of them (evaluations are shared between nodes and samples).
    """

    __slots__ = ("_d1", "_d2", "_later", "value")

    def __init__(self, value: np.ndarray, d1: np.ndarray | None = None,
                 d2: np.ndarray | None = None,
                 later: Callable[[], tuple[np.ndarray, np.ndarray]] | None = None):
        if (d1 is None or d2 is None) and later is None:
            raise ValueError("give d1 and d2, or a function computing them")
        self.value = value
        self._d1, self._d2, self._later = d1, d2, later

    def _derive(self) -> None:
        assert self._later is not None
        self._d1, self._d2 = self._later()
        self._later = None

    @property
    def d1(self) -> np.ndarray:
        if self._d1 is None:
            self._derive()
        assert self._d1 is not None
        return self._d1

    @property
    def d2(self) -> np.ndarray:
        if self._d2 is None:
            self._derive()
        assert self._d2 is not None
        return self._d2

    def __iter__(self) -> Iterator[np.ndarray]:
        yield self.value
        yield self.d1
        yield self.d2

    def __len__(self) -> int:
        return 3

    def __getitem__(self, index: int) -> np.ndarray:
        return (self.value, self.d1, self.d2)[index]


def evaluate(signal: Signal, t: ArrayLike) -> SignalValue:
    """Evaluate a signal and its first two derivatives on the time grid ``t``.

    Parameters
    ----------
    signal : Signal
        A number, :class:`~powergraph.schema.signals.SineSignal`,
        :class:`~powergraph.schema.signals.TableSignal` or
        :class:`~powergraph.schema.signals.CsvSignal`.
    t : array_like
        Time grid [s], 1-D and strictly increasing (normally uniform).

    Returns
    -------
    SignalValue
        ``(value, d1, d2)``, each of shape ``t.shape``:

        - constant ``c``: ``u = c``, ``u' = u'' = 0`` (read-only broadcast views, no memory);
        - sine: ``u = offset + A·sin(2πf·t + φ)``, ``u' = 2πf·A·cos(2πf·t + φ)``,
          ``u'' = −(2πf)²·A·sin(2πf·t + φ)``;
        - table / CSV, between the samples ``(t_k, u_k)``:
          ``linear``: ``u = u_k + s_k·(t − t_k)``, ``s_k = (u_{k+1} − u_k)/(t_{k+1} − t_k)``,
          ``u' = s_k``, ``u'' = 0``; ``cubic``: the not-a-knot C2 cubic spline and its
          derivatives; ``hold``: ``u = u_k`` for ``t_k ≤ t < t_{k+1}``, ``u' = u'' = 0``.
          Outside ``[t_0, t_last]``: ``extrapolation: hold`` keeps the end value with zero
          derivatives, ``extend`` continues the end segment's interpolant, ``error`` refuses;
        - ``filter: {cutoff_Hz: f_c}``: the output ``y`` of ``H(s) = ω²/(s+ω)²``,
          ``ω = 2π·f_c`` [rad/s], driven by the raw signal ``u`` and started at steady state
          (``y(t_0) = u(t_0)``, ``y'(t_0) = 0``), with ``y'`` and
          ``y'' = ω²·(u − y) − 2ω·y'`` (see the module docstring for the fine grid).

    Raises
    ------
    powergraph.errors.ModelError
        ``loc=("extrapolation",)`` (relative to the signal) when ``extrapolation`` is ``error``
        and ``t`` reaches outside the data.
    ValueError
        When ``t`` is not a 1-D, finite, strictly increasing array.
    """
    t = _check_grid(t)
    _check_coverage(signal, t)
    filt = getattr(signal, "filter", None)
    if filt is None or t.size == 0:
        return _raw(signal, t)
    return _filtered(signal, t, filt.cutoff_Hz)


def critically_damped_lowpass(
    u: ArrayLike, step_s: float, cutoff_Hz: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Filter uniformly sampled ``u`` through ``H(s) = ω²/(s+ω)²``, started at steady state.

    The filter is the cascade ``w' = ω·(u − w)``, ``y' = ω·(w − y)`` with ``ω = 2π·cutoff_Hz``
    [rad/s], started at ``w = y = u[..., 0]`` (so ``y' = 0``). Its exact discretisation for an
    input that is linear between samples (first-order hold), with ``x = ω·h``, ``p = e^{−x}``::

        w[k+1] = p·w[k] + g0·u[k] + g1·u[k+1]
        y[k+1] = p·y[k] + x·p·w[k] + c0·u[k] + c1·u[k+1]

        g1 = 1 − (1 − p)/x,              g0 = (1 − p) − g1
        c0 = (2 − (x² + 2x + 2)·p)/x,    c1 = 1 − (1 + x)·p − c0

    is applied with :func:`scipy.signal.lfilter` (two first-order recursions on the deviation from
    ``u[..., 0]``, well conditioned even for ``x ≪ 1``; the coefficients use their Taylor series for
    ``x ≤ 1``). Then ``y' = ω·(w − y)`` and ``y'' = ω²·(u − y) − 2ω·y'``.

    Parameters
    ----------
    u : array_like
        Input samples, time on the last axis (leading axes broadcast), uniform step ``step_s``.
    step_s : float
        Sampling step h [s], > 0.
    cutoff_Hz : float
        Cut-off frequency f_c [Hz], > 0.

    Returns
    -------
    y, dy, ddy : numpy.ndarray
        The filtered signal, its first [1/s] and second [1/s²] time derivatives, shaped like ``u``.
    """
    return _lowpass(np.asarray(u, dtype=float), step_s, cutoff_Hz, 1)


def _lowpass(u: np.ndarray, step_s: float, cutoff_Hz: float,
             every: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`critically_damped_lowpass`, returning every ``every``-th sample only (the
    recursions run on all samples; the outputs and derivatives are formed on the kept ones)."""
    from scipy.signal import lfilter  # imported here: scipy.signal is slow to import

    if not step_s > 0 or not cutoff_Hz > 0:
        raise ValueError(f"step_s and cutoff_Hz must be > 0, got {step_s!r} and {cutoff_Hz!r}")
    omega = 2.0 * math.pi * cutoff_Hz
    if u.shape[-1:] in ((), (0,)):
        empty = np.zeros_like(u)
        return u.copy(), empty, empty.copy()
    x = omega * step_s
    p, g0, g1, c0, c1 = _foh_coefficients(x)
    u0 = u[..., :1]
    du = u - u0
    w = lfilter([g1, g0], [1.0, -p], du, axis=-1)
    v = c1 * du
    v[..., 1:] += c0 * du[..., :-1]
    v[..., 1:] += (x * p) * w[..., :-1]
    y = lfilter([1.0], [1.0, -p], v, axis=-1)
    if every > 1:
        du, w, y = du[..., ::every], w[..., ::every], y[..., ::every]
    dy = omega * (w - y)
    ddy = omega**2 * (du - y) - 2.0 * omega * dy
    return y + u0, dy, ddy


def _foh_coefficients(x: float) -> tuple[float, float, float, float, float]:
    """``p, g0, g1, c0, c1`` of :func:`critically_damped_lowpass` for ``x = ω·h``."""
    p = math.exp(-x)
    q = -math.expm1(-x)  # 1 − p without cancellation
    if x <= 1.0:
        # Alternating series with decreasing terms: full precision, no cancellation.
        g1 = 0.0  # 1 − (1 − e^−x)/x   = Σ_{n≥1} (−1)^{n+1} xⁿ/(n+1)!
        i1 = 0.0  # 1 − (1 + x)·e^−x   = Σ_{n≥2} (−1)ⁿ (n−1) xⁿ/n!
        c0 = 0.0  # (2 − (x²+2x+2)e^−x)/x = Σ_{m≥0} (−1)^m x^{m+2}/(m!·(m+3))
        power = 1.0  # xⁿ
        factorial = 1.0  # n!
        for n in range(1, 30):
            power *= x
            factorial *= n
            sign = 1.0 if n % 2 else -1.0  # (−1)^{n+1}
            g1 += sign * power / (factorial * (n + 1))
            if n >= 2:
                i1 -= sign * (n - 1) * power / factorial
                m = n - 2
                c0 += -sign * power / (math.factorial(m) * (m + 3))
    else:
        g1 = 1.0 - q / x
        i1 = 1.0 - (1.0 + x) * p
        c0 = (2.0 - (x * x + 2.0 * x + 2.0) * p) / x
    return p, q - g1, g1, c0, i1 - c0


_CHECKED: list[np.ndarray] = []  # the last read-only grid found valid


def _check_grid(t: ArrayLike) -> np.ndarray:
    t = np.asarray(t, dtype=float)
    if _CHECKED and _CHECKED[0] is t and not t.flags.writeable:
        return t  # a solve evaluates hundreds of signals on the same read-only grid
    if t.ndim != 1:
        raise ValueError(f"the time grid must be a 1-D array, got shape {t.shape}")
    if t.size and not np.all(np.isfinite(t)):
        raise ValueError("the time grid must be finite")
    if t.size > 1 and not np.all(np.diff(t) > 0):
        raise ValueError("the time grid must be strictly increasing")
    if not t.flags.writeable:
        _CHECKED[:] = [t]
    return t


def _is_constant(signal: Signal) -> bool:
    return isinstance(signal, numbers.Real) and not isinstance(signal, (bool, np.bool_))


def _check_coverage(signal: Signal, t: np.ndarray) -> None:
    if t.size and isinstance(signal, (TableSignal, CsvSignal)):
        problem = coverage_problem(signal, float(t[0]), float(t[-1]))
        if problem is not None:
            raise ModelError(problem, loc=("extrapolation",))


def _data(signal: TableSignal | CsvSignal) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(signal, TableSignal):
        return np.asarray(signal.table.time_s, dtype=float), np.asarray(signal.table.value, float)
    return signal.time_s, signal.value


def _raw(signal: Signal, t: np.ndarray) -> SignalValue:
    """The unfiltered signal (the filter field, if any, is ignored)."""
    if _is_constant(signal):
        zero = np.broadcast_to(np.float64(0.0), t.shape)
        return SignalValue(np.broadcast_to(np.asarray(signal, dtype=float), t.shape), zero, zero)
    if isinstance(signal, SineSignal):
        spec = signal.sine
        omega = 2.0 * math.pi * spec.frequency_Hz
        angle = omega * t + spec.phase_rad
        sin = np.sin(angle)
        amplitude = spec.amplitude

        def sine_derivatives() -> tuple[np.ndarray, np.ndarray]:
            return (amplitude * omega) * np.cos(angle), (-amplitude * omega**2) * sin

        return SignalValue(spec.offset + amplitude * sin, later=sine_derivatives)
    if isinstance(signal, (TableSignal, CsvSignal)):
        times, values = _data(signal)
        return _interpolate(times, values, signal.interpolation, signal.extrapolation, t)
    if isinstance(signal, PhaseSignal):
        return _by_phase(signal, t)
    if isinstance(signal, FlightControlSignal):
        return _flight_controls(signal, t)
    raise TypeError(f"not a signal: {signal!r}")


def _flight_controls(signal: FlightControlSignal, t: np.ndarray) -> SignalValue:
    """A generated whole-flight surface history (:mod:`powergraph.nodes.laws.flight_controls`)."""
    from powergraph.nodes.laws.atmosphere import isa_pressure_Pa
    from powergraph.nodes.laws.flight_controls import (
        dynamic_pressure_Pa,
        hinge_moment,
        surface_history,
    )

    mission = signal.mission
    if mission is None:
        raise ModelError("a {flight_controls: ...} signal needs a mission (add 'mission:')",
                         loc=("flight_controls",))
    spec = signal.flight_controls
    phases = mission.boundaries(signal.start_s)
    angle = surface_history(t, phases, spec.surface, spec.seed, spec.scale, spec.side)
    if spec.output == "position_rad":
        return SignalValue(*angle)
    q = dynamic_pressure_Pa(isa_pressure_Pa(mission.profile("altitude_m", t, signal.start_s)),
                            mission.profile("mach", t, signal.start_s))
    return SignalValue(*hinge_moment(angle, q, spec.hinge_stiffness_Nm_per_rad,
                                     spec.hinge_bias_Nm, t))


def _by_phase(signal: PhaseSignal, t: np.ndarray) -> SignalValue:
    """Phase values joined by quintic smoothsteps S(x) = 6x⁵ − 15x⁴ + 10x³ of ``transition_s``.

    u(t) = v₀ + Σᵢ (vᵢ − vᵢ₋₁)·S((t − bᵢ)/w + ½), bᵢ the start of phase i, w the transition
    length; S is clamped to [0, 1], so u is C2 with u', u'' from S', S''. With w = 0, steps.
    """
    if not signal.phases:
        raise ModelError("a {phase: ...} signal needs a mission (add 'mission:' to the "
                         "architecture)", loc=("phase",))
    try:
        values = signal.values()
    except ValueError as exc:
        raise ModelError(str(exc), loc=("phase",)) from None
    value = np.full(t.shape, values[0])
    d1 = np.zeros(t.shape)
    d2 = np.zeros(t.shape)
    width = signal.transition_s
    for (_, start, _), before, after in zip(signal.phases[1:], values, values[1:], strict=False):
        jump = after - before
        if jump == 0:
            continue
        if width == 0:
            value += jump * (t >= start)
            continue
        x = np.clip((t - start) / width + 0.5, 0.0, 1.0)
        inside = (x > 0) & (x < 1)
        value += jump * x**3 * (x * (6 * x - 15) + 10)
        d1 += np.where(inside, jump * 30 * x**2 * (x - 1) ** 2 / width, 0.0)
        d2 += np.where(inside, jump * 60 * x * (x - 1) * (2 * x - 1) / width**2, 0.0)
    return SignalValue(value, d1, d2)


def _interpolate(
    times: np.ndarray, values: np.ndarray, interpolation: str, extrapolation: str, t: np.ndarray
) -> SignalValue:
    """Interpolate samples at ``t``; "error" extrapolation (checked before) acts as "hold"."""
    extend = extrapolation == "extend"

    def outside() -> np.ndarray:
        return (t < times[0]) | (t > times[-1])

    if interpolation == "cubic":
        from scipy.interpolate import CubicSpline  # imported here: keeps `import powergraph` fast

        spline = CubicSpline(times, values, bc_type="not-a-knot", extrapolate=True)
        where = t if extend else np.clip(t, times[0], times[-1])

        def spline_derivatives() -> tuple[np.ndarray, np.ndarray]:
            d1, d2 = spline(where, 1), spline(where, 2)
            if not extend:
                d1[outside()] = 0.0
                d2[outside()] = 0.0
            return d1, d2

        return SignalValue(spline(where), later=spline_derivatives)
    if interpolation == "linear":
        slopes = np.diff(values) / np.diff(times)

        def segments() -> np.ndarray:
            return np.clip(np.searchsorted(times, t, side="right") - 1, 0, times.size - 2)

        def linear_derivatives() -> tuple[np.ndarray, np.ndarray]:
            d1 = slopes[segments()]
            if not extend:
                d1[outside()] = 0.0
            return d1, np.zeros_like(t)

        if extend:
            segment = segments()
            value = values[segment] + slopes[segment] * (t - times[segment])
        else:
            value = np.interp(t, times, values)
        return SignalValue(value, later=linear_derivatives)
    if interpolation == "hold":
        sample = np.clip(np.searchsorted(times, t, side="right") - 1, 0, times.size - 1)
        zero = np.broadcast_to(np.float64(0.0), t.shape)
        return SignalValue(values[sample], zero, zero)
    raise ValueError(f"unknown interpolation {interpolation!r}")


def _raw_value(signal: Signal, t: np.ndarray) -> np.ndarray:
    """The unfiltered signal's value only (what the filter needs on the fine grid)."""
    if isinstance(signal, SineSignal):
        spec = signal.sine
        return spec.offset + spec.amplitude * np.sin(
            (2.0 * math.pi * spec.frequency_Hz) * t + spec.phase_rad
        )
    if isinstance(signal, (TableSignal, CsvSignal)) and signal.interpolation != "linear":
        times, values = _data(signal)
        if signal.interpolation == "cubic":
            from scipy.interpolate import CubicSpline  # imported here: keeps `import powergraph` fast

            spline = CubicSpline(times, values, bc_type="not-a-knot", extrapolate=True)
            return spline(
                t if signal.extrapolation == "extend" else np.clip(t, times[0], times[-1])
            )
        sample = np.clip(np.searchsorted(times, t, side="right") - 1, 0, times.size - 1)
        return values[sample]
    if isinstance(signal, (TableSignal, CsvSignal)) and signal.extrapolation != "extend":
        times, values = _data(signal)
        return np.interp(t, times, values)  # linear, held outside: no slopes needed here
    return np.asarray(_raw(signal, t).value, dtype=float)


def _fine_step(signal: Signal) -> float:
    """The largest fine-grid step that resolves the raw signal [s] (inf when anything goes)."""
    if isinstance(signal, SineSignal):
        frequency = signal.sine.frequency_Hz
        return 1.0 / (POINTS_PER_PERIOD * frequency) if frequency > 0 else math.inf
    if isinstance(signal, (TableSignal, CsvSignal)):
        times, _ = _data(signal)
        return float(np.min(np.diff(times)))
    return math.inf


MAX_EXACT_BREAKPOINTS = 20_000  # beyond, the fine-grid method (a Python loop per breakpoint)


def _linear_filtered(signal: TableSignal | CsvSignal, t: np.ndarray,
                     cutoff_Hz: float) -> SignalValue | None:
    """The filter's exact response to a linear table, or None when it has too many samples.

    The input is linear between breakpoints B (t₀, the samples inside the grid, t_end). On a
    segment u = u_j + s_j·τ the cascade w' = ω(u − w), y' = ω(w − y) has the particular solution
    w_p = u − s_j/ω, y_p = u − 2s_j/ω, and the deviations decay as e_w(τ) = e_w0·e^{−ωτ},
    e_y(τ) = (e_y0 + ω·e_w0·τ)·e^{−ωτ}. States are carried from breakpoint to breakpoint (a short
    loop), then evaluated at every grid time at once.
    """
    times, _ = _data(signal)
    inside = times[(times > t[0]) & (times < t[-1])]
    if inside.size + 2 > MAX_EXACT_BREAKPOINTS:
        return None
    omega = 2.0 * math.pi * cutoff_Hz
    b = np.concatenate([[t[0]], inside, [t[-1]]])
    u = _raw_value(signal, b)
    slope = np.diff(u) / np.diff(b)
    w_k = np.empty(b.size - 1)
    y_k = np.empty(b.size - 1)
    w, y = float(u[0]), float(u[0])  # steady state at t₀
    for j in range(b.size - 1):
        w_k[j], y_k[j] = w, y
        sj, dt = float(slope[j]), float(b[j + 1] - b[j])
        ew = w - (u[j] - sj / omega)
        ey = y - (u[j] - 2.0 * sj / omega)
        decay = math.exp(-omega * dt)
        w = u[j + 1] - sj / omega + ew * decay
        y = u[j + 1] - 2.0 * sj / omega + (ey + omega * ew * dt) * decay
    k = np.clip(np.searchsorted(b, t, side="right") - 1, 0, b.size - 2)
    tau = t - b[k]
    sk, uk = slope[k], u[k]
    ew = w_k[k] - (uk - sk / omega)
    ey = y_k[k] - (uk - 2.0 * sk / omega)
    decay = np.exp(-omega * tau)
    u_t = uk + sk * tau
    w_t = u_t - sk / omega + ew * decay
    y_t = u_t - 2.0 * sk / omega + (ey + omega * ew * tau) * decay
    dy = omega * (w_t - y_t)
    ddy = omega**2 * (u_t - y_t) - 2.0 * omega * dy
    return SignalValue(y_t, dy, ddy)


def _filtered(signal: Signal, t: np.ndarray, cutoff_Hz: float) -> SignalValue:
    if t.size == 1:
        return SignalValue(_raw_value(signal, t), np.zeros(1), np.zeros(1))
    steps = np.diff(t)
    span = float(t[-1] - t[0])
    target = min(_fine_step(signal), float(steps.min()), 1.0 / (POINTS_PER_PERIOD * cutoff_Hz))
    intervals = t.size - 1
    uniform = float(np.ptp(steps)) <= _UNIFORM_RTOL * span / intervals
    if isinstance(signal, (TableSignal, CsvSignal)) and signal.interpolation == "linear":
        exact = _linear_filtered(signal, t, cutoff_Hz)
        if exact is not None:
            return exact
    if uniform:
        # Integer refinement of a uniform t: sample the output exactly at t.
        refine = max(1, math.ceil(span / intervals / target * (1.0 - 1e-9)))
        refine = min(refine, max(1, (FINE_GRID_CAP - 1) // intervals))
        fine = np.linspace(t[0], t[-1], intervals * refine + 1)
        fine[::refine] = t
        u = _raw_value(signal, fine)
        y, dy, ddy = _lowpass(u, span / (intervals * refine), cutoff_Hz, refine)
        return SignalValue(y, dy, ddy)
    count = min(math.ceil(span / target * (1.0 - 1e-9)) + 1, max(FINE_GRID_CAP, t.size))
    fine = np.linspace(t[0], t[-1], count)
    h = span / (count - 1)
    u = _raw_value(signal, fine)
    y, dy, ddy = critically_damped_lowpass(u, h, cutoff_Hz)
    # Cubic Hermite interpolation of y (with y') and y' (with y''); linear for y''.
    k = np.clip(((t - t[0]) / h).astype(np.intp), 0, count - 2)
    s = np.clip((t - fine[k]) / h, 0.0, 1.0)
    return SignalValue(
        _hermite(y, dy, k, s, h),
        _hermite(dy, ddy, k, s, h),
        ddy[k] + s * (ddy[k + 1] - ddy[k]),
    )


def _hermite(f: np.ndarray, df: np.ndarray, k: np.ndarray, s: np.ndarray, h: float) -> np.ndarray:
    """Cubic Hermite interpolation on a uniform grid: interval ``k``, local coordinate ``s``."""
    s2 = s * s
    s3 = s2 * s
    return (
        (2 * s3 - 3 * s2 + 1) * f[k]
        + (s3 - 2 * s2 + s) * h * df[k]
        + (-2 * s3 + 3 * s2) * f[k + 1]
        + (s3 - s2) * h * df[k + 1]
    )
