format: powergraph-library/1
description: >
  Auxiliary power units: a gas turbine with a generator pad and a load compressor for bleed air,
  burning its own fuel (a base flow while running plus load-dependent parts).
presets:
  aps3200_class:
    type: apu
    description: >
      APS 3200-class APU of an A320-class airliner (sea-level ISA figures): 400 Hz generator pad
      and a load compressor of pressure ratio about 3.5
    shaft_sfc_kg_per_kWh: 0.45
    bleed_fuel_ratio: 0.0195
    base_fuel_kg_per_s: 0.02
    speed_rad_per_s: 1256.6
    bleed_pressure_Pa: 355000
    bleed_temperature_K: 443
    references:
      shaft_sfc_kg_per_kWh: >
        engineering estimate: marginal thermal efficiency about 18.6 % with a fuel heating value of
        43 MJ/kg, 3.6 / (0.186 * 43) = 0.45 kg/kWh (derived)
      bleed_fuel_ratio: >
        derived engineering estimate: load-compressor work c_p * T0 * (pi^((gamma-1)/gamma) - 1) /
        eta_c = 155.7 kJ/kg (pi 3.5, eta_c 0.8, T0 288.15 K) at 0.45 kg/kWh gives 0.0195 kg of
        fuel per kg of bleed (70 kg/h per kg/s)
      base_fuel_kg_per_s: engineering estimate (about 70 kg/h running unloaded)
      speed_rad_per_s: 4-pole 400 Hz generator at 12 000 rpm = 1256.6 rad/s
      bleed_pressure_Pa: derived engineering estimate (pressure ratio 3.5 times 101 325 Pa)
      bleed_temperature_K: >
        derived engineering estimate: T0 * (1 + (pi^((gamma-1)/gamma) - 1) / eta_c) with pi 3.5,
        eta_c 0.8, T0 288.15 K gives 443 K
