format: powergraph-library/1
description: Mechanical power transmission.
presets:
  accessory_gearbox:
    type: gearbox
    description: >
      Engine accessory gearbox drive to one accessory (generator or pump): speed ratio from the
      HP spool to the accessory pad, spur-gear mesh and bearing losses
    ratio: 0.5
    losses: {fixed_W: 300, proportional: 0.015}
    uncertainty: {loss: {dist: truncnormal, mean: 1.0, std: 0.15, low: 0.5, high: 1.5}}
    references:
      ratio: engineering estimate (HP spool ~ 14 000 rpm, generator pad ~ 24 000 rpm)
      losses: engineering estimate (windage/churning no-load loss and about 98.5 % mesh efficiency)
      uncertainty: >
        engineering estimate: gear mesh, bearing and churning losses vary with oil
        temperature and wear, +/-30 % (2 sigma, sigma 15 %)
