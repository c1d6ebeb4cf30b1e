format: powergraph-library/1
description: >
  Generic electrical consumers. Their profiles depend on the mission, so the architecture gives
  them (`profile: {power_W: ...}` or `profile: {current_A: ...}`).
presets:
  electrical_load:
    type: load
    description: a generic electrical consumer; give its profile in the architecture
