"""Generate ``aileron_profile.csv``: a 50 s aileron history for the EMA demo (paper section 4).

Deterministic (fixed seed), 100 Hz, columns ``time_s, position_rad, hinge_moment_Nm``:

- position: three roll manoeuvres (raised-cosine transitions of 1 s: +10° for 4 s at 5 s,
  −15° for 5 s at 17 s, +8° for 3 s at 34 s), small turbulence corrections (sum of sines of
  0.3°–0.8° at 0.25–1.7 Hz) and ±0.05° of measurement noise. Travel stays within the A320's
  ±25° (shared/REFERENCES.md).
- hinge moment the actuator must supply: an aerodynamic spring K_h·φ (K_h = 4 000 N·m/rad, an
  engineering estimate for a transport-aircraft aileron in cruise) plus 150 N·m of bias (droop
  and mass) and ±40 N·m of gust noise.

The noise makes the raw history rough on purpose: ``ema_demo.yaml`` smooths both columns with the
critically damped filter (cutoff 4 Hz), which gives the inverse model its two derivatives.
Run ``python architectures/data/make_aileron_profile.py`` to regenerate the file.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

SEED = 20261212
RATE_HZ = 100
DURATION_S = 50.0


def smooth_step(t: np.ndarray, start_s: float, rise_s: float) -> np.ndarray:
    """0 before start, 1 after start + rise, raised cosine in between."""
    x = np.clip((t - start_s) / rise_s, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(np.pi * x)


def pulse(t: np.ndarray, start_s: float, hold_s: float, rise_s: float = 1.0) -> np.ndarray:
    return smooth_step(t, start_s, rise_s) - smooth_step(t, start_s + rise_s + hold_s, rise_s)


def profile() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(SEED)
    t = np.arange(0, int(DURATION_S * RATE_HZ) + 1) / RATE_HZ
    deg = np.pi / 180
    manoeuvres = 10 * pulse(t, 5, 4) - 15 * pulse(t, 17, 5) + 8 * pulse(t, 34, 3)
    turbulence = (0.8 * np.sin(2 * np.pi * 0.25 * t + 0.3) + 0.5 * np.sin(2 * np.pi * 0.7 * t + 1.1)
                  + 0.3 * np.sin(2 * np.pi * 1.7 * t + 2.0))
    position = (manoeuvres + turbulence + rng.uniform(-0.05, 0.05, t.size)) * deg
    hinge = 4000.0 * position + 150.0 + rng.uniform(-40, 40, t.size)
    return t, position, hinge


def main() -> None:
    t, position, hinge = profile()
    out = Path(__file__).with_name("aileron_profile.csv")
    header = "time_s,position_rad,hinge_moment_Nm"
    np.savetxt(out, np.column_stack([t, position, hinge]), delimiter=",", header=header,
               comments="", fmt=["%.2f", "%.7f", "%.3f"])
    print(f"wrote {out} ({t.size} rows)")


if __name__ == "__main__":
    main()
