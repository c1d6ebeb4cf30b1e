format: powergraph-library/1
description: Electrical energy storage.
presets:
  ni_cd_23ah:
    type: battery
    description: aircraft main battery, 24 V nominal Ni-Cd, 23 A h, behind a 28 VDC interface
    voltage_V: 28
    capacity_Ah: 23
    open_circuit_voltage_V:
      soc: [0.0, 0.1, 0.5, 0.9, 1.0]
      voltage_V: [20.0, 23.5, 25.0, 26.0, 27.5]
    resistance_ohm: 0.03
    soc_initial: 1.0
    soc_min: 0.2
    references:
      capacity_Ah: A320 family main batteries, 2 x 23 A h (type training material)
      open_circuit_voltage_V: engineering estimate of a 20-cell Ni-Cd discharge curve
      resistance_ohm: engineering estimate
      soc_min: engineering choice (reserve kept for emergency use)
      voltage_V: "28 VDC network of the A320 family (shared/REFERENCES.md)"
      soc_initial: "modelling choice, not a literature figure (charged before the flight)"
