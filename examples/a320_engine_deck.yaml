# The A320 conventional architecture with its engines' offtake sensitivities taken from the
# pyCycle engine deck (library/engine_decks/cfm56_pycycle.yaml) at the mission's altitude and
# Mach and the net thrust per engine below, instead of the base's values per phase.
# Compare: powergraph compare architectures/a320_conventional.yaml examples/a320_engine_deck.yaml
# (docs/engine_decks.md, "Effect on the A320").
format: powergraph/1
name: A320 conventional, engine deck
extends: ../architectures/a320_conventional.yaml
nodes:
  engine_1: &deck
    offtake_deck: cfm56_pycycle
    thrust_N:
      # net thrust per engine, N (shared/REFERENCES.md, A320-class points): ground idle 2 000 lbf,
      # take-off 20 000 lbf, climb 9 000 lbf (at 20 000 ft), cruise 4 500 lbf, descent near
      # idle 1 500 lbf, approach and landing 3 000 lbf
      phase: {taxi_out: 8896, takeoff: 88964, climb: 40034, cruise: 20017, descent: 6672,
              approach: 13345, landing: 13345, taxi_in: 8896}
      transition_s: 30   # shorter than the 60 s take-off and landing phases
    references:
      thrust_N: >
        shared/REFERENCES.md, "Engine offtake sensitivities by operating point": the thrust per
        engine of each point (A320-like cruise 4 500 lbf; climb 9 000 lbf at 20 000 ft; descent
        1 500 lbf; take-off 20 000 lbf; approach 3 000 lbf; ground idle 2 000 lbf)
  engine_2: *deck
