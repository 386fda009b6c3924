# The study's phase map, the next mesh where a point's bar needs it (configs/sweeps/phase_map_paper.yaml
# has the map): seed 1 on k = 4, 5 or 6 square cells across the thinnest cortex, run by
# tools/study/map_continue.py only at the points whose error bar from k = 2 and 3 exceeds its
# target (theta_c 0.005, theta_bifurcation 0.002: phase_map.TARGET_ERRORS, refinement_wanted) once
# the row's seeds are in, or whose two meshes disagree on the snap (k = 4), and where the bar from
# the two finest still exceeds it (the next k, up to 6); the point's bar comes from its two finest
# meshes, and k = 2, 3, 4 add to the observed orders (docs/phase_map.md, The error bars). Up to 270
# runs, a few in practice.
scene: ../paper/inhomogeneous.yaml
set:
  mesh.columns: follow_thickness
  mesh.cells_x: 0
  mesh.max_aspect: 16  # white cells deep in the substrate up to 16 times taller than wide: 36 % fewer cells at T0 = 0.1, A = 0.9 T0, the same brackets as 8 (rows 0.5 to 0.15 ran with 8; docs/phase_map.md, The cost)
  growth.max_step: 0.08
  growth.stop_after_onset: 1
  observables.compute: [curvature, bifurcation]
  observables.onset_bracket: 2.5e-4
  output.fields_every: 0
  output.checkpoint_every: 5
  solver.linear.method: direct  # the factorisation (and its inertia) also above auto's 500 000 unknowns: T0 = 0.1, A = 0.9 T0, k = 3 has 972 792
axes:
  - {key: geometry.thickness.base, values: [0.50, 0.45, 0.40, 0.35, 0.30, 0.25, 0.20, 0.15, 0.10]}
  - {key: A_over_T0, range: {from: 0.0, to: 0.9, step: 0.1}}
  - {key: effects.noise.seed, values: [1]}
  - {key: mesh.cells_across, values: [4, 5, 6]}
combine: product
output: sweeps/phase_map_paper_refine
resources: {ranks: 1, time: "02:00:00", throttle: 64, mpi: pmix, signal_lead: 300}
