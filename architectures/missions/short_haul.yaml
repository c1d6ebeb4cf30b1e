format: powergraph-mission/1
description: >
  A320-class short-haul flight of 2 h 12 min: taxi, take-off, climb to FL350 (10 668 m) at
  M 0.78, one hour of cruise, descent, approach, landing and taxi. Durations and speeds are
  typical of the class (engineering estimate, not a specific flight).
phases:
  - {name: taxi_out, duration_s: 600, altitude_m: 0, mach: 0.02}
  - {name: takeoff, duration_s: 60, altitude_m: [0, 300], mach: [0.0, 0.25]}
  - {name: climb, duration_s: 1500, altitude_m: [300, 10668], mach: [0.3, 0.78]}
  - {name: cruise, duration_s: 3600, altitude_m: 10668, mach: 0.78}
  - {name: descent, duration_s: 1500, altitude_m: [10668, 900], mach: [0.78, 0.3]}
  - {name: approach, duration_s: 300, altitude_m: [900, 0], mach: [0.3, 0.2]}
  - {name: landing, duration_s: 60, altitude_m: 0, mach: [0.2, 0.02]}
  - {name: taxi_in, duration_s: 300, altitude_m: 0, mach: 0.02}
