# Hard case: a thick uneven cortex with deep sulci, T0 = 0.45, A = 0.315 (the study's growth
# history), theta to 2.5 with self-contact; about 2^11 cells.
geometry:
  width: 10.0
  height: 10.0
  thickness: {base: 0.45, amplitude: 0.315, period: 10.0}
mesh: {level: 11, gray_cells: 4, order: 1}
growth: {start: 1.0, stop: 2.5, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: true}
# The run is a chain of snap-throughs (docs/solver.md); the default solver settings carry it
# through them (the inertia-shifted descent of the direct route).
output: {fields_every: 10}
