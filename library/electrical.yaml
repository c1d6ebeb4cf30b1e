format: powergraph-library/1
description: Generators, converters and buses.
presets:
  idg_90kva:
    type: generator
    description: A320-family integrated drive generator, 115 VAC 400 Hz three-phase, 90 kVA
    kind: ac
    voltage_V: 115
    frequency_Hz: 400
    rating_W: 90000
    efficiency:
      map:
        load_fraction: [0.1, 0.25, 0.5, 0.75, 1.0]
        efficiency: [0.55, 0.7, 0.78, 0.8, 0.8]
    references:
      voltage_V: A320 family type training material (115/200 VAC 400 Hz; shared/REFERENCES.md)
      frequency_Hz: A320 family type training material (115/200 VAC 400 Hz; shared/REFERENCES.md)
      rating_W: >
        A320 family type training material: IDGs 90 kVA each (shared/REFERENCES.md); taken as
        90 kW at unity power factor.
      efficiency: >
        Engineering estimate, not a published map: constant-speed drive plus wound-field
        generator, efficiency falling at part load from no-load losses.
  dc_generator_270v:
    type: generator
    description: 270 VDC generator (more-electric, e.g. with an active rectifier)
    kind: dc
    voltage_V: 270
    rating_W: 40000
    efficiency: 0.9
    references:
      voltage_V: 787 distribution includes +/-270 VDC (Sinnett 2007; shared/REFERENCES.md)
      rating_W: engineering estimate for a demonstrator channel
      efficiency: engineering estimate (generator and rectifier)
  tru_200a:
    type: converter
    description: transformer-rectifier unit, 115 VAC to 28 VDC, 200 A
    input: ac
    output: dc
    voltage_V: 28
    rating_W: 5600
    losses: {fixed_W: 150, proportional: 0.08}
    references:
      rating_W: A320 family type training material, three TRs of 200 A (shared/REFERENCES.md); 28 V x 200 A
      losses: engineering estimate (no-load magnetising loss and rectifier conduction loss)
  dc_bus:
    type: bus
    description: DC distribution bus, lossless (cables modelled separately)
