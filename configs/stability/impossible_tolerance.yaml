# Hard case: a step that cannot converge. The Newton tolerance (1e-15 E_GM T0, and 1e-16
# relative) is below what rounding allows once the slab has deformed, so some step fails at
# every increment down to growth.min_step: the run must stop cleanly with
# "failed at theta = ...", the last converged state saved and readable.
geometry:
  width: 6.0
  height: 6.0
  thickness: {base: 0.25, amplitude: 0.0}
mesh: {cells_x: 96, gray_cells: 4, order: 1}
growth: {start: 1.0, stop: 1.6, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
solver:
  newton: {abs_tolerance: 1.0e-15, rel_tolerance: 1.0e-16}
output: {fields_every: 10}
