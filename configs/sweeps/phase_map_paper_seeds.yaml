# The study's phase map, seeds 2 and 3 (configs/sweeps/phase_map_paper.yaml has seed 1 and the
# rest): theta_c at every point on the coarser mesh of its family (k = 2), for the spread of theta_c
# over the perturbation's seed (docs/phase_map.md, The error bars); theta_bifurcation does not
# depend on the seed and is not searched again. 180 runs in all; tools/study/map_continue.py runs
# only those where the seed can move theta_c (docs/phase_map.md, The seeds).
scene: ../paper/inhomogeneous.yaml
set:
  mesh.columns: follow_thickness
  mesh.cells_x: 0
  mesh.max_aspect: 16  # white cells deep in the substrate up to 16 times taller than wide: 36 % fewer cells at T0 = 0.1, A = 0.9 T0, the same brackets as 8 (rows 0.5 to 0.15 ran with 8; docs/phase_map.md, The cost)
  growth.max_step: 0.08
  growth.stop_after_onset: 1
  observables.compute: [curvature]
  observables.onset_bracket: 2.5e-4
  output.fields_every: 0
  output.checkpoint_every: 5
  solver.linear.method: direct  # the factorisation (and its inertia) also above auto's 500 000 unknowns: T0 = 0.1, A = 0.9 T0, k = 3 has 972 792
axes:
  - {key: geometry.thickness.base, values: [0.50, 0.45, 0.40, 0.35, 0.30, 0.25, 0.20, 0.15, 0.10]}  # the thinnest (dearest) last
  - {key: A_over_T0, range: {from: 0.0, to: 0.9, step: 0.1}}
  - {key: effects.noise.seed, values: [2, 3]}
  - {key: mesh.cells_across, values: [2]}
combine: product
output: sweeps/phase_map_paper_seeds
resources: {ranks: 1, time: "02:00:00", throttle: 64, mpi: pmix, signal_lead: 300}
