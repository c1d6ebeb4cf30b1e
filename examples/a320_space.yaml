# Design space of the A320-size aircraft (architectures/a320_conventional.yaml): flight-control
# actuator class per surface group, bleed or electric packs, generator rating; no limit violated,
# every rating kept 10 % above its 1 s peak; objectives: fuel for the systems and their mass.
# Run: powergraph optimize examples/a320_space.yaml --workers 2 --out optimize_a320
# (or python examples/optimize_a320.py, which also draws docs/images/optimize_a320.png).
format: powergraph-design-space/1
name: A320 actuators, packs and generators
architecture: ../architectures/a320_conventional.yaml
set:
  time.step_s: 2.0   # a coarse grid: a design solves in about a second (0.1 s in the aircraft file)
variables:
  ailerons:
    description: both ailerons on servo controls (hydraulic), EHAs or EMAs (the AC buses)
    choices:
      servo: {}
      eha:
        nodes.primary_fcs.aileron_left: {type: a320e_aileron_eha, from: ac_bus_1, profile: {
          position_rad: {flight_controls: {seed: 11}}, hinge_moment_Nm: {flight_controls: {seed: 11}}}}
        nodes.primary_fcs.aileron_right: {type: a320e_aileron_eha, from: ac_bus_2, profile: {
          position_rad: {flight_controls: {seed: 11, scale: -1}},
          hinge_moment_Nm: {flight_controls: {seed: 11, scale: -1}}}}
      ema:
        nodes.primary_fcs.aileron_left: {type: a320e_aileron_ema, from: ac_bus_1, profile: {
          position_rad: {flight_controls: {seed: 11}}, hinge_moment_Nm: {flight_controls: {seed: 11}}}}
        nodes.primary_fcs.aileron_right: {type: a320e_aileron_ema, from: ac_bus_2, profile: {
          position_rad: {flight_controls: {seed: 11, scale: -1}},
          hinge_moment_Nm: {flight_controls: {seed: 11, scale: -1}}}}
  elevators:
    description: both elevators on servo controls or EMAs
    choices:
      servo: {}
      ema:
        nodes.primary_fcs.elevator_left: {type: a320e_elevator_ema, from: ac_bus_1, profile: {
          position_rad: {flight_controls: {seed: 12}}, hinge_moment_Nm: {flight_controls: {seed: 12}}}}
        nodes.primary_fcs.elevator_right: {type: a320e_elevator_ema, from: ac_bus_2, profile: {
          position_rad: {flight_controls: {seed: 12}}, hinge_moment_Nm: {flight_controls: {seed: 12}}}}
  spoilers:
    description: the ten spoiler panels on servo controls or EMAs (the system instance exchanged)
    choices:
      servo: {}
      ema:
        nodes.spoilers.system: spoilers_electric
        nodes.spoilers.inputs: {supply_a: dc_bus_1, supply_b: dc_ess_bus, supply_c: dc_bus_2}
  packs:
    description: two bleed-air packs, or two electric cabin-air compressors, each behind
      an ATRU on its AC bus
    choices:
      bleed: {}
      electric:
        nodes.pack_atru_1: {type: atru_787, from: ac_bus_1}
        nodes.pack_atru_2: {type: atru_787, from: ac_bus_2}
        nodes.pack_1: {type: cabin_air_compressor_787, from: pack_atru_1, ram_air_kg_per_s: 0.35,
                       profile: {mass_flow_kg_per_s: 0.6}}
        nodes.pack_2: {type: cabin_air_compressor_787, from: pack_atru_2, ram_air_kg_per_s: 0.35,
                       profile: {mass_flow_kg_per_s: 0.6}}
  generators:
    description: >
      both IDGs at one rating; mass from the generator mass model (library/mass_models.yaml:
      18 kg + 0.30 kg/kW)
    choices:
      90kVA: {nodes.gen_1.generator.rating_W: 90000, nodes.gen_1.generator.mass_kg: 45.0,
              nodes.gen_2.generator.rating_W: 90000, nodes.gen_2.generator.mass_kg: 45.0}
      150kVA: {nodes.gen_1.generator.rating_W: 150000, nodes.gen_1.generator.mass_kg: 63.0,
               nodes.gen_2.generator.rating_W: 150000, nodes.gen_2.generator.mass_kg: 63.0}
      250kVA: {nodes.gen_1.generator.rating_W: 250000, nodes.gen_1.generator.mass_kg: 93.0,
               nodes.gen_2.generator.rating_W: 250000, nodes.gen_2.generator.mass_kg: 93.0}
objectives:
  - {name: fuel_kg, fuel_kg: total}
  - {name: system_mass_kg, system_mass_kg: true}
constraints:
  - {no_violations: true}
algorithm: {generations: 6, population: 12, seed: 1}
