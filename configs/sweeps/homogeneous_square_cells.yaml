# A refinement study that refines in both directions (docs/accuracy.md, Refine in both directions):
# the homogeneous cortex of scenes/homogeneous.yaml (T0 = 0.25 cm, 20 x 20 slab) with square gray
# cells, k = 2, 3, 4, 6, 8 cells across the cortex (mesh.cells_across: 80 k columns, dx = T0 / k), each run to
# three steps past theta_c with the band-limited perturbation. About 3 minutes on one core:
#   gyrify sweep run configs/sweeps/homogeneous_square_cells.yaml
#   gyrify sweep reduce configs/sweeps/homogeneous_square_cells.yaml
# gives theta_c extrapolated to the refined mesh (Richardson, observed order about 1.4).
scene: ../scenes/homogeneous.yaml
set:
  mesh.order: 1  # the order of the measurement docs quote (docs/accuracy.md)
  effects.noise.kind: band_limited
  effects.noise.amplitude: 5.0e-5  # the study's perturbation (configs/paper; docs/perturbation.md)
  growth.stop_after_onset: 3
  output.fields_every: 0
  observables.compute: [curvature]
axes:
  - {key: mesh.cells_across, values: [2, 3, 4, 6, 8]}
output: sweeps/homogeneous_square_cells
