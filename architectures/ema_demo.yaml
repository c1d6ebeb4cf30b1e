# The example of the paper's section 4: an electro-mechanical aileron actuator fed from a DC bus,
# its generator and the engine. The aileron history (angle and hinge moment) is measured-like and
# rough; the filter makes it twice differentiable for the inverse model.
format: powergraph/1
name: EMA demo
description: engine -> 270 VDC generator -> DC bus -> aileron EMA, 50 s, peak window T = 1 s
time: {start_s: 0, stop_s: 50, step_s: 0.01}
uncertain: false
nodes:
  engine:
    type: cfm56_cruise
  gen:
    type: dc_generator_270v
    from: engine
  bus:
    type: dc_bus
    from: gen
  aileron:
    type: aileron_ema
    from: bus
    profile:
      position_rad:
        csv: data/aileron_profile.csv
        column: position_rad
        filter: {cutoff_Hz: 4}
      hinge_moment_Nm:
        csv: data/aileron_profile.csv
        column: hinge_moment_Nm
        filter: {cutoff_Hz: 4}
    uncertainty:
      alpha: {dist: normal, mean: 1.0, std: 0.05}
      delta: {dist: uniform, low: -0.5, high: 0.5}
