# Shared base of the three aircraft architectures (a320_conventional, more_electric,
# all_electric): the mission, the time grid and the sources that all three have in common.
# The architectures name it with `extends: common/short_haul.yaml` and add or replace nodes.
format: powergraph/1
name: short-haul base
description: >
  The short-haul mission (missions/short_haul.yaml: 2 h 12 min, FL350 cruise at M 0.78), a 0.1 s
  grid, two CFM56-class engines with phase-dependent offtake sensitivities and bleed ports, and an
  APS3200-class APU running on the ground (taxi-out and taxi-in) only.
time: {start_s: 0, step_s: 0.1}
mission: ../missions/short_haul.yaml
aircraft:
  description: >
    A320-class airframe: lift-to-drag ratio by phase, pricing the systems' mass (Breguet,
    exponential) and, with the engines' TSFC, their ram drag (fuel_penalty_kg)
  lift_to_drag:
    phase: {taxi_out: 0, takeoff: 9, climb: 15, cruise: 17, descent: 16, approach: 10, landing: 8,
            taxi_in: 0}
    transition_s: 60
  references:
    lift_to_drag: >
      engineering estimate: cruise L/D about 17 for the A320 class (the value of the Scholz et al.
      fuel-penalty example, shared/REFERENCES.md: about 0.06 kg of fuel per kg of system mass on
      a 2.2 h flight); lower in climb and descent, about 8-10 with slats and flaps out; 0 on the
      ground (no mass penalty while taxiing: rolling friction is neglected)
nodes:
  engine_1: &cfm56
    type: cfm56_cruise
    description: >
      CFM56-5B-class turbofan. Offtake sensitivities: the pyCycle cruise figures (cfm56_cruise)
      in cruise, the sea-level ones (cfm56_sea_level) on the ground, in take-off, approach and
      landing, their mean in climb and descent, blended over 120 s around each phase change.
      HP spool speed (for the pump pads) and bleed-port conditions by phase.
    shaft_sfc_kg_per_kWh: {phase: {climb: 0.155, cruise: 0.14, descent: 0.155}, default: 0.17,
                           transition_s: 120}
    bleed_fuel_ratio: {phase: {climb: 0.01875, cruise: 0.0194, descent: 0.01875}, default: 0.0181,
                       transition_s: 120}
    tsfc_kg_per_N_s:
      phase: {taxi_out: 1.0e-5, takeoff: 1.05e-5, climb: 1.5e-5, cruise: 1.7e-5, descent: 1.6e-5,
              approach: 1.25e-5, landing: 1.2e-5, taxi_in: 1.0e-5}
      transition_s: 20
    speed_rad_per_s:
      phase: {taxi_out: 908, takeoff: 1484, climb: 1438, cruise: 1363, descent: 1090,
              approach: 1241, landing: 1150, taxi_in: 908}
      transition_s: 20
    bleed_pressure_Pa:
      phase: {taxi_out: 3.2e5, takeoff: 1.0e6, climb: 7.0e5, cruise: 3.5e5, descent: 2.6e5,
              approach: 3.0e5, landing: 3.0e5, taxi_in: 3.2e5}
      transition_s: 20
    bleed_temperature_K:
      phase: {taxi_out: 430, takeoff: 720, climb: 650, cruise: 560, descent: 470, approach: 500,
              landing: 480, taxi_in: 430}
      transition_s: 20
    references:
      shaft_sfc_kg_per_kWh: >
        pyCycle high_bypass_turbofan off-design: 0.14 kg/kWh at 35 kft M 0.8, 0.17 kg/kWh at sea
        level M 0.25 (shared/REFERENCES.md; library/engines.yaml); the ground-idle value is
        taken as the sea-level one (engineering estimate: idle is likely worse)
      bleed_fuel_ratio: >
        pyCycle high_bypass_turbofan: 70 kg/h per kg/s in cruise (0.0194), 65 kg/h per kg/s at
        sea level (0.0181) (shared/REFERENCES.md; library/engines.yaml)
      speed_rad_per_s: >
        engineering estimate: CFM56-5B 100 % N2 = 14 460 rpm = 1 514 rad/s; about 60 % at ground
        idle, 98 % at take-off, 95 % in climb, 90 % in cruise, 72 % in the idle descent
      bleed_pressure_Pa: >
        engineering estimate of the intermediate-pressure (5th stage) bleed port, the HP port at
        low power; the pressure-regulating valve limits it to 2.8 bar
      bleed_temperature_K: engineering estimate, at the same ports
      tsfc_kg_per_N_s: >
        cruise 1.7e-5 kg/(N s) = 0.6 lb/(lbf h), the upper end of the CFM56-class 1.6-1.7e-5 of
        shared/REFERENCES.md (Scholz et al.; 0.0626 kg/(N h) = 1.74e-5 in the AST 2013 paper); the
        other phases are engineering estimates (TSFC falls with flight Mach and altitude: about
        1.0e-5 kg/(N s) static at sea level for a CFM56-5B)
  engine_2: *cfm56
  apu:
    type: aps3200_class
    description: APS3200-class APU, running in the taxi-out and the taxi-in (hot day at the gate)
    running: {phase: {taxi_out: 1, taxi_in: 1}, default: 0}
