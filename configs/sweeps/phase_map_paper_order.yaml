# The study's phase map, a third mesh where it is cheap (configs/sweeps/phase_map_paper.yaml has
# the map): seed 1 on k = 4 square cells across the thinnest cortex at T0 = 0.3, 0.4, 0.5 and
# A/T0 = 0, 0.3, 0.6, 0.9, so that with the map's k = 2 and 3 these points have three meshes of
# the self-similar family and the observed order of convergence of theta_c and theta_bifurcation
# (docs/phase_map.md, The error bars). 12 runs.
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
  - {key: geometry.thickness.base, values: [0.5, 0.4, 0.3]}
  - {key: A_over_T0, values: [0.0, 0.3, 0.6, 0.9]}
  - {key: effects.noise.seed, values: [1]}
  - {key: mesh.cells_across, values: [4]}
combine: product
output: sweeps/phase_map_paper_order
resources: {ranks: 1, time: "02:00:00", throttle: 64, mpi: pmix, signal_lead: 300}
