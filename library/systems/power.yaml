format: powergraph-library/1
description: >
  Power-generation systems on an engine's accessory gearbox: electrical generation channels,
  engine-driven hydraulic pumps and the engine bleed-air system. Each has one input port,
  `engine`; the architecture draws from the last node (the generator's feeder cable, the pump,
  the bleed duct) by its qualified name, e.g. `from: gen_1.feeder`. Swap the machine with
  `replace:`, e.g. `replace: {vfsg_250kva: hvdc_starter_generator, b787_feeder_cable:
  hvdc_feeder_cable}` turns the 787-style 235 VAC pair into a +/-270 VDC pair.
systems:
  engine_generator:
    description: >
      One generator on its accessory-gearbox pad with its feeder cable to the AC bus; by default
      the A320 integrated drive generator (115 VAC 400 Hz, 90 kVA)
    inputs: [engine]
    nodes:
      drive: {type: accessory_gearbox, from: engine}
      generator: {type: idg_90kva, from: drive}
      feeder: {type: ac_feeder_cable_awg0, from: generator}

  generator_pair:
    description: >
      Two generators on one engine, each on its own pad with its feeder; by default the 787
      variable-frequency starter-generators (235 VAC, 250 kVA each)
    inputs: [engine]
    nodes:
      drive_1: {type: accessory_gearbox, from: engine}
      generator_1: {type: vfsg_250kva, from: drive_1}
      feeder_1: {type: b787_feeder_cable, from: generator_1}
      drive_2: {type: accessory_gearbox, from: engine}
      generator_2: {type: vfsg_250kva, from: drive_2}
      feeder_2: {type: b787_feeder_cable, from: generator_2}

  engine_driven_pump:
    description: An engine-driven hydraulic pump on its pad; by default the 3000 psi 767-class pump
    inputs: [engine]
    nodes:
      drive: {type: a320_pump_drive, from: engine}
      pump: {type: b767_edp, from: drive}

  bleed_air:
    description: >
      One engine's bleed-air system: precooler (regulating about 200 degC), pressure-regulating
      valve and duct to the packs and the wing anti-ice
    inputs: [engine]
    nodes:
      precooler: {type: a320_precooler, from: engine}
      prv: {type: a320_prv, from: precooler}
      duct: {type: bleed_duct, from: prv}
