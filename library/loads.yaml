format: powergraph-library/1
description: >
  Generic electrical consumers. Their profiles depend on the mission, so the architecture gives
  them (`profile: {power_W: ...}` or `profile: {current_A: ...}`).
presets:
  electrical_load:
    type: load
    description: a generic electrical consumer; give its profile in the architecture
    uncertainty: {alpha: {dist: normal, mean: 1.0, std: 0.05}}
    references:
      uncertainty: >
        engineering estimate: an electrical-load analysis figure, +/-10 % (2 sigma) on the
        current; no offset (switched loads)
