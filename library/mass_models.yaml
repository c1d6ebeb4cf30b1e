format: powergraph-mass-models/1
description: >
  Mass of a component from its rating, by component class, for `powergraph size` and the mass
  penalty (aircraft: lift_to_drag). Each class says which node types it applies to, what its
  rating is (rating_W: output power; shaft_power_W: a compressor's shaft power; input_W: the
  electrical power an actuator's motor and drive take; energy_Wh: a battery's stored energy;
  conductor: a cable's copper), the sizing rules (the rating covers the peak of the moving
  average over window_s divided by overload, the largest over the rules, times 1 + margin) and
  the mass law m = fixed_kg + kg_per_kW·rating (or per Wh, per m and mm²). The figures are
  class averages with a stated uncertainty: components of one class differ by ±30 % and more
  (technology, cooling, integration); give a component's own mass_kg where it is known.
classes:
  generator:
    types: [generator]
    rating: rating_W
    rules:
      - {window_s: 1800, overload: 1.0}
      - {window_s: 300, overload: 1.5}
      - {window_s: 5, overload: 2.0}
    fixed_kg: 18
    kg_per_kW: 0.30
    uncertainty: 0.3
    references:
      rules: >
        aircraft generators: 150 % for 5 min and 200 % for 5 s overload ratings (shared/REFERENCES.md);
        the continuous rating is taken over 30 min (engineering estimate: the thermal time
        constant of an oil-cooled machine is several minutes)
      fixed_kg: >
        engineering estimate, fitted to two trade-press orders of magnitude (not verified
        figures): an A320 90 kVA IDG with its constant-speed drive about 45 kg dry, a 787 250 kVA
        VFSG about 93 kg; 2-3 kW/kg, within the 1.5-3 kW/kg quoted for wound-field aircraft
        generators (e.g. Madonna, Giangrande, Galea, "Electrical power generation in aircraft:
        review, challenges and opportunities", IEEE Trans. Transp. Electrification 4(3), 2018)
      kg_per_kW: same fit as fixed_kg
  converter:
    types: [converter]
    rating: rating_W
    rules:
      - {window_s: 300, overload: 1.0}
      - {window_s: 5, overload: 1.25}
    fixed_kg: 5
    kg_per_kW: 0.37
    uncertainty: 0.35
    references:
      rules: >
        engineering estimate: power electronics and rectifier diodes have little thermal
        inertia (a short overload of 125 %, minutes-long continuous rating)
      fixed_kg: >
        engineering estimate fitted to a 200 A 28 VDC TRU of about 7 kg (about 0.8 kW/kg) and a
        150 kW ATRU of about 60 kg (2.5 kW/kg, 18-pulse autotransformer); passive rectifier
        units of 1-3 kW/kg (Madonna et al. 2018, as above)
      kg_per_kW: same fit as fixed_kg
  hydraulic_pump:
    types: [engine_pump]
    rating: rating_W
    rules:
      - {window_s: 1, overload: 1.0}
    fixed_kg: 3
    kg_per_kW: 0.3
    uncertainty: 0.35
    references:
      rules: engineering estimate (a pump's rated delivery covers its largest flow demand)
      fixed_kg: >
        engineering estimate: a 3000 psi engine-driven pump of 37 gpm (48 kW hydraulic,
        shared/REFERENCES.md) weighs 15-20 kg
      kg_per_kW: same estimate as fixed_kg
  motor_pump:
    types: [motor_pump]
    rating: rating_W
    rules:
      - {window_s: 1, overload: 1.0}
    fixed_kg: 6
    kg_per_kW: 1.6
    uncertainty: 0.35
    references:
      rules: engineering estimate (rated delivery covers the largest demand)
      fixed_kg: >
        engineering estimate: a 7 gpm 3000 psi AC motor pump (9 kW hydraulic, shared/REFERENCES.md)
        with its motor weighs about 20 kg (the motor dominates)
      kg_per_kW: same estimate as fixed_kg
  compressor:
    types: [ecs_compressor]
    rating: shaft_power_W
    rules:
      - {window_s: 60, overload: 1.0}
    fixed_kg: 40
    kg_per_kW: 1.2
    uncertainty: 0.35
    references:
      rules: engineering estimate (continuous duty)
      fixed_kg: >
        engineering estimate: an electric cabin-air compressor with its motor and motor
        controller of the order of 100-120 kg (the INTERFACE.md example gives 120 kg) for
        50-70 kW of shaft power; motor + controller at 1.5-2 kW/kg, a centrifugal stage with its
        volute, ducts and check valve
      kg_per_kW: same estimate as fixed_kg
  actuator_drive:
    types: [ema, thermal_ema, eha]
    rating: input_W
    rules:
      - {window_s: 1, overload: 1.0}
    fixed_kg: 4
    kg_per_kW: 1.0
    uncertainty: 0.5
    references:
      rules: "engineering estimate (peak over a second, the short-time rating of motor and drive)"
      fixed_kg: >
        engineering estimate for the motor and its power electronics only (about 1 kW/kg with
        the drive); the screw, gear and housing scale with force and stroke, not power: give the
        actuator's mass_kg where known
      kg_per_kW: same estimate as fixed_kg
  cable:
    types: [cable]
    rating: conductor
    copper_density_kg_per_m3: 8960
    copper_resistivity_ohm_m: 1.72e-8
    insulation_factor: 1.3
    uncertainty: 0.3
    references:
      copper_density_kg_per_m3: annealed copper, 8 960 kg/m³ (standard value)
      copper_resistivity_ohm_m: annealed copper at 20 °C, 1.72e-8 Ω·m (standard value)
      insulation_factor: >
        engineering estimate: insulation, tinning and shielding add about 30 % to the copper mass
        of stranded aircraft wire; the cross-section is A = ρ/R' from the cable's resistance per
        metre, one conductor per phase (DC: length_m is the conductor path)
  battery:
    types: [battery]
    rating: energy_Wh
    kg_per_Wh: 0.0083
    fixed_kg: 0
    uncertainty: 0.3
    references:
      kg_per_Wh: >
        engineering estimate: aircraft Li-ion packs at about 120 Wh/kg at pack level (cells at
        200-250 Wh/kg, about half for the case, management and containment); Ni-Cd about 30 Wh/kg
        (give such a battery its own mass_kg)
      fixed_kg: engineering estimate
