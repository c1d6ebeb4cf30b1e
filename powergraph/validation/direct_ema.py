"""Direct (forward, causal) electro-mechanical actuator with its cascaded position controller.

This is the model the paper's section 4 argues *against* for power studies: a causal simulation of
the actuator and its controller, driven by the same surface position reference φ_ref(t) and hinge
moment τ_load(t) as the inverse model :func:`~powergraph.nodes.laws.electromechanical.ema_inverse`.
Its electrical power depends on how well the controller is tuned (the surface only *follows* the
reference, with a lag and an error), and it has to be integrated in time with a stiff solver; the
inverse model computes the power the prescribed motion needs directly, vectorised, with no
controller at all. :func:`simulate_direct_ema` lets the two be compared
(``examples/direct_vs_inverse.py``, ``tests/validation/test_direct_ema.py``).

Typical use::

    params = DirectEmaParams.from_ema(arch.nodes["aileron"]).tuned()     # or .detune(4)
    run = simulate_direct_ema(params, t, phi.value, moment.value, position_ref_rate_rad_per_s=phi.d1)
    inverse = ema_inverse(t, phi.value, phi.d1, phi.d2, moment.value, **params.inverse_kwargs())
    run.input_power_W, inverse.input_power_W                             # [W]

Cost: the aileron demo's 20 s at a 0.01 s output grid takes about 1-2.5 s with LSODA (the
inverse model: 1 ms). The right-hand side is scalar Python; the algebraic outputs are recomputed
after the integration at the output points only.

Plant (same equations and sign conventions as the inverse model)
----------------------------------------------------------------
States I (armature current), φ and φ̇ (surface angle and rate; the gear is rigid, so the motor
angle is N·φ and its speed ω_m = N·φ̇)::

    L·dI/dt = U − R·I − k·ω_m                                   armature
    J_m·N·φ̈ = k·I − b·ω_m − τ_g                                 motor rotor (motor side)
    J_s·φ̈   = τ_s − τ_load                                      surface
    τ_s = N·η_g·τ_g   when the motor drives the surface (τ_s·φ̇ ≥ 0)
    τ_s = N·τ_g/η_g   when the surface back-drives the gear  (τ_s·φ̇ < 0)

i.e. τ_g = c·τ_s/N with c = 1/η_g (driving) or c = η_g (back-driven), exactly the inverse model's
gear. Eliminating τ_g and τ_s gives the surface acceleration explicitly::

    φ̈ = (T_a − c·τ_load/N) / (J_m·N + c·J_s/N),        T_a = k·I − b·N·φ̇

and the surface torque τ_s = (J_s·T_a + J_m·N·τ_load) / (J_m·N + c·J_s/N), whose *sign does not
depend on the branch c* (the denominator is positive): the branch test τ_s·φ̇ ≥ 0 is therefore
explicit and unambiguous, with no algebraic loop (it needs J_m·N² + J_s > 0).

**Smooth gear switch.** The ideal switch makes φ̈ jump wherever the gear power τ_s·φ̇ changes
sign, which a variable-step implicit integrator can only pass by shrinking its step. With
``gear_switch_width_W = P_ε > 0`` the branch weight σ (c = η_g + (1/η_g − η_g)·σ) is the C1
smoothstep σ = 3s² − 2s³, s = clip(1 + x/P_ε, 0, 1) of the gear power x = τ̂_s·φ̇ [W] (τ̂_s: the
surface torque for c = 1, same sign as τ_s). So σ = 1 (driving, exactly the inverse model's branch)
for every x ≥ 0, including rest (a held load costs τ_s/(N·η_g) in both models); σ = 0 for
x ≤ −P_ε; the blend only acts on the back-driven side within P_ε of the switch. The default
P_ε = 1 W is about 1 % of the aileron actuator's peak power and is crossed in a few
milliseconds. On the 5° / 0.5 Hz aileron sine of the tests, P_ε = 0.1 W or 10 W instead of
1 W changes the power by 0.3 % or 1.4 % RMS (all of it at the reversals) and the average power
by 0.04 % or 0.3 %.
``gear_switch_width_W = 0`` is the ideal switch, but it is not recommended: where the driving
acceleration is negative and the back-driven one positive (the gear friction holds the surface for
a moment at a reversal, which happens at every reversal under a spring-like hinge moment), the
ideal switch is a sliding mode that the integrator resolves by chattering (measured: a 4 s aileron
sine took 430 s and 8·10⁷ evaluations with LSODA instead of 0.1 s); the smooth switch turns the
sticking into a short, well-posed creep inside the band.

Controller (cascade, as in a real servo drive)
----------------------------------------------
::

    position P(I):   ω*_u = N·(K_pφ·e_φ + z_φ + f_v·φ̇_ref),   e_φ = φ_ref − φ,
                     ω* = clip(ω*_u, ±ω_max)                          (optional speed limit)
    speed PI:        I*_u = K_pω·e_ω + z_ω,                     e_ω = ω* − ω_m,
                     I* = clip(I*_u, ±I_max)                           (current limit)
    current PI:      U_u = K_pI·e_I + z_I + f_e·k·ω_m,          e_I = I* − I,
                     U = clip(U_u, ±U_max)                             (voltage saturation)

with f_v, f_e ∈ {0, 1} the velocity and back-EMF feed-forwards. The integrators carry
back-calculation anti-windup with tracking time constant T_t = T_i = K_p/K_i::

    dz/dt = K_i·(e + (u − u_u)/K_p)

so an integrator stops winding up as soon as its loop saturates (u ≠ u_u) and unwinds with the
loop's own integral time constant.

Tuning (:meth:`DirectEmaParams.tuned`)
--------------------------------------
- Current loop, bandwidth ω_c (default 2π·1 kHz): K_pI = L·ω_c, K_iI = R·ω_c. The PI zero
  cancels the armature pole R/L and, with the back-EMF feed-forward, I/I* = ω_c/(s + ω_c).
  1 kHz is the usual figure for a PWM drive switching at 10-20 kHz (bandwidth ≈ f_sw/10 to
  f_sw/20) and lies far above the armature corner R/L (200 rad/s = 32 Hz for the aileron
  preset), so the loop genuinely speeds the current up; it is a fixed figure, not an R/L multiple,
  because the limit is the switching frequency, not the motor.
- Speed loop, crossover ω_s = ω_c/10 (cascade rule: each outer loop 5-10 times slower than the
  inner one, which it then sees as unity): K_pω = J_eq·ω_s/k, K_iω = K_pω·ω_s/5 (PI zero a factor 5
  below crossover: ≈ 70° phase margin), with J_eq = J_m + J_s/(N²·η_g) the inertia seen by the
  motor in the driving branch.
- Position loop, bandwidth ω_p = ω_s/10: K_pφ = ω_p (surface rate per rad of error), K_iφ = 0
  (the speed integrator already removes the steady error under a constant load).

:meth:`DirectEmaParams.detune` divides the three bandwidths by a factor and re-tunes.

Outputs
-------
On the requested grid: φ, φ̇, I, U, the commands, P_m = U·I and the electrical power drawn from the
network with the inverse model's power-electronics convention
(:func:`~powergraph.nodes.laws.electromechanical.ema_electronics`, the one source of it): P_in =
P_m/η_pe for P_m ≥ 0, P_m·η_pe with regeneration, else 0 (the rest dissipated), and the tracking
error φ − φ_ref.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable
from dataclasses import dataclass, field, fields, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

from powergraph.nodes.laws.electromechanical import EmaPlant, ema_electronics
from powergraph.signals.grid import checked_grid

__all__ = [
    "DirectEmaParams",
    "DirectEmaResult",
    "LoopTuning",
    "simulate_direct_ema",
]

FloatArray = NDArray[np.float64]
TimeFunction = Callable[[float], float]

#: Default current-loop bandwidth ω_c [rad/s]: 1 kHz.
DEFAULT_CURRENT_BANDWIDTH_RAD_PER_S = 2.0 * math.pi * 1000.0

# state vector layout
_I, _PHI, _DPHI, _ZI, _ZW, _ZP = range(6)
_N_STATES = 6


@dataclass(frozen=True)
class LoopTuning:
    """Bandwidths the controller gains were derived from (see :meth:`DirectEmaParams.tuned`).

    Attributes
    ----------
    current_bandwidth_rad_per_s : float
        ω_c, current-loop closed-loop bandwidth [rad/s].
    speed_bandwidth_rad_per_s : float
        ω_s, speed-loop crossover [rad/s].
    position_bandwidth_rad_per_s : float
        ω_p, position-loop bandwidth [rad/s].
    speed_integral_ratio : float
        ω_s / (K_iω/K_pω): how far below the speed crossover the speed PI's zero sits [-].
    """

    current_bandwidth_rad_per_s: float
    speed_bandwidth_rad_per_s: float
    position_bandwidth_rad_per_s: float
    speed_integral_ratio: float = 5.0


@dataclass(frozen=True)
class DirectEmaParams:
    """Plant, drive limits and controller of the direct EMA model.

    The plant fields mean exactly what the ``ema`` node's do (see
    :func:`~powergraph.nodes.laws.electromechanical.ema_inverse`); :meth:`from_ema` builds them
    from an ``ema`` node or preset, :meth:`inverse_kwargs` gives them back for ``ema_inverse``.
    The gains are ``None`` until set, by hand or by :meth:`tuned`.

    Attributes
    ----------
    resistance_ohm, inductance_H, torque_constant_Nm_per_A : float
        R ≥ 0 [Ω], L > 0 [H] (the direct model integrates the current), k > 0 [N·m/A].
    inertia_kgm2, viscous_Nms_per_rad : float
        J_m [kg·m²], b [N·m·s/rad] on the motor side.
    gear_ratio, gear_efficiency : float
        N > 0 (motor angle per surface angle) [-], η_g in (0, 1] [-].
    surface_inertia_kgm2 : float
        J_s ≥ 0 [kg·m²] (J_m·N² + J_s must be > 0).
    electronics_efficiency : float
        η_pe in (0, 1] [-].
    regeneration : bool
        Negative motor power returned to the network (P_m·η_pe) or dissipated.
    voltage_max_V : float
        U_max, voltage saturation of the drive (default 270 V, the DC bus).
    current_max_A : float
        I_max, current-command limit (default 40 A, about twice the aileron demo's peak).
    speed_max_rad_per_s : float or None
        ω_max, motor speed-command limit [rad/s] (default None: none).
    current_kp_V_per_A, current_ki_V_per_As : float or None
        K_pI [V/A], K_iI [V/(A·s)].
    speed_kp_As_per_rad, speed_ki_A_per_rad : float or None
        K_pω [A·s/rad], K_iω [A/rad].
    position_kp_per_s : float or None
        K_pφ [1/s] (surface rate per rad of error).
    position_ki_per_s2 : float
        K_iφ [1/s²] (default 0: a P position controller).
    velocity_feedforward : bool
        f_v: add N·φ̇_ref to the speed command (default True).
    emf_feedforward : bool
        f_e: add the back-EMF k·ω_m to the voltage command (default True).
    gear_switch_width_W : float
        P_ε ≥ 0, width of the smooth gear-efficiency switch [W] (default 1 W; 0: ideal switch).
    tuning : LoopTuning or None
        The bandwidths behind the gains when set by :meth:`tuned`.
    """

    resistance_ohm: float
    inductance_H: float
    torque_constant_Nm_per_A: float
    inertia_kgm2: float
    gear_ratio: float
    gear_efficiency: float
    electronics_efficiency: float
    viscous_Nms_per_rad: float = 0.0
    surface_inertia_kgm2: float = 0.0
    regeneration: bool = False
    voltage_max_V: float = 270.0
    current_max_A: float = 40.0
    speed_max_rad_per_s: float | None = None
    current_kp_V_per_A: float | None = None
    current_ki_V_per_As: float | None = None
    speed_kp_As_per_rad: float | None = None
    speed_ki_A_per_rad: float | None = None
    position_kp_per_s: float | None = None
    position_ki_per_s2: float = 0.0
    velocity_feedforward: bool = True
    emf_feedforward: bool = True
    gear_switch_width_W: float = 1.0
    tuning: LoopTuning | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        def check(cond: bool, message: str) -> None:
            if not cond:
                raise ValueError(f"DirectEmaParams: {message}")

        for name in ("resistance_ohm", "inertia_kgm2", "viscous_Nms_per_rad",
                     "surface_inertia_kgm2", "gear_switch_width_W", "position_ki_per_s2"):
            v = getattr(self, name)
            check(math.isfinite(v) and v >= 0.0, f"{name} must be finite and >= 0, got {v!r}")
        for name in ("inductance_H", "torque_constant_Nm_per_A", "gear_ratio", "voltage_max_V",
                     "current_max_A"):
            v = getattr(self, name)
            check(math.isfinite(v) and v > 0.0, f"{name} must be finite and > 0, got {v!r}")
        for name in ("gear_efficiency", "electronics_efficiency"):
            v = getattr(self, name)
            check(0.0 < v <= 1.0, f"{name} must lie in (0, 1], got {v!r}")
        check(
            self.inertia_kgm2 * self.gear_ratio**2 + self.surface_inertia_kgm2 > 0.0,
            "the motor or the surface must have inertia (J_m·N² + J_s > 0)",
        )
        if self.speed_max_rad_per_s is not None:
            check(self.speed_max_rad_per_s > 0.0, "speed_max_rad_per_s must be > 0")
        for name in ("current_kp_V_per_A", "current_ki_V_per_As", "speed_kp_As_per_rad",
                     "speed_ki_A_per_rad", "position_kp_per_s"):
            v = getattr(self, name)
            if v is not None:
                check(math.isfinite(v) and v > 0.0, f"{name} must be finite and > 0, got {v!r}")

    # ------------------------------------------------------------------------------------------
    @classmethod
    def from_ema(cls, ema: Any, **overrides: Any) -> DirectEmaParams:
        """Plant parameters from an ``ema`` node: its pydantic params or a preset mapping.

        Parameters
        ----------
        ema : EmaParams or mapping
            :class:`powergraph.nodes.consumers.EmaParams` (e.g. ``pg.load(...).nodes[name]``) or
            a mapping with the same keys (``motor: {...}``, ``gear: {ratio, efficiency}``,
            ``surface_inertia_kgm2``, ``electronics_efficiency``, ``regeneration``), such as a
            preset of ``library/actuators.yaml``.
        **overrides
            Any further field of :class:`DirectEmaParams` (limits, gains...).

        Returns
        -------
        DirectEmaParams
            Without gains: call :meth:`tuned`.
        """
        plant = EmaPlant.of(ema)
        kwargs: dict[str, Any] = {name: float(value) for name, value in plant.kwargs().items()}
        kwargs["regeneration"] = plant.regeneration
        kwargs.update(overrides)
        return cls(**kwargs)

    def plant(self) -> EmaPlant:
        """The plant, as :func:`~.electromechanical.ema_inverse` takes it."""
        return EmaPlant(**{f.name: getattr(self, f.name) for f in fields(EmaPlant)})

    def inverse_kwargs(self) -> dict[str, Any]:
        """The plant as keyword arguments of :func:`~.electromechanical.ema_inverse`."""
        return self.plant().kwargs()

    @property
    def equivalent_inertia_kgm2(self) -> float:
        """J_eq = J_m + J_s/(N²·η_g), inertia seen by the motor in the driving branch [kg·m²]."""
        n = self.gear_ratio
        return self.inertia_kgm2 + self.surface_inertia_kgm2 / (n * n * self.gear_efficiency)

    def tuned(
        self,
        current_bandwidth_rad_per_s: float = DEFAULT_CURRENT_BANDWIDTH_RAD_PER_S,
        speed_ratio: float = 10.0,
        position_ratio: float = 10.0,
        speed_integral_ratio: float = 5.0,
    ) -> DirectEmaParams:
        """A copy with the cascade's gains set from loop bandwidths.

        .. math::

            K_{pI} = L\\,\\omega_c, \\quad K_{iI} = R\\,\\omega_c, \\qquad
            \\omega_s = \\omega_c / r_s, \\quad
            K_{p\\omega} = J_{eq}\\,\\omega_s / k, \\quad
            K_{i\\omega} = K_{p\\omega}\\,\\omega_s / r_i, \\qquad
            \\omega_p = \\omega_s / r_p, \\quad K_{p\\varphi} = \\omega_p

        with J_eq = J_m + J_s/(N²·η_g). See the module docstring for the choice of ω_c = 2π·1 kHz
        and of the ratios.

        Parameters
        ----------
        current_bandwidth_rad_per_s : float, optional
            ω_c [rad/s] (default 2π·1000).
        speed_ratio : float, optional
            r_s = ω_c/ω_s (default 10).
        position_ratio : float, optional
            r_p = ω_s/ω_p (default 10).
        speed_integral_ratio : float, optional
            r_i = ω_s/(K_iω/K_pω) (default 5).

        Returns
        -------
        DirectEmaParams
            With the gains, K_iφ = 0 and :attr:`tuning` set.
        """
        wc = float(current_bandwidth_rad_per_s)
        ws = wc / float(speed_ratio)
        wp = ws / float(position_ratio)
        return self._with_bandwidths(LoopTuning(wc, ws, wp, float(speed_integral_ratio)))

    def detune(self, factor: float) -> DirectEmaParams:
        """A copy re-tuned with all three loop bandwidths divided by ``factor`` (≥ 1 detunes).

        The gains are recomputed from :attr:`tuning` (as :meth:`tuned` would with the divided
        bandwidths and the same speed-integral ratio); gains changed by hand since are discarded.

        Raises
        ------
        ValueError
            If the gains were not set by :meth:`tuned` (no :attr:`tuning`), or factor ≤ 0.
        """
        if self.tuning is None:
            raise ValueError("detune needs gains set by tuned() (DirectEmaParams.tuning is None)")
        if not factor > 0.0:
            raise ValueError(f"detune factor must be > 0, got {factor!r}")
        t = self.tuning
        return self._with_bandwidths(
            LoopTuning(
                t.current_bandwidth_rad_per_s / factor,
                t.speed_bandwidth_rad_per_s / factor,
                t.position_bandwidth_rad_per_s / factor,
                t.speed_integral_ratio,
            )
        )

    def _with_bandwidths(self, t: LoopTuning) -> DirectEmaParams:
        wc, ws, wp = (
            t.current_bandwidth_rad_per_s,
            t.speed_bandwidth_rad_per_s,
            t.position_bandwidth_rad_per_s,
        )
        if not (wc > 0.0 and ws > 0.0 and wp > 0.0 and t.speed_integral_ratio > 0.0):
            raise ValueError("loop bandwidths and ratios must be > 0")
        kp_w = self.equivalent_inertia_kgm2 * ws / self.torque_constant_Nm_per_A
        return replace(
            self,
            current_kp_V_per_A=self.inductance_H * wc,
            current_ki_V_per_As=max(self.resistance_ohm, 1e-12) * wc,
            speed_kp_As_per_rad=kp_w,
            speed_ki_A_per_rad=kp_w * ws / t.speed_integral_ratio,
            position_kp_per_s=wp,
            position_ki_per_s2=0.0,
            tuning=t,
        )


@dataclass(frozen=True)
class DirectEmaResult:
    """Time histories of the direct EMA on the output grid (all arrays of shape ``time_s.shape``).

    Attributes
    ----------
    time_s : ndarray
        t [s].
    position_ref_rad, rate_ref_rad_per_s : ndarray
        φ_ref [rad], φ̇_ref [rad/s] (the rate the velocity feed-forward used).
    hinge_moment_Nm : ndarray
        τ_load [N·m].
    position_rad, rate_rad_per_s, acceleration_rad_per_s2 : ndarray
        φ [rad], φ̇ [rad/s], φ̈ [rad/s²] of the simulated surface.
    motor_speed_rad_per_s : ndarray
        ω_m = N·φ̇ [rad/s].
    current_A, current_rate_A_per_s : ndarray
        I [A], dI/dt [A/s] (from the state equation, not a difference quotient).
    voltage_V : ndarray
        U, saturated drive voltage at the motor terminals [V].
    current_command_A, speed_command_rad_per_s : ndarray
        I* [A] (after the current limit), ω* [rad/s] (motor side, after the speed limit).
    gear_driving : ndarray
        σ in [0, 1]: 1 where the motor drives the surface, 0 where the surface back-drives it.
    motor_power_W : ndarray
        P_m = U·I [W].
    input_power_W : ndarray
        P_in, electrical power drawn from the network [W] (P_m/η_pe; P_m·η_pe or 0 when P_m < 0).
    dissipated_W : ndarray
        Regenerated power burnt in the drive (regeneration off) [W].
    tracking_error_rad : ndarray
        φ − φ_ref [rad].
    nfev : int
        Right-hand-side evaluations used by the integrator.
    """

    time_s: FloatArray
    position_ref_rad: FloatArray
    rate_ref_rad_per_s: FloatArray
    hinge_moment_Nm: FloatArray
    position_rad: FloatArray
    rate_rad_per_s: FloatArray
    acceleration_rad_per_s2: FloatArray
    motor_speed_rad_per_s: FloatArray
    current_A: FloatArray
    current_rate_A_per_s: FloatArray
    voltage_V: FloatArray
    current_command_A: FloatArray
    speed_command_rad_per_s: FloatArray
    gear_driving: FloatArray
    motor_power_W: FloatArray
    input_power_W: FloatArray
    dissipated_W: FloatArray
    tracking_error_rad: FloatArray
    nfev: int


# ----------------------------------------------------------------------------------------------
# inputs: callables, or samples on the output grid turned into fast scalar interpolants


class _Hermite:
    """Scalar piecewise-cubic Hermite interpolant y(t), y'(t) (end segments extended)."""

    def __init__(self, t: FloatArray, y: FloatArray, dy: FloatArray):
        h = np.diff(t)
        d = np.diff(y) / h
        self.t = t.tolist()
        self.c0 = y[:-1].tolist()
        self.c1 = dy[:-1].tolist()
        self.c2 = ((3.0 * d - 2.0 * dy[:-1] - dy[1:]) / h).tolist()
        self.c3 = ((dy[:-1] + dy[1:] - 2.0 * d) / (h * h)).tolist()
        self.last = len(self.c0) - 1

    def __call__(self, x: float) -> tuple[float, float]:
        k = min(max(bisect.bisect_right(self.t, x) - 1, 0), self.last)
        s = x - self.t[k]
        c1, c2, c3 = self.c1[k], self.c2[k], self.c3[k]
        return ((c3 * s + c2) * s + c1) * s + self.c0[k], (3.0 * c3 * s + 2.0 * c2) * s + c1


def _samples(values: ArrayLike, t: FloatArray, name: str) -> FloatArray:
    v = np.asarray(values, dtype=float)
    if v.ndim == 0:
        v = np.full(t.shape, float(v))
    if v.shape != t.shape:
        raise ValueError(f"{name}: samples must have the shape of time_s {t.shape}, got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{name} must be finite")
    return v


def _input_function(
    values: TimeFunction | ArrayLike,
    rate: TimeFunction | ArrayLike | None,
    t: FloatArray,
    name: str,
) -> Callable[[float], tuple[float, float]]:
    """u(t) → (u, du/dt) from a callable (optional rate callable) or samples on ``t``."""
    if callable(values):
        f = values
        if rate is None:
            span = float(t[-1] - t[0]) if t.size > 1 else 1.0
            delta = 1e-6 * max(span, 1e-3)

            def with_difference(x: float) -> tuple[float, float]:
                return float(f(x)), (float(f(x + delta)) - float(f(x - delta))) / (2.0 * delta)

            return with_difference
        if not callable(rate):
            raise ValueError(f"{name}: give the rate as a callable when the value is one")
        g = rate
        return lambda x: (float(f(x)), float(g(x)))
    v = _samples(values, t, name)
    if t.size < 2:
        c = float(v[0])
        return lambda x: (c, 0.0)
    if rate is None:
        dv = CubicSpline(t, v)(t, 1) if t.size >= 3 else np.full(t.shape, (v[1] - v[0]) / (t[1] - t[0]))
    elif callable(rate):
        dv = np.array([float(rate(float(x))) for x in t])
    else:
        dv = _samples(rate, t, f"{name} rate")
    return _Hermite(t, v, np.asarray(dv, dtype=float))


# ----------------------------------------------------------------------------------------------
# the model


def _zero(x: float) -> float:
    return 0.0


def _clip(u: float, limit: float | None) -> float:
    if limit is None:
        return u
    return limit if u > limit else (-limit if u < -limit else u)


def _smoothstep(x: float, width: float) -> float:
    """σ(x): 1 for x ≥ 0, 0 for x ≤ −width, C1 cubic in between (ideal step for width 0)."""
    if x >= 0.0:
        return 1.0
    if width <= 0.0 or x <= -width:
        return 0.0
    s = 1.0 + x / width
    return s * s * (3.0 - 2.0 * s)


def _gains(p: DirectEmaParams) -> tuple[float, float, float, float, float]:
    """(K_pI, K_iI, K_pω, K_iω, K_pφ), refusing unset gains."""
    gains = (
        p.current_kp_V_per_A,
        p.current_ki_V_per_As,
        p.speed_kp_As_per_rad,
        p.speed_ki_A_per_rad,
        p.position_kp_per_s,
    )
    names = ("current_kp_V_per_A", "current_ki_V_per_As", "speed_kp_As_per_rad",
             "speed_ki_A_per_rad", "position_kp_per_s")
    out = []
    for name, g in zip(names, gains, strict=True):
        if g is None:
            raise ValueError(f"DirectEmaParams.{name} is not set: call tuned() or give the gains")
        out.append(float(g))
    return out[0], out[1], out[2], out[3], out[4]


def _make_model(
    p: DirectEmaParams,
    reference: Callable[[float], tuple[float, float]],
    load: Callable[[float], tuple[float, float]],
) -> tuple[Callable[[float, Any], list[float]], Callable[[float, Any], tuple[float, ...]]]:
    """The right-hand side f(t, y) and the algebraic outputs g(t, y) of the closed loop."""
    kp_i, ki_i, kp_w, ki_w, kp_p = _gains(p)
    ki_p = p.position_ki_per_s2
    r, ind, k = p.resistance_ohm, p.inductance_H, p.torque_constant_Nm_per_A
    j_m, b, n, eta = p.inertia_kgm2, p.viscous_Nms_per_rad, p.gear_ratio, p.gear_efficiency
    j_s = p.surface_inertia_kgm2
    u_max, i_max, w_max = p.voltage_max_V, p.current_max_A, p.speed_max_rad_per_s
    f_v = 1.0 if p.velocity_feedforward else 0.0
    f_e = 1.0 if p.emf_feedforward else 0.0
    width = p.gear_switch_width_W
    c_span = 1.0 / eta - eta
    jn = j_m * n
    hat_den = jn + j_s / n

    def outputs(t: float, y: Any) -> tuple[float, ...]:
        i, phi, dphi, z_i, z_w, z_p = y[0], y[1], y[2], y[3], y[4], y[5]
        phi_ref, dphi_ref = reference(t)
        tau_load = load(t)[0]
        # position P(I) -> speed command (motor side)
        e_p = phi_ref - phi
        w_u = n * (kp_p * e_p + z_p + f_v * dphi_ref)
        w_cmd = _clip(w_u, w_max)
        dz_p = ki_p * (e_p + (w_cmd - w_u) / (n * kp_p))
        # speed PI -> current command
        omega = n * dphi
        e_w = w_cmd - omega
        i_u = kp_w * e_w + z_w
        i_cmd = _clip(i_u, i_max)
        dz_w = ki_w * (e_w + (i_cmd - i_u) / kp_w)
        # current PI -> voltage command
        e_i = i_cmd - i
        emf = k * omega
        u_u = kp_i * e_i + z_i + f_e * emf
        u = _clip(u_u, u_max)
        dz_i = ki_i * (e_i + (u - u_u) / kp_i)
        # plant
        di = (u - r * i - emf) / ind
        t_a = k * i - b * omega
        tau_hat = (j_s * t_a + jn * tau_load) / hat_den  # surface torque for c = 1, sign of τ_s
        sigma = _smoothstep(tau_hat * dphi, width)
        c = eta + c_span * sigma
        ddphi = (t_a - c * tau_load / n) / (jn + c * j_s / n)
        return di, dphi, ddphi, dz_i, dz_w, dz_p, u, i_cmd, w_cmd, sigma, phi_ref, dphi_ref, tau_load

    def rhs(t: float, y: Any) -> list[float]:
        return list(outputs(t, y)[:_N_STATES])

    return rhs, outputs


def _tracking_state(
    p: DirectEmaParams,
    reference: Callable[[float], tuple[float, float]],
    load: Callable[[float], tuple[float, float]],
    t0: float,
    span: float,
) -> list[float]:
    """Initial state on the reference: φ = φ_ref, φ̇ = φ̇_ref, I as the inverse model, dI/dt = 0.

    The surface acceleration φ̈_ref(t0) is a forward difference of the reference rate; the current
    is the inverse model's τ_m/k for that motion; the integrators are loaded so that every error
    is zero and the commands equal the state (I* = I, U = R·I + k·ω_m).
    """
    phi0, dphi0 = reference(t0)
    delta = 1e-6 * max(span, 1e-3)
    ddphi0 = (reference(t0 + delta)[1] - dphi0) / delta
    tau_load = load(t0)[0]
    n, eta = p.gear_ratio, p.gear_efficiency
    tau_s = p.surface_inertia_kgm2 * ddphi0 + tau_load
    tau_g = tau_s / (n * eta) if tau_s * dphi0 >= 0.0 else tau_s * eta / n
    tau_m = p.inertia_kgm2 * n * ddphi0 + p.viscous_Nms_per_rad * n * dphi0 + tau_g
    i0 = tau_m / p.torque_constant_Nm_per_A
    omega0 = n * dphi0
    f_v = 1.0 if p.velocity_feedforward else 0.0
    f_e = 1.0 if p.emf_feedforward else 0.0
    e_w = n * f_v * dphi0 - omega0
    z_w = i0 - _gains(p)[2] * e_w
    emf = p.torque_constant_Nm_per_A * omega0
    z_i = p.resistance_ohm * i0 + emf - f_e * emf
    return [i0, phi0, dphi0, z_i, z_w, 0.0]


def simulate_direct_ema(
    params: DirectEmaParams,
    time_s: ArrayLike,
    position_ref_rad: TimeFunction | ArrayLike,
    hinge_moment_Nm: TimeFunction | ArrayLike,
    *,
    position_ref_rate_rad_per_s: TimeFunction | ArrayLike | None = None,
    initial: Literal["tracking", "rest"] | ArrayLike = "tracking",
    method: str = "LSODA",
    rtol: float = 1e-6,
    atol: float | ArrayLike | None = None,
    max_step_s: float | None = None,
) -> DirectEmaResult:
    """Simulate the direct EMA and its cascaded controller following a position reference.

    Integrates, with :func:`scipy.integrate.solve_ivp`, the states
    y = (I, φ, φ̇, z_I, z_ω, z_φ) of (module docstring for the full equations)::

        L·dI/dt = U − R·I − k·N·φ̇
        φ̈ = (k·I − b·N·φ̇ − c·τ_load/N) / (J_m·N + c·J_s/N),   c = η_g + (1/η_g − η_g)·σ
        U = clip(K_pI·(I* − I) + z_I + k·N·φ̇, ±U_max)
        I* = clip(K_pω·(ω* − N·φ̇) + z_ω, ±I_max)
        ω* = N·(K_pφ·(φ_ref − φ) + z_φ + φ̇_ref)

    and returns the histories on ``time_s`` with P_m = U·I and P_in = P_m/η_pe (P_m ≥ 0).

    Parameters
    ----------
    params : DirectEmaParams
        Plant, limits and gains (see :meth:`DirectEmaParams.tuned`).
    time_s : array_like, 1-D
        Output grid [s], strictly increasing; the simulation runs from ``time_s[0]`` to
        ``time_s[-1]``.
    position_ref_rad : callable or array_like
        φ_ref: a function of t [s] → rad, or samples on ``time_s`` (interpolated by a cubic
        Hermite through the samples and their rates: the not-a-knot cubic spline when no rate
        is given).
    hinge_moment_Nm : callable or array_like
        τ_load(t), the hinge moment the actuator must supply [N·m], as a function or samples.
    position_ref_rate_rad_per_s : callable or array_like, optional
        φ̇_ref for the velocity feed-forward and the initial state (e.g. ``SignalValue.d1``).
        Default: the spline's derivative for samples, a central difference for a callable.
    initial : {"tracking", "rest"} or array_like, optional
        ``"tracking"`` (default): on the reference at t0 with the current the motion needs and the
        integrators loaded (no start-up transient); ``"rest"``: φ = φ_ref(t0), everything else 0;
        or the 6 states (I, φ, φ̇, z_I, z_ω, z_φ) in A, rad, rad/s, V, A, rad/s.
    method : str, optional
        ``solve_ivp`` method (default ``"LSODA"``; the current loop is fast, so use a stiff one:
        ``"LSODA"``, ``"Radau"`` or ``"BDF"``).
    rtol : float, optional
        Relative tolerance (default 1e-6).
    atol : float or array_like, optional
        Absolute tolerance per state; default rtol·(10 A, 0.01 rad, 0.1 rad/s, 10 V, 10 A,
        0.1 rad/s).
    max_step_s : float, optional
        Largest integrator step [s]; default the smallest step of ``time_s`` (so that no sample
        of a sampled input is stepped over).

    Returns
    -------
    DirectEmaResult
        Histories on ``time_s``.

    Raises
    ------
    ValueError
        Bad grid, samples or parameters, gains not set.
    RuntimeError
        If the integrator fails.
    """
    t = checked_grid(time_s, min_points=2)
    reference = _input_function(position_ref_rad, position_ref_rate_rad_per_s, t, "position_ref_rad")
    # the hinge moment's rate is never used: give callables a dummy one (no differencing)
    load = _input_function(
        hinge_moment_Nm, _zero if callable(hinge_moment_Nm) else None, t, "hinge_moment_Nm"
    )
    rhs, outputs = _make_model(params, reference, load)

    t0, t1 = float(t[0]), float(t[-1])
    if isinstance(initial, str):
        if initial == "tracking":
            y0 = _tracking_state(params, reference, load, t0, t1 - t0)
        elif initial == "rest":
            y0 = [0.0, reference(t0)[0], 0.0, 0.0, 0.0, 0.0]
        else:
            raise ValueError(f"initial must be 'tracking', 'rest' or 6 states, got {initial!r}")
    else:
        y0 = [float(v) for v in np.asarray(initial, dtype=float).ravel()]
        if len(y0) != _N_STATES:
            raise ValueError(f"initial: expected {_N_STATES} states, got {len(y0)}")
    if atol is None:
        atol = rtol * np.array([10.0, 0.01, 0.1, 10.0, 10.0, 0.1])
    max_step = float(np.min(np.diff(t))) if max_step_s is None else float(max_step_s)

    sol = solve_ivp(
        rhs, (t0, t1), y0, method=method, t_eval=t, rtol=rtol, atol=atol, max_step=max_step
    )
    if not sol.success:
        raise RuntimeError(f"direct EMA integration failed at t = {sol.t[-1]:g} s: {sol.message}")

    y = sol.y
    alg = np.array([outputs(float(tk), y[:, j]) for j, tk in enumerate(sol.t)]).T
    di, _, ddphi, _, _, _, u, i_cmd, w_cmd, sigma, phi_ref, dphi_ref, tau_load = alg
    current = y[_I]
    p_m = u * current
    input_W, dissipated_W = ema_electronics(p_m, params.electronics_efficiency, params.regeneration)
    return DirectEmaResult(
        time_s=t.copy(),
        position_ref_rad=phi_ref,
        rate_ref_rad_per_s=dphi_ref,
        hinge_moment_Nm=tau_load,
        position_rad=y[_PHI].copy(),
        rate_rad_per_s=y[_DPHI].copy(),
        acceleration_rad_per_s2=ddphi,
        motor_speed_rad_per_s=params.gear_ratio * y[_DPHI],
        current_A=current.copy(),
        current_rate_A_per_s=di,
        voltage_V=u,
        current_command_A=i_cmd,
        speed_command_rad_per_s=w_cmd,
        gear_driving=sigma,
        motor_power_W=p_m,
        input_power_W=input_W,
        dissipated_W=dissipated_W,
        tracking_error_rad=y[_PHI] - phi_ref,
        nfev=int(sol.nfev),
    )
